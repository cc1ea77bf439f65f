"""The WebGL 1.0 API layer: ``Canvas``, ``WebGLRenderingContext``, the object types, state,
validation and GL errors.  It executes nothing itself: validated work goes to a
``pywebgl.renderer.Renderer`` (see ``context.py``)."""

from __future__ import annotations

from pywebgl.webgl.canvas import Canvas
from pywebgl.webgl.context import WebGLRenderingContext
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
    "WebGLShader",
    "WebGLShaderPrecisionFormat",
    "WebGLTexture",
    "WebGLUniformLocation",
]
