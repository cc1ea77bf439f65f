"""Scenes for instancing, vertex array objects and multi-draw, run on pywebgl and replayed in
Chromium (ANGLE on SwiftShader) with the differential harness (``tests/differential``).

The harness records context calls; extension calls go through one extra method,
``webglExtension(name, method, *args)``, which pywebgl's side (``ExtensionCalls``) and the
browser's (``EXTENSION_SHIM_JS``) both answer with ``getExtension(name)[method](...args)``.
The browser's outputs are stored in ``data/vertex_arrays_chromium.npz`` (with a digest of
each recorded call stream, as the harness's own oracle):

    python3 -m tests.extensions.chromium_vertex_arrays     # replay in Chromium, store, report
"""

from __future__ import annotations

import base64
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tests.differential import compare as C
from tests.differential.harness import Recorder, Run
from tests.extensions.instanced_drawing import array, elements, tile_row
from tests.gl_programs import build_program

DATA = Path(__file__).resolve().parent / "data" / "vertex_arrays_chromium.npz"
EXTENSION_SHIM_JS = (
    "WebGLRenderingContext.prototype.webglExtension = function (name, method, ...args) {"
    " return this.getExtension(name)[method](...args); };"
)
ATTRS = {"antialias": False, "preserveDrawingBuffer": True, "alpha": True}
W = H = 48


class ExtensionCalls:
    """A pywebgl context plus ``webglExtension`` (what the recorder forwards to)."""

    def __init__(self, gl: Any) -> None:
        self._gl = gl

    def __getattr__(self, name: str) -> Any:
        return getattr(self._gl, name)

    def webglExtension(self, name: str, method: str, *args: Any) -> Any:  # noqa: N802
        return getattr(self._gl.getExtension(name), method)(*args)


class Ext:
    """``Ext(gl, "ANGLE_instanced_arrays").drawArraysInstancedANGLE(...)``, recorded."""

    def __init__(self, gl: Any, name: str) -> None:
        gl.getExtension(name)
        self._gl, self._name = gl, name

    def __getattr__(self, method: str) -> Any:
        return lambda *args: self._gl.webglExtension(self._name, method, *args)


def _program(gl: Any, vs: str, fs: str, names: list[str]) -> Any:
    # recorded for Chromium: no status queries (they would change the oracle's digest)
    return build_program(gl, vs, fs, attributes=names, check=False)


def _read(gl: Any) -> None:
    gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, np.zeros((H, W, 4), np.uint8))


INSTANCE_VS = """
attribute vec2 aPosition; attribute vec2 aOffset; attribute vec4 aColor;
varying vec4 vColor;
void main() {
  vColor = aColor;
  gl_PointSize = 3.0;
  gl_Position = vec4(aPosition * 0.45 + aOffset, 0.0, 1.0);
}
"""
COLOR_FS = "precision mediump float; varying vec4 vColor; void main() { gl_FragColor = vColor; }"


def instanced_draws(gl: Any) -> None:
    """Instanced strips, fans, triangles, lines and points over five overlapping, blended
    instances; divisors 1 and 2; drawElementsInstanced; a plain draw reading instanced arrays
    at element 0.  (LINE_STRIP and LINE_LOOP are left out: where two segments of one strip
    meet, pywebgl blends the joint pixel twice and Chromium once, with or without instancing;
    test_angle_instanced_arrays holds those modes to the draws they stand for.)"""
    ext = Ext(gl, "ANGLE_instanced_arrays")
    _program(gl, INSTANCE_VS, COLOR_FS, ["aPosition", "aOffset", "aColor"])
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA)
    array(gl, 0, [-1, -1, 1, -1, -1, 1, 1, 1, 0, 1.2, -0.3, 0.2], 2)
    array(gl, 1, [-0.4, -0.3, 0.0, 0.1, 0.35, -0.15, 0.1, 0.4, -0.3, 0.3], 2)
    ext.vertexAttribDivisorANGLE(1, 1)
    array(gl, 2, [1, 0, 0, .5, 0, 1, 0, .6, 0, 0, 1, .4, 1, 1, 0, .7, 0, 1, 1, .5], 4)
    ext.vertexAttribDivisorANGLE(2, 2)
    for mode in (gl.TRIANGLE_STRIP, gl.TRIANGLE_FAN, gl.TRIANGLES, gl.LINES, gl.POINTS):
        gl.clear(gl.COLOR_BUFFER_BIT)
        ext.drawArraysInstancedANGLE(mode, 0, 6, 5)
        gl.getError()
        _read(gl)
    gl.clear(gl.COLOR_BUFFER_BIT)
    elements(gl, [0, 1, 2, 2, 1, 3, 2, 3, 4])
    ext.drawElementsInstancedANGLE(gl.TRIANGLES, 9, gl.UNSIGNED_SHORT, 0, 4)
    gl.getError()
    _read(gl)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawElements(gl.TRIANGLES, 9, gl.UNSIGNED_SHORT, 0)
    gl.getError()


def vertex_array_objects(gl: Any) -> None:
    """Draws switching between the default vertex array and two objects (one without a
    colour array, taking the generic value), and after deleting the bound one."""
    vao = Ext(gl, "OES_vertex_array_object")
    _program(gl, INSTANCE_VS, COLOR_FS, ["aPosition", "aOffset", "aColor"])
    gl.vertexAttrib2f(1, 0.0, 0.0)
    quad = [-1, -1, 1, -1, -1, 1, 1, 1]
    array(gl, 0, quad, 2)
    array(gl, 2, [1, 0, 0, 1] * 2 + [0, 0, 1, 1] * 2, 4)
    a = vao.createVertexArrayOES()
    vao.bindVertexArrayOES(a)
    array(gl, 0, [0.5 * v for v in quad], 2)
    gl.vertexAttrib4f(2, 0, 1, 0, 1)
    b = vao.createVertexArrayOES()
    vao.bindVertexArrayOES(b)
    array(gl, 0, [-1, -1, 0.2, -1, -1, 0.2, 0.2, 0.2], 2)
    array(gl, 2, [1, 1, 0, 1] * 4, 4)
    elements(gl, [0, 1, 2, 2, 1, 3])
    for bound in (None, a, b):
        vao.bindVertexArrayOES(bound)
        gl.clear(gl.COLOR_BUFFER_BIT)
        gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
        _read(gl)
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 0)
    gl.getError()
    vao.deleteVertexArrayOES(b)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)  # the default vertex array again
    gl.getError()


DRAW_ID_VS = """#extension GL_ANGLE_multi_draw : require
attribute vec2 aPosition; attribute float aInstance;
varying vec4 vColor;
void main() {
  float k = float(gl_DrawID);
  vColor = vec4(fract(k * 0.37), fract(k * 0.61), fract(k * 0.23), 1.0);
  gl_Position = vec4(aPosition.x, aPosition.y * 0.25 + aInstance * 0.5 - 0.75, 0.0, 1.0);
}
"""


def multi_draw(gl: Any) -> None:
    """The four multiDraw* calls over a row of 12 quads (gl_DrawID picks each colour), with
    list offsets, and instanced into four rows."""
    md = Ext(gl, "WEBGL_multi_draw")
    angle = Ext(gl, "ANGLE_instanced_arrays")
    _program(gl, DRAW_ID_VS, COLOR_FS, ["aPosition", "aInstance"])
    n = 12
    flat, verts, idx = tile_row(n, 0.02)
    flat_buf = array(gl, 0, flat, 2)
    verts_buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, verts_buf)
    gl.bufferData(gl.ARRAY_BUFFER, verts, gl.STATIC_DRAW)
    elements(gl, idx)
    array(gl, 1, [0, 1, 2, 3], 1)
    gl.vertexAttrib1f(1, 1.5)
    gl.disableVertexAttribArray(1)
    t = 2 * n
    firsts = np.arange(t, dtype=np.int32) * 3
    counts = np.full(t, 3, np.int32)
    offsets = np.arange(t, dtype=np.int32) * 6
    packed = np.concatenate([np.zeros(3, np.int32), firsts, counts]).astype(np.int32)
    md.multiDrawArraysWEBGL(gl.TRIANGLES, packed, 3, packed, 3 + t, t)
    gl.getError()
    _read(gl)
    gl.bindBuffer(gl.ARRAY_BUFFER, verts_buf)
    gl.vertexAttribPointer(0, 2, gl.FLOAT, False, 0, 0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    md.multiDrawElementsWEBGL(gl.TRIANGLES, counts, 0, gl.UNSIGNED_SHORT, offsets, 0, t - 5)
    gl.getError()
    _read(gl)
    gl.enableVertexAttribArray(1)
    angle.vertexAttribDivisorANGLE(1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    instances = np.array([4, 3, 2, 1] * (t // 4), np.int32)
    md.multiDrawElementsInstancedWEBGL(gl.TRIANGLES, counts, 0, gl.UNSIGNED_SHORT, offsets, 0,
                                       instances, 0, t)  # fmt: skip
    gl.getError()
    _read(gl)
    gl.bindBuffer(gl.ARRAY_BUFFER, flat_buf)
    gl.vertexAttribPointer(0, 2, gl.FLOAT, False, 0, 0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    md.multiDrawArraysInstancedWEBGL(gl.TRIANGLES, firsts, 2, counts, 0, instances, 1, t - 3)
    gl.getError()


@dataclass
class Scene:
    fn: Any
    tol: int
    note: str


SCENES: dict[str, Scene] = {
    "instanced_draws": Scene(instanced_draws, 1, "blending rounds halves as Chromium, <= 1"),
    "vertex_array_objects": Scene(vertex_array_objects, 0, "exact"),
    "multi_draw": Scene(multi_draw, 1, "unorm8 rounding of the computed colours, <= 1"),
}


def run_pywebgl(scene: Scene, compiled: bool | None = None) -> tuple[Run, dict]:
    """Run a scene on pywebgl; return its outputs and the program to replay in the browser."""
    from pywebgl import Canvas
    from pywebgl.pipeline.software_renderer import SoftwareRenderer

    canvas = Canvas(W, H)
    gl = canvas.getContext("webgl", dict(ATTRS),
                           renderer=SoftwareRenderer(defer=True, compiled=compiled))
    rec = Recorder(ExtensionCalls(gl))
    scene.fn(rec)
    rec.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, np.zeros((H, W, 4), np.uint8))
    program = {"composite": False, "w": W, "h": H, "attrs": ATTRS, "cmds": rec.commands,
               "blobs": [base64.b64encode(b).decode() for b in rec.blobs]}
    return Run(outputs=rec.outputs), program


def load() -> dict[str, dict]:
    return C.load_oracle(DATA)


def main(argv: list[str]) -> int:
    from tests.differential.record import pixel_row, record_oracle

    return record_oracle(SCENES, argv, DATA, run_pywebgl, pixel_row(24, text=300),
                         script=EXTENSION_SHIM_JS)


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
