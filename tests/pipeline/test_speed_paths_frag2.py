"""Fast paths of round 2 (FRAG2): per-lane alpha blend factors applied by one C-order ufunc
call over the transposed lanes give the float32 values of the spread-and-multiply
reference, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.pipeline import fragment_ops as fo
from pywebgl.pipeline import gl
from pywebgl.pipeline.framebuffer import decode_color
from pywebgl.renderer import FixedFunctionState

F32 = np.float32
ALPHA_FACTORS = (gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.DST_ALPHA, gl.ONE_MINUS_DST_ALPHA)
EQUATIONS = (gl.FUNC_ADD, gl.FUNC_SUBTRACT, gl.FUNC_REVERSE_SUBTRACT)


def _reference(state: FixedFunctionState, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """``blend_lanes`` with every alpha factor spread to its lane's four channels first."""
    s, d = src.reshape(-1), dst.reshape(-1)

    def factor(f: int):
        alpha = {
            gl.SRC_ALPHA: lambda: s[3::4],
            gl.ONE_MINUS_SRC_ALPHA: lambda: 1.0 - s[3::4],
            gl.DST_ALPHA: lambda: d[3::4],
            gl.ONE_MINUS_DST_ALPHA: lambda: 1.0 - d[3::4],
        }
        if f in alpha:
            return np.repeat(alpha[f](), 4)
        return {gl.ZERO: 0.0, gl.ONE: 1.0, gl.SRC_COLOR: s, gl.DST_COLOR: d}[f]

    out = np.empty_like(s)
    fo._equation(
        state.blend_equation[0],
        fo._term(s, factor(state.blend_func[0])),
        fo._term(d, factor(state.blend_func[1])),
        out,
    )
    return out.reshape(src.shape)


@pytest.mark.parametrize("k", [1, 7, 1000])
@pytest.mark.parametrize("eq", EQUATIONS)
def test_alpha_factors_in_one_call_equal_spread_reference(k, eq):
    rng = np.random.default_rng(k)
    src = rng.uniform(0.0, 1.0, (k, 4)).astype(F32)
    src[::5, 3] = 0.0
    src[1::7, 3] = 1.0
    dst = decode_color(rng.integers(0, 256, (k, 4), dtype=np.uint8), "RGBA8", F32)
    others = (gl.ZERO, gl.ONE, gl.SRC_COLOR, gl.DST_COLOR)
    pairs = [(a, b) for a in ALPHA_FACTORS for b in ALPHA_FACTORS + others]
    pairs += [(b, a) for a in ALPHA_FACTORS for b in others]
    for fs, fd in pairs:
        state = FixedFunctionState(blend=True, blend_func=(fs, fd, fs, fd),
                                   blend_equation=(eq, eq))  # fmt: skip
        got = fo.blend_lanes(state, src, dst)
        want = _reference(state, src, dst)
        assert got.dtype == want.dtype == F32
        assert got.tobytes() == want.tobytes(), (fs, fd)


def test_lane_term_equals_repeat_multiply():
    rng = np.random.default_rng(3)
    x = rng.uniform(-2.0, 2.0, 4 * 513).astype(F32)
    a = rng.uniform(0.0, 1.0, 513).astype(F32)
    got = fo._lane_term(x, fo._LaneAlpha(a))
    assert got.tobytes() == (x * np.repeat(a, 4)).tobytes()


@pytest.mark.parametrize(
    ("minf", "magf"),
    [(gl.LINEAR_MIPMAP_NEAREST, gl.LINEAR), (gl.LINEAR_MIPMAP_LINEAR, gl.LINEAR),
     (gl.NEAREST_MIPMAP_NEAREST, gl.NEAREST), (gl.NEAREST_MIPMAP_LINEAR, gl.NEAREST),
     (gl.LINEAR_MIPMAP_NEAREST, gl.NEAREST), (gl.NEAREST_MIPMAP_LINEAR, gl.LINEAR)],
)  # fmt: skip
def test_level_per_quad_equals_level_per_lane(minf, magf):
    """The quad path selects mip levels once per quad (``_minify(..., quads=True)``): the
    same results as per-lane derivatives, for uniform and varying levels."""
    from pywebgl.pipeline import sampler as smp
    from pywebgl.renderer import TextureSnapshot

    rng = np.random.default_rng(21)
    levels = [rng.integers(0, 256, (s, s, 4), dtype=np.uint8) for s in (32, 16, 8, 4, 2, 1)]
    snap = TextureSnapshot(gl.TEXTURE_2D, [levels], minf, magf, gl.REPEAT, gl.REPEAT, True)
    sampler = smp.TextureSampler(snap)
    coords = rng.uniform(-1, 2, (1024, 2)).astype(F32)
    for scale in (1e-3, 0.02, 0.05, 0.1, 0.5, 3.0):
        for spread in (0.0, 1.0):
            base = rng.standard_normal((1, 2)) * scale
            dq = (base + spread * rng.standard_normal((256, 2)) * scale).astype(F32)
            dyq = (base + spread * rng.standard_normal((256, 2)) * scale).astype(F32)
            dq[::37] = np.nan
            a = sampler.sample_quads(coords, dq, dyq)
            b = sampler.sample(coords, ddx=dq.repeat(4, axis=0), ddy=dyq.repeat(4, axis=0))
            assert a.tobytes() == b.tobytes(), (scale, spread)
