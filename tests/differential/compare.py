"""Comparison of one scene's outputs, and the oracle store (tests/differential/data)."""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from .scenes import Spec

DATA = Path(__file__).resolve().parent / "data"
ORACLE = DATA / "oracle.npz"


@dataclass
class Verdict:
    ok: bool
    text: str
    differing: int = 0
    max_delta: int = 0


def program_digest(program: dict) -> str:
    """Hash of a recorded program, without the attribute-location pins (those come from
    pywebgl's linker and must not make the oracle look stale)."""
    cmds = [c for c in program["cmds"] if c[0] != "bindAttribLocation"]
    parts = [program["w"], program["h"], program["attrs"], cmds, program["blobs"]]
    if program.get("composite"):
        parts.append("composite")
    blob = json.dumps(parts)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def compare(ours: list[np.ndarray], theirs: list[np.ndarray], tol: int, frac: float) -> Verdict:
    if len(ours) != len(theirs):
        return Verdict(False, f"{len(ours)} outputs vs {len(theirs)} from the browser")
    notes = []
    ok = True
    total_diff = 0
    total_max = 0
    for i, (a, b) in enumerate(zip(ours, theirs, strict=True)):
        last = i == len(ours) - 1
        if a.shape != b.shape:
            return Verdict(False, f"output {i}: shape {a.shape} vs {b.shape}")
        if a.dtype == np.int64:  # getError / checkFramebufferStatus
            if a[0] != b[0]:
                ok = False
                notes.append(f"output {i}: query {a[0]:#x} vs browser {b[0]:#x}")
            continue
        if a.dtype.kind == "f":  # float readbacks (float attachments): bit patterns, exact
            a, b = a.view(np.int32), np.ascontiguousarray(b, a.dtype).view(np.int32)
            a, b = (a != b).astype(np.int32), np.zeros_like(a)
        d = np.abs(a.astype(np.int32) - b.astype(np.int32))
        if d.ndim == 3:
            per_px = d.max(axis=2)
        else:
            per_px = d
        n_diff = int((per_px > 0).sum())
        n_over = int((per_px > tol).sum())
        mx = int(d.max()) if d.size else 0
        total_diff += n_diff
        total_max = max(total_max, mx)
        allowed = int(frac * per_px.size) if last else 0  # intermediate reads: tol only
        if n_over > allowed:
            ok = False
        if n_diff:
            where = np.argwhere(per_px > (tol if n_over else 0))[:6].tolist()
            notes.append(
                f"output {i}: {n_diff}/{per_px.size} differ, {n_over} > {tol}, "
                f"max {mx}, e.g. at (row,col) {where}"
            )
    return Verdict(ok, "; ".join(notes) or "identical", total_diff, total_max)


def load_oracle(path: Path = ORACLE) -> dict[str, dict]:
    if not path.is_file():
        return {}
    out: dict[str, dict] = {}
    with np.load(path, allow_pickle=False) as z:
        meta = json.loads(str(z["__meta__"]))
        for name, info in meta.items():
            out[name] = {
                "digest": info["digest"],
                "messages": info["messages"],
                "outputs": [z[f"{name}/{i}"] for i in range(info["n"])],
            }
    return out


def save_oracle(entries: dict[str, dict], path: Path = ORACLE) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    arrays = {}
    meta = {}
    for name, e in sorted(entries.items()):
        meta[name] = {"digest": e["digest"], "messages": e["messages"], "n": len(e["outputs"])}
        for i, a in enumerate(e["outputs"]):
            arrays[f"{name}/{i}"] = a
    np.savez_compressed(path, __meta__=np.array(json.dumps(meta)), **arrays)


def scene_params(scenes: dict[str, Spec]) -> list[Any]:
    """pytest params, one per scene; a scene with an ``xfail`` reason is a strict xfail."""
    import pytest

    out = []
    for name, spec in scenes.items():
        marks = [pytest.mark.xfail(strict=True, reason=spec.xfail)] if spec.xfail else []
        out.append(pytest.param(name, marks=marks, id=name))
    return out


def assert_matches_oracle(name: str, spec: Spec, entry: dict | None, rerecord: str) -> None:
    """Run scene ``spec`` on pywebgl and hold its outputs against its stored oracle ``entry``
    under the scene's rule; ``rerecord`` is the command that re-records the oracle."""
    from .harness import run_pywebgl

    assert entry is not None, f"no oracle for {name}: run {rerecord} {name}"
    ours, program = run_pywebgl(spec.fn, spec.w, spec.h, spec.attrs, spec.composite)
    assert_run_matches_oracle(name, ours.outputs, program, entry, rerecord,
                              spec.tol, spec.frac, spec.note)


def assert_run_matches_oracle(name: str, outputs: list[np.ndarray], program: dict,
                              entry: dict | None, rerecord: str, tol: int, frac: float,
                              note: str) -> None:
    """pywebgl's ``outputs`` of the recorded ``program`` against the oracle ``entry``: within
    ``tol`` per channel on all but ``frac`` of the pixels (``compare``)."""
    assert entry is not None, f"no oracle for {name}: run {rerecord} {name}"
    # the recorded call stream must be the one the oracle was made from (guards stale data)
    assert program_digest(program) == entry["digest"], (
        f"scene {name} changed since its oracle was recorded: {rerecord} {name}"
    )
    assert not entry["messages"], f"the browser reported: {entry['messages']}"
    verdict = compare(outputs, entry["outputs"], tol, frac)
    assert verdict.ok, f"{name} ({note}): {verdict.text}"


def load_pixels(path: Path) -> dict[int, np.ndarray]:
    """Recorded browser pixels per texture format (keys stored as hex strings)."""
    with np.load(path) as z:
        return {int(k, 16): z[k] for k in z.files}


def save_pixels(pixels: dict[int, np.ndarray], path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, **{hex(k): v for k, v in pixels.items()})
    print(f"recorded {len(pixels)} formats into {path}")
