"""Fixed-function state and getParameter.

Checklist (ES 2.0.25 sections 2.12, 3.4-3.5, 4.1, 4.2, 5.2, table 6.x; WebGL 1.0 sections
5.14.3, 6.10-6.13):
- [x] enable/disable/isEnabled for the nine capabilities; bad cap -> INVALID_ENUM
- [x] blendColor clamps; blendEquation(Separate) bad mode -> INVALID_ENUM
- [x] blendFunc(Separate) bad factor -> INVALID_ENUM; SRC_ALPHA_SATURATE as dst ->
      INVALID_ENUM; constant colour with constant alpha -> INVALID_OPERATION
- [x] clearColor/clearDepth clamp; clearStencil stored
- [x] colorMask, depthMask, stencilMask(Separate) (bad face -> INVALID_ENUM)
- [x] cullFace/frontFace/depthFunc bad enum -> INVALID_ENUM
- [x] depthRange zNear > zFar -> INVALID_OPERATION; values clamped
- [x] lineWidth <= 0 / NaN -> INVALID_VALUE
- [x] polygonOffset, sampleCoverage (value clamped)
- [x] stencilFunc(Separate)/stencilOp(Separate) bad enums -> INVALID_ENUM
- [x] viewport/scissor negative size -> INVALID_VALUE; viewport clamped to MAX_VIEWPORT_DIMS
- [x] hint: bad target/mode -> INVALID_ENUM; derivative hint only with the extension
- [x] a call that fails changes nothing
- [x] getParameter: every pname of the spec table answers with the right Python type;
      unknown pname -> INVALID_ENUM
"""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.webgl import enums as E
from pywebgl.webgl.api_parameters import PARAMETERS

from .conftest import errors

CAPS = ["BLEND", "CULL_FACE", "DEPTH_TEST", "DITHER", "POLYGON_OFFSET_FILL",
        "SAMPLE_ALPHA_TO_COVERAGE", "SAMPLE_COVERAGE", "SCISSOR_TEST", "STENCIL_TEST"]


@pytest.mark.parametrize("cap", CAPS)
def test_enable_disable(gl, cap):
    c = getattr(gl, cap)
    default = cap == "DITHER"
    assert gl.isEnabled(c) is default and gl.getParameter(c) is default
    gl.enable(c)
    assert gl.isEnabled(c) is True and gl.getParameter(c) is True
    gl.disable(c)
    assert gl.isEnabled(c) is False


def test_enable_bad_cap(gl):
    gl.enable(gl.TEXTURE_2D)
    gl.disable(gl.LINE_WIDTH)
    assert errors(gl) == [gl.INVALID_ENUM]
    assert gl.isEnabled(0x1234) is False
    assert errors(gl) == [gl.INVALID_ENUM]


def test_blend_state(gl):
    gl.blendColor(2.0, -1.0, 0.25, 0.5)
    assert np.allclose(gl.getParameter(gl.BLEND_COLOR), [1.0, 0.0, 0.25, 0.5])
    gl.blendEquation(gl.FUNC_SUBTRACT)
    assert gl.getParameter(gl.BLEND_EQUATION_RGB) == gl.FUNC_SUBTRACT
    assert gl.getParameter(gl.BLEND_EQUATION_ALPHA) == gl.FUNC_SUBTRACT
    gl.blendEquationSeparate(gl.FUNC_ADD, gl.FUNC_REVERSE_SUBTRACT)
    assert gl.getParameter(gl.BLEND_EQUATION) == gl.FUNC_ADD
    gl.blendEquation(0x8007)  # MIN_EXT is not WebGL 1.0
    assert errors(gl) == [gl.INVALID_ENUM]
    assert gl.getParameter(gl.BLEND_EQUATION_ALPHA) == gl.FUNC_REVERSE_SUBTRACT
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA)
    assert [gl.getParameter(p) for p in (gl.BLEND_SRC_RGB, gl.BLEND_DST_RGB, gl.BLEND_SRC_ALPHA,
            gl.BLEND_DST_ALPHA)] == [gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA] * 2
    gl.blendFuncSeparate(gl.ONE, gl.ZERO, gl.SRC_ALPHA_SATURATE, gl.ONE)
    assert gl.getParameter(gl.BLEND_SRC_ALPHA) == gl.SRC_ALPHA_SATURATE
    gl.blendFunc(gl.ONE, 0x1234)
    gl.blendFunc(gl.ONE, gl.SRC_ALPHA_SATURATE)
    assert errors(gl) == [gl.INVALID_ENUM]
    gl.blendFunc(gl.CONSTANT_COLOR, gl.CONSTANT_ALPHA)
    assert errors(gl) == [gl.INVALID_OPERATION]
    gl.blendFuncSeparate(gl.ONE_MINUS_CONSTANT_ALPHA, gl.CONSTANT_COLOR, gl.ONE, gl.ONE)
    assert errors(gl) == [gl.INVALID_OPERATION]
    gl.blendFuncSeparate(gl.ONE, gl.ONE, gl.CONSTANT_COLOR, gl.CONSTANT_ALPHA)  # alpha: fine
    assert gl.getParameter(gl.BLEND_SRC_ALPHA) == gl.CONSTANT_COLOR


def test_clear_values(gl):
    gl.clearColor(0.5, 2.0, -3.0, 1.0)
    v = gl.getParameter(gl.COLOR_CLEAR_VALUE)
    assert v.dtype == np.float32 and list(v) == [0.5, 1.0, 0.0, 1.0]
    gl.clearDepth(7.0)
    assert gl.getParameter(gl.DEPTH_CLEAR_VALUE) == 1.0
    gl.clearStencil(5)
    assert gl.getParameter(gl.STENCIL_CLEAR_VALUE) == 5
    with pytest.raises(TypeError):
        gl.clearColor("red", 0, 0, 0)


def test_masks(gl):
    gl.colorMask(True, False, 1, 0)
    assert gl.getParameter(gl.COLOR_WRITEMASK) == [True, False, True, False]
    gl.depthMask(False)
    assert gl.getParameter(gl.DEPTH_WRITEMASK) is False
    gl.stencilMask(0x0F)
    assert gl.getParameter(gl.STENCIL_WRITEMASK) == 0x0F
    assert gl.getParameter(gl.STENCIL_BACK_WRITEMASK) == 0x0F
    gl.stencilMaskSeparate(gl.BACK, 0x3)
    assert gl.getParameter(gl.STENCIL_BACK_WRITEMASK) == 0x3
    assert gl.getParameter(gl.STENCIL_WRITEMASK) == 0x0F
    gl.stencilMaskSeparate(gl.LEFT if hasattr(gl, "LEFT") else 0x0406, 1)
    assert errors(gl) == [gl.INVALID_ENUM]


def test_raster_state(gl):
    gl.cullFace(gl.FRONT)
    assert gl.getParameter(gl.CULL_FACE_MODE) == gl.FRONT
    gl.frontFace(gl.CW)
    assert gl.getParameter(gl.FRONT_FACE) == gl.CW
    gl.cullFace(gl.CW)
    gl.frontFace(gl.FRONT)
    assert errors(gl) == [gl.INVALID_ENUM]
    assert gl.getParameter(gl.CULL_FACE_MODE) == gl.FRONT
    gl.lineWidth(1.0)
    assert gl.getParameter(gl.LINE_WIDTH) == 1.0
    gl.lineWidth(0)
    gl.lineWidth(float("nan"))
    assert errors(gl) == [gl.INVALID_VALUE]
    gl.polygonOffset(1.5, 2.0)
    assert gl.getParameter(gl.POLYGON_OFFSET_FACTOR) == 1.5
    assert gl.getParameter(gl.POLYGON_OFFSET_UNITS) == 2.0
    gl.sampleCoverage(3.0, True)
    assert gl.getParameter(gl.SAMPLE_COVERAGE_VALUE) == 1.0
    assert gl.getParameter(gl.SAMPLE_COVERAGE_INVERT) is True


def test_depth_state(gl):
    for f in range(gl.NEVER, gl.ALWAYS + 1):
        gl.depthFunc(f)
        assert gl.getParameter(gl.DEPTH_FUNC) == f
    gl.depthFunc(gl.KEEP)
    assert errors(gl) == [gl.INVALID_ENUM]
    gl.depthRange(-1.0, 0.5)
    assert list(gl.getParameter(gl.DEPTH_RANGE)) == [0.0, 0.5]
    gl.depthRange(0.75, 0.25)
    assert errors(gl) == [gl.INVALID_OPERATION]
    assert list(gl.getParameter(gl.DEPTH_RANGE)) == [0.0, 0.5]
    gl.depthRange(20, 10)  # compared as given, not after clamping (both would clamp to 1)
    assert errors(gl) == [gl.INVALID_OPERATION]
    gl.depthRange(10, 20)
    assert list(gl.getParameter(gl.DEPTH_RANGE)) == [1.0, 1.0]
    gl.depthRange(-5, -5)
    assert list(gl.getParameter(gl.DEPTH_RANGE)) == [0.0, 0.0]


def test_stencil_state(gl):
    gl.stencilFunc(gl.EQUAL, 3, 0xF0)
    for p, v in ((gl.STENCIL_FUNC, gl.EQUAL), (gl.STENCIL_REF, 3), (gl.STENCIL_VALUE_MASK, 0xF0),
                 (gl.STENCIL_BACK_FUNC, gl.EQUAL), (gl.STENCIL_BACK_REF, 3),
                 (gl.STENCIL_BACK_VALUE_MASK, 0xF0)):
        assert gl.getParameter(p) == v
    gl.stencilFuncSeparate(gl.BACK, gl.NEVER, 1, 0xFF)
    assert gl.getParameter(gl.STENCIL_BACK_FUNC) == gl.NEVER
    assert gl.getParameter(gl.STENCIL_FUNC) == gl.EQUAL
    gl.stencilOp(gl.INCR, gl.DECR_WRAP, gl.INVERT)
    assert [gl.getParameter(p) for p in (gl.STENCIL_FAIL, gl.STENCIL_PASS_DEPTH_FAIL,
            gl.STENCIL_PASS_DEPTH_PASS)] == [gl.INCR, gl.DECR_WRAP, gl.INVERT]
    gl.stencilOpSeparate(gl.FRONT, gl.ZERO, gl.REPLACE, gl.KEEP)
    assert gl.getParameter(gl.STENCIL_BACK_FAIL) == gl.INCR
    assert gl.getParameter(gl.STENCIL_FAIL) == gl.ZERO
    gl.stencilFunc(gl.KEEP, 0, 0)
    gl.stencilFuncSeparate(gl.CW, gl.LESS, 0, 0)
    gl.stencilOp(gl.KEEP, gl.LESS, gl.KEEP)
    gl.stencilOpSeparate(0, gl.KEEP, gl.KEEP, gl.KEEP)
    assert errors(gl) == [gl.INVALID_ENUM]
    gl.stencilMask(-1)  # GLuint: wraps to 0xFFFFFFFF
    assert gl.getParameter(gl.STENCIL_WRITEMASK) == 0xFFFFFFFF


def test_viewport_scissor(gl):
    assert list(gl.getParameter(gl.VIEWPORT)) == [0, 0, 8, 6]
    assert list(gl.getParameter(gl.SCISSOR_BOX)) == [0, 0, 8, 6]
    gl.viewport(-1, 2, 100000, 3)
    v = gl.getParameter(gl.VIEWPORT)
    assert v.dtype == np.int32 and list(v) == [-1, 2, 8192, 3]
    gl.viewport(0, 0, -1, 1)
    gl.scissor(0, 0, 1, -1)
    assert errors(gl) == [gl.INVALID_VALUE]
    gl.scissor(1, 2, 3, 4)
    assert list(gl.getParameter(gl.SCISSOR_BOX)) == [1, 2, 3, 4]


def test_hint(gl):
    gl.hint(gl.GENERATE_MIPMAP_HINT, gl.NICEST)
    assert gl.getParameter(gl.GENERATE_MIPMAP_HINT) == gl.NICEST
    gl.hint(gl.GENERATE_MIPMAP_HINT, gl.LINEAR)
    gl.hint(E.FRAGMENT_SHADER_DERIVATIVE_HINT_OES, gl.FASTEST)  # extension not enabled
    assert errors(gl) == [gl.INVALID_ENUM]
    gl.getParameter(E.FRAGMENT_SHADER_DERIVATIVE_HINT_OES)
    assert errors(gl) == [gl.INVALID_ENUM]
    ext = gl.getExtension("OES_standard_derivatives")
    gl.hint(ext.FRAGMENT_SHADER_DERIVATIVE_HINT_OES, gl.FASTEST)
    assert gl.getParameter(ext.FRAGMENT_SHADER_DERIVATIVE_HINT_OES) == gl.FASTEST


# pname -> expected Python type of the answer on a fresh context (WebGL 1.0 section 5.14.3)
TYPES = {
    "ACTIVE_TEXTURE": int, "ALIASED_LINE_WIDTH_RANGE": "f32:2", "ALIASED_POINT_SIZE_RANGE": "f32:2",
    "ALPHA_BITS": int, "ARRAY_BUFFER_BINDING": None, "BLEND": bool, "BLEND_COLOR": "f32:4",
    "BLEND_DST_ALPHA": int, "BLEND_DST_RGB": int, "BLEND_EQUATION": int,
    "BLEND_EQUATION_ALPHA": int, "BLEND_EQUATION_RGB": int, "BLEND_SRC_ALPHA": int,
    "BLEND_SRC_RGB": int, "BLUE_BITS": int, "COLOR_CLEAR_VALUE": "f32:4", "COLOR_WRITEMASK": list,
    "COMPRESSED_TEXTURE_FORMATS": "u32:0", "CULL_FACE": bool, "CULL_FACE_MODE": int,
    "CURRENT_PROGRAM": None, "DEPTH_BITS": int, "DEPTH_CLEAR_VALUE": float, "DEPTH_FUNC": int,
    "DEPTH_RANGE": "f32:2", "DEPTH_TEST": bool, "DEPTH_WRITEMASK": bool, "DITHER": bool,
    "ELEMENT_ARRAY_BUFFER_BINDING": None, "FRAMEBUFFER_BINDING": None, "FRONT_FACE": int,
    "GENERATE_MIPMAP_HINT": int, "GREEN_BITS": int, "IMPLEMENTATION_COLOR_READ_FORMAT": int,
    "IMPLEMENTATION_COLOR_READ_TYPE": int, "LINE_WIDTH": float,
    "MAX_COMBINED_TEXTURE_IMAGE_UNITS": int, "MAX_CUBE_MAP_TEXTURE_SIZE": int,
    "MAX_FRAGMENT_UNIFORM_VECTORS": int, "MAX_RENDERBUFFER_SIZE": int,
    "MAX_TEXTURE_IMAGE_UNITS": int, "MAX_TEXTURE_SIZE": int, "MAX_VARYING_VECTORS": int,
    "MAX_VERTEX_ATTRIBS": int, "MAX_VERTEX_TEXTURE_IMAGE_UNITS": int,
    "MAX_VERTEX_UNIFORM_VECTORS": int, "MAX_VIEWPORT_DIMS": "i32:2", "PACK_ALIGNMENT": int,
    "POLYGON_OFFSET_FACTOR": float, "POLYGON_OFFSET_FILL": bool, "POLYGON_OFFSET_UNITS": float,
    "RED_BITS": int, "RENDERBUFFER_BINDING": None, "RENDERER": str, "SAMPLE_BUFFERS": int,
    "SAMPLE_COVERAGE_INVERT": bool, "SAMPLE_COVERAGE_VALUE": float, "SAMPLES": int,
    "SCISSOR_BOX": "i32:4", "SCISSOR_TEST": bool, "SHADING_LANGUAGE_VERSION": str,
    "STENCIL_BACK_FAIL": int, "STENCIL_BACK_FUNC": int, "STENCIL_BACK_PASS_DEPTH_FAIL": int,
    "STENCIL_BACK_PASS_DEPTH_PASS": int, "STENCIL_BACK_REF": int, "STENCIL_BACK_VALUE_MASK": int,
    "STENCIL_BACK_WRITEMASK": int, "STENCIL_BITS": int, "STENCIL_CLEAR_VALUE": int,
    "STENCIL_FAIL": int, "STENCIL_FUNC": int, "STENCIL_PASS_DEPTH_FAIL": int,
    "STENCIL_PASS_DEPTH_PASS": int, "STENCIL_REF": int, "STENCIL_TEST": bool,
    "STENCIL_VALUE_MASK": int, "STENCIL_WRITEMASK": int, "SUBPIXEL_BITS": int,
    "TEXTURE_BINDING_2D": None, "TEXTURE_BINDING_CUBE_MAP": None, "UNPACK_ALIGNMENT": int,
    "UNPACK_COLORSPACE_CONVERSION_WEBGL": int, "UNPACK_FLIP_Y_WEBGL": bool,
    "UNPACK_PREMULTIPLY_ALPHA_WEBGL": bool, "VENDOR": str, "VERSION": str, "VIEWPORT": "i32:4",
}  # fmt: skip


def test_get_parameter_table_complete():
    names = {E.ENUM_NAMES[p] for p in PARAMETERS}
    expected = {n for n in TYPES if n not in ("BLEND_EQUATION",)}  # alias of _RGB
    assert expected <= names | {"BLEND_EQUATION_RGB"}


@pytest.mark.parametrize("name", sorted(TYPES))
def test_get_parameter_types(gl, name):
    value = gl.getParameter(getattr(gl, name))
    want = TYPES[name]
    if want is None:
        assert value is None
    elif isinstance(want, str):
        kind, n = want.split(":")
        assert isinstance(value, np.ndarray) and value.shape == (int(n),)
        assert value.dtype == {"f32": np.float32, "i32": np.int32, "u32": np.uint32}[kind]
    elif want is list:
        assert value == [True, True, True, True]
    else:
        assert type(value) is want, (name, value)


def test_get_parameter_defaults(gl):
    assert gl.getParameter(gl.ACTIVE_TEXTURE) == gl.TEXTURE0
    assert gl.getParameter(gl.BLEND_SRC_RGB) == gl.ONE and gl.getParameter(gl.BLEND_DST_RGB) == 0
    assert gl.getParameter(gl.CULL_FACE_MODE) == gl.BACK and gl.getParameter(gl.FRONT_FACE) == gl.CCW
    assert gl.getParameter(gl.DEPTH_FUNC) == gl.LESS
    assert gl.getParameter(gl.STENCIL_VALUE_MASK) == 0xFFFFFFFF
    assert gl.getParameter(gl.STENCIL_FUNC) == gl.ALWAYS
    assert gl.getParameter(gl.IMPLEMENTATION_COLOR_READ_FORMAT) == gl.RGBA
    assert gl.getParameter(gl.IMPLEMENTATION_COLOR_READ_TYPE) == gl.UNSIGNED_BYTE
    assert gl.getParameter(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL) == gl.BROWSER_DEFAULT_WEBGL
    assert gl.getParameter(gl.PACK_ALIGNMENT) == 4 and gl.getParameter(gl.UNPACK_ALIGNMENT) == 4
    assert gl.getParameter(gl.RED_BITS) == 8 and gl.getParameter(gl.DEPTH_BITS) == 24
    assert gl.getParameter(gl.STENCIL_BITS) == 8  # fixture asks for a stencil buffer
    assert gl.getParameter(gl.VENDOR) == "pywebgl"


def test_get_parameter_bad_pname(gl):
    assert gl.getParameter(0x1234) is None
    assert gl.getParameter(gl.TEXTURE_2D) is None
    assert errors(gl) == [gl.INVALID_ENUM]
