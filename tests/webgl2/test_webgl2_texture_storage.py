"""What WebGL 2 textures store and how they sample (errors: test_webgl2_errors_match_chromium):
pixel buffer round trips, the storage each sized format keeps, integer textures as seen by a
float sampler, 32-bit float filtering, the 3D unpack image parameters, immutable mipmaps."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl import Canvas
from pywebgl.webgl import texture_formats_webgl2 as T2
from tests.gl_programs import bind_quad, build_program

VS = "attribute vec2 p; varying vec2 uv; void main() { uv = p * 0.5 + 0.5; gl_Position = vec4(p, 0.0, 1.0); }"
FS = "precision mediump float; varying vec2 uv; uniform sampler2D s; void main() { gl_FragColor = texture2D(s, uv); }"


@pytest.fixture
def gl():
    return Canvas(4, 4).getContext("webgl2", {"antialias": False})


def _draw(gl, tex) -> np.ndarray:
    build_program(gl, VS, FS, attributes=["p"])
    bind_quad(gl)
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    assert gl.getError() == gl.NO_ERROR
    return gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE)


def _texture(gl, ifmt, fmt, ty, data, w=2, h=2, filt=None):
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, ifmt, w, h, 0, fmt, ty, data)
    filt = filt or gl.NEAREST
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, filt)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, filt)
    assert gl.getError() == gl.NO_ERROR
    return tex


def test_read_into_a_pack_buffer_and_upload_from_it(gl):
    gl.clearColor(1.0, 0.5, 0.25, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    pbo = gl.createBuffer()
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pbo)
    gl.bufferData(gl.PIXEL_PACK_BUFFER, 8 + 4 * 4 * 4, gl.STREAM_READ)
    gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, 8)
    assert gl.getError() == gl.NO_ERROR
    gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, np.zeros(64, np.uint8))
    assert gl.getError() == gl.INVALID_OPERATION  # a view while a pack buffer is bound
    out = np.zeros(64, np.uint8)
    gl.getBufferSubData(gl.PIXEL_PACK_BUFFER, 8, out)
    assert out.reshape(16, 4).tolist() == [[255, 128, 64, 255]] * 16
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, None)
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, 0)
    assert gl.getError() == gl.INVALID_OPERATION  # an offset without a pack buffer
    gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, pbo)  # the same bytes as texels
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, 8)
    assert gl.getError() == gl.NO_ERROR
    assert (tex._faces[0][0].data == [255, 128, 64, 255]).all()


@pytest.mark.parametrize("ifmt, fmt, ty, data, stored", [
    ("R8", "RED", "UNSIGNED_BYTE", np.array([200], np.uint8), [200, 0, 0, 255]),
    ("RG8_SNORM", "RG", "BYTE", np.array([-128, 64], np.int8), [-1.0, 64 / 127, 0.0, 1.0]),
    ("R16F", "RED", "FLOAT", np.array([0.1], np.float32), [np.float16(0.1), 0.0, 0.0, 1.0]),
    ("RGB9_E5", "RGB", "FLOAT", np.array([1.0, 0.5, 0.0], np.float32), [1.0, 0.5, 0.0, 1.0]),
    ("R11F_G11F_B10F", "RGB", "UNSIGNED_INT_10F_11F_11F_REV",
     np.array([(15 << 6) | ((14 << 6) << 11) | ((16 << 5) << 22)], np.uint32),
     [1.0, 0.5, 2.0, 1.0]),
    ("RGB10_A2", "RGBA", "UNSIGNED_INT_2_10_10_10_REV", np.array([1023 | (3 << 30)], np.uint32),
     [1.0, 0.0, 0.0, 1.0]),
    ("RGBA16I", "RGBA_INTEGER", "SHORT", np.array([-5, 7, 300, -32768], np.int16),
     [-5, 7, 300, -32768]),
    ("DEPTH_COMPONENT16", "DEPTH_COMPONENT", "UNSIGNED_SHORT", np.array([65535], np.uint16),
     1.0),
])
def test_each_format_stores_what_it_keeps(gl, ifmt, fmt, ty, data, stored):
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1)
    gl.texImage2D(gl.TEXTURE_2D, 0, getattr(gl, ifmt), 1, 1, 0, getattr(gl, fmt),
                  getattr(gl, ty), data)
    assert gl.getError() == gl.NO_ERROR
    level = tex._faces[0][0]
    np.testing.assert_allclose(level.data.reshape(-1)[: np.size(stored)],
                               np.array(stored, np.float64).reshape(-1), rtol=0, atol=1e-6)
    assert level.data.dtype == {"rgba8": np.uint8, "float": np.float32, "int": np.int32,
                                "depth": np.float32}[T2.stored_kind(getattr(gl, ifmt))]


def test_an_integer_texture_is_incomplete_for_a_float_sampler(gl):
    tex = _texture(gl, gl.RGBA8UI, gl.RGBA_INTEGER, gl.UNSIGNED_BYTE, np.full(16, 200, np.uint8))
    assert (_draw(gl, tex) == [0, 0, 0, 255]).all()


def test_32_bit_float_filters_only_with_oes_texture_float_linear(gl):
    texel = np.array([[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]] * 2, np.float32)
    tex = _texture(gl, gl.RGBA32F, gl.RGBA, gl.FLOAT, texel, filt=gl.LINEAR)
    assert (_draw(gl, tex) == [0, 0, 0, 255]).all()  # LINEAR without the extension
    half = _texture(gl, gl.RGBA16F, gl.RGBA, gl.FLOAT, texel, filt=gl.LINEAR)
    blended = _draw(gl, half)
    assert blended[..., 1].max() > 0 and blended[..., 0].max() > 0  # 16F filters in ES 3.0
    gl.getExtension("OES_texture_float_linear")
    assert (_draw(gl, tex) == blended).all()


def test_unpack_image_height_and_skip_images_pick_3d_layers(gl):
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_3D, tex)
    volume = np.arange(3 * 3 * 2 * 4, dtype=np.uint8)  # 3 images of 3 rows of 2 texels
    gl.pixelStorei(gl.UNPACK_IMAGE_HEIGHT, 3)
    gl.pixelStorei(gl.UNPACK_SKIP_IMAGES, 1)
    gl.texImage3D(gl.TEXTURE_3D, 0, gl.RGBA8, 2, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE, volume)
    assert gl.getError() == gl.NO_ERROR
    data = tex._faces[0][0].data
    assert data.shape == (2, 2, 2, 4)
    assert data[0, 0, 0, 0] == 24 and data[1, 0, 0, 0] == 48  # images 1 and 2, 3 rows apart
    assert data[0, 1, 0, 0] == 32


def test_mipmaps_of_immutable_and_npot_textures(gl):
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texStorage2D(gl.TEXTURE_2D, 2, gl.RGBA8, 5, 3)
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 5, 3, gl.RGBA, gl.UNSIGNED_BYTE,
                     np.full(60, 100, np.uint8))
    gl.generateMipmap(gl.TEXTURE_2D)
    assert gl.getError() == gl.NO_ERROR
    assert sorted(tex._faces[0]) == [0, 1]  # the immutable level count
    assert tex._faces[0][1].data.shape == (1, 2, 4) and (tex._faces[0][1].data == 100).all()
    ints = _texture(gl, gl.R8UI, gl.RED_INTEGER, gl.UNSIGNED_BYTE, np.zeros(6, np.uint8))
    gl.bindTexture(gl.TEXTURE_2D, ints)
    gl.generateMipmap(gl.TEXTURE_2D)
    assert gl.getError() == gl.INVALID_OPERATION  # integer formats are not filterable
