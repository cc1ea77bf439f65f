"""getParameter on a WebGL 2 context: the ES 3.0 pnames (ES 3.0.6 tables 6.2-6.39, WebGL 2.0
section 5.29) before WebGL 1's table (``api_parameters.py``), which still answers the shared
ones.  Types as the WebGL 2.0 spec's table: GLint64 limits are Python ints, the bindings WebGL
objects or None."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from pywebgl import limits
from pywebgl.webgl import draw_buffers as DB
from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import validate as V

_LIMITS = (
    "MAX_3D_TEXTURE_SIZE", "MAX_ARRAY_TEXTURE_LAYERS", "MAX_COLOR_ATTACHMENTS",
    "MAX_COMBINED_FRAGMENT_UNIFORM_COMPONENTS", "MAX_COMBINED_UNIFORM_BLOCKS",
    "MAX_COMBINED_VERTEX_UNIFORM_COMPONENTS", "MAX_DRAW_BUFFERS", "MAX_ELEMENT_INDEX",
    "MAX_ELEMENTS_INDICES", "MAX_ELEMENTS_VERTICES", "MAX_FRAGMENT_INPUT_COMPONENTS",
    "MAX_FRAGMENT_UNIFORM_BLOCKS", "MAX_FRAGMENT_UNIFORM_COMPONENTS", "MAX_PROGRAM_TEXEL_OFFSET",
    "MAX_SAMPLES", "MAX_SERVER_WAIT_TIMEOUT", "MAX_TEXTURE_LOD_BIAS",
    "MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS", "MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS",
    "MAX_TRANSFORM_FEEDBACK_SEPARATE_COMPONENTS", "MAX_UNIFORM_BLOCK_SIZE",
    "MAX_UNIFORM_BUFFER_BINDINGS", "MAX_VARYING_COMPONENTS", "MAX_VERTEX_OUTPUT_COMPONENTS",
    "MAX_VERTEX_UNIFORM_BLOCKS", "MAX_VERTEX_UNIFORM_COMPONENTS", "MIN_PROGRAM_TEXEL_OFFSET",
    "UNIFORM_BUFFER_OFFSET_ALIGNMENT", "MAX_CLIENT_WAIT_TIMEOUT_WEBGL",
)


def _limit(name: str) -> Callable[[Any], Any]:
    value = getattr(limits, name)
    return lambda c: value


def _read_buffer(c: Any) -> int:
    fb = c._misc2.read_framebuffer
    return c._misc2.default_read_buffer if fb is None else fb._read_buffer


def _sampler(c: Any) -> Any:
    return c._units2.samplers[c._textures.active]


def _table() -> dict[int, Callable[[Any], Any]]:
    t: dict[int, Callable[[Any], Any]] = {getattr(E2, n): _limit(n) for n in _LIMITS}
    b, px = (lambda c: c._buffers2), (lambda c: c._pixel_store2)
    t.update({
        E.VERSION: lambda c: limits.WEBGL2_VERSION,
        E.SHADING_LANGUAGE_VERSION: lambda c: limits.WEBGL2_SHADING_LANGUAGE_VERSION,
        E2.COPY_READ_BUFFER_BINDING: lambda c: b(c).copy_read,
        E2.COPY_WRITE_BUFFER_BINDING: lambda c: b(c).copy_write,
        E2.PIXEL_PACK_BUFFER_BINDING: lambda c: b(c).pixel_pack,
        E2.PIXEL_UNPACK_BUFFER_BINDING: lambda c: b(c).pixel_unpack,
        E2.UNIFORM_BUFFER_BINDING: lambda c: b(c).uniform,
        E2.TRANSFORM_FEEDBACK_BUFFER_BINDING: lambda c: b(c).transform_feedback,
        E2.TRANSFORM_FEEDBACK_BINDING: lambda c: c._transform_feedback_binding,
        E2.TRANSFORM_FEEDBACK_ACTIVE: lambda c: c._transform_feedback._active,
        E2.TRANSFORM_FEEDBACK_PAUSED: lambda c: c._transform_feedback._paused,
        E2.VERTEX_ARRAY_BINDING: lambda c: c._vertex_array_binding,
        E2.READ_FRAMEBUFFER_BINDING: lambda c: c._misc2.read_framebuffer,
        E2.READ_BUFFER: _read_buffer,
        E2.RASTERIZER_DISCARD: lambda c: c._misc2.rasterizer_discard,
        E2.SAMPLER_BINDING: _sampler,
        E2.TEXTURE_BINDING_3D: lambda c: c._units2.binding_3d[c._textures.active],
        E2.TEXTURE_BINDING_2D_ARRAY: lambda c: c._units2.binding_2d_array[c._textures.active],
        E2.FRAGMENT_SHADER_DERIVATIVE_HINT: lambda c: c._hints.fragment_shader_derivative,
        E2.UNPACK_ROW_LENGTH: lambda c: px(c).unpack_row_length,
        E2.UNPACK_IMAGE_HEIGHT: lambda c: px(c).unpack_image_height,
        E2.UNPACK_SKIP_PIXELS: lambda c: px(c).unpack_skip_pixels,
        E2.UNPACK_SKIP_ROWS: lambda c: px(c).unpack_skip_rows,
        E2.UNPACK_SKIP_IMAGES: lambda c: px(c).unpack_skip_images,
        E2.PACK_ROW_LENGTH: lambda c: px(c).pack_row_length,
        E2.PACK_SKIP_PIXELS: lambda c: px(c).pack_skip_pixels,
        E2.PACK_SKIP_ROWS: lambda c: px(c).pack_skip_rows,
    })
    for i in range(limits.MAX_DRAW_BUFFERS):
        t[E2.DRAW_BUFFER0 + i] = DB._draw_buffer_reader(i)
    return t


PARAMETERS_WEBGL2 = _table()


class Webgl2ParameterAPI:
    def getParameter(self: Any, pname: int) -> Any:
        getter = PARAMETERS_WEBGL2.get(V.to_int(pname, "pname"))
        if getter is not None:
            return getter(self)
        return super().getParameter(pname)  # type: ignore[misc]
