"""The WebGL API layer: ``Canvas``, ``WebGLRenderingContext``, ``WebGL2RenderingContext``,
the object types, state,
validation and GL errors.  It executes nothing itself: validated work goes to a
``pywebgl.renderer.Renderer`` (see ``context.py``)."""

from __future__ import annotations

from pywebgl.webgl.canvas import Canvas
from pywebgl.webgl.context import WebGLRenderingContext
from pywebgl.webgl.context_webgl2 import WebGL2RenderingContext
from pywebgl.webgl.errors import WebGLDebugError
from pywebgl.webgl.image_bitmap import ImageBitmap
from pywebgl.webgl.objects import (
    WebGLActiveInfo,
    WebGLBuffer,
    WebGLFramebuffer,
    WebGLObject,
    WebGLProgram,
    WebGLRenderbuffer,
    WebGLShader,
    WebGLShaderPrecisionFormat,
    WebGLTexture,
    WebGLUniformLocation,
)

__all__ = [
    "Canvas",
    "ImageBitmap",
    "WebGLActiveInfo",
    "WebGLBuffer",
    "WebGLDebugError",
    "WebGLFramebuffer",
    "WebGLObject",
    "WebGLProgram",
    "WebGLRenderbuffer",
    "WebGLRenderingContext",
    "WebGL2RenderingContext",
    "WebGLShader",
    "WebGLShaderPrecisionFormat",
    "WebGLTexture",
    "WebGLUniformLocation",
]
