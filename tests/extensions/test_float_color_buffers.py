"""WEBGL_color_buffer_float, EXT_color_buffer_half_float and EXT_float_blend: float
renderbuffers and textures as colour attachments, unclamped fragment and clear colours,
binary16 rounding, readPixels RGBA/FLOAT (and RGBA/HALF_FLOAT_OES), the component-type query,
IMPLEMENTATION_COLOR_READ_*, and the float32 blending rule."""

from __future__ import annotations

import numpy as np
import pytest

from .render_targets import color_texture, context, program, quad

RGBA32F, RGBA16F, RGB16F = 0x8814, 0x881A, 0x881B
HALF_FLOAT_OES = 0x8D61
COMPONENT_TYPE, UNSIGNED_NORMALIZED = 0x8211, 0x8C17
COLOR_FS = "precision highp float; uniform vec4 c; void main() { gl_FragColor = c; }"


def float_renderbuffer_fb(gl, fmt: int, size: int = 8):
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, fmt, size, size)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    return fb, rb


def read_float(gl, size: int = 8) -> np.ndarray:
    out = np.zeros((size, size, 4), np.float32)
    gl.readPixels(0, 0, size, size, gl.RGBA, gl.FLOAT, out)
    return out


def draw_color(gl, c) -> None:
    pr = program(gl, COLOR_FS)
    gl.uniform4f(gl.getUniformLocation(pr, "c"), *c)
    quad(gl)


@pytest.mark.parametrize(("fmt", "exts"), [
    (RGBA32F, ("WEBGL_color_buffer_float",)),
    (RGBA16F, ("EXT_color_buffer_half_float", "OES_texture_half_float")),  # both (Chromium)
])
def test_float_renderbuffers_need_their_extensions(fmt, exts):
    gl = context()
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    for name in exts:
        gl.renderbufferStorage(gl.RENDERBUFFER, fmt, 4, 4)
        assert gl.getError() == gl.INVALID_ENUM
        gl.getExtension(name)
    gl.renderbufferStorage(gl.RENDERBUFFER, fmt, 4, 4)
    assert gl.getError() == gl.NO_ERROR
    assert gl.getRenderbufferParameter(gl.RENDERBUFFER, gl.RENDERBUFFER_INTERNAL_FORMAT) == fmt
    bits = 32 if fmt == RGBA32F else 16
    assert gl.getRenderbufferParameter(gl.RENDERBUFFER, gl.RENDERBUFFER_RED_SIZE) == bits
    assert gl.getRenderbufferParameter(gl.RENDERBUFFER, gl.RENDERBUFFER_ALPHA_SIZE) == bits
    gl.renderbufferStorage(gl.RENDERBUFFER, RGB16F, 4, 4)  # not a WebGL 1 format in Chromium
    assert gl.getError() == gl.INVALID_ENUM


def test_float32_colours_are_stored_unclamped():
    gl = context()
    gl.getExtension("WEBGL_color_buffer_float")
    gl.getExtension("OES_texture_float")  # readPixels' FLOAT type (as Chromium)
    float_renderbuffer_fb(gl, RGBA32F)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    draw_color(gl, (1000.0, -2.5, 0.1, 3.0))
    assert gl.getError() == gl.NO_ERROR
    assert np.array_equal(read_float(gl), np.broadcast_to(
        np.float32([1000.0, -2.5, 0.1, 3.0]), (8, 8, 4)))
    gl.clearColor(-1.0, 2.0, 1000.0, 0.5)  # clear colours are not clamped either
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert (read_float(gl) == np.float32([-1.0, 2.0, 1000.0, 0.5])).all()
    assert gl.getParameter(gl.COLOR_CLEAR_VALUE).tolist() == [0.0, 1.0, 1.0, 0.5]  # the state


def test_half_float_values_are_rounded_to_binary16():
    gl = context()
    gl.getExtension("OES_texture_half_float")
    gl.getExtension("EXT_color_buffer_half_float")
    float_renderbuffer_fb(gl, RGBA16F)
    draw_color(gl, (0.1, 1000.2, 70000.0, 0.25))
    got = read_float(gl)[0, 0]
    # binary16: 0.1 -> 0.0999755859375, 1000.2 -> 1000.0, 70000 -> inf
    assert got.tolist() == [0.0999755859375, 1000.0, float("inf"), 0.25]
    bits = np.zeros((8, 8, 4), np.uint16)
    gl.readPixels(0, 0, 8, 8, gl.RGBA, HALF_FLOAT_OES, bits)
    assert gl.getError() == gl.NO_ERROR
    assert bits[0, 0].tolist() == [0x2E66, 0x63D0, 0x7C00, 0x3400]


def test_rgb_half_float_texture_reads_alpha_one():
    gl = context()
    gl.getExtension("OES_texture_half_float")
    tex = color_texture(gl, 8, gl.RGB, HALF_FLOAT_OES)
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    draw_color(gl, (0.5, -8.0, 3.0, 0.25))
    assert (read_float(gl) == np.float32([0.5, -8.0, 3.0, 1.0])).all()
    assert gl.getParameter(gl.IMPLEMENTATION_COLOR_READ_TYPE) == HALF_FLOAT_OES


def test_float_textures_render_with_oes_texture_float():
    gl = context()
    gl.getExtension("OES_texture_float")  # implies rendering to RGBA/FLOAT (Chromium)
    tex = color_texture(gl, 8, gl.RGBA, gl.FLOAT)
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    assert gl.getParameter(gl.IMPLEMENTATION_COLOR_READ_TYPE) == gl.FLOAT
    draw_color(gl, (2.0, 0.5, -1.0, 1.0))
    assert (read_float(gl) == np.float32([2.0, 0.5, -1.0, 1.0])).all()
    # the texture's level holds the float values the sampler reads
    lv = tex._level(gl.TEXTURE_2D, 0)
    assert lv.data.dtype == np.float32 and (lv.data == [2.0, 0.5, -1.0, 1.0]).all()


def test_read_pixels_formats_per_attachment():
    gl = context()
    gl.getExtension("WEBGL_color_buffer_float")
    out = np.zeros(4, np.float32)
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, out)
    assert gl.getError() == gl.INVALID_ENUM  # FLOAT is a type once OES_texture_float is on
    gl.getExtension("OES_texture_float")
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, out)  # the drawing buffer is RGBA8
    assert gl.getError() == gl.INVALID_OPERATION
    float_renderbuffer_fb(gl, RGBA32F)
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE)  # a float buffer reads as FLOAT
    assert gl.getError() == gl.INVALID_OPERATION
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, np.zeros(4, np.uint8))  # wrong array type
    assert gl.getError() == gl.INVALID_OPERATION
    gl.readPixels(0, 0, 1, 1, gl.RGBA, HALF_FLOAT_OES, np.zeros(4, np.uint16))
    assert gl.getError() == gl.INVALID_ENUM  # a type only with OES_texture_half_float
    gl.getExtension("OES_texture_half_float")
    gl.readPixels(0, 0, 1, 1, gl.RGBA, HALF_FLOAT_OES, np.zeros(4, np.uint16))
    assert gl.getError() == gl.INVALID_OPERATION  # and it reads half-float attachments only
    gl.readPixels(0, 0, 1, 1, gl.RGB, gl.FLOAT, out)
    assert gl.getError() == gl.INVALID_OPERATION
    gl.readPixels(-1, 0, 2, 1, gl.RGBA, gl.FLOAT, np.full(8, 9.0, np.float32))
    assert gl.getError() == gl.NO_ERROR


def test_read_format_queries_on_an_incomplete_framebuffer():
    gl = context()
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    assert gl.getParameter(gl.IMPLEMENTATION_COLOR_READ_FORMAT) is None
    assert gl.getError() == gl.INVALID_OPERATION
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    assert gl.getParameter(gl.IMPLEMENTATION_COLOR_READ_TYPE) == gl.UNSIGNED_BYTE


def test_component_type_query():
    gl = context()
    _, rb = float_renderbuffer_fb(gl, gl.RGBA4)
    gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, COMPONENT_TYPE)
    assert gl.getError() == gl.INVALID_ENUM  # not before the extension
    gl.getExtension("OES_texture_half_float")
    gl.getExtension("EXT_color_buffer_half_float")
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, COMPONENT_TYPE) == UNSIGNED_NORMALIZED
    gl.renderbufferStorage(gl.RENDERBUFFER, RGBA16F, 8, 8)
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, COMPONENT_TYPE) == gl.FLOAT
    ds = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, ds)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_STENCIL, 8, 8)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT, gl.RENDERBUFFER, ds)
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT, COMPONENT_TYPE) is None
    assert gl.getError() == gl.INVALID_OPERATION


def test_float32_blending_rule_and_unclamped_blending():
    gl = context()
    gl.getExtension("OES_texture_float")
    tex = color_texture(gl, 8, gl.RGBA, gl.FLOAT)
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0)
    gl.clearColor(1000.0, 0.5, -4.0, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)
    draw_color(gl, (2.5, 0.75, 1.0, 1.0))
    assert gl.getError() == gl.INVALID_OPERATION  # no float32 blending enabled yet
    gl.getExtension("EXT_float_blend")
    draw_color(gl, (2.5, 0.75, 1.0, 1.0))
    assert gl.getError() == gl.NO_ERROR
    assert (read_float(gl) == np.float32([1002.5, 1.25, -3.0, 2.0])).all()


def test_half_float_blending_needs_no_float_blend():
    gl = context()
    gl.getExtension("OES_texture_half_float")
    gl.getExtension("EXT_color_buffer_half_float")
    float_renderbuffer_fb(gl, RGBA16F)
    gl.clearColor(0.1, 0.2, 0.3, 0.4)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE)
    draw_color(gl, (8.0, 4.0, 2.0, 0.5))
    assert gl.getError() == gl.NO_ERROR
    dst = np.float16([0.1, 0.2, 0.3, 0.4]).astype(np.float32)
    want = (np.float32([8.0, 4.0, 2.0, 0.5]) * np.float32(0.5) + dst).astype(np.float16)
    assert (read_float(gl) == want.astype(np.float32)).all()
