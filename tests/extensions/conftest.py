"""``path``: every pixel test of the extensions runs on each renderer path (drawing.PATHS);
the compiled one is skipped without Numba."""

from __future__ import annotations

import pytest

from tests.extensions.drawing import PATHS


@pytest.fixture(params=PATHS)
def path(request: pytest.FixtureRequest) -> str:
    if request.param == "compiled":
        from pywebgl.pipeline import compiled

        if not compiled.available():
            pytest.skip("the compiled path needs Numba (pip install '.[fast]')")
    return request.param
