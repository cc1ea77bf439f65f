"""Frames of an HTML page run through the JavaScript runtime (``pywebgl batch PAGE.html``).

Frame ``i`` of a page batch is the capture of ``pywebgl js PAGE --scenario S`` where ``S`` is
:func:`scenario_for_frame` ``(scene, i)``: the ``--set`` values as ``set`` actions (``true`` /
``false`` set a checkbox's ``checked``, any other text is typed as the control's ``value``),
each ``--key CODE:FRAMES`` pressed before frame 1 and released before frame FRAMES+1, ``i``
frames of ``--dt`` ms, then ``capture``.  :class:`PageFrameSource` runs the same actions on one
:class:`~pywebgl.pages.session.PageSession`, a frame at a time.

A page cannot skip rasterizing: its draw calls are the page's own JavaScript, and what they
leave in the drawing buffer (``preserveDrawingBuffer: true``) or read back may feed the next
frame.  So ``skip()`` runs the frame in full, draws included, and only leaves out the capture;
fast-forwarding a chunk of a page costs as much as rendering the frames before it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from pywebgl.batch.plan import SceneSpec

__all__ = ["PageFrameSource", "scenario_for_frame", "set_action"]


def set_action(cid: str, value: bool | str) -> dict[str, Any]:
    """The FORMAT.md ``set`` action of one ``--set ID=VALUE``."""
    prop = "checked" if isinstance(value, bool) else "value"
    return {"do": "set", "id": cid, "prop": prop, "value": value}


def _key_actions(scene: SceneSpec, frame: int) -> list[dict[str, Any]]:
    """Key events before 0-based frame ``frame``: held keys go down before frame 0 and up
    before frame FRAMES (as ``pywebgl render --key`` holds them for a lesson)."""
    out = []
    for code, held in scene.keys:
        if held > 0 and frame == 0:
            out.append({"do": "keydown", "keyCode": code, "key": ""})
        if held > 0 and frame == held:
            out.append({"do": "keyup", "keyCode": code, "key": ""})
    return out


def scenario_for_frame(scene: SceneSpec, frame: int) -> list[dict[str, Any]]:
    """The ``pywebgl js --scenario`` action list whose capture is frame ``frame`` (1-based)."""
    actions = [set_action(cid, value) for cid, value in scene.settings]
    for f in range(frame):
        actions += _key_actions(scene, f)
        last = actions[-1] if actions else None
        if last is not None and last["do"] == "frames":
            last["count"] += 1
        else:
            actions.append({"do": "frames", "count": 1, "dt": scene.dt})
    return actions + [{"do": "capture", "tag": f"frame-{frame:06d}"}]


class PageFrameSource:
    """A page (``scene.name``: its absolute path) in one page session, frame by frame."""

    def __init__(self, scene: SceneSpec) -> None:
        from pywebgl.pages.session import PageSession

        self.scene = scene
        self._session = PageSession(Path(scene.name), size=scene.size)
        self.page_errors = self._session.page_errors
        try:
            for cid, value in scene.settings:
                self._session.run(set_action(cid, value))
        except Exception:
            self._session.close()
            raise
        self.frames_done = 0

    def _step(self) -> None:
        for action in _key_actions(self.scene, self.frames_done):
            self._session.run(action)
        self._session.run({"do": "frames", "count": 1, "dt": self.scene.dt})
        self.frames_done += 1

    def skip(self) -> None:
        """Run the next frame, its draws included (see the module's docstring), uncaptured."""
        self._step()

    def render(self) -> np.ndarray:
        self._step()
        return self._session.capture()

    def close(self) -> None:
        self._session.close()
