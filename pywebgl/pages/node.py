"""Running the page runtime (``node node/bin/pywebgl-page.js --jobs FILE``).

``node`` is looked up on ``PATH`` (or ``PYWEBGL_NODE``); the ``node/`` folder is the one
beside the ``pywebgl`` package in a source checkout (or ``PYWEBGL_NODE_DIR``) and must have
its ``node_modules`` (``cd node && npm ci``).  :func:`run_jobs` writes the jobs file, starts
Node with its stderr passed through (the pages' console output, alerts and errors) and yields
the events it prints on stdout, one JSON object a line:

    {"event": "capture", "job": i, "tag": T, "file": PATH, "clock_ms": MS, "width": W, "height": H}
    {"event": "error", "job": i, "message": TEXT}       # page failed to load / scenario failed
    {"event": "done", "job": i, "page_errors": [TEXT, ...]}
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

__all__ = [
    "FORCED_ATTRIBUTES",
    "NodeSetupError",
    "PageJob",
    "find_node",
    "node_environment",
    "node_package_dir",
    "run_jobs",
]

RUNNER = Path("bin") / "pywebgl-page.js"
#: The reference harness's determinism (FORMAT.md): what every page run here starts from.
CLOCK_EPOCH_MS = 1_000_000
RNG_SEED = 1
FORCED_ATTRIBUTES: dict[str, Any] = {"preserveDrawingBuffer": True, "antialias": False}


class NodeSetupError(RuntimeError):
    """Node or the node/ folder is missing; the message says what to run."""


@dataclass
class PageJob:
    page: Path
    actions: list[dict[str, Any]]
    files: dict[str, str] = field(default_factory=dict)  # capture tag -> file name
    name: str = ""


def node_package_dir() -> Path:
    """The ``node/`` folder holding the page runtime (checked: runner and node_modules)."""
    env = os.environ.get("PYWEBGL_NODE_DIR")
    folder = Path(env) if env else Path(__file__).resolve().parent.parent.parent / "node"
    if not (folder / RUNNER).is_file():
        raise NodeSetupError(
            f"the page runtime is not at {folder} (it ships in the source checkout's node/ "
            "folder; set PYWEBGL_NODE_DIR to use another)"
        )
    if not (folder / "node_modules" / "jsdom").is_dir():
        raise NodeSetupError(f"node/node_modules is missing: run `cd {folder} && npm ci`")
    return folder


def find_node() -> str:
    wanted = os.environ.get("PYWEBGL_NODE") or "node"
    node = shutil.which(wanted)
    if not node:
        raise NodeSetupError(
            f"Node.js ({wanted!r}, version 20+) is not on PATH: install Node.js to run pages"
        )
    return node


def node_environment() -> dict[str, str]:
    """The environment for the page runtime: its bridge child (``python3 -m pywebgl.bridge``)
    must import this very pywebgl, with this interpreter."""
    env = dict(os.environ)
    root = str(Path(__file__).resolve().parent.parent.parent)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (root, env.get("PYTHONPATH")) if p)
    env.setdefault("PYWEBGL_PYTHON", sys.executable)
    return env


def run_jobs(
    jobs: list[PageJob],
    out_dir: Path,
    *,
    clock_epoch_ms: int = CLOCK_EPOCH_MS,
    rng_seed: int = RNG_SEED,
    context_attributes: dict[str, Any] | None = None,
    size: tuple[int, int] | None = None,
) -> Iterator[dict[str, Any]]:
    """Run ``jobs`` in one Node process (one fresh page each); yield its events as they come."""
    folder = node_package_dir()
    node = find_node()
    spec = {
        "out": str(out_dir),
        "epoch_ms": clock_epoch_ms,
        "seed": rng_seed,
        "forced_attributes": context_attributes
        if context_attributes is not None
        else FORCED_ATTRIBUTES,
        "size": list(size) if size else None,
        "jobs": [
            {"page": str(j.page), "actions": j.actions, "files": j.files, "name": j.name}
            for j in jobs
        ],
    }
    env = node_environment()
    with tempfile.TemporaryDirectory(prefix="pywebgl-pages-") as tmp:
        jobs_file = Path(tmp) / "jobs.json"
        jobs_file.write_text(json.dumps(spec), encoding="utf-8")
        proc = subprocess.Popen(
            [node, str(folder / RUNNER), "--jobs", str(jobs_file)],
            stdout=subprocess.PIPE, stderr=None, stdin=subprocess.DEVNULL, env=env, text=True,
        )  # fmt: skip
        assert proc.stdout is not None
        try:
            for line in proc.stdout:
                line = line.strip()
                if not line:
                    continue
                try:
                    event = json.loads(line)
                except json.JSONDecodeError:
                    print(line, file=sys.stderr)  # not ours: pass it on
                    continue
                if isinstance(event, dict) and "event" in event:
                    yield event
        finally:
            proc.stdout.close()
            status = proc.wait()
        if status not in (0, 1):
            raise NodeSetupError(f"the page runtime (node) exited with status {status}")
