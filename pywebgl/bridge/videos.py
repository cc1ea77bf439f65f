"""Video files for the Node side's ``<video>`` elements (bridge operation ``-12``).

``[-12, action, argument]``: ``"support"`` -> ``{"ok": bool, "reason": str}``; ``"open"`` a
local file path -> ``{"id", "width", "height", "duration", "times", "alpha"}`` or
``{"error": message}``; ``"frame"`` ``[id, index]`` -> the frame's RGBA pixels (rows top-down,
straight alpha) with ``{"w", "h"}``; ``"close"`` an id -> ``None``.  The decoding is
:mod:`pywebgl.pages.video` (PyAV, the ``video`` extra), one decoder per open file.
"""

from __future__ import annotations

from typing import Any

from pywebgl.bridge.wire import Pixels, WireError


class Videos:
    """The open video files of one bridge session, by id."""

    def __init__(self) -> None:
        self._open: dict[int, Any] = {}
        self._next = 1

    def handle(self, action: str, argument: Any) -> Any:
        from pywebgl.pages import video

        if action == "support":
            reason = video.missing_decoder()
            return {"ok": reason is None, "reason": reason or ""}
        if action == "open":
            try:
                decoder = video.VideoDecoder(str(argument))
            except video.VideoError as exc:
                return {"error": str(exc)}
            vid = self._next
            self._next += 1
            self._open[vid] = decoder
            return {"id": vid, **decoder.info.as_dict()}
        if action == "frame":
            vid, index = argument
            decoder = self._open.get(int(vid))
            if decoder is None:
                return {"error": f"no open video {vid}"}
            try:
                rgba = decoder.frame(int(index))
            except video.VideoError as exc:
                return {"error": str(exc)}
            return Pixels(rgba, {"w": int(rgba.shape[1]), "h": int(rgba.shape[0])})
        if action == "close":
            decoder = self._open.pop(int(argument), None)
            if decoder is not None:
                decoder.close()
            return None
        raise WireError(f"unknown video action {action!r}")
