"""WEBGL_debug_shaders: getTranslatedShaderSource is the NumPy code the compiler generated for
the shader's last compile, "" before one, unchanged by a later shaderSource; the errors of
WebGL's object rules."""

from __future__ import annotations

import pytest

from pywebgl.webgl import Canvas
from pywebgl.webgl import enums as E

FS = "precision mediump float;\nvoid main() { gl_FragColor = vec4(gl_FragCoord.x, 0.0, 0.0, 1.0); }"
FS_RED = "void main() { gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); }"


def setup():
    gl = Canvas(1, 1).getContext("webgl")
    return gl, gl.getExtension("WEBGL_debug_shaders")


def test_empty_before_compile_then_the_generated_numpy_code():
    gl, ext = setup()
    sh = gl.createShader(gl.FRAGMENT_SHADER)
    assert ext.getTranslatedShaderSource(sh) == ""
    gl.shaderSource(sh, FS)
    assert ext.getTranslatedShaderSource(sh) == ""
    gl.compileShader(sh)
    text = ext.getTranslatedShaderSource(sh)
    assert "def kernel(" in text and "gl_FragCoord" in text and "fragment shader" in text
    compile(text, "<translated>", "exec")  # it is real Python
    gl.shaderSource(sh, FS_RED)
    assert ext.getTranslatedShaderSource(sh) == text  # not recompiled yet
    gl.compileShader(sh)
    assert ext.getTranslatedShaderSource(sh) != text
    assert gl.getError() == E.NO_ERROR


def test_a_failed_compile_has_no_translation():
    gl, ext = setup()
    sh = gl.createShader(gl.VERTEX_SHADER)
    gl.shaderSource(sh, "void main() { gl_Position = undefined_thing; }")
    gl.compileShader(sh)
    assert gl.getShaderParameter(sh, gl.COMPILE_STATUS) is False
    assert ext.getTranslatedShaderSource(sh) == ""


def test_object_errors():
    gl, ext = setup()
    with pytest.raises(TypeError):
        ext.getTranslatedShaderSource(None)
    other = Canvas(1, 1).getContext("webgl").createShader(gl.VERTEX_SHADER)
    assert ext.getTranslatedShaderSource(other) is None
    assert gl.getError() == E.INVALID_OPERATION
    sh = gl.createShader(gl.VERTEX_SHADER)
    gl.deleteShader(sh)
    assert ext.getTranslatedShaderSource(sh) is None
    assert gl.getError() == E.INVALID_VALUE
