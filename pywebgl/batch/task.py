"""The unit of work a worker runs: :func:`render_chunk` renders one :class:`Chunk`.

It takes a frame source for the chunk's scene, fast-forwards it (``skip``, no rasterizing) to
the chunk's first frame, renders the chunk's frames and returns each as PNG bytes with the
SHA-256 of its RGBA pixels.  The client writes the files, so workers need no access to the
output directory (any machine can render).  A frame that fails raises :class:`FrameError`,
which names the frame and carries the frames of the chunk finished before it.

Each worker process keeps the sources it finished with (:data:`_IDLE`, at most
``_IDLE_LIMIT``): a later chunk of the same scene continues from the nearest one whose frame is
not past its start, instead of loading the page again and fast-forwarding from frame 1.

Testing hook: ``PYWEBGL_BATCH_FAIL_FRAME=7`` (comma-separated frames) in a worker's
environment makes rendering those frames raise, to exercise failure reporting end to end.
"""

from __future__ import annotations

import hashlib
import io
import os
import threading
from dataclasses import dataclass

import numpy as np

from pywebgl.batch.plan import Chunk, SceneSpec
from pywebgl.batch.source import FrameSource, open_source

__all__ = [
    "ChunkResult",
    "FrameError",
    "FrameOutput",
    "close_idle",
    "pixel_sha256",
    "png_bytes",
    "render_chunk",
]

FAIL_ENV = "PYWEBGL_BATCH_FAIL_FRAME"
_IDLE_LIMIT = 2
_IDLE: list[tuple[SceneSpec, FrameSource]] = []
_IDLE_LOCK = threading.Lock()  # a worker started with --nthreads > 1 runs chunks in threads


@dataclass(frozen=True)
class FrameOutput:
    frame: int
    png: bytes
    sha256: str  # of the RGBA pixels, rows top-down (uint8 h x w x 4, C order)


@dataclass(frozen=True)
class ChunkResult:
    combination: str
    frames: tuple[FrameOutput, ...]


class FrameError(Exception):
    """Frame ``frame`` of combination ``combination`` failed with ``message``; ``done`` holds
    the chunk's frames rendered before it."""

    def __init__(
        self, frame: int, combination: str, message: str, done: tuple[FrameOutput, ...] = ()
    ) -> None:
        super().__init__(frame, combination, message, done)
        self.frame = frame
        self.combination = combination
        self.message = message
        self.done = done

    def __str__(self) -> str:
        where = f" ({self.combination})" if self.combination else ""
        return f"frame {self.frame}{where}: {self.message}"


def pixel_sha256(pixels: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(pixels, dtype=np.uint8).tobytes()).hexdigest()


def png_bytes(pixels: np.ndarray) -> bytes:
    """The PNG ``pywebgl render`` writes for these pixels (same Pillow call and defaults)."""
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(pixels, "RGBA").save(buffer, format="PNG")
    return buffer.getvalue()


def _failing_frames() -> set[int]:
    text = os.environ.get(FAIL_ENV, "")
    return {int(part) for part in text.split(",") if part.strip().isdigit()}


def _take_source(scene: SceneSpec, first: int) -> FrameSource:
    """An idle source of ``scene`` at most at frame ``first - 1`` (the furthest one), else a
    new one."""
    with _IDLE_LOCK:
        best = None
        for i, (spec, source) in enumerate(_IDLE):
            if spec == scene and source.frames_done < first:
                if best is None or source.frames_done > _IDLE[best][1].frames_done:
                    best = i
        if best is not None:
            return _IDLE.pop(best)[1]
    return open_source(scene)


def _keep_source(scene: SceneSpec, source: FrameSource) -> None:
    with _IDLE_LOCK:
        _IDLE.append((scene, source))
        evicted = [_IDLE.pop(0)[1] for _ in range(len(_IDLE) - _IDLE_LIMIT)]
    for old in evicted:
        old.close()


def close_idle() -> None:
    """Close the sources this process keeps for reuse (a page's holds a Node process)."""
    with _IDLE_LOCK:
        idle = [source for _, source in _IDLE]
        _IDLE.clear()
    for source in idle:
        source.close()


def keep_idle(scene: SceneSpec, source: FrameSource) -> None:
    """Offer a source opened elsewhere in this process (the CLI's preflight) for reuse."""
    _keep_source(scene, source)


def render_chunk(chunk: Chunk, version: str) -> ChunkResult:
    """Render ``chunk``; ``version`` is the client's pywebgl version, which must match."""
    from pywebgl import __version__

    if version != __version__:
        raise FrameError(
            chunk.first, chunk.combination,
            f"this worker runs pywebgl {__version__}, the client {version}",
        )  # fmt: skip
    failing = _failing_frames()
    done: list[FrameOutput] = []
    frame, stage = chunk.first, ""
    try:
        source = _take_source(chunk.scene, chunk.first)
        stage = f" (fast-forwarding to frame {chunk.first})"
        while source.frames_done < chunk.first - 1:
            frame = source.frames_done + 1
            source.skip()
        stage = ""
        for frame in chunk.frames:
            if frame in failing:
                raise RuntimeError(f"failure injected by {FAIL_ENV}")
            pixels = source.render()
            done.append(FrameOutput(frame, png_bytes(pixels), pixel_sha256(pixels)))
    except Exception as exc:
        message = f"{type(exc).__name__}: {exc}{stage}"
        raise FrameError(frame, chunk.combination, message, tuple(done)) from None
    _keep_source(chunk.scene, source)
    return ChunkResult(chunk.combination, tuple(done))
