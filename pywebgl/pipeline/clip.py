"""Stage 4: clipping in homogeneous clip space (OpenGL ES 2.0.25 section 2.13).

* Points survive when the vertex lies inside the near/far planes (-w <= z <= w, w > 0) and
  the guard band; the viewport/scissor rectangle clips wide points at the sides
  (``clip_points``).
* Triangles are clipped (Sutherland-Hodgman, vectorised over all triangles that need it)
  against the whole view volume (``VOLUME_PLANES``), the way Chromium's SwiftShader does
  it: every triangle with a vertex outside is clipped against near, far,
  x = -w, x = +w, y = -w, y = +w in that order, a new vertex is a + t (b - a) with
  t = d_a / (d_a - d_b) from the edge's inside endpoint a, and the new vertices are snapped
  like any other (differential scene clip_sides_coverage: the snapped edges of clipped
  pieces decide coverage near the clip lines).
* Lines are clipped (Liang-Barsky) against the near and far planes always, and against the
  side planes of a *guard band* ``GUARD_BAND_PIXELS`` beyond the window origin: geometry
  inside the guard band is never side-clipped (the rasterizer limits fragments to the
  viewport instead), geometry reaching beyond it is clipped so that snapped fixed-point
  window coordinates stay small enough for exact int64 edge functions.
* Near + far clipping leaves w >= 0; a vertex with w <= 0 always goes through the clipper.
* A new vertex on an edge is always computed from the edge's *inside* endpoint, so two
  triangles sharing a clipped edge get bit-identical new vertices (watertight).
* Sub-triangles of one clipped polygon (a fan) keep the primitive's ``prim`` id and the
  output is sorted by ``prim`` so later stages keep submission order.
"""

from __future__ import annotations

import numpy as np

from pywebgl.pipeline.batches import PrimitiveBatch, VertexBatch, columns

GUARD_BAND_PIXELS = 1 << 14  # |window x|, |window y| beyond this get side-clipped
_MAX_POLY = 9  # 3 + one vertex per plane


_PLANES: dict[tuple, np.ndarray] = {}


def clip_planes(viewport: tuple[int, int, int, int]) -> np.ndarray:
    """(6, 4) plane vectors P with inside <=> P . (x, y, z, w) >= 0: near, far, 4 guard sides.

    Cached per viewport (read-only): every draw asks for them."""
    key = tuple(viewport)
    planes = _PLANES.get(key)
    if planes is None:
        planes = _clip_planes(key)
        planes.flags.writeable = False
        if len(_PLANES) >= 64:
            _PLANES.clear()
        _PLANES[key] = planes
    return planes


def _clip_planes(viewport: tuple[int, int, int, int]) -> np.ndarray:
    vx, vy, vw, vh = (float(v) for v in viewport)
    g = float(GUARD_BAND_PIXELS)
    lo_x = (-g - vx) * 2.0 / vw - 1.0
    hi_x = (g - vx) * 2.0 / vw - 1.0
    lo_y = (-g - vy) * 2.0 / vh - 1.0
    hi_y = (g - vy) * 2.0 / vh - 1.0
    return np.array(
        [
            [0.0, 0.0, 1.0, 1.0],  # near: z >= -w
            [0.0, 0.0, -1.0, 1.0],  # far: z <= w
            [1.0, 0.0, 0.0, -lo_x],
            [-1.0, 0.0, 0.0, hi_x],
            [0.0, 1.0, 0.0, -lo_y],
            [0.0, -1.0, 0.0, hi_y],
        ]
    )


# the view volume -w <= x, y, z <= w: near, far, left, right, bottom, top (clip_triangles
# clips against these in this order, as SwiftShader does)
_VOLUME = np.array(
    [
        [0.0, 0.0, 1.0, 1.0],
        [0.0, 0.0, -1.0, 1.0],
        [1.0, 0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0, 1.0],
        [0.0, 1.0, 0.0, 1.0],
        [0.0, -1.0, 0.0, 1.0],
    ]
)
VOLUME_PLANES = _VOLUME


def clip_points(
    vb: VertexBatch, prims: PrimitiveBatch, planes: np.ndarray | None = None
) -> PrimitiveBatch:
    """Keep points whose centre is inside the near/far planes (and ``planes``, if given).

    ES 2.0.25 section 2.13 discards a point whose vertex is outside the view volume, but
    WebGL conformance (conformance/rendering/clipping-wide-points.html) and Chromium draw
    the visible part of a wide point whose centre is beyond a side plane: side clipping of
    points is left to the viewport/scissor rectangle at rasterization.  ``planes`` (the
    guard band of ``clip_planes``) only drops points far enough out to overflow the
    fixed-point window coordinates; no point of size <= 1023 there reaches the window.
    """
    pos = vb.position[prims.verts[:, 0]]
    vol = _VOLUME[:2] if planes is None else planes
    keep = ((pos @ vol.T) >= 0.0).all(axis=1) & (pos[:, 3] > 0.0)  # NaN compares False
    return PrimitiveBatch(prims.kind, prims.verts[keep], prims.prim[keep], prims.draw_id)


def _append_vertices(vb: VertexBatch, pos: np.ndarray, vary: np.ndarray) -> tuple[VertexBatch, int]:
    base = vb.position.shape[0]
    if pos.shape[0] == 0:
        return vb, base
    psize = vb.point_size
    if psize is not None:
        psize = np.concatenate([psize, np.ones(pos.shape[0], np.float32)])
    return (
        VertexBatch(
            np.concatenate([vb.position, pos]),
            np.concatenate([vb.varyings, vary.astype(np.float32)]),
            psize,
            vb.elements,
            vb.draw_id,
            vb.instances,
        ),
        base,
    )


def outcodes(pos: np.ndarray, planes: np.ndarray) -> np.ndarray:
    """Per vertex, bit j set when outside plane j; bit 6 when w <= 0 (always clipped)."""
    bits = np.int64(1) << np.arange(planes.shape[0] + 1, dtype=np.int64)
    out = np.empty((pos.shape[0], planes.shape[0] + 1), bool)
    np.less(pos @ planes.T, 0.0, out=out[:, :-1])
    np.less_equal(pos[:, 3], 0.0, out=out[:, -1])
    return out @ bits


def drop_non_finite(vb: VertexBatch, prims: PrimitiveBatch) -> PrimitiveBatch:
    """Primitives with a NaN/inf clip coordinate are dropped (their result is undefined)."""
    finite = np.isfinite(vb.position).all(axis=1)
    if finite.all():
        return prims
    keep = finite[prims.verts].all(axis=1)
    return PrimitiveBatch(prims.kind, prims.verts[keep], prims.prim[keep], prims.draw_id)


def clip_lines(
    vb: VertexBatch, prims: PrimitiveBatch, planes: np.ndarray
) -> tuple[VertexBatch, PrimitiveBatch]:
    """Liang-Barsky clipping of every line against ``planes``."""
    prims = drop_non_finite(vb, prims)
    v = prims.verts
    if v.shape[0] == 0:
        return vb, prims
    d = vb.position @ planes.T  # (n, 6)
    d0 = d[v[:, 0]]
    d1 = d[v[:, 1]]
    inside = (d0 >= 0).all(axis=1) & (d1 >= 0).all(axis=1)
    inside &= (vb.position[v[:, 0], 3] > 0) & (vb.position[v[:, 1], 3] > 0)
    if inside.all():
        return vb, prims
    with np.errstate(divide="ignore", invalid="ignore"):
        t = d0 / (d0 - d1)
    t0 = np.where(d0 < 0, t, 0.0).max(axis=1)
    t1 = np.where(d1 < 0, t, 1.0).min(axis=1)
    reject = ((d0 < 0) & (d1 < 0)).any(axis=1) | ~(t0 < t1)
    keep = inside | ~reject
    need = ~inside & keep
    idx = np.flatnonzero(need)
    p0 = vb.position[v[idx, 0]]
    p1 = vb.position[v[idx, 1]]
    a0 = vb.varyings[v[idx, 0]].astype(np.float64)
    a1 = vb.varyings[v[idx, 1]].astype(np.float64)
    s0 = t0[idx][:, None]
    s1 = t1[idx][:, None]
    pos = np.concatenate([p0 + s0 * (p1 - p0), p0 + s1 * (p1 - p0)])
    vary = np.concatenate([a0 + s0 * (a1 - a0), a0 + s1 * (a1 - a0)])
    k = idx.shape[0]
    # an endpoint left at w = 0 (only possible at x = y = z = 0) is degenerate: drop the line
    keep[idx] &= (pos[:k, 3] > 0) & (pos[k:, 3] > 0)
    vb, base = _append_vertices(vb, pos, vary)
    verts = v.copy()
    verts[idx, 0] = base + np.arange(k)
    verts[idx, 1] = base + k + np.arange(k)
    return vb, PrimitiveBatch(prims.kind, verts[keep], prims.prim[keep], prims.draw_id)


def _inside_volume(rows: list) -> bool:
    """Every vertex finite with w > 0 and -w <= x, y, z <= w: the view-volume test
    P . v >= 0 (the zero terms of P . v are exact and rounding keeps the sign of x + w)."""
    inf = float("inf")
    for x, y, z, w in rows:
        if not (0.0 < w < inf and -w <= x <= w and -w <= y <= w and -w <= z <= w):
            return False
    return True


def clip_triangles(
    vb: VertexBatch,
    prims: PrimitiveBatch,
    planes: np.ndarray,
    viewport: tuple[int, int, int, int] | None = None,
    depth_range: tuple[float, float] = (0.0, 1.0),
) -> tuple[VertexBatch, PrimitiveBatch]:
    """Clip triangles against ``planes``; trivially accept/reject first, then clip the rest.

    With ``viewport``, the pieces of a triangle interpolate exactly as the unclipped
    triangle would (``_reinterpolate``): clipping then changes only which pixels are
    covered, as in SwiftShader, whose interpolation planes come from the original triangle
    (the lesson references agree better this way).
    """
    pos = vb.position
    if planes is _VOLUME and 0 < pos.shape[0] <= 16:  # a few vertices: Python floats
        if _inside_volume(pos.tolist()):
            return vb, prims
    elif pos.shape[0] and np.isfinite(pos).all():  # the common case in few calls: all inside
        if (pos @ planes.T).min() >= 0.0 and pos[:, 3].min() > 0.0:
            return vb, prims
    prims = drop_non_finite(vb, prims)
    v = prims.verts
    if v.shape[0] == 0:
        return vb, prims
    pos = vb.position
    code = outcodes(pos, planes)
    c0, c1, c2 = (code.take(v[:, k]) for k in range(3))
    all_in = (c0 | c1 | c2) == 0
    if all_in.all():
        return vb, prims
    reject = (c0 & c1 & c2) != 0  # all three vertices outside one plane
    need = ~all_in & ~reject
    keep_plain = all_in
    idx = np.flatnonzero(need)
    if idx.shape[0] == 0:
        return vb, PrimitiveBatch(prims.kind, v[keep_plain], prims.prim[keep_plain], prims.draw_id)

    k = idx.shape[0]
    nv = vb.varyings.shape[1]
    dim = 4 + nv
    # float64: SwiftShader clips in float32, but float64 reproduces clip_sides_coverage as
    # well and stays watertight for huge coordinates (float32 new vertices of a 1e6 quad
    # land pixels away from the clip line)
    poly = np.zeros((k, _MAX_POLY, dim))
    poly[:, :3, :4] = pos[v[idx]]
    poly[:, :3, 4:] = vb.varyings[v[idx]]
    count = np.full(k, 3, dtype=np.int64)
    slots = np.arange(_MAX_POLY)
    guard = None
    if viewport is not None and planes.shape[0] == 6:
        # a triangle with a vertex at w <= 0 keeps the guard band at the sides: its pieces
        # cannot be re-interpolated (no window position), and the lesson references agree
        # better with fewer of them
        behind = (pos[v[idx], 3] <= 0).any(axis=1)
        if behind.any():
            guard = (behind, clip_planes(viewport))
    for j in range(planes.shape[0]):
        dist = poly[:, :, :4] @ planes[j]  # (k, M)
        if guard is not None and j >= 2:
            gd = poly[guard[0], :, :4] @ guard[1][j]
            dist[guard[0]] = gd
        valid = slots[None, :] < count[:, None]
        if ((dist >= 0) | ~valid).all():
            continue
        nxt = np.where(slots[None, :] + 1 < count[:, None], slots[None, :] + 1, 0)
        rows = np.arange(k)[:, None]
        dn = dist[rows, nxt]
        ins = dist >= 0
        insn = dn >= 0
        emit_v = ins & valid
        emit_x = (ins != insn) & valid
        n_out = emit_v.astype(np.int64) + emit_x
        start = np.cumsum(n_out, axis=1) - n_out
        new = np.zeros_like(poly)
        r, c = np.nonzero(emit_v)
        new[r, start[r, c]] = poly[r, c]
        r, c = np.nonzero(emit_x)
        cn = nxt[r, c]
        a_in = ins[r, c]
        # interpolate from the inside endpoint of the edge (watertight shared edges)
        src = np.where(a_in, c, cn)
        dst = np.where(a_in, cn, c)
        ds = dist[r, src]
        dd = dist[r, dst]
        t = (ds / (ds - dd))[:, None]
        vs = poly[r, src]
        new[r, start[r, c] + emit_v[r, c]] = vs + t * (poly[r, dst] - vs)
        poly = new
        count = n_out.sum(axis=1)
    # polygons -> fan triangles (0, j, j+1)
    ok = count >= 3
    ok &= ~((poly[:, :, 3] <= 0) & (slots[None, :] < count[:, None])).any(axis=1)
    poly, count, src_prim = poly[ok], count[ok], prims.prim[idx[ok]]
    flat_valid = slots[None, :] < count[:, None]
    new_pos = poly[:, :, :4][flat_valid]
    new_vary = poly[:, :, 4:][flat_valid]
    new_pos = new_pos.astype(np.float64)
    if viewport is not None and new_pos.shape[0]:
        src = v[idx[ok]]  # (P, 3) rows of each polygon's original triangle
        new_pos, new_vary = _reinterpolate(
            vb, np.repeat(src, count, axis=0), new_pos, new_vary, viewport, depth_range
        )
    vb, base = _append_vertices(vb, new_pos, new_vary)
    first = base + np.cumsum(count) - count  # row of each polygon's vertex 0
    ntri = count - 2
    tp = np.repeat(np.arange(poly.shape[0]), ntri)
    j = np.arange(int(ntri.sum())) - np.repeat(np.cumsum(ntri) - ntri, ntri) + 1
    f = first[tp]
    fan = columns([f, f + j, f + j + 1])
    verts = np.concatenate([v[keep_plain], fan])
    prim = np.concatenate([prims.prim[keep_plain], src_prim[tp]])
    order = np.argsort(prim, kind="stable")
    return vb, PrimitiveBatch(prims.kind, verts[order], prim[order], prims.draw_id)


def _reinterpolate(
    vb: VertexBatch,
    src: np.ndarray,
    pos: np.ndarray,
    vary: np.ndarray,
    viewport: tuple[int, int, int, int],
    depth_range: tuple[float, float],
) -> tuple[np.ndarray, np.ndarray]:
    """New vertices (``pos``, ``vary``) of pieces of the triangles ``src`` (m, 3): replace
    their 1/w, window z and varyings by the original triangle's perspective-correct values
    at the new vertex's *snapped* window position (ES 2.0.25 eq. 3.8 with the barycentrics of
    the original's snapped vertices, as setup_triangles computes them), so each piece's
    planes equal the original triangle's.  Triangles with a vertex at w <= 0 (no window
    position) keep the clipper's values.  x/y stay where snapping puts them."""
    from pywebgl.pipeline.setup import ONE, to_window  # local: setup never imports clip

    ok = (vb.position[src, 3] > 0).all(axis=1)
    if not ok.any():
        return pos, vary
    n, f = (float(d) for d in depth_range)
    rows, loc = np.unique(src, return_inverse=True)  # only the originals of clipped pieces
    loc = loc.reshape(src.shape)
    ow = to_window(vb.position[rows], viewport, depth_range)
    nw = to_window(pos, viewport, depth_range)
    X = ow.fx[loc].astype(np.float64)  # (m, 3) snapped originals
    Y = ow.fy[loc].astype(np.float64)
    px, py = nw.fx.astype(np.float64), nw.fy.astype(np.float64)
    area = (X[:, 1] - X[:, 0]) * (Y[:, 2] - Y[:, 0]) - (X[:, 2] - X[:, 0]) * (Y[:, 1] - Y[:, 0])
    ok &= area != 0
    a = np.where(ok, area, 1.0)
    b1 = ((px - X[:, 0]) * (Y[:, 2] - Y[:, 0]) - (X[:, 2] - X[:, 0]) * (py - Y[:, 0])) / a
    b2 = ((X[:, 1] - X[:, 0]) * (py - Y[:, 0]) - (px - X[:, 0]) * (Y[:, 1] - Y[:, 0])) / a
    b = np.stack([1.0 - b1 - b2, b1, b2], axis=1)  # (m, 3) screen-space barycentrics
    iw_k = ow.inv_w[loc]
    iw = (b * iw_k).sum(axis=1)
    ok &= iw > 0
    sel = np.flatnonzero(ok)
    if sel.shape[0] == 0:
        return pos, vary
    b, iw, iw_k, s = b[sel], iw[sel], iw_k[sel], src[sel]
    zw = (b * ow.z[loc[sel]]).sum(axis=1)
    wb = b * iw_k / iw[:, None]  # perspective-correct weights
    new_vary = vary.copy()
    new_vary[sel] = np.einsum("mk,mkv->mv", wb, vb.varyings[s].astype(np.float64))
    vx, vy, vw, vh = (float(v) for v in viewport)
    w = 1.0 / iw
    xn = (nw.fx[sel] / ONE - vx) * (2.0 / vw) - 1.0
    yn = (nw.fy[sel] / ONE - vy) * (2.0 / vh) - 1.0
    zn = (zw - (n + f) * 0.5) / ((f - n) * 0.5) if f != n else np.zeros_like(zw)
    new_pos = pos.copy()
    new_pos[sel] = np.stack([xn * w, yn * w, zn * w, w], axis=1)
    return new_pos, new_vary
