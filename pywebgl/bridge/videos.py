"""Video files for the Node side's ``<video>`` elements (bridge operation ``-15``).

``[-15, action, argument]``: ``"support"`` -> ``{"ok": bool, "reason": str}``; ``"open"`` a
local file path -> ``{"id", "width", "height", "duration", "times", "alpha"}`` or
``{"error": message}``; ``"frame"`` ``[id, index]`` -> the frame's RGBA pixels (rows top-down,
straight alpha) with ``{"w", "h"}``; ``"close"`` an id -> ``None``.  The decoding is
:mod:`pywebgl.pages.video` (PyAV, the ``video`` extra): one decoder per file, shared by every
element that opens it (a page making a new ``<video>`` for the same file per test case decodes
it once), closed when the last id opened on it is.
"""

from __future__ import annotations

import os
from typing import Any

from pywebgl.bridge.wire import Pixels, WireError


class Videos:
    """The open video files of one bridge session, by id."""

    def __init__(self) -> None:
        self._open: dict[int, tuple[Any, Any]] = {}  # id -> (file key, decoder)
        self._files: dict[Any, tuple[Any, int]] = {}  # file key -> (decoder, ids open on it)
        self._next = 1

    @staticmethod
    def _key(path: str) -> Any:
        # the same file unchanged: its resolved path, size and modification time
        try:
            stat = os.stat(path)
        except OSError:
            return None
        return (os.path.realpath(path), stat.st_size, stat.st_mtime_ns)

    def handle(self, action: str, argument: Any) -> Any:
        from pywebgl.pages import video

        if action == "support":
            reason = video.missing_decoder()
            return {"ok": reason is None, "reason": reason or ""}
        if action == "open":
            key = self._key(str(argument))
            shared = self._files.get(key) if key is not None else None
            if shared is not None:
                decoder = shared[0]
                self._files[key] = (decoder, shared[1] + 1)
            else:
                try:
                    decoder = video.VideoDecoder(str(argument))
                except video.VideoError as exc:
                    return {"error": str(exc)}
                self._files[key] = (decoder, 1)
            vid = self._next
            self._next += 1
            self._open[vid] = (key, decoder)
            return {"id": vid, **decoder.info.as_dict()}
        if action == "frame":
            vid, index = argument
            entry = self._open.get(int(vid))
            if entry is None:
                return {"error": f"no open video {vid}"}
            decoder = entry[1]
            try:
                rgba = decoder.frame(int(index))
            except video.VideoError as exc:
                return {"error": str(exc)}
            return Pixels(rgba, {"w": int(rgba.shape[1]), "h": int(rgba.shape[0])})
        if action == "close":
            entry = self._open.pop(int(argument), None)
            if entry is not None:
                key, decoder = entry
                users = self._files[key][1] - 1
                if users:
                    self._files[key] = (decoder, users)
                else:
                    del self._files[key]
                    decoder.close()
            return None
        raise WireError(f"unknown video action {action!r}")
