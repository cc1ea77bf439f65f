"""Stage 7a: fragment inputs — 2x2 quads, perspective-correct varyings, gl_FragCoord.

ES 2.0.25 section 3.5.1 (eq. 3.8): with screen-space barycentrics b_i and clip w_i, a varying
is ``sum(b_i v_i / w_i) / sum(b_i / w_i)``; window z is interpolated linearly (``sum(b_i z_i)``,
a plane per primitive).  Lines use t along the segment (eq. 3.6), points the vertex values.
GLSL ES 3.00 ``flat`` varyings are not interpolated: every fragment of a primitive copies the
provoking vertex's bits (``flat_varyings``, ES 3.0 section 2.18), whichever way (NumPy or the
compiled kernel) the other columns were computed.
``gl_FragCoord`` is (x + 0.5, y + 0.5, z, 1/w) with 1/w the interpolated ``sum(b_i / w_i)``.

Interpolation is evaluated analytically at any pixel, so helper lanes of a quad (pixels the
primitive does not cover) get the values the primitive's planes extrapolate there, exactly
what derivatives need.
"""

from __future__ import annotations

import math

import numpy as np

from pywebgl.pipeline.batches import (
    KIND_POINT,
    FlatVaryings,
    FragmentBatch,
    PrimitiveBatch,
    PrimitiveSetup,
    WindowVertices,
)
from pywebgl.pipeline.framebuffer import depth_is_float, quantize_depth

_QUAD_DX = np.array([0, 1, 0, 1], dtype=np.int64)
_QUAD_DY = np.array([0, 0, 1, 1], dtype=np.int64)
_CONST: dict = {}


def _const(key, m: int, shape: tuple, dtype, value) -> np.ndarray:
    """A read-only constant lane array of m rows, sliced from a cached, grown buffer."""
    buf = _CONST.get(key)
    if buf is None or buf.shape[0] < m:
        buf = np.full((max(m, 4096),) + shape, value, dtype)
        buf.flags.writeable = False
        _CONST[key] = buf
    return buf[:m]


def _zeros4(m: int) -> np.ndarray:
    return _const("zeros4", m, (4,), np.float32, 0.0)


def _const_bool(m: int, value: bool) -> np.ndarray:
    return _const(bool(value), m, (), bool, bool(value))


def single_primitive(tri: np.ndarray) -> int | None:
    """The primitive index when every lane belongs to one primitive, else None."""
    if tri.shape[0] == 0 or tri[0] != tri[-1]:
        return None
    t0 = int(tri[0])
    return t0 if bool((tri == t0).all()) else None


_MAX_RUNS = 8


def _runs(tri: np.ndarray) -> list[tuple[int, int, int]] | None:
    """(primitive, start, end) of each run of equal lanes when ``tri`` has at most
    ``_MAX_RUNS`` of them, or one per 2048 lanes (the rasterizer emits small draws
    primitive by primitive), else None.  Per-run scalar coefficients replace per-lane
    gathers; the arithmetic per lane is the same IEEE operations, so the values are
    identical."""
    m = tri.shape[0]
    if m == 0:
        return None
    t0, t1 = int(tri[0]), int(tri[-1])
    if t0 == t1 and tri.min() == tri.max():  # one primitive (most chunks)
        return [(t0, 0, m)]
    limit = max(_MAX_RUNS, m >> 11)  # a run costs a few ufunc calls
    if t0 < t1 <= t0 + 4 * limit:
        got = _sorted_runs(tri, t0, t1, limit)
        if got is not None:
            return got
    if m > 4096:  # the changes within a sample of lanes are at most those of all lanes
        smp = tri[:: m >> 8]
        if np.count_nonzero(smp[1:] != smp[:-1]) >= limit:
            return None
    new = tri[1:] != tri[:-1]
    if np.count_nonzero(new) >= limit:
        return None
    cut = np.flatnonzero(new)
    starts = [0, *(cut + 1).tolist()]
    ends = [*starts[1:], m]
    return [(int(tri[a]), a, b) for a, b in zip(starts, ends, strict=True)]


def _sorted_runs(tri, t0: int, t1: int, limit: int) -> list[tuple[int, int, int]] | None:
    """``_runs`` of lanes in primitive order (as the rasterizer and the resolve emit them),
    without a per-lane comparison pass: each value's first lane by binary search, then every
    candidate run verified (its minimum and maximum are its value), so the answer is exact
    for any input; None when the candidates fail (unsorted lanes) or are too many."""
    cand = np.searchsorted(tri, np.arange(t0 + 1, t1 + 1)).tolist()
    starts, vals = [0], [t0]
    for v, c in enumerate(cand, t0 + 1):
        if c < starts[-1]:
            return None
        if c > starts[-1]:
            starts.append(c)
            vals.append(v)
        else:
            vals[-1] = v  # the previous value has no lanes
    if starts[-1] >= tri.shape[0] or len(starts) > limit:
        return None
    if (np.minimum.reduceat(tri, starts).tolist() != vals
            or np.maximum.reduceat(tri, starts).tolist() != vals):  # fmt: skip
        return None
    ends = [*starts[1:], tri.shape[0]]
    return list(zip(vals, starts, ends, strict=True))


def _plane_into(out, tmp, p, row, tri, pxf, pyf, runs) -> np.ndarray:
    """``out`` = c0 + cx*px + cy*py of plane ``row`` for float64 lanes, always as
    (c0 + cx*px) + cy*py (every path evaluates the same IEEE operations in this order);
    ``tmp`` is scratch of the same size."""
    if runs is None:
        out[:] = p[row].take(tri) + p[row + 1].take(tri) * pxf + p[row + 2].take(tri) * pyf
        return out
    for t, a, b in runs:
        c0, cx, cy = p[row : row + 3, t].tolist()
        o, s = out[a:b], tmp[a:b]
        np.multiply(pxf[a:b], cx, out=o)
        o += c0
        np.multiply(pyf[a:b], cy, out=s)
        o += s
    return out


_TABLE_RUN = 2048  # runs of at least this many lanes evaluate planes from tables
_XS = np.arange(4096, dtype=np.float64)


def _coords(n: int) -> np.ndarray:
    """0.0, 1.0, ... n-1 (float64, cached and grown)."""
    global _XS
    if _XS.shape[0] < n:
        _XS = np.arange(max(n, 2 * _XS.shape[0]), dtype=np.float64)
    return _XS[:n]


def _planes_by_tables(out, setup, lo, hi, px, py, runs, clamp: bool) -> bool:
    """``out[j]`` = planes lo..hi-1 of ``_plane_table`` at the lanes, from per-run tables
    A[x] = c0 + cx*x and B[y] = cy*y over the run's pixel range: (c0 + cx*px) + cy*py is the
    same IEEE operations, evaluated once per column/row instead of per lane.  False (and
    ``out`` partly written) when a run is short or has a negative coordinate.

    ``clamp`` clamps the last row to [0, 1] (window z), skipping it where it cannot change a
    value: A and B are monotone in x and y and rounding is monotone, so every lane lies
    between the sums of the tables' extremes."""
    if px.dtype.kind != "i" or py.dtype.kind != "i":
        return False
    if min(b - a for _, a, b in runs) < _TABLE_RUN:
        return False
    pt = _plane_table(setup)
    for t, a, b in runs:
        x, y = px[a:b], py[a:b]
        x0, x1, y0, y1 = int(x.min()), int(x.max()), int(y.min()), int(y.max())
        if x0 < 0 or y0 < 0:
            return False
        q = pt[t, lo:hi]  # (k, 3): c0, cx, cy per plane
        ta = _coords(x1 + 1) * q[:, 1:2]
        ta += q[:, 0:1]
        tb = _coords(y1 + 1) * q[:, 2:3]
        o = out[:, a:b]
        # indices are validated above: mode="clip" skips the per-lane bounds checks
        ta.take(x, axis=1, out=o, mode="clip")
        o += tb.take(y, axis=1, mode="clip")
        if clamp:
            ea, eb = ta[-1, [x0, x1]].tolist(), tb[-1, [y0, y1]].tolist()
            zlo, zhi = min(ea) + min(eb), max(ea) + max(eb)
            if not (zlo > 0.0 and zhi <= 1.0):  # also NaN
                np.maximum(o[-1], 0.0, out=o[-1])
                np.minimum(o[-1], 1.0, out=o[-1])
    return True


def _flat_z(setup: PrimitiveSetup) -> tuple[np.ndarray, np.ndarray, bool]:
    """Primitives whose window z plane is constant (cached): (clamped z, which, all).

    With cx = cy = 0 and c0 finite and nonzero, (c0 + cx*px) + cy*py adds signed zeros to
    c0 (integer px, py are finite), which is c0 exactly: screen-parallel primitives, the
    common case of 2D and layered scenes."""
    got = setup.cache.flat_z
    if got is None:
        p = setup.planes
        c0 = p[6]
        ok = (p[7] == 0.0) & (p[8] == 0.0) & np.isfinite(c0) & (c0 != 0.0)
        got = (np.minimum(np.maximum(c0, 0.0), 1.0), ok, bool(ok.all()))
        setup.cache.flat_z = got
    return got


def _flat_z_lanes(setup, tri, px, py, runs) -> np.ndarray | None:
    """``plane_z`` of lanes whose primitives all have a constant z plane, else None."""
    if px.dtype.kind not in "iu" or py.dtype.kind not in "iu" or setup.planes.shape[1] == 0:
        return None
    zc, ok, every = _flat_z(setup)
    if runs is None:
        return zc.take(tri) if every else None
    if not (every or all(ok[t] for t, _, _ in runs)):
        return None
    z = np.empty(tri.shape[0], np.float64)
    for t, a, b in runs:
        z[a:b] = zc[t]
    return z


def plane_z(
    setup: PrimitiveSetup, tri: np.ndarray, px: np.ndarray, py: np.ndarray, t0: int | None = -1
) -> np.ndarray:
    """Window z of fragments (float64, clamped to [0, 1]); the one formula every path uses."""
    m = tri.shape[0]
    if t0 == -1:
        runs = _runs(tri)
    else:
        runs = None if t0 is None else [(t0, 0, m)]
    return _plane_z(setup, tri, px, py, runs)


def plane_z_keys(
    setup: PrimitiveSetup, tri: np.ndarray, px: np.ndarray, py: np.ndarray, depth_bits: int
) -> np.ndarray:
    """``quantize_depth(plane_z(setup, tri, px, py), depth_bits)``, with the one z of each
    screen-parallel primitive (``_flat_z``) quantised once instead of per lane.  A new
    array (callers may write into it)."""
    return _plane_z_keys(setup, tri, px, py, depth_bits, _runs(tri))


def _plane_z_keys(setup, tri, px, py, depth_bits: int, runs) -> np.ndarray:
    if px.dtype.kind in "iu" and py.dtype.kind in "iu" and setup.planes.shape[1]:
        zc, ok, every = _flat_z(setup)
        if runs is not None and (every or all(ok[t] for t, _, _ in runs)):
            keys = quantize_depth(zc[[t for t, _, _ in runs]], depth_bits).tolist()
            out = np.empty(tri.shape[0], np.int64)
            for (_, a, b), k in zip(runs, keys, strict=True):
                out[a:b] = k
            return out
        if runs is None and every:
            return quantize_depth(zc, depth_bits).take(tri)
        if runs is not None and depth_bits and px.dtype.kind == "i" and py.dtype.kind == "i":
            return _run_keys(setup, px, py, runs, depth_bits)
    return quantize_depth(_plane_z(setup, tri, px, py, runs), depth_bits)


def plane_z_sort_keys(
    setup: PrimitiveSetup,
    tri: np.ndarray,
    px: np.ndarray,
    py: np.ndarray,
    depth_bits: int,
    prim_bits: int,
    flip: int | None = None,
    top: int | None = None,
) -> np.ndarray:
    """Depth-resolve sort keys ``(zk << prim_bits) | order`` (a new int64 array) with
    ``zk = plane_z_keys(...)``, or ``flip - zk`` when ``flip`` is given, and ``order`` =
    ``tri``, or ``top - tri`` when ``top`` is given.  Runs of screen-parallel primitives
    are filled with their one key (one pass instead of three), other runs take their
    order as a scalar."""
    runs = _runs(tri)
    if runs is not None and px.dtype.kind in "iu" and py.dtype.kind in "iu":
        if setup.planes.shape[1]:
            zc, ok, every = _flat_z(setup)
            if every or all(ok[t] for t, _, _ in runs):
                zks = quantize_depth(zc[[t for t, _, _ in runs]], depth_bits).tolist()
                out = np.empty(tri.shape[0], np.int64)
                for (t, a, b), zk in zip(runs, zks, strict=True):
                    zk = zk if flip is None else flip - zk
                    out[a:b] = (zk << prim_bits) | (t if top is None else top - t)
                return out
    key = _plane_z_keys(setup, tri, px, py, depth_bits, runs)
    if flip is not None:
        np.subtract(flip, key, out=key)
    np.left_shift(key, prim_bits, out=key)
    if runs is None:
        key |= tri if top is None else top - tri
    else:  # the order of a run is one number
        for t, a, b in runs:
            key[a:b] |= t if top is None else top - t
    return key


def _run_keys(setup, px, py, runs, depth_bits: int) -> np.ndarray:
    """``plane_z_keys`` of runs (integer coordinates, a depth buffer): per run z from
    column/row tables (long runs, as ``_planes_by_tables``, the clamp skipped when provably
    a no-op) or arithmetic (as ``_plane_into``), then ``quantize_depth``'s float32 steps.
    z in (0, 1] passes fmax(., 0) / fmin(., 1) unchanged, so those only follow a clamp."""
    m = px.shape[0]
    z = np.empty(m, np.float64)
    pt = _plane_table(setup)
    clamped = []
    if max(b - a for _, a, b in runs) >= _TABLE_RUN:  # bounds of every run at once
        starts = [a for _, a, _ in runs]
        xl, xh = np.minimum.reduceat(px, starts).tolist(), np.maximum.reduceat(px, starts).tolist()
        yl, yh = np.minimum.reduceat(py, starts).tolist(), np.maximum.reduceat(py, starts).tolist()
    for i, (t, a, b) in enumerate(runs):
        x, y, o = px[a:b], py[a:b], z[a:b]
        c0, cx, cy = pt[t, 2].tolist()
        # tables of x1 + y1 + 2 entries: for runs of many lanes near the origin
        if b - a >= _TABLE_RUN and xl[i] >= 0 and yl[i] >= 0 and xh[i] + yh[i] < 4 * (b - a):
            x0, x1, y0, y1 = xl[i], xh[i], yl[i], yh[i]
            ta = _coords(x1 + 1) * cx
            ta += c0
            tb = _coords(y1 + 1) * cy
            ta.take(x, out=o, mode="clip")  # indices validated above
            o += tb.take(y, mode="clip")
            # the tables' extremes, the same IEEE operations in Python floats
            ea, eb = (x0 * cx + c0, x1 * cx + c0), (y0 * cy, y1 * cy)
            if min(ea) + min(eb) > 0.0 and max(ea) + max(eb) <= 1.0:  # also NaN
                continue
        else:
            np.multiply(x, cx, out=o)  # int64 lanes convert exactly
            o += c0
            o += np.multiply(y, cy)
        np.maximum(o, 0.0, out=o)  # -0.0 -> +0.0 (maximum returns its second operand on ties)
        np.minimum(o, 1.0, out=o)
        clamped.append((a, b))
    f = z.astype(np.float32)
    if depth_is_float(depth_bits):
        for a, b in clamped:  # only NaN changes here (into 0)
            np.fmax(f[a:b], np.float32(0.0), out=f[a:b])
            np.fmin(f[a:b], np.float32(1.0), out=f[a:b])
        return f.view(np.int32).astype(np.int64)
    f *= np.float32((1 << depth_bits) - 1)
    return np.rint(f, out=f).astype(np.int64)


def _plane_z(setup, tri, px, py, runs) -> np.ndarray:
    m = tri.shape[0]
    z = _flat_z_lanes(setup, tri, px, py, runs)
    if z is not None:
        return z
    z = np.empty(m, np.float64)
    if runs is not None and _planes_by_tables(z[None], setup, 2, 3, px, py, runs, True):
        return z
    if runs is None:  # int64 pixel coordinates convert exactly in the products
        p = setup.planes
        z = p[6].take(tri) + p[7].take(tri) * px + p[8].take(tri) * py
    else:
        pxf = px if px.dtype == np.float64 else px.astype(np.float64)
        pyf = py if py.dtype == np.float64 else py.astype(np.float64)
        _plane_into(z, np.empty(m, np.float64), setup.planes, 6, tri, pxf, pyf, runs)
    np.maximum(z, 0.0, out=z)
    return np.minimum(z, 1.0, out=z)


def _tables(setup: PrimitiveSetup, win: WindowVertices, varyings: np.ndarray) -> tuple:
    """Per-primitive tables, cached on the setup: 1/w of the three vertices (t, 3) float64,
    and the varyings as v0 (t, V), and v1 - v0, v2 - v0 (t, 2, V) float32."""
    t = setup.cache.tables
    if t is None:
        verts = setup.verts
        iw = win.inv_w.take(verts)
        if setup.kind == KIND_POINT:
            t = (iw, varyings.take(verts[:, 0], axis=0), None)
        else:
            vv = varyings.take(verts, axis=0)  # (t, 3, V)
            t = (iw, np.ascontiguousarray(vv[:, 0]), vv[:, 1:] - vv[:, :1])
        setup.cache.tables = t
    return t


def _gather_tables(setup: PrimitiveSetup, tables: tuple) -> tuple:
    """Contiguous per-column tables for per-lane gathers (cached): 1/w rows (3, t) and
    v1 - v0, v2 - v0 as (t, V) each."""
    g = setup.cache.gather
    if g is None:
        iw, _, d = tables
        g = tuple(np.ascontiguousarray(a) for a in (iw.T, d[:, 0], d[:, 1]))
        setup.cache.gather = g
    return g


def make_quads(
    tri: np.ndarray, px: np.ndarray, py: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Group covered pixels into 2x2 quads per primitive; returns lanes and their coverage.

    Quads come out sorted by (primitive, quad row, quad column).  Rasterizer chunks take
    ``_grid_quads``; other input a stable sort (close to linear on nearly sorted lanes).
    """
    got = _grid_quads(tri, px, py)
    if got is not None:
        return got
    qx = px >> 1
    qy = py >> 1
    qw = int(qx.max()) + 2 if qx.size else 1
    qh = int(qy.max()) + 2 if qy.size else 1
    key = tri * (qh * qw)
    key += qy * qw
    key += qx
    order = np.argsort(key, kind="stable")
    skey = key[order]
    first = np.empty(skey.shape[0], bool)
    if skey.shape[0]:
        first[0] = True
        np.not_equal(skey[1:], skey[:-1], out=first[1:])
    qid = first.cumsum()
    qid -= 1
    uniq = skey[first]
    nq = uniq.shape[0]
    lane = ((px & 1) + 2 * (py & 1)).take(order)
    lane += qid * 4
    covered = np.bincount(lane, minlength=nq * 4).astype(bool)
    qtri = uniq // (qh * qw)
    rest = uniq - qtri * (qh * qw)
    qyy = rest // qw
    qxx = rest - qyy * qw
    return _quad_lanes(qtri, qyy, qxx, covered)


def _quad_lanes(qtri, qyy, qxx, covered):
    """The four lanes of each quad (1-D operations only: a (nq, 1) + (4,) broadcast runs
    an inner loop of length 4); ``qtri`` an int when all quads have that primitive."""
    nq = qxx.shape[0]
    tri4 = np.full(4 * nq, qtri, np.int64) if isinstance(qtri, int) else qtri.repeat(4)
    px4 = np.repeat(qxx * 2, 4)
    px4 += _const("dx4", nq, (4,), np.int64, _QUAD_DX).reshape(-1)
    py4 = np.repeat(qyy * 2, 4)
    py4 += _const("dy4", nq, (4,), np.int64, _QUAD_DY).reshape(-1)
    return tri4, px4, py4, covered


_GRID_LIMIT = 8  # the quad grids may hold up to this many pixels per lane


def _grid_quads(tri, px, py):
    """``make_quads`` without a sort, for lanes in runs of increasing primitive (rasterizer
    chunks): each run's lanes are marked in a pixel grid over its rectangle, the grid's
    row pairs regrouped as one uint32 per quad (its 2x2 coverage bytes in lane order), and
    the occupied quads listed in (primitive, quad row, quad column) order - the same quads,
    order and coverage.  None when the grids would be large."""
    m = tri.shape[0]
    if m == 0 or not (tri.dtype == px.dtype == py.dtype == np.int64):
        return None
    runs = _runs(tri)
    if runs is None or any(r[0] >= s[0] for r, s in zip(runs, runs[1:], strict=False)):
        return None
    starts = [a for _, a, _ in runs]
    xl, xh = np.minimum.reduceat(px, starts).tolist(), np.maximum.reduceat(px, starts).tolist()
    yl, yh = np.minimum.reduceat(py, starts).tolist(), np.maximum.reduceat(py, starts).tolist()
    if min(xl) < 0 or min(yl) < 0:
        return None
    geo, off = [], 0  # per run: first cell, quad origin, grid size
    for i in range(len(runs)):
        qx0, qy0 = xl[i] >> 1, yl[i] >> 1
        qw, qh = (xh[i] >> 1) - qx0 + 1, (yh[i] >> 1) - qy0 + 1
        geo.append((off, qx0, qy0, qw, qh))
        off += qw * qh
    if off * 4 > _GRID_LIMIT * m + 4096:
        return None
    # pixel (x, y) of a run: byte 4*off + 2*qw*(y - 2*qy0) + x - 2*qx0 of the grids
    idx = np.empty(m, np.int64)
    for (_, a, b), (o, qx0, qy0, qw, _) in zip(runs, geo, strict=True):
        i = idx[a:b]
        np.multiply(py[a:b], 2 * qw, out=i)
        i += px[a:b]
        i += 4 * o - 4 * qw * qy0 - 2 * qx0
    grid = np.zeros(off * 4, bool)
    grid[idx] = True
    occ = np.empty(off, np.uint32)  # bytes (dx, dy) = (0,0) (1,0) (0,1) (1,1): lane order
    o16 = occ.view(np.uint16)
    g16 = grid.view(np.uint16)
    for o, _, _, qw, qh in geo:
        src = g16[2 * o : 2 * (o + qw * qh)].reshape(qh, 2, qw)
        dst = o16[2 * o : 2 * (o + qw * qh)].reshape(qh, qw, 2)
        dst[:, :, 0] = src[:, 0]
        dst[:, :, 1] = src[:, 1]
    uniq = np.flatnonzero(occ)
    covered = occ.take(uniq).view(bool)
    if len(runs) == 1:
        _, qx0, qy0, qw, _ = geo[0]
        qyy = uniq // qw
        qxx = uniq - qyy * qw
        qyy += qy0
        qxx += qx0
        return _quad_lanes(runs[0][0], qyy, qxx, covered)
    cut = np.searchsorted(uniq, [g[0] for g in geo[1:]]).tolist()
    qtri = np.empty(uniq.shape[0], np.int64)
    qyy = np.empty_like(qtri)
    qxx = np.empty_like(qtri)
    for (t, _, _), (o, qx0, qy0, qw, _), a, b in zip(runs, geo, [0, *cut], [*cut, uniq.shape[0]],
                                                    strict=True):  # fmt: skip
        qtri[a:b] = t
        u = uniq[a:b] - o
        np.floor_divide(u, qw, out=qyy[a:b])
        np.subtract(u, qyy[a:b] * qw, out=qxx[a:b])
        qyy[a:b] += qy0
        qxx[a:b] += qx0
    return _quad_lanes(qtri, qyy, qxx, covered)


def _uniform_front(setup: PrimitiveSetup) -> bool | None:
    """True/False when every primitive of the setup has that facing, else None (cached)."""
    cache = setup.cache
    if not cache.front_all_known:
        f = setup.front
        cache.front_all = True if f.all() else (False if not f.any() else None)
        cache.front_all_known = True
    return cache.front_all


def _plane_table(setup: PrimitiveSetup) -> np.ndarray:
    """The planes as (t, 3 planes, 3 coefficients c0 cx cy) (cached)."""
    pt = setup.cache.plane_table
    if pt is None:
        pt = setup.cache.plane_table = np.ascontiguousarray(setup.planes.T.reshape(-1, 3, 3))
    return pt


def _planes_into(out, tmp, setup, rows, tri, pxf, pyf, runs) -> np.ndarray:
    """``out[j]`` = c0 + cx*px + cy*py of plane ``rows[j]`` ((k, m) float64, in the order
    of ``_plane_into``); ``tmp`` is scratch.
    ``rows`` is a run of (0, 3, 6): b1, b2, z."""
    if runs is None:
        for j, row in enumerate(rows):
            _plane_into(out[j], tmp[j], setup.planes, row, tri, pxf, pyf, None)
        return out
    lo = rows[0] // 3
    hi = lo + len(rows)
    pt = _plane_table(setup)
    for t, a, b in runs:
        q = pt[t, lo:hi]  # (k, 3)
        o, s = out[:, a:b], tmp[:, a:b]
        np.multiply(pxf[a:b], q[:, 1:2], out=o)
        o += q[:, 0:1]
        np.multiply(pyf[a:b], q[:, 2:3], out=s)
        o += s
    return out


def flat_columns(slots) -> np.ndarray:
    """The packed columns of the ``flat`` varyings among ``VaryingSlot``s ``slots``."""
    cols = [c for v in slots if getattr(v, "flat", False)
            for c in range(v.offset, v.offset + v.components)]
    return np.array(cols, dtype=np.int64)


def flat_varyings(columns: np.ndarray, prims: PrimitiveBatch, varyings: np.ndarray,
                  per_prim: int = 1) -> FlatVaryings | None:
    """The flat values of the assembled ``prims`` (before clipping): the provoking vertex is
    the last of each primitive (ES 3.0 section 2.18, table 2.12: vertex 3i of independent
    triangles, i+2 of strips and fans, 2i of lines, i+1 of line strips and loops -- the
    loop's closing segment (n, 1) ends on vertex 1 -- and the point itself), which is
    ``verts[:, -1]`` in ``assemble``'s order.  Rows are indexed by ``prim``."""
    if columns.size == 0 or prims.verts.shape[0] == 0:
        return None
    values = np.zeros((int(prims.prim.max()) + 1, columns.size), np.float32)
    values[prims.prim] = varyings[prims.verts[:, -1]][:, columns]
    return FlatVaryings(columns, values, per_prim)


def _copy_flat(setup: PrimitiveSetup, tri: np.ndarray, vary: np.ndarray) -> np.ndarray:
    """Overwrite the flat columns of lanes ``tri`` with their primitive's values (a copy of
    the bits: int/uint varyings travel as float32 patterns that arithmetic would alter)."""
    flat = setup.flat
    rows = setup.cache.flat_rows
    if rows is None:
        rows = setup.cache.flat_rows = flat.values.take(setup.prim // flat.per_prim, axis=0)
    if not vary.flags.writeable:
        vary = np.array(vary)
    vary[:, flat.columns] = rows.take(tri, axis=0)
    return vary


def build_fragments(
    setup: PrimitiveSetup,
    win: WindowVertices,
    varyings: np.ndarray,
    tri: np.ndarray,
    px: np.ndarray,
    py: np.ndarray,
    covered: np.ndarray | None = None,
    quads: bool = False,
    need_z: bool = True,
    need_frag_coord: bool = True,
    compiled: bool = False,
) -> FragmentBatch:
    """Interpolate everything the fragment shader reads for lanes (tri, px, py).

    ``need_z`` False leaves ``z`` None (the caller has the quantised depth already);
    ``need_frag_coord`` False gives a zero ``frag_coord`` (a read-only broadcast) for shaders
    that do not read gl_FragCoord.  ``covered`` None means every lane is covered (a
    read-only constant).  ``compiled``: evaluate triangle lanes with the Numba kernel of
    pipeline/compiled.py (the same operations; the caller checked it is available).
    """
    m = tri.shape[0]
    need_z = need_z or need_frag_coord
    nvar = varyings.shape[1]
    point = setup.kind == KIND_POINT
    bary = not point and bool(nvar or need_frag_coord)
    if compiled and bary and tri.dtype == px.dtype == py.dtype == np.int64:
        batch = _build_compiled(setup, win, varyings, tri, px, py, covered, quads, need_z,
                                need_frag_coord)  # fmt: skip
        if setup.flat is not None:
            batch.varyings = _copy_flat(setup, tri, batch.varyings)
        return batch
    runs = _runs(tri) if (need_z or bary) else None
    z = _flat_z_lanes(setup, tri, px, py, runs) if need_z else None
    # planes evaluated together as rows of one (k, m) array: b1, b2 (barycentrics), z
    rows = ((0, 3) if bary else ()) + ((6,) if need_z and z is None else ())
    if rows or point or need_frag_coord:
        pxf = px.astype(np.float64)
        pyf = py.astype(np.float64)
    if rows:
        # (tables as in plane_z measured slower here: two planes, no clamp to skip)
        k = len(rows)
        pl = np.empty((k, m), np.float64)
        tmp = np.empty((k, m), np.float64)
        _planes_into(pl, tmp, setup, rows, tri, pxf, pyf, runs)
    if need_z and z is None:
        z = pl[-1]
        np.maximum(z, 0.0, out=z)
        np.minimum(z, 1.0, out=z)
    iw, v0, d = _tables(setup, win, varyings)

    inv_w = None
    vary = None
    if point:
        if need_frag_coord:
            inv_w = iw[:, 0].take(tri)
        vary = v0.take(tri, axis=0)
    elif bary:
        # ES 2.0.25 eq. 3.8: 1/w = b0/w0 + b1/w1 + b2/w2 with b0 = 1 - b1 - b2, and the
        # perspective-correct weights l_k = (b_k/w_k) / (1/w), in this operation order
        b12 = pl[0:2]
        q = tmp[0:2]  # q_k = b_k / w_k
        inv_w = np.empty(m, np.float64)
        if runs is not None:
            for t, a, b in runs:
                w = iw[t]
                np.multiply(b12[:, a:b], w[1:, None], out=q[:, a:b])
                o = inv_w[a:b]
                np.subtract(1.0, b12[0, a:b], out=o)
                o -= b12[1, a:b]
                o *= w[0]
        else:
            iwg = _gather_tables(setup, (iw, v0, d))[0]
            np.multiply(b12[0], iwg[1].take(tri), out=q[0])
            np.multiply(b12[1], iwg[2].take(tri), out=q[1])
            np.subtract(1.0, b12[0], out=inv_w)
            inv_w -= b12[1]
            inv_w *= iwg[0].take(tri)
        inv_w += q[0]
        inv_w += q[1]
        if nvar:
            # float64 quotients rounded to float32 (as astype would)
            lam = np.divide(q, inv_w, out=np.empty((2, m), np.float32))
            vary = _varyings(setup, (iw, v0, d), tri, lam, runs)
    if vary is None:
        vary = np.empty((m, 0), np.float32)
    elif setup.flat is not None:
        vary = _copy_flat(setup, tri, vary)
    if need_frag_coord:
        frag_coord = np.empty((m, 4), np.float32)
        frag_coord[:, 0] = pxf + 0.5
        frag_coord[:, 1] = pyf + 0.5
        frag_coord[:, 2] = z
        frag_coord[:, 3] = inv_w
    else:
        frag_coord = _zeros4(m)
    point_coord = None
    if point:
        ctr = setup.point_center.take(tri, axis=0)
        size = setup.point_size.take(tri)
        point_coord = np.empty((m, 2), np.float32)
        # ES 2.0.25 section 3.3: s = 1/2 + (xf + 1/2 - xw)/size, t = 1/2 - (yf + 1/2 - yw)/size
        point_coord[:, 0] = 0.5 + (pxf + 0.5 - ctr[:, 0]) / size
        point_coord[:, 1] = 0.5 - (pyf + 0.5 - ctr[:, 1]) / size
    if covered is None:
        covered = _const_bool(m, True)
    fa = _uniform_front(setup)
    if fa is None and runs is not None:
        f = setup.front
        fr = {bool(f[t]) for t, _, _ in runs}
        if len(fr) == 1:
            fa = fr.pop()
        else:
            front = np.empty(m, bool)
            for t, a, b in runs:
                front[a:b] = f[t]
    if fa is not None:
        front = _const_bool(m, fa)
    elif runs is None:
        front = setup.front.take(tri)
    return FragmentBatch(
        tri,
        px,
        py,
        covered,
        z,
        frag_coord,
        front,
        point_coord,
        vary,
        quads,
        setup.draw_id,
    )


def _build_compiled(setup, win, varyings, tri, px, py, covered, quads, need_z, need_fc):
    """``build_fragments`` of triangle lanes through ``compiled.interpolate_triangles``."""
    from pywebgl.pipeline import compiled

    m = tri.shape[0]
    iw, v0, d = _tables(setup, win, varyings)
    fa = _uniform_front(setup)
    z, fc, vary, front = compiled.interpolate_triangles(
        np.ascontiguousarray(tri), np.ascontiguousarray(px), np.ascontiguousarray(py),
        _plane_table(setup), np.ascontiguousarray(iw, np.float64),
        np.ascontiguousarray(v0, np.float32), np.ascontiguousarray(d, np.float32),
        need_z, need_fc, None if fa is not None else setup.front,
    )  # fmt: skip
    if fa is not None:
        front = _const_bool(m, fa)
    return FragmentBatch(
        tri,
        px,
        py,
        _const_bool(m, True) if covered is None else covered,
        z,
        fc if need_fc else _zeros4(m),
        front,
        None,
        vary,
        quads,
        setup.draw_id,
    )


_FLAT_LANES = 8192  # smaller calls do not repay finding the flat components


def _flat_components(setup: PrimitiveSetup, v0: np.ndarray, d: np.ndarray, t: int):
    """Primitive ``t``'s varying components that it does not vary (v1 - v0 = v2 - v0 = 0,
    so v0 is finite) and that are not -0.0, as (flat indices, their values, the other
    indices, their v0 and d columns); None when it has none (cached per setup).  With finite
    l1, l2 the products l_k * 0 are signed zeros, and v0 + (+-0) + (+-0) = v0 exactly for
    v0 != 0 and for v0 = +0.0 (+0 + -0 = +0); a -0.0 could turn into +0.0."""
    rows = setup.cache.flat_components
    got = rows.get(t)
    if got is None:
        (e1, e2), w = d[t].tolist(), v0[t].tolist()
        ks = range(len(w))
        flat = [k for k in ks if e1[k] == 0.0 and e2[k] == 0.0 and math.copysign(1.0, w[k]) > 0]
        got = False
        if flat:
            other = [k for k in ks if k not in flat]
            got = (flat, [w[k] for k in flat], other, v0[t, other], d[t][:, other])
        rows[t] = got
    return got or None


def _varyings(setup, tables, tri, lam, runs) -> np.ndarray:
    """v = v0 + l1 (v1 - v0) + l2 (v2 - v0) in float32, as (m, V); ``lam`` is (l1, l2)."""
    iw, v0, d = tables
    m = tri.shape[0]
    l1, l2 = lam
    if runs is not None:  # per run: scalar coefficients, components as rows, no gathers
        nv = v0.shape[1]
        vt = np.empty((nv, m), np.float32)
        s = np.empty((nv, m), np.float32)
        vary = np.empty((m, nv), np.float32)
        finite = None if nv > 1 and m >= _FLAT_LANES else False
        for t, a, b in runs:
            e, w0, ks = d[t], v0[t], range(nv)
            fc = _flat_components(setup, v0, d, t) if finite is not False else None
            if fc is not None:
                if finite is None:  # the sum is not finite when a lane is not (or overflows)
                    finite = bool(np.isfinite(lam.sum()))
                if finite:
                    flat, vals, ks, w0, e = fc
                    for k, v in zip(flat, vals, strict=True):
                        vary[a:b, k] = v
                    if not ks:
                        continue
            o, sk = vt[: len(ks), a:b], s[: len(ks), a:b]
            np.multiply(l1[a:b], e[0][:, None], out=o)
            o += w0[:, None]
            np.multiply(l2[a:b], e[1][:, None], out=sk)
            for j, k in enumerate(ks):  # the last sum goes to the columns (beats a transpose)
                np.add(o[j], sk[j], out=vary[a:b, k])
        return vary
    _, d1, d2 = _gather_tables(setup, tables)
    # whole rows gathered per lane (one row gather beats V column gathers; the (m, V) *
    # (m, 1) products measured faster than repeating the weights V times)
    vary = v0.take(tri, axis=0)
    g1 = d1.take(tri, axis=0)
    g1 *= l1[:, None]
    g2 = d2.take(tri, axis=0)
    g2 *= l2[:, None]
    vary += g1
    vary += g2
    return vary
