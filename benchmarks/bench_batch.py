"""Benchmark ``pywebgl batch``: frames per second with ``--workers 0``, 1 and 2 (not a test).

    python3 benchmarks/bench_batch.py [--lesson lesson13 | --page PAGE.html] [--frames 120]
                                      [--workers 0 1 2] [--rounds 1] [--chunk C]
                                      [--sweep ID=V1,V2 ...]

Each configuration runs ``python3 -m pywebgl batch LESSON --frames N --workers K --out TMP``
(or ``batch PAGE.html``, through the JavaScript runtime) as a user would, in a fresh process
and a fresh output directory.  The table shows per configuration the wall-clock time of the
whole command (process start, cluster start, the frames, the manifest), the rendering time
that ``batch`` itself reports (from a running cluster to the last frame written), frames per
second over each (every combination of a ``--sweep`` counted), the CPU time of the command and
all its worker processes (steadier than wall clock when other work shares the machine), and
the wall-clock speed-up over ``--workers 0``.  The rendered frames of every configuration
must hash the same (checked).  With ``--rounds R`` every configuration runs R times and the
best run counts.  A page's frames run in its Node and bridge processes, grandchildren whose
CPU time is counted only as far as their parents wait for them.
"""

from __future__ import annotations

import argparse
import json
import re
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SUMMARY = re.compile(r"rendered .* in (?P<render>[0-9.]+) s")


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run_once(
    lesson: str, frames: int, workers: int, chunk: int | None, sweeps: list[str]
) -> tuple[float, float, float, list]:
    with tempfile.TemporaryDirectory(prefix="pywebgl-bench-batch-") as tmp:
        cmd = [sys.executable, "-m", "pywebgl", "batch", lesson, "--frames", str(frames),
               "--workers", str(workers), "--out", tmp, "-q"]  # fmt: skip
        if chunk is not None:
            cmd += ["--chunk", str(chunk)]
        for sweep in sweeps:
            cmd += ["--sweep", sweep]
        start, cpu = time.perf_counter(), _children_cpu()
        done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        wall, cpu = time.perf_counter() - start, _children_cpu() - cpu
        if done.returncode != 0:
            sys.exit(f"bench_batch: {' '.join(cmd)} failed:\n{done.stderr}")
        match = SUMMARY.search(done.stdout)
        if match is None:
            sys.exit(f"bench_batch: unexpected output: {done.stdout!r}")
        hashes = [e["sha256"] for e in json.loads((Path(tmp) / "batch.json").read_text())["frames"]]
        return wall, float(match["render"]), cpu, hashes


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lesson", "--page", dest="lesson", default="lesson13",
                        help="a lesson (lesson13) or an HTML page (PAGE.html)")
    parser.add_argument("--frames", type=int, default=120)
    parser.add_argument("--workers", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--rounds", type=int, default=1)
    parser.add_argument("--chunk", type=int, default=None)
    parser.add_argument("--sweep", action="append", default=[], metavar="ID=V1,V2",
                        help="passed on to batch (frames/s then count every combination)")
    args = parser.parse_args(argv)

    combos = 1
    for sweep in args.sweep:
        combos *= len(sweep.partition("=")[2].split(","))
    total = args.frames * combos
    sweeps = "".join(f" --sweep {s}" for s in args.sweep)
    print(f"pywebgl batch {args.lesson} --frames {args.frames}{sweeps}: {total} frames "
          f"(best of {args.rounds})")
    print(f"{'workers':>7}  {'wall s':>7}  {'fps':>6}  {'render s':>8}  {'fps':>6}  "
          f"{'CPU s':>6}  speed-up")  # fmt: skip
    reference = None
    base = None
    for workers in args.workers:
        runs = [run_once(args.lesson, args.frames, workers, args.chunk, args.sweep)
                for _ in range(args.rounds)]
        wall = min(r[0] for r in runs)
        render = min(r[1] for r in runs)
        cpu = min(r[2] for r in runs)
        for *_, hashes in runs:
            if reference is None:
                reference = hashes
            elif hashes != reference:
                sys.exit(f"bench_batch: --workers {workers} rendered different pixels")
        if base is None:
            base = wall
        print(f"{workers:>7}  {wall:7.1f}  {total / wall:6.1f}  {render:8.1f}  "
              f"{total / render:6.1f}  {cpu:6.1f}  {base / wall:.2f}x")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
