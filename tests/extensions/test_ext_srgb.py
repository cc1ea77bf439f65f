"""EXT_sRGB, texture side: SRGB_EXT / SRGB_ALPHA_EXT textures store the encoded bytes and
sample as linear values, decoded before filtering; generateMipmap on them is refused."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.pipeline.sampler import TextureSampler
from pywebgl.renderer import TextureSnapshot
from pywebgl.webgl import enums as E
from tests.extensions.texture_draw import context, draw_quad, program, texture

SRGB, SRGB_ALPHA = 0x8C40, 0x8C42


def srgb_to_linear(byte: float) -> float:
    c = byte / 255.0
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


@pytest.fixture
def gl():
    return context(2, 2)


def test_srgb_formats_need_the_extension_and_unsigned_byte(gl):
    tex = texture(gl)
    gl.texImage2D(gl.TEXTURE_2D, 0, SRGB, 1, 1, 0, SRGB, gl.UNSIGNED_BYTE, None)
    # an unknown format: INVALID_ENUM (Chromium says INVALID_VALUE; the conformance pages
    # accept either, and pywebgl reports every unknown internalformat as INVALID_ENUM)
    assert gl.getError() == gl.INVALID_ENUM
    ext = gl.getExtension("EXT_sRGB")
    assert (ext.SRGB_EXT, ext.SRGB_ALPHA_EXT, ext.SRGB8_ALPHA8_EXT) == (SRGB, SRGB_ALPHA, 0x8C43)
    assert ext.FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING_EXT == 0x8210
    gl.texImage2D(gl.TEXTURE_2D, 0, SRGB, 1, 1, 0, SRGB, gl.UNSIGNED_SHORT_5_6_5, None)
    assert gl.getError() == gl.INVALID_OPERATION
    gl.texImage2D(gl.TEXTURE_2D, 0, SRGB_ALPHA, 1, 1, 0, SRGB, gl.UNSIGNED_BYTE, None)
    assert gl.getError() == gl.INVALID_OPERATION  # internalformat != format
    gl.texImage2D(gl.TEXTURE_2D, 0, SRGB, 1, 1, 0, SRGB, gl.UNSIGNED_BYTE,
                  np.array([188, 13, 255], np.uint8))  # fmt: skip
    assert gl.getError() == gl.NO_ERROR
    lv = tex._level(gl.TEXTURE_2D, 0)
    assert lv.data.dtype == np.uint8
    np.testing.assert_array_equal(lv.data[0, 0], [188, 13, 255, 255])  # bytes as uploaded


def test_sampling_decodes_to_linear(gl):
    gl.getExtension("EXT_sRGB")
    prog = program(gl)
    texture(gl)
    pixels = np.array([188, 54, 133, 100] * 4, np.uint8)
    gl.texImage2D(gl.TEXTURE_2D, 0, SRGB_ALPHA, 2, 2, 0, SRGB_ALPHA, gl.UNSIGNED_BYTE, pixels)
    px = draw_quad(gl, prog)[0, 0]
    expect = [round(srgb_to_linear(v) * 255) for v in (188, 54, 133)] + [100]  # alpha linear
    np.testing.assert_array_equal(px, expect)
    assert px[0] == 128  # sRGB 188 is linear 0.503


def test_decoding_happens_before_filtering():
    """Black and white sRGB texels blended half-way: linear 0.5 (decoded, then filtered),
    not decode(127.5 / 255) = 0.21 (filtered, then decoded)."""
    img = np.array([[[0, 0, 0, 255], [255, 255, 255, 255]]], np.uint8)
    snap = TextureSnapshot(E.TEXTURE_2D, [[img]], E.LINEAR, E.LINEAR, E.CLAMP_TO_EDGE,
                           E.CLAMP_TO_EDGE, True, storage="srgb8")  # fmt: skip
    got = TextureSampler(snap, compiled=None).sample(np.array([[0.5, 0.5]], np.float32))
    np.testing.assert_allclose(got[0], [0.5, 0.5, 0.5, 1.0], atol=1e-6)


def test_generate_mipmap_is_refused(gl):
    gl.getExtension("EXT_sRGB")
    tex = texture(gl)
    gl.texImage2D(gl.TEXTURE_2D, 0, SRGB_ALPHA, 2, 2, 0, SRGB_ALPHA, gl.UNSIGNED_BYTE, None)
    gl.generateMipmap(gl.TEXTURE_2D)
    assert gl.getError() == gl.INVALID_OPERATION
    assert tex._level(gl.TEXTURE_2D, 1) is None


def test_dom_source_upload(gl):
    gl.getExtension("EXT_sRGB")
    tex = texture(gl)
    img = np.array([[[10, 20, 30, 40]]], np.uint8)
    gl.texImage2D(gl.TEXTURE_2D, 0, SRGB, SRGB, gl.UNSIGNED_BYTE, img)
    assert gl.getError() == gl.NO_ERROR
    np.testing.assert_array_equal(tex._level(gl.TEXTURE_2D, 0).data[0, 0], [10, 20, 30, 255])
