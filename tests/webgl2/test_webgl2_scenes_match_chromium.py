"""WebGL 2 scenes against Chromium's WebGL 2 (ANGLE on SwiftShader): the scenes of
``chromium_scenes.py`` on pywebgl, both renderer paths, against the browser's outputs stored
in ``data/webgl2_scenes_chromium.npz`` (every readPixels, every getError, the final frame).
``PYWEBGL_BROWSER_DIFF=1`` also replays them in the live browser (/usr/bin/chromium)."""

from __future__ import annotations

import numpy as np
import pytest

from tests.differential.compare import assert_run_matches_oracle
from tests.differential.harness import Browser, skip_unless_live_browser
from tests.extensions.instanced_drawing import PATHS

from .chromium_scenes import SCENES, load, run_pywebgl

ORACLE = load()
# getError answers each scene's recording makes, in order (a scene that stops failing or
# starts failing somewhere else changes them)
EXPECTED_ERRORS = {
    "instancing_and_vertex_arrays": [0, 0, 0x0501, 0],
    "samplers_and_npot": [0, 0],
    "clear_buffers": [0x0502, 0x0501, 0],
    "blits": [0x0502, 0x0501, 0x0500, 0],
    "multisample_resolve": [0, 0x0502],
    "uniforms": [0, 0, 0x0502, 0x0502, 0x0501, 0, 0, 0],
    "sized_textures": [0] * 14 + [0x0502, 0, 0x0502, 0],
    "pack_parameters": [0, 0x0502, 0x0502, 0x0502, 0x0500, 0],
    # the last: the replayed buffers are still bound for transform feedback
    "transform_feedback": [0, 0x0502, 0x0502, 0, 0x0502, 0, 0, 0x0502, 0],
    "primitive_restart": [0, 0, 0, 0],
    "drawing_buffer_storage": [0, 0x0500, 0x0501, 0x0501, 0],
    "texture_level_range": [0],
    # the flat draws, then uniform blocks: no buffers, a range too small, a good one; a uint
    # output into the RGBA8 drawing buffer
    "flat_varyings_and_uniform_blocks": [0, 0x0502, 0x0502, 0, 0x0502],
}


@pytest.mark.parametrize("compiled", PATHS)
@pytest.mark.parametrize("name", list(SCENES))
def test_scene_matches_chromium(name, compiled):
    scene = SCENES[name]
    ours, program = run_pywebgl(scene, compiled)
    assert_run_matches_oracle(name, ours.outputs, program, ORACLE.get(name),
                              "python3 -m tests.webgl2.chromium_scenes", scene.tol, 0.0, scene.note)


@pytest.mark.parametrize("name", list(SCENES))
def test_oracle_holds_drawn_frames_and_the_expected_errors(name):
    outputs = ORACLE[name]["outputs"]
    frames = [o for o in outputs if o.ndim == 3]
    assert frames and max(len(np.unique(f.reshape(-1, 4), axis=0)) for f in frames) >= 2
    errors = [int(o[0]) for o in outputs if o.dtype == np.int64 and o.ndim == 1]
    statuses = [e for e in errors if e == 0x8CD5]  # checkFramebufferStatus answers
    assert [e for e in errors if e != 0x8CD5] == EXPECTED_ERRORS[name]
    assert all(s == 0x8CD5 for s in statuses)


@pytest.mark.parametrize("name", list(SCENES))
def test_oracle_reproduces_in_browser(name):
    skip_unless_live_browser()

    ours, program = run_pywebgl(SCENES[name])
    with Browser() as browser:
        theirs = browser.run(program, ours.outputs)
    for a, b in zip(theirs.outputs, ORACLE[name]["outputs"], strict=True):
        np.testing.assert_array_equal(a, b)
