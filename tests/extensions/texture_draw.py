"""Drawing helpers of the texture-extension tests: a real context (the software pipeline and
the GLSL compiler), a full-canvas quad and a texture of the test's choosing."""

from __future__ import annotations

import numpy as np

from pywebgl import Canvas
from tests.gl_programs import build_program

VERTEX = """
attribute vec2 pos;
varying vec2 uv;
void main() { uv = pos * 0.5 + 0.5; gl_Position = vec4(pos, 0.0, 1.0); }
"""

SAMPLE_FRAGMENT = """
precision highp float;
uniform sampler2D tex;
uniform vec4 scale;
uniform vec4 offset;
varying vec2 uv;
void main() { gl_FragColor = texture2D(tex, uv) * scale + offset; }
"""


def context(width: int = 4, height: int = 4):
    canvas = Canvas(width, height)
    return canvas.getContext("webgl", {"antialias": False, "preserveDrawingBuffer": True})


def program(gl, fragment: str = SAMPLE_FRAGMENT, vertex: str = VERTEX):
    return build_program(gl, vertex, fragment, attributes=["pos"])


def draw_quad(gl, prog, scale=(1, 1, 1, 1), offset=(0, 0, 0, 0)) -> np.ndarray:
    """Draw the full-canvas quad; the canvas as uint8 (h, w, 4), row 0 at the bottom."""
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(
        gl.ARRAY_BUFFER, np.array([-1, -1, 1, -1, -1, 1, 1, 1], dtype=np.float32), gl.STATIC_DRAW
    )
    gl.enableVertexAttribArray(0)
    gl.vertexAttribPointer(0, 2, gl.FLOAT, False, 0, 0)
    for name, value in (("scale", scale), ("offset", offset)):
        loc = gl.getUniformLocation(prog, name)
        if loc is not None:
            gl.uniform4f(loc, *value)
    gl.clearColor(0, 0, 0, 0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    w, h = gl.drawingBufferWidth, gl.drawingBufferHeight
    return gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE)


def texture(gl, min_filter=None, mag_filter=None, wrap=None):
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, min_filter or gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, mag_filter or gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, wrap or gl.CLAMP_TO_EDGE)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, wrap or gl.CLAMP_TO_EDGE)
    return tex
