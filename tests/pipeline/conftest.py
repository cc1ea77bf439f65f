"""Pipeline tests build DrawCall/RenderTarget snapshots directly with fake Executables
(``fakes.py``); they need neither the API layer nor the GLSL compiler.

While the API layer is being written, ``import pywebgl`` (whose ``__init__`` imports the
context) may fail; the pipeline never imports the API layer, so the tests then load the
package without running its ``__init__``.
"""

from __future__ import annotations

import sys
import types
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

try:
    import pywebgl  # noqa: F401
except Exception:  # pragma: no cover - only while another layer is broken
    for name in [k for k in sys.modules if k == "pywebgl" or k.startswith("pywebgl.")]:
        del sys.modules[name]
    pkg = types.ModuleType("pywebgl")
    pkg.__path__ = [str(HERE.parent.parent / "pywebgl")]
    sys.modules["pywebgl"] = pkg


# Every pipeline test runs on both paths of the renderer when Numba is there: the compiled
# kernels (what `.[test]` installs) and the NumPy code (what a user without Numba runs, and
# the kernels' oracle).  test_compiled*.py compare the two paths themselves.
def _numba_usable() -> bool:
    try:
        from pywebgl.pipeline import compiled

        return compiled.available()
    except Exception:  # pragma: no cover
        return False


def pytest_generate_tests(metafunc):
    if "renderer_path" in metafunc.fixturenames and not metafunc.module.__name__.startswith(
        "test_compiled"
    ):
        if _numba_usable():
            metafunc.parametrize("renderer_path", ["compiled", "numpy"], indirect=True)


@pytest.fixture(autouse=True)
def renderer_path(request, monkeypatch):
    """The renderer path of the test (``SoftwareRenderer()``'s default follows it)."""
    mode = getattr(request, "param", None)
    if mode == "numpy":
        from pywebgl.pipeline import compiled

        monkeypatch.setitem(compiled._STATE, "tried", True)
        monkeypatch.setitem(compiled._STATE, "ok", False)
    return mode
