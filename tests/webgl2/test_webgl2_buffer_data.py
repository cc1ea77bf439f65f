"""What the WebGL 2 buffer entry points do to the data (the errors are checked against
Chromium in test_webgl2_errors_match_chromium.py): srcOffset/length uploads,
copyBufferSubData, getBufferSubData into typed arrays, the indexed bindings and what
deleting a buffer unbinds."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl import Canvas


@pytest.fixture
def gl():
    return Canvas(4, 4).getContext("webgl2")


def _read(gl, target, dtype, n, offset=0):
    out = np.zeros(n, dtype)
    gl.getBufferSubData(target, offset, out)
    return out


def test_src_offset_and_length_are_in_elements(gl):
    buf = gl.createBuffer()
    gl.bindBuffer(gl.COPY_READ_BUFFER, buf)
    data = np.arange(10, dtype=np.uint16) * 100
    gl.bufferData(gl.COPY_READ_BUFFER, data, gl.STATIC_DRAW, 3, 4)
    assert gl.getBufferParameter(gl.COPY_READ_BUFFER, gl.BUFFER_SIZE) == 8
    assert _read(gl, gl.COPY_READ_BUFFER, np.uint16, 4).tolist() == [300, 400, 500, 600]
    gl.bufferSubData(gl.COPY_READ_BUFFER, 2, np.array([7, 8, 9], np.uint16), 1)
    assert _read(gl, gl.COPY_READ_BUFFER, np.uint16, 4).tolist() == [300, 8, 9, 600]
    gl.bufferData(gl.COPY_READ_BUFFER, data, gl.DYNAMIC_COPY, 8)  # length 0: to the end
    assert _read(gl, gl.COPY_READ_BUFFER, np.uint16, 2).tolist() == [800, 900]
    assert gl.getBufferParameter(gl.COPY_READ_BUFFER, gl.BUFFER_USAGE) == gl.DYNAMIC_COPY
    assert gl.getError() == gl.NO_ERROR


def test_copy_buffer_sub_data_and_get_buffer_sub_data_offsets(gl):
    src, dst = gl.createBuffer(), gl.createBuffer()
    gl.bindBuffer(gl.COPY_READ_BUFFER, src)
    gl.bufferData(gl.COPY_READ_BUFFER, np.arange(8, dtype=np.float32), gl.STATIC_DRAW)
    gl.bindBuffer(gl.COPY_WRITE_BUFFER, dst)
    gl.bufferData(gl.COPY_WRITE_BUFFER, 32, gl.STATIC_DRAW)
    gl.copyBufferSubData(gl.COPY_READ_BUFFER, gl.COPY_WRITE_BUFFER, 8, 16, 12)
    out = np.full(6, -1.0, np.float32)
    gl.getBufferSubData(gl.COPY_WRITE_BUFFER, 12, out, 1, 4)  # dst elements 1..4
    assert out.tolist() == [-1.0, 0.0, 2.0, 3.0, 4.0, -1.0]
    gl.copyBufferSubData(gl.COPY_WRITE_BUFFER, gl.COPY_WRITE_BUFFER, 16, 0, 12)  # no overlap
    assert _read(gl, gl.COPY_WRITE_BUFFER, np.float32, 3).tolist() == [2.0, 3.0, 4.0]
    assert gl.getError() == gl.NO_ERROR


def test_get_buffer_sub_data_needs_an_array_view(gl):
    gl.bindBuffer(gl.COPY_READ_BUFFER, gl.createBuffer())
    with pytest.raises(TypeError):
        gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, [0, 0])


def test_indexed_bindings_set_the_generic_binding_and_answer_their_range(gl):
    a, b = gl.createBuffer(), gl.createBuffer()
    gl.bindBufferRange(gl.UNIFORM_BUFFER, 3, a, 512, 64)
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 1, b)
    assert gl.getParameter(gl.UNIFORM_BUFFER_BINDING) is a
    assert gl.getParameter(gl.TRANSFORM_FEEDBACK_BUFFER_BINDING) is b
    assert gl.getIndexedParameter(gl.UNIFORM_BUFFER_BINDING, 3) is a
    assert gl.getIndexedParameter(gl.UNIFORM_BUFFER_START, 3) == 512
    assert gl.getIndexedParameter(gl.UNIFORM_BUFFER_SIZE, 3) == 64
    assert gl.getIndexedParameter(gl.UNIFORM_BUFFER_BINDING, 0) is None
    assert gl.getIndexedParameter(gl.TRANSFORM_FEEDBACK_BUFFER_BINDING, 1) is b
    gl.deleteBuffer(a)
    assert gl.getIndexedParameter(gl.UNIFORM_BUFFER_BINDING, 3) is None
    assert gl.getParameter(gl.UNIFORM_BUFFER_BINDING) is None
    assert gl.getError() == gl.NO_ERROR


def test_vertex_arrays_keep_their_element_buffer_and_divisors(gl):
    e1 = gl.createBuffer()
    va = gl.createVertexArray()
    assert not gl.isVertexArray(va)  # not until first bound
    gl.bindVertexArray(va)
    assert gl.isVertexArray(va)
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, e1)
    gl.vertexAttribDivisor(2, 5)
    gl.vertexAttribI4i(3, -1, 2, -3, 4)
    gl.bindVertexArray(None)
    assert gl.getParameter(gl.ELEMENT_ARRAY_BUFFER_BINDING) is None
    assert gl.getVertexAttrib(2, gl.VERTEX_ATTRIB_ARRAY_DIVISOR) == 0
    # the current values are context state, and integer ones read back as Int32Array
    current = gl.getVertexAttrib(3, gl.CURRENT_VERTEX_ATTRIB)
    assert current.dtype == np.int32 and current.tolist() == [-1, 2, -3, 4]
    gl.vertexAttribI4ui(3, 1, 2, 3, 0xFFFFFFFF)
    assert gl.getVertexAttrib(3, gl.CURRENT_VERTEX_ATTRIB).dtype == np.uint32
    gl.bindVertexArray(va)
    assert gl.getParameter(gl.ELEMENT_ARRAY_BUFFER_BINDING) is e1
    assert gl.getVertexAttrib(2, gl.VERTEX_ATTRIB_ARRAY_DIVISOR) == 5
    gl.deleteVertexArray(va)
    assert gl.getParameter(gl.VERTEX_ARRAY_BINDING) is None and not gl.isVertexArray(va)
    assert gl.getError() == gl.NO_ERROR


def test_integer_pointer_sets_the_integer_flag_and_a_float_pointer_clears_it(gl):
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer())
    gl.vertexAttribIPointer(1, 3, gl.UNSIGNED_SHORT, 6, 2)
    assert gl.getVertexAttrib(1, gl.VERTEX_ATTRIB_ARRAY_INTEGER) is True
    assert gl.getVertexAttrib(1, gl.VERTEX_ATTRIB_ARRAY_TYPE) == gl.UNSIGNED_SHORT
    assert gl.getVertexAttribOffset(1, gl.VERTEX_ATTRIB_ARRAY_POINTER) == 2
    gl.vertexAttribPointer(1, 3, gl.FLOAT, False, 12, 0)
    assert gl.getVertexAttrib(1, gl.VERTEX_ATTRIB_ARRAY_INTEGER) is False
    gl1 = Canvas().getContext("webgl")
    gl1.getVertexAttrib(0, 0x88FD)  # VERTEX_ATTRIB_ARRAY_INTEGER is no WebGL 1 pname
    assert gl1.getError() == gl1.INVALID_ENUM


def test_sampler_parameters_round_trip_and_delete_unbinds(gl):
    s = gl.createSampler()
    assert gl.isSampler(s)
    assert gl.getSamplerParameter(s, gl.TEXTURE_MIN_FILTER) == gl.NEAREST_MIPMAP_LINEAR
    assert gl.getSamplerParameter(s, gl.TEXTURE_MAX_LOD) == 1000.0
    gl.samplerParameterf(s, gl.TEXTURE_MIN_LOD, 2.5)
    gl.samplerParameteri(s, gl.TEXTURE_WRAP_R, gl.MIRRORED_REPEAT)
    gl.samplerParameterf(s, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    assert gl.getSamplerParameter(s, gl.TEXTURE_MIN_LOD) == 2.5
    assert gl.getSamplerParameter(s, gl.TEXTURE_WRAP_R) == gl.MIRRORED_REPEAT
    assert gl.getSamplerParameter(s, gl.TEXTURE_MAG_FILTER) == gl.NEAREST
    gl.activeTexture(gl.TEXTURE3)
    gl.bindSampler(3, s)
    assert gl.getParameter(gl.SAMPLER_BINDING) is s
    gl.deleteSampler(s)
    assert gl.getParameter(gl.SAMPLER_BINDING) is None and not gl.isSampler(s)
    assert gl.getError() == gl.NO_ERROR
