"""The Khronos suite's shader cases (``khronos_compile_cases``) replayed on the compiler.

* ``conformance2/glsl3``: every pure compile/link case in a WebGL 2 context
  (``max_version=300``), and the compile/link expectations of the rendering cases, whose
  shaders are then run: their fragment shaders write green on success, so four fragments
  fed from the unit quad's vertex outputs must all be (0, 1, 0, 1).
* ``conformance/glsl``: the 1.00 cases in a WebGL 1 context, which must not regress.

The agreement floors are today's figures (``pywebgl/glsl/README.md``); a change that lowers
one fails here, one that raises it should raise the floor.  Skips without ../shared.
"""

from __future__ import annotations

import os
from pathlib import Path

import khronos_compile_cases as kc
import numpy as np
import pytest

ROOT = Path(os.environ.get("PYWEBGL_KHRONOS_SUITE",
                           Path(__file__).resolve().parents[2].parent / "shared" /
                           "khronos-webgl" / "tests"))
if not (ROOT / "conformance2" / "glsl3").is_dir():
    pytest.skip(f"needs the Khronos WebGL suite in ../shared (not found at {ROOT})",
                allow_module_level=True)

# (directory, max_version, rendering cases?) -> (cases, agreeing) measured
FLOORS = {
    ("conformance2/glsl3", 300, False): (47, 47),
    ("conformance2/glsl3", 300, True): (76, 76),
    ("conformance/glsl", 100, False): (229, 228),
    ("conformance/glsl", 100, True): (49, 49),
}
# known disagreements, each with its reason
KNOWN = {
    # Chromium fails this page too (conformance/expectations/chromium-1.0.4.jsonl): ANGLE
    # reserves "__" in identifiers, as GLSL ES 1.00 section 3.8 says
    "conformance/glsl/misc/shader-with-double-underscore.html#0",
}


@pytest.mark.parametrize("key", list(FLOORS), ids=lambda k: f"{k[0]}-{k[1]}-"
                         f"{'render' if k[2] else 'compile'}")
def test_agreement_does_not_drop(key: tuple[str, int, bool]) -> None:
    sub, version, rendering = key
    cases = kc.load(ROOT, sub, rendering)
    results = {c.id: kc.judge(c, version) for c in cases}
    bad = {cid: why for cid, (ok, why) in results.items() if not ok}
    total, floor = FLOORS[key]
    assert len(cases) == total, "the suite's case count changed: re-measure FLOORS"
    unexpected = {cid: why for cid, why in bad.items() if cid not in KNOWN}
    assert unexpected == {}
    assert len(cases) - len(bad) >= floor


def _run_green(case: kc.Case) -> np.ndarray:
    """The fragment colours of a rendering case on four fragments of the unit quad."""
    from pywebgl.glsl import compile_shader, link_program

    v = compile_shader(case.vs, "vertex", max_version=300)
    f = compile_shader(case.fs, "fragment", max_version=300)
    linked = link_program(v, f, {"vPosition": 0, "texCoord0": 1})
    assert linked.ok, linked.info_log
    exe = linked.executable
    quad = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [-1, 1, 0, 1], [1, 1, 0, 1]], np.float32)
    tex = np.array([[0, 0, 0, 1], [1, 0, 0, 1], [0, 1, 0, 1], [1, 1, 0, 1]], np.float32)
    out = exe.run_vertex({0: quad, 1: tex}, {}, {}, 4)
    coord = np.array([[0.5, 0.5, 0.5, 1], [31.5, 0.5, 0.5, 1], [0.5, 31.5, 0.5, 1],
                      [31.5, 31.5, 0.5, 1]], np.float32)
    frag = exe.run_fragment(out.varyings, coord, np.ones(4, bool), None, {}, {}, False)
    return np.clip(frag.color, 0.0, 1.0)  # what a normalized colour buffer stores


RENDER_CASES = [c for c in kc.load(ROOT, "conformance2/glsl3", rendering=True)
                if c.id not in KNOWN and c.vs_success and c.fs_success and c.link_success
                and not c.sets_uniforms]


@pytest.mark.parametrize("case", RENDER_CASES, ids=lambda c: c.id)
def test_rendering_case_writes_green(case: kc.Case) -> None:
    colors = _run_green(case)
    np.testing.assert_allclose(colors, np.tile([0.0, 1.0, 0.0, 1.0], (4, 1)), atol=1 / 255,
                               err_msg=case.message)
