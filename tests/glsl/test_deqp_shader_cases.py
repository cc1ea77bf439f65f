"""dEQP's GLES3 shader library (``deqp/data/gles3/shaders/*.test``, read by
``deqp_shader_cases``): every case's COMPILE_STATUS/LINK_STATUS expectation.

The whole library is 5694 cases and takes most of a minute, so the default run takes every
``SAMPLE``-th case (a fixed spread over all files); ``PYWEBGL_DEQP_ALL=1`` runs them all.
All of them agree today (pywebgl/glsl/README.md).  Skips without ../shared.
"""

from __future__ import annotations

import os
from pathlib import Path

import deqp_shader_cases as dq
import pytest

ROOT = Path(os.environ.get("PYWEBGL_KHRONOS_SUITE",
                           Path(__file__).resolve().parents[2].parent / "shared" /
                           "khronos-webgl" / "tests")) / "deqp" / "data" / "gles3" / "shaders"
if not ROOT.is_dir():
    pytest.skip(f"needs the Khronos WebGL suite in ../shared (not found at {ROOT})",
                allow_module_level=True)

SAMPLE = 1 if os.environ.get("PYWEBGL_DEQP_ALL") else 20
CASES = dq.load(ROOT)


def test_the_library_was_read() -> None:
    assert len(CASES) == 5694
    assert {c.expect for c in CASES} == {"pass", "compile_fail", "link_fail",
                                         "compile_or_link_fail", "build_successful"}


@pytest.mark.parametrize("case", CASES[::SAMPLE], ids=lambda c: c.id)
def test_case_compiles_and_links_as_expected(case: dq.DeqpCase) -> None:
    ok, why = dq.judge(case)
    assert ok, f"expected {case.expect}: {why}\n--- vertex\n{case.vs}\n--- fragment\n{case.fs}"
