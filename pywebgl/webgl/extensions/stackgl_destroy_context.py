"""STACKGL_destroy_context (headless-gl): ``destroy()`` frees the context for good.  Afterwards
every call behaves as on a lost context (``context_loss.py``: objects invalidated, extensions
disabled, ``isContextLost()`` true) that can never be restored, and no
``webglcontextlost`` event is fired, as with headless-gl and the Node package's
``gl.destroy()``.  A second ``destroy()`` does nothing."""

from __future__ import annotations

from pywebgl.webgl.context_loss import lose_context, state_of
from pywebgl.webgl.extensions import Extension, ExtensionObject


class STACKGL_destroy_context(ExtensionObject):  # noqa: N801 - headless-gl's name
    def destroy(self) -> None:
        gl = self._gl
        st = state_of(gl)
        if getattr(st, "destroyed", False):
            return
        canvas = gl.__dict__.get("_canvas")
        gl.__dict__["_canvas"] = None  # no webglcontextlost event: nothing may restore it
        try:
            lose_context(gl, "STACKGL_destroy_context.destroy()")
        finally:
            gl.__dict__["_canvas"] = canvas
        st.event = None  # so restoreContext() is refused (INVALID_OPERATION)
        st.restore_requested = False
        st.error_pending = False  # headless-gl's destroyed context reports no loss error
        st.destroyed = True
        gl._resize_drawing_buffer(0, 0)  # the drawing buffer's memory goes


EXTENSION = Extension("STACKGL_destroy_context", STACKGL_destroy_context)
