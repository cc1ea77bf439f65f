"""Transform feedback beyond the Chromium scene: the captured bytes, the primitives-written
query, link failures for varyings the vertex shader lacks, and the state machine's errors."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl import Canvas

VS = """attribute vec2 p; varying vec3 v; varying float w;
void main() { v = vec3(p, p.x * p.y); w = 2.0; gl_Position = vec4(p * 0.5, 0.0, 1.0); }"""
FS = "precision mediump float; varying vec3 v; varying float w; void main() { gl_FragColor = vec4(v, w); }"


def _program(gl, varyings, mode):
    prog = gl.createProgram()
    for kind, src in ((gl.VERTEX_SHADER, VS), (gl.FRAGMENT_SHADER, FS)):
        shader = gl.createShader(kind)
        gl.shaderSource(shader, src)
        gl.compileShader(shader)
        gl.attachShader(prog, shader)
    gl.bindAttribLocation(prog, 0, "p")
    gl.transformFeedbackVaryings(prog, varyings, mode)
    gl.linkProgram(prog)
    return prog


@pytest.fixture
def gl():
    gl = Canvas(4, 4).getContext("webgl2", {"antialias": False})
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(gl.ARRAY_BUFFER, np.array([1, 2, 3, 4, 5, 6, 7, 8], np.float32),
                  gl.STATIC_DRAW)
    gl.enableVertexAttribArray(0)
    gl.vertexAttribPointer(0, 2, gl.FLOAT, False, 0, 0)
    gl.bindBuffer(gl.ARRAY_BUFFER, None)
    return gl


def test_interleaved_capture_bytes_and_primitives_written(gl):
    prog = _program(gl, ["v", "gl_Position"], gl.INTERLEAVED_ATTRIBS)
    assert gl.getProgramParameter(prog, gl.LINK_STATUS)
    assert gl.getProgramParameter(prog, gl.TRANSFORM_FEEDBACK_VARYINGS) == 2
    assert gl.getProgramParameter(prog, gl.TRANSFORM_FEEDBACK_BUFFER_MODE) == gl.INTERLEAVED_ATTRIBS
    info = gl.getTransformFeedbackVarying(prog, 1)
    assert (info.name, info.size, info.type) == ("gl_Position", 1, gl.FLOAT_VEC4)
    gl.useProgram(prog)
    out = gl.createBuffer()
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, out)
    gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, 4 * 7 * 4, gl.STREAM_READ)
    q = gl.createQuery()
    gl.beginQuery(gl.TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, q)
    gl.beginTransformFeedback(gl.POINTS)
    gl.drawArraysInstanced(gl.POINTS, 2, 2, 2)  # vertices 2, 3, then again for instance 1
    gl.endTransformFeedback()
    gl.endQuery(gl.TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN)
    assert gl.getError() == gl.NO_ERROR
    gl.canvas.present()
    assert gl.getQueryParameter(q, gl.QUERY_RESULT) == 4
    got = np.zeros(28, np.float32)
    gl.getBufferSubData(gl.TRANSFORM_FEEDBACK_BUFFER, 0, got)
    rows = got.reshape(4, 7)
    assert rows[0].tolist() == [5.0, 6.0, 30.0, 2.5, 3.0, 0.0, 1.0]
    assert rows[1].tolist() == [7.0, 8.0, 56.0, 3.5, 4.0, 0.0, 1.0]
    assert (rows[2:] == rows[:2]).all()


def test_a_varying_the_vertex_shader_lacks_fails_the_link(gl):
    prog = _program(gl, ["v", "nope"], gl.SEPARATE_ATTRIBS)
    assert not gl.getProgramParameter(prog, gl.LINK_STATUS)
    assert "nope" in gl.getProgramInfoLog(prog)
    twice = _program(gl, ["w", "w"], gl.INTERLEAVED_ATTRIBS)
    assert not gl.getProgramParameter(twice, gl.LINK_STATUS)
    gl.transformFeedbackVaryings(twice, ["a"] * 5, gl.SEPARATE_ATTRIBS)
    assert gl.getError() == gl.INVALID_VALUE  # more than MAX_..._SEPARATE_ATTRIBS


def test_state_machine_errors(gl):
    prog = _program(gl, ["w"], gl.SEPARATE_ATTRIBS)
    gl.useProgram(prog)
    gl.beginTransformFeedback(gl.POINTS)
    assert gl.getError() == gl.INVALID_OPERATION  # no buffer at binding 0
    out = gl.createBuffer()
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, out)
    gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, 64, gl.STREAM_READ)
    gl.beginTransformFeedback(gl.TRIANGLE_STRIP)
    assert gl.getError() == gl.INVALID_ENUM
    gl.beginTransformFeedback(gl.LINES)
    assert gl.getParameter(gl.TRANSFORM_FEEDBACK_ACTIVE) is True
    for call in (lambda: gl.useProgram(None), lambda: gl.linkProgram(prog),
                 lambda: gl.resumeTransformFeedback(),
                 lambda: gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, None),
                 lambda: gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, None)):
        call()
        assert gl.getError() == gl.INVALID_OPERATION
    gl.pauseTransformFeedback()
    assert gl.getParameter(gl.TRANSFORM_FEEDBACK_PAUSED) is True
    tf = gl.createTransformFeedback()
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, tf)  # allowed while paused
    assert gl.getError() == gl.NO_ERROR and gl.isTransformFeedback(tf)
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, None)
    gl.resumeTransformFeedback()
    gl.endTransformFeedback()
    gl.endTransformFeedback()
    assert gl.getError() == gl.INVALID_OPERATION
    gl.deleteTransformFeedback(tf)
    assert not gl.isTransformFeedback(tf) and gl.getError() == gl.NO_ERROR
