"""OES_vertex_array_object: the object's lifetime and binding, which state a vertex array
object owns (attribute arrays, divisors, the element buffer) and which it does not (generic
values, ARRAY_BUFFER), drawing with each binding, buffers deleted while vertex arrays refer to
them, bufferData on a referenced buffer, objects of another or a lost context.  The cases
follow conformance oes-vertex-array-object.html and oes-vertex-array-object-bufferData.html;
colours are hand-computed (flat-coloured quads)."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.webgl.objects import WebGLObject, WebGLVertexArrayObjectOES

from .instanced_drawing import COLOR, POSITION, array, context, elements, errors, program

BINDING = 0x85B5
VS = """
attribute vec4 aPosition;
attribute vec4 aColor;
varying vec4 vColor;
void main() { vColor = aColor; gl_Position = aPosition; }
"""
FS = "precision mediump float; varying vec4 vColor; void main() { gl_FragColor = vColor; }"
FULL_QUAD = [1, 1, -1, 1, -1, -1, 1, -1]
QUAD_INDICES = [0, 1, 2, 0, 2, 3]


def centre(gl) -> list[int]:
    return gl.readPixels(8, 8, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE)[0, 0].tolist()


def colour_array(gl, rgba):
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(gl.ARRAY_BUFFER, np.array(rgba * 4, np.uint8), gl.STATIC_DRAW)
    gl.enableVertexAttribArray(COLOR)
    gl.vertexAttribPointer(COLOR, 4, gl.UNSIGNED_BYTE, True, 0, 0)
    return buf


@pytest.fixture
def setup():
    gl = context(16, 16)
    ext = gl.getExtension("OES_vertex_array_object")
    program(gl, VS, FS, {"aPosition": POSITION, "aColor": COLOR})
    return gl, ext


def test_binding_query_needs_the_extension():
    gl = context()
    assert gl.getParameter(BINDING) is None
    assert errors(gl) == [gl.INVALID_ENUM]
    ext = gl.getExtension("OES_vertex_array_object")
    assert ext is gl.getExtension("OES_vertex_array_object")
    assert ext.VERTEX_ARRAY_BINDING_OES == BINDING
    assert gl.getParameter(BINDING) is None and errors(gl) == []


def test_lifetime_and_binding(setup):
    gl, ext = setup
    vao0, vao1 = ext.createVertexArrayOES(), ext.createVertexArrayOES()
    assert isinstance(vao0, WebGLVertexArrayObjectOES) and isinstance(vao0, WebGLObject)
    assert not ext.isVertexArrayOES(vao0)  # never bound
    assert not ext.isVertexArrayOES(None)
    ext.bindVertexArrayOES(vao0)
    assert gl.getParameter(BINDING) is vao0 and ext.isVertexArrayOES(vao0)
    ext.bindVertexArrayOES(vao1)
    assert gl.getParameter(BINDING) is vao1
    ext.deleteVertexArrayOES(vao1)  # deleting the bound one binds the default
    assert gl.getParameter(BINDING) is None and not ext.isVertexArrayOES(vao1)
    ext.bindVertexArrayOES(vao1)
    assert errors(gl) == [gl.INVALID_OPERATION]
    ext.deleteVertexArrayOES(vao1)  # twice: ignored
    ext.deleteVertexArrayOES(None)
    ext.bindVertexArrayOES(None)
    assert errors(gl) == [] and ext.isVertexArrayOES(vao0)
    with pytest.raises(TypeError):
        ext.bindVertexArrayOES(gl.createBuffer())


def test_state_owned_per_vertex_array(setup):
    gl, ext = setup
    instancing = gl.getExtension("ANGLE_instanced_arrays")
    states = []
    for n in range(16):
        gl.bindBuffer(gl.ARRAY_BUFFER, None)
        vao = ext.createVertexArrayOES()
        ext.bindVertexArrayOES(vao)
        buf = el = None
        if n % 2 == 0:
            gl.enableVertexAttribArray(n)
            buf = gl.createBuffer()
            gl.bindBuffer(gl.ARRAY_BUFFER, buf)
            gl.bufferData(gl.ARRAY_BUFFER, 1024, gl.STATIC_DRAW)
            gl.vertexAttribPointer(n, 1 + n % 4, gl.FLOAT, True, n * 4, n * 4)
            instancing.vertexAttribDivisorANGLE(n, n + 1)
            el = elements(gl, [0, 1, 2])
        states.append((vao, buf, el))
        ext.bindVertexArrayOES(None)
    assert gl.getParameter(gl.ELEMENT_ARRAY_BUFFER_BINDING) is None
    assert gl.getVertexAttrib(0, gl.VERTEX_ATTRIB_ARRAY_ENABLED) is False
    for n, (vao, buf, el) in enumerate(states):
        ext.bindVertexArrayOES(vao)
        q = gl.getVertexAttrib
        assert q(n, gl.VERTEX_ATTRIB_ARRAY_ENABLED) is (n % 2 == 0)
        assert q(n, gl.VERTEX_ATTRIB_ARRAY_BUFFER_BINDING) is buf
        assert gl.getParameter(gl.ELEMENT_ARRAY_BUFFER_BINDING) is el
        if buf is not None:
            assert (q(n, gl.VERTEX_ATTRIB_ARRAY_SIZE), q(n, gl.VERTEX_ATTRIB_ARRAY_STRIDE),
                    gl.getVertexAttribOffset(n, gl.VERTEX_ATTRIB_ARRAY_POINTER),
                    q(n, gl.VERTEX_ATTRIB_ARRAY_NORMALIZED)) == (1 + n % 4, n * 4, n * 4, True)
            assert q(n, instancing.VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE) == n + 1
    assert errors(gl) == []


def test_generic_values_and_array_buffer_are_not_vertex_array_state(setup):
    gl, ext = setup
    vao = ext.createVertexArrayOES()
    gl.vertexAttrib4f(0, 0, 1, 2, 3)
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    ext.bindVertexArrayOES(vao)
    assert gl.getVertexAttrib(0, gl.CURRENT_VERTEX_ATTRIB).tolist() == [0, 1, 2, 3]
    assert gl.getParameter(gl.ARRAY_BUFFER_BINDING) is buf
    gl.vertexAttrib4f(0, 4, 5, 6, 7)
    gl.bindBuffer(gl.ARRAY_BUFFER, None)
    ext.bindVertexArrayOES(None)
    assert gl.getVertexAttrib(0, gl.CURRENT_VERTEX_ATTRIB).tolist() == [4, 5, 6, 7]
    assert gl.getParameter(gl.ARRAY_BUFFER_BINDING) is None


def test_draws_use_the_bound_vertex_array(setup):
    gl, ext = setup
    array(gl, POSITION, FULL_QUAD, 2)
    colour_array(gl, [0, 255, 0, 255])
    elements(gl, QUAD_INDICES, np.uint8)
    vao = ext.createVertexArrayOES()
    ext.bindVertexArrayOES(vao)
    array(gl, POSITION, [0.5 * v for v in FULL_QUAD], 2)  # colour array disabled here
    elements(gl, QUAD_INDICES, np.uint8)
    gl.vertexAttrib4f(COLOR, 1, 0, 0, 1)
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_BYTE, 0)
    assert centre(gl) == [255, 0, 0, 255]
    assert gl.readPixels(1, 1, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE)[0, 0].tolist() == [0, 0, 0, 0]
    ext.bindVertexArrayOES(None)
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_BYTE, 0)
    assert gl.readPixels(1, 1, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE)[0, 0].tolist() == [0, 255, 0, 255]
    ext.bindVertexArrayOES(vao)
    ext.deleteVertexArrayOES(vao)  # back on the default vertex array
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_BYTE, 0)
    assert gl.readPixels(1, 1, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE)[0, 0].tolist() == [0, 255, 0, 255]
    assert errors(gl) == []


def test_buffers_deleted_while_unbound_vertex_arrays_use_them(setup):
    gl, ext = setup
    positions = array(gl, POSITION, FULL_QUAD, 2)
    colours = [[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255]]
    vaos, colour_bufs, element_bufs = [], [], []
    for rgba in colours:
        vaos.append(ext.createVertexArrayOES())
        ext.bindVertexArrayOES(vaos[-1])
        gl.bindBuffer(gl.ARRAY_BUFFER, positions)
        gl.enableVertexAttribArray(POSITION)
        gl.vertexAttribPointer(POSITION, 2, gl.FLOAT, False, 0, 0)
        element_bufs.append(elements(gl, QUAD_INDICES, np.uint8))
        colour_bufs.append(colour_array(gl, rgba))
    ext.bindVertexArrayOES(None)
    for vao, cbuf, ebuf in zip(vaos, colour_bufs, element_bufs, strict=True):
        gl.deleteBuffer(cbuf)
        gl.deleteBuffer(ebuf)
        ext.bindVertexArrayOES(vao)
        assert gl.getVertexAttrib(COLOR, gl.VERTEX_ATTRIB_ARRAY_BUFFER_BINDING) is cbuf
        ext.bindVertexArrayOES(None)
    gl.deleteBuffer(positions)
    for vao, rgba in zip(vaos, colours, strict=True):
        ext.bindVertexArrayOES(vao)
        gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_BYTE, 0)
        assert centre(gl) == rgba
    assert errors(gl) == []
    assert not any(gl.isBuffer(b) for b in colour_bufs)


def test_buffers_deleted_while_bound_leave_only_the_bound_vertex_array(setup):
    gl, ext = setup
    positions = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, positions)
    gl.bufferData(gl.ARRAY_BUFFER, np.array(FULL_QUAD, np.float32), gl.STATIC_DRAW)
    vaos = []
    for _ in range(3):
        vaos.append(ext.createVertexArrayOES())
        ext.bindVertexArrayOES(vaos[-1])
        gl.bindBuffer(gl.ARRAY_BUFFER, positions)
        gl.enableVertexAttribArray(POSITION)
        gl.vertexAttribPointer(POSITION, 2, gl.FLOAT, False, 0, 0)
        elements(gl, QUAD_INDICES, np.uint8)
        gl.vertexAttrib4f(COLOR, 0, 0, 1, 1)
    for i, vao in enumerate(vaos):
        ext.bindVertexArrayOES(vao)
        gl.deleteBuffer(positions)  # detaches only from the first (bound) one; then a no-op
        held = gl.getVertexAttrib(POSITION, gl.VERTEX_ATTRIB_ARRAY_BUFFER_BINDING)
        assert (held is positions) == (i != 0)
        gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_BYTE, 0)
        assert errors(gl) == ([gl.INVALID_OPERATION] if i == 0 else [])
        if i:
            assert centre(gl) == [0, 0, 255, 255]


def test_buffer_data_on_a_referenced_buffer_is_drawn(setup):
    """oes-vertex-array-object-bufferData.html: new data in a buffer a VAO points at."""
    gl, ext = setup
    vao = ext.createVertexArrayOES()
    ext.bindVertexArrayOES(vao)
    positions = array(gl, POSITION, FULL_QUAD, 2)
    colours = colour_array(gl, [255, 0, 0, 255])
    elements(gl, QUAD_INDICES, np.uint8)
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_BYTE, 0)
    assert centre(gl) == [255, 0, 0, 255]
    ext.bindVertexArrayOES(None)
    gl.bindBuffer(gl.ARRAY_BUFFER, colours)
    gl.bufferData(gl.ARRAY_BUFFER, np.array([0, 255, 255, 255] * 4, np.uint8), gl.STATIC_DRAW)
    gl.bindBuffer(gl.ARRAY_BUFFER, positions)
    gl.bufferData(gl.ARRAY_BUFFER, np.array([0.5 * v for v in FULL_QUAD], np.float32),
                  gl.STATIC_DRAW)
    ext.bindVertexArrayOES(vao)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_BYTE, 0)
    assert centre(gl) == [0, 255, 255, 255]
    assert gl.readPixels(1, 1, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE)[0, 0].tolist() == [0, 0, 0, 0]
    assert errors(gl) == []


def test_objects_of_another_context():
    a, b = context(), context()
    ext_a = a.getExtension("OES_vertex_array_object")
    ext_b = b.getExtension("OES_vertex_array_object")
    vao_a, vao_b = ext_a.createVertexArrayOES(), ext_b.createVertexArrayOES()
    ext_a.bindVertexArrayOES(vao_a)
    ext_a.bindVertexArrayOES(None)
    assert not ext_a.isVertexArrayOES(vao_b) and errors(a) == []
    ext_a.deleteVertexArrayOES(vao_b)
    assert errors(a) == [a.INVALID_OPERATION]
    ext_a.bindVertexArrayOES(vao_b)
    assert errors(a) == [a.INVALID_OPERATION]
    ext_b.deleteVertexArrayOES(vao_b)
    ext_a.deleteVertexArrayOES(vao_b)  # the context check comes before "already deleted"
    assert errors(a) == [a.INVALID_OPERATION]
    assert ext_a.isVertexArrayOES(vao_a)


def test_context_loss_invalidates_vertex_arrays():
    gl = context()
    gl.canvas.addEventListener("webglcontextlost", lambda e: e.preventDefault())
    ext = gl.getExtension("OES_vertex_array_object")
    vao = ext.createVertexArrayOES()
    ext.bindVertexArrayOES(vao)
    lose = gl.getExtension("WEBGL_lose_context")
    lose.loseContext()
    assert gl.getError() == gl.CONTEXT_LOST_WEBGL
    born_lost = ext.createVertexArrayOES()  # not null: an invalidated object
    assert isinstance(born_lost, WebGLVertexArrayObjectOES) and born_lost._context is None
    assert ext.isVertexArrayOES(born_lost) is False
    assert ext.isVertexArrayOES(vao) is False
    assert ext.bindVertexArrayOES(vao) is None and gl.getError() == gl.NO_ERROR
    lose.restoreContext()
    gl.canvas.process_pending_restore()
    ext2 = gl.getExtension("OES_vertex_array_object")
    assert gl.getParameter(BINDING) is None
    ext2.bindVertexArrayOES(vao)
    assert errors(gl) == [gl.INVALID_OPERATION]
    assert not ext2.isVertexArrayOES(vao)
