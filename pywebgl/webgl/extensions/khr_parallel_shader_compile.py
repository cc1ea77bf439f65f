"""KHR_parallel_shader_compile: ``getShaderParameter(shader, COMPLETION_STATUS_KHR)`` and
``getProgramParameter(program, COMPLETION_STATUS_KHR)`` once enabled (``api_programs``).

pywebgl compiles and links synchronously, inside ``compileShader``/``linkProgram``, so no
compile or link is ever in flight: the status is always true (the extension: "true if the
compile/link has completed"), and a page polling it never waits.  The GLES extension's
``maxShaderCompilerThreadsKHR(count)`` and ``MAX_SHADER_COMPILER_THREADS_KHR`` (which the
WebGL registry's version dropped) are kept as the GLES one defines them: the count is stored
and reported by getParameter (default 0xFFFFFFFF, "implementation maximum"), and it changes
nothing here since compiles never run on threads.
"""

from __future__ import annotations

from typing import Any

from pywebgl.webgl.extensions import Extension, ExtensionObject

COMPLETION_STATUS_KHR = 0x91B1
MAX_SHADER_COMPILER_THREADS_KHR = 0x91B0


class KHR_parallel_shader_compile(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    COMPLETION_STATUS_KHR = COMPLETION_STATUS_KHR
    MAX_SHADER_COMPILER_THREADS_KHR = MAX_SHADER_COMPILER_THREADS_KHR

    def __init__(self, gl: Any) -> None:
        super().__init__(gl)
        self._threads = 0xFFFFFFFF
        self._parameters = {MAX_SHADER_COMPILER_THREADS_KHR: lambda ctx: self._threads}

    def maxShaderCompilerThreadsKHR(self, count: int) -> None:
        if self._live() is None:
            return
        self._threads = int(count) & 0xFFFFFFFF


EXTENSION = Extension("KHR_parallel_shader_compile", KHR_parallel_shader_compile)
