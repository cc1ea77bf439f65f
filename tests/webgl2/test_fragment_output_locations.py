"""getFragDataLocation reports the locations of a GLSL ES 3.00 program's fragment outputs
(ES 3.0.6 section 3.9.2.3, WebGL 2.0 section 3.7.7): -1 for unknown names and for GLSL ES
1.00 programs (gl_FragColor / gl_FragData are built-ins), INVALID_OPERATION before a
successful link; the outputs land in the draw buffers of those locations, and integer
outputs into a non-integer draw buffer fail the draw (WebGL 2.0)."""

from __future__ import annotations

import numpy as np

from .es3_programs import attribute, context, program

VS = """#version 300 es
in vec4 p;
void main() { gl_Position = p; }"""
FS = """#version 300 es
precision mediump float;
layout(location = 2) out vec4 third;
layout(location = 0) out vec4 first;
void main() { first = vec4(1, 0, 0, 1); third = vec4(0, 0, 1, 1); }"""
FS_ARRAY = """#version 300 es
precision mediump float;
layout(location = 1) out vec4 colours[2];
layout(location = 0) out vec4 base;
void main() { base = vec4(1); colours[0] = vec4(0.5); colours[1] = vec4(0.25); }"""


def test_locations_of_declared_outputs_and_array_elements():
    gl = context(2, 2)
    prog = program(gl, VS, FS)
    assert gl.getFragDataLocation(prog, "first") == 0
    assert gl.getFragDataLocation(prog, "third") == 2
    assert gl.getFragDataLocation(prog, "second") == -1
    arr = program(gl, VS, FS_ARRAY)
    assert gl.getFragDataLocation(arr, "base") == 0
    assert gl.getFragDataLocation(arr, "colours") == 1
    assert gl.getFragDataLocation(arr, "colours[0]") == 1
    assert gl.getFragDataLocation(arr, "colours[1]") == 2
    assert gl.getFragDataLocation(arr, "colours[2]") == -1
    assert gl.getError() == gl.NO_ERROR


def test_a_single_output_without_layout_is_location_0():
    gl = context(2, 2)
    prog = program(gl, VS, """#version 300 es
precision mediump float; out vec4 colour; void main() { colour = vec4(1); }""")
    assert gl.getFragDataLocation(prog, "colour") == 0


def test_glsl_es_100_programs_and_unlinked_programs():
    gl = context(2, 2)
    old = program(gl, "attribute vec4 p; void main() { gl_Position = p; }",
                  "void main() { gl_FragColor = vec4(1); }")
    assert gl.getFragDataLocation(old, "gl_FragColor") == -1
    assert gl.getError() == gl.NO_ERROR
    fresh = gl.createProgram()
    assert gl.getFragDataLocation(fresh, "first") == -1
    assert gl.getError() == gl.INVALID_OPERATION


def test_outputs_reach_the_draw_buffers_of_their_locations():
    gl = context(4, 4)
    program(gl, VS, FS, {"p": 0})
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    texs = []
    for i in range(3):
        t = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_2D, t)
        gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, 4, 4)
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, t, 0)
        texs.append(t)
    gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT1, gl.COLOR_ATTACHMENT2])
    gl.clearColor(0, 1, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    attribute(gl, 0, [[-1, -1, 0, 1], [3, -1, 0, 1], [-1, 3, 0, 1]], 4)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    got = []
    for i in range(3):
        gl.readBuffer(gl.COLOR_ATTACHMENT0 + i)
        px = np.zeros((4, 4, 4), np.uint8)
        gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, px)
        got.append(px[0, 0].tolist())
    assert gl.getError() == gl.NO_ERROR
    # location 1 has no output: its buffer's contents are undefined (ES 3.0 section 3.9.2.3);
    # locations 0 and 2 get exactly their outputs
    assert got[0] == [255, 0, 0, 255] and got[2] == [0, 0, 255, 255]


def test_integer_outputs_into_a_non_integer_draw_buffer_fail_the_draw():
    gl = context(4, 4)
    program(gl, VS, """#version 300 es
precision mediump float;
layout(location = 0) out uvec4 o;
void main() { o = uvec4(1u, 2u, 300u, 4u); }""", {"p": 0})
    attribute(gl, 0, [[-1, -1, 0, 1], [3, -1, 0, 1], [-1, 3, 0, 1]], 4)
    gl.clearColor(0, 0, 1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert gl.getError() == gl.INVALID_OPERATION  # the RGBA8 drawing buffer
    px = np.zeros((4, 4, 4), np.uint8)
    gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, px)
    assert (px.reshape(-1, 4) == [0, 0, 255, 255]).all()  # nothing drawn
    # an integer output whose location has no draw buffer writes nothing and is no error
    program(gl, VS, """#version 300 es
precision mediump float;
layout(location = 0) out vec4 c;
layout(location = 1) out ivec4 i;
void main() { c = vec4(1, 0, 0, 1); i = ivec4(-1); }""", {"p": 0})
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert gl.getError() == gl.NO_ERROR
    gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, px)
    assert (px.reshape(-1, 4) == [255, 0, 0, 255]).all()

