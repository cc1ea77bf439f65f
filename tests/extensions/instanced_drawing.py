"""Real contexts for the vertex-array extension tests: the GLSL compiler and the software
renderer (compiled kernels or the NumPy path), a program that places a unit quad per
instance, and readPixels helpers."""

from __future__ import annotations

import numpy as np

from pywebgl import Canvas
from pywebgl.pipeline import compiled as compiled_kernels
from pywebgl.pipeline.software_renderer import SoftwareRenderer
from tests.gl_programs import build_program

# Which renderer paths exist here: the Numba kernels only when Numba is installed.
PATHS = [False, True] if compiled_kernels.available() else [False]

# aPosition per vertex, aOffset and aColor per instance (the conformance page's program).
OFFSET_VS = """
attribute vec4 aPosition;
attribute vec2 aOffset;
attribute vec4 aColor;
varying vec4 vColor;
void main() {
  vColor = aColor;
  gl_Position = aPosition + vec4(aOffset, 0.0, 0.0);
}
"""
COLOR_FS = """
precision mediump float;
varying vec4 vColor;
void main() { gl_FragColor = vColor; }
"""

POSITION, OFFSET, COLOR = 0, 1, 2


def context(width: int = 32, height: int = 32, *, compiled: bool = False, **attrs):
    """A WebGL context on its own canvas drawing with the software renderer."""
    canvas = Canvas(width, height)
    attributes = {"antialias": False, "preserveDrawingBuffer": True, **attrs}
    renderer = SoftwareRenderer(defer=True, compiled=compiled)
    return canvas.getContext("webgl", attributes, renderer=renderer)


def program(gl, vs: str = OFFSET_VS, fs: str = COLOR_FS, locations=None):
    """Compile, bind attribute locations, link and use; asserts the link succeeded."""
    names = {"aPosition": POSITION, "aOffset": OFFSET, "aColor": COLOR}
    return build_program(gl, vs, fs, attributes=locations or names)


def array(gl, loc: int, values, size: int, target=None):
    """A new ARRAY_BUFFER holding float32 ``values``, pointed to by attribute ``loc``."""
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(gl.ARRAY_BUFFER, np.asarray(values, np.float32), gl.STATIC_DRAW)
    gl.enableVertexAttribArray(loc)
    gl.vertexAttribPointer(loc, size, gl.FLOAT, False, 0, 0)
    return buf


def elements(gl, indices, dtype=np.uint16):
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, buf)
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, np.asarray(indices, dtype), gl.STATIC_DRAW)
    return buf


def tile_row(n: int, margin: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A row of ``n`` quads across clip space, ``margin`` in from their cells' sides: the
    non-indexed triangle vertices (float32 x, y), the 4 indexed vertices per quad, and the
    uint16 indices (two triangles per quad)."""
    flat, verts, idx = [], [], []
    for i in range(n):
        x0 = -1 + 2 * i / n + margin
        x1 = x0 + 2 / n - 2 * margin
        quad = [(x0, -0.9), (x1, -0.9), (x1, 0.9), (x0, 0.9)]
        verts += quad
        idx += [4 * i + k for k in (0, 1, 2, 0, 2, 3)]
        flat += [quad[k] for k in (0, 1, 2, 0, 2, 3)]
    return (np.array(flat, np.float32).reshape(-1), np.array(verts, np.float32).reshape(-1),
            np.array(idx, np.uint16))


# A quad covering [-1, 0] x [-1, 0] (the lower-left quarter of clip space) as two triangles.
QUARTER_QUAD = [-1, -1, 0, -1, -1, 0, -1, 0, 0, -1, 0, 0]
# Offsets moving it to each quarter, and one colour per quarter.
QUARTER_OFFSETS = [0, 1, 1, 1, 0, 0, 1, 0]  # upper left, upper right, lower left, lower right
QUARTER_COLORS = [1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 0, 1]


def quarters(gl) -> list[list[int]]:
    """The RGBA colour at the centre of each quarter: upper left, upper right, lower left,
    lower right."""
    w, h = gl.drawingBufferWidth, gl.drawingBufferHeight
    pixels = gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE)
    spots = [(w // 4, 3 * h // 4), (3 * w // 4, 3 * h // 4), (w // 4, h // 4), (3 * w // 4, h // 4)]
    return [pixels[y, x].tolist() for x, y in spots]


def errors(gl) -> list[int]:
    out = []
    while (e := gl.getError()) != gl.NO_ERROR:
        out.append(e)
    return out
