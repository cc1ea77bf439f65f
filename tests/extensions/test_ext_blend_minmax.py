"""EXT_blend_minmax: MIN_EXT / MAX_EXT blend equations, accepted only once enabled, blending
each channel to min(s, d) / max(s, d) with the blend factors ignored (EXT_blend_minmax spec;
WebGL 1.0 section 5.14.14)."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.pipeline.fragment_ops import blend, blend_lanes
from pywebgl.renderer import FixedFunctionState
from tests.extensions.drawing import clear, context, draw, pixels, quad

MIN_EXT, MAX_EXT = 0x8007, 0x8008


def test_constants_and_listing() -> None:
    gl = context("numpy")
    assert "EXT_blend_minmax" in gl.getSupportedExtensions()
    ext = gl.getExtension("EXT_blend_minmax")
    assert ext is gl.getExtension("ext_BLEND_minmax")  # same object, case-insensitive name
    assert (ext.MIN_EXT, ext.MAX_EXT) == (MIN_EXT, MAX_EXT)


@pytest.mark.parametrize("args", [(MIN_EXT,), (MAX_EXT,)])
def test_equations_rejected_before_enabling(args: tuple) -> None:
    gl = context("numpy")
    gl.blendEquation(*args)
    assert gl.getError() == gl.INVALID_ENUM
    gl.blendEquationSeparate(gl.FUNC_SUBTRACT, args[0])
    assert gl.getError() == gl.INVALID_ENUM
    gl.blendEquationSeparate(args[0], gl.FUNC_ADD)
    assert gl.getError() == gl.INVALID_ENUM
    assert gl.getParameter(gl.BLEND_EQUATION_RGB) == gl.FUNC_ADD  # a failed call changes nothing
    assert gl.getParameter(gl.BLEND_EQUATION_ALPHA) == gl.FUNC_ADD


def test_equations_accepted_once_enabled() -> None:
    gl = context("numpy")
    ext = gl.getExtension("EXT_blend_minmax")
    gl.blendEquation(ext.MIN_EXT)
    assert gl.getParameter(gl.BLEND_EQUATION) == MIN_EXT
    gl.blendEquationSeparate(ext.MAX_EXT, gl.FUNC_REVERSE_SUBTRACT)
    assert gl.getParameter(gl.BLEND_EQUATION_RGB) == MAX_EXT
    assert gl.getParameter(gl.BLEND_EQUATION_ALPHA) == gl.FUNC_REVERSE_SUBTRACT
    gl.blendEquation(0x8009)  # not an equation even with the extension
    assert gl.getError() == gl.INVALID_ENUM
    assert gl.getError() == gl.NO_ERROR


# clear (0.2, 0.4, 0.6, 0.8), source (0.8, 0.6, 0.4, 0.2) with blendFunc(ONE, ONE): the
# factors must not matter; each channel is min or max of the two encoded values
@pytest.mark.parametrize(
    ("eq_rgb", "eq_a", "expected"),
    [
        (MIN_EXT, MIN_EXT, [51, 102, 102, 51]),
        (MAX_EXT, MAX_EXT, [204, 153, 153, 204]),
        (MIN_EXT, MAX_EXT, [51, 102, 102, 204]),
        (MAX_EXT, MIN_EXT, [204, 153, 153, 51]),
        (MAX_EXT, 0x8006, [204, 153, 153, 255]),  # alpha FUNC_ADD: 0.8 + 0.2
        (0x800A, MIN_EXT, [153, 51, 0, 51]),  # rgb FUNC_SUBTRACT: s - d, clamped at 0
    ],
)
def test_blended_pixels(path: str, eq_rgb: int, eq_a: int, expected: list[int]) -> None:
    gl = context(path, 8, 8)
    gl.getExtension("EXT_blend_minmax")
    clear(gl, (0.2, 0.4, 0.6, 0.8))
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)
    gl.blendEquationSeparate(eq_rgb, eq_a)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1), (0.8, 0.6, 0.4, 0.2))
    assert gl.getError() == gl.NO_ERROR
    got = pixels(gl).reshape(-1, 4)
    assert (got == expected).all(), got[0]


def test_factors_are_ignored(path: str) -> None:
    gl = context(path, 8, 8)
    ext = gl.getExtension("EXT_blend_minmax")
    gl.enable(gl.BLEND)
    gl.blendEquation(ext.MAX_EXT)
    results = []
    for src, dst in ((gl.ZERO, gl.ZERO), (gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA),
                     (gl.CONSTANT_COLOR, gl.DST_COLOR), (gl.SRC_ALPHA_SATURATE, gl.ONE)):  # fmt: skip
        gl.blendFunc(src, dst)
        clear(gl, (0.5, 0.1, 0.9, 0.3))
        draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1), (0.25, 0.75, 0.5, 0.6))
        results.append(pixels(gl)[0, 0].tolist())
    assert results == [[128, 191, 230, 153]] * 4


def test_blend_functions_compute_min_and_max() -> None:
    """Both blend layouts (channel-major ``blend``, lane-major ``blend_lanes``) agree with
    np.minimum / np.maximum bit for bit, whatever the factors."""
    rng = np.random.default_rng(5)
    src = rng.random((4, 257), dtype=np.float32)
    dst = rng.random((4, 257), dtype=np.float32)
    for eq_rgb, eq_a in ((MIN_EXT, MIN_EXT), (MAX_EXT, MAX_EXT), (MIN_EXT, MAX_EXT)):
        state = FixedFunctionState(blend=True, blend_equation=(eq_rgb, eq_a),
                                   blend_func=(0x0302, 0x0303, 0x0306, 0x0304))  # fmt: skip
        out = blend(state, src, dst)
        ref_rgb = (np.minimum if eq_rgb == MIN_EXT else np.maximum)(src[:3], dst[:3])
        ref_a = (np.minimum if eq_a == MIN_EXT else np.maximum)(src[3], dst[3])
        assert np.array_equal(out[:3], ref_rgb) and np.array_equal(out[3], ref_a)
        if eq_rgb == eq_a:
            lanes = blend_lanes(state, np.ascontiguousarray(src.T), np.ascontiguousarray(dst.T))
            assert np.array_equal(lanes, out.T)
