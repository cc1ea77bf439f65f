"""The frame-source seam: where a batch's frames come from.

A :class:`FrameSource` runs one scene from its start and produces its frames in order:
``skip()`` advances one frame without rasterizing (state stepping only, for fast-forwarding a
chunk's start), ``render()`` advances one frame and returns its pixels.  ``frames_done``
counts the frames run.  Frame ``i`` is the ``i``-th call of either.

:func:`open_source` builds the source for a :class:`~pywebgl.batch.plan.SceneSpec` by its
``kind``; :data:`SOURCES` maps kinds to classes.  ``"lesson"`` is :class:`LessonFrameSource`;
``"page"`` is :class:`~pywebgl.batch.page_source.PageFrameSource`, an HTML page run through
the JavaScript runtime (whose ``skip()`` must still rasterize).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

import numpy as np

from pywebgl.batch.page_source import PageFrameSource
from pywebgl.batch.plan import SceneSpec

__all__ = ["SOURCES", "FrameSource", "LessonFrameSource", "open_source"]


class FrameSource(Protocol):
    frames_done: int

    def skip(self) -> None:
        """Run the next frame without producing pixels."""

    def render(self) -> np.ndarray:
        """Run the next frame; its pixels as uint8 (h, w, 4) RGBA, rows top-down."""

    def close(self) -> None: ...


class LessonFrameSource:
    """A Learning WebGL lesson, run exactly as ``pywebgl render`` runs it.

    ``pywebgl render LESSON --frames i`` starts the page, applies ``--set``, runs frames
    1 .. i-1 with the NullRenderer and frame i with the software renderer, pressing each
    ``--key CODE:FRAMES`` before frame 1 and releasing it before frame FRAMES+1.  ``skip`` is
    the NullRenderer step.  That a rendered frame followed by more frames gives the same pixels
    as the skipped one holds because every lesson tick clears and redraws each target it uses
    (see pywebgl/lessons/host.py, "A renderer that executes nothing"); tests/batch compares
    chunked and serial renders of all 16 lessons to keep it true.
    """

    def __init__(self, scene: SceneSpec) -> None:
        from pywebgl.lessons import get_lesson
        from pywebgl.lessons.host import FORCED_REFERENCE_ATTRIBUTES, LessonHost

        self.scene = scene
        self._host = LessonHost(
            get_lesson(scene.name),
            assets=scene.assets,
            context_attributes=FORCED_REFERENCE_ATTRIBUTES,
        )
        self._host.start()
        for cid, value in scene.settings:
            self._host.set_control(cid, value)
        self.frames_done = 0

    def _step(self, render: bool) -> None:
        frame = self.frames_done  # 0-based, as cmd_render's loop counts
        for code, held in self.scene.keys:
            if frame == 0 and held > 0:
                self._host.key_down(code)
            if frame == held and held > 0:
                self._host.key_up(code)
        self._host.step(self.scene.dt, render=render)
        self.frames_done += 1

    def skip(self) -> None:
        self._step(False)

    def render(self) -> np.ndarray:
        self._step(True)
        return self._host.frame()

    def close(self) -> None:
        self._host.close()


SOURCES: dict[str, Callable[[SceneSpec], FrameSource]] = {
    "lesson": LessonFrameSource,
    "page": PageFrameSource,
}


def open_source(scene: SceneSpec) -> FrameSource:
    factory = SOURCES.get(scene.kind)
    if factory is None:
        raise ValueError(f"no frame source of kind {scene.kind!r} (known: {', '.join(SOURCES)})")
    return factory(scene)
