"""WEBGL_depth_texture, texture side: which texImage2D calls make depth textures, the calls
that may not touch them, their storage (float32 depth + uint8 stencil) and sampling as
(d, d, d, 1) with NEAREST and LINEAR filtering."""

from __future__ import annotations

import numpy as np
import pytest

from tests.extensions.texture_draw import context, draw_quad, program, texture

U24_8 = 0x84FA


@pytest.fixture
def gl():
    return context(4, 4)


CASES = [("DEPTH_COMPONENT", "UNSIGNED_SHORT"), ("DEPTH_COMPONENT", "UNSIGNED_INT"),
         ("DEPTH_STENCIL", "UNSIGNED_INT_24_8_WEBGL")]  # fmt: skip


def enums(gl, fmt, ty):
    return getattr(gl, fmt), (U24_8 if ty == "UNSIGNED_INT_24_8_WEBGL" else getattr(gl, ty))


@pytest.mark.parametrize(("fmt", "ty"), CASES)
def test_depth_formats_need_the_extension(gl, fmt, ty):
    f, t = enums(gl, fmt, ty)
    texture(gl)
    gl.texImage2D(gl.TEXTURE_2D, 0, f, 1, 1, 0, f, t, None)
    # an unknown format: INVALID_ENUM (Chromium says INVALID_VALUE; the conformance pages
    # accept either, and pywebgl reports every unknown internalformat as INVALID_ENUM)
    assert gl.getError() == gl.INVALID_ENUM
    ext = gl.getExtension("WEBGL_depth_texture")
    assert ext.UNSIGNED_INT_24_8_WEBGL == U24_8
    gl.texImage2D(gl.TEXTURE_2D, 0, f, 1, 1, 0, f, t, None)
    assert gl.getError() == gl.NO_ERROR


@pytest.mark.parametrize(("fmt", "ty"), CASES)
def test_depth_texture_rules(gl, fmt, ty):
    gl.getExtension("WEBGL_depth_texture")
    f, t = enums(gl, fmt, ty)
    cube = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, cube)
    gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X, 0, f, 1, 1, 0, f, t, None)
    assert gl.getError() == gl.INVALID_OPERATION  # TEXTURE_2D only
    tex = texture(gl)
    gl.texImage2D(gl.TEXTURE_2D, 1, f, 1, 1, 0, f, t, None)
    assert gl.getError() == gl.INVALID_OPERATION  # level 0 only
    view = np.zeros(1, np.uint16 if ty == "UNSIGNED_SHORT" else np.uint32)
    gl.texImage2D(gl.TEXTURE_2D, 0, f, 1, 1, 0, f, t, view)
    assert gl.getError() == gl.INVALID_OPERATION  # data must be null
    gl.texImage2D(gl.TEXTURE_2D, 0, f, f, t, np.zeros((1, 1, 4), np.uint8))
    assert gl.getError() == gl.INVALID_OPERATION  # no DOM sources
    gl.texImage2D(gl.TEXTURE_2D, 0, f, 1, 1, 0, f, gl.UNSIGNED_BYTE, None)
    assert gl.getError() == gl.INVALID_OPERATION  # not a depth type
    gl.copyTexImage2D(gl.TEXTURE_2D, 0, f, 0, 0, 1, 1, 0)
    assert gl.getError() in (gl.INVALID_ENUM, gl.INVALID_OPERATION)
    assert tex._level(gl.TEXTURE_2D, 0) is None
    gl.texImage2D(gl.TEXTURE_2D, 0, f, 2, 2, 0, f, t, None)
    assert gl.getError() == gl.NO_ERROR
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 1, 1, f, t, view)
    assert gl.getError() == gl.INVALID_OPERATION
    gl.copyTexSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1)
    assert gl.getError() == gl.INVALID_OPERATION
    gl.generateMipmap(gl.TEXTURE_2D)
    assert gl.getError() == gl.INVALID_OPERATION


@pytest.mark.parametrize(("fmt", "ty"), CASES)
def test_depth_storage_contract(gl, fmt, ty):
    gl.getExtension("WEBGL_depth_texture")
    f, t = enums(gl, fmt, ty)
    tex = texture(gl)
    gl.texImage2D(gl.TEXTURE_2D, 0, f, 3, 2, 0, f, t, None)
    lv = tex._level(gl.TEXTURE_2D, 0)
    assert lv.data.dtype == np.float32 and lv.data.shape == (2, 3)
    assert not lv.data.any()
    if fmt == "DEPTH_STENCIL":
        assert lv.stencil is not None and lv.stencil.dtype == np.uint8
        assert lv.stencil.shape == (2, 3)
    else:
        assert lv.stencil is None


def _depth_texture(gl, filt):
    gl.getExtension("WEBGL_depth_texture")
    tex = texture(gl, filt, filt)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.DEPTH_COMPONENT, 2, 2, 0, gl.DEPTH_COMPONENT,
                  gl.UNSIGNED_INT, None)  # fmt: skip
    # what rendering into it as a depth attachment leaves: row 0 = bottom
    tex._level(gl.TEXTURE_2D, 0).data[...] = [[0.2, 0.6], [0.4, 0.8]]
    return tex


def test_depth_samples_as_luminance(gl):
    prog = program(gl)
    _depth_texture(gl, gl.NEAREST)
    px = draw_quad(gl, prog).astype(int)
    expect = np.round(np.array([[0.2, 0.2, 0.6, 0.6], [0.2, 0.2, 0.6, 0.6],
                                [0.4, 0.4, 0.8, 0.8], [0.4, 0.4, 0.8, 0.8]]) * 255)  # fmt: skip
    for c in range(3):
        np.testing.assert_array_equal(px[..., c], expect)
    np.testing.assert_array_equal(px[..., 3], 255)


def test_depth_linear_filtering(gl):
    """4x4 canvas over a 2x2 texture: pixel centres at s = 1/8, 3/8, 5/8, 7/8 -> texel
    coordinates 0.25 .. 1.75; CLAMP_TO_EDGE keeps the outer pixels on the edge texels and the
    inner ones blend 3:1 (u - 1/2 = 0.25 -> weights 0.75 / 0.25)."""
    prog = program(gl)
    _depth_texture(gl, gl.LINEAR)
    px = draw_quad(gl, prog)[..., 0].astype(int)
    w = np.array([0.0, 0.25, 0.75, 1.0])  # weight of the second texel per pixel column
    rows = np.array([[0.2, 0.6], [0.4, 0.8]])
    bottom = rows[0, 0] * (1 - w) + rows[0, 1] * w
    top = rows[1, 0] * (1 - w) + rows[1, 1] * w
    expect = np.array([bottom * (1 - v) + top * v for v in w]) * 255
    np.testing.assert_allclose(px, expect, atol=1.0)  # 8-bit rounding of the blend
