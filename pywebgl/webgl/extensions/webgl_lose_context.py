"""WEBGL_lose_context: lose and restore the context on demand (the semantics are
``context_loss.py``'s: events, invalidated objects, CONTEXT_LOST_WEBGL once, the class swap).
Its object is the one extension object kept across a restore."""

from __future__ import annotations

from pywebgl.webgl import enums as E
from pywebgl.webgl.context_loss import is_lost, lose_context, request_restore
from pywebgl.webgl.extensions import Extension, ExtensionObject


class WEBGL_lose_context(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    """Simulate losing and restoring the context (WebGL 1.0 section 5.15.2)."""

    def loseContext(self) -> None:
        gl = self._gl
        if is_lost(gl):
            gl._error(E.INVALID_OPERATION, "loseContext: the context is already lost")
            return
        lose_context(gl, "WEBGL_lose_context.loseContext()")

    def restoreContext(self) -> None:
        gl = self._gl
        if not request_restore(gl):
            gl._error(
                E.INVALID_OPERATION,
                "restoreContext: the context is not lost, or its "
                "webglcontextlost event was not default-prevented",
            )


EXTENSION = Extension("WEBGL_lose_context", WEBGL_lose_context)
