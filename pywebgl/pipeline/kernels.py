"""The Numba kernels behind ``pipeline/compiled.py`` (imported only through its
``build()``, so that Numba stays optional).  Module-level functions, so that Numba's disk
cache (``cache=True``) finds them again in the next process; see compiled.py for what each
kernel is for and how it is tested.  Every kernel evaluates the same integer and IEEE
operations in the same order as the NumPy code its docstring names."""

from __future__ import annotations

import numpy as np
from numba import njit

_OPTS = {"cache": True, "nogil": True, "error_model": "numpy", "boundscheck": False}


@njit(**_OPTS)
def _span(T, t, py):
    """Row ``py`` of triangle ``t``: (first, last) covered column (rasterize._spans: the
    same floor divisions; NumPy's integer division by zero gives 0)."""
    q0 = (T[0, t] * py + T[4, t]) // T[8, t] if T[8, t] != 0 else 0
    q1 = (T[1, t] * py + T[5, t]) // T[9, t] if T[9, t] != 0 else 0
    q2 = (T[2, t] * py + T[6, t]) // T[10, t] if T[10, t] != 0 else 0
    q3 = (T[3, t] * py + T[7, t]) // T[11, t] if T[11, t] != 0 else 0
    return max(-min(q0, q1), T[12, t]), min(min(q2, q3), T[13, t])


@njit(**_OPTS)
def _clamp01(z):
    """np.minimum(np.maximum(z, 0.0), 1.0): NaN kept, +0.0 for both zeros."""
    if z < 0.0:
        z = 0.0
    elif z == 0.0:
        z = 0.0
    if z > 1.0:
        z = 1.0
    return z


@njit(**_OPTS)
def _stored_key(depth, depth_i32, p, fkeys, max64):
    """framebuffer.stored_depth_keys of pixel ``p``."""
    if fkeys:
        return np.int64(depth_i32[p])
    s = np.float64(depth[p]) * max64
    if s != s:
        return np.int64(-9223372036854775807 - 1)
    return np.int64(np.rint(s))


@njit(**_OPTS)
def _passes(test, a, b):
    """fragment_ops.compare for the resolve-first funcs (1 LESS .. 4 GEQUAL)."""
    if test == 1:
        return a < b
    if test == 2:
        return a <= b
    if test == 3:
        return a > b
    return a >= b


@njit(**_OPTS)
def _span_z(zbuf, n, lo, zc, zx, yterm):
    """Window z of a span's ``n`` pixels from column ``lo`` into ``zbuf``: interpolate._plane_z,
    (c0 + cx*px) + cy*py in float64 (``yterm`` = cy*py), clamped (``_clamp01``), as float32."""
    for k in range(n):
        zbuf[k] = np.float32(_clamp01((zc + zx * np.float64(lo + k)) + yterm))


@njit(**_OPTS)
def _span_keys(zbuf, zbits, n, fkeys, max32, keys):
    """framebuffer.quantize_depth of a span's ``n`` float32 window z values ``zbuf`` (from
    ``_span_z``; ``zbits`` their int32 view) into ``keys``: unorm keys rint(z * max32) in
    float32, half to even, NaN -> INT64_MIN as NumPy's cast gives on x86; ``fkeys`` (24-bit,
    float32 storage): the float32 bit pattern, NaN -> 0.  A pass of its own (no branches on
    the span's pixels) so that it vectorises."""
    for k in range(n):
        f = zbuf[k]
        if fkeys:
            keys[k] = np.int64(zbits[k]) if f == f else np.int64(0)
        else:
            g = f * max32
            keys[k] = np.int64(np.rint(g)) if g == g else np.int64(-9223372036854775807 - 1)


@njit(**_OPTS)
def resolve_triangles(T, ys, n, zp, width, scratch, depth, depth_i32, test, fkeys,
                      max32, max64, flip, top, prim_bits, zmode, disjoint,
                      rmin, rmax):  # fmt: skip
    """Per-pixel minimum keys of triangles 0..t-1 into ``scratch`` (flat int64, KEY_MAX
    where empty): the key of interpolate.plane_z_sort_keys, (zk << prim_bits) | order
    in wrapping int64 arithmetic, zk = the span's key (_span_z, _span_keys) (or flip - zk),
    order = tri (or top - tri).  ``zmode`` 0: key = top - tri, no z (the "last" mode).
    ``test`` > 0: a fragment failing the depth test against ``depth`` is dropped before
    the minimum; SoftwareRenderer tests the winner instead, which is equivalent because
    the test is monotone in the key (the winner passes iff some fragment passes).
    Each span widens its row's extent [rmin[y], rmax[y]] (what ``collect_winners`` scans).
    A span is keyed in passes over contiguous buffers (z, keys, then the minimum), which
    vectorise.  Returns the number of fragments covered."""
    total = 0
    zbuf = np.empty(width + 1, np.float32)
    zbits = zbuf.view(np.int32)
    keys = np.empty(width + 1, np.int64)
    for t in range(ys.shape[0]):
        zc, zx, zy = zp[t, 0], zp[t, 1], zp[t, 2]
        order = t if top < 0 else top - t
        for r in range(n[t]):
            py = ys[t] + r
            lo, hi = _span(T, t, py)
            if hi < lo:
                continue
            cnt = hi - lo + 1
            total += cnt
            if lo < rmin[py]:
                rmin[py] = lo
            if hi > rmax[py]:
                rmax[py] = hi
            base = py * width + lo
            if zmode == 0:
                for k in range(cnt):
                    if disjoint or order < scratch[base + k]:
                        scratch[base + k] = order
                continue
            _span_z(zbuf, cnt, lo, zc, zx, zy * np.float64(py))
            _span_keys(zbuf, zbits, cnt, fkeys, max32, keys)
            for k in range(cnt):
                zk = keys[k]
                if flip >= 0:
                    zk = flip - zk
                key = (zk << prim_bits) | order
                ok = True
                if test > 0:
                    zu = key >> prim_bits  # what the NumPy path tests: from the key
                    if flip >= 0:
                        zu = flip - zu
                    ok = _passes(test, zu, _stored_key(depth, depth_i32, base + k, fkeys,
                                                       max64))  # fmt: skip
                if ok and (disjoint or key < scratch[base + k]):
                    scratch[base + k] = key
    return total


@njit(**_OPTS)
def emit_triangles(T, ys, n, zp, width, depth, depth_i32, test, fkeys, max32, max64,
                   zmode):  # fmt: skip
    """The fragments of disjoint triangles (no pixel covered twice: each is its pixel's
    winner) that pass the depth test, in rasterizer order: (pix, tri, zq, px, py,
    covered count).  As SoftwareRenderer._resolved_direct: zq = the unshifted key
    (_span_z, _span_keys), tested against the buffer as it is."""
    total = 0
    for t in range(ys.shape[0]):
        for r in range(n[t]):
            lo, hi = _span(T, t, ys[t] + r)
            if hi >= lo:
                total += hi - lo + 1
    pix = np.empty(total, np.int64)
    tri = np.empty(total, np.int64)
    zq = np.empty(total, np.int64)
    xs = np.empty(total, np.int64)
    yv = np.empty(total, np.int64)
    zbuf = np.empty(width + 1, np.float32)
    zbits = zbuf.view(np.int32)
    keys = np.zeros(width + 1, np.int64)  # stays 0 without z (zmode 0)
    m = 0
    for t in range(ys.shape[0]):
        zc, zx, zy = zp[t, 0], zp[t, 1], zp[t, 2]
        for r in range(n[t]):
            py = ys[t] + r
            lo, hi = _span(T, t, py)
            if hi < lo:
                continue
            row = py * width
            if zmode != 0:
                _span_z(zbuf, hi - lo + 1, lo, zc, zx, zy * np.float64(py))
                _span_keys(zbuf, zbits, hi - lo + 1, fkeys, max32, keys)
            for px in range(lo, hi + 1):
                p = row + px
                zk = keys[px - lo]
                if test > 0 and not _passes(
                    test, zk, _stored_key(depth, depth_i32, p, fkeys, max64)
                ):
                    continue
                pix[m] = p
                tri[m] = t
                zq[m] = zk
                xs[m] = px
                yv[m] = py
                m += 1
    return pix[:m], tri[:m], zq[:m], xs[:m], yv[:m], total


@njit(**_OPTS)
def collect_winners(scratch, width, y0, y1, rmin, rmax, prim_bits, flip, top):
    """The winners in the row extents [rmin[y], rmax[y]] of rows y0..y1 (what
    ``resolve_triangles`` reached), in pixel order: flat pixel, primitive (``key & mask``, or
    ``top - that`` when top >= 0), unflipped depth key, x, y; their scratch entries are reset
    to KEY_MAX and the extents emptied.  (The NumPy path: flatnonzero over the rows, take,
    shift, mask.)"""
    mask = (np.int64(1) << prim_bits) - 1
    kmax = np.int64(9223372036854775807)
    cap = 0
    for y in range(y0, y1 + 1):
        if rmax[y] >= rmin[y]:
            cap += rmax[y] - rmin[y] + 1
    pix = np.empty(cap, np.int64)
    tri = np.empty(cap, np.int64)
    zq = np.empty(cap, np.int64)
    xs = np.empty(cap, np.int64)
    yv = np.empty(cap, np.int64)
    m = 0
    for y in range(y0, y1 + 1):
        row = y * width
        for x in range(rmin[y], rmax[y] + 1):
            k = scratch[row + x]
            if k == kmax:
                continue
            scratch[row + x] = kmax
            low = k & mask
            pix[m] = row + x
            tri[m] = low if top < 0 else top - low
            z = k >> prim_bits
            zq[m] = flip - z if flip >= 0 else z
            xs[m] = x
            yv[m] = y
            m += 1
        rmin[y] = 9223372036854775807
        rmax[y] = -1
    return pix[:m], tri[:m], zq[:m], xs[:m], yv[:m]


@njit(**_OPTS)
def winner_quads(sc, height, width, x0, y0, x1, y1, prim_bits, flip, top, with_z):
    """SoftwareRenderer._resolved_quads from the per-pixel winner image ``sc`` (flat,
    KEY_MAX where empty): for every 2x2 block (x0, y0 even; x1, y1 odd, inclusive) one
    quad per distinct winning primitive, its lanes (x, y), (x+1, y), (x, y+1),
    (x+1, y+1) covered where that primitive won; keys decoded as ``collect_winners``;
    pixels past the framebuffer count as empty.  The block region of ``sc`` is reset.
    Quads come block by block (NumPy orders them by primitive: lanes are shaded
    independently and covered lanes are distinct pixels, so the order changes no
    result).  Returns lane arrays (tri, px, py, covered, zq) of 4 * quads."""
    mask = (np.int64(1) << prim_bits) - 1
    kmax = np.int64(9223372036854775807)
    nb = ((x1 - x0 + 1) >> 1) * ((y1 - y0 + 1) >> 1)
    cap = 16 * nb
    tri = np.empty(cap, np.int64)
    xs = np.empty(cap, np.int64)
    yv = np.empty(cap, np.int64)
    cov = np.empty(cap, np.bool_)
    zq = np.empty(cap if with_z else 0, np.int64)
    keys = np.empty(4, np.int64)
    ts = np.empty(4, np.int64)
    m = 0
    for by in range(y0, y1 + 1, 2):
        for bx in range(x0, x1 + 1, 2):
            any_ = False
            for j in range(4):
                x = bx + (j & 1)
                y = by + (j >> 1)
                k = kmax
                if x < width and y < height:
                    p = y * width + x
                    k = sc[p]
                    sc[p] = kmax
                keys[j] = k
                if k == kmax:
                    ts[j] = -1
                else:
                    low = k & mask
                    ts[j] = low if top < 0 else top - low
                    any_ = True
            if not any_:
                continue
            for j in range(4):
                t = ts[j]
                if t < 0 or (j > 0 and ts[0] == t) or (j > 1 and ts[1] == t) or (
                        j > 2 and ts[2] == t):  # fmt: skip
                    continue
                for lane in range(4):
                    tri[m] = t
                    xs[m] = bx + (lane & 1)
                    yv[m] = by + (lane >> 1)
                    cov[m] = ts[lane] == t
                    if with_z:
                        z = keys[lane] >> prim_bits
                        zq[m] = flip - z if flip >= 0 else z
                    m += 1
    return tri[:m], xs[:m], yv[:m], cov[:m], zq[:m] if with_z else zq


@njit(**_OPTS)
def interpolate_triangles(tri, px, py, pt, iw, v0, d, need_z, need_fc, front_src,
                          z, fc, vary, front):  # fmt: skip
    """interpolate.build_fragments for triangle lanes (ES 2.0.25 eq. 3.8), the same
    operations in the same order: float64 planes b1, b2, z as (c0 + cx*px) + cy*py; z
    clamped to [0, 1] (NaN kept); 1/w = (((1 - b1) - b2)*iw0 + b1*iw1) + b2*iw2;
    l_k = float32((b_k*iw_k) / (1/w)); varyings (v0 + l1*e1) + l2*e2 in float32;
    gl_FragCoord (x + .5, y + .5, z, 1/w) rounded to float32.  ``front`` is filled when
    it has lanes (primitives of both facings)."""
    nv = v0.shape[1]
    for i in range(tri.shape[0]):
        t = tri[i]
        x = np.float64(px[i])
        y = np.float64(py[i])
        b1 = (pt[t, 0, 0] + pt[t, 0, 1] * x) + pt[t, 0, 2] * y
        b2 = (pt[t, 1, 0] + pt[t, 1, 1] * x) + pt[t, 1, 2] * y
        if need_z:
            z[i] = _clamp01((pt[t, 2, 0] + pt[t, 2, 1] * x) + pt[t, 2, 2] * y)
        q1 = b1 * iw[t, 1]
        q2 = b2 * iw[t, 2]
        inv_w = ((1.0 - b1) - b2) * iw[t, 0]
        inv_w += q1
        inv_w += q2
        if nv:
            l1 = np.float32(q1 / inv_w)
            l2 = np.float32(q2 / inv_w)
            for k in range(nv):
                vary[i, k] = (l1 * d[t, 0, k] + v0[t, k]) + l2 * d[t, 1, k]
        if need_fc:
            fc[i, 0] = np.float32(x + 0.5)
            fc[i, 1] = np.float32(y + 0.5)
            fc[i, 2] = np.float32(z[i])
            fc[i, 3] = np.float32(inv_w)
        if front.shape[0]:
            front[i] = front_src[t]


@njit(**_OPTS)
def write_rgba8(words, pix, color, sel, has_sel):
    """fragment_ops.write_fragments' RGBA8 store without blending or a colour mask:
    framebuffer.encode_color (clamp to [0, 1] with NaN -> 0, float32 product by 255,
    half-to-even rounding) packed little-endian into the pixel's 32-bit word."""
    s255 = np.float32(255.0)
    for j in range(pix.shape[0]):
        i = sel[j] if has_sel else j
        word = np.uint32(0)
        for ch in range(4):
            v = color[i, ch]
            if v != v or v < np.float32(0.0):
                v = np.float32(0.0)
            elif v > np.float32(1.0):
                v = np.float32(1.0)
            word |= np.uint32(np.rint(v * s255)) << np.uint32(8 * ch)
        words[pix[j]] = word


@njit(**_OPTS)
def raster_spans(T, ys, n, t, r, t1, cum, chunk, tri, xs, yv):
    """rasterize.rasterize's chunks for triangles t..t1-1 (one row group), resumable:
    covered pixels from row ``r`` of triangle ``t`` on, in primitive order, rows
    bottom-up, left to right (as the NumPy spans expand), ending a chunk after the row
    whose running count ``cum`` (fragments of the group so far) reaches the next multiple
    of ``chunk`` - NumPy's cut points - so chunks, and the quads built per chunk, are
    the same.  Returns (pixels written, next t, next r, cum)."""
    m = 0
    thr = (cum // chunk + 1) * chunk
    while t < t1:
        while r < n[t]:
            py = ys[t] + r
            lo, hi = _span(T, t, py)
            r += 1
            if hi >= lo:
                for px in range(lo, hi + 1):
                    tri[m] = t
                    xs[m] = px
                    yv[m] = py
                    m += 1
                cum += hi - lo + 1
                if cum >= thr:
                    return m, t, r, cum
        t += 1
        r = 0
    return m, t, r, cum


@njit(**_OPTS)
def setup_triangles(verts, prim, fx, fy, fz, ccw_front, cull, has_offset, off_factor,
                    off_units, off_clamp, x0r, y0r, x1r, y1r, top_high, one, half):  # fmt: skip
    """setup.setup_triangles / _setup_small for unclipped triangles (no repeated
    ``prim``): facing, culling, counter-clockwise orientation, edges with the fill-rule
    bias, barycentric and z planes (float64, polygon offset), clipped bounding boxes and
    the rasterizer's span table (rasterize._raster_table via setup.slot_row), the same
    integer and IEEE operations.  Returns (kept count, or -1 when ``prim`` repeats,
    V, prim, front, planes (t, 9), edges (t, 9), bbox, T (t, 14), ys, n), rows
    beyond the count unused."""
    t = verts.shape[0]
    V = np.empty((t, 3), np.int64)
    P = np.empty(t, np.int64)
    F = np.empty(t, np.bool_)
    PL = np.empty((t, 9), np.float64)
    E = np.empty((t, 9), np.int64)
    BB = np.empty((t, 4), np.int64)
    TT = np.empty((t, 14), np.int64)
    YS = np.empty(t, np.int64)
    NR = np.empty(t, np.int64)
    for j in range(1, t):
        if prim[j] == prim[j - 1]:
            return -1, V, P, F, PL, E, BB, TT, YS, NR
    k = 0
    for j in range(t):
        v0, v1, v2 = verts[j, 0], verts[j, 1], verts[j, 2]
        xa, xb, xc = fx[v0], fx[v1], fx[v2]
        ya, yb, yc = fy[v0], fy[v1], fy[v2]
        area = (xb - xa) * (yc - ya) - (xc - xa) * (yb - ya)
        if area == 0:
            continue
        front = (area > 0) == ccw_front
        if cull == 3 or (cull == 1 and front) or (cull == 2 and not front):
            continue
        if area < 0:  # counter-clockwise: swap vertices 1 and 2
            v1, v2 = v2, v1
            xb, xc = xc, xb
            yb, yc = yc, yb
            area = -area
        af = np.float64(area)
        by0 = max(-((half - min(ya, yb, yc)) // one), y0r)
        by1 = min((max(ya, yb, yc) - half) // one, y1r - 1)
        y0, y1 = by0, by1  # the rows to scan (a horizontal edge may narrow them)
        bx0 = max(-((half - min(xa, xb, xc)) // one), x0r)
        bx1 = min((max(xa, xb, xc) - half) // one, x1r - 1)
        nlo = 0
        nhi = 0
        # edge e is opposite vertex e: (1 -> 2), (2 -> 0), (0 -> 1)
        for e in range(3):
            if e == 0:
                xs, ys_, xe, ye = xb, yb, xc, yc
            elif e == 1:
                xs, ys_, xe, ye = xc, yc, xa, ya
            else:
                xs, ys_, xe, ye = xa, ya, xb, yb
            dx = xe - xs
            dy = ye - ys_
            c = dy * xs - dx * ys_
            owner = (dx < 0) if top_high else (dx > 0)
            cb = c if (dy < 0 or (dy == 0 and owner)) else c - 1
            a = -dy
            E[k, 3 * e] = a
            E[k, 3 * e + 1] = dx
            E[k, 3 * e + 2] = cb
            if e > 0:
                r = 3 * (e - 1)
                PL[k, r] = np.float64(half * (dx - dy) + c) / af
                PL[k, r + 1] = np.float64(-one * dy) / af
                PL[k, r + 2] = np.float64(one * dx) / af
            # span table slots (setup.slot_row): L1, L2 = the first and last edge with
            # a > 0, U1, U2 = those with a < 0 (one edge of a sign fills both slots)
            B = dx * one
            C = dx * half + cb + a * half
            if a > 0:
                if nlo == 0:
                    TT[k, 0], TT[k, 4], TT[k, 8] = B, C, a * one
                TT[k, 1], TT[k, 5], TT[k, 9] = B, C, a * one
                nlo += 1
            elif a < 0:
                if nhi == 0:
                    TT[k, 2], TT[k, 6], TT[k, 10] = B, C, -a * one
                TT[k, 3], TT[k, 7], TT[k, 11] = B, C, -a * one
                nhi += 1
            else:  # horizontal edge: rows with B*py + C >= 0 only
                cc = dx * half + cb
                if B > 0:
                    y0 = max(y0, -(cc // B))
                else:
                    y1 = min(y1, cc // -B)
        za, zb, zc = fz[v0], fz[v1], fz[v2]
        dz1 = zb - za
        dz2 = zc - za
        p6 = za + dz1 * PL[k, 0] + dz2 * PL[k, 3]
        p7 = dz1 * PL[k, 1] + dz2 * PL[k, 4]
        p8 = dz1 * PL[k, 2] + dz2 * PL[k, 5]
        if has_offset:
            a7, a8 = abs(p7), abs(p8)
            m = a7 if (a7 >= a8 or a7 != a7) else a8  # np.maximum: NaN propagates
            o = m * off_factor + off_units
            if off_clamp > 0.0 and o > off_clamp:  # EXT_polygon_offset_clamp (setup.clamp_offset)
                o = off_clamp
            elif off_clamp < 0.0 and o < off_clamp:
                o = off_clamp
            p6 += o
        PL[k, 6] = p6
        PL[k, 7] = p7
        PL[k, 8] = p8
        BB[k, 0], BB[k, 1], BB[k, 2], BB[k, 3] = bx0, by0, bx1, by1
        TT[k, 12] = bx0
        TT[k, 13] = bx1
        YS[k] = y0
        NR[k] = y1 - y0 + 1 if (bx1 >= bx0 and y1 >= y0) else 0
        V[k, 0], V[k, 1], V[k, 2] = v0, v1, v2
        P[k] = prim[j]
        F[k] = front
        k += 1
    return k, V, P, F, PL, E, BB, TT, YS, NR


@njit(**_OPTS)
def claim_winners(pix, zq, py, depth, depth_i32, write_depth, fkeys, max64, owner, d, claim):
    """SoftwareRenderer._defer_winners for resolved winners: their depth written now
    (framebuffer.depth_from_keys: the float32 bit pattern of a float key, truncated to 32
    bits as ``astype(int32)``; a unorm key divided by 2**bits - 1 in float64, then rounded to
    float32) and, with ``claim``, the owner image entry set to draw ``d``.  Returns the rows
    reached (lowest, highest)."""
    ylo = np.int64(9223372036854775807)
    yhi = np.int64(-1)
    for j in range(pix.shape[0]):
        p = pix[j]
        if write_depth:
            if fkeys:
                depth_i32[p] = np.int32(zq[j])
            else:
                depth[p] = np.float32(np.float64(zq[j]) / max64)
        if claim:
            owner[p] = d
        y = py[j]
        if y < ylo:
            ylo = y
        if y > yhi:
            yhi = y
    return ylo, yhi
