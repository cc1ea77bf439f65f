"""WEBGL_polygon_mode's LINE mode: triangles drawn as their edges.

The extension (WEBGL_polygon_mode, after ANGLE_polygon_mode and OpenGL 4.5 section 14.6.4)
rasterises each polygon in LINE mode as the line segments of its boundary, after facing is
determined and culling applied; the fragments keep the polygon's facing (gl_FrontFacing,
the stencil face), and polygon offset applies to them when POLYGON_OFFSET_LINE_WEBGL is
enabled (POLYGON_OFFSET_FILL then has no effect), with m the polygon's depth slope.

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
from pywebgl.pipeline.setup import ONE, clamp_offset, polygon_offset
from pywebgl.renderer import FixedFunctionState


def line_mode(state: FixedFunctionState) -> bool:
    return state.polygon_mode == gl.LINE_WEBGL


@dataclass
class EdgeLines:
    """Per edge line (sorted by ``prim``): the polygon's facing and its depth offset."""

    prim: np.ndarray  # (3t,) int64 line primitive ids, ascending
    front: np.ndarray  # (3t,) bool
    tri_verts: np.ndarray  # (3t, 3) rows of the edge's triangle (for the offset slope)
    offset: tuple[float, float, float] | None  # (factor, r * units, clamp) or None

    def apply(self, setup: PrimitiveSetup, win: WindowVertices) -> None:
        """Give the set-up lines (a subset of the edges, same ids) their polygon's facing and
        polygon offset.  ``setup`` is fresh (nothing derived from its planes is cached)."""
        if setup.count == 0:
            return
        idx = np.searchsorted(self.prim, setup.prim)
        setup.front = self.front[idx]
        if self.offset is not None:
            m = _depth_slope(win, self.tri_verts[idx])
            factor, units, clamp = self.offset
            setup.planes[6] += clamp_offset(m * factor + units, clamp)


def _depth_slope(win: WindowVertices, tv: np.ndarray) -> np.ndarray:
    """max(|dz/dx|, |dz/dy|) of each triangle's window z plane over its snapped window
    positions (section 3.5.2's m); 0 for a triangle without a window position (a vertex at
    w <= 0) or of zero area."""
    x = win.fx[tv] / ONE
    y = win.fy[tv] / ONE
    z = win.z[tv]
    dx1, dy1, dz1 = x[:, 1] - x[:, 0], y[:, 1] - y[:, 0], z[:, 1] - z[:, 0]
    dx2, dy2, dz2 = x[:, 2] - x[:, 0], y[:, 2] - y[:, 0], z[:, 2] - z[:, 0]
    area = dx1 * dy2 - dx2 * dy1
    ok = (area != 0) & (win.inv_w[tv] > 0).all(axis=1)
    a = np.where(ok, area, 1.0)
    dzdx = (dz1 * dy2 - dz2 * dy1) / a
    dzdy = (dx1 * dz2 - dx2 * dz1) / a
    return np.where(ok, np.maximum(np.abs(dzdx), np.abs(dzdy)), 0.0)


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
    v, front, prim = v[keep], front[keep], prims.prim[keep]
    t = v.shape[0]
    lines = np.empty((t, 3, 2), np.int64)
    lines[:, :, 0] = v
    lines[:, :, 1] = v[:, [1, 2, 0]]
    ids = (prim[:, None] * 3 + np.arange(3)).reshape(-1)
    order = np.argsort(ids, kind="stable")  # prims.prim ascends: already sorted
    edges = EdgeLines(
        ids[order],
        np.repeat(front, 3)[order],
        np.repeat(v, 3, axis=0)[order],
        polygon_offset(state, depth_bits, enabled=state.polygon_offset_line),
    )
    batch = PrimitiveBatch(KIND_LINE, lines.reshape(-1, 2)[order], ids[order], prims.draw_id)
    return batch, edges
