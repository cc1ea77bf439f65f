"""ANGLE_instanced_arrays: N instances of a small quad in one instanced draw against the N
plain draws it stands for (per-instance offset and colour as generic attribute values), on
each renderer path; checks the two frames are identical.

    python3 benchmarks/bench_instancing.py [--instances N] [--size PX]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from pywebgl import Canvas  # noqa: E402
from pywebgl.pipeline import compiled as compiled_kernels  # noqa: E402
from pywebgl.pipeline.software_renderer import SoftwareRenderer  # noqa: E402
from tests.gl_programs import build_program  # noqa: E402

VS = """
attribute vec2 aPosition; attribute vec2 aOffset; attribute vec4 aColor;
varying vec4 vColor;
void main() { vColor = aColor; gl_Position = vec4(aPosition + aOffset, 0.0, 1.0); }
"""
FS = "precision mediump float; varying vec4 vColor; void main() { gl_FragColor = vColor; }"
QUAD = np.array([-1, -1, 1, -1, -1, 1, -1, 1, 1, -1, 1, 1], np.float32) * 0.02


def context(size: int, compiled: bool):
    canvas = Canvas(size, size)
    gl = canvas.getContext("webgl", {"antialias": False, "preserveDrawingBuffer": True},
                           renderer=SoftwareRenderer(defer=True, compiled=compiled))
    build_program(gl, VS, FS, attributes=("aPosition", "aOffset", "aColor"))
    return gl


def array(gl, loc: int, values: np.ndarray, size: int) -> None:
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer())
    gl.bufferData(gl.ARRAY_BUFFER, values.astype(np.float32), gl.STATIC_DRAW)
    gl.enableVertexAttribArray(loc)
    gl.vertexAttribPointer(loc, size, gl.FLOAT, False, 0, 0)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--instances", type=int, default=10_000)
    ap.add_argument("--size", type=int, default=256)
    args = ap.parse_args()
    n, size = args.instances, args.size
    rng = np.random.default_rng(1)
    offsets, colours = rng.uniform(-1, 1, (n, 2)), rng.uniform(0, 1, (n, 4))
    for compiled in [False, True] if compiled_kernels.available() else [False]:
        gl = context(size, compiled)
        ext = gl.getExtension("ANGLE_instanced_arrays")
        array(gl, 0, QUAD, 2)
        array(gl, 1, offsets.reshape(-1), 2)
        array(gl, 2, colours.reshape(-1), 4)
        ext.vertexAttribDivisorANGLE(1, 1)
        ext.vertexAttribDivisorANGLE(2, 1)
        ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, 10)  # warm-up (kernels, caches)
        gl.clear(gl.COLOR_BUFFER_BIT)
        t0 = time.perf_counter()
        ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, n)
        gl.finish()
        one = time.perf_counter() - t0
        instanced = gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE)
        gl.clear(gl.COLOR_BUFFER_BIT)
        gl.disableVertexAttribArray(1)
        gl.disableVertexAttribArray(2)
        t0 = time.perf_counter()
        for i in range(n):
            gl.vertexAttrib2f(1, *offsets[i])
            gl.vertexAttrib4f(2, *colours[i])
            gl.drawArrays(gl.TRIANGLES, 0, 6)
        gl.finish()
        many = time.perf_counter() - t0
        plain = gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE)
        path = "compiled" if compiled else "numpy"
        print(f"{path:8s} {n} instances: one instanced draw {one * 1e3:8.1f} ms, "
              f"{n} draws {many * 1e3:9.1f} ms ({many / one:5.1f}x), "
              f"identical frames: {np.array_equal(instanced, plain)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
