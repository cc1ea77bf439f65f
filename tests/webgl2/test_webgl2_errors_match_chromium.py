"""The GL errors of the WebGL 2 entry points (buffers and their binding rule, indexed
bindings, integer attributes, vertex arrays, draw buffers, clearBuffer*, samplers, queries,
syncs, read/draw framebuffers, multisample renderbuffers, invalidation) against Chromium's
WebGL 2: every ``getError()`` of ``chromium_errors.py``'s call sequences, stored in
``data/webgl2_errors_chromium.npz``."""

from __future__ import annotations

import numpy as np
import pytest

from tests.differential.compare import program_digest

from .chromium_errors import SCENES, load
from .chromium_scenes import run_pywebgl

ORACLE = load()


@pytest.mark.parametrize("name", list(SCENES))
def test_errors_match_chromium(name):
    entry = ORACLE.get(name)
    assert entry is not None, "no oracle: python3 -m tests.webgl2.chromium_errors"
    ours, program = run_pywebgl(SCENES[name])
    assert program_digest(program) == entry["digest"], "sequence changed since it was recorded"
    assert not entry["messages"], entry["messages"]
    calls = [c[0] for i, c in enumerate(program["cmds"][:-1])
             if program["cmds"][i + 1][0] == "getError"]
    ours_errors = [int(o[0]) for o in ours.outputs if o.ndim == 1]
    theirs = [int(o[0]) for o in entry["outputs"] if o.ndim == 1]
    assert len(ours_errors) == len(theirs)
    wrong = [(i, calls[i] if i < len(calls) else "?", hex(a), hex(b))
             for i, (a, b) in enumerate(zip(ours_errors, theirs, strict=True)) if a != b]
    assert wrong == []


@pytest.mark.parametrize("name", list(SCENES))
def test_sequences_exercise_every_error_kind(name):
    errors = {int(o[0]) for o in ORACLE[name]["outputs"] if o.ndim == 1}
    assert 0 in errors and len(errors - {0}) >= 2, errors
    assert all(o.dtype == np.int64 for o in ORACLE[name]["outputs"] if o.ndim == 1)
