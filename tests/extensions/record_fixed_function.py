"""Record (or re-check) the Chromium oracle of the fixed-function extension scenes.

    python3 -m tests.extensions.record_fixed_function            # every scene, save
    python3 -m tests.extensions.record_fixed_function NAME ...   # only these (others kept)
    python3 -m tests.extensions.record_fixed_function --check    # compare only
"""

from __future__ import annotations

import sys
from pathlib import Path

from tests.differential.record import record_scenes
from tests.extensions.fixed_function_scenes import SCENES

ORACLE = Path(__file__).resolve().parent / "data" / "fixed_function_oracle.npz"


def main(argv: list[str]) -> int:
    return record_scenes(SCENES, argv, ORACLE)


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
