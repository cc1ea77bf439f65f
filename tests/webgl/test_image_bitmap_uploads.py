"""ImageBitmap sources: WebGL 1.0 section 5.14.8 ignores UNPACK_FLIP_Y_WEBGL,
UNPACK_PREMULTIPLY_ALPHA_WEBGL and UNPACK_COLORSPACE_CONVERSION_WEBGL for them, in texImage2D and
texSubImage2D, for the byte formats and the extension (float, sRGB) ones alike; the pixel store
the page set is unchanged afterwards."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.webgl import ImageBitmap


def tex2d(gl):
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t)
    return t


# 1 wide, 2 high: a half-transparent red top row, an opaque blue bottom row
ROWS = np.array([[[255, 0, 0, 128]], [[0, 0, 255, 255]]], np.uint8)


def set_unpack(gl, value):
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, value)
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, value)


def test_a_bitmap_is_uploaded_as_given_whatever_the_unpack_flags(gl):
    t = tex2d(gl)
    set_unpack(gl, True)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, ImageBitmap(ROWS))
    assert np.array_equal(t._faces[0][0].data, ROWS)
    # the same pixels as a plain array source are flipped and premultiplied
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, ROWS)
    assert t._faces[0][0].data[0, 0].tolist() == [0, 0, 255, 255]
    assert t._faces[0][0].data[1, 0].tolist() == [128, 0, 0, 128]
    assert gl.getParameter(gl.UNPACK_FLIP_Y_WEBGL) is True
    assert gl.getParameter(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL) is True
    assert gl.getError() == gl.NO_ERROR


def test_sub_image_from_a_bitmap_ignores_the_flags_too(gl):
    t = tex2d(gl)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 1, 3, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    set_unpack(gl, True)
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 1, gl.RGBA, gl.UNSIGNED_BYTE, ImageBitmap(ROWS))
    assert np.array_equal(t._faces[0][0].data[1:], ROWS)
    assert t._faces[0][0].data[0].tolist() == [[0, 0, 0, 0]]


def test_a_bitmap_into_a_float_texture_is_not_flipped(gl):
    if gl.getExtension("OES_texture_float") is None:
        pytest.skip("OES_texture_float not offered")
    t = tex2d(gl)
    set_unpack(gl, True)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.FLOAT, ImageBitmap(ROWS))
    data = t._faces[0][0].data
    assert np.allclose(data[0, 0], [1.0, 0.0, 0.0, 128 / 255])
    assert np.allclose(data[1, 0], [0.0, 0.0, 1.0, 1.0])


def test_bitmap_pixels_must_be_rgba_bytes():
    with pytest.raises(TypeError):
        ImageBitmap(np.zeros((2, 2, 3), np.uint8))
