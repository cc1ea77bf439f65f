"""GLSL ES 3.00 ``flat`` varyings through the pipeline: every fragment of a primitive gets
the provoking vertex's value -- the last vertex of each primitive (ES 3.0.6 section 2.18,
table 2.12) -- for triangles, strips, fans, lines, loops and points, also for the pieces of
a clipped triangle, and integer varyings arrive bit for bit (they travel as float32 bit
patterns, several of them NaNs or denormals, that interpolation would change)."""

from __future__ import annotations

import pytest

from tests.extensions.instanced_drawing import PATHS

from .es3_programs import attribute, context, frame, program

# k written per vertex; the fragment shader writes its four bytes as the colour, exactly
VS = """#version 300 es
in vec4 p;
uniform uint salt;
flat out uint k;
out float s;
void main() {
  k = uint(gl_VertexID) * 3u + salt;
  s = float(gl_VertexID);
  gl_Position = p;
  gl_PointSize = 2.0;
}"""
FS = """#version 300 es
precision highp float;
flat in uint k;
in float s;
out vec4 o;
void main() {
  uvec4 b = (uvec4(k) >> uvec4(0u, 8u, 16u, 24u)) & 255u;
  o = vec4(b) / 255.0 + 0.0 * s;
}"""


def _bytes(k: int) -> list[int]:
    return [(k >> sh) & 255 for sh in (0, 8, 16, 24)]


def _draw(compiled, mode, verts, salt=0, size=8):
    gl = context(size, size, compiled)
    program(gl, VS, FS, {"p": 0})
    gl.uniform1ui(gl.getUniformLocation(gl.getParameter(gl.CURRENT_PROGRAM), "salt"), salt)
    attribute(gl, 0, verts, 4)
    gl.clearColor(0, 0, 0, 0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawArrays(mode, 0, len(verts))
    assert gl.getError() == gl.NO_ERROR
    return gl, frame(gl)


def _v(*xy, z=0.0, w=1.0):
    return [[x * w, y * w, z, w] for x, y in zip(xy[::2], xy[1::2], strict=True)]


@pytest.mark.parametrize("compiled", PATHS)
def test_a_triangle_takes_its_last_vertex(compiled):
    gl, px = _draw(compiled, 0x0004, _v(-1, -1, 3, -1, -1, 3) + _v(-1, -1, 3, -1, -1, 3))
    # two triangles over the whole canvas: the second (vertices 3, 4, 5) wins, k = 15
    assert (px.reshape(-1, 4) == _bytes(15)).all()


@pytest.mark.parametrize("compiled", PATHS)
def test_strips_and_fans_take_vertex_i_plus_2(compiled):
    # a strip of two triangles splitting the canvas on a diagonal: triangle 0 (vertices
    # 0 1 2, the lower left half) gets k(2) = 6, triangle 1 (1 3 2, upper right) k(3) = 9
    gl, px = _draw(compiled, 0x0005, _v(-1, -1, 1, -1, -1, 1, 1, 1))
    assert (px[0, 0] == _bytes(6)).all() and (px[7, 7] == _bytes(9)).all()
    assert {tuple(c) for c in px.reshape(-1, 4)} == {tuple(_bytes(6)), tuple(_bytes(9))}
    gl, px = _draw(compiled, 0x0006, _v(-1, -1, 1, -1, 1, 1, -1, 1))
    # fan (0 1 2) lower right gets k(2) = 6, (0 2 3) upper left k(3) = 9
    assert (px[0, 7] == _bytes(6)).all() and (px[7, 0] == _bytes(9)).all()


@pytest.mark.parametrize("compiled", PATHS)
def test_lines_strips_and_loops_take_their_second_vertex(compiled):
    y = [-0.625, -0.125]  # the centres of rows 1 and 3 of the 8-pixel canvas
    lines = _v(-1, y[0], 1, y[0], -1, y[1], 1, y[1])
    gl, px = _draw(compiled, 0x0001, lines)
    assert (px[1] == _bytes(3)).all() and (px[3] == _bytes(9)).all()
    # a loop around the canvas inside its border: segment i ends on vertex i+1, the closing
    # segment (3 -> 0) on vertex 0
    loop = _v(-0.875, -0.875, 0.875, -0.875, 0.875, 0.875, -0.875, 0.875)
    gl, px = _draw(compiled, 0x0002, loop)
    assert (px[0, 3] == _bytes(3)).all()  # bottom edge, 0 -> 1
    assert (px[3, 7] == _bytes(6)).all()  # right edge, 1 -> 2
    assert (px[7, 3] == _bytes(9)).all()  # top edge, 2 -> 3
    assert (px[3, 0] == _bytes(0)).all()  # left edge, 3 -> 0


@pytest.mark.parametrize("compiled", PATHS)
def test_points_take_their_own_vertex(compiled):
    gl, px = _draw(compiled, 0x0000, _v(-0.5, -0.5, 0.5, 0.5), salt=0x01020304)
    assert (px[1:3, 1:3] == _bytes(0x01020304)).all()
    assert (px[5:7, 5:7] == _bytes(0x01020307)).all()


@pytest.mark.parametrize("compiled", PATHS)
def test_clipped_pieces_keep_the_original_provoking_vertex(compiled):
    # vertex 2 lies behind the eye (w < 0) and vertex 1 beyond the far plane: the clipper
    # cuts the triangle into a polygon of new vertices; every piece still takes k(2)
    verts = [[-1, -1, 0, 1], [3, -1, 2.5, 1], [-1, 3, 0, -0.5]]
    gl, px = _draw(compiled, 0x0004, verts, salt=0xFFFFFFF0)
    drawn = px.reshape(-1, 4)[px.reshape(-1, 4).any(axis=1)]
    assert len(drawn) > 4
    assert (drawn == _bytes(0xFFFFFFF6)).all()


@pytest.mark.parametrize("compiled", PATHS)
@pytest.mark.parametrize("salt", [0x7F800001, 0xFFC00001, 0x80000000, 0x00000001])
def test_integer_bits_arrive_exactly(compiled, salt):
    # as float32 these are a signalling NaN, a negative quiet NaN with payload, -0.0 and a
    # denormal: any arithmetic on the column would change the bits
    gl, px = _draw(compiled, 0x0004, _v(-1, -1, 3, -1, -1, 3), salt=salt)
    assert (px.reshape(-1, 4) == _bytes((salt + 6) & 0xFFFFFFFF)).all()


@pytest.mark.parametrize("compiled", PATHS)
def test_smooth_columns_next_to_flat_ones_still_interpolate(compiled):
    vs = VS.replace("out float s;", "out vec4 s;").replace(
        "s = float(gl_VertexID);", "s = vec4(gl_VertexID == 0, gl_VertexID == 1, gl_VertexID == 2, 1);")
    fs = FS.replace("in float s;", "in vec4 s;").replace(
        "o = vec4(b) / 255.0 + 0.0 * s;", "o = k == 6u ? s : vec4(1, 0, 1, 1);")
    gl = context(16, 16, compiled)
    program(gl, vs, fs, {"p": 0})
    attribute(gl, 0, _v(-1, -1, 3, -1, -1, 3), 4)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    px = frame(gl).astype(int)
    # barycentric colours: red fades away from vertex 0 (bottom left), green grows towards
    # vertex 1 (right), blue towards vertex 2 (top); never the magenta of a wrong k
    assert px[0, 0, 0] > 200 and px[0, 15, 0] < px[0, 0, 0] - 50
    assert px[0, 15, 1] > px[0, 0, 1] + 50 and px[15, 0, 2] > px[0, 0, 2] + 50
    assert not ((px[..., 0] == 255) & (px[..., 1] == 0) & (px[..., 2] == 255)).any()
