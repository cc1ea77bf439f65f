"""Record (or re-verify) the browser oracle for the differential scenes.

    python3 -m tests.differential.record            # every scene: run, compare, save oracle
    python3 -m tests.differential.record NAME ...   # only these scenes (others kept)
    python3 -m tests.differential.record --check    # compare only, do not save

Prints the agreement table (pywebgl vs Chromium/SwiftShader) per scene.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from .compare import ORACLE, compare, load_oracle, program_digest, save_oracle
from .harness import Browser, Run, run_pywebgl
from .scenes import SCENES, Spec


def record_oracle(scenes: Mapping[str, Any], argv: list[str], path: Path,
                  run: Callable[[Any], tuple[Run, dict]],
                  row: Callable[[str, Any, Run, Run], str], script: str | None = None) -> int:
    """Replay ``scenes`` (or the names in ``argv``) in Chromium: ``run(scene)`` gives
    pywebgl's outputs and the command program, ``row(name, scene, ours, theirs)`` the printed
    line of the agreement table; without ``--check`` the browser outputs are stored into the
    oracle at ``path`` (other scenes' entries kept).  ``script``: JavaScript added to the page
    first (a shim the programs call)."""
    check = "--check" in argv
    names = [a for a in argv if not a.startswith("--")] or list(scenes)
    oracle = load_oracle(path)
    with Browser() as browser:
        if script is not None:
            browser.page.add_script_tag(content=script)
        for name in names:
            ours, program = run(scenes[name])
            theirs = browser.run(program, ours.outputs)
            oracle[name] = {
                "digest": program_digest(program),
                "messages": theirs.messages,
                "outputs": theirs.outputs,
            }
            print(row(name, scenes[name], ours, theirs), flush=True)
    if not check:
        save_oracle(oracle, path)
    return 0


def pixel_row(width: int, frac: float = 0.0, text: int = 400) -> Callable[[str, Any, Run, Run], str]:
    """The agreement-table line of a pixel scene with a ``tol``: verdict, differing pixels,
    largest difference and the start of the comparison's text."""

    def row(name: str, scene: Any, ours: Run, theirs: Run) -> str:
        v = compare(ours.outputs, theirs.outputs, scene.tol, frac)
        return (f"{name:{width}s} {'ok' if v.ok else 'DIFF'} differing={v.differing} "
                f"max={v.max_delta} {v.text[:text]} {theirs.messages or ''}")

    return row


def record_scenes(scenes: dict[str, Spec], argv: list[str], path: Path = ORACLE) -> int:
    """The differential scenes (``scenes.py``) through ``record_oracle``, with pywebgl's
    time per scene."""
    took = [0.0]

    def run(spec: Spec) -> tuple[Run, dict]:
        t0 = time.perf_counter()
        out = run_pywebgl(spec.fn, spec.w, spec.h, spec.attrs, spec.composite)
        took[0] = time.perf_counter() - t0
        return out

    def row(name: str, spec: Spec, ours: Run, theirs: Run) -> str:
        v = compare(ours.outputs, theirs.outputs, spec.tol, spec.frac)
        return (f"{name:32s} {'ok' if v.ok else 'DIFF':4s} diffpx={v.differing:5d} "
                f"max={v.max_delta:3d} py={took[0]:5.2f}s  {v.text[:400]}"
                + (f"  browser: {theirs.messages}" if theirs.messages else ""))

    return record_oracle(scenes, argv, path, run, row)


def main(argv: list[str]) -> int:
    return record_scenes(SCENES, argv)


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
