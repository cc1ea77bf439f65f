"""EXT_shader_texture_lod: the GLSL side (#extension, the GL_ macro, fragment-only built-ins)
and lookups whose level of detail comes from an explicit LOD or explicit gradients."""

from __future__ import annotations

import numpy as np
import pytest

from tests.extensions.texture_draw import context, draw_quad, program, texture

HEADER = """#extension GL_EXT_shader_texture_lod : enable
precision highp float;
uniform sampler2D tex;
uniform samplerCube cube;
varying vec2 uv;
"""

LEVEL_COLOURS = ([255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255])  # levels 0, 1, 2


def compiles(gl, source, kind=None):
    sh = gl.createShader(kind or gl.FRAGMENT_SHADER)
    gl.shaderSource(sh, source)
    gl.compileShader(sh)
    return gl.getShaderParameter(sh, gl.COMPILE_STATUS), gl.getShaderInfoLog(sh)


def mip_texture(gl, target=None):
    """4x4 texture whose levels 0, 1, 2 are red, green, blue (every face for a cube)."""
    tex = texture(gl, gl.NEAREST_MIPMAP_NEAREST, gl.NEAREST) if target is None else None
    images = [gl.TEXTURE_2D]
    if target is not None:
        tex = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_CUBE_MAP, tex)
        gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.NEAREST_MIPMAP_NEAREST)
        gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
        images = [gl.TEXTURE_CUBE_MAP_POSITIVE_X + i for i in range(6)]
    for image in images:
        for lv, colour in enumerate(LEVEL_COLOURS):
            n = 4 >> lv
            data = np.tile(np.array(colour, np.uint8), n * n)
            gl.texImage2D(image, lv, gl.RGBA, n, n, 0, gl.RGBA, gl.UNSIGNED_BYTE, data)
    assert gl.getError() == gl.NO_ERROR
    return tex


def test_builtins_need_the_pragma_and_the_extension():
    gl = context()
    body = "void main() { gl_FragColor = texture2DLodEXT(tex, uv, 1.0); }"
    ok, log = compiles(gl, HEADER + body)
    assert not ok and "GL_EXT_shader_texture_lod" in log  # not enabled on the context
    gl.getExtension("EXT_shader_texture_lod")
    ok, log = compiles(gl, HEADER + body)
    assert ok, log
    no_pragma = HEADER.split("\n", 1)[1] + body
    ok, log = compiles(gl, no_pragma)
    assert not ok and "ERROR: 0:" in log  # line-numbered diagnostic


def test_macro_defined_only_once_enabled():
    src = """precision mediump float;
#ifndef GL_EXT_shader_texture_lod
#error no GL_EXT_shader_texture_lod
#endif
void main() { gl_FragColor = vec4(1.0); }
"""
    gl = context()
    assert not compiles(gl, src)[0]
    gl.getExtension("EXT_shader_texture_lod")
    assert compiles(gl, src)[0]


def test_builtins_are_fragment_only():
    gl = context()
    gl.getExtension("EXT_shader_texture_lod")
    vs = """#extension GL_EXT_shader_texture_lod : enable
uniform sampler2D tex;
void main() { gl_Position = texture2DLodEXT(tex, vec2(0.5), 0.0); }
"""
    ok, log = compiles(gl, vs, gl.VERTEX_SHADER)
    assert not ok and "texture2DLodEXT" in log


@pytest.mark.parametrize(
    ("call", "level"),
    [
        ("texture2DLodEXT(tex, uv, 0.0)", 0),
        ("texture2DLodEXT(tex, uv, 1.0)", 1),
        ("texture2DLodEXT(tex, uv, 7.0)", 2),  # clamped to the last level
        ("texture2DProjLodEXT(tex, vec3(uv * 2.0, 2.0), 1.0)", 1),
        ("texture2DProjLodEXT(tex, vec4(uv, 5.0, 1.0), 2.0)", 2),
        # gradients of 4 texels per pixel -> rho = 4 at level 0 -> lambda 2
        ("texture2DGradEXT(tex, uv, vec2(1.0, 0.0), vec2(0.0, 1.0))", 2),
        ("texture2DGradEXT(tex, uv, vec2(0.5, 0.0), vec2(0.0, 0.0))", 1),  # rho = 2
        ("texture2DGradEXT(tex, uv, vec2(0.0), vec2(0.0))", 0),
        ("texture2DProjGradEXT(tex, vec3(uv, 1.0), vec2(0.5, 0.0), vec2(0.0))", 1),
        ("texture2DProjGradEXT(tex, vec4(uv, 0.0, 1.0), vec2(1.0, 0.0), vec2(0.0))", 2),
    ],
)
def test_explicit_lod_and_gradients_select_the_level(call, level):
    gl = context(4, 4)
    gl.getExtension("EXT_shader_texture_lod")
    prog = program(gl, HEADER + f"void main() {{ gl_FragColor = {call}; }}")
    mip_texture(gl)
    px = draw_quad(gl, prog)
    np.testing.assert_array_equal(px.reshape(-1, 4), np.tile(LEVEL_COLOURS[level], (16, 1)))


@pytest.mark.parametrize(
    ("call", "level"),
    [
        ("textureCubeLodEXT(cube, vec3(1.0, uv - 0.5), 1.0)", 1),
        ("textureCubeLodEXT(cube, vec3(1.0, uv - 0.5), 2.0)", 2),
        # face +X: s = -z / 2 + 1/2, so dz = 2 is one face width (4 texels) per pixel
        ("textureCubeGradEXT(cube, vec3(1.0, 0.0, 0.0), vec3(0.0, 0.0, 2.0), vec3(0.0))", 2),
        ("textureCubeGradEXT(cube, vec3(1.0, 0.0, 0.0), vec3(0.0), vec3(0.0))", 0),
    ],
)
def test_cube_lod_and_gradients(call, level):
    gl = context(4, 4)
    gl.getExtension("EXT_shader_texture_lod")
    prog = program(gl, HEADER + f"void main() {{ gl_FragColor = {call}; }}")
    gl.uniform1i(gl.getUniformLocation(prog, "cube"), 1)
    gl.activeTexture(gl.TEXTURE1)
    mip_texture(gl, target="cube")
    px = draw_quad(gl, prog)
    np.testing.assert_array_equal(px.reshape(-1, 4), np.tile(LEVEL_COLOURS[level], (16, 1)))
