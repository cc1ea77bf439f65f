"""GEOM round-2 speed paths (run detection, run-wise depth keys, quads from a grid) equal
the general paths bit for bit."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from test_speed_paths_geom import _reference_fragments

from pywebgl.pipeline import interpolate, rasterize, setup
from pywebgl.pipeline.batches import KIND_TRIANGLE, PrimitiveBatch, WindowVertices
from pywebgl.pipeline.framebuffer import quantize_depth
from pywebgl.renderer import FixedFunctionState

W = H = 64


def _same(a, b) -> None:
    a, b = np.asarray(a), np.asarray(b)
    assert a.dtype == b.dtype and a.shape == b.shape
    assert a.tobytes() == b.tobytes()


def _rle(tri: np.ndarray) -> list[tuple[int, int, int]]:
    out, a = [], 0
    for i in range(1, tri.shape[0] + 1):
        if i == tri.shape[0] or tri[i] != tri[a]:
            out.append((int(tri[a]), a, i))
            a = i
    return out


@pytest.mark.parametrize("order", ["sorted", "gaps", "shuffled", "blocks"])
def test_runs_equal_run_length_encoding(order):
    rng = np.random.default_rng(11)
    for _trial in range(300):
        n = int(rng.integers(1, 9000))
        k = int(rng.integers(1, 12))
        tri = np.sort(rng.integers(0, k, n)) + int(rng.integers(0, 5))
        if order == "gaps":
            tri = tri * int(rng.integers(2, 4))
        elif order == "shuffled":
            tri = rng.permutation(tri)
        elif order == "blocks":  # runs of lanes, values out of order (and repeated)
            tri = np.repeat(rng.integers(0, 6, 4), rng.integers(1, n // 4 + 2, 4))
        ref = _rle(tri)
        got = interpolate._runs(tri)
        if got is None:
            assert len(ref) > max(interpolate._MAX_RUNS, tri.shape[0] >> 11)
        else:
            assert got == ref
            assert all(isinstance(v, int) for r in got for v in r)


def test_sorted_runs_verify_candidates():
    # searchsorted assumes sorted lanes: anything else is declined, never mis-split
    tri = np.array([3, 5, 4, 5, 5, 7], np.int64)
    assert interpolate._sorted_runs(tri, 3, 7, 8) is None
    tri = np.array([3, 3, 6, 6, 4, 7], np.int64)
    assert interpolate._sorted_runs(tri, 3, 7, 8) is None
    tri = np.array([3, 3, 5, 5, 5, 7], np.int64)
    assert interpolate._sorted_runs(tri, 3, 7, 8) == [(3, 0, 2), (5, 2, 5), (7, 5, 6)]
    assert interpolate._sorted_runs(tri, 3, 7, 2) is None


def _setup_with_z(rng, t: int, zlo: float, zhi: float, size: int = 160):
    x = rng.choice([-30.0, size + 30.0, size / 2], 3 * t) + rng.uniform(-9, 9, 3 * t)
    y = rng.choice([-30.0, size + 30.0, size / 2], 3 * t) + rng.uniform(-9, 9, 3 * t)
    z = rng.uniform(zlo, zhi, 3 * t).astype(np.float32).astype(np.float64)
    fx = np.rint(x * setup.ONE).astype(np.int64)
    fy = np.rint(y * setup.ONE).astype(np.int64)
    win = WindowVertices(fx, fy, x, y, z, np.ones(3 * t))
    verts = np.arange(3 * t, dtype=np.int64).reshape(t, 3)
    prims = PrimitiveBatch(KIND_TRIANGLE, verts, np.arange(t, dtype=np.int64), 0)
    st = FixedFunctionState(viewport=(0, 0, size, size))
    return setup.setup_triangles(prims, win, st, (0, 0, size, size), 24)


@pytest.mark.parametrize("bits", [16, 24])
@pytest.mark.parametrize("zlo,zhi", [(0.2, 0.7), (-0.5, 1.5), (0.0, 1.0)])
@pytest.mark.parametrize("table_run", [1, 2048, 1 << 40])
def test_run_keys_equal_quantized_plane_z(monkeypatch, bits, zlo, zhi, table_run):
    # per run: tables (clamp skipped where provably a no-op) or arithmetic, float32 steps
    rng = np.random.default_rng(12)
    monkeypatch.setattr(interpolate, "_TABLE_RUN", table_run)
    for _trial in range(10):
        s = _setup_with_z(rng, int(rng.integers(1, 5)), zlo, zhi)
        covs = list(rasterize.rasterize(s, (0, 0, 160, 160), chunk=1 << 20))
        if not covs:
            continue
        tri, px, py = covs[0].tri, covs[0].px, covs[0].py
        assert interpolate._runs(tri) is not None
        p = s.planes
        z = p[6].take(tri) + p[7].take(tri) * px + p[8].take(tri) * py
        ref = quantize_depth(np.minimum(np.maximum(z, 0.0), 1.0), bits)
        got = interpolate.plane_z_keys(dataclasses.replace(s), tri, px, py, bits)
        _same(got, ref)
        got[:] = 0  # a new, writable array


@pytest.mark.parametrize("bits", [16, 24])
def test_run_keys_special_planes(bits):
    # NaN and infinite planes, signed zeros: the clamp and fmax/fmin keep their effect
    rng = np.random.default_rng(13)
    for c in ([np.nan, 0.0, 0.0], [0.5, np.inf, 0.0], [-0.0, -0.0, 0.0], [-0.0, -1e-3, -0.0],
              [0.0, 1e-3, 0.0], [1.0, 0.0, 1e-9], [0.5, 1e300, -1e300]):  # fmt: skip
        s = _setup_with_z(rng, 2, 0.2, 0.7)
        s.planes[6:9, 0] = c
        n = 5000
        tri = np.repeat(np.array([0, 1], np.int64), [3000, n - 3000])
        px = rng.integers(0, 60, n)
        py = np.sort(rng.integers(0, 60, n))
        px[:3] = 0
        py[:3] = 0
        with np.errstate(all="ignore"):
            p = s.planes
            z = p[6].take(tri) + p[7].take(tri) * px + p[8].take(tri) * py
            ref = quantize_depth(np.minimum(np.maximum(z, 0.0), 1.0), bits)
            _same(interpolate.plane_z_keys(dataclasses.replace(s), tri, px, py, bits), ref)


def _quads_ref(monkeypatch, tri, px, py):
    monkeypatch.setattr(interpolate, "_GRID_LIMIT", -(1 << 40))
    try:
        assert interpolate._grid_quads(tri, px, py) is None
        return interpolate.make_quads(tri, px, py)
    finally:
        monkeypatch.undo()


@pytest.mark.parametrize("order", ["rows", "sorted", "shuffled"])
def test_grid_quads_equal_sorted_quads(monkeypatch, order):
    rng = np.random.default_rng(14)
    used = 0
    for _trial in range(400):
        n = int(rng.integers(1, 500))
        tri = np.sort(rng.integers(0, int(rng.integers(1, 6)), n)) + int(rng.integers(0, 3))
        px = rng.integers(0, int(rng.integers(1, 40)), n) + int(rng.integers(0, 3))
        py = rng.integers(0, int(rng.integers(1, 40)), n) + int(rng.integers(0, 3))
        if order == "rows":  # the rasterizer's order (duplicates kept: they merge)
            o = np.lexsort((px, py, tri))
            tri, px, py = tri[o], px[o], py[o]
        elif order == "shuffled":
            o = rng.permutation(n)
            tri, px, py = tri[o], px[o], py[o]
        used += interpolate._grid_quads(tri, px, py) is not None
        got = interpolate.make_quads(tri, px, py)
        ref = _quads_ref(monkeypatch, tri, px, py)
        for g, r in zip(got, ref, strict=True):
            _same(g, r)
    if order != "shuffled":
        assert used > 300


def test_grid_quads_on_rasterizer_chunks(monkeypatch):
    rng = np.random.default_rng(15)
    for ntri in (1, 2, 7):
        s = _setup_with_z(rng, ntri, 0.2, 0.7, size=W)
        for cov in rasterize.rasterize(s, (0, 0, W, H), chunk=301):
            assert interpolate._grid_quads(cov.tri, cov.px, cov.py) is not None
            got = interpolate.make_quads(cov.tri, cov.px, cov.py)
            ref = _quads_ref(monkeypatch, cov.tri, cov.px, cov.py)
            for g, r in zip(got, ref, strict=True):
                _same(g, r)


def test_grid_quads_decline():
    one = np.zeros(3, np.int64)
    assert interpolate._grid_quads(one, np.array([-1, 0, 1]), one) is None  # negative
    assert interpolate._grid_quads(one, one.astype(np.int32), one) is None  # other dtypes
    far = np.array([0, 5000, 9999], np.int64)
    assert interpolate._grid_quads(one, far, far) is None  # a large grid
    tri = np.array([1, 1, 0], np.int64)  # primitives out of order
    assert interpolate._grid_quads(tri, one, one) is None


def _random_tris(rng, t: int):
    x = rng.uniform(-0.2 * W, 1.3 * W, 3 * t)
    y = rng.uniform(-0.2 * H, 1.3 * H, 3 * t)
    z = rng.uniform(0.0, 1.0, 3 * t).astype(np.float32).astype(np.float64)
    inv_w = rng.uniform(0.2, 2.0, 3 * t)
    if t > 1:
        inv_w[3:6] = [1.0, 1e-30, 1e30]  # extreme perspective: huge or tiny weights
    fx = np.rint(x * setup.ONE).astype(np.int64)
    fy = np.rint(y * setup.ONE).astype(np.int64)
    win = WindowVertices(fx, fy, x, y, z, inv_w)
    verts = np.arange(3 * t, dtype=np.int64).reshape(t, 3)
    prims = PrimitiveBatch(KIND_TRIANGLE, verts, np.arange(t, dtype=np.int64), 0)
    st = FixedFunctionState(viewport=(0, 0, W, H))
    return setup.setup_triangles(prims, win, st, (0, 0, W, H), 24), win


def _plain_varyings(s, win, varyings, tri, px, py):
    """The general per-lane formula (shared with test_speed_paths_geom)."""
    return _reference_fragments(s, win, varyings, tri, px, py, False, False)[2]


@pytest.mark.parametrize("quads", [False, True])
def test_flat_varying_components_equal_interpolation(monkeypatch, quads):
    # components equal at a primitive's three vertices are copied (v0 != 0, finite l)
    monkeypatch.setattr(interpolate, "_FLAT_LANES", 0)
    rng = np.random.default_rng(16)
    specials = [0.75, -2.0, 0.0, -0.0, np.inf, np.nan, 1e-40]
    for _trial in range(40):
        t = int(rng.integers(1, 4))
        s, win = _random_tris(rng, t)
        nv = int(rng.integers(2, 7))
        varyings = rng.standard_normal((3 * t, nv)).astype(np.float32)
        for tt in range(t):
            for k in rng.choice(nv, int(rng.integers(1, nv + 1)), replace=False):
                varyings[3 * tt : 3 * tt + 3, k] = rng.choice(specials)
        covs = list(rasterize.rasterize(s, (0, 0, W, H), chunk=1 << 20))
        if not covs:
            continue
        tri, px, py = covs[0].tri, covs[0].px, covs[0].py
        covered = None
        if quads:
            tri, px, py, covered = interpolate.make_quads(tri, px, py)
        with np.errstate(all="ignore"):
            ref = _plain_varyings(s, win, varyings, tri, px, py)
            fb = interpolate.build_fragments(dataclasses.replace(s), win, varyings, tri, px, py,
                                             covered, quads, need_z=False,
                                             need_frag_coord=False)  # fmt: skip
        _same(fb.varyings, ref)


@pytest.mark.parametrize("bits", [16, 24])
@pytest.mark.parametrize("flat", [True, False])
def test_plane_z_sort_keys_equal_composition(bits, flat):
    rng = np.random.default_rng(17)
    prim_bits, top = 33, (1 << 33) - 1
    for ntri in (1, 2, 12):
        s = _setup_with_z(rng, ntri, -0.2, 1.2, size=W)
        if flat:
            s.planes[6] = rng.choice([0.25, 0.7, -0.5, 1.25, 0.0], s.count)
            s.planes[7] = 0.0
            s.planes[8] = -0.0
        n = 3000
        tri = np.sort(rng.integers(0, s.count, n))
        px = rng.integers(0, W, n)
        py = rng.integers(0, H, n)
        for order in (np.arange(n), rng.permutation(n)):
            args = (tri[order], px[order], py[order])
            zk = interpolate.plane_z_keys(dataclasses.replace(s), *args, bits)
            for flip in (None, 1 << 20):
                for tp in (None, top):
                    z = zk if flip is None else flip - zk
                    ref = (z << prim_bits) | (args[0] if tp is None else tp - args[0])
                    got = interpolate.plane_z_sort_keys(dataclasses.replace(s), *args, bits,
                                                        prim_bits, flip, tp)  # fmt: skip
                    _same(got, ref)
