"""EXT_texture_filter_anisotropic: TEXTURE_MAX_ANISOTROPY_EXT's rules and limit, and
anisotropic filtering as Chromium (SwiftShader) does it: A = min(Pmax^2 / area, max),
N = round(A) bilinear taps spread evenly along the major axis at the level of detail
log2(Pmax / A) (``pywebgl/pipeline/anisotropic.py``)."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.pipeline.sampler import TextureSampler
from pywebgl.renderer import TextureSnapshot
from pywebgl.webgl import enums as E
from tests.extensions.texture_draw import context, draw_quad, program, texture

MAX_ANISO, MAX_MAX_ANISO = 0x84FE, 0x84FF


def test_parameter_needs_the_extension():
    gl = context()
    texture(gl)
    gl.texParameterf(gl.TEXTURE_2D, MAX_ANISO, 4.0)
    assert gl.getError() == gl.INVALID_ENUM
    assert gl.getTexParameter(gl.TEXTURE_2D, MAX_ANISO) is None
    assert gl.getError() == gl.INVALID_ENUM
    assert gl.getParameter(MAX_MAX_ANISO) is None
    assert gl.getError() == gl.INVALID_ENUM


def test_parameter_values_and_limit():
    gl = context()
    ext = gl.getExtension("EXT_texture_filter_anisotropic")
    assert (ext.TEXTURE_MAX_ANISOTROPY_EXT, ext.MAX_TEXTURE_MAX_ANISOTROPY_EXT) == (
        MAX_ANISO, MAX_MAX_ANISO)  # fmt: skip
    assert gl.getParameter(MAX_MAX_ANISO) == 16.0
    texture(gl)
    assert gl.getTexParameter(gl.TEXTURE_2D, MAX_ANISO) == 1.0
    gl.texParameterf(gl.TEXTURE_2D, MAX_ANISO, 0.5)
    assert gl.getError() == gl.INVALID_VALUE
    gl.texParameteri(gl.TEXTURE_2D, MAX_ANISO, 0)
    assert gl.getError() == gl.INVALID_VALUE
    assert gl.getTexParameter(gl.TEXTURE_2D, MAX_ANISO) == 1.0
    gl.texParameterf(gl.TEXTURE_2D, MAX_ANISO, 2.5)
    assert gl.getError() == gl.NO_ERROR
    assert gl.getTexParameter(gl.TEXTURE_2D, MAX_ANISO) == 2.5
    gl.texParameteri(gl.TEXTURE_2D, MAX_ANISO, 64)  # kept; clamped to 16 when sampling
    assert gl.getTexParameter(gl.TEXTURE_2D, MAX_ANISO) == 64.0


def _striped_levels(width: int, height: int) -> list[np.ndarray]:
    """Level k's texel in column c has red 10 * c + k."""
    levels = []
    w, h, k = width, height, 0
    while True:
        img = np.zeros((h, w, 4), np.uint8)
        img[..., 0] = (10 * np.arange(w) + k)[None, :]
        img[..., 3] = 255
        levels.append(img)
        if w == 1 and h == 1:
            return levels
        w, h, k = max(w // 2, 1), max(h // 2, 1), k + 1


@pytest.mark.parametrize(
    ("aniso", "red"),
    [
        (1.0, 22),  # isotropic: rho = 4 -> level 2 (4 wide), s = 0.5 -> column 2
        # A = 16 / 4 = 4, N = 4, lambda 0: taps at s = 0.5 + 0.25 * (-3/8, -1/8, 1/8, 3/8),
        # the centres of level-0 columns 6, 7, 8, 9 -> mean 75
        (16.0, 75),
        # A = 2, lambda = log2(4 / 2) = 1: level 1 (8 wide), taps at s = 0.5 -+ 1/16, the
        # centres of columns 3 and 4 -> (31 + 41) / 2
        (2.0, 36),
    ],
)
def test_taps_along_the_major_axis_hand_computed(aniso, red):
    snap = TextureSnapshot(E.TEXTURE_2D, [_striped_levels(16, 16)], E.NEAREST_MIPMAP_NEAREST,
                           E.NEAREST, E.CLAMP_TO_EDGE, E.CLAMP_TO_EDGE, True,
                           max_anisotropy=aniso)  # fmt: skip
    sampler = TextureSampler(snap, compiled=None)
    if aniso > 1.0:
        assert not sampler.compiled  # anisotropic filtering runs in NumPy
    # 4 texels per pixel along x, 1 along y
    got = sampler.sample(np.array([[0.5, 0.5]], np.float32),
                         ddx=np.array([[0.25, 0.0]], np.float32),
                         ddy=np.array([[0.0, 1.0 / 16.0]], np.float32))  # fmt: skip
    assert got[0, 0] * 255 == pytest.approx(red, abs=1e-3)


def test_anisotropic_draw():
    """A 16x4 texture on a 4x4 canvas: 4 texels per pixel along x, 1 along y.  Pixel column 0
    (s = 1/8) averages the centres of level-0 columns 0..3 (red 15) with 16x anisotropy;
    isotropic filtering reads level 2 (4x1), column 0 (red 2)."""
    gl = context(4, 4)
    gl.getExtension("EXT_texture_filter_anisotropic")
    prog = program(gl)
    texture(gl, gl.NEAREST_MIPMAP_NEAREST, gl.NEAREST)
    for k, img in enumerate(_striped_levels(16, 4)):
        h, w = img.shape[:2]
        gl.texImage2D(gl.TEXTURE_2D, k, gl.RGBA, w, h, 0, gl.RGBA, gl.UNSIGNED_BYTE, img)
    assert draw_quad(gl, prog)[0, 0, 0] == 2
    gl.texParameterf(gl.TEXTURE_2D, MAX_ANISO, 16.0)
    px = draw_quad(gl, prog)
    np.testing.assert_array_equal(px[:, 0, 0], 15)
    # column 1: s = 3/8, u = 6 -> columns 4..7 -> mean 55
    np.testing.assert_array_equal(px[:, 1, 0], 55)


def test_anisotropy_filters_bilinearly_even_when_isotropic():
    """SwiftShader filters each tap bilinearly once anisotropy is on, whatever the filters
    say: an isotropic footprint (N = 1) on a NEAREST texture blends neighbouring texels."""
    img = np.zeros((1, 2, 4), np.uint8)
    img[0, 1] = 255
    snap = TextureSnapshot(E.TEXTURE_2D, [[img]], E.NEAREST, E.NEAREST, E.CLAMP_TO_EDGE,
                           E.CLAMP_TO_EDGE, True, max_anisotropy=4.0)  # fmt: skip
    sampler = TextureSampler(snap, compiled=None)
    coords = np.array([[0.5, 0.5]], np.float32)
    d = np.array([[0.1, 0.0]], np.float32), np.array([[0.0, 0.1]], np.float32)
    got = sampler.sample(coords, ddx=d[0], ddy=d[1])
    np.testing.assert_allclose(got[0], [0.5, 0.5, 0.5, 0.5], atol=1e-6)
    iso = TextureSampler(TextureSnapshot(E.TEXTURE_2D, [[img]], E.NEAREST, E.NEAREST,
                                         E.CLAMP_TO_EDGE, E.CLAMP_TO_EDGE, True), compiled=False)
    np.testing.assert_array_equal(iso.sample(coords, ddx=d[0], ddy=d[1])[0], [1, 1, 1, 1])
