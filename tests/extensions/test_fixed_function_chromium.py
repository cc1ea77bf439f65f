"""The fixed-function extensions against Chromium (ANGLE on SwiftShader): the scenes of
``fixed_function_scenes.py`` on pywebgl, compared with Chromium's outputs stored in
``data/fixed_function_oracle.npz`` under each scene's rule, and each scene's bytes equal on
every renderer path (compiled kernels, NumPy resolve-first, NumPy layered).

Live re-check (opt-in, ``PYWEBGL_BROWSER_DIFF=1``, needs /usr/bin/chromium and Playwright's
Python package): the stored oracle is still what the browser draws.  Re-record after changing
a scene: ``python3 -m tests.extensions.record_fixed_function [NAME ...]``.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pywebgl import Canvas
from tests.differential.compare import compare, load_oracle, program_digest
from tests.differential.harness import CHROMIUM, run_pywebgl
from tests.extensions.drawing import renderer
from tests.extensions.fixed_function_scenes import SCENES
from tests.extensions.record_fixed_function import ORACLE as ORACLE_PATH

ORACLE = load_oracle(ORACLE_PATH)


def _params() -> list[Any]:
    out = []
    for name, spec in SCENES.items():
        marks = [pytest.mark.xfail(strict=True, reason=spec.xfail)] if spec.xfail else []
        out.append(pytest.param(name, marks=marks, id=name))
    return out


@pytest.mark.parametrize("name", _params())
def test_scene_matches_chromium(name: str) -> None:
    spec = SCENES[name]
    entry = ORACLE.get(name)
    assert entry is not None, f"no oracle: python3 -m tests.extensions.record_fixed_function {name}"
    ours, program = run_pywebgl(spec.fn, spec.w, spec.h, spec.attrs, spec.composite)
    assert program_digest(program) == entry["digest"], (
        f"scene {name} changed since its oracle was recorded: "
        f"python3 -m tests.extensions.record_fixed_function {name}"
    )
    assert not entry["messages"], f"the browser reported: {entry['messages']}"
    verdict = compare(ours.outputs, entry["outputs"], spec.tol, spec.frac)
    assert verdict.ok, f"{name} ({spec.note}): {verdict.text}"


def test_oracle_holds_drawn_images() -> None:
    """Guard against a vacuous oracle: every stored capture has several colours."""
    assert sorted(ORACLE) == sorted(SCENES)
    for name in SCENES:
        final = ORACLE[name]["outputs"][-1]
        assert len(np.unique(final.reshape(-1, 4), axis=0)) > 2, name


@pytest.mark.parametrize("other", ["compiled", "layered"])
@pytest.mark.parametrize("name", list(SCENES))
def test_scene_is_identical_on_every_renderer_path(other: str, name: str) -> None:
    """The NumPy resolve-first path against the compiled kernels and the layered path."""
    if other == "compiled":
        from pywebgl.pipeline import compiled

        if not compiled.available():
            pytest.skip("the compiled path needs Numba (pip install '.[fast]')")
    spec = SCENES[name]
    results = []
    for p in ("numpy", other):
        gl = Canvas(spec.w, spec.h).getContext("webgl", dict(spec.attrs), renderer=renderer(p))
        spec.fn(gl)
        assert gl.getError() == gl.NO_ERROR
        results.append(gl.readPixels(0, 0, spec.w, spec.h, gl.RGBA, gl.UNSIGNED_BYTE))
    assert np.array_equal(*results)


@pytest.fixture(scope="module")
def live_browser() -> Any:
    if os.environ.get("PYWEBGL_BROWSER_DIFF") != "1":
        pytest.skip("live browser check is opt-in: set PYWEBGL_BROWSER_DIFF=1")
    if not Path(CHROMIUM).exists():
        pytest.skip(f"needs chromium at {CHROMIUM}")
    pytest.importorskip("playwright.sync_api")
    from tests.differential.harness import Browser

    with Browser() as browser:
        yield browser


@pytest.mark.parametrize("name", list(SCENES))
def test_oracle_reproduces_in_browser(live_browser: Any, name: str) -> None:
    spec = SCENES[name]
    ours, program = run_pywebgl(spec.fn, spec.w, spec.h, spec.attrs, spec.composite)
    theirs = live_browser.run(program, ours.outputs)
    stored = ORACLE[name]["outputs"]
    assert len(theirs.outputs) == len(stored)
    for i, (a, b) in enumerate(zip(theirs.outputs, stored, strict=True)):
        assert np.array_equal(a, b), f"{name}: browser output {i} changed; re-record"
