"""The fixed cost of a draw call: N tiny draws (a 2x2-pixel blended quad, the same program,
two uniforms changed between draws), in microseconds per draw (not a test).

    python3 benchmarks/bench_draw_calls.py [--counts 1 10 100 1000] [--repeats R] [--no-mesa]

For each N it times ``N x (uniform2f + uniform4f + drawArrays)`` followed by ``gl.finish()``
on a 500x500 pywebgl context, on the NumPy path and on the compiled (Numba) path, and splits
the time into the renderer's part (inside ``SoftwareRenderer.draw`` and ``flush``: vertex
shading, setup, rasterization, fragment shading, blending, the store) and the API's part (the
rest: the uniform calls, validation, ``_prepare_draw``, the snapshots, the DrawCall).  Beside
them the same scene on Mesa's llvmpipe (``LP_NUM_THREADS=0``: one core) through
``mgl_backend.py``, when moderngl and Mesa's EGL driver are installed; there only the total is
known.  Figures are medians over ``--repeats`` runs of each N, after a warm-up run.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

HERE = Path(__file__).resolve().parent
for _p in (str(HERE.parent), str(HERE)):
    if _p not in sys.path:
        sys.path.insert(0, _p)

from scene_tiny_quads import QuadScene  # noqa: E402

W = H = 500
COUNTS = [1, 10, 100, 1000]


class RendererClock:
    """Wraps a renderer's ``draw`` and ``flush`` to add up the time spent inside them."""

    def __init__(self, renderer: Any) -> None:
        self.ns = 0
        for name in ("draw", "flush"):
            setattr(renderer, name, self._timed(getattr(renderer, name)))

    def _timed(self, fn: Any) -> Any:
        def wrapper(*args: Any) -> Any:
            t0 = time.perf_counter_ns()
            try:
                return fn(*args)
            finally:
                self.ns += time.perf_counter_ns() - t0

        return wrapper


def time_draws(gl: Any, scene: QuadScene, n: int, repeats: int,
               clock: RendererClock | None) -> tuple[float, float]:  # fmt: skip
    """Median (total, renderer) microseconds per draw over ``repeats`` runs of ``n`` draws."""
    totals, inside = [], []
    scene.draw_quads(n)  # warm-up: kernels compiled, caches filled
    gl.finish()
    for _ in range(repeats):
        gl.clear(gl.COLOR_BUFFER_BIT)
        gl.finish()
        before = clock.ns if clock else 0
        t0 = time.perf_counter_ns()
        scene.draw_quads(n)
        gl.finish()
        totals.append((time.perf_counter_ns() - t0) / 1e3 / n)
        inside.append(((clock.ns if clock else 0) - before) / 1e3 / n)
    return statistics.median(totals), statistics.median(inside)


def pywebgl_figures(compiled: bool, counts: list[int], repeats: int) -> dict[int, tuple]:
    from pywebgl import Canvas
    from pywebgl.pipeline.software_renderer import SoftwareRenderer

    renderer = SoftwareRenderer(compiled=compiled)
    canvas = Canvas(W, H)
    gl = canvas.getContext("webgl", {"antialias": False, "preserveDrawingBuffer": True},
                           renderer=renderer)  # fmt: skip
    scene = QuadScene(gl, W, H)
    scene.bind()
    clock = RendererClock(renderer)
    out = {}
    for n in counts:
        total, inside = time_draws(gl, scene, n, repeats, clock)
        out[n] = (total - inside, inside, total)
    if gl.getError():
        raise RuntimeError(f"GL error 0x{gl.getError():04x} in the tiny-quad scene")
    return out


def mesa_worker(counts: list[int], repeats: int) -> int:
    """``--worker``: the scene on whatever Mesa driver the environment selects; JSON out."""
    from mgl_backend import MesaUnavailable, create_mesa_canvas

    try:
        canvas = create_mesa_canvas(W, H)
    except MesaUnavailable as exc:
        print(json.dumps({"skipped": str(exc)}))
        return 0
    gl = canvas.getContext("webgl")
    scene = QuadScene(gl, W, H)
    scene.bind()
    figures = {n: time_draws(gl, scene, n, repeats, None)[0] for n in counts}
    print(json.dumps({"renderer": canvas.renderer, "us": figures}))
    return 0


def mesa_figures(counts: list[int], repeats: int) -> dict[str, Any]:
    env = dict(os.environ, LIBGL_ALWAYS_SOFTWARE="1", GALLIUM_DRIVER="llvmpipe",
               LP_NUM_THREADS="0")  # fmt: skip
    cmd = [sys.executable, str(Path(__file__).resolve()), "--worker",
           "--repeats", str(repeats), "--counts", *map(str, counts)]  # fmt: skip
    proc = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, text=True, timeout=600)
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
    if proc.returncode or not lines:
        return {"skipped": f"worker exited with status {proc.returncode}"}
    doc = json.loads(lines[-1])
    if "us" in doc:
        doc["us"] = {int(k): v for k, v in doc["us"].items()}
        if "llvmpipe" not in doc.get("renderer", ""):
            return {"skipped": f"asked for llvmpipe but Mesa gave {doc.get('renderer')!r}"}
    return doc


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--counts", type=int, nargs="+", default=COUNTS, metavar="N",
                    help="draws per run (default 1 10 100 1000)")
    ap.add_argument("--repeats", type=int, default=7, metavar="R",
                    help="timed runs of each N (default 7; the figures are medians)")
    ap.add_argument("--no-mesa", action="store_true", help="skip llvmpipe")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if min(args.counts) < 1 or args.repeats < 1:
        ap.error("--counts and --repeats must be at least 1")
    if args.worker:
        return mesa_worker(args.counts, args.repeats)
    from pywebgl.pipeline import compiled as compiled_kernels

    paths = [("numpy", False)]
    if compiled_kernels.available():
        paths.append(("compiled", True))
    ours = {name: pywebgl_figures(flag, args.counts, args.repeats) for name, flag in paths}
    mesa = {"skipped": "--no-mesa given"} if args.no_mesa else mesa_figures(args.counts,
                                                                             args.repeats)
    print(f"pywebgl draw-call cost: {W}x{H}, a 2x2-pixel blended quad per draw, uniform2f + "
          f"uniform4f + drawArrays, then finish(); median of {args.repeats} runs, us per draw")
    print(f"load average {' '.join(f'{v:.1f}' for v in os.getloadavg())} on "
          f"{os.cpu_count()} CPUs (figures under load are noisy)")
    if "skipped" in mesa:
        print(f"llvmpipe: skipped: {mesa['skipped']}")
    else:
        print(f"llvmpipe: {mesa['renderer']}, LP_NUM_THREADS=0")
    head = (f"{'draws':>6} {'path':9} {'API':>8} {'renderer':>9} {'total':>8} "
            f"{'llvmpipe':>9} {'x llvmpipe':>11}")  # fmt: skip
    print(head)
    print("-" * len(head))
    for n in args.counts:
        lp = mesa.get("us", {}).get(n)
        for name, _ in paths:
            api, inside, total = ours[name][n]
            lp_cols = f"{lp:9.1f} {total / lp:10.1f}x" if lp else f"{'-':>9} {'-':>11}"
            print(f"{n:6d} {name:9} {api:8.1f} {inside:9.1f} {total:8.1f} {lp_cols}")
    print("API: uniform calls + validation + draw snapshot (outside the renderer); renderer: "
          "inside SoftwareRenderer.draw/flush; x llvmpipe: pywebgl total / llvmpipe total")
    return 0


if __name__ == "__main__":
    sys.exit(main())
