"""Building GLSL ES 3.00 programs on a WebGL 2 context for the pipeline tests (a failed
compile or link fails the test with its info log)."""

from __future__ import annotations

import numpy as np

from pywebgl import Canvas
from pywebgl.pipeline.software_renderer import SoftwareRenderer


def context(w: int, h: int, compiled: bool = False):
    return Canvas(w, h).getContext("webgl2", {"antialias": False},
                                   renderer=SoftwareRenderer(compiled=compiled))


def program(gl, vs: str, fs: str, attribs: dict[str, int] | None = None):
    prog = gl.createProgram()
    for kind, src in ((gl.VERTEX_SHADER, vs), (gl.FRAGMENT_SHADER, fs)):
        shader = gl.createShader(kind)
        gl.shaderSource(shader, src)
        gl.compileShader(shader)
        assert gl.getShaderParameter(shader, gl.COMPILE_STATUS), gl.getShaderInfoLog(shader)
        gl.attachShader(prog, shader)
    for name, loc in (attribs or {}).items():
        gl.bindAttribLocation(prog, loc, name)
    gl.linkProgram(prog)
    assert gl.getProgramParameter(prog, gl.LINK_STATUS), gl.getProgramInfoLog(prog)
    gl.useProgram(prog)
    return prog


def attribute(gl, loc: int, data, size: int) -> None:
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(gl.ARRAY_BUFFER, np.asarray(data, np.float32), gl.STATIC_DRAW)
    gl.enableVertexAttribArray(loc)
    gl.vertexAttribPointer(loc, size, gl.FLOAT, False, 0, 0)


def frame(gl) -> np.ndarray:
    w, h = gl.drawingBufferWidth, gl.drawingBufferHeight
    px = np.zeros((h, w, 4), np.uint8)
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px)
    return px
