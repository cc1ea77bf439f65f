"""WEBGL_polygon_mode's LINE mode: triangles drawn as their edges.

The extension (WEBGL_polygon_mode, after ANGLE_polygon_mode and OpenGL 4.5 section 14.6.4)
rasterises each polygon in LINE mode as the line segments of its boundary, after facing is
determined and culling applied; polygon offset applies to them when
POLYGON_OFFSET_LINE_WEBGL is enabled (POLYGON_OFFSET_FILL then has no effect).  The edge
fragments are those of lines, as Chromium draws them: gl_FrontFacing is true and the front
stencil state applies (differential scene polygon_mode_wireframe), and the offset's slope m
is the line's own (``_line_slope``, SwiftShader's line parallelogram), where OpenGL 4.5
section 14.6.5 gives them the polygon's facing and depth slope.

As SwiftShader does (Chromium's rasteriser), facing comes from the unclipped triangle: the
sign of det [x y w] of its clip coordinates, which for w > 0 everywhere is the sign of its
window-space area; each of the three edges (v0 v1, v1 v2, v2 v0) is then an ordinary line
segment, clipped and rasterised by the line stages.  A triangle's edges keep its submission
order (line ``prim`` = 3 prim + edge).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pywebgl.pipeline import gl
from pywebgl.pipeline.batches import (
    KIND_LINE,
    PrimitiveBatch,
    PrimitiveSetup,
    VertexBatch,
    WindowVertices,
)
from pywebgl.pipeline.clip import drop_non_finite
from pywebgl.pipeline.setup import clamp_offset, polygon_offset
from pywebgl.renderer import FixedFunctionState


def line_mode(state: FixedFunctionState) -> bool:
    return state.polygon_mode == gl.LINE_WEBGL


@dataclass
class EdgeLines:
    """What the edge lines of one draw need after line setup: the polygon offset."""

    offset: tuple[float, float, float] | None  # (factor, r * units, clamp) or None

    def apply(self, setup: PrimitiveSetup, win: WindowVertices) -> None:
        """Add the polygon offset to the set-up edge lines' window z.  ``setup`` is fresh
        (nothing derived from its planes is cached yet)."""
        if setup.count == 0 or self.offset is None:
            return
        m = _line_slope(setup, win)
        factor, units, clamp = self.offset
        setup.planes[6] += clamp_offset(m * factor + units, clamp)


def _line_slope(setup: PrimitiveSetup, win: WindowVertices) -> np.ndarray:
    """The depth slope of each set-up line as SwiftShader's line parallelogram has it: the
    line's z change per pixel along its major axis, |dz| / max(|dx|, |dy|)."""
    e = setup.line_ends
    dz = win.z[setup.verts[:, 1]] - win.z[setup.verts[:, 0]]
    major = np.maximum(np.abs(e[:, 2] - e[:, 0]), np.abs(e[:, 3] - e[:, 1]))
    return np.abs(dz) / major


def triangle_edges(
    vb: VertexBatch, prims: PrimitiveBatch, state: FixedFunctionState, depth_bits: int
) -> tuple[PrimitiveBatch, EdgeLines]:
    """The edge lines of the triangles that survive culling, and what ``EdgeLines.apply``
    needs after line setup."""
    prims = drop_non_finite(vb, prims)
    v = prims.verts
    p = vb.position[v]  # (t, 3, 4)
    x, y, w = p[..., 0], p[..., 1], p[..., 3]
    det = (
        x[:, 0] * (y[:, 1] * w[:, 2] - y[:, 2] * w[:, 1])
        - y[:, 0] * (x[:, 1] * w[:, 2] - x[:, 2] * w[:, 1])
        + w[:, 0] * (x[:, 1] * y[:, 2] - x[:, 2] * y[:, 1])
    )
    ccw = det > 0
    front = ccw if state.front_face == gl.CCW else ~ccw
    keep = det != 0
    if state.cull_face_enabled:
        if state.cull_face == gl.FRONT:
            keep &= ~front
        elif state.cull_face == gl.BACK:
            keep &= front
        else:  # FRONT_AND_BACK
            keep[:] = False
    v, prim = v[keep], prims.prim[keep]
    t = v.shape[0]
    lines = np.empty((t, 3, 2), np.int64)
    lines[:, :, 0] = v
    lines[:, :, 1] = v[:, [1, 2, 0]]
    ids = (prim[:, None] * 3 + np.arange(3)).reshape(-1)
    order = np.argsort(ids, kind="stable")  # prims.prim ascends: already sorted
    edges = EdgeLines(polygon_offset(state, depth_bits, enabled=state.polygon_offset_line))
    batch = PrimitiveBatch(KIND_LINE, lines.reshape(-1, 2)[order], ids[order], prims.draw_id)
    return batch, edges
