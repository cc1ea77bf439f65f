"""STACKGL_resize_drawingbuffer (headless-gl): ``resize(width, height)`` reallocates the drawing
buffer at that size, as setting the canvas size does (contents reset to their initial values,
the viewport left alone, WebGL 1.0 section 2.3).  As in headless-gl (and the Node package's
``gl.resize``), sizes are truncated to integers and a size that is not positive is an error
(``ValueError: Invalid surface dimensions``); on a lost context nothing happens."""

from __future__ import annotations

from pywebgl.webgl.extensions import Extension, ExtensionObject


class STACKGL_resize_drawingbuffer(ExtensionObject):  # noqa: N801 - headless-gl's name
    def resize(self, width: int, height: int) -> None:
        w, h = int(width), int(height)
        if not (w > 0 and h > 0):
            raise ValueError("Invalid surface dimensions")
        gl = self._live()
        if gl is None or (w == gl.drawingBufferWidth and h == gl.drawingBufferHeight):
            return
        canvas = gl.canvas
        if canvas is not None:
            canvas.width, canvas.height = w, h
        else:
            gl._resize_drawing_buffer(w, h)


EXTENSION = Extension("STACKGL_resize_drawingbuffer", STACKGL_resize_drawingbuffer)
