"""Extensions on a WebGL 2 context (WebGL 2.0 section 5.43 "Differences"): the WebGL 1
extensions whose functionality ES 3.0 made core are not offered and ESSL 1.00 shaders may not
enable them (as in Chromium); the WebGL 2 list is Chromium's, as far as pywebgl implements it;
context loss and restore keep the core behaviour."""

from __future__ import annotations

import pytest

from pywebgl import Canvas
from pywebgl.webgl.context_loss import lose_context

from .chromium_parameters import load

CORE_IN_WEBGL2 = [
    "ANGLE_instanced_arrays", "EXT_blend_minmax", "EXT_frag_depth", "EXT_shader_texture_lod",
    "EXT_sRGB", "OES_element_index_uint", "OES_fbo_render_mipmap", "OES_standard_derivatives",
    "OES_texture_float", "OES_texture_half_float", "OES_texture_half_float_linear",
    "OES_vertex_array_object", "WEBGL_color_buffer_float", "WEBGL_depth_texture",
    "WEBGL_draw_buffers", "EXT_disjoint_timer_query",
]
# offered by pywebgl on both kinds of context although headless Chromium does not list them
PYWEBGL_ONLY = {"STACKGL_destroy_context", "STACKGL_resize_drawingbuffer",
                "KHR_parallel_shader_compile"}


@pytest.fixture
def gl():
    return Canvas(8, 8).getContext("webgl2")


def test_offered_extensions_are_chromiums_webgl2_ones(gl):
    offered = gl.getSupportedExtensions()
    assert offered == sorted(offered)
    assert set(offered) - PYWEBGL_ONLY <= set(load()["extensions"])
    assert "EXT_color_buffer_float" in offered and "OES_texture_float_linear" in offered
    assert "EXT_disjoint_timer_query_webgl2" in offered


@pytest.mark.parametrize("name", CORE_IN_WEBGL2)
def test_extensions_made_core_are_not_offered(gl, name):
    assert name not in gl.getSupportedExtensions()
    assert gl.getExtension(name) is None
    assert gl.getExtension(name.lower()) is None


def test_ext_color_buffer_float_is_webgl2_only():
    gl1 = Canvas().getContext("webgl")
    assert "EXT_color_buffer_float" not in gl1.getSupportedExtensions()
    assert gl1.getExtension("EXT_color_buffer_float") is None
    gl2 = Canvas().getContext("webgl2")
    ext = gl2.getExtension("ext_color_buffer_float")
    assert ext is not None and gl2.getExtension("EXT_color_buffer_float") is ext


DERIVATIVES_FS = """#extension GL_OES_standard_derivatives : require
precision mediump float;
void main() { gl_FragColor = vec4(dFdx(gl_FragCoord.x)); }
"""


def _compiles(gl, source):
    shader = gl.createShader(gl.FRAGMENT_SHADER)
    gl.shaderSource(shader, source)
    gl.compileShader(shader)
    return gl.getShaderParameter(shader, gl.COMPILE_STATUS), gl.getShaderInfoLog(shader)


def test_essl1_shaders_cannot_enable_core_extensions_on_webgl2(gl):
    ok, log = _compiles(gl, DERIVATIVES_FS)
    assert not ok and "GL_OES_standard_derivatives" in log
    gl1 = Canvas().getContext("webgl")
    gl1.getExtension("OES_standard_derivatives")
    assert _compiles(gl1, DERIVATIVES_FS)[0]


def test_core_behaviour_survives_loss_and_restore(gl):
    canvas = gl.canvas
    canvas.addEventListener("webglcontextlost", lambda e: e.preventDefault())
    vao = gl.createVertexArray()
    offered = gl.getSupportedExtensions()
    lose = gl.getExtension("WEBGL_lose_context")
    assert lose_context(gl)
    assert gl.isContextLost() and gl.isVertexArray(vao) is False
    lost_vao = gl.createVertexArray()
    assert lost_vao._context is None
    gl.bindVertexArray(lost_vao)
    assert gl.getError() == gl.CONTEXT_LOST_WEBGL
    lose.restoreContext()
    assert canvas.process_pending_restore()
    assert gl.getSupportedExtensions() == offered
    fresh = gl.createVertexArray()
    gl.bindVertexArray(fresh)
    gl.vertexAttribDivisor(0, 3)  # ANGLE_instanced_arrays' state, core again
    assert gl.getVertexAttrib(0, gl.VERTEX_ATTRIB_ARRAY_DIVISOR) == 3
    assert gl.getParameter(gl.VERTEX_ARRAY_BINDING) is fresh and gl.getError() == gl.NO_ERROR
