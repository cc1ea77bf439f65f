"""Small drawing helpers for the extension tests: a context on a chosen renderer path, a
flat-colour program, draws of clip-space vertices and readbacks.

``PATHS`` are the software renderer's three ways of ordering fragments, which must give the
same bytes: the compiled (Numba) kernels, the NumPy resolve-first path and the NumPy layered
path (``SoftwareRenderer(early_depth=False)``).  Tests take ``path`` from the ``path``
fixture of ``conftest.py``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl import Canvas
from pywebgl.pipeline.software_renderer import SoftwareRenderer
from tests.gl_programs import build_program

PATHS = ("compiled", "numpy", "layered")

VS = """attribute vec4 a_pos;
void main() { gl_Position = a_pos; gl_PointSize = 3.0; }"""
FS = """precision mediump float; uniform vec4 u_color;
void main() { gl_FragColor = u_color; }"""
FS_FACING = """precision mediump float; uniform vec4 u_color;
void main() { gl_FragColor = gl_FrontFacing ? u_color : vec4(0.0, 0.0, 1.0, 1.0); }"""


def renderer(path: str) -> SoftwareRenderer:
    if path == "compiled":
        return SoftwareRenderer(compiled=True, defer=True)
    return SoftwareRenderer(compiled=False, early_depth=path != "layered", defer=True)


def context(path: str, w: int = 32, h: int = 32, fs: str = FS, **attrs: Any) -> Any:
    """A context of ``path``'s renderer with a flat-colour program in use (attribute 0 is
    the clip-space position)."""
    a = {"antialias": False, "preserveDrawingBuffer": True, **attrs}
    gl = Canvas(w, h).getContext("webgl", a, renderer=renderer(path))
    prog = build_program(gl, VS, fs, attributes=["a_pos"])
    gl.enableVertexAttribArray(0)
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer())
    gl.test_color = gl.getUniformLocation(prog, "u_color")
    return gl


def draw(gl: Any, mode: int, positions: Any, color: Any = (1, 0, 0, 1)) -> None:
    """Draw clip-space vertices ((n, 2), (n, 3) or (n, 4)) in one flat colour."""
    pos = np.ascontiguousarray(positions, np.float32)
    gl.bufferData(gl.ARRAY_BUFFER, pos.ravel(), gl.STREAM_DRAW)
    gl.vertexAttribPointer(0, pos.shape[1], gl.FLOAT, False, 0, 0)
    gl.uniform4f(gl.test_color, *color)
    gl.drawArrays(mode, 0, pos.shape[0])


def quad(x0: float, y0: float, x1: float, y1: float, z: float = 0.0) -> np.ndarray:
    """Two counter-clockwise triangles in clip space at depth ``z``."""
    return np.array(
        [[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y0, z], [x1, y1, z], [x0, y1, z]], np.float32
    )


def pixels(gl: Any) -> np.ndarray:
    """The whole drawing buffer, uint8 (h, w, 4), row 0 at the bottom."""
    return gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA,
                         gl.UNSIGNED_BYTE)  # fmt: skip


def clear(gl: Any, rgba: Any = (0, 0, 0, 1), depth: float = 1.0) -> None:
    gl.clearColor(*rgba)
    gl.clearDepth(depth)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT)
