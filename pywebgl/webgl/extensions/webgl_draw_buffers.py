"""WEBGL_draw_buffers: up to MAX_DRAW_BUFFERS_WEBGL fragment outputs (``gl_FragData[n]``
with ``#extension GL_EXT_draw_buffers``) written to as many colour attachments.  The API
rules are ``pywebgl/webgl/draw_buffers.py``'s; the pipeline writes every draw buffer of
``RenderTarget.draw_buffers``."""

from __future__ import annotations

from collections.abc import Sequence

from pywebgl.webgl import draw_buffers as DB
from pywebgl.webgl.extensions import Extension, ExtensionObject


class WEBGL_draw_buffers(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    MAX_COLOR_ATTACHMENTS_WEBGL = DB.MAX_COLOR_ATTACHMENTS
    MAX_DRAW_BUFFERS_WEBGL = DB.MAX_DRAW_BUFFERS
    _parameters = DB.PARAMETERS

    def drawBuffersWEBGL(self, buffers: Sequence[int]) -> None:
        gl = self._live()
        if gl is None:
            return
        DB.draw_buffers_webgl(gl, buffers)


for _i in range(16):
    setattr(WEBGL_draw_buffers, f"COLOR_ATTACHMENT{_i}_WEBGL", 0x8CE0 + _i)
    setattr(WEBGL_draw_buffers, f"DRAW_BUFFER{_i}_WEBGL", DB.DRAW_BUFFER0 + _i)

EXTENSION = Extension("WEBGL_draw_buffers", WEBGL_draw_buffers)
