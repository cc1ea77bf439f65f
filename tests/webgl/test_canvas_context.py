"""Canvas, context creation, constants, getError and misc context entry points.

Checklist (WebGL 1.0 sections 2.1-2.3, 5.2, 5.14.1-5.14.3, 5.14.14):
- [x] getContext("webgl"/"experimental-webgl") returns the same context; other ids -> None
- [x] context attributes: defaults, dict input, antialias reported false
- [x] every IDL constant on the module, the class and the instance
- [x] width/height setters resize the drawing buffer and reset it; viewport unchanged
- [x] to_array/to_image/save: top-down, premultiplied alpha undone, alpha:false -> 255
- [x] present(): preserveDrawingBuffer false clears, true keeps; displayed frame kept
- [x] getError: one flag per code, first error kept, NO_ERROR when clear
- [x] debug mode raises WebGLDebugError; _error sets _call_failed
- [x] isContextLost, finish, flush, getSupportedExtensions, getExtension (case-insensitive)
- [x] `pywebgl info` prints strings, limits and extensions
"""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl import Canvas, WebGLRenderingContext
from pywebgl.cli import main
from pywebgl.webgl import enums as E
from pywebgl.webgl import idl
from pywebgl.webgl.errors import WebGLDebugError

from .conftest import RecordingRenderer, errors


def test_get_context_same_object_and_names():
    c = Canvas()
    assert (c.width, c.height) == (300, 150)
    gl = c.getContext("webgl")
    assert isinstance(gl, WebGLRenderingContext)
    assert c.getContext("webgl") is gl
    assert c.getContext("experimental-webgl") is gl
    assert c.getContext("2d") is None
    assert c.getContext("webgl2") is None
    assert gl.canvas is c
    assert (gl.drawingBufferWidth, gl.drawingBufferHeight) == (300, 150)


def test_context_attributes():
    gl = Canvas(2, 2).getContext("webgl")
    attrs = gl.getContextAttributes()
    assert attrs["alpha"] is True and attrs["depth"] is True and attrs["stencil"] is False
    assert attrs["antialias"] is False
    assert attrs["premultipliedAlpha"] is True and attrs["preserveDrawingBuffer"] is False
    assert attrs["failIfMajorPerformanceCaveat"] is False
    assert attrs.alpha is True  # JavaScript-style attribute access too
    gl2 = Canvas(2, 2).getContext(
        "webgl", {"alpha": False, "stencil": True, "antialias": True, "depth": False}
    )
    a2 = gl2.getContextAttributes()
    assert a2["alpha"] is False and a2["stencil"] is True and a2["depth"] is False
    assert a2["antialias"] is False
    assert gl2.getParameter(gl2.DEPTH_BITS) == 0 and gl2.getParameter(gl2.STENCIL_BITS) == 8
    assert gl2.getParameter(gl2.ALPHA_BITS) == 0


def test_constants_everywhere():
    assert len(E.CONSTANTS) >= 296
    gl = Canvas(1, 1).getContext("webgl")
    for name, value in E.CONSTANTS.items():
        assert getattr(WebGLRenderingContext, name) == value
        assert getattr(gl, name) == value
    assert gl.TRIANGLES == 4 and gl.COLOR_BUFFER_BIT == 0x4000 and gl.TEXTURE31 == 0x84DF
    assert gl.UNPACK_FLIP_Y_WEBGL == 0x9240 and gl.BROWSER_DEFAULT_WEBGL == 0x9244
    assert gl.DEPTH_STENCIL == 0x84F9 and gl.DEPTH_STENCIL_ATTACHMENT == 0x821A
    assert E.enum_name(0x0DE1) == "TEXTURE_2D" and E.enum_name(0xABCDE) == "0xABCDE"


def test_resize_resets_buffer_keeps_viewport():
    c = Canvas(4, 4)
    gl = c.getContext("webgl", renderer=RecordingRenderer())
    gl.clearColor(1, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    c.width = 6
    assert (gl.drawingBufferWidth, gl.drawingBufferHeight) == (6, 4)
    assert list(gl.getParameter(gl.VIEWPORT)) == [0, 0, 4, 4]
    assert not gl.readPixels(0, 0, 6, 4, gl.RGBA, gl.UNSIGNED_BYTE).any()
    c.height = 2
    assert gl.readPixels(0, 0, 6, 2, gl.RGBA, gl.UNSIGNED_BYTE).shape == (2, 6, 4)
    with pytest.raises(TypeError):
        c.width = "wide"
    c.width = -1  # WebIDL unsigned long -> out of range -> the default (HTML spec)
    assert c.width == 300 and gl.drawingBufferWidth == 300


def _scissor_fill(gl, box, color):
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(*box)
    gl.clearColor(*color)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.disable(gl.SCISSOR_TEST)


def test_to_array_top_down_and_unpremultiplied(tmp_path):
    c = Canvas(2, 2)
    gl = c.getContext("webgl", renderer=RecordingRenderer())
    _scissor_fill(gl, (0, 0, 2, 1), (0.5, 0.0, 0.0, 0.5))  # bottom row, premultiplied
    arr = c.to_array()
    assert arr.shape == (2, 2, 4) and arr.dtype == np.uint8
    assert list(arr[1, 0]) == [255, 0, 0, 128]  # bottom row is last, un-premultiplied
    assert list(arr[0, 0]) == [0, 0, 0, 0]
    img = c.to_image()
    assert img.mode == "RGBA" and img.size == (2, 2)
    c.save(tmp_path / "x.png")
    from PIL import Image

    assert np.array_equal(np.asarray(Image.open(tmp_path / "x.png")), arr)


def test_premultiplied_false_and_alpha_false():
    c = Canvas(1, 1)
    gl = c.getContext("webgl", {"premultipliedAlpha": False}, renderer=RecordingRenderer())
    gl.clearColor(0.5, 0.0, 0.0, 0.5)
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert list(c.to_array()[0, 0]) == [128, 0, 0, 128]
    c2 = Canvas(1, 1)
    gl2 = c2.getContext("webgl", {"alpha": False}, renderer=RecordingRenderer())
    gl2.clearColor(0.2, 0.4, 0.6, 0.0)
    gl2.clear(gl2.COLOR_BUFFER_BIT)
    assert list(c2.to_array()[0, 0]) == [51, 102, 153, 255]
    assert list(gl2.readPixels(0, 0, 1, 1, gl2.RGBA, gl2.UNSIGNED_BYTE)[0, 0]) == [51, 102, 153, 255]


def test_present_clears_unless_preserved():
    c = Canvas(1, 1)
    gl = c.getContext("webgl", renderer=RecordingRenderer())
    gl.clearColor(0, 1, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    c.present()
    # drawing buffer cleared (WebGL 1.0 2.2), the canvas still shows the presented frame
    assert not gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE).any()
    assert list(c.to_array()[0, 0]) == [0, 255, 0, 255]
    gl.clearColor(0, 0, 1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)  # new rendering: shown at the next composite
    assert list(c.to_array()[0, 0]) == [0, 0, 255, 255]
    c.present()
    c.present()  # a frame without rendering keeps showing the last composited frame
    assert list(c.to_array()[0, 0]) == [0, 0, 255, 255]

    c2 = Canvas(1, 1)
    gl2 = c2.getContext("webgl", {"preserveDrawingBuffer": True}, renderer=RecordingRenderer())
    gl2.clearColor(1, 0, 0, 1)
    gl2.clear(gl2.COLOR_BUFFER_BIT)
    c2.present()
    assert list(gl2.readPixels(0, 0, 1, 1, gl2.RGBA, gl2.UNSIGNED_BYTE)[0, 0]) == [255, 0, 0, 255]


def test_an_image_source_read_sees_the_drawing_buffer_after_a_present():
    # drawImage/texImage2D/toDataURL of the canvas read the drawing buffer: cleared once
    # presented without preserveDrawingBuffer (as conformance
    # context-attribute-preserve-drawing-buffer.html expects), while to_array shows the frame
    c = Canvas(2, 1)
    gl = c.getContext("webgl", {"alpha": False}, renderer=RecordingRenderer())
    gl.clearColor(1, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert c.source_array().tolist() == [[[255, 0, 0, 255]] * 2]
    c.present()
    assert c.source_array().tolist() == [[[0, 0, 0, 255]] * 2]  # alpha: false reads opaque
    assert c.to_array().tolist() == [[[255, 0, 0, 255]] * 2]


def test_get_error_flags(gl):
    assert gl.getError() == gl.NO_ERROR
    gl.enable(0x1234)  # INVALID_ENUM
    gl.enable(0x1235)  # same flag: not recorded twice
    gl.lineWidth(-1)  # INVALID_VALUE
    gl.depthRange(1, 0)  # INVALID_OPERATION
    assert gl.getError() == gl.INVALID_ENUM
    assert gl.getError() == gl.INVALID_VALUE
    assert gl.getError() == gl.INVALID_OPERATION
    assert gl.getError() == gl.NO_ERROR


def test_call_failed_and_debug():
    c = Canvas(1, 1)
    gl = c.getContext("webgl", renderer=RecordingRenderer())
    gl._call_failed = False
    gl.enable(gl.BLEND)
    assert gl._call_failed is False
    gl.enable(0)
    assert gl._call_failed is True
    assert errors(gl) == [gl.INVALID_ENUM]
    dbg = WebGLRenderingContext(Canvas(1, 1), debug=True, renderer=RecordingRenderer())
    with pytest.raises(WebGLDebugError) as info:
        dbg.cullFace(0)
    assert info.value.code == dbg.INVALID_ENUM


def test_misc_context(gl):
    assert gl.isContextLost() is False
    gl.finish()
    gl.flush()
    names = gl.getSupportedExtensions()
    assert names == sorted(names)
    assert {"OES_standard_derivatives", "OES_element_index_uint", "WEBGL_lose_context"} <= set(names)
    ext = gl.getExtension("oes_standard_derivatives")
    assert ext is gl.getExtension("OES_standard_derivatives")
    assert ext.FRAGMENT_SHADER_DERIVATIVE_HINT_OES == 0x8B8B
    assert gl.getExtension("WEBGL_no_such_extension") is None  # not offered
    assert gl.getExtension("OES_element_index_uint") is not None
    with pytest.raises(TypeError):
        gl.getExtension(None)


def test_context_without_canvas():
    gl = WebGLRenderingContext(renderer=RecordingRenderer())
    assert gl.canvas.getContext("webgl") is gl
    assert (gl.drawingBufferWidth, gl.drawingBufferHeight) == (300, 150)


def test_info_cli(capsys):
    assert main(["info"]) == 0
    out = capsys.readouterr().out
    for word in ("VENDOR: pywebgl", "SHADING_LANGUAGE_VERSION", "MAX_TEXTURE_SIZE", "8192",
                 "OES_standard_derivatives"):
        assert word in out


# IDL methods pywebgl does not implement: drawingBufferStorage came to webgl.idl in 2023
# (it sizes the drawing buffer with a sized format; pywebgl's is always RGBA8)
NOT_IMPLEMENTED = {"drawingBufferStorage"}


def test_every_idl_method_exists(gl):
    names = idl.load().method_names  # generated from the Khronos webgl.idl
    missing = [m for m in names if m not in NOT_IMPLEMENTED and not callable(getattr(gl, m, None))]
    assert missing == []
    assert len(names) == 137 and "uniformMatrix4fv" in names and "readPixels" in names


def test_compressed_textures_unsupported(gl):
    gl.bindTexture(gl.TEXTURE_2D, gl.createTexture())
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, 0x83F0, 4, 4, 0, np.zeros(8, np.uint8))
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 4, 4, 0x83F0, np.zeros(8, np.uint8))
    assert errors(gl) == [gl.INVALID_ENUM]
    with pytest.raises(TypeError):
        gl.compressedTexImage2D(gl.TEXTURE_2D, 0, 0x83F0, 4, 4, 0, None)
