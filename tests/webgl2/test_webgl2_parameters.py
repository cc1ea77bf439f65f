"""getParameter on a WebGL 2 context against what headless Chromium (ANGLE on SwiftShader)
answers on a fresh canvas (``data/chromium_webgl2_parameters.json``, made by
``python3 -m tests.webgl2.chromium_parameters``): every pname Chromium answers, pywebgl
answers without an error, with Chromium's value except where this file says why not."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl import Canvas, limits

from .chromium_parameters import load

ORACLE = load()
CHROMIUM = ORACLE["parameters"]

# pnames whose value is pywebgl's own, and why
OWN = {
    # identification strings: our implementation, with the prefix WebGL 2.0 section 5.14
    # requires ("WebGL 2.0", "WebGL GLSL ES 3.00")
    "VENDOR", "RENDERER", "VERSION", "SHADING_LANGUAGE_VERSION",
    # limits the GLSL compiler and the pipeline enforce: pywebgl's WebGL 1 values (ES 3.0
    # minimums or above) and what ES 3.0 derives from them
    "MAX_VERTEX_UNIFORM_VECTORS", "MAX_FRAGMENT_UNIFORM_VECTORS", "MAX_VARYING_VECTORS",
    "MAX_VERTEX_UNIFORM_COMPONENTS", "MAX_FRAGMENT_UNIFORM_COMPONENTS",
    "MAX_VARYING_COMPONENTS", "MAX_VERTEX_OUTPUT_COMPONENTS", "MAX_FRAGMENT_INPUT_COMPONENTS",
    "MAX_COMBINED_VERTEX_UNIFORM_COMPONENTS", "MAX_COMBINED_FRAGMENT_UNIFORM_COMPONENTS",
    "MAX_COMBINED_UNIFORM_BLOCKS", "MAX_TEXTURE_IMAGE_UNITS", "MAX_VERTEX_TEXTURE_IMAGE_UNITS",
    "MAX_COMBINED_TEXTURE_IMAGE_UNITS", "MAX_CUBE_MAP_TEXTURE_SIZE",
    # ES 3.0.6 table 6.13: DRAW_BUFFERi of the default framebuffer is NONE for i > 0
    # (Chromium answers BACK for every i)
    *(f"DRAW_BUFFER{i}" for i in range(1, 8)),
}


def _plain(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if hasattr(value, "_kind"):
        return "object"
    return value


@pytest.fixture
def gl():
    return Canvas(16, 16).getContext("webgl2", {"antialias": False})


def test_every_pname_chromium_answers_is_answered(gl):
    assert len(CHROMIUM) >= 150
    for name in CHROMIUM:
        gl.getParameter(getattr(gl, name))
        assert gl.getError() == gl.NO_ERROR, name


@pytest.mark.parametrize("name", sorted(set(CHROMIUM) - OWN))
def test_value_matches_chromium(gl, name):
    ours = _plain(gl.getParameter(getattr(gl, name)))
    theirs = CHROMIUM[name]
    assert ours == theirs
    # JSON keeps JavaScript's one number type: compare kinds, with bool apart from numbers
    assert _kind(ours) == _kind(theirs)


def _kind(value):
    if isinstance(value, bool):
        return "bool"
    return "number" if isinstance(value, (int, float)) else type(value).__name__


def test_own_values_keep_the_es3_relations(gl):
    p = gl.getParameter
    assert p(gl.VERSION).startswith("WebGL 2.0")
    assert p(gl.SHADING_LANGUAGE_VERSION).startswith("WebGL GLSL ES 3.00")
    assert p(gl.MAX_VERTEX_UNIFORM_COMPONENTS) == 4 * p(gl.MAX_VERTEX_UNIFORM_VECTORS)
    assert p(gl.MAX_FRAGMENT_UNIFORM_COMPONENTS) == 4 * p(gl.MAX_FRAGMENT_UNIFORM_VECTORS)
    assert p(gl.MAX_VARYING_COMPONENTS) == 4 * p(gl.MAX_VARYING_VECTORS)
    # ES 3.0.6 table 6.32 minimums
    assert p(gl.MAX_VERTEX_OUTPUT_COMPONENTS) >= 64 and p(gl.MAX_FRAGMENT_INPUT_COMPONENTS) >= 60
    assert p(gl.MAX_COMBINED_VERTEX_UNIFORM_COMPONENTS) == (
        p(gl.MAX_VERTEX_UNIFORM_BLOCKS) * p(gl.MAX_UNIFORM_BLOCK_SIZE) // 4
        + p(gl.MAX_VERTEX_UNIFORM_COMPONENTS))
    assert p(gl.DRAW_BUFFER0) == gl.BACK and p(gl.DRAW_BUFFER1) == gl.NONE
    assert p(gl.MAX_3D_TEXTURE_SIZE) == limits.MAX_3D_TEXTURE_SIZE == 2048


def test_webgl1_pnames_keep_webgl1_answers_on_a_webgl1_context():
    gl1 = Canvas().getContext("webgl")
    assert gl1.getParameter(gl1.VERSION) == limits.VERSION
    gl1.getParameter(0x8073)  # MAX_3D_TEXTURE_SIZE is no WebGL 1 pname
    assert gl1.getError() == gl1.INVALID_ENUM


def test_state_pnames_follow_the_state(gl):
    vao, buf = gl.createVertexArray(), gl.createBuffer()
    gl.bindVertexArray(vao)
    gl.bindBuffer(gl.COPY_READ_BUFFER, buf)
    gl.pixelStorei(gl.PACK_ALIGNMENT, 2)
    gl.enable(gl.RASTERIZER_DISCARD)
    gl.hint(gl.FRAGMENT_SHADER_DERIVATIVE_HINT, gl.NICEST)
    assert gl.getParameter(gl.VERTEX_ARRAY_BINDING) is vao
    assert gl.getParameter(gl.COPY_READ_BUFFER_BINDING) is buf
    assert gl.getParameter(gl.RASTERIZER_DISCARD) is True and gl.isEnabled(gl.RASTERIZER_DISCARD)
    assert gl.getParameter(gl.FRAGMENT_SHADER_DERIVATIVE_HINT) == gl.NICEST
    assert gl.getError() == gl.NO_ERROR
