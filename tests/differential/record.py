"""Record (or re-verify) the browser oracle for the differential scenes.

    python3 -m tests.differential.record            # every scene: run, compare, save oracle
    python3 -m tests.differential.record NAME ...   # only these scenes (others kept)
    python3 -m tests.differential.record --check    # compare only, do not save

Prints the agreement table (pywebgl vs Chromium/SwiftShader) per scene.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from .compare import ORACLE, compare, load_oracle, program_digest, save_oracle
from .harness import Browser, run_pywebgl
from .scenes import SCENES, Spec


def record_scenes(scenes: dict[str, Spec], argv: list[str], path: Path = ORACLE) -> int:
    """Replay ``scenes`` (or the names in ``argv``) in Chromium, print the agreement table and,
    without ``--check``, store the browser outputs into the oracle at ``path``."""
    check = "--check" in argv
    names = [a for a in argv if not a.startswith("--")] or list(scenes)
    oracle = load_oracle(path)
    with Browser() as browser:
        for name in names:
            spec = scenes[name]
            t0 = time.perf_counter()
            ours, program = run_pywebgl(spec.fn, spec.w, spec.h, spec.attrs, spec.composite)
            t1 = time.perf_counter()
            theirs = browser.run(program, ours.outputs)
            v = compare(ours.outputs, theirs.outputs, spec.tol, spec.frac)
            oracle[name] = {
                "digest": program_digest(program),
                "messages": theirs.messages,
                "outputs": theirs.outputs,
            }
            print(
                f"{name:32s} {'ok' if v.ok else 'DIFF':4s} diffpx={v.differing:5d} "
                f"max={v.max_delta:3d} py={t1 - t0:5.2f}s  {v.text[:400]}"
                + (f"  browser: {theirs.messages}" if theirs.messages else ""),
                flush=True,
            )
    if not check:
        save_oracle(oracle, path)
    return 0


def main(argv: list[str]) -> int:
    return record_scenes(SCENES, argv)


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
