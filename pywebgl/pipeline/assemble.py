"""Stage 3: primitive assembly for the seven modes (OpenGL ES 2.0.25 section 2.6.1).

Incomplete trailing primitives are dropped.  TRIANGLE_STRIP alternates winding so every
triangle keeps the strip's orientation: triangle i is (i, i+1, i+2) for even i and
(i+1, i, i+2) for odd i.  TRIANGLE_FAN is (0, i+1, i+2).  LINE_LOOP closes with (n-1, 0).
"""

from __future__ import annotations

import numpy as np

from pywebgl.pipeline import gl
from pywebgl.pipeline.batches import (
    KIND_LINE,
    KIND_POINT,
    KIND_TRIANGLE,
    PrimitiveBatch,
    columns,
)

_PATTERNS: dict[tuple[int, int], np.ndarray] = {}


def _pattern(mode: int, p: int) -> np.ndarray:
    """Element positions (p, 3) of the p triangles of a strip or fan (cached per size:
    small draws repeat the same few)."""
    key = (mode, p)
    pat = _PATTERNS.get(key)
    if pat is None:
        i = np.arange(p, dtype=np.int64)
        if mode == gl.TRIANGLE_STRIP:
            odd = (i & 1).astype(bool)
            cols = [np.where(odd, i + 1, i), np.where(odd, i, i + 1), i + 2]
        else:  # TRIANGLE_FAN
            cols = [np.zeros(p, np.int64), i + 1, i + 2]
        pat = columns(cols, np.int64) if p else np.empty((0, 3), np.int64)
        if p <= 4096:
            pat.flags.writeable = False
            if len(_PATTERNS) >= 64:
                _PATTERNS.clear()
            _PATTERNS[key] = pat
    return pat


def assemble(
    mode: int, elements: np.ndarray, draw_id: int = 0, instances: int = 1
) -> PrimitiveBatch:
    """Group the draw's vertex rows ``elements`` into primitives of ``mode``.

    With ``instances`` > 1, ``elements`` holds one equal run of rows per instance; each run
    is assembled on its own (a strip or loop never joins two instances) and the primitives
    are numbered instance major, the order in which GL draws them."""
    e = np.asarray(elements, dtype=np.int64)
    if instances > 1:
        runs = e.reshape(instances, -1)
        one = assemble(mode, np.arange(runs.shape[1], dtype=np.int64))  # element positions
        k = one.verts.shape[1]
        verts = np.ascontiguousarray(runs[:, one.verts].reshape(-1, k))
        prim = np.arange(verts.shape[0], dtype=np.int64)
        return PrimitiveBatch(one.kind, verts, prim, draw_id)
    n = int(e.shape[0])
    if mode == gl.POINTS:
        kind, verts = KIND_POINT, e.reshape(n, 1)
    elif mode == gl.LINES:
        p = n // 2
        kind, verts = KIND_LINE, e[: 2 * p].reshape(p, 2)
    elif mode == gl.LINE_STRIP:
        kind = KIND_LINE
        verts = columns([e[:-1], e[1:]]) if n >= 2 else np.empty((0, 2), np.int64)
    elif mode == gl.LINE_LOOP:
        kind = KIND_LINE
        if n >= 2:
            verts = columns([e, np.roll(e, -1)])
        else:
            verts = np.empty((0, 2), np.int64)
    elif mode == gl.TRIANGLES:
        p = n // 3
        kind, verts = KIND_TRIANGLE, e[: 3 * p].reshape(p, 3)
    elif mode in (gl.TRIANGLE_STRIP, gl.TRIANGLE_FAN):
        kind = KIND_TRIANGLE
        verts = e.take(_pattern(mode, max(n - 2, 0)))
    else:
        kind, verts = KIND_TRIANGLE, np.empty((0, 3), np.int64)
    verts = np.ascontiguousarray(verts, dtype=np.int64)
    return PrimitiveBatch(kind, verts, np.arange(verts.shape[0], dtype=np.int64), draw_id)
