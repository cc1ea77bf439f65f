"""The fixed-function extensions against Chromium (ANGLE on SwiftShader): the scenes of
``fixed_function_scenes.py`` on pywebgl, compared with Chromium's outputs stored in
``data/fixed_function_oracle.npz`` under each scene's rule, and each scene's bytes equal on
every renderer path (compiled kernels, NumPy resolve-first, NumPy layered).

Live re-check (opt-in, ``PYWEBGL_BROWSER_DIFF=1``, needs /usr/bin/chromium and Playwright's
Python package): the stored oracle is still what the browser draws.  Re-record after changing
a scene: ``python3 -m tests.extensions.record_fixed_function [NAME ...]``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from pywebgl import Canvas
from tests.differential.compare import assert_matches_oracle, load_oracle, scene_params
from tests.differential.harness import live_browser_session
from tests.extensions.drawing import renderer
from tests.extensions.fixed_function_scenes import SCENES
from tests.extensions.record_fixed_function import ORACLE as ORACLE_PATH

ORACLE = load_oracle(ORACLE_PATH)
RERECORD = "python3 -m tests.extensions.record_fixed_function"


@pytest.mark.parametrize("name", scene_params(SCENES))
def test_scene_matches_chromium(name: str) -> None:
    assert_matches_oracle(name, SCENES[name], ORACLE.get(name), RERECORD)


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


live_browser = pytest.fixture(scope="module", name="live_browser")(live_browser_session)


@pytest.mark.parametrize("name", list(SCENES))
def test_oracle_reproduces_in_browser(live_browser: Any, name: str) -> None:
    live_browser.reproduce(name, SCENES[name], ORACLE[name]["outputs"])
