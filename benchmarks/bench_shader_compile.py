"""First-frame cost of the compiled shader back end (not a test).

For each lesson scene, a fresh Python process renders one 500x500 frame and reports how long
``start()`` + the first frame took, and how long the second frame took:

* ``numpy``: ``PYWEBGL_BACKEND=numpy`` (no shader compile at all);
* ``cold``: ``PYWEBGL_BACKEND=compiled`` with an empty kernel cache (``PYWEBGL_KERNEL_CACHE``
  set to a new directory): Numba compiles every generated fragment kernel;
* ``warm``: the same again in a new process, reusing that cache: the kernels are loaded from
  Numba's disk cache (what every run after the first pays).

The pipeline's own fixed-function kernels are in their usual cache in every case, so the
difference between the columns is the shader back end's.  Usage::

    python3 benchmarks/bench_shader_compile.py [--scenes lesson13 lesson14 lesson09]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

CHILD = r"""
import json, sys, time
t0 = time.perf_counter()
from pywebgl import Canvas
from pywebgl.lessons.host import FORCED_REFERENCE_ATTRIBUTES, LessonHost
import numpy as np
canvas = Canvas(500, 500)
host = LessonHost(int(sys.argv[1]), canvas=canvas, context_attributes=FORCED_REFERENCE_ATTRIBUTES)
buf = np.empty((500, 500, 4), np.uint8)
def frame():
    host.step(16)
    if host.pending_frames == 0:
        host.page.drawScene()
    host.gl.readPixels(0, 0, 500, 500, host.gl.RGBA, host.gl.UNSIGNED_BYTE, buf)
t1 = time.perf_counter()
host.start()
frame()
t2 = time.perf_counter()
frame()
t3 = time.perf_counter()
print(json.dumps({"import": t1 - t0, "first": t2 - t1, "second": t3 - t2}))
"""


def _child(lesson: int, env: dict[str, str]) -> dict[str, float]:
    out = subprocess.run([sys.executable, "-c", CHILD, str(lesson)], cwd=ROOT, env=env,
                         capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenes", nargs="+", default=["lesson13", "lesson14", "lesson09"])
    args = ap.parse_args()
    base = dict(os.environ)
    base["PYTHONPATH"] = str(ROOT) + os.pathsep + base.get("PYTHONPATH", "")
    print("first frame = LessonHost.start() + one 500x500 frame + readPixels, in a new process;"
          " seconds")
    print(f"{'scene':<10}{'backend':<9}{'import':>8}{'first':>8}{'second':>8}")
    for name in args.scenes:
        lesson = int(name.removeprefix("lesson"))
        with tempfile.TemporaryDirectory() as cache:
            runs = [("numpy", {"PYWEBGL_BACKEND": "numpy"}),
                    ("cold", {"PYWEBGL_BACKEND": "compiled", "PYWEBGL_KERNEL_CACHE": cache}),
                    ("warm", {"PYWEBGL_BACKEND": "compiled", "PYWEBGL_KERNEL_CACHE": cache})]
            for label, extra in runs:
                r = _child(lesson, {**base, **extra})
                print(f"{name:<10}{label:<9}{r['import']:>8.2f}{r['first']:>8.2f}"
                      f"{r['second']:>8.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
