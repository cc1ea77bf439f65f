"""WEBGL_draw_buffers: drawBuffersWEBGL's rules, COLOR_ATTACHMENT1..7 and completeness with
several attachments, the GLSL side (GL_EXT_draw_buffers, gl_MaxDrawBuffers, gl_FragData[n]),
and pixels: each output in its attachment, gl_FragColor broadcast, NONE, clears, blending and
colour masks per attachment, identical on the compiled and the NumPy paths."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.pipeline import compiled as compiled_kernels

from .render_targets import color_texture, compiles, context, program, quad, read_texture

MRT_FS = """#extension GL_EXT_draw_buffers : require
precision mediump float;
void main() {
    gl_FragData[0] = vec4(1.0, 0.0, 0.0, 1.0);
    gl_FragData[1] = vec4(0.0, 1.0, 0.0, 1.0);
    gl_FragData[2] = vec4(0.0, 0.0, 1.0, 0.5);
    gl_FragData[3] = vec4(0.2, 0.4, 0.6, 0.8);
}"""


def mrt_framebuffer(gl, ext, n: int = 4):
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    texs = [color_texture(gl, gl.drawingBufferWidth) for _ in range(n)]
    for i, tex in enumerate(texs):
        gl.framebufferTexture2D(gl.FRAMEBUFFER, ext.COLOR_ATTACHMENT0_WEBGL + i, gl.TEXTURE_2D,
                                tex, 0)
    ext.drawBuffersWEBGL([ext.COLOR_ATTACHMENT0_WEBGL + i for i in range(n)])
    return fb, texs


def test_limits_and_draw_buffer_queries():
    gl = context()
    assert gl.getParameter(0x8824) is None and gl.getError() == gl.INVALID_ENUM  # disabled
    ext = gl.getExtension("WEBGL_draw_buffers")
    assert gl.getExtension("WEBGL_draw_buffers") is ext
    assert gl.getParameter(ext.MAX_DRAW_BUFFERS_WEBGL) == 8
    assert gl.getParameter(ext.MAX_COLOR_ATTACHMENTS_WEBGL) == 8
    assert gl.getParameter(ext.DRAW_BUFFER0_WEBGL) == gl.BACK
    assert gl.getParameter(ext.DRAW_BUFFER1_WEBGL) == gl.NONE
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    assert gl.getParameter(ext.DRAW_BUFFER0_WEBGL) == gl.COLOR_ATTACHMENT0
    ext.drawBuffersWEBGL([gl.NONE, ext.COLOR_ATTACHMENT1_WEBGL])
    assert gl.getParameter(ext.DRAW_BUFFER0_WEBGL) == gl.NONE
    assert gl.getParameter(ext.DRAW_BUFFER1_WEBGL) == ext.COLOR_ATTACHMENT1_WEBGL
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    assert gl.getParameter(ext.DRAW_BUFFER0_WEBGL) == gl.BACK  # per framebuffer
    assert gl.getError() == gl.NO_ERROR


@pytest.mark.parametrize(
    ("bound", "buffers", "error"),
    [
        (False, [], "INVALID_OPERATION"),  # the drawing buffer takes exactly one
        (False, ["NONE", "NONE"], "INVALID_OPERATION"),
        (False, [0x8CE0], "INVALID_OPERATION"),  # COLOR_ATTACHMENT0 on the drawing buffer
        (False, ["NONE"], "NO_ERROR"),
        (False, ["BACK"], "NO_ERROR"),
        (True, [0x8CE1], "INVALID_OPERATION"),  # COLOR_ATTACHMENT1 in slot 0
        (True, ["BACK"], "INVALID_OPERATION"),
        (True, [0x8CE0 + 8], "INVALID_OPERATION"),  # past MAX_COLOR_ATTACHMENTS
        (True, [0x1234], "INVALID_ENUM"),
        (True, ["NONE"] * 9, "INVALID_VALUE"),  # more than MAX_DRAW_BUFFERS
        (True, [0x8CE0, 0x8CE1, "NONE", 0x8CE3], "NO_ERROR"),
        (True, [], "NO_ERROR"),
    ],
)
def test_draw_buffers_errors(bound, buffers, error):
    gl = context()
    ext = gl.getExtension("WEBGL_draw_buffers")
    if bound:
        gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    before = [gl.getParameter(ext.DRAW_BUFFER0_WEBGL + i) for i in range(8)]
    ext.drawBuffersWEBGL([getattr(gl, b) if isinstance(b, str) else b for b in buffers])
    assert gl.getError() == getattr(gl, error)
    if error != "NO_ERROR":  # a failed call changes nothing
        assert [gl.getParameter(ext.DRAW_BUFFER0_WEBGL + i) for i in range(8)] == before


def test_draw_buffers_argument_must_be_a_sequence():
    ext = context().getExtension("WEBGL_draw_buffers")
    with pytest.raises(TypeError):
        ext.drawBuffersWEBGL(0x8CE0)


def test_attachment_points_need_the_extension():
    gl = context()
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    tex = color_texture(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + 1, gl.TEXTURE_2D, tex, 0)
    assert gl.getError() == gl.INVALID_ENUM
    ext = gl.getExtension("WEBGL_draw_buffers")
    gl.framebufferTexture2D(gl.FRAMEBUFFER, ext.COLOR_ATTACHMENT7_WEBGL, gl.TEXTURE_2D, tex, 0)
    assert gl.getError() == gl.NO_ERROR
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + 8, gl.TEXTURE_2D, tex, 0)
    assert gl.getError() == gl.INVALID_ENUM
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, ext.COLOR_ATTACHMENT7_WEBGL, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) is tex


def test_completeness_with_several_attachments():
    gl = context()
    ext = gl.getExtension("WEBGL_draw_buffers")
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    a, b = color_texture(gl), color_texture(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, ext.COLOR_ATTACHMENT0_WEBGL, gl.TEXTURE_2D, a, 0)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, ext.COLOR_ATTACHMENT1_WEBGL, gl.TEXTURE_2D, b, 0)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    # one image on two points (webgl-draw-buffers-framebuffer-unsupported)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, ext.COLOR_ATTACHMENT2_WEBGL, gl.TEXTURE_2D, a, 0)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_UNSUPPORTED
    gl.framebufferTexture2D(gl.FRAMEBUFFER, ext.COLOR_ATTACHMENT2_WEBGL, gl.TEXTURE_2D,
                            color_texture(gl, 4), 0)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_INCOMPLETE_DIMENSIONS
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert gl.getError() == gl.INVALID_FRAMEBUFFER_OPERATION


def test_glsl_macro_and_gl_max_draw_buffers_follow_the_context():
    gl = context()
    ok, log = compiles(gl, "#extension GL_EXT_draw_buffers : require\nvoid main() {}")
    assert not ok and "GL_EXT_draw_buffers" in log
    ok, _ = compiles(gl, "#ifdef GL_EXT_draw_buffers\nbad code\n#endif\nvoid main() {}")
    assert ok  # the macro is not defined before getExtension
    gl.getExtension("WEBGL_draw_buffers")
    ok, log = compiles(gl, "#if GL_EXT_draw_buffers == 1\nvoid main() {}\n#endif")
    assert ok, log
    # gl_MaxDrawBuffers is MAX_DRAW_BUFFERS_WEBGL once enabled, directive or not
    ok, log = compiles(gl, "int a[gl_MaxDrawBuffers == 8 ? 1 : -1]; void main() {}")
    assert ok, log
    # without the directive only gl_FragData[0] may be written
    ok, log = compiles(gl, "void main() { gl_FragData[1] = vec4(1.0); }")
    assert not ok and "gl_FragData" in log
    ok, log = compiles(gl, "#extension GL_EXT_draw_buffers : enable\n"
                           "void main() { gl_FragData[7] = vec4(1.0); }")
    assert ok, log
    ok, log = compiles(gl, "#extension GL_EXT_draw_buffers : enable\n"
                           "void main() { gl_FragData[8] = vec4(1.0); }")
    assert not ok and "out of range" in log


def test_each_output_lands_in_its_attachment():
    gl = context()
    ext = gl.getExtension("WEBGL_draw_buffers")
    _, texs = mrt_framebuffer(gl, ext)
    program(gl, MRT_FS)
    quad(gl)
    assert gl.getError() == gl.NO_ERROR
    expected = [(255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 128), (51, 102, 153, 204)]
    for tex, want in zip(texs, expected, strict=True):
        got = read_texture(gl, tex)
        assert (got == np.array(want, np.uint8)).all(), (got[0, 0], want)


def test_frag_color_broadcasts_only_with_the_directive():
    gl = context()
    ext = gl.getExtension("WEBGL_draw_buffers")
    _, texs = mrt_framebuffer(gl, ext)
    program(gl, "#extension GL_EXT_draw_buffers : require\nprecision mediump float;\n"
                "void main() { gl_FragColor = vec4(1.0, 0.5, 0.0, 1.0); }")
    quad(gl)
    assert gl.getError() == gl.NO_ERROR
    for tex in texs:
        assert (read_texture(gl, tex) == np.array([255, 128, 0, 255], np.uint8)).all()
    program(gl, "precision mediump float; void main() { gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); }")
    quad(gl)  # draw buffers 1..3 have no output: INVALID_OPERATION, nothing drawn
    assert gl.getError() == gl.INVALID_OPERATION
    assert (read_texture(gl, texs[0]) == np.array([255, 128, 0, 255], np.uint8)).all()
    gl.colorMask(False, False, False, False)
    quad(gl)  # nothing would be written: allowed
    assert gl.getError() == gl.NO_ERROR
    gl.colorMask(True, True, True, True)
    ext.drawBuffersWEBGL([ext.COLOR_ATTACHMENT0_WEBGL])
    quad(gl)  # one draw buffer: fine, and only attachment 0 changes
    assert gl.getError() == gl.NO_ERROR
    assert (read_texture(gl, texs[0]) == np.array([0, 255, 0, 255], np.uint8)).all()
    assert (read_texture(gl, texs[1]) == np.array([255, 128, 0, 255], np.uint8)).all()


def test_none_draw_buffers_are_neither_drawn_nor_cleared():
    gl = context()
    ext = gl.getExtension("WEBGL_draw_buffers")
    _, texs = mrt_framebuffer(gl, ext)
    gl.clearColor(0.0, 0.0, 1.0, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)  # clears all four
    ext.drawBuffersWEBGL([gl.NONE, ext.COLOR_ATTACHMENT1_WEBGL, gl.NONE,
                          ext.COLOR_ATTACHMENT3_WEBGL])
    gl.clearColor(1.0, 1.0, 0.0, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    got = [read_texture(gl, t)[0, 0].tolist() for t in texs]
    assert got == [[0, 0, 255, 255], [255, 255, 0, 255], [0, 0, 255, 255], [255, 255, 0, 255]]
    program(gl, MRT_FS)
    quad(gl)
    got = [read_texture(gl, t)[0, 0].tolist() for t in texs]
    assert got == [[0, 0, 255, 255], [0, 255, 0, 255], [0, 0, 255, 255], [51, 102, 153, 204]]


def test_none_on_the_drawing_buffer_writes_nothing():
    gl = context(preserveDrawingBuffer=True)
    ext = gl.getExtension("WEBGL_draw_buffers")
    gl.clearColor(1.0, 0.0, 0.0, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    ext.drawBuffersWEBGL([gl.NONE])
    gl.clearColor(0.0, 1.0, 0.0, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    program(gl, "precision mediump float; void main() { gl_FragColor = vec4(0.0, 0.0, 1.0, 1.0); }")
    quad(gl)
    assert gl.getError() == gl.NO_ERROR
    assert (gl.readPixels(0, 0, 8, 8, gl.RGBA, gl.UNSIGNED_BYTE) == [255, 0, 0, 255]).all()


def test_blending_and_colour_mask_apply_to_every_attachment():
    gl = context()
    ext = gl.getExtension("WEBGL_draw_buffers")
    _, texs = mrt_framebuffer(gl, ext)
    gl.clearColor(0.0, 0.0, 0.0, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    program(gl, MRT_FS)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)
    quad(gl)
    quad(gl)  # additive, clamped per attachment: 2 * 0.2 = 0.4 -> 102
    gl.disable(gl.BLEND)
    got = [read_texture(gl, t)[0, 0].tolist() for t in texs]
    assert got == [[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [102, 204, 255, 255]]
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.colorMask(True, False, True, False)
    quad(gl)
    gl.colorMask(True, True, True, True)
    got = [read_texture(gl, t)[0, 0].tolist() for t in texs]
    assert got == [[255, 0, 0, 255], [0, 0, 0, 255], [0, 0, 255, 255], [51, 0, 153, 255]]


def test_depth_test_decides_for_all_attachments():
    gl = context()
    ext = gl.getExtension("WEBGL_draw_buffers")
    _, texs = mrt_framebuffer(gl, ext, 2)
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, 8, 8)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, rb)
    gl.enable(gl.DEPTH_TEST)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
    program(gl, "#extension GL_EXT_draw_buffers : require\nprecision mediump float;\n"
                "uniform vec4 c; void main() { gl_FragData[0] = c; gl_FragData[1] = c.bgra; }")
    pr = gl.getParameter(gl.CURRENT_PROGRAM)
    gl.uniform4f(gl.getUniformLocation(pr, "c"), 1.0, 0.0, 0.0, 1.0)
    quad(gl, z=0.0)
    gl.uniform4f(gl.getUniformLocation(pr, "c"), 0.0, 1.0, 0.0, 1.0)
    quad(gl, z=0.5)  # behind: fails LESS, neither attachment changes
    assert gl.getError() == gl.NO_ERROR
    assert read_texture(gl, texs[0])[0, 0].tolist() == [255, 0, 0, 255]
    assert read_texture(gl, texs[1])[0, 0].tolist() == [0, 0, 255, 255]


def _scene(compiled: bool) -> list[np.ndarray]:
    gl = context(16, compiled=compiled)
    ext = gl.getExtension("WEBGL_draw_buffers")
    _, texs = mrt_framebuffer(gl, ext, 3)
    program(gl, """#extension GL_EXT_draw_buffers : require
precision mediump float;
void main() {
    vec2 q = gl_FragCoord.xy / 16.0;
    gl_FragData[0] = vec4(q, 0.3, 1.0);
    gl_FragData[1] = vec4(q.yx * q.x, 0.7, 0.5);
    gl_FragData[2] = vec4(fract(q * 3.7), q.x * q.y, 1.0);
}""")
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA)
    quad(gl)
    gl.disable(gl.BLEND)
    quad(gl, 0.25)
    return [read_texture(gl, t) for t in texs]


@pytest.mark.skipif(not compiled_kernels.available(), reason="Numba is not installed")
def test_compiled_and_numpy_paths_give_identical_bytes():
    for a, b in zip(_scene(True), _scene(False), strict=True):
        assert np.array_equal(a, b)
