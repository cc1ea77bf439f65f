"""Shared set-up for the render-target extension tests: a context on the real compiler and
software renderer, programs from source, a full-viewport quad, and texture/renderbuffer
attachments read back through a second framebuffer."""

from __future__ import annotations

import numpy as np

from pywebgl import Canvas
from pywebgl.pipeline.software_renderer import SoftwareRenderer
from tests.gl_programs import bind_quad, build_program

QUAD_VS = """attribute vec4 p;
uniform float z;
void main() { gl_Position = vec4(p.xy, z, 1.0); }"""


def context(size: int = 8, compiled: bool | None = None, **attrs):
    """A WebGL context of a size x size canvas; ``compiled`` picks the renderer's path."""
    kwargs = {}
    if compiled is not None:
        kwargs["renderer"] = SoftwareRenderer(defer=True, compiled=compiled)
    return Canvas(size, size).getContext("webgl", {"antialias": False, **attrs}, **kwargs)


def program(gl, fs: str, vs: str = QUAD_VS):
    """A linked program in use (attribute 0 is ``p``); asserts compile and link status."""
    return build_program(gl, vs, fs, attributes=["p"])


def compiles(gl, fs: str) -> tuple[bool, str]:
    sh = gl.createShader(gl.FRAGMENT_SHADER)
    gl.shaderSource(sh, fs)
    gl.compileShader(sh)
    return bool(gl.getShaderParameter(sh, gl.COMPILE_STATUS)), gl.getShaderInfoLog(sh)


def quad(gl, z: float = 0.0, prog=None) -> None:
    """Draw a quad covering the viewport at clip-space depth ``z``."""
    bind_quad(gl)
    pr = prog or gl.getParameter(gl.CURRENT_PROGRAM)
    gl.uniform1f(gl.getUniformLocation(pr, "z"), z)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)


def color_texture(gl, size: int = 8, fmt=None, ty=None):
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, fmt or gl.RGBA, size, size, 0, fmt or gl.RGBA,
                  ty or gl.UNSIGNED_BYTE, None)
    for pname, value in ((gl.TEXTURE_MIN_FILTER, gl.NEAREST), (gl.TEXTURE_MAG_FILTER, gl.NEAREST)):
        gl.texParameteri(gl.TEXTURE_2D, pname, value)
    gl.bindTexture(gl.TEXTURE_2D, None)
    return tex


def read_texture(gl, tex, ty=None) -> np.ndarray:
    """The texture's level 0 read through a framebuffer of its own (RGBA, ``ty``), then the
    previous framebuffer is bound again."""
    before = gl.getParameter(gl.FRAMEBUFFER_BINDING)
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0)
    size = gl.drawingBufferWidth
    if ty in (None, gl.UNSIGNED_BYTE):
        out = gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE)
    else:
        out = np.zeros((size, size, 4), np.float32)
        gl.readPixels(0, 0, size, size, gl.RGBA, ty, out)
    gl.bindFramebuffer(gl.FRAMEBUFFER, before)
    gl.deleteFramebuffer(fb)
    return out
