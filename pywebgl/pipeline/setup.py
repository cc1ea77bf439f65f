"""Stage 5: perspective divide, viewport transform, face culling and primitive setup.

OpenGL ES 2.0.25 sections 2.12 (viewport, depthRange), 3.5.1 (facing: the sign of the
window-space area, CCW front by default), 3.5.2 (polygon offset) and 3.4/3.3 (lines, points).

Window x/y are snapped (round to nearest) to fixed point with ``SNAP_BITS`` = 4 fractional
bits; every coverage decision afterwards is integer arithmetic.  4 is SwiftShader's
``subPixelPrecisionBits``, and it is what makes our edges land where the reference renders
(Chromium on SwiftShader) put them: with 4 bits, most lesson captures match bit for bit, with
8 bits edge pixels and texture coordinates differ in ~0.01-0.6 % of pixels; floor instead of
round-to-nearest is clearly worse.  The value lives in ``pywebgl.limits.SUBPIXEL_BITS`` so
that getParameter(SUBPIXEL_BITS) reports what the rasterizer does.  Triangles are re-oriented to be
counter-clockwise (positive area, y up) so their three edge functions are all positive inside.

Fill rule (top-left, as D3D and Vulkan rasterizers such as SwiftShader use it): a "left"
edge (interior to its right) and a "top" edge (horizontal) own the pixel centres exactly on
them; other edges do not.  The question is which horizontal edge is "top".  SwiftShader under
ANGLE rasterizes in a y-down space; assuming its row 0 is GL window row 0, its "top" is the
*low*-y edge in GL window coordinates.  (No reference capture distinguishes the two choices
once snapping matches.)  For a CCW edge (dx, dy) in y-up window coordinates that is
``dy < 0 or (dy == 0 and dx > 0)``; ``top_is_high_y=True`` gives the other convention.
"""

from __future__ import annotations

import numpy as np

from pywebgl import limits
from pywebgl.limits import ALIASED_POINT_SIZE_RANGE
from pywebgl.pipeline import gl
from pywebgl.pipeline.batches import (
    KIND_LINE,
    KIND_POINT,
    KIND_TRIANGLE,
    PrimitiveBatch,
    PrimitiveSetup,
    VertexBatch,
    WindowVertices,
    columns,
)
from pywebgl.pipeline.framebuffer import depth_unit
from pywebgl.renderer import FixedFunctionState

SNAP_BITS = limits.SUBPIXEL_BITS  # subpixel bits of snapped window coordinates (docstring)
ONE = 1 << SNAP_BITS  # one pixel in fixed point
HALF = ONE >> 1  # pixel centre offset
_NEXT = np.array([1, 2, 0])  # edge k runs from vertex _NEXT[k] to vertex _PREV[k]
_PREV = np.array([2, 0, 1])


SMALL_WINDOW = 16  # at most this many vertices: Python floats (_to_window_small)
_BIG = float(1 << 50)  # |window coordinate| * ONE beyond this: the NumPy path


def _to_window_small(position, vx, vy, vw, vh, n, f) -> WindowVertices | None:
    """``to_window`` for a few vertices with Python floats (IEEE doubles: the same
    operations in the same order give the same values); None (use NumPy) when a vertex
    is not finite, has w <= 0 or is far outside (int64 snapping)."""
    sx, sy = vw * 0.5, vh * 0.5
    sz, oz = (f - n) * 0.5, (n + f) * 0.5
    xs, ys, zs, iws, fxs, fys = [], [], [], [], [], []
    for px, py, pz, w in position.tolist():
        if not w > 0.0:
            return None
        inv_w = 1.0 / w
        x = vx + (px * inv_w + 1.0) * sx
        y = vy + (py * inv_w + 1.0) * sy
        if not (-_BIG < x < _BIG and -_BIG < y < _BIG):  # also NaN and inf
            return None
        xs.append(x)
        ys.append(y)
        zs.append(pz * inv_w * sz + oz)
        iws.append(inv_w)
        fxs.append(round(x * ONE))  # half to even, as np.rint
        fys.append(round(y * ONE))
    # window z is float32 (see to_window)
    z = np.array(zs, np.float32).astype(np.float64)
    fxy = np.array([fxs, fys], np.int64)
    xyw = np.array([xs, ys, iws], np.float64)
    return WindowVertices(fxy[0], fxy[1], xyw[0], xyw[1], z, xyw[2])


def to_window(
    position: np.ndarray, viewport: tuple[int, int, int, int], depth_range: tuple[float, float]
) -> WindowVertices:
    """Clip coordinates (n, 4) -> window coordinates (ES 2.0.25 section 2.12.1)."""
    vx, vy, vw, vh = (float(v) for v in viewport)
    n, f = (float(v) for v in depth_range)
    if position.shape[0] <= SMALL_WINDOW:
        small = _to_window_small(position, vx, vy, vw, vh, n, f)
        if small is not None:
            return small
    w = position[:, 3]
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_w = 1.0 / w
        x = vx + (position[:, 0] * inv_w + 1.0) * (vw * 0.5)
        y = vy + (position[:, 1] * inv_w + 1.0) * (vh * 0.5)
        z = position[:, 2] * inv_w * ((f - n) * 0.5) + (n + f) * 0.5
        # window z is float32 in Chromium (z = 0.4 -> 0.69999999, a DEPTH_COMPONENT16 value
        # of 45874, not 45875: differential scene depth16_offset_table)
        z = z.astype(np.float32).astype(np.float64)
    bad = ~(np.isfinite(x) & np.isfinite(y) & (w > 0))
    if bad.any():  # only rows no surviving primitive uses
        x = np.where(bad, 0.0, x)
        y = np.where(bad, 0.0, y)
        z = np.where(bad, 0.0, z)
        inv_w = np.where(bad, 1.0, inv_w)
    fx = np.rint(x * ONE).astype(np.int64)
    fy = np.rint(y * ONE).astype(np.int64)
    return WindowVertices(fx, fy, x, y, z, inv_w)


def clip_rect(state: FixedFunctionState, width: int, height: int) -> tuple[int, int, int, int]:
    """Pixels a draw may touch: viewport ∩ framebuffer ∩ scissor, as x0, y0, x1, y1 exclusive.

    The scissor test (ES 2.0.25 section 4.1.2) is a pure rectangle test, so applying it at
    rasterization gives the same results as testing each fragment later.
    """
    vx, vy, vw, vh = state.viewport
    vx, vy = int(vx), int(vy)
    x0, y0 = max(vx, 0), max(vy, 0)
    x1, y1 = min(vx + int(vw), width), min(vy + int(vh), height)
    if state.scissor.enabled:
        sx, sy, sw, sh = (int(v) for v in state.scissor.box)
        x0, y0 = max(x0, sx), max(y0, sy)
        x1, y1 = min(x1, sx + sw), min(y1, sy + sh)
    return x0, y0, x1, y1


def _ceil_div(a: np.ndarray, b: int | np.ndarray) -> np.ndarray:
    return -((-a) // b)


def _clamped_bbox(xmin, ymin, xmax, ymax, rect) -> np.ndarray:
    """Inclusive pixel ranges whose centres lie in [min, max] (fixed point), clipped to rect."""
    x0, y0, x1, y1 = rect
    px0 = np.maximum(_ceil_div(xmin - HALF, ONE), x0)
    py0 = np.maximum(_ceil_div(ymin - HALF, ONE), y0)
    px1 = np.minimum((xmax - HALF) // ONE, x1 - 1)
    py1 = np.minimum((ymax - HALF) // ONE, y1 - 1)
    return columns([px0, py0, px1, py1], np.int64)


def _empty(kind: int, draw_id: int) -> PrimitiveSetup:
    return PrimitiveSetup(
        kind,
        np.empty((0, 3), np.int64),
        np.empty(0, np.int64),
        np.empty(0, bool),
        np.empty((9, 0)),
        draw_id=draw_id,
    )


def slot_row(edges, bbox) -> tuple[tuple, int, int]:
    """One triangle's column of the raster table (``rasterize._raster_table``) from its
    three edges (a, b, c) and bbox (x0, y0, x1, y1), Python ints: (column, first row, rows)."""
    x0, y0, x1, y1 = bbox
    lo = []
    hi = []
    for a, b, c in edges:
        if a > 0:
            lo.append((b * ONE, b * HALF + c + a * HALF, a * ONE))
        elif a < 0:
            hi.append((b * ONE, b * HALF + c + a * HALF, -a * ONE))
        else:  # horizontal edge: rows with B*py + C >= 0 only
            bb, cc = b * ONE, b * HALF + c
            if bb > 0:
                y0 = max(y0, -(cc // bb))
            else:
                y1 = min(y1, cc // -bb)
    (b1, c1, d1), (b2, c2, d2) = lo[0], lo[-1]
    (b3, c3, d3), (b4, c4, d4) = hi[0], hi[-1]
    n = y1 - y0 + 1 if (x1 >= x0 and y1 >= y0) else 0
    return (b1, b2, b3, b4, c1, c2, c3, c4, d1, d2, d3, d4, x0, x1), y0, n


def raster_table_small(cols: list, ys: list, ns: list) -> tuple:
    """The cached form of ``_raster_table`` from ``slot_row`` results."""
    yn = np.array([ys, ns], np.int64)
    return np.array(cols, np.int64).T, yn[0], yn[1]


SMALL_SETUP = 4  # at most this many triangles: set up with Python scalars (_setup_small)


def polygon_offset(
    state: FixedFunctionState, depth_bits: int, enabled: bool | None = None
) -> tuple[float, float, float] | None:
    """(factor, r * units, clamp) of an enabled polygon offset (section 3.5.2), else None.
    ``enabled`` overrides POLYGON_OFFSET_FILL (WEBGL_polygon_mode's LINE mode uses
    POLYGON_OFFSET_LINE_WEBGL)."""
    if not (state.polygon_offset_fill if enabled is None else enabled):
        return None
    factor, units = state.polygon_offset
    return float(factor), depth_unit(depth_bits) * float(units), float(state.polygon_offset_clamp)


def clamp_offset(o, clamp: float):
    """EXT_polygon_offset_clamp: the offset o (scalar or array) limited to min(o, clamp)
    for clamp > 0, max(o, clamp) for clamp < 0; clamp 0 (or NaN) leaves it.  A NaN offset
    stays NaN (the comparisons are false), as in the kernel's form of the same test."""
    if clamp > 0.0:
        return np.where(o > clamp, clamp, o) if isinstance(o, np.ndarray) else (
            clamp if o > clamp else o)
    if clamp < 0.0:
        return np.where(o < clamp, clamp, o) if isinstance(o, np.ndarray) else (
            clamp if o < clamp else o)
    return o


def _setup_small(
    prims: PrimitiveBatch,
    win: WindowVertices,
    state: FixedFunctionState,
    rect: tuple[int, int, int, int],
    depth_bits: int,
    top_is_high_y: bool,
) -> PrimitiveSetup | None:
    """``setup_triangles`` for a few unclipped triangles with Python ints and floats: the
    same integer results and the same IEEE double operations in the same order (Python
    floats are doubles; ints are exact where int64 is), so the setup is identical, without
    the fixed cost of ~60 NumPy calls.  None when some primitive was clipped into pieces."""
    prim_l = prims.prim.tolist()
    if len(set(prim_l)) != len(prim_l):
        return None
    verts = prims.verts
    vl = verts.tolist()
    if win.fx.shape[0] <= 64:  # few vertices: index Python lists
        fx, fy, fz = win.fx.tolist(), win.fy.tolist(), win.z.tolist()
        xl = [[fx[v] for v in tv] for tv in vl]
        yl = [[fy[v] for v in tv] for tv in vl]
        zl = [[fz[v] for v in tv] for tv in vl]
    else:
        xl = win.fx.take(verts).tolist()
        yl = win.fy.take(verts).tolist()
        zl = win.z.take(verts).tolist()
    ccw_front = state.front_face == gl.CCW
    cull = state.cull_face if state.cull_face_enabled else None
    offset = polygon_offset(state, depth_bits)
    x0r, y0r, x1r, y1r = rect
    out_v, out_prim, out_front, out_p, out_e, out_b, out_r, out_yn = ([] for _ in range(8))
    for j, (v0, v1, v2) in enumerate(vl):
        (xa, xb, xc), (ya, yb, yc), (za, zb, zc) = xl[j], yl[j], zl[j]
        area = (xb - xa) * (yc - ya) - (xc - xa) * (yb - ya)
        if area == 0:
            continue
        front = (area > 0) == ccw_front
        if cull is not None and (front if cull == gl.FRONT else (cull != gl.BACK or not front)):
            continue  # FRONT_AND_BACK culls every polygon
        if area < 0:  # counter-clockwise: swap vertices 1 and 2
            v1, v2, xb, xc, yb, yc, zb, zc = v2, v1, xc, xb, yc, yb, zc, zb
            area = -area
        af = float(area)  # int64 numerators / float64 area, as NumPy divides them
        # edge k is opposite vertex k: (1 -> 2), (2 -> 0), (0 -> 1)
        e = []
        bary = []
        for k, (xs, ys, xe, ye) in enumerate(
            ((xb, yb, xc, yc), (xc, yc, xa, ya), (xa, ya, xb, yb))
        ):
            dx = xe - xs
            dy = ye - ys
            c = dy * xs - dx * ys
            owner = (dx < 0) if top_is_high_y else (dx > 0)
            top_left = dy < 0 or (dy == 0 and owner)
            e.append((-dy, dx, c if top_left else c - 1))
            if k:
                bary.append(((HALF * (dx - dy) + c) / af, (-ONE * dy) / af, (ONE * dx) / af))
        (p0, p1, p2), (p3, p4, p5) = bary
        dz1 = zb - za
        dz2 = zc - za
        p6 = za + dz1 * p0 + dz2 * p3
        p7 = dz1 * p1 + dz2 * p4
        p8 = dz1 * p2 + dz2 * p5
        if offset is not None:
            a7, a8 = abs(p7), abs(p8)
            m = a7 if (a7 >= a8 or a7 != a7) else a8  # np.maximum (NaN propagates)
            p6 += clamp_offset(m * offset[0] + offset[1], offset[2])
        xmin, xmax = min(xa, xb, xc), max(xa, xb, xc)
        ymin, ymax = min(ya, yb, yc), max(ya, yb, yc)
        box = (
            max(-((HALF - xmin) // ONE), x0r),
            max(-((HALF - ymin) // ONE), y0r),
            min((xmax - HALF) // ONE, x1r - 1),
            min((ymax - HALF) // ONE, y1r - 1),
        )
        col, y0, n = slot_row(e, box)  # the rasterizer's table (rasterize._raster_table)
        out_v.append((v0, v1, v2))
        out_prim.append(prim_l[j])
        out_front.append(front)
        out_p.append((p0, p1, p2, p3, p4, p5, p6, p7, p8))
        out_e.append((*e[0], *e[1], *e[2]))
        out_b.append(box)
        out_r.append(col)
        out_yn.append((y0, n))
    t = len(out_v)
    if t == 0:
        return _empty(KIND_TRIANGLE, prims.draw_id)
    # (t, k) arrays from lists of tuples, transposed where (k, t) is wanted (NumPy parses
    # deeper nested lists slowly)
    ptab = np.array(out_p, np.float64)  # (t, 9)
    yn = np.array(out_yn, np.int64).T
    edges = np.array(out_e, np.int64).reshape(t, 3, 3).transpose(1, 2, 0)
    setup = PrimitiveSetup(
        KIND_TRIANGLE,
        np.array(out_v, np.int64),
        prims.prim if t == len(vl) else np.array(out_prim, np.int64),
        np.array(out_front, bool),
        np.ascontiguousarray(ptab.T),
        edges=np.ascontiguousarray(edges),
        bbox=np.array(out_b, np.int64),
        draw_id=prims.draw_id,
    )
    cache = setup.cache
    cache.plane_table = ptab.reshape(t, 3, 3)
    cache.front_all_known = True
    cache.front_all = out_front[0] if len(set(out_front)) == 1 else None
    cache.raster = (np.array(out_r, np.int64).T, yn[0], yn[1])
    return setup


def _setup_compiled(prims, win, state, rect, depth_bits, top_is_high_y) -> PrimitiveSetup | None:
    """``setup_triangles`` through ``compiled.setup_triangles``; None when some primitive
    was clipped into pieces (their facing comes from the summed area: the NumPy path)."""
    from pywebgl.pipeline import compiled

    offset = polygon_offset(state, depth_bits)
    got = compiled.setup_triangles(
        prims.verts, prims.prim, win.fx, win.fy, win.z, state.front_face == gl.CCW,
        state.cull_face if state.cull_face_enabled else None, offset, rect, top_is_high_y,
        ONE, HALF,
    )  # fmt: skip
    if got is None:
        return None
    k, verts, prim, front, planes, edges, bbox, raster, ptab = got
    if k == 0:
        return _empty(KIND_TRIANGLE, prims.draw_id)
    setup = PrimitiveSetup(
        KIND_TRIANGLE, verts, prim, front, planes, edges=edges, bbox=bbox, draw_id=prims.draw_id
    )
    setup.cache.plane_table = ptab
    setup.cache.raster = raster
    return setup


def setup_triangles(
    prims: PrimitiveBatch,
    win: WindowVertices,
    state: FixedFunctionState,
    rect: tuple[int, int, int, int],
    depth_bits: int,
    top_is_high_y: bool = False,
    compiled: bool = False,
) -> PrimitiveSetup:
    """Facing, culling, orientation, edge functions, bounding boxes and planes.

    ``top_is_high_y`` says which horizontal edges own the pixel centres on them (module
    docstring; default: the low-y edge, like SwiftShader).  ``compiled``: unclipped
    triangles are set up by the Numba kernel of pipeline/compiled.py (identical results;
    the caller checked it is available).
    """
    if prims.verts.shape[0] == 0:
        return _empty(KIND_TRIANGLE, prims.draw_id)
    if compiled:
        got = _setup_compiled(prims, win, state, rect, depth_bits, top_is_high_y)
        if got is not None:
            return got
    if prims.verts.shape[0] <= SMALL_SETUP:
        small = _setup_small(prims, win, state, rect, depth_bits, top_is_high_y)
        if small is not None:
            return small
    # channel-major (3, t) arrays: every NumPy loop runs along the triangles
    V = np.ascontiguousarray(prims.verts.T)
    X = win.fx[V]
    Y = win.fy[V]
    area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0])
    prim = prims.prim
    # Facing belongs to the primitive: clipped sub-triangles share it (sum of their areas).
    if prim.shape[0] > 1 and (prim[1:] == prim[:-1]).any():
        first = np.flatnonzero(np.r_[True, prim[1:] != prim[:-1]])
        total = np.add.reduceat(area.astype(np.float64), first)
        total = np.repeat(total, np.diff(np.r_[first, prim.shape[0]]))
        ccw = total > 0
        keep = (area != 0) & ((area > 0) == ccw)
    else:  # one piece per primitive: its own area gives the facing
        ccw = area > 0
        keep = area != 0
    front = ccw if state.front_face == gl.CCW else ~ccw
    if state.cull_face_enabled:
        if state.cull_face == gl.FRONT:
            keep &= ~front
        elif state.cull_face == gl.BACK:
            keep &= front
        else:  # FRONT_AND_BACK culls every polygon (points and lines are unaffected)
            keep[:] = False
    if not keep.all():
        V, X, Y = V[:, keep], X[:, keep], Y[:, keep]
        area, prim, front = area[keep], prim[keep], front[keep]
    t = area.shape[0]
    if t == 0:
        return _empty(KIND_TRIANGLE, prims.draw_id)
    cw = area < 0
    if cw.any():  # make every triangle counter-clockwise: swap vertices 1 and 2
        for a in (V, X, Y):
            a[1], a[2] = np.where(cw, a[2], a[1]), np.where(cw, a[1], a[2])
        area = np.abs(area)
    # edge k is opposite vertex k: (1 -> 2), (2 -> 0), (0 -> 1)
    XA, YA = X.take(_NEXT, axis=0), Y.take(_NEXT, axis=0)
    dx = X.take(_PREV, axis=0) - XA
    dy = Y.take(_PREV, axis=0) - YA
    # E(X, Y) = dx*(Y - Ya) - dy*(X - Xa) = -dy*X + dx*Y + (dy*Xa - dx*Ya)
    c = dy * XA - dx * YA
    horizontal_owner = (dx < 0) if top_is_high_y else (dx > 0)
    top_left = (dy < 0) | ((dy == 0) & horizontal_owner)
    # E >= 1 on edges that do not own the centres on them
    edges = np.empty((3, 3, t), np.int64)  # (3 edges, a b c, t)
    np.negative(dy, out=edges[:, 0])
    edges[:, 1] = dx
    np.subtract(c, ~top_left, out=edges[:, 2])
    # barycentric b_k = E_k / area at the centre of pixel (px, py), for k = 1, 2
    af = area.astype(np.float64)
    planes = np.empty((9, t))
    planes[0:6:3] = (HALF * (dx[1:] - dy[1:]) + c[1:]) / af
    planes[1:6:3] = (-ONE * dy[1:]) / af
    planes[2:6:3] = (ONE * dx[1:]) / af
    z = win.z[V]
    dz1 = z[1] - z[0]
    dz2 = z[2] - z[0]
    planes[6] = z[0] + dz1 * planes[0] + dz2 * planes[3]
    planes[7] = dz1 * planes[1] + dz2 * planes[4]
    planes[8] = dz1 * planes[2] + dz2 * planes[5]
    offset = polygon_offset(state, depth_bits)
    if offset is not None:  # r * units: r is the depth buffer's minimum resolvable difference
        m = np.maximum(np.abs(planes[7]), np.abs(planes[8]))
        planes[6] += clamp_offset(m * offset[0] + offset[1], offset[2])
    # three-way minimum/maximum as two ufunc calls each (reductions over a length-3 axis
    # cost more per call for the few triangles of small draws)
    bbox = _clamped_bbox(
        np.minimum(np.minimum(X[0], X[1]), X[2]),
        np.minimum(np.minimum(Y[0], Y[1]), Y[2]),
        np.maximum(np.maximum(X[0], X[1]), X[2]),
        np.maximum(np.maximum(Y[0], Y[1]), Y[2]),
        rect,
    )
    return PrimitiveSetup(
        KIND_TRIANGLE, V.T, prim, front, planes, edges=edges, bbox=bbox, draw_id=prims.draw_id
    )


def setup_lines(
    prims: PrimitiveBatch, win: WindowVertices, rect: tuple[int, int, int, int]
) -> PrimitiveSetup:
    """Lines: t along the segment is the interpolation parameter (ES 2.0.25 section 3.4.1)."""
    v = prims.verts
    if v.shape[0] == 0:
        return _empty(KIND_LINE, prims.draw_id)
    x = win.fx[v] / ONE
    y = win.fy[v] / ONE
    dx = x[:, 1] - x[:, 0]
    dy = y[:, 1] - y[:, 0]
    l2 = dx * dx + dy * dy
    keep = l2 > 0
    v, x, y, dx, dy, l2 = v[keep], x[keep], y[keep], dx[keep], dy[keep], l2[keep]
    prim = prims.prim[keep]
    t = v.shape[0]
    planes = np.zeros((9, t))
    # t(px, py) = ((px + 0.5 - x0) dx + (py + 0.5 - y0) dy) / |d|^2
    planes[0] = ((0.5 - x[:, 0]) * dx + (0.5 - y[:, 0]) * dy) / l2
    planes[1] = dx / l2
    planes[2] = dy / l2
    z = win.z[v]
    dz = z[:, 1] - z[:, 0]
    planes[6] = z[:, 0] + dz * planes[0]
    planes[7] = dz * planes[1]
    planes[8] = dz * planes[2]
    verts = columns([v[:, 0], v[:, 1], v[:, 1]])
    ends = columns([x[:, 0], y[:, 0], x[:, 1], y[:, 1]])
    return PrimitiveSetup(
        KIND_LINE, verts, prim, np.ones(t, bool), planes, line_ends=ends, draw_id=prims.draw_id
    )


def setup_points(
    prims: PrimitiveBatch,
    vb: VertexBatch,
    win: WindowVertices,
    rect: tuple[int, int, int, int],
) -> PrimitiveSetup:
    """Points: a square of side gl_PointSize (clamped) centred on the vertex (section 3.3)."""
    v = prims.verts[:, 0]
    t = v.shape[0]
    if t == 0:
        return _empty(KIND_POINT, prims.draw_id)
    lo, hi = ALIASED_POINT_SIZE_RANGE
    size = np.ones(t) if vb.point_size is None else vb.point_size[v].astype(np.float64)
    size = np.clip(np.nan_to_num(size, nan=lo), lo, hi)
    cx = win.fx[v] / ONE
    cy = win.fy[v] / ONE
    half = size * 0.5
    x0, y0, x1, y1 = rect
    # The square's edges are computed from the unsnapped centre and each edge is snapped to
    # 1/ONE pixel (as SwiftShader does; differential scene points_fractional_sizes); the
    # low-x and low-y edges own centres on them (the triangle rule): px + 0.5 in [lo, hi).
    wx, wy = win.x[v], win.y[v]
    lox, hix = np.rint((wx - half) * ONE), np.rint((wx + half) * ONE)
    loy, hiy = np.rint((wy - half) * ONE), np.rint((wy + half) * ONE)
    px0 = np.maximum(np.ceil((lox - HALF) / ONE), x0)
    px1 = np.minimum(np.ceil((hix - HALF) / ONE) - 1, x1 - 1)
    py0 = np.maximum(np.ceil((loy - HALF) / ONE), y0)
    py1 = np.minimum(np.ceil((hiy - HALF) / ONE) - 1, y1 - 1)
    bbox = columns([px0, py0, px1, py1], np.int64)
    planes = np.zeros((9, t))
    planes[6] = win.z[v]
    verts = columns([v, v, v])
    return PrimitiveSetup(
        KIND_POINT,
        verts,
        prims.prim,
        np.ones(t, bool),
        planes,
        bbox=bbox,
        point_center=columns([cx, cy]),
        point_size=size,
        draw_id=prims.draw_id,
    )
