"""WEBGL_debug_renderer_info: ``getParameter(UNMASKED_VENDOR_WEBGL / UNMASKED_RENDERER_WEBGL)``
once enabled (INVALID_ENUM before, as for any unknown pname).  The strings say what pywebgl is
and which back end renders this context: the software rasterizer with its compiled (Numba)
kernels or its NumPy path, or another renderer plugged in (the viewer's browser WebGL)."""

from __future__ import annotations

from typing import Any

from pywebgl.webgl.extensions import Extension, ExtensionObject

UNMASKED_VENDOR_WEBGL = 0x9245
UNMASKED_RENDERER_WEBGL = 0x9246


def unmasked_vendor(ctx: Any) -> str:
    return "pywebgl"


def unmasked_renderer(ctx: Any) -> str:
    from pywebgl import __version__ as _version

    renderer = ctx.renderer
    while hasattr(renderer, "inner"):  # wrappers (insight, timer queries) keep the real one
        renderer = renderer.inner
    name = type(renderer).__name__
    if name != "SoftwareRenderer":
        return f"pywebgl {_version} ({name})"
    path = "compiled Numba kernels" if getattr(renderer, "compiled", False) else "NumPy"
    return f"pywebgl {_version} software rasterizer ({path}), GLSL ES 1.00 compiled to NumPy"


class WEBGL_debug_renderer_info(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    UNMASKED_VENDOR_WEBGL = UNMASKED_VENDOR_WEBGL
    UNMASKED_RENDERER_WEBGL = UNMASKED_RENDERER_WEBGL

    # getParameter pnames this extension adds (ParameterAPI.getParameter reads them here)
    _parameters = {
        UNMASKED_VENDOR_WEBGL: unmasked_vendor,
        UNMASKED_RENDERER_WEBGL: unmasked_renderer,
    }


EXTENSION = Extension("WEBGL_debug_renderer_info", WEBGL_debug_renderer_info)
