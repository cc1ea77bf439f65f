"""Pixel history (pywebgl/insight) on the targets the render-target extensions add: a
framebuffer with several draw buffers (COLOR_ATTACHMENT0's history) and a float attachment
(values reported as stored, unclamped floats)."""

from __future__ import annotations

from pywebgl.insight import install, pixel_history

from .render_targets import color_texture, context, program, quad


def test_history_of_the_first_of_several_draw_buffers():
    gl = context()
    ext = gl.getExtension("WEBGL_draw_buffers")
    rec = install(gl)
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    for i in range(2):
        gl.framebufferTexture2D(gl.FRAMEBUFFER, ext.COLOR_ATTACHMENT0_WEBGL + i, gl.TEXTURE_2D,
                                color_texture(gl), 0)
    ext.drawBuffersWEBGL([ext.COLOR_ATTACHMENT0_WEBGL, ext.COLOR_ATTACHMENT1_WEBGL])
    gl.clearColor(0.0, 0.0, 1.0, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    program(gl, "#extension GL_EXT_draw_buffers : require\nprecision mediump float;\n"
                "void main() { gl_FragData[0] = vec4(1, 0, 0, 1); gl_FragData[1] = vec4(0, 1, 0, 1); }")
    quad(gl)
    h = pixel_history(rec, 2, 2, gl._framebuffer_target("test"))
    assert [e.kind for e in h.events] == ["clear", "draw"]
    assert h.events[1].shader_color == (1.0, 0.0, 0.0, 1.0)
    assert h.final_color == (255, 0, 0, 255) and h.consistent


def test_history_of_a_float_attachment_reports_float_values():
    gl = context()
    gl.getExtension("OES_texture_float")
    gl.getExtension("WEBGL_color_buffer_float")
    rec = install(gl)
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, 0x8814, 8, 8)  # RGBA32F_EXT
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    gl.clear(gl.COLOR_BUFFER_BIT)
    program(gl, "precision mediump float; void main() { gl_FragColor = vec4(3.0, 0.5, 0.25, 1.0); }")
    quad(gl)
    h = pixel_history(rec, 2, 2, gl._framebuffer_target("test"))
    assert h.events[1].color_after == (3.0, 0.5, 0.25, 1.0)
    assert h.final_color == (3.0, 0.5, 0.25, 1.0) and h.consistent
