"""Instanced draws, vertex array objects and multi-draw against Chromium (ANGLE on
SwiftShader): the scenes of ``chromium_vertex_arrays.py`` on pywebgl, both renderer paths,
against the browser's outputs stored in ``data/vertex_arrays_chromium.npz`` (every readPixels,
every getError, the final frame).  All three scenes are identical to Chromium's pixels.
``PYWEBGL_BROWSER_DIFF=1`` also replays them in the live browser (/usr/bin/chromium)."""

from __future__ import annotations

import numpy as np
import pytest

from tests.differential.compare import assert_run_matches_oracle
from tests.differential.harness import Browser, skip_unless_live_browser

from .chromium_vertex_arrays import EXTENSION_SHIM_JS, SCENES, load, run_pywebgl
from .instanced_drawing import PATHS

ORACLE = load()


@pytest.mark.parametrize("compiled", PATHS)
@pytest.mark.parametrize("name", list(SCENES))
def test_scene_matches_chromium(name, compiled):
    scene = SCENES[name]
    ours, program = run_pywebgl(scene, compiled)
    assert_run_matches_oracle(name, ours.outputs, program, ORACLE.get(name),
                              "python3 -m tests.extensions.chromium_vertex_arrays", scene.tol, 0.0, scene.note)


def test_oracle_holds_drawn_frames():
    for name in SCENES:
        frames = [o for o in ORACLE[name]["outputs"] if o.ndim == 3]
        assert len(frames) >= 3
        colours = [len(np.unique(f.reshape(-1, 4), axis=0)) for f in frames]
        assert min(colours) >= 2 and max(colours) > 8, (name, colours)  # nothing blank
        errors = [int(o[0]) for o in ORACLE[name]["outputs"] if o.dtype == np.int64]
        assert errors and all(e == 0 for e in errors), (name, errors)


@pytest.mark.parametrize("name", list(SCENES))
def test_oracle_reproduces_in_browser(name):
    skip_unless_live_browser()

    ours, program = run_pywebgl(SCENES[name])
    with Browser() as browser:
        browser.page.add_script_tag(content=EXTENSION_SHIM_JS)
        theirs = browser.run(program, ours.outputs)
    for a, b in zip(theirs.outputs, ORACLE[name]["outputs"], strict=True):
        np.testing.assert_array_equal(a, b)
