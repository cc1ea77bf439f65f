"""WebGL 1 extensions: one module each, one registry.

Every extension lives in its own module here, named after it in lower case
(``angle_instanced_arrays.py`` for ANGLE_instanced_arrays).  A module defines the extension
object's class (named exactly as WebGL names it, holding the extension's constants and methods)
and a module-level ``EXTENSION = Extension(name, factory)``.  ``_MODULES`` below lists the
modules in the order ``getSupportedExtensions()`` reports them.

What the registry owns is small: which names exist, and how an extension object is made for a
context.  The state an extension adds lives where the rest of that state lives (``state.py``,
``objects.py``), checked by the API mixins through ``ctx._extension_enabled(name)``; the GLSL
side of an extension (``#extension``, its ``GL_*`` macro, built-ins) is the compiler's table
``pywebgl.glsl.preprocess.SUPPORTED_EXTENSIONS``, fed with the names enabled on the context
(WebGL 1.0 section 5.14.14: a shader sees an extension only once ``getExtension`` enabled it).

``getExtension`` returns the same object on every call for a context (WebGL 1.0 section 5.14.14)
until the context is lost and restored, when extension objects other than WEBGL_lose_context are
forgotten (``context_loss.py``).  Methods of an extension object of a lost context do nothing and
return ``None`` (``ExtensionObject._live()``), as WebGL 1.0 section 5.15.2 says for the
context's own methods.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

__all__ = ["Extension", "ExtensionObject", "REGISTRY", "extension_names", "lookup"]


@dataclass(frozen=True)
class Extension:
    """One extension: its WebGL name and how its object is made for a context."""

    name: str
    factory: Callable[[Any], object]  # context -> the extension object


class ExtensionObject:
    """Base of extension objects: keeps the context they were obtained from.

    Subclasses hold the extension's constants as class attributes and its methods as plain
    methods, which report errors through ``self._gl._error`` as the context's own do.
    ``_parameters`` maps the getParameter pnames the extension adds to ``fn(ctx) -> value``;
    ``ParameterAPI.getParameter`` answers them while the extension is enabled.
    """

    _parameters: dict[int, Any] = {}

    def __init__(self, gl: Any) -> None:
        self._gl = gl

    def _live(self) -> Any:
        """The context, or None when it is lost (extension methods then do nothing)."""
        gl = self._gl
        return None if gl.isContextLost() else gl


# getSupportedExtensions() order.  Chromium sorts its list alphabetically; so do we.
_MODULES: tuple[str, ...] = (
    "angle_instanced_arrays",
    "ext_blend_minmax",
    "ext_clip_control",
    "ext_color_buffer_float",
    "ext_color_buffer_half_float",
    "ext_depth_clamp",
    "ext_disjoint_timer_query",
    "ext_disjoint_timer_query_webgl2",
    "ext_float_blend",
    "ext_frag_depth",
    "ext_polygon_offset_clamp",
    "ext_shader_texture_lod",
    "ext_srgb",
    "ext_texture_compression_bptc",
    "ext_texture_compression_rgtc",
    "ext_texture_filter_anisotropic",
    "ext_texture_mirror_clamp_to_edge",
    "khr_parallel_shader_compile",
    "oes_element_index_uint",
    "oes_fbo_render_mipmap",
    "oes_standard_derivatives",
    "oes_texture_float",
    "oes_texture_float_linear",
    "oes_texture_half_float",
    "oes_texture_half_float_linear",
    "oes_vertex_array_object",
    "stackgl_destroy_context",
    "stackgl_resize_drawingbuffer",
    "webgl_color_buffer_float",
    "webgl_compressed_texture_astc",
    "webgl_compressed_texture_etc",
    "webgl_compressed_texture_etc1",
    "webgl_compressed_texture_s3tc",
    "webgl_compressed_texture_s3tc_srgb",
    "webgl_debug_renderer_info",
    "webgl_debug_shaders",
    "webgl_depth_texture",
    "webgl_draw_buffers",
    "webgl_lose_context",
    "webgl_multi_draw",
    "webgl_polygon_mode",
)


# The modules whose extension a WebGL 2 context offers as well (Chromium's WebGL 2 list that
# pywebgl implements).  The WebGL 1 extensions whose functionality ES 3.0 made core are not
# offered there (WebGL 2.0 section 5.43 "Differences": OES_vertex_array_object,
# ANGLE_instanced_arrays, WEBGL_draw_buffers, OES_texture_float, OES_texture_half_float,
# OES_element_index_uint, EXT_blend_minmax, EXT_frag_depth, EXT_shader_texture_lod,
# OES_standard_derivatives, EXT_sRGB, WEBGL_depth_texture, OES_fbo_render_mipmap, and the
# colour-buffer extensions EXT_color_buffer_float replaces); EXT_color_buffer_float is
# WebGL 2 only.
_WEBGL2_MODULES: tuple[str, ...] = (
    "ext_clip_control",
    "ext_color_buffer_float",
    "ext_color_buffer_half_float",
    "ext_depth_clamp",
    "ext_disjoint_timer_query_webgl2",
    "ext_float_blend",
    "ext_polygon_offset_clamp",
    "ext_texture_compression_bptc",
    "ext_texture_compression_rgtc",
    "ext_texture_filter_anisotropic",
    "ext_texture_mirror_clamp_to_edge",
    "khr_parallel_shader_compile",
    "oes_texture_float_linear",
    "stackgl_destroy_context",
    "stackgl_resize_drawingbuffer",
    "webgl_compressed_texture_astc",
    "webgl_compressed_texture_etc",
    "webgl_compressed_texture_etc1",
    "webgl_compressed_texture_s3tc",
    "webgl_compressed_texture_s3tc_srgb",
    "webgl_debug_renderer_info",
    "webgl_debug_shaders",
    "webgl_lose_context",
    "webgl_multi_draw",
    "webgl_polygon_mode",
)
_WEBGL2_ONLY = frozenset({"ext_color_buffer_float", "ext_disjoint_timer_query_webgl2"})


def _load(modules: tuple[str, ...]) -> dict[str, Extension]:
    found: dict[str, Extension] = {}
    for module_name in modules:
        module = importlib.import_module(f"{__name__}.{module_name}")
        ext: Extension = module.EXTENSION
        found[ext.name] = ext
    return dict(sorted(found.items()))


REGISTRY: dict[str, Extension] = _load(tuple(m for m in _MODULES if m not in _WEBGL2_ONLY))
#: what a WebGL 2 context offers
REGISTRY_WEBGL2: dict[str, Extension] = _load(_WEBGL2_MODULES)
_REGISTRIES = {"webgl": REGISTRY, "webgl2": REGISTRY_WEBGL2}


def extension_names(kind: str = "webgl") -> list[str]:
    """Every extension a context of ``kind`` ("webgl" or "webgl2") offers, in
    getSupportedExtensions() order."""
    return list(_REGISTRIES[kind])


def lookup(name: str, kind: str = "webgl") -> Extension | None:
    """The extension called ``name`` offered on a ``kind`` context, compared ASCII
    case-insensitively (WebGL 1.0 5.14.14)."""
    folded = name.lower()
    for ext_name, ext in _REGISTRIES[kind].items():
        if ext_name.lower() == folded:
            return ext
    return None
