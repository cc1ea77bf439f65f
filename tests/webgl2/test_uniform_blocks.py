"""GLSL ES 3.00 uniform blocks end to end on a WebGL 2 context: the program queries
(getUniformBlockIndex, getActiveUniformBlockParameter/Name, getUniformIndices,
getActiveUniforms with the std140 layout, uniformBlockBinding), the buffer bound with
bindBufferBase/Range decoded into the shaders' values at draw time, and the draw errors of
blocks without a large enough buffer or with a buffer bound for transform feedback."""

from __future__ import annotations

import numpy as np
import pytest

from tests.extensions.instanced_drawing import PATHS

from .es3_programs import attribute, context, frame, program

VS = """#version 300 es
in vec4 p;
uniform Offset { vec2 shift; vec3 unused; };
void main() { gl_Position = p + vec4(shift, 0, 0); }"""
FS = """#version 300 es
precision highp float;
uniform Material {
  vec4 colour;
  layout(row_major) mat2 swap;
  float weights[2];
  ivec2 signs;
  bool on;
} material;
out vec4 o;
void main() {
  vec2 rg = material.swap * material.colour.rg;
  float b = material.weights[0] + material.weights[1];
  float a = material.on ? float(material.signs.x + material.signs.y) : 0.0;
  o = vec4(rg, b, a);
}"""
FS_ARRAY = """#version 300 es
precision highp float;
uniform Tint { vec4 c; } tints[2];
out vec4 o;
void main() { o = tints[0].c + tints[1].c; }"""
QUAD = [[-1, -1, 0, 1], [3, -1, 0, 1], [-1, 3, 0, 1]]


def _setup(compiled=False, fs=FS):
    gl = context(4, 4, compiled)
    prog = program(gl, VS, fs, {"p": 0})
    attribute(gl, 0, QUAD, 4)
    return gl, prog


def _offsets(gl, prog, names):
    idx = gl.getUniformIndices(prog, names)
    assert gl.INVALID_INDEX not in idx, dict(zip(names, idx, strict=True))
    return idx, gl.getActiveUniforms(prog, idx, gl.UNIFORM_OFFSET)


def _buffer(gl, binding, data, offset=0, size=None):
    buf = gl.createBuffer()
    gl.bindBuffer(gl.UNIFORM_BUFFER, buf)
    gl.bufferData(gl.UNIFORM_BUFFER, data, gl.DYNAMIC_DRAW)
    if size is None:
        gl.bindBufferBase(gl.UNIFORM_BUFFER, binding, buf)
    else:
        gl.bindBufferRange(gl.UNIFORM_BUFFER, binding, buf, offset, size)
    return buf


def test_block_and_member_queries_report_the_std140_layout():
    gl, prog = _setup()
    assert gl.getProgramParameter(prog, gl.ACTIVE_UNIFORM_BLOCKS) == 2
    off, mat = gl.getUniformBlockIndex(prog, "Offset"), gl.getUniformBlockIndex(prog, "Material")
    assert sorted([off, mat]) == [0, 1]
    assert gl.getUniformBlockIndex(prog, "material") == gl.INVALID_INDEX  # the instance name
    assert gl.getActiveUniformBlockName(prog, mat) == "Material"
    param = gl.getActiveUniformBlockParameter
    # colour 0, swap 16 (two rows 16 apart), weights 48 (stride 16), signs 80, on 88 -> 96
    assert param(prog, mat, gl.UNIFORM_BLOCK_DATA_SIZE) == 96
    assert param(prog, off, gl.UNIFORM_BLOCK_DATA_SIZE) == 32
    assert param(prog, mat, gl.UNIFORM_BLOCK_ACTIVE_UNIFORMS) == 5
    # every member of a std140 block is active, the unused one included
    assert param(prog, off, gl.UNIFORM_BLOCK_ACTIVE_UNIFORMS) == 2
    assert param(prog, mat, gl.UNIFORM_BLOCK_REFERENCED_BY_FRAGMENT_SHADER) is True
    assert param(prog, mat, gl.UNIFORM_BLOCK_REFERENCED_BY_VERTEX_SHADER) is False
    assert param(prog, off, gl.UNIFORM_BLOCK_REFERENCED_BY_VERTEX_SHADER) is True
    names = ["Material.colour", "Material.swap", "Material.weights", "Material.signs",
             "Material.on", "shift", "unused"]
    idx, offsets = _offsets(gl, prog, names)
    assert sorted(param(prog, mat, gl.UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES).tolist()) == \
        sorted(idx[:5])
    assert offsets == [0, 16, 48, 80, 88, 0, 16]
    active = gl.getActiveUniforms
    assert active(prog, idx, gl.UNIFORM_ARRAY_STRIDE) == [0, 0, 16, 0, 0, 0, 0]
    assert active(prog, idx, gl.UNIFORM_MATRIX_STRIDE) == [0, 16, 0, 0, 0, 0, 0]
    assert active(prog, idx, gl.UNIFORM_IS_ROW_MAJOR) == [False, True] + [False] * 5
    assert active(prog, idx, gl.UNIFORM_BLOCK_INDEX) == [mat] * 5 + [off] * 2
    assert active(prog, idx, gl.UNIFORM_SIZE) == [1, 1, 2, 1, 1, 1, 1]
    assert active(prog, idx[:1], gl.UNIFORM_TYPE) == [gl.FLOAT_VEC4]
    assert gl.getUniformIndices(prog, ["Material.colour[0]", "colour", "Offset.shift"]) == \
        [gl.INVALID_INDEX] * 3
    assert gl.getActiveUniform(prog, idx[2]).name == "Material.weights[0]"
    # block members have no location: their values come from the buffer
    assert gl.getUniformLocation(prog, "shift") is None
    assert gl.getUniformLocation(prog, "Material.colour") is None
    assert param(prog, mat, gl.UNIFORM_BLOCK_BINDING) == 0
    gl.uniformBlockBinding(prog, mat, 5)
    assert param(prog, mat, gl.UNIFORM_BLOCK_BINDING) == 5
    assert gl.getError() == gl.NO_ERROR
    gl.uniformBlockBinding(prog, 2, 0)
    assert gl.getError() == gl.INVALID_VALUE
    gl.linkProgram(prog)  # a successful link resets the bindings
    assert param(prog, mat, gl.UNIFORM_BLOCK_BINDING) == 0


def _material_bytes(gl, prog, colour, weights, signs, on):
    _, (c, s, w, i, b, _, _) = _offsets(gl, prog, [
        "Material.colour", "Material.swap", "Material.weights", "Material.signs",
        "Material.on", "shift", "unused"])
    data = np.zeros(96, np.uint8)
    f = data.view(np.float32)
    f[c // 4:c // 4 + 4] = colour
    # row major mat2 [[0, 1], [1, 0]]: rows 16 bytes apart
    f[s // 4:s // 4 + 2] = [0, 1]
    f[s // 4 + 4:s // 4 + 6] = [1, 0]
    f[w // 4] = weights[0]
    f[w // 4 + 4] = weights[1]
    data.view(np.int32)[i // 4:i // 4 + 2] = signs
    data.view(np.uint32)[b // 4] = on
    return data


@pytest.mark.parametrize("compiled", PATHS)
def test_draws_read_the_bound_buffers_through_their_bindings(compiled):
    gl, prog = _setup(compiled)
    mat = gl.getUniformBlockIndex(prog, "Material")
    gl.uniformBlockBinding(prog, mat, 3)
    data = _material_bytes(gl, prog, [0.2, 0.6, 0, 0], [0.25, 0.5], [-2, 3], 7)
    _buffer(gl, 3, data)
    # Offset at binding 0: a shift of (0, 0) in the second 256-byte slot of a larger buffer
    shift = np.zeros(512 + 32, np.uint8)
    shift.view(np.float32)[0:2] = [5.0, 5.0]  # a first slot that would move the quad away
    _buffer(gl, 0, shift, 256, 32)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert gl.getError() == gl.NO_ERROR
    px = frame(gl)
    # rg swapped by the row-major matrix, b = 0.75, a = on ? -2 + 3 : 0
    assert (px.reshape(-1, 4) == [153, 51, 191, 255]).all()
    # the buffer's new contents show at the next draw (no copy kept at binding time)
    data2 = _material_bytes(gl, prog, [1, 0, 0, 0], [0, 0], [1, 0], 0)
    gl.bindBuffer(gl.UNIFORM_BUFFER, gl.getIndexedParameter(gl.UNIFORM_BUFFER_BINDING, 3))
    gl.bufferSubData(gl.UNIFORM_BUFFER, 0, data2)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert (frame(gl).reshape(-1, 4) == [0, 255, 0, 0]).all()


@pytest.mark.parametrize("compiled", PATHS)
def test_instance_arrays_are_one_block_per_element(compiled):
    gl, prog = _setup(compiled, FS_ARRAY)
    first, second = (gl.getUniformBlockIndex(prog, f"Tint[{i}]") for i in range(2))
    assert gl.INVALID_INDEX not in (first, second) and first != second
    assert gl.getUniformBlockIndex(prog, "Tint") == gl.INVALID_INDEX
    assert gl.getActiveUniformBlockName(prog, second) == "Tint[1]"
    assert gl.getUniformIndices(prog, ["Tint.c"]) != [gl.INVALID_INDEX]
    gl.uniformBlockBinding(prog, first, 1)
    gl.uniformBlockBinding(prog, second, 2)
    _buffer(gl, 1, np.array([0.5, 0, 0, 0.5], np.float32))
    _buffer(gl, 2, np.array([0, 0, 1, 0.5], np.float32))
    off = gl.getUniformBlockIndex(prog, "Offset")
    gl.uniformBlockBinding(prog, off, 4)
    _buffer(gl, 4, np.zeros(8, np.float32))
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert gl.getError() == gl.NO_ERROR
    assert (frame(gl).reshape(-1, 4) == [128, 0, 255, 255]).all()


def test_draws_without_a_large_enough_buffer_fail():
    gl, prog = _setup()
    gl.clearColor(0, 0, 1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.uniformBlockBinding(prog, gl.getUniformBlockIndex(prog, "Offset"), 1)
    _buffer(gl, 1, np.zeros(32, np.uint8))
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert gl.getError() == gl.INVALID_OPERATION  # Material at binding 0: no buffer
    buf = gl.createBuffer()
    gl.bindBufferBase(gl.UNIFORM_BUFFER, 0, buf)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert gl.getError() == gl.INVALID_OPERATION  # a buffer without data
    gl.bufferData(gl.UNIFORM_BUFFER, 95, gl.DYNAMIC_DRAW)
    gl.drawArraysInstanced(gl.TRIANGLES, 0, 3, 2)
    assert gl.getError() == gl.INVALID_OPERATION  # one byte short of 96
    gl.bufferData(gl.UNIFORM_BUFFER, 512, gl.DYNAMIC_DRAW)
    gl.bindBufferRange(gl.UNIFORM_BUFFER, 0, buf, 256, 64)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert gl.getError() == gl.INVALID_OPERATION  # the range is too small
    gl.bindBufferRange(gl.UNIFORM_BUFFER, 0, buf, 256, 512)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert gl.getError() == gl.NO_ERROR  # the range reaches past the end: 256 bytes left
    gl.bufferData(gl.UNIFORM_BUFFER, 300, gl.DYNAMIC_DRAW)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert gl.getError() == gl.INVALID_OPERATION  # the buffer shrank under the range
    # the failed draws drew nothing; the one that passed drew zeros (o = (0, 0, 0, 0))
    assert (frame(gl).reshape(-1, 4) == [0, 0, 0, 0]).all()


def test_a_buffer_bound_for_transform_feedback_cannot_feed_uniforms():
    gl = context(4, 4)
    vs = """#version 300 es
in vec4 p;
uniform Offset { vec4 shift; };
out vec4 moved;
void main() { moved = p + shift; gl_Position = moved; }"""
    fs = """#version 300 es
precision mediump float; in vec4 moved; out vec4 o; void main() { o = moved; }"""
    prog = gl.createProgram()
    for kind, src in ((gl.VERTEX_SHADER, vs), (gl.FRAGMENT_SHADER, fs)):
        sh = gl.createShader(kind)
        gl.shaderSource(sh, src)
        gl.compileShader(sh)
        gl.attachShader(prog, sh)
    gl.bindAttribLocation(prog, 0, "p")
    gl.transformFeedbackVaryings(prog, ["moved"], gl.INTERLEAVED_ATTRIBS)
    gl.linkProgram(prog)
    assert gl.getProgramParameter(prog, gl.LINK_STATUS), gl.getProgramInfoLog(prog)
    gl.useProgram(prog)
    attribute(gl, 0, [[0, 0, 0, 1]], 4)
    shared = _buffer(gl, 0, np.zeros(64, np.float32))
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, shared)
    gl.beginTransformFeedback(gl.POINTS)
    gl.drawArrays(gl.POINTS, 0, 1)
    assert gl.getError() == gl.INVALID_OPERATION
    gl.endTransformFeedback()
    gl.drawArrays(gl.POINTS, 0, 1)  # still bound for transform feedback (as Chromium)
    assert gl.getError() == gl.INVALID_OPERATION
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, None)
    gl.drawArrays(gl.POINTS, 0, 1)
    assert gl.getError() == gl.NO_ERROR
