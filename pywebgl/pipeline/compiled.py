"""Optional compiled kernels (Numba) for the fixed-function hot loops: triangle setup, the
resolve-first loop (rasterize -> depth key -> early depth -> per-pixel minimum, or direct
emission for disjoint primitives), the winners and their 2x2 quads, the layered path's
rasterizer chunks, triangle interpolation and the RGBA8 colour store.

This module holds the switch (``available``, ``build``) and thin wrappers that prepare
arguments; the kernels themselves are in ``kernels.py``, imported only by ``build()`` so that
Numba stays an optional dependency (``pip install 'pywebgl[fast]'``).  Without Numba, or with
``PYWEBGL_COMPILED=0`` in the environment, ``available()`` is False and the renderer takes the
NumPy path.  The NumPy stages stay the definition and the oracle: every kernel evaluates the
same integer and IEEE operations in the same order as the NumPy code it replaces (named in its
docstring), so results are bit-identical; ``tests/pipeline/test_compiled.py`` checks that.
Kernels compile on first use and are cached on disk (pipeline/README.md, "The compiled
path").

Why: a resolve-first draw cost ~10 NumPy passes per fragment (spans, expansion, z plane,
clamp, quantise, key, scatter-minimum, scan) and a small draw ~60 NumPy calls of setup; the
small lesson scenes spent most of their time there.  A compiled loop visits each fragment once.
"""

from __future__ import annotations

import os
from collections.abc import Iterator

import numpy as np

from pywebgl.pipeline.framebuffer import depth_is_float

_KERNELS = None  # the compiled functions, built on first use
_STATE = {"tried": False, "ok": False}

# depth test codes of ``resolve_triangles`` (0: none)
TEST_CODES = {"less": 1, "lequal": 2, "greater": 3, "gequal": 4}



def available() -> bool:
    """Whether the compiled kernels can be used (Numba importable, not disabled)."""
    if not _STATE["tried"]:
        _STATE["tried"] = True
        if os.environ.get("PYWEBGL_COMPILED", "1").strip().lower() in ("0", "false", "no", "off"):
            _STATE["ok"] = False
        else:
            try:
                build()
                _smoke_test()
                _STATE["ok"] = True
            except Exception:  # no Numba, or a Numba that cannot compile here: NumPy path
                _STATE["ok"] = False
    return _STATE["ok"]


def _smoke_test() -> None:
    """Run one small kernel, so that a Numba that imports but cannot compile or run on this
    machine sends the renderer down the NumPy path here rather than failing in a draw."""
    words = np.zeros(2, np.uint32)
    write_rgba8(words, np.array([1], np.int64), np.ones((1, 4), np.float32), None)
    if words[1] != 0xFFFFFFFF:
        raise RuntimeError("compiled kernels give wrong results")


def build() -> None:
    """Compile (or load from the cache) the kernels; ImportError without Numba."""
    global _KERNELS
    if _KERNELS is not None:
        return
    from pywebgl.pipeline import kernels  # imports numba (ImportError -> not available)

    _KERNELS = {name: getattr(kernels, name) for name in (
        "resolve_triangles",
        "emit_triangles",
        "collect_winners",
        "winner_quads",
        "interpolate_triangles",
        "write_rgba8",
        "raster_spans",
        "setup_triangles",
        "claim_winners",
    )}  # fmt: skip



_NO_DEPTH = np.zeros(1, np.float32)


def _table_args(table: tuple[np.ndarray, np.ndarray, np.ndarray]) -> tuple:
    """A span table (rasterize._raster_table) as the kernels take it."""
    return tuple(np.ascontiguousarray(a, np.int64) for a in table)


def _depth_args(depth: np.ndarray | None, test: int, depth_bits: int) -> tuple:
    """(depth, its int32 view, test, float keys?, float32 and float64 unorm maximum) for the
    z-keying kernels."""
    fkeys = depth_is_float(depth_bits)
    maxv = 0 if fkeys or not depth_bits else (1 << depth_bits) - 1
    if depth is None or test <= 0:
        depth = _NO_DEPTH
    return depth, depth.view(np.int32), test, fkeys, np.float32(maxv), float(maxv)


def resolve_triangles(
    table: tuple[np.ndarray, np.ndarray, np.ndarray],
    zplanes: np.ndarray,
    width: int,
    scratch: np.ndarray,
    depth: np.ndarray | None,
    test: int,
    depth_bits: int,
    flip: int | None,
    top: int | None,
    prim_bits: int,
    with_z: bool,
    disjoint: bool,
    rows: tuple[np.ndarray, np.ndarray],
) -> int:
    """Rasterize a triangle setup's span ``table`` (rasterize._raster_table) and reduce its
    keys into ``scratch``; see the kernel.  Returns the number of fragments covered.
    ``zplanes``: (t, 3) float64 window-z planes (c0, cx, cy); ``depth``: the flat float32
    depth buffer when ``test`` > 0; ``depth_bits``: the target's (framebuffer.py "depth
    storage": 24 is float32 keys); ``rows``: the per-row extents (``row_extents``) that
    the spans widen and ``collect_winners`` scans and empties."""
    return int(
        _KERNELS["resolve_triangles"](
            *_table_args(table), np.ascontiguousarray(zplanes, np.float64), width, scratch,
            *_depth_args(depth, test, depth_bits), -1 if flip is None else flip,
            -1 if top is None else top, prim_bits, 1 if with_z else 0, disjoint, *rows,
        )
    )  # fmt: skip


def row_extents(height: int) -> tuple[np.ndarray, np.ndarray]:
    """Empty per-row extents (first and last column reached) for ``resolve_triangles``."""
    return np.full(height, np.iinfo(np.int64).max, np.int64), np.full(height, -1, np.int64)


def empty_rows(rows: tuple[np.ndarray, np.ndarray], y0: int, y1: int) -> None:
    """Empty the extents of rows y0..y1 (after a caller read the winners itself)."""
    rows[0][y0 : y1 + 1] = np.iinfo(np.int64).max
    rows[1][y0 : y1 + 1] = -1


def emit_triangles(
    table: tuple[np.ndarray, np.ndarray, np.ndarray],
    zplanes: np.ndarray,
    width: int,
    depth: np.ndarray | None,
    test: int,
    depth_bits: int,
    with_z: bool,
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None, np.ndarray, np.ndarray, int]:
    """(pix, tri, zq or None, px, py, covered) of disjoint triangles; see the kernel and
    ``resolve_triangles`` for the arguments."""
    pix, tri, zq, px, py, total = _KERNELS["emit_triangles"](
        *_table_args(table), np.ascontiguousarray(zplanes, np.float64), width,
        *_depth_args(depth, test, depth_bits), 1 if with_z else 0,
    )  # fmt: skip
    return pix, tri, zq if with_z else None, px, py, int(total)


def collect_winners(
    scratch: np.ndarray, width: int, y0: int, y1: int, rows: tuple[np.ndarray, np.ndarray],
    prim_bits: int, flip: int | None, top: int | None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """(pix, tri, zq, px, py) of the winners in rows y0..y1 within their extents ``rows``,
    in pixel order; their scratch entries are reset and the extents emptied.  See the
    kernel."""
    return _KERNELS["collect_winners"](
        scratch, width, y0, y1, *rows, prim_bits, -1 if flip is None else flip,
        -1 if top is None else top,
    )  # fmt: skip


_NO_FRONT = np.zeros(0, bool)


def interpolate_triangles(
    tri: np.ndarray, px: np.ndarray, py: np.ndarray, plane_table: np.ndarray,
    inv_w: np.ndarray, v0: np.ndarray, dv: np.ndarray, need_z: bool, need_frag_coord: bool,
    front: np.ndarray | None,
) -> tuple[np.ndarray | None, np.ndarray | None, np.ndarray, np.ndarray | None]:  # fmt: skip
    """(z, frag_coord, varyings, front lanes) of triangle lanes; see the kernel.  Tables as
    interpolate._plane_table / _tables; ``front``: the per-primitive facing when the lanes'
    primitives may differ in it (None: the caller knows it is uniform)."""
    m = tri.shape[0]
    nv = v0.shape[1]
    z = np.empty(m, np.float64) if (need_z or need_frag_coord) else np.empty(0, np.float64)
    fc = np.empty((m, 4), np.float32) if need_frag_coord else np.empty((0, 4), np.float32)
    vary = np.empty((m, nv), np.float32)
    fl = np.empty(m, bool) if front is not None else _NO_FRONT
    _KERNELS["interpolate_triangles"](
        tri, px, py, plane_table, inv_w, v0, dv, need_z or need_frag_coord, need_frag_coord,
        front if front is not None else _NO_FRONT, z, fc, vary, fl,
    )  # fmt: skip
    return (
        z if (need_z or need_frag_coord) else None,
        fc if need_frag_coord else None,
        vary,
        fl if front is not None else None,
    )


_NO_SEL = np.zeros(0, np.int64)


def write_rgba8(
    words: np.ndarray, pix: np.ndarray, color: np.ndarray, sel: np.ndarray | None
) -> None:
    """Store float32 colours (m, 4) (lanes ``sel`` of them, when given, one per entry of
    ``pix``) as RGBA8 words at ``pix`` of the flat uint32 colour view; see the kernel."""
    _KERNELS["write_rgba8"](
        words, pix, color, _NO_SEL if sel is None else sel.astype(np.int64, copy=False),
        sel is not None,
    )  # fmt: skip


_CULL_CODES = {None: 0, 0x0404: 1, 0x0405: 2, 0x0408: 3}  # FRONT, BACK, FRONT_AND_BACK


def setup_triangles(
    verts: np.ndarray, prim: np.ndarray, fx: np.ndarray, fy: np.ndarray, z: np.ndarray,
    ccw_front: bool, cull: int | None, offset: tuple[float, float, float] | None,
    rect: tuple[int, int, int, int], top_is_high_y: bool, one: int, half: int,
) -> tuple | None:  # fmt: skip
    """The kernel's setup of unclipped triangles as (count, V, prim, front, planes (9, k),
    edges (3, 3, k), bbox (k, 4), raster table (T (14, k), ys, n)) trimmed to the kept
    triangles, or None when ``prim`` repeats (clipped pieces: the NumPy path).  ``cull``:
    the GL cull face when culling is enabled; ``offset``: (factor, r * units, clamp)."""
    x0, y0, x1, y1 = rect
    k, V, P, F, PL, E, BB, TT, YS, NR = _KERNELS["setup_triangles"](
        np.ascontiguousarray(verts, np.int64), np.ascontiguousarray(prim, np.int64), fx, fy,
        z, ccw_front, _CULL_CODES[cull], offset is not None,
        0.0 if offset is None else float(offset[0]), 0.0 if offset is None else float(offset[1]),
        0.0 if offset is None else float(offset[2]),
        x0, y0, x1, y1, top_is_high_y, one, half,
    )  # fmt: skip
    if k < 0:
        return None
    return (
        k, V[:k], P[:k], F[:k], np.ascontiguousarray(PL[:k].T),
        np.ascontiguousarray(E[:k].reshape(k, 3, 3).transpose(1, 2, 0)), BB[:k],
        (np.ascontiguousarray(TT[:k].T), YS[:k], NR[:k]), PL[:k].reshape(k, 3, 3),
    )  # fmt: skip


def raster_triangles(
    table: tuple[np.ndarray, np.ndarray, np.ndarray], groups: list[tuple[int, int]],
    chunk: int, row_max: int,
) -> Iterator[tuple[np.ndarray, np.ndarray, np.ndarray]]:  # fmt: skip
    """(tri, px, py) chunks of a triangle span ``table`` (rasterize._raster_table), the same
    chunks as rasterize.rasterize for its row ``groups`` (rasterize.row_groups); ``row_max``:
    the widest row possible (the clip rectangle's width)."""
    T, ys, n = _table_args(table)
    chunk = max(chunk, 1)
    cap = chunk + max(row_max, 1)  # a chunk ends within the row that reaches the cut
    kernel = _KERNELS["raster_spans"]
    for t, t1 in groups:
        r, cum = 0, 0
        while t < t1:
            tri = np.empty(cap, np.int64)
            px = np.empty(cap, np.int64)
            py = np.empty(cap, np.int64)
            m, t, r, cum = kernel(T, ys, n, t, r, t1, cum, chunk, tri, px, py)
            if m:
                yield tri[:m], px[:m], py[:m]


def winner_quads(
    sc2: np.ndarray, box: tuple[int, int, int, int], prim_bits: int, flip: int | None,
    top: int | None, with_z: bool,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray | None]:  # fmt: skip
    """Quad lanes (tri, px, py, covered, zq or None) of the winners in ``box`` = (xlo, ylo,
    xhi, yhi) of the (height, width) winner image ``sc2``; see the kernel."""
    height, width = sc2.shape
    xlo, ylo, xhi, yhi = box
    tri, px, py, cov, zq = _KERNELS["winner_quads"](
        sc2.reshape(-1), height, width, xlo & ~1, ylo & ~1, xhi | 1, yhi | 1, prim_bits,
        -1 if flip is None else flip, -1 if top is None else top, with_z,
    )  # fmt: skip
    return tri, px, py, cov, zq if with_z else None


_NO_OWNER = np.zeros(1, np.int16)
_NO_KEYS = np.zeros(0, np.int64)


def claim_winners(
    pix: np.ndarray, zq: np.ndarray | None, py: np.ndarray, depth: np.ndarray | None,
    depth_bits: int, owner: np.ndarray | None, d: int,
) -> tuple[int, int]:  # fmt: skip
    """Write the winners' depth (when ``depth``, the flat float32 buffer, and their keys
    ``zq`` are given) and claim them for deferred draw ``d`` in ``owner`` (when given);
    returns the lowest and highest row.  See the kernel."""
    fkeys = depth_is_float(depth_bits)
    maxv = float((1 << depth_bits) - 1) if depth_bits and not fkeys else 1.0
    write = depth is not None and zq is not None
    dep = depth if write else _NO_DEPTH
    ylo, yhi = _KERNELS["claim_winners"](
        pix, zq if write else _NO_KEYS, py, dep, dep.view(np.int32), write, fkeys, maxv,
        _NO_OWNER if owner is None else owner, d, owner is not None,
    )  # fmt: skip
    return int(ylo), int(yhi)
