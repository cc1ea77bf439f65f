"""conformance/context, conformance/canvas, conformance/extensions and misc/webgl-specific:
context-attributes-alpha-depth-stencil-antialias, context-type-test, drawingbuffer-test,
viewport-unchanged-upon-resize, framebuffer/texture-bindings-unaffected-on-resize,
canvas-test, get-extension / oes-standard-derivatives / oes-element-index-uint, and the
WebGL-specific stencil and blend rules."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl import Canvas

from .conftest import check, f32, make_canvas, program, standard_program


@pytest.mark.parametrize(
    "attrs, bits",
    [
        ({}, dict(alpha=True, depth=True, stencil=False)),
        ({"alpha": False}, dict(alpha=False, depth=True, stencil=False)),
        ({"depth": False}, dict(alpha=True, depth=False, stencil=False)),
        ({"stencil": True}, dict(alpha=True, depth=True, stencil=True)),
        ({"antialias": True}, dict(alpha=True, depth=True, stencil=False)),
    ],
)
def test_context_attributes(attrs, bits):
    """context-attributes-alpha-depth-stencil-antialias: the attributes asked for are
    reflected in getContextAttributes and in the drawing buffer's bit depths; antialias is
    reported false (pywebgl does not multisample)."""
    _, gl = make_canvas(4, 4, attrs)
    got = gl.getContextAttributes()
    for key in ("alpha", "depth", "stencil", "antialias", "premultipliedAlpha",
                "preserveDrawingBuffer", "failIfMajorPerformanceCaveat"):  # fmt: skip
        assert type(got[key]) is bool
    assert got["antialias"] is False
    assert got["alpha"] is bits["alpha"]
    assert (gl.getParameter(gl.ALPHA_BITS) > 0) is bits["alpha"]
    assert (gl.getParameter(gl.DEPTH_BITS) >= 16) is bits["depth"]
    assert (gl.getParameter(gl.STENCIL_BITS) >= 8) is bits["stencil"]
    if not bits["depth"]:
        assert gl.getParameter(gl.DEPTH_BITS) == 0
    gl.clearColor(0.5, 0.5, 0.5, 0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    a = gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE)[0, 0, 3]
    assert a == (0 if bits["alpha"] else 255), "without alpha the drawing buffer reads alpha 1"
    check(gl, gl.NO_ERROR)


def test_context_type():
    """context-type-test / canvas-test: getContext returns one context per canvas for both
    names; other names give null; the context knows its canvas."""
    c = Canvas(3, 5)
    gl = c.getContext("webgl")
    assert c.getContext("webgl") is gl
    assert c.getContext("experimental-webgl") is gl
    assert c.getContext("2d") is None
    assert gl.canvas is c
    assert (gl.drawingBufferWidth, gl.drawingBufferHeight) == (3, 5)
    assert gl.isContextLost() is False
    assert Canvas().width == 300 and Canvas().height == 150


def test_resize_semantics():
    """drawingbuffer-test / viewport-unchanged-upon-resize / *-bindings-unaffected-on-resize:
    resizing the canvas resizes and clears the drawing buffer but keeps the viewport, scissor
    and every binding."""
    c, gl = make_canvas(4, 4)
    gl.clearColor(1, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    tex, fbo, buf = gl.createTexture(), gl.createFramebuffer(), gl.createBuffer()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo)
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    c.width, c.height = 10, 6
    assert (gl.drawingBufferWidth, gl.drawingBufferHeight) == (10, 6)
    assert gl.getParameter(gl.VIEWPORT).tolist() == [0, 0, 4, 4]
    assert gl.getParameter(gl.SCISSOR_BOX).tolist() == [0, 0, 4, 4]
    assert gl.getParameter(gl.TEXTURE_BINDING_2D) is tex
    assert gl.getParameter(gl.FRAMEBUFFER_BINDING) is fbo
    assert gl.getParameter(gl.ARRAY_BUFFER_BINDING) is buf
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    assert (gl.readPixels(0, 0, 10, 6, gl.RGBA, gl.UNSIGNED_BYTE) == 0).all()
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert (gl.readPixels(0, 0, 10, 6, gl.RGBA, gl.UNSIGNED_BYTE) == [255, 0, 0, 255]).all()
    check(gl, gl.NO_ERROR)


def test_oversized_canvas_gets_a_smaller_drawing_buffer():
    """drawingbuffer-test: a canvas larger than the maximum gets a smaller drawing buffer and
    drawingBufferWidth/Height report the real size."""
    c = Canvas(20000, 2)
    gl = c.getContext("webgl")
    max_w = gl.getParameter(gl.MAX_VIEWPORT_DIMS)[0]
    assert 0 < gl.drawingBufferWidth <= max_w and gl.drawingBufferHeight == 2
    assert c.width == 20000


def test_preserve_drawing_buffer():
    """context-attribute-preserve-drawing-buffer: after compositing the drawing buffer is
    cleared unless preserveDrawingBuffer is true."""
    for preserve in (False, True):
        c, gl = make_canvas(2, 2, {"preserveDrawingBuffer": preserve})
        gl.clearColor(0, 1, 0, 1)
        gl.clear(gl.COLOR_BUFFER_BIT)
        c.present()
        px = gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE)[0, 0].tolist()
        assert px == ([0, 255, 0, 255] if preserve else [0, 0, 0, 0])
        assert c.to_array()[0, 0].tolist() == [0, 255, 0, 255]


def test_extensions(gl):
    """get-extension / extension object tests: names are case-insensitive, the same object
    is returned each time, unknown names give null, every supported name is retrievable."""
    names = gl.getSupportedExtensions()
    assert isinstance(names, list) and all(isinstance(n, str) for n in names)
    for name in names:
        ext = gl.getExtension(name)
        assert ext is not None
        assert gl.getExtension(name.lower()) is ext
        assert gl.getExtension(name.upper()) is ext
    assert gl.getExtension("WEBGL_not_an_extension") is None
    assert gl.getExtension("") is None
    check(gl, gl.NO_ERROR)


def test_oes_standard_derivatives_hint(gl):
    """oes-standard-derivatives: the hint enum is INVALID_ENUM until the extension is enabled,
    then defaults to DONT_CARE and accepts the three modes only."""
    hint = 0x8B8B
    gl.getParameter(hint)
    check(gl, gl.INVALID_ENUM)
    gl.hint(hint, gl.NICEST)
    check(gl, gl.INVALID_ENUM)
    ext = gl.getExtension("OES_standard_derivatives")
    assert ext.FRAGMENT_SHADER_DERIVATIVE_HINT_OES == hint
    assert gl.getParameter(hint) == gl.DONT_CARE
    gl.hint(hint, gl.NICEST)
    assert gl.getParameter(hint) == gl.NICEST
    gl.hint(hint, 0x1234)
    check(gl, gl.INVALID_ENUM)


def test_oes_element_index_uint(gl):
    """oes-element-index-uint: UNSIGNED_INT indices need the extension, then draw and are
    range-checked like the others."""
    program(gl, attribs=["vPosition"])
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer())
    gl.bufferData(gl.ARRAY_BUFFER, f32(-1, -1, 3, -1, -1, 3), gl.STATIC_DRAW)
    gl.enableVertexAttribArray(0)
    gl.vertexAttribPointer(0, 2, gl.FLOAT, False, 0, 0)
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer())
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, np.array([0, 1, 2, 3], np.uint32), gl.STATIC_DRAW)
    gl.drawElements(gl.TRIANGLES, 3, gl.UNSIGNED_INT, 0)
    check(gl, gl.INVALID_ENUM)
    assert gl.getExtension("OES_element_index_uint") is not None
    gl.drawElements(gl.TRIANGLES, 3, gl.UNSIGNED_INT, 0)
    check(gl, gl.NO_ERROR)
    assert (gl.readPixels(0, 0, 16, 16, gl.RGBA, gl.UNSIGNED_BYTE) == [255, 0, 0, 255]).all()
    gl.drawElements(gl.TRIANGLES, 3, gl.UNSIGNED_INT, 2)
    check(gl, gl.INVALID_OPERATION, "offset not a multiple of 4")
    gl.drawElements(gl.TRIANGLES, 3, gl.UNSIGNED_INT, 4)
    check(gl, gl.INVALID_OPERATION, "index 3 is out of range")


def test_webgl_specific_stencil_rule(gl):
    """misc/webgl-specific-stencil-settings: front and back stencil masks and references must
    agree when the stencil test is on and the framebuffer has a stencil buffer, checked even
    for a draw of 0 vertices; without the buffer (this default framebuffer) or the test,
    anything goes."""
    _, sgl = make_canvas(attrs={"stencil": True})
    for ctx in (sgl, gl):
        standard_program(ctx)
        ctx.bindBuffer(ctx.ARRAY_BUFFER, ctx.createBuffer())
        ctx.enableVertexAttribArray(0)  # no pointer: fine for a draw of nothing
    cases = [
        (lambda c: c.stencilMask(255), False),
        (lambda c: c.stencilMaskSeparate(c.FRONT, 1), True),
        (lambda c: c.stencilMaskSeparate(c.BACK, 1), False),
        (lambda c: c.stencilFunc(c.ALWAYS, 0, 255), False),
        (lambda c: c.stencilFuncSeparate(c.BACK, c.ALWAYS, 1, 255), True),
        (lambda c: c.stencilFuncSeparate(c.FRONT, c.ALWAYS, 1, 255), False),
        (lambda c: c.stencilFuncSeparate(c.BACK, c.ALWAYS, 1, 1), True),
        (lambda c: c.stencilFuncSeparate(c.FRONT, c.ALWAYS, 1, 1), False),
    ]
    for ctx, test_on, has_buffer in ((sgl, True, True), (sgl, False, True), (gl, True, False)):
        (ctx.enable if test_on else ctx.disable)(ctx.STENCIL_TEST)
        for setup, mismatched in cases:
            setup(ctx)
            check(ctx, ctx.NO_ERROR)
            ctx.drawArrays(ctx.TRIANGLES, 0, 0)
            error = mismatched and test_on and has_buffer
            check(ctx, ctx.INVALID_OPERATION if error else ctx.NO_ERROR)
    for name in ("INFO_LOG_LENGTH", "SHADER_SOURCE_LENGTH", "ACTIVE_UNIFORM_MAX_LENGTH",
                 "ACTIVE_ATTRIBUTE_MAX_LENGTH", "FIXED", "SHADER_COMPILER"):  # fmt: skip
        assert not hasattr(gl, name), name
    gl.bindAttribLocation(gl.createProgram(), 0, "_webgl_a")
    check(gl, gl.INVALID_OPERATION)


def test_objects_from_another_context():
    """incorrect-context-object-behaviour: every call given an object of another context is
    INVALID_OPERATION (and changes nothing)."""
    _, a = make_canvas(2, 2)
    _, b = make_canvas(2, 2)
    pa, pb = standard_program(a, use=False), standard_program(b, use=False)
    sa = a.createShader(a.VERTEX_SHADER)
    sb = b.createShader(b.VERTEX_SHADER)
    tb, fb, rb = b.createTexture(), b.createFramebuffer(), b.createRenderbuffer()
    loc_a = a.getUniformLocation(pa, "u_matrix")
    calls = [
        lambda: a.compileShader(sb), lambda: a.linkProgram(pb), lambda: a.attachShader(pa, sb),
        lambda: a.attachShader(pb, sa), lambda: a.detachShader(pa, sb),
        lambda: a.detachShader(pb, sa), lambda: a.shaderSource(sb, "foo"),
        lambda: a.bindAttribLocation(pb, 0, "foo"), lambda: a.bindFramebuffer(a.FRAMEBUFFER, fb),
        lambda: a.bindRenderbuffer(a.RENDERBUFFER, rb), lambda: a.bindTexture(a.TEXTURE_2D, tb),
        lambda: a.getProgramParameter(pb, a.LINK_STATUS), lambda: a.getProgramInfoLog(pb),
        lambda: a.getShaderParameter(sb, a.SHADER_TYPE), lambda: a.getShaderInfoLog(sb),
        lambda: a.getShaderSource(sb), lambda: a.getUniform(pb, loc_a),
        lambda: a.getUniformLocation(pb, "u_matrix"), lambda: a.useProgram(pb),
        lambda: a.deleteTexture(tb),
    ]  # fmt: skip
    for call in calls:
        call()
        check(a, a.INVALID_OPERATION)
    a.bindFramebuffer(a.FRAMEBUFFER, a.createFramebuffer())
    a.framebufferRenderbuffer(a.FRAMEBUFFER, a.DEPTH_ATTACHMENT, a.RENDERBUFFER, rb)
    check(a, a.INVALID_OPERATION)
    a.framebufferTexture2D(a.FRAMEBUFFER, a.COLOR_ATTACHMENT0, a.TEXTURE_2D, tb, 0)
    check(a, a.INVALID_OPERATION)
    a.useProgram(pa)
    a.uniformMatrix4fv(b.getUniformLocation(pb, "u_matrix"), False, np.eye(4).ravel())
    check(a, a.INVALID_OPERATION)
    assert a.isTexture(tb) is False and a.isProgram(pb) is False
    check(a, a.NO_ERROR)
    assert b.isProgram(pb) is True


def test_constants_present_and_removed(gl):
    """constants-and-properties: IDL constants (STENCIL_INDEX included) are present with their
    values; the ES 2.0 constants WebGL removed are absent; the only other data properties are
    drawingBufferWidth/Height and canvas (plus pywebgl's documented ``renderer`` hook)."""
    for name, value in (("STENCIL_INDEX", 0x1901), ("TEXTURE", 0x1702),
                        ("DEPTH_COMPONENT", 0x1902), ("INVALID_FRAMEBUFFER_OPERATION", 0x0506),
                        ("FRAMEBUFFER_INCOMPLETE_DIMENSIONS", 0x8CD9), ("TEXTURE31", 0x84DF),
                        ("UNPACK_COLORSPACE_CONVERSION_WEBGL", 0x9243),
                        ("VERTEX_ATTRIB_ARRAY_BUFFER_BINDING", 0x889F),
                        ("BLEND_EQUATION", 0x8009), ("BLEND_EQUATION_RGB", 0x8009)):  # fmt: skip
        assert getattr(gl, name) == value, name
    for name in ("NUM_COMPRESSED_TEXTURE_FORMATS", "FIXED", "ACTIVE_UNIFORM_MAX_LENGTH",
                 "ACTIVE_ATTRIBUTE_MAX_LENGTH", "EXTENSIONS", "INFO_LOG_LENGTH",
                 "SHADER_SOURCE_LENGTH", "SHADER_COMPILER", "SHADER_BINARY_FORMATS",
                 "NUM_SHADER_BINARY_FORMATS"):  # fmt: skip
        assert not hasattr(gl, name), name
    data = {n for n in dir(gl) if not n.startswith("_") and not n.isupper()
            and not callable(getattr(gl, n))}  # fmt: skip
    assert data <= {"drawingBufferWidth", "drawingBufferHeight", "canvas", "renderer"}
    assert type(gl.drawingBufferWidth) is int


def test_expandos_survive(gl):
    """expando-loss / get-extension: properties set on WebGL objects and extension objects
    are still there when the same object comes back from a query."""
    buf = gl.createBuffer()
    buf.tag = "mine"
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    assert gl.getParameter(gl.ARRAY_BUFFER_BINDING).tag == "mine"
    for name in gl.getSupportedExtensions():
        ext = gl.getExtension(name)
        ext.test_property = 123
        assert gl.getExtension(name.swapcase()).test_property == 123
    info = gl.getShaderPrecisionFormat(gl.VERTEX_SHADER, gl.LOW_FLOAT)
    info.extra = 1  # new properties are fine; the IDL attributes stay read-only
    assert info.extra == 1
    check(gl, gl.NO_ERROR)
