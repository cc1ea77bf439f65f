"""A page kept open and driven one action at a time (``node bin/pywebgl-page.js --session``).

:class:`PageSession` loads a page in the page runtime with the determinism ``pywebgl js`` gives
it (fake clock from 1,000,000 ms, mulberry32 seed 1, the forced context attributes), then runs
FORMAT.md actions as they are asked for: ``run(action)`` and ``capture()``, which returns the
drawing buffer as ``pywebgl js`` would write it to a PNG (uint8 (h, w, 4) RGBA, rows top-down).
The same page under the same actions gives the same pixels as ``pywebgl js --scenario``: both
run ``node/lib/page/page.js`` (``session.js`` answers one request a line).

A page that fails to load, an action the page runtime refuses and a runtime that dies all
raise :class:`PageSessionError` with the runtime's message.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from pywebgl.pages.node import (
    CLOCK_EPOCH_MS,
    FORCED_ATTRIBUTES,
    RNG_SEED,
    RUNNER,
    find_node,
    node_environment,
    node_package_dir,
)

__all__ = ["PageSession", "PageSessionError"]


class PageSessionError(RuntimeError):
    """The page did not load, an action failed, or the page runtime stopped."""


class PageSession:
    def __init__(self, page: Path, *, size: tuple[int, int] | None = None) -> None:
        folder = node_package_dir()
        node = find_node()
        self._tmp = Path(tempfile.mkdtemp(prefix="pywebgl-page-session-"))
        spec = {
            "page": str(Path(page).resolve()),
            "epoch_ms": CLOCK_EPOCH_MS,
            "seed": RNG_SEED,
            "forced_attributes": FORCED_ATTRIBUTES,
            "size": list(size) if size else None,
        }
        spec_file = self._tmp / "session.json"
        spec_file.write_text(json.dumps(spec), encoding="utf-8")
        self._capture_file = self._tmp / "capture.rgba"
        self._proc: subprocess.Popen[str] | None = subprocess.Popen(
            [node, str(folder / RUNNER), "--session", str(spec_file)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=None,
            env=node_environment(), text=True,
        )  # fmt: skip
        try:
            ready = self._answer()
        except PageSessionError:
            self.close()
            raise
        #: script errors and failed loads the page reported while loading
        self.page_errors: list[str] = list(ready.get("page_errors") or [])

    def _answer(self) -> dict[str, Any]:
        proc = self._proc
        if proc is None:
            raise PageSessionError("the page session is closed")
        assert proc.stdout is not None
        for line in proc.stdout:
            try:
                event = json.loads(line)
            except json.JSONDecodeError:
                if line.strip():
                    print(line.rstrip("\n"), file=sys.stderr)  # not ours: pass it on
                continue
            if not isinstance(event, dict) or "event" not in event:
                continue
            if event["event"] == "error":
                raise PageSessionError(str(event.get("message")))
            return event
        status = proc.wait()
        self._proc = None
        raise PageSessionError(f"the page runtime (node) exited with status {status}")

    def _request(self, request: dict[str, Any]) -> dict[str, Any]:
        proc = self._proc
        if proc is None:
            raise PageSessionError("the page session is closed")
        assert proc.stdin is not None
        try:
            proc.stdin.write(json.dumps(request) + "\n")
            proc.stdin.flush()
        except OSError:
            pass  # the runtime is gone: _answer reports its exit status
        return self._answer()

    def run(self, action: dict[str, Any]) -> int:
        """Run one FORMAT.md action (not ``capture``); the page clock after it, in ms."""
        return int(self._request(action)["clock_ms"])

    def capture(self) -> np.ndarray:
        """The drawing buffer now, as ``capture`` in a scenario reads it."""
        event = self._request({"do": "capture", "file": str(self._capture_file)})
        width, height = int(event["width"]), int(event["height"])
        data = np.fromfile(self._capture_file, dtype=np.uint8)
        if data.size != width * height * 4:
            raise PageSessionError(f"capture: {data.size} bytes for {width}x{height} pixels")
        return data.reshape(height, width, 4)

    def close(self) -> None:
        proc, self._proc = self._proc, None
        if proc is not None:
            for stream in (proc.stdin, proc.stdout):
                try:
                    if stream is not None:
                        stream.close()
                except OSError:
                    pass
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        shutil.rmtree(self._tmp, ignore_errors=True)

    def __enter__(self) -> PageSession:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
