"""Record (or re-check) the Chromium oracle of the fixed-function extension scenes.

    python3 -m tests.extensions.record_fixed_function            # every scene, save
    python3 -m tests.extensions.record_fixed_function NAME ...   # only these (others kept)
    python3 -m tests.extensions.record_fixed_function --check    # compare only
"""

from __future__ import annotations

import sys
from pathlib import Path

from tests.differential.compare import compare, load_oracle, program_digest, save_oracle
from tests.differential.harness import Browser, run_pywebgl
from tests.extensions.fixed_function_scenes import SCENES

ORACLE = Path(__file__).resolve().parent / "data" / "fixed_function_oracle.npz"


def main(argv: list[str]) -> int:
    check = "--check" in argv
    names = [a for a in argv if not a.startswith("--")] or list(SCENES)
    oracle = load_oracle(ORACLE)
    with Browser() as browser:
        for name in names:
            spec = SCENES[name]
            ours, program = run_pywebgl(spec.fn, spec.w, spec.h, spec.attrs, spec.composite)
            theirs = browser.run(program, ours.outputs)
            v = compare(ours.outputs, theirs.outputs, spec.tol, spec.frac)
            oracle[name] = {
                "digest": program_digest(program),
                "messages": theirs.messages,
                "outputs": theirs.outputs,
            }
            print(
                f"{name:32s} {'ok' if v.ok else 'DIFF':4s} diffpx={v.differing:5d} "
                f"max={v.max_delta:3d}  {v.text[:400]}"
                + (f"  browser: {theirs.messages}" if theirs.messages else ""),
                flush=True,
            )
    if not check:
        save_oracle(oracle, ORACLE)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
