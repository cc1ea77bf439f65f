"""Attachments other extensions make renderable: EXT_sRGB colour buffers (encode on store,
blend in linear space, COLOR_ENCODING_EXT), WEBGL_depth_texture depth and depth-stencil
textures as the depth/stencil buffers, and OES_fbo_render_mipmap's levels above 0."""

from __future__ import annotations

import numpy as np

from pywebgl.pipeline.color_targets import linear_to_srgb, srgb_to_linear

from .render_targets import color_texture, context, program, quad, read_texture

SRGB8_ALPHA8_EXT, SRGB_ALPHA_EXT, SRGB_EXT = 0x8C43, 0x8C42, 0x8C40
COLOR_ENCODING, LINEAR = 0x8210, 0x2601
UNSIGNED_INT_24_8_WEBGL = 0x84FA
COLOR_FS = "precision highp float; uniform vec4 c; void main() { gl_FragColor = c; }"


def draw_color(gl, c, z: float = 0.0) -> None:
    pr = program(gl, COLOR_FS)
    gl.uniform4f(gl.getUniformLocation(pr, "c"), *c)
    quad(gl, z)


def srgb_byte(linear: float) -> int:
    """The byte an sRGB attachment stores for a linear value (EXT_sRGB's encoding)."""
    if linear <= 0.0031308:
        s = 12.92 * linear
    else:
        s = 1.055 * linear ** (1 / 2.4) - 0.055
    return int(np.rint(np.float32(s) * np.float32(255.0)))


def test_transfer_functions_invert_each_other():
    x = np.linspace(0.0, 1.0, 1001, dtype=np.float32)
    assert np.allclose(srgb_to_linear(linear_to_srgb(x)), x, atol=2e-6)
    assert linear_to_srgb(np.float32([0.5]))[0] == np.float32(0.7353569)


def test_srgb_renderbuffer_encodes_and_blends_in_linear_space():
    gl = context()
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, SRGB8_ALPHA8_EXT, 8, 8)
    assert gl.getError() == gl.INVALID_ENUM  # EXT_sRGB not enabled
    gl.getExtension("EXT_sRGB")
    gl.renderbufferStorage(gl.RENDERBUFFER, SRGB8_ALPHA8_EXT, 8, 8)
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, COLOR_ENCODING) == SRGB_EXT
    draw_color(gl, (0.5, 0.2, 0.0, 0.5))
    px = gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE)[0, 0].tolist()
    assert px == [srgb_byte(0.5), srgb_byte(0.2), 0, 128]  # alpha stays linear
    assert px[0] == 188
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)
    draw_color(gl, (0.25, 0.0, 0.0, 0.0))
    # destination decoded to linear (188 -> 0.5029), + 0.25, encoded again
    dst = float(srgb_to_linear(np.float32([188 / 255]))[0])
    px = gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE)[0, 0].tolist()
    assert px[0] == srgb_byte(dst + 0.25) == 225


def test_srgb_texture_attachment_and_linear_encoding_elsewhere():
    gl = context()
    gl.getExtension("EXT_sRGB")
    tex = color_texture(gl, 8, SRGB_ALPHA_EXT)
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    gl.clearColor(0.5, 1.0, 0.0, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert read_texture(gl, tex)[0, 0].tolist() == [188, 255, 0, 255]
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, COLOR_ENCODING) == SRGB_EXT
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D,
                            color_texture(gl), 0)
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, COLOR_ENCODING) == LINEAR
    rgb = color_texture(gl, 8, SRGB_EXT)  # SRGB_EXT is not colour-renderable
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, rgb, 0)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_INCOMPLETE_ATTACHMENT


def depth_texture(gl, fmt, ty, size: int = 8):
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, fmt, size, size, 0, fmt, ty, None)
    gl.bindTexture(gl.TEXTURE_2D, None)
    return tex


def test_depth_texture_is_the_depth_buffer():
    gl = context()
    gl.getExtension("WEBGL_depth_texture")
    color = color_texture(gl)
    for ty, bits in ((gl.UNSIGNED_SHORT, 16), (gl.UNSIGNED_INT, 24)):
        dtex = depth_texture(gl, gl.DEPTH_COMPONENT, ty)
        gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, color, 0)
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, dtex, 0)
        assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
        assert gl.getParameter(gl.DEPTH_BITS) == bits
        gl.enable(gl.DEPTH_TEST)
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
        draw_color(gl, (1.0, 0.0, 0.0, 1.0), z=0.2)  # window z 0.6
        draw_color(gl, (0.0, 1.0, 0.0, 1.0), z=0.4)  # 0.7: behind, rejected
        assert gl.getError() == gl.NO_ERROR
        assert read_texture(gl, color)[0, 0].tolist() == [255, 0, 0, 255]
        stored = dtex._level(gl.TEXTURE_2D, 0).data
        want = np.float32(0.6) if bits == 24 else np.float32(np.rint(np.float32(0.6) * 65535)
                                                            / 65535)
        assert np.allclose(stored, want, rtol=0, atol=1e-7)


def test_depth_stencil_texture_holds_the_stencil():
    gl = context()
    gl.getExtension("WEBGL_depth_texture")
    ds = depth_texture(gl, gl.DEPTH_STENCIL, UNSIGNED_INT_24_8_WEBGL)
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D,
                            color_texture(gl), 0)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, ds, 0)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, None, 0)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT, gl.TEXTURE_2D, ds, 0)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    assert gl.getParameter(gl.STENCIL_BITS) == 8
    gl.enable(gl.STENCIL_TEST)
    gl.stencilFunc(gl.ALWAYS, 5, 0xFF)
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.REPLACE)
    gl.clear(gl.STENCIL_BUFFER_BIT)
    draw_color(gl, (1.0, 1.0, 1.0, 1.0))
    assert (ds._level(gl.TEXTURE_2D, 0).stencil == 5).all()


def test_mipmap_levels_need_oes_fbo_render_mipmap():
    gl = context()
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    for level, size in enumerate((8, 4, 2, 1)):
        gl.texImage2D(gl.TEXTURE_2D, level, gl.RGBA, size, size, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                      None)
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 1)
    assert gl.getError() == gl.INVALID_VALUE
    gl.getExtension("OES_fbo_render_mipmap")
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 1)
    assert gl.getError() == gl.NO_ERROR
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL) == 1
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    gl.viewport(0, 0, 4, 4)
    draw_color(gl, (0.0, 0.0, 1.0, 1.0))
    assert (gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE) == [0, 0, 255, 255]).all()
    assert (tex._level(gl.TEXTURE_2D, 0).data == 0).all()  # level 0 untouched
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 14)
    assert gl.getError() == gl.INVALID_VALUE  # past log2(MAX_TEXTURE_SIZE)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, -1)
    assert gl.getError() == gl.INVALID_VALUE
