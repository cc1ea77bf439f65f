"""The texture extensions against Chromium (ANGLE on SwiftShader): each scene of
``texture_format_scenes.py`` runs on pywebgl and is compared with the browser's outputs
stored in ``data/texture_formats_chromium.npz`` (exact, or within the scene's tolerance);
its GL errors must equal the browser's.  Re-record after changing a scene:
``python3 -m tests.extensions.texture_format_scenes [NAME ...]``."""

from __future__ import annotations

import numpy as np
import pytest

from tests.differential.compare import compare, program_digest
from tests.differential.harness import run_pywebgl
from tests.extensions.texture_format_scenes import ATTRS, SCENES, load_oracle

ORACLE = load_oracle()


@pytest.mark.parametrize("name", list(SCENES))
def test_scene_matches_chromium(name: str) -> None:
    spec = SCENES[name]
    entry = ORACLE.get(name)
    assert entry is not None, f"no oracle: python3 -m tests.extensions.texture_format_scenes {name}"
    ours, program = run_pywebgl(spec.fn, spec.w, spec.h, ATTRS)
    assert program_digest(program) == entry["digest"], f"{name} changed since it was recorded"
    assert not entry["messages"], f"the browser reported: {entry['messages']}"
    verdict = compare(ours.outputs, entry["outputs"], spec.tol, 0.0)
    assert verdict.ok, f"{name} ({spec.note}): {verdict.text}"


def test_the_oracle_holds_drawn_pixels() -> None:
    """Guard against a vacuous oracle: the drawn scenes' final reads are not blank."""
    for name in SCENES:
        final = ORACLE[name]["outputs"][-1]
        if name != "texture_extension_errors":
            assert len(np.unique(final.reshape(-1, 4), axis=0)) > 2, name
    errors = [int(a[0]) for a in ORACLE["texture_extension_errors"]["outputs"][:-1]]
    assert len(set(errors)) >= 3  # NO_ERROR, INVALID_ENUM, INVALID_VALUE, INVALID_OPERATION


def _render(name: str, compiled: bool) -> np.ndarray:
    from pywebgl import Canvas
    from pywebgl.pipeline.software_renderer import SoftwareRenderer

    spec = SCENES[name]
    canvas = Canvas(spec.w, spec.h)
    gl = canvas.getContext("webgl", dict(ATTRS), renderer=SoftwareRenderer(compiled=compiled))
    spec.fn(gl)
    return gl.readPixels(0, 0, spec.w, spec.h, gl.RGBA, gl.UNSIGNED_BYTE)


@pytest.mark.parametrize("name", [n for n in SCENES if n != "texture_extension_errors"])
def test_compiled_path_is_byte_identical(name: str) -> None:
    """With the Numba kernels on, draws sampling the new storages / wrap mode / anisotropy
    give the same bytes: their filtering is routed to the NumPy sampler."""
    pytest.importorskip("numba", reason="the compiled path needs Numba (pip install '.[fast]')")
    np.testing.assert_array_equal(_render(name, True), _render(name, False))
