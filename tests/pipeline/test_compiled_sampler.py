"""The compiled texture filter (pipeline/compiled_sampler.py, Numba) against the NumPy sampler,
its oracle: ``TextureSampler(snap, compiled=True)`` and ``(compiled=False)`` must return the
same float32 bits for every input.

* every min / mag filter (incl. the four mipmap filters) and every wrap_s x wrap_t pair;
* sizes 1x1, 1xN, Nx1, NPOT (REPEAT on NPOT sizes too: the modulo path) and POT, mipmap chains
  of NPOT textures;
* coordinates random, negative, on texel edges and one ulp either side, -0.0, NaN, +-inf,
  huge; per-lane explicit LOD (incl. NaN / inf) and bias; per-quad derivatives
  (``sample_quads``), zero, huge and NaN;
* a spy proves the kernels run, ``compiled=False`` and cube maps stay on NumPy.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("numba", reason="the compiled sampler needs Numba (pip install '.[fast]')")

from pywebgl.pipeline import compiled_sampler  # noqa: E402
from pywebgl.pipeline.gl import (  # noqa: E402
    CLAMP_TO_EDGE,
    LINEAR,
    LINEAR_MIPMAP_LINEAR,
    LINEAR_MIPMAP_NEAREST,
    MIRRORED_REPEAT,
    NEAREST,
    NEAREST_MIPMAP_LINEAR,
    NEAREST_MIPMAP_NEAREST,
    REPEAT,
    TEXTURE_2D,
    TEXTURE_CUBE_MAP,
)
from pywebgl.pipeline.sampler import TextureSampler  # noqa: E402
from pywebgl.renderer import TextureSnapshot  # noqa: E402

WRAPS = (REPEAT, CLAMP_TO_EDGE, MIRRORED_REPEAT)
WRAP_PAIRS = [(a, b) for a in WRAPS for b in WRAPS]
MIPMAPS = (NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR,
           LINEAR_MIPMAP_LINEAR)  # fmt: skip
SIZES = [(1, 1), (1, 9), (9, 1), (5, 3), (16, 8), (64, 32), (37, 100)]  # (width, height)


def _chain(rng, w: int, h: int, mip: bool) -> list[np.ndarray]:
    levels = [rng.integers(0, 256, (h, w, 4), dtype=np.uint8)]
    while mip and (w > 1 or h > 1):
        w, h = max(1, w // 2), max(1, h // 2)
        levels.append(rng.integers(0, 256, (h, w, 4), dtype=np.uint8))
    return levels


def _snap(rng, w, h, min_filter, mag_filter, wrap_s, wrap_t) -> TextureSnapshot:
    return TextureSnapshot(
        target=TEXTURE_2D, levels=[_chain(rng, w, h, min_filter in MIPMAPS)],
        min_filter=min_filter, mag_filter=mag_filter, wrap_s=wrap_s, wrap_t=wrap_t,
        complete=True,
    )  # fmt: skip


def _coords(rng, n: int, w: int, h: int) -> np.ndarray:
    """Random coordinates over a few repeats, then the edge cases in both columns."""
    c = rng.uniform(-3.0, 3.0, (n, 2)).astype(np.float32)
    f32 = np.float32
    special = [0.0, -0.0, 1.0, -1.0, 0.5, 2.0, -1e-8, 1e-8, 1 - 1e-7, np.nan, np.inf, -np.inf,
               1e30, -1e30, 3.4e38, -3.4e38, 16777217.0, -16777215.5]  # fmt: skip
    for size in (w, h):  # texel edges and centres, and one ulp either side
        k = np.arange(-2, size + 3, dtype=np.float32)
        for v in (k / f32(size), (k + f32(0.5)) / f32(size)):
            special.extend(v)
            special.extend(np.nextafter(v, f32(np.inf)))
            special.extend(np.nextafter(v, f32(-np.inf)))
    sp = np.array(special, dtype=np.float32)
    m = min(n, sp.size)
    c[:m, 0] = sp[:m]
    c[n - m :, 1] = sp[:m]
    c[rng.integers(0, n, n // 8), 0] = rng.choice(sp, n // 8)
    return c


def _same(a: np.ndarray, b: np.ndarray) -> None:
    assert a.dtype == np.float32 and b.dtype == np.float32
    np.testing.assert_array_equal(a.view(np.uint32), b.view(np.uint32))


def _pair(snap: TextureSnapshot) -> tuple[TextureSampler, TextureSampler]:
    ref, fast = TextureSampler(snap, compiled=False), TextureSampler(snap, compiled=True)
    assert not ref.compiled and fast.compiled
    return ref, fast


@pytest.mark.parametrize("size", SIZES)
@pytest.mark.parametrize("wraps", WRAP_PAIRS)
@pytest.mark.parametrize("filters", [(NEAREST, NEAREST), (LINEAR, LINEAR), (NEAREST, LINEAR),
                                     (LINEAR, NEAREST)])  # fmt: skip
def test_single_level_filters(size, wraps, filters):
    rng = np.random.default_rng(hash((size, wraps, filters)) % 2**32)
    w, h = size
    ref, fast = _pair(_snap(rng, w, h, filters[0], filters[1], *wraps))
    c = _coords(rng, 600, w, h)
    _same(ref.sample(c), fast.sample(c))
    # explicit lod around 0: min != mag splits the lanes into two groups (subsets)
    lod = rng.uniform(-1.0, 1.0, 600).astype(np.float32)
    lod[::7] = np.nan
    _same(ref.sample(c, lod=lod), fast.sample(c, lod=lod))


@pytest.mark.parametrize("size", [(1, 1), (1, 12), (13, 6), (16, 16), (40, 24)])
@pytest.mark.parametrize("wraps", WRAP_PAIRS)
@pytest.mark.parametrize("min_filter", MIPMAPS)
@pytest.mark.parametrize("mag_filter", [NEAREST, LINEAR])
def test_mipmapped_per_lane_levels(size, wraps, min_filter, mag_filter):
    rng = np.random.default_rng(hash((size, wraps, min_filter, mag_filter)) % 2**32)
    w, h = size
    ref, fast = _pair(_snap(rng, w, h, min_filter, mag_filter, *wraps))
    n = 800
    c = _coords(rng, n, w, h)
    lod = rng.uniform(-2.0, 8.0, n).astype(np.float32)
    lod[::11] = np.nan
    lod[1::13] = np.inf
    lod[2::17] = -np.inf
    lod[3::19] = np.round(lod[3::19] * 2) / 2  # ties: integral and half levels
    _same(ref.sample(c, lod=lod), fast.sample(c, lod=lod))
    for value in (0.0, 0.75, 2.0, 100.0):  # one level for all lanes (the scalar path)
        lv = np.full(n, value, np.float32)
        _same(ref.sample(c, lod=lv), fast.sample(c, lod=lv))
    bias = rng.uniform(-1.0, 3.0, n).astype(np.float32)
    _same(ref.sample(c, lod=lod, bias=bias), fast.sample(c, lod=lod, bias=bias))


@pytest.mark.parametrize("size", [(16, 16), (13, 6), (1, 8)])
@pytest.mark.parametrize("min_filter", MIPMAPS + (NEAREST, LINEAR))
@pytest.mark.parametrize("mag_filter", [NEAREST, LINEAR])
@pytest.mark.parametrize("wraps", [(REPEAT, REPEAT), (CLAMP_TO_EDGE, MIRRORED_REPEAT)])
def test_quads_and_derivatives(size, min_filter, mag_filter, wraps):
    rng = np.random.default_rng(hash((size, min_filter, mag_filter, wraps)) % 2**32)
    w, h = size
    ref, fast = _pair(_snap(rng, w, h, min_filter, mag_filter, *wraps))
    q = 300
    c = _coords(rng, 4 * q, w, h)
    for scale in (0.002, 0.05, 0.4):  # mostly magnified .. mostly minified
        dx = (rng.standard_normal((q, 2)) * scale).astype(np.float32)
        dy = (rng.standard_normal((q, 2)) * scale).astype(np.float32)
        dx[::23] = 0.0
        dx[1::29] = np.nan
        dy[2::31] = 1e30
        _same(ref.sample_quads(c, dx, dy), fast.sample_quads(c, dx, dy))
        bias = rng.uniform(-2.0, 2.0, 4 * q).astype(np.float32)
        _same(ref.sample_quads(c, dx, dy, bias=bias), fast.sample_quads(c, dx, dy, bias=bias))
        ddx, ddy = dx.repeat(4, axis=0), dy.repeat(4, axis=0)  # per-lane derivatives
        _same(ref.sample(c, ddx=ddx, ddy=ddy), fast.sample(c, ddx=ddx, ddy=ddy))


def test_kernels_run(monkeypatch):
    """A spy on the kernels: the compiled sampler calls them (single level, per-quad levels,
    the MIPMAP_LINEAR blend), the NumPy sampler and cube maps never do."""
    compiled_sampler.build()
    calls: dict[str, int] = {}
    kernels = dict(compiled_sampler._KERNELS)

    def spy(name):
        def run(*args):
            calls[name] = calls.get(name, 0) + 1
            return kernels[name](*args)

        return run

    monkeypatch.setattr(compiled_sampler, "_KERNELS", {k: spy(k) for k in kernels})
    rng = np.random.default_rng(7)
    c = rng.uniform(0, 1, (64, 2)).astype(np.float32)
    dx = np.full((16, 2), 0.3, np.float32)
    for min_filter, name in ((LINEAR, "filter_2d"), (LINEAR_MIPMAP_NEAREST, "filter_2d"),
                             (NEAREST_MIPMAP_LINEAR, "filter_2d_blend")):  # fmt: skip
        snap = _snap(rng, 8, 8, min_filter, LINEAR, REPEAT, REPEAT)
        calls.clear()
        TextureSampler(snap, compiled=False).sample_quads(c, dx, dx)
        assert calls == {}
        TextureSampler(snap, compiled=True).sample_quads(c, dx, dx)
        assert calls == {name: 1}
    faces = [[rng.integers(0, 256, (4, 4, 4), dtype=np.uint8)] for _ in range(6)]
    cube = TextureSnapshot(target=TEXTURE_CUBE_MAP, levels=faces, min_filter=NEAREST,
                           mag_filter=NEAREST, wrap_s=REPEAT, wrap_t=REPEAT, complete=True)  # fmt: skip
    calls.clear()
    sampler = TextureSampler(cube, compiled=True)
    assert not sampler.compiled
    sampler.sample(rng.uniform(-1, 1, (32, 3)).astype(np.float32))
    assert calls == {}


def test_default_follows_available(monkeypatch):
    """compiled=None: whatever pywebgl.pipeline.compiled.available() says."""
    from pywebgl.pipeline import compiled

    snap = _snap(np.random.default_rng(1), 4, 4, LINEAR, LINEAR, REPEAT, REPEAT)
    monkeypatch.setattr(compiled, "available", lambda: False)
    assert not TextureSampler(snap).compiled
    monkeypatch.setattr(compiled, "available", lambda: True)
    assert TextureSampler(snap).compiled


def test_live_texels():
    """Like the NumPy path, the kernel reads a single-level image in place (the renderer
    reuses such samplers while the API layer updates the array)."""
    rng = np.random.default_rng(3)
    snap = _snap(rng, 8, 8, NEAREST, NEAREST, REPEAT, REPEAT)
    ref, fast = _pair(snap)
    c = rng.uniform(0, 1, (50, 2)).astype(np.float32)
    _same(ref.sample(c), fast.sample(c))
    snap.levels[0][0][...] = rng.integers(0, 256, (8, 8, 4), dtype=np.uint8)
    _same(ref.sample(c), fast.sample(c))
