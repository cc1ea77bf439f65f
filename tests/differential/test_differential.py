"""Differential tests: pywebgl's pixels against Chromium's WebGL (ANGLE on SwiftShader, the
implementation that made ../shared/reference) on the same calls.

Default (fast, no browser): each scene of ``scenes.py`` runs on pywebgl and is compared with
the browser's outputs recorded in ``data/oracle.npz`` under the scene's tolerance.  Scenes
where pywebgl is known to differ are strict xfails whose reason names the cause.

Live (opt-in, ``PYWEBGL_BROWSER_DIFF=1``, needs /usr/bin/chromium and Playwright's Python
package): ``test_oracle_reproduces_in_browser`` replays every scene in Chromium and checks the
stored oracle is still exactly what the browser draws.  Re-record after changing a scene:
``python3 -m tests.differential.record [NAME ...]`` (prints the agreement table).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from .compare import assert_matches_oracle, load_oracle, scene_params
from .harness import live_browser_session
from .scenes import SCENES

ORACLE = load_oracle()
RERECORD = "python3 -m tests.differential.record"


@pytest.mark.parametrize("name", scene_params(SCENES))
def test_scene_matches_chromium(name: str) -> None:
    assert_matches_oracle(name, SCENES[name], ORACLE.get(name), RERECORD)


def test_every_scene_has_an_oracle() -> None:
    assert sorted(SCENES) == sorted(n for n in ORACLE if n in SCENES), sorted(
        set(SCENES) - set(ORACLE)
    )


def test_harness_outputs_are_real_renders() -> None:
    """Guard against a vacuous oracle: the stored captures hold drawn pixels, not blanks."""
    drawn = 0
    for name in SCENES:
        final = ORACLE[name]["outputs"][-1]
        if final.ndim == 3 and len(np.unique(final.reshape(-1, 4), axis=0)) > 2:
            drawn += 1
    assert drawn >= len(SCENES) * 0.8


live_browser = pytest.fixture(scope="module", name="live_browser")(live_browser_session)


@pytest.mark.parametrize("name", list(SCENES))
def test_oracle_reproduces_in_browser(live_browser: Any, name: str) -> None:
    live_browser.reproduce(name, SCENES[name], ORACLE[name]["outputs"])
