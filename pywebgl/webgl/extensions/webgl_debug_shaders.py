"""WEBGL_debug_shaders: ``getTranslatedShaderSource(shader)`` is the Python-over-NumPy source
the GLSL compiler generated for the shader's last compile (``pywebgl.glsl.translated_source``),
"" before a successful compile; a later ``shaderSource`` without a compile does not change it.
The shader is validated as the context's own shader calls do (WebGL 1.0 section 5.14: another
context's -> INVALID_OPERATION, deleted -> INVALID_VALUE, then null); null is a TypeError (the
argument is not nullable)."""

from __future__ import annotations

from pywebgl.glsl import translated_source
from pywebgl.webgl.extensions import Extension, ExtensionObject
from pywebgl.webgl.objects import WebGLShader


class WEBGL_debug_shaders(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    def getTranslatedShaderSource(self, shader: WebGLShader) -> str | None:
        gl = self._live()
        if gl is None:
            return None
        if not gl._check_object(shader, WebGLShader, "getTranslatedShaderSource: shader",
                                alive_ok=True):  # fmt: skip
            return None
        return translated_source(shader._compiled)


EXTENSION = Extension("WEBGL_debug_shaders", WEBGL_debug_shaders)
