"""``Canvas``: the stand-in for an HTML canvas element that owns one WebGL context.

* ``getContext("webgl" | "experimental-webgl" | "webgl2", attributes)`` creates the context
  on first call and returns the same object afterwards; None for any other context name, and
  for a name of the other kind once one exists (HTML "canvas context mode": a canvas with a
  WebGL 1 context gives null for "webgl2", and the other way round).
* Setting ``width``/``height`` resizes the drawing buffer and resets it to its initial
  values (colour 0, depth 1, stencil 0), as the HTML spec's canvas does; the viewport is left
  alone (WebGL 1.0 section 2.3).
* ``present()`` is what a browser does when it composites the canvas after an animation frame:
  the drawing buffer becomes the displayed frame and, unless ``preserveDrawingBuffer`` is
  true, the drawing buffer is cleared (WebGL 1.0 section 2.2).  Hosts (the lessons' frame loop,
  the viewer) call it after each frame.
* ``to_array()`` / ``to_image()`` / ``save()`` return what the canvas shows: the drawing
  buffer if anything was rendered into it since the last ``present()`` (that is what the next
  composite would show), else the last presented frame.  Rows are top-down.  Colours are
  straight (non-premultiplied) RGBA: with ``premultipliedAlpha: true`` (the default) the
  drawing buffer holds premultiplied colour and is divided by alpha here, which is what a
  browser shows when compositing onto a transparent page.  With ``alpha: false`` alpha is 255.
  A canvas whose context is lost shows transparent black.
* ``source_array()`` is what reading the canvas as an image (``drawImage``, ``texImage2D``,
  ``toDataURL``) gives: the drawing buffer as it is now, so after a ``present()`` without
  ``preserveDrawingBuffer`` it is the cleared buffer.  WebGL 1.0 section 2.2 leaves that read
  undefined; browsers read the drawing buffer, and conformance
  context/context-attribute-preserve-drawing-buffer.html expects it cleared.
* Events (``events.EventTarget``): ``addEventListener``/``removeEventListener``/
  ``dispatchEvent``; the context fires ``webglcontextlost`` and ``webglcontextrestored`` here.
  A restore that was asked for (``WEBGL_lose_context.restoreContext()`` after the lost event
  was default-prevented) runs when the host calls ``process_pending_restore()`` -- the task a
  browser runs asynchronously (``context_loss.py``).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from pywebgl.webgl.context_factory import create_context
from pywebgl.webgl.context_loss import is_lost, process_pending_restore
from pywebgl.webgl.events import EventTarget
from pywebgl.webgl.formats import unpremultiply
from pywebgl.webgl.timer_queries import task_boundary

if TYPE_CHECKING:  # pragma: no cover
    from PIL import Image

    from pywebgl.webgl.context import WebGLRenderingContext

# context id -> the kind of context it makes ("webgl": WebGL 1.0, "webgl2": WebGL 2.0)
CONTEXT_NAMES = {"webgl": "webgl", "experimental-webgl": "webgl", "webgl2": "webgl2"}


class Canvas(EventTarget):
    """A headless canvas with a WebGL drawing buffer."""

    def __init__(self, width: int = 300, height: int = 150) -> None:
        self._width = _dimension(width, 300)
        self._height = _dimension(height, 150)
        self._context: WebGLRenderingContext | None = None
        self._context_kind: str | None = None  # "webgl" or "webgl2" once a context exists
        self._displayed: np.ndarray | None = None  # last presented frame, bottom-up RGBA
        self._dirty = False  # rendered into since the last present()

    # -- element API ---------------------------------------------------------------------------
    @property
    def width(self) -> int:
        return self._width

    @width.setter
    def width(self, value: int) -> None:
        self._width = _dimension(value, 300)
        self._reset_buffer()

    @property
    def height(self) -> int:
        return self._height

    @height.setter
    def height(self, value: int) -> None:
        self._height = _dimension(value, 150)
        self._reset_buffer()

    def getContext(
        self, context_id: str, attributes: Any = None, *, renderer: Any = None
    ) -> WebGLRenderingContext | None:
        """Return this canvas's WebGL context (created on the first call); None for an
        unknown id or one of the other kind than the context the canvas has."""
        kind = CONTEXT_NAMES.get(context_id) if isinstance(context_id, str) else None
        if kind is None:
            return None
        if self._context is None:
            self._context = create_context(self, attributes, renderer=renderer, kind=kind)
            self._context_kind = kind
        elif self._context_kind != kind:
            return None
        return self._context

    def _reset_buffer(self) -> None:
        self._displayed = None
        self._dirty = False
        if self._context is not None:
            self._context._resize_drawing_buffer(self._width, self._height)

    # -- compositing ---------------------------------------------------------------------------
    def present(self) -> None:
        """Composite the drawing buffer (call after each animation frame; WebGL 1.0 2.2)."""
        ctx = self._context
        if ctx is None or is_lost(ctx):
            return
        task_boundary(ctx)  # timer query results ended before this frame become available
        if not self._dirty and self._displayed is not None:
            return  # nothing rendered this frame: the browser keeps showing the last one
        self._displayed = ctx._drawing_buffer_color().copy()
        self._dirty = False
        if not ctx._attributes.preserveDrawingBuffer:
            ctx._reset_drawing_buffer()

    def process_pending_restore(self) -> bool:
        """Restore a lost context whose restore was requested (see the module docstring);
        True if it was restored and ``webglcontextrestored`` dispatched."""
        ctx = self._context
        if ctx is None or not process_pending_restore(ctx):
            return False
        self._displayed = None  # the restored context's new drawing buffer is shown
        self._dirty = False
        return True

    def _mark_dirty(self) -> None:
        self._dirty = True

    # -- pixels out ----------------------------------------------------------------------------
    def _shown_rgba_bottom_up(self, *, drawing_buffer: bool = False) -> np.ndarray:
        ctx = self._context
        if ctx is None or is_lost(ctx):
            return np.zeros((self._height, self._width, 4), dtype=np.uint8)
        if self._displayed is not None and not self._dirty and not drawing_buffer:
            rgba = self._displayed
        else:
            rgba = ctx._drawing_buffer_color()
        attrs = ctx._attributes
        if not attrs.alpha:
            rgba = rgba.copy()
            rgba[..., 3] = 255
        elif attrs.premultipliedAlpha:
            rgba = unpremultiply(rgba)
        return rgba

    def to_array(self) -> np.ndarray:
        """What the canvas shows, uint8 (height, width, 4), row 0 = top, straight alpha."""
        return np.ascontiguousarray(self._shown_rgba_bottom_up()[::-1])

    def source_array(self) -> np.ndarray:
        """The drawing buffer as an image source reads it (see the module docstring), uint8
        (height, width, 4), row 0 = top, straight alpha."""
        return np.ascontiguousarray(self._shown_rgba_bottom_up(drawing_buffer=True)[::-1])

    def transfer_array(self) -> np.ndarray:
        """``source_array()``, then the drawing buffer reset to its initial values whatever
        ``preserveDrawingBuffer`` says (HTML OffscreenCanvas ``transferToImageBitmap``: the
        canvas gets a new, cleared bitmap)."""
        rgba = self.source_array()
        ctx = self._context
        if ctx is not None and not is_lost(ctx):
            ctx._reset_drawing_buffer()
            self._displayed = None
            self._dirty = False
        return rgba

    def to_image(self) -> Image.Image:
        """What the canvas shows as a Pillow RGBA image."""
        from PIL import Image

        return Image.fromarray(self.to_array(), "RGBA")

    def save(self, path: str | Path) -> None:
        """Save ``to_image()`` (format from the file extension, e.g. PNG), atomically: the
        file appears whole or not at all (``pywebgl.atomic``)."""
        from pywebgl import atomic

        atomic.save_image(self.to_image(), path)

    def _repr_png_(self) -> bytes:
        """PNG bytes of ``to_array()``: how Jupyter/IPython shows a canvas."""
        import io

        out = io.BytesIO()
        self.to_image().save(out, "PNG")
        return out.getvalue()

    def __repr__(self) -> str:
        return f"<Canvas {self._width}x{self._height}>"


def _dimension(value: Any, default: int) -> int:
    """HTML canvas width/height: an unsigned long; values that are negative or above
    2**31 - 1 after WebIDL conversion fall back to the default (300 / 150)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer, float, np.floating)):
        raise TypeError(f"canvas dimension must be a number, got {type(value).__name__}")
    if isinstance(value, (float, np.floating)) and not np.isfinite(value):
        return 0
    v = int(value) % (1 << 32)
    return default if v > (1 << 31) - 1 else v
