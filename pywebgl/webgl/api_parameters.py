"""getParameter for every pname of the WebGL 1.0 spec's table (section 5.14.3), returning
the spec's types: Python bool/int/float/str, WebGL objects (or None), ``np.float32`` arrays
for Float32Array, ``np.int32`` arrays for Int32Array, ``np.uint32`` for Uint32Array and a list
of bools for COLOR_WRITEMASK."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.webgl import enums as E
from pywebgl.webgl import validate as V


def _f32(*values: float) -> np.ndarray:
    return np.array(values, dtype=np.float32)


def _i32(*values: int) -> np.ndarray:
    return np.array(values, dtype=np.int32)


def _bits(ctx: Any, index: int) -> int:
    """RED/GREEN/BLUE/ALPHA/DEPTH/STENCIL_BITS of the current framebuffer."""
    fb = ctx._framebuffers.framebuffer
    if fb is not None and V.framebuffer_status(fb, ctx._enabled_extensions) != (
        E.FRAMEBUFFER_COMPLETE
    ):
        return 0
    target = ctx._framebuffer_target("getParameter") if fb is not None else ctx._default_target()
    from pywebgl.webgl.formats import COLOR_FORMAT_BITS

    if index < 4:
        return COLOR_FORMAT_BITS[target.color_format][index] if target.color is not None else 0
    return target.depth_bits if index == 4 else target.stencil_bits


def _color_read(ctx: Any, index: int) -> int | None:
    """IMPLEMENTATION_COLOR_READ_FORMAT (0) / _TYPE (1): RGBA/FLOAT for a 32-bit float
    colour attachment (WEBGL_color_buffer_float), RGBA/HALF_FLOAT_OES for a half-float one
    (EXT_color_buffer_half_float), else RGBA/UNSIGNED_BYTE; an incomplete framebuffer is
    INVALID_OPERATION (as Chromium, conformance oes-texture-float)."""
    fb = ctx._framebuffers.framebuffer
    if fb is not None and V.framebuffer_status(fb, ctx._enabled_extensions) != (
        E.FRAMEBUFFER_COMPLETE
    ):
        ctx._error(E.INVALID_OPERATION, "getParameter: the framebuffer is incomplete")
        return None
    if index == 0:
        return E.RGBA
    fmt = ctx._read_format()
    if fmt in ("RGBA16F", "RGB16F"):
        return V.HALF_FLOAT_OES
    return E.FLOAT if fmt in V.FLOAT_COLOR_FORMATS else E.UNSIGNED_BYTE


def _table() -> dict[int, Callable[[Any], Any]]:
    def fx(c: Any) -> Any:
        return c._fixed

    t: dict[int, Callable[[Any], Any]] = {
        E.ACTIVE_TEXTURE: lambda c: E.TEXTURE0 + c._textures.active,
        E.ALIASED_LINE_WIDTH_RANGE: lambda c: _f32(*limits.ALIASED_LINE_WIDTH_RANGE),
        E.ALIASED_POINT_SIZE_RANGE: lambda c: _f32(*limits.ALIASED_POINT_SIZE_RANGE),
        E.RED_BITS: lambda c: _bits(c, 0),
        E.GREEN_BITS: lambda c: _bits(c, 1),
        E.BLUE_BITS: lambda c: _bits(c, 2),
        E.ALPHA_BITS: lambda c: _bits(c, 3),
        E.DEPTH_BITS: lambda c: _bits(c, 4),
        E.STENCIL_BITS: lambda c: _bits(c, 5),
        E.ARRAY_BUFFER_BINDING: lambda c: c._buffers.array_buffer,
        E.ELEMENT_ARRAY_BUFFER_BINDING: lambda c: c._vertex_array.element_array_buffer,
        E.BLEND: lambda c: fx(c).blend,
        E.BLEND_COLOR: lambda c: _f32(*fx(c).blend_color),
        E.BLEND_SRC_RGB: lambda c: fx(c).blend_func[0],
        E.BLEND_DST_RGB: lambda c: fx(c).blend_func[1],
        E.BLEND_SRC_ALPHA: lambda c: fx(c).blend_func[2],
        E.BLEND_DST_ALPHA: lambda c: fx(c).blend_func[3],
        E.BLEND_EQUATION_RGB: lambda c: fx(c).blend_equation[0],
        E.BLEND_EQUATION_ALPHA: lambda c: fx(c).blend_equation[1],
        E.COLOR_CLEAR_VALUE: lambda c: _f32(*c._clear_values.color),
        E.COLOR_WRITEMASK: lambda c: list(fx(c).color_mask),
        E.COMPRESSED_TEXTURE_FORMATS: lambda c: c._compressed_formats_enabled(),
        E.CULL_FACE: lambda c: fx(c).cull_face_enabled,
        E.CULL_FACE_MODE: lambda c: fx(c).cull_face,
        E.CURRENT_PROGRAM: lambda c: c._program.current,
        E.DEPTH_CLEAR_VALUE: lambda c: float(c._clear_values.depth),
        E.DEPTH_FUNC: lambda c: fx(c).depth_func,
        E.DEPTH_RANGE: lambda c: _f32(*fx(c).depth_range),
        E.DEPTH_TEST: lambda c: fx(c).depth_test,
        E.DEPTH_WRITEMASK: lambda c: fx(c).depth_mask,
        E.DITHER: lambda c: fx(c).dither,
        E.FRAMEBUFFER_BINDING: lambda c: c._framebuffers.framebuffer,
        E.FRONT_FACE: lambda c: fx(c).front_face,
        E.GENERATE_MIPMAP_HINT: lambda c: c._hints.generate_mipmap,
        E.IMPLEMENTATION_COLOR_READ_FORMAT: lambda c: _color_read(c, 0),
        E.IMPLEMENTATION_COLOR_READ_TYPE: lambda c: _color_read(c, 1),
        E.LINE_WIDTH: lambda c: float(fx(c).line_width),
        E.MAX_COMBINED_TEXTURE_IMAGE_UNITS: lambda c: limits.MAX_COMBINED_TEXTURE_IMAGE_UNITS,
        E.MAX_CUBE_MAP_TEXTURE_SIZE: lambda c: limits.MAX_CUBE_MAP_TEXTURE_SIZE,
        E.MAX_FRAGMENT_UNIFORM_VECTORS: lambda c: limits.MAX_FRAGMENT_UNIFORM_VECTORS,
        E.MAX_RENDERBUFFER_SIZE: lambda c: limits.MAX_RENDERBUFFER_SIZE,
        E.MAX_TEXTURE_IMAGE_UNITS: lambda c: limits.MAX_TEXTURE_IMAGE_UNITS,
        E.MAX_TEXTURE_SIZE: lambda c: limits.MAX_TEXTURE_SIZE,
        E.MAX_VARYING_VECTORS: lambda c: limits.MAX_VARYING_VECTORS,
        E.MAX_VERTEX_ATTRIBS: lambda c: limits.MAX_VERTEX_ATTRIBS,
        E.MAX_VERTEX_TEXTURE_IMAGE_UNITS: lambda c: limits.MAX_VERTEX_TEXTURE_IMAGE_UNITS,
        E.MAX_VERTEX_UNIFORM_VECTORS: lambda c: limits.MAX_VERTEX_UNIFORM_VECTORS,
        E.MAX_VIEWPORT_DIMS: lambda c: _i32(*limits.MAX_VIEWPORT_DIMS),
        E.PACK_ALIGNMENT: lambda c: c._pixel_store.pack_alignment,
        E.POLYGON_OFFSET_FACTOR: lambda c: float(fx(c).polygon_offset[0]),
        E.POLYGON_OFFSET_FILL: lambda c: fx(c).polygon_offset_fill,
        E.POLYGON_OFFSET_UNITS: lambda c: float(fx(c).polygon_offset[1]),
        E.RENDERBUFFER_BINDING: lambda c: c._framebuffers.renderbuffer,
        E.RENDERER: lambda c: limits.RENDERER,
        E.SAMPLE_BUFFERS: lambda c: 0,
        E.SAMPLE_COVERAGE_INVERT: lambda c: c._multisample.coverage_invert,
        E.SAMPLE_COVERAGE_VALUE: lambda c: float(c._multisample.coverage_value),
        E.SAMPLES: lambda c: 0,
        E.SAMPLE_ALPHA_TO_COVERAGE: lambda c: fx(c).sample_alpha_to_coverage,
        E.SAMPLE_COVERAGE: lambda c: fx(c).sample_coverage,
        E.SCISSOR_BOX: lambda c: _i32(*fx(c).scissor.box),
        E.SCISSOR_TEST: lambda c: fx(c).scissor.enabled,
        E.SHADING_LANGUAGE_VERSION: lambda c: limits.SHADING_LANGUAGE_VERSION,
        E.STENCIL_BACK_FAIL: lambda c: fx(c).stencil_back.fail,
        E.STENCIL_BACK_FUNC: lambda c: fx(c).stencil_back.func,
        E.STENCIL_BACK_PASS_DEPTH_FAIL: lambda c: fx(c).stencil_back.zfail,
        E.STENCIL_BACK_PASS_DEPTH_PASS: lambda c: fx(c).stencil_back.zpass,
        E.STENCIL_BACK_REF: lambda c: fx(c).stencil_back.ref,
        E.STENCIL_BACK_VALUE_MASK: lambda c: fx(c).stencil_back.value_mask,
        E.STENCIL_BACK_WRITEMASK: lambda c: fx(c).stencil_back.write_mask,
        E.STENCIL_CLEAR_VALUE: lambda c: c._clear_values.stencil,
        E.STENCIL_FAIL: lambda c: fx(c).stencil_front.fail,
        E.STENCIL_FUNC: lambda c: fx(c).stencil_front.func,
        E.STENCIL_PASS_DEPTH_FAIL: lambda c: fx(c).stencil_front.zfail,
        E.STENCIL_PASS_DEPTH_PASS: lambda c: fx(c).stencil_front.zpass,
        E.STENCIL_REF: lambda c: fx(c).stencil_front.ref,
        E.STENCIL_TEST: lambda c: fx(c).stencil_test,
        E.STENCIL_VALUE_MASK: lambda c: fx(c).stencil_front.value_mask,
        E.STENCIL_WRITEMASK: lambda c: fx(c).stencil_front.write_mask,
        E.SUBPIXEL_BITS: lambda c: limits.SUBPIXEL_BITS,
        E.TEXTURE_BINDING_2D: lambda c: c._textures.binding_2d[c._textures.active],
        E.TEXTURE_BINDING_CUBE_MAP: lambda c: c._textures.binding_cube[c._textures.active],
        E.UNPACK_ALIGNMENT: lambda c: c._pixel_store.unpack_alignment,
        E.UNPACK_COLORSPACE_CONVERSION_WEBGL: lambda c: c._pixel_store.unpack_colorspace_conversion,
        E.UNPACK_FLIP_Y_WEBGL: lambda c: c._pixel_store.unpack_flip_y,
        E.UNPACK_PREMULTIPLY_ALPHA_WEBGL: lambda c: c._pixel_store.unpack_premultiply_alpha,
        E.VENDOR: lambda c: limits.VENDOR,
        E.VERSION: lambda c: limits.VERSION,
        E.VIEWPORT: lambda c: _i32(*fx(c).viewport),
    }
    return t


PARAMETERS = _table()


class ParameterAPI:
    def getParameter(self: Any, pname: int) -> Any:
        p = V.to_int(pname, "pname")
        if (
            p == E.FRAGMENT_SHADER_DERIVATIVE_HINT_OES
            and self._extension_enabled("OES_standard_derivatives")
        ):
            return self._hints.fragment_shader_derivative
        for ext in self._extension_objects.values():  # pnames an enabled extension adds
            added = ext._parameters
            if p in added:
                return added[p](self)
        getter = PARAMETERS.get(p)
        if getter is None:
            self._error(E.INVALID_ENUM, f"getParameter: unknown pname {E.enum_name(p)}")
            return None
        return getter(self)
