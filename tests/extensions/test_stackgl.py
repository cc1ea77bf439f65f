"""headless-gl's STACKGL_resize_drawingbuffer and STACKGL_destroy_context on the Python side:
listed, and behaving as headless-gl (and the Node package's gl.resize/gl.destroy) do."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.webgl import Canvas
from pywebgl.webgl import enums as E


def test_both_are_listed():
    gl = Canvas(1, 1).getContext("webgl")
    names = gl.getSupportedExtensions()
    assert "STACKGL_resize_drawingbuffer" in names and "STACKGL_destroy_context" in names


def test_resize_reallocates_the_drawing_buffer_and_keeps_the_viewport():
    canvas = Canvas(4, 4)
    gl = canvas.getContext("webgl")
    gl.clearColor(1, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    ext = gl.getExtension("stackgl_resize_drawingbuffer")
    ext.resize(6.9, 3)
    assert (gl.drawingBufferWidth, gl.drawingBufferHeight) == (6, 3)
    assert (canvas.width, canvas.height) == (6, 3)
    assert np.all(canvas.to_array() == 0)  # contents reset
    assert gl.getParameter(gl.VIEWPORT).tolist() == [0, 0, 4, 4]
    for bad in ((0, 3), (3, -1)):
        with pytest.raises(ValueError, match="Invalid surface dimensions"):
            ext.resize(*bad)
    assert gl.getError() == E.NO_ERROR


def test_destroy_is_a_loss_without_event_or_restore():
    canvas = Canvas(4, 4)
    events = []
    canvas.addEventListener("webglcontextlost", lambda e: (events.append(e), e.preventDefault()))
    gl = canvas.getContext("webgl")
    buf = gl.createBuffer()
    lose = gl.getExtension("WEBGL_lose_context")
    gl.getExtension("STACKGL_destroy_context").destroy()
    assert gl.isContextLost() is True and events == []
    assert gl.getError() == E.NO_ERROR
    assert gl.isBuffer(buf) is False
    lose.restoreContext()
    assert canvas.process_pending_restore() is False
    assert gl.isContextLost() is True
    assert gl.getExtension("STACKGL_destroy_context") is None
