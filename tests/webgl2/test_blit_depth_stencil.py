"""blitFramebuffer of depth and stencil (NEAREST, scaled, flipped) and its same-format rule;
colour format conversion from a float read buffer; the pixels the Chromium scenes do not
reach."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl import Canvas


def _fbo(gl, w, h, color_fmt, ds_fmt):
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    rbs = []
    for fmt, point in ((color_fmt, gl.COLOR_ATTACHMENT0), (ds_fmt, gl.DEPTH_STENCIL_ATTACHMENT)):
        if fmt is None:
            continue
        rb = gl.createRenderbuffer()
        gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
        gl.renderbufferStorage(gl.RENDERBUFFER, fmt, w, h)
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, point, gl.RENDERBUFFER, rb)
        rbs.append(rb)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    return fb, rbs


@pytest.fixture
def gl():
    return Canvas(8, 8).getContext("webgl2", {"antialias": False})


def test_depth_and_stencil_blit_nearest_with_flip(gl):
    src, (_, src_ds) = _fbo(gl, 2, 2, gl.RGBA8, gl.DEPTH24_STENCIL8)
    dst, (_, dst_ds) = _fbo(gl, 4, 4, gl.RGBA8, gl.DEPTH24_STENCIL8)
    depth = np.array([[0.1, 0.2], [0.3, 0.4]], np.float32)
    src_ds._depth[...] = depth
    src_ds._stencil[...] = [[1, 2], [3, 4]]
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, src)
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, dst)
    gl.blitFramebuffer(0, 0, 2, 2, 0, 4, 4, 0, gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT,
                       gl.NEAREST)
    assert gl.getError() == gl.NO_ERROR
    want = np.repeat(np.repeat(depth[::-1], 2, axis=0), 2, axis=1)
    np.testing.assert_array_equal(dst_ds._depth, want)
    assert dst_ds._stencil[0].tolist() == [3, 3, 4, 4] and dst_ds._stencil[3, 0] == 1


def test_depth_formats_must_match(gl):
    src, _ = _fbo(gl, 2, 2, gl.RGBA8, gl.DEPTH24_STENCIL8)
    dst, _ = _fbo(gl, 2, 2, gl.RGBA8, gl.DEPTH32F_STENCIL8)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, src)
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, dst)
    gl.blitFramebuffer(0, 0, 2, 2, 0, 0, 2, 2, gl.DEPTH_BUFFER_BIT, gl.NEAREST)
    assert gl.getError() == gl.INVALID_OPERATION
    gl.blitFramebuffer(0, 0, 2, 2, 0, 0, 2, 2, gl.COLOR_BUFFER_BIT, gl.NEAREST)  # colour: fine
    assert gl.getError() == gl.NO_ERROR


def test_float_read_buffer_converts_to_each_draw_format(gl):
    gl.getExtension("EXT_color_buffer_float")
    src, (src_color,) = _fbo(gl, 1, 1, gl.RGBA32F, None)
    src_color._color[...] = [2.0, 0.5, -1.0, 0.25]
    dst, (dst_color,) = _fbo(gl, 1, 1, gl.RGBA4, None)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, src)
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, dst)
    gl.blitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    assert gl.getError() == gl.NO_ERROR
    # clamped, then 4 bits a channel: 0.5 -> 8/15, 0.25 -> 4/15 (stored widened to 8 bits)
    assert dst_color._color[0, 0].tolist() == [255, 136, 0, 68]
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, src)
    out = gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT)
    assert out.dtype == np.float32 and out.ravel().tolist() == [2.0, 0.5, -1.0, 0.25]
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE)
    assert gl.getError() == gl.INVALID_OPERATION  # a float buffer reads as RGBA/FLOAT


def test_read_buffer_selects_the_attachment_copies_read(gl):
    fb, (rb0,) = _fbo(gl, 2, 2, gl.RGBA8, None)
    rb1 = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb1)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, 2, 2)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT1, gl.RENDERBUFFER, rb1)
    rb0._color[...] = [10, 20, 30, 255]
    rb1._color[...] = [40, 50, 60, 255]
    gl.readBuffer(gl.COLOR_ATTACHMENT1)
    assert gl.getParameter(gl.READ_BUFFER) == gl.COLOR_ATTACHMENT1
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.copyTexImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 0, 0, 2, 2, 0)
    assert gl.getError() == gl.NO_ERROR
    assert tex._faces[0][0].data[0, 0].tolist() == [40, 50, 60, 255]
    assert gl.readPixels(1, 1, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE).ravel().tolist() == [40, 50, 60, 255]
