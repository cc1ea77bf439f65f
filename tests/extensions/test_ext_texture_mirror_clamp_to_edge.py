"""EXT_texture_mirror_clamp_to_edge: the wrap mode's enum rules and its sampling (mirrored
once about 0, then clamped to the edge texels)."""

from __future__ import annotations

import numpy as np

from tests.extensions.texture_draw import context, draw_quad, program, texture

MIRROR_CLAMP = 0x8743

WIDE_VERTEX = """
attribute vec2 pos;
varying vec2 uv;
void main() { uv = pos * 2.0; gl_Position = vec4(pos, 0.0, 1.0); }
"""


def test_wrap_mode_needs_the_extension():
    gl = context(2, 2)
    tex = texture(gl)
    for pname in (gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T):
        gl.texParameteri(gl.TEXTURE_2D, pname, MIRROR_CLAMP)
        assert gl.getError() == gl.INVALID_ENUM
        gl.texParameterf(gl.TEXTURE_2D, pname, float(MIRROR_CLAMP))
        assert gl.getError() == gl.INVALID_ENUM
    ext = gl.getExtension("EXT_texture_mirror_clamp_to_edge")
    assert ext.MIRROR_CLAMP_TO_EDGE_EXT == MIRROR_CLAMP
    for pname in (gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T):
        gl.texParameterf(gl.TEXTURE_2D, pname, float(MIRROR_CLAMP))
        assert gl.getError() == gl.NO_ERROR
        assert gl.getTexParameter(gl.TEXTURE_2D, pname) == MIRROR_CLAMP
    assert tex._wrap_s == tex._wrap_t == MIRROR_CLAMP


def test_sampling_mirrors_once_then_clamps():
    """uv spans [-2, 2]: the quadrant [0, 1]^2 reads the 2x2 texture as usual, the other
    three mirror it, and beyond |uv| = 1 the edge texels repeat (the conformance page's
    pattern: black at the centre, red along s, green along t, blue beyond both)."""
    gl = context(16, 16)
    gl.getExtension("EXT_texture_mirror_clamp_to_edge")
    prog = program(gl, vertex=WIDE_VERTEX)
    texture(gl, wrap=MIRROR_CLAMP)
    data = np.array([0, 0, 0, 255, 255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255], np.uint8)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE, data)
    px = draw_quad(gl, prog)
    # pixel x -> uv: (x + 0.5) / 16 * 4 - 2; |uv| < 0.5 -> texel 0, else texel 1
    u = np.abs((np.arange(16) + 0.5) / 16 * 4 - 2)
    col = (u >= 0.5).astype(int)
    colours = np.array([[0, 0, 0, 255], [255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255]])
    expect = colours[col[None, :] + 2 * col[:, None]]
    np.testing.assert_array_equal(px, expect)


def test_npot_textures_with_it_are_incomplete():
    gl = context(2, 2)
    gl.getExtension("EXT_texture_mirror_clamp_to_edge")
    prog = program(gl)
    texture(gl, wrap=MIRROR_CLAMP)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGB, 3, 1, 0, gl.RGB, gl.UNSIGNED_BYTE,
                  np.full(12, 255, np.uint8))  # fmt: skip
    np.testing.assert_array_equal(draw_quad(gl, prog)[0, 0], [0, 0, 0, 255])
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)
    np.testing.assert_array_equal(draw_quad(gl, prog)[0, 0], [255, 255, 255, 255])
