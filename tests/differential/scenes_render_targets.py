"""Differential scenes of the render-target extensions (registered into ``scenes.SCENES``):
WEBGL_draw_buffers (four outputs, NONE, blending), EXT_frag_depth (per-pixel depth from the
shader), float32 and half-float attachments (unclamped values and blending, read as FLOAT:
compared by bit pattern) and an sRGB attachment (encode on store, blend in linear space)."""

from __future__ import annotations

from typing import Any

import numpy as np

from .scenes import ATTRS, SCENES, Spec, attrib, clear, program, quad

VS = "attribute vec4 a_pos; void main() { gl_Position = a_pos; }"
MRT_FS = """#extension GL_EXT_draw_buffers : require
precision highp float;
void main() {
    vec2 q = gl_FragCoord.xy / 32.0;
    gl_FragData[0] = vec4(q, 0.25, 1.0);
    gl_FragData[1] = vec4(q.yx * q.x, 0.7, 0.5);
    gl_FragData[2] = vec4(fract(q * 3.7), q.x * q.y, 0.75);
    gl_FragData[3] = vec4(1.0 - q.x, 0.5, q.y, 0.25);
}"""


def _texture(gl: Any, fmt: int, ty: int, size: int = 32) -> Any:
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, fmt, size, size, 0, fmt, ty, None)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)  # float: no LINEAR
    return tex


def _read_each(gl: Any, texs: list, ty: int | None = None) -> None:
    """readPixels of each texture through a framebuffer of its own."""
    for tex in texs:
        gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0)
        out = np.zeros(32 * 32 * 4, np.uint8)
        gl.readPixels(0, 0, 32, 32, gl.RGBA, gl.UNSIGNED_BYTE, out)


def ext_draw_buffers_outputs(gl: Any) -> None:
    ext = gl.getExtension("WEBGL_draw_buffers")
    texs = [_texture(gl, gl.RGBA, gl.UNSIGNED_BYTE) for _ in range(4)]
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    for i, tex in enumerate(texs):
        gl.framebufferTexture2D(gl.FRAMEBUFFER, 0x8CE0 + i, gl.TEXTURE_2D, tex, 0)
    gl.checkFramebufferStatus(gl.FRAMEBUFFER)
    ext.drawBuffersWEBGL([0x8CE0, 0x8CE1, 0x8CE2, 0x8CE3])
    gl.clearColor(0.1, 0.2, 0.3, 0.4)
    gl.clear(gl.COLOR_BUFFER_BIT)
    prog = program(gl, VS, MRT_FS)
    attrib(gl, prog, "a_pos", quad(-1, -1, 1, 1)[:, :2], 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    ext.drawBuffersWEBGL([0x8CE0, gl.NONE, 0x8CE2])  # 1 and 3 keep their colours
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA)
    attrib(gl, prog, "a_pos", quad(-0.6, -0.8, 0.7, 0.5)[:, :2], 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.getError()
    _read_each(gl, texs)


def ext_frag_depth_per_pixel(gl: Any) -> None:
    gl.getExtension("EXT_frag_depth")
    gl.enable(gl.DEPTH_TEST)
    clear(gl, 0, 0, 0, 1)
    prog = program(gl, VS, """#extension GL_EXT_frag_depth : enable
precision highp float;
void main() {
    gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0);
    gl_FragDepthEXT = gl_FragCoord.x / 32.0 + gl_FragCoord.y / 256.0;
}""")
    attrib(gl, prog, "a_pos", quad(-1, -1, 1, 1, z=-0.9)[:, :2], 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    flat = program(gl, "attribute vec4 a_pos; void main() { gl_Position = vec4(a_pos.xy, "
                       "0.1, 1.0); }",
                   "precision mediump float; void main() { gl_FragColor = vec4(0, 1, 0, 1); }")
    attrib(gl, flat, "a_pos", quad(-1, -1, 1, 1)[:, :2], 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)  # window z 0.55: in front where the written depth > 0.55
    gl.getError()
    gl.enable(gl.SCISSOR_TEST)  # a third colour for the final capture
    gl.scissor(0, 0, 4, 32)
    gl.clearColor(0.0, 0.0, 1.0, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)


SHOW_FS = """precision highp float;
uniform sampler2D t;
void main() { gl_FragColor = fract(texture2D(t, gl_FragCoord.xy / 32.0) * 0.0371); }"""


def _float_scene(exts: tuple[str, ...], internal: int, tex_type: int) -> Any:
    """The float drawing below into a float renderbuffer (read as FLOAT), then into a float
    texture that is shown on the canvas (``fract(v * 0.0371)``): the final capture."""

    def fn(gl: Any) -> None:
        for name in exts:
            gl.getExtension(name)
        rb = gl.createRenderbuffer()
        gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
        gl.renderbufferStorage(gl.RENDERBUFFER, internal, 32, 32)
        tex = _texture(gl, gl.RGBA, tex_type)
        for attach in ("rb", "tex"):
            gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
            if attach == "rb":
                gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                           gl.RENDERBUFFER, rb)
            else:
                gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D,
                                        tex, 0)
            _float_drawing(gl)
        gl.bindFramebuffer(gl.FRAMEBUFFER, None)
        gl.disable(gl.BLEND)
        show = program(gl, VS, SHOW_FS)
        attrib(gl, show, "a_pos", quad(-1, -1, 1, 1)[:, :2], 2)
        gl.bindTexture(gl.TEXTURE_2D, tex)
        gl.drawArrays(gl.TRIANGLES, 0, 6)

    return fn


def _float_drawing(gl: Any) -> None:
    """Unclamped clear, colours and additive blending into the bound float attachment,
    read back as RGBA/FLOAT."""
    gl.disable(gl.BLEND)
    gl.checkFramebufferStatus(gl.FRAMEBUFFER)
    gl.clearColor(1000.0, -2.0, 0.5, 3.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    prog = program(gl, VS, """precision highp float;
void main() {
    vec2 q = floor(gl_FragCoord.xy) - 16.0;
    gl_FragColor = vec4(q.x * 64.0, q.y / 8.0, 0.1 * q.x * q.y, 2.0);
}""")
    attrib(gl, prog, "a_pos", quad(-1, -1, 0.5, 0.5)[:, :2], 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)
    attrib(gl, prog, "a_pos", quad(-0.5, -0.5, 1, 1)[:, :2], 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.getError()
    out = np.zeros(32 * 32 * 4, np.float32)
    gl.readPixels(0, 0, 32, 32, gl.RGBA, gl.FLOAT, out)
    gl.getError()


def ext_srgb_renderbuffer_blend(gl: Any) -> None:
    gl.getExtension("EXT_sRGB")
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, 0x8C43, 32, 32)  # SRGB8_ALPHA8_EXT
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    gl.clearColor(0.2, 0.5, 0.8, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    prog = program(gl, VS, """precision highp float;
void main() { vec2 q = gl_FragCoord.xy / 32.0; gl_FragColor = vec4(q, 1.0 - q.x, 0.5); }""")
    attrib(gl, prog, "a_pos", quad(-1, -1, 0.6, 0.6)[:, :2], 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA)
    attrib(gl, prog, "a_pos", quad(-0.4, -0.4, 1, 1)[:, :2], 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.getError()


SCENES["ext_draw_buffers_outputs"] = Spec(
    ext_draw_buffers_outputs, attrs=dict(ATTRS),
    note="exact: four gl_FragData outputs, then a blend into draw buffers 0 and 2 only",
)
SCENES["ext_frag_depth_per_pixel"] = Spec(
    ext_frag_depth_per_pixel, attrs={**ATTRS, "depth": True},
    note="exact: gl_FragDepthEXT from gl_FragCoord decides a later depth test",
)
SCENES["ext_color_buffer_float_rgba32f"] = Spec(
    _float_scene(("OES_texture_float", "WEBGL_color_buffer_float", "EXT_float_blend"), 0x8814,
                 0x1406),
    note="exact (float bit patterns): unclamped clear, colours and additive blending into an "
    "RGBA32F renderbuffer and an RGBA/FLOAT texture, the texture shown on the canvas",
)
SCENES["ext_color_buffer_half_float_rgba16f"] = Spec(
    _float_scene(("OES_texture_half_float", "EXT_color_buffer_half_float"), 0x881A, 0x8D61),
    note="exact (float bit patterns): values and sums rounded to binary16 (renderbuffer and "
    "texture), the texture shown on the canvas",
)
SCENES["ext_srgb_renderbuffer_blend"] = Spec(
    ext_srgb_renderbuffer_blend, tol=1,
    note="<= 1: linear -> sRGB encoding of a gradient and a blend in linear space",
)

