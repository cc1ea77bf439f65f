"""KHR_parallel_shader_compile: COMPLETION_STATUS_KHR once enabled (compiles are synchronous,
so always true), true on a lost context; the GLES thread-count hint."""

from __future__ import annotations

from pywebgl.webgl import Canvas
from pywebgl.webgl import enums as E
from tests.gl_programs import build_program

COMPLETION_STATUS_KHR = 0x91B1
VS = "attribute vec4 p; void main() { gl_Position = p; }"
FS = "void main() { gl_FragColor = vec4(1.0); }"


def program(gl):
    """A linked program (not in use) and its vertex and fragment shader."""
    p = build_program(gl, VS, FS, use=False)
    return p, gl.getAttachedShaders(p)


def test_status_is_an_unknown_pname_until_enabled():
    gl = Canvas(1, 1).getContext("webgl")
    p, (vs, _) = program(gl)
    assert gl.getShaderParameter(vs, COMPLETION_STATUS_KHR) is None
    assert gl.getError() == E.INVALID_ENUM
    assert gl.getProgramParameter(p, COMPLETION_STATUS_KHR) is None
    assert gl.getError() == E.INVALID_ENUM


def test_status_true_once_compiled_and_linked_and_on_a_lost_context():
    canvas = Canvas(1, 1)
    gl = canvas.getContext("webgl")
    ext = gl.getExtension("KHR_parallel_shader_compile")
    assert ext.COMPLETION_STATUS_KHR == COMPLETION_STATUS_KHR
    p, (vs, fs) = program(gl)
    assert gl.getShaderParameter(vs, ext.COMPLETION_STATUS_KHR) is True
    assert gl.getShaderParameter(fs, ext.COMPLETION_STATUS_KHR) is True
    assert gl.getProgramParameter(p, ext.COMPLETION_STATUS_KHR) is True
    assert gl.getError() == E.NO_ERROR
    gl.getExtension("WEBGL_lose_context").loseContext()
    assert gl.getShaderParameter(vs, COMPLETION_STATUS_KHR) is True
    assert gl.getProgramParameter(p, COMPLETION_STATUS_KHR) is True
    assert gl.getShaderParameter(vs, gl.COMPILE_STATUS) is None


def test_max_compiler_threads_hint_is_stored():
    gl = Canvas(1, 1).getContext("webgl")
    ext = gl.getExtension("KHR_parallel_shader_compile")
    assert gl.getParameter(ext.MAX_SHADER_COMPILER_THREADS_KHR) == 0xFFFFFFFF
    ext.maxShaderCompilerThreadsKHR(2)
    assert gl.getParameter(ext.MAX_SHADER_COMPILER_THREADS_KHR) == 2
    assert gl.getError() == E.NO_ERROR
