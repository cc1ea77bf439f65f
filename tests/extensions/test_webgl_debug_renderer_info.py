"""WEBGL_debug_renderer_info: the unmasked strings exist only once enabled, and say what
pywebgl is and which back end renders the context."""

from __future__ import annotations

from pywebgl.pipeline.software_renderer import SoftwareRenderer
from pywebgl.webgl import Canvas, WebGLRenderingContext
from pywebgl.webgl import enums as E

UNMASKED_VENDOR_WEBGL, UNMASKED_RENDERER_WEBGL = 0x9245, 0x9246


def test_unknown_until_enabled_then_strings():
    gl = Canvas(1, 1).getContext("webgl")
    for pname in (UNMASKED_VENDOR_WEBGL, UNMASKED_RENDERER_WEBGL):
        assert gl.getParameter(pname) is None
        assert gl.getError() == E.INVALID_ENUM
    ext = gl.getExtension("WEBGL_debug_renderer_info")
    assert (ext.UNMASKED_VENDOR_WEBGL, ext.UNMASKED_RENDERER_WEBGL) == (0x9245, 0x9246)
    assert gl.getParameter(ext.UNMASKED_VENDOR_WEBGL) == "pywebgl"
    renderer = gl.getParameter(ext.UNMASKED_RENDERER_WEBGL)
    assert renderer.startswith("pywebgl ") and "software rasterizer" in renderer
    assert gl.getError() == E.NO_ERROR


def test_the_renderer_string_names_the_path_that_renders():
    for compiled, words in ((False, "(NumPy)"), (None, None)):
        renderer = SoftwareRenderer(compiled=compiled)
        gl = WebGLRenderingContext(Canvas(1, 1), renderer=renderer)
        gl.getExtension("WEBGL_debug_renderer_info")
        text = gl.getParameter(UNMASKED_RENDERER_WEBGL)
        expected = words or ("(compiled Numba kernels)" if renderer.compiled else "(NumPy)")
        assert expected in text


def test_another_renderer_is_named():
    class BrowserRenderer:
        pass

    gl = WebGLRenderingContext(Canvas(1, 1), renderer=BrowserRenderer())
    gl.getExtension("WEBGL_debug_renderer_info")
    assert "(BrowserRenderer)" in gl.getParameter(UNMASKED_RENDERER_WEBGL)
