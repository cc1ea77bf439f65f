"""dEQP's GLES3 shader library (``deqp/data/gles3/shaders/*.test``, read by
``deqp_shader_cases``): every case's COMPILE_STATUS/LINK_STATUS expectation, and the values
of the cases that give them (inputs fed as attributes, outputs compared with ``ref_``
uniforms by dEQP's generated shaders: the shaders run and must report a match).

The whole library is 5694 cases (4241 with values) and takes most of a minute each way, so
the default run takes every ``SAMPLE``-th case (a fixed spread over all files);
``PYWEBGL_DEQP_ALL=1`` runs them all.  All compile/link expectations and all but ``KNOWN``
value cases agree today (pywebgl/glsl/README.md).  Skips without ../shared.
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


KNOWN = {
    # __LINE__ inside a macro's replacement list, expanded for an invocation spanning lines:
    # dEQP expects the line of the invocation's end; the shared 1.00/3.00 preprocessor gives
    # the line where the invocation starts
    "preprocessor.predefined_macros.line_2.vertex",
    "preprocessor.predefined_macros.line_2.fragment",
}
VALUE_CASES = [c for c in CASES if dq.runnable(c)]


def test_value_cases_were_read() -> None:
    assert len(VALUE_CASES) == 4241


@pytest.mark.parametrize("case", VALUE_CASES[::SAMPLE], ids=lambda c: c.id)
def test_case_computes_the_expected_values(case: dq.DeqpCase) -> None:
    ok, why = dq.run_values(case)
    if case.id in KNOWN:
        assert not ok, "a known difference is fixed: drop it from KNOWN"
        return
    assert ok, f"{why}\n--- vertex\n{case.vs}\n--- fragment\n{case.fs}"
