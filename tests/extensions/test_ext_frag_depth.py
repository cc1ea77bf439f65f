"""EXT_frag_depth: gl_FragDepthEXT only behind ``#extension GL_EXT_frag_depth`` on a context
that enabled it; the written depth (clamped to [0, 1]) replaces the interpolated one in the
depth test and in the depth buffer."""

from __future__ import annotations

import numpy as np
import pytest

from .render_targets import compiles, context, program, quad

DEPTH_FS = """#extension GL_EXT_frag_depth : enable
precision mediump float;
uniform float d;
uniform vec4 c;
void main() { gl_FragColor = c; gl_FragDepthEXT = d; }"""
FLAT_FS = "precision mediump float; uniform vec4 c; void main() { gl_FragColor = c; }"


def test_glsl_side_needs_the_extension_and_the_directive():
    gl = context()
    ok, log = compiles(gl, DEPTH_FS)
    assert not ok and "GL_EXT_frag_depth" in log
    ok, _ = compiles(gl, "#ifdef GL_EXT_frag_depth\nbad code\n#endif\nvoid main() {}")
    assert ok
    assert gl.getExtension("EXT_frag_depth") is gl.getExtension("ext_FRAG_depth")
    ok, log = compiles(gl, DEPTH_FS)
    assert ok, log
    ok, log = compiles(gl, "void main() { gl_FragDepthEXT = 0.5; }")  # no directive
    assert not ok and "gl_FragDepthEXT" in log
    ok, log = compiles(gl, "#if GL_EXT_frag_depth == 1\nvoid main() {}\n#endif")
    assert ok, log


def _set(gl, pr, d: float, c: tuple) -> None:
    gl.uniform1f(gl.getUniformLocation(pr, "d"), d)
    gl.uniform4f(gl.getUniformLocation(pr, "c"), *c)


@pytest.mark.parametrize("early_depth", [True, False])
def test_written_depth_replaces_the_interpolated_one(early_depth):
    gl = context()
    gl.renderer.early_depth = early_depth
    gl.getExtension("EXT_frag_depth")
    gl.enable(gl.DEPTH_TEST)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
    pr = program(gl, DEPTH_FS)
    _set(gl, pr, 0.9, (1.0, 0.0, 0.0, 1.0))
    quad(gl, z=-1.0)  # interpolated window z 0.0, written 0.9
    flat = program(gl, FLAT_FS)
    gl.uniform4f(gl.getUniformLocation(flat, "c"), 0.0, 1.0, 0.0, 1.0)
    quad(gl, z=0.6, prog=flat)  # window z 0.8 < 0.9: passes LESS only thanks to the write
    assert gl.getError() == gl.NO_ERROR
    assert (gl.readPixels(0, 0, 8, 8, gl.RGBA, gl.UNSIGNED_BYTE) == [0, 255, 0, 255]).all()
    quad(gl, z=0.6, prog=flat)  # 0.8 was stored: LESS fails now
    gl.useProgram(pr)
    _set(gl, pr, 0.7, (0.0, 0.0, 1.0, 1.0))
    quad(gl, z=0.9)  # interpolated 0.95 would fail; written 0.7 < 0.8 passes
    assert (gl.readPixels(0, 0, 8, 8, gl.RGBA, gl.UNSIGNED_BYTE) == [0, 0, 255, 255]).all()


def test_written_depth_is_clamped_to_the_unit_range():
    gl = context()
    gl.getExtension("EXT_frag_depth")
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.ALWAYS)
    gl.clear(gl.DEPTH_BUFFER_BIT)
    pr = program(gl, DEPTH_FS)
    _set(gl, pr, -3.0, (1.0, 0.0, 0.0, 1.0))
    quad(gl)
    assert np.all(gl._depth == 0.0)
    _set(gl, pr, 7.5, (1.0, 0.0, 0.0, 1.0))
    quad(gl)
    assert np.all(gl._depth == 1.0)


def test_depth_from_frag_coord_gives_a_per_pixel_depth():
    gl = context()
    gl.getExtension("EXT_frag_depth")
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.ALWAYS)
    gl.clear(gl.DEPTH_BUFFER_BIT)
    program(gl, "#extension GL_EXT_frag_depth : enable\nprecision highp float;\n"
                "void main() { gl_FragColor = vec4(1.0); gl_FragDepthEXT = gl_FragCoord.x / 8.0; }")
    quad(gl)
    # 24-bit depth is stored as float32(z): column x holds (x + 0.5) / 8
    want = np.float32((np.arange(8) + 0.5) / 8.0)
    assert np.array_equal(gl._depth, np.broadcast_to(want, (8, 8)))
