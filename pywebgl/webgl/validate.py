"""Validation helpers shared by the entry points: argument conversion (TypeError where the
WebGL IDL throws), enum sets, GLSL identifier rules (WebGL 1.0 sections 6.20-6.22) and the
completeness rules of textures (ES 2.0.25 section 3.7.10 + WebGL 1.0 section 5.14.8 NPOT
restrictions) and framebuffers (ES 2.0.25 section 4.4.5 + WebGL 1.0 section 6.6)."""

from __future__ import annotations

import array
import math
import operator
import re
from typing import Any

import numpy as np

from pywebgl.webgl import enums as E
from pywebgl.webgl import formats_webgl2
from pywebgl.webgl.objects import (
    CUBE_FACES,
    Attachment,
    WebGLFramebuffer,
    WebGLRenderbuffer,
    WebGLTexture,
)

DRAW_MODES = frozenset(range(E.POINTS, E.TRIANGLE_FAN + 1))
BUFFER_TARGETS = frozenset({E.ARRAY_BUFFER, E.ELEMENT_ARRAY_BUFFER})
BUFFER_USAGES = frozenset({E.STREAM_DRAW, E.STATIC_DRAW, E.DYNAMIC_DRAW})
ATTRIB_TYPES = {E.BYTE: 1, E.UNSIGNED_BYTE: 1, E.SHORT: 2, E.UNSIGNED_SHORT: 2, E.FLOAT: 4}
COMPARE_FUNCS = frozenset(range(E.NEVER, E.ALWAYS + 1))
STENCIL_OPS = frozenset(
    {E.KEEP, E.ZERO, E.REPLACE, E.INCR, E.DECR, E.INVERT, E.INCR_WRAP, E.DECR_WRAP}
)
FACES = frozenset({E.FRONT, E.BACK, E.FRONT_AND_BACK})
BLEND_EQUATIONS = frozenset({E.FUNC_ADD, E.FUNC_SUBTRACT, E.FUNC_REVERSE_SUBTRACT})
BLEND_FACTORS = frozenset(
    {
        E.ZERO, E.ONE, E.SRC_COLOR, E.ONE_MINUS_SRC_COLOR, E.DST_COLOR, E.ONE_MINUS_DST_COLOR,
        E.SRC_ALPHA, E.ONE_MINUS_SRC_ALPHA, E.DST_ALPHA, E.ONE_MINUS_DST_ALPHA,
        E.CONSTANT_COLOR, E.ONE_MINUS_CONSTANT_COLOR, E.CONSTANT_ALPHA,
        E.ONE_MINUS_CONSTANT_ALPHA, E.SRC_ALPHA_SATURATE,
    }
)  # fmt: skip
CONSTANT_COLOR_FACTORS = frozenset({E.CONSTANT_COLOR, E.ONE_MINUS_CONSTANT_COLOR})
CONSTANT_ALPHA_FACTORS = frozenset({E.CONSTANT_ALPHA, E.ONE_MINUS_CONSTANT_ALPHA})
CAPABILITIES = frozenset(
    {
        E.BLEND, E.CULL_FACE, E.DEPTH_TEST, E.DITHER, E.POLYGON_OFFSET_FILL,
        E.SAMPLE_ALPHA_TO_COVERAGE, E.SAMPLE_COVERAGE, E.SCISSOR_TEST, E.STENCIL_TEST,
    }
)  # fmt: skip
TEXTURE_IMAGE_TARGETS = frozenset({E.TEXTURE_2D, *CUBE_FACES})
MIN_FILTERS = frozenset(
    {E.NEAREST, E.LINEAR, E.NEAREST_MIPMAP_NEAREST, E.LINEAR_MIPMAP_NEAREST,
     E.NEAREST_MIPMAP_LINEAR, E.LINEAR_MIPMAP_LINEAR}
)  # fmt: skip
MAG_FILTERS = frozenset({E.NEAREST, E.LINEAR})
WRAP_MODES = frozenset({E.REPEAT, E.CLAMP_TO_EDGE, E.MIRRORED_REPEAT})
ATTACHMENT_POINTS = frozenset(
    {E.COLOR_ATTACHMENT0, E.DEPTH_ATTACHMENT, E.STENCIL_ATTACHMENT, E.DEPTH_STENCIL_ATTACHMENT}
)
RENDERBUFFER_FORMATS = frozenset(
    {E.RGBA4, E.RGB565, E.RGB5_A1, E.DEPTH_COMPONENT16, E.STENCIL_INDEX8, E.DEPTH_STENCIL}
)


# -- argument conversion ----------------------------------------------------------------------
def to_int(value: Any, what: str = "argument") -> int:
    """A GLint/GLsizei/GLenum argument converted as WebIDL ``long`` (ToInt32): numbers are
    truncated towards zero and wrapped modulo 2**32, NaN and infinities become 0.  So
    ``0xFFFFFFFF`` arrives as -1 (INVALID_VALUE for a count) exactly as in a browser; a
    non-number raises TypeError."""
    if type(value) is int and -0x80000000 <= value <= 0x7FFFFFFF:  # the common case, exact
        return value
    return _wrap32(to_intptr(value, what))


def to_intptr(value: Any, what: str = "argument") -> int:
    """A GLintptr/GLsizeiptr argument (WebIDL ``long long``): truncated, not wrapped."""
    if type(value) is int:
        return value
    if isinstance(value, (bool, np.bool_)):
        return int(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        if math.isnan(value) or math.isinf(value):
            return 0  # WebIDL ToInt32/ToInt64 of NaN/inf
        return int(value)  # WebIDL truncates towards zero
    if isinstance(value, np.ndarray) and value.ndim == 0:  # a NumPy 0-d array
        return to_intptr(value.item(), what)
    if _number_like(value):  # Fraction, Decimal, other numeric types
        try:
            return int(operator.index(value))
        except TypeError:
            return to_intptr(float(value), what)
    raise TypeError(f"{what} must be a number, got {type(value).__name__}")


def _number_like(value: Any) -> bool:
    """A scalar numeric object that is not a str/bytes/sequence (WebIDL would ToNumber it)."""
    if isinstance(value, (str, bytes, bytearray, np.ndarray)) or hasattr(value, "__len__"):
        return False
    return hasattr(value, "__index__") or hasattr(value, "__float__")


def _wrap32(v: int) -> int:
    v &= 0xFFFFFFFF
    return v - (1 << 32) if v >= 1 << 31 else v


def to_float(value: Any, what: str = "argument") -> float:
    if type(value) is float:
        return value
    if isinstance(value, (bool, int, float, np.integer, np.floating, np.bool_)):
        try:
            return float(value)
        except OverflowError:  # an int beyond the double range: a JS number would be +-inf
            return math.inf if value > 0 else -math.inf
    if isinstance(value, np.ndarray) and value.ndim == 0:
        return to_float(value.item(), what)
    if _number_like(value):
        return float(value)
    raise TypeError(f"{what} must be a number, got {type(value).__name__}")


def to_bool(value: Any) -> bool:
    """GLboolean: JavaScript ToBoolean (any object, e.g. an array, is true)."""
    if value is None:
        return False
    try:
        return bool(value)
    except (TypeError, ValueError):  # NumPy arrays refuse truthiness; JS objects are true
        return True


def clampf(value: Any, what: str = "argument") -> float:
    """GLclampf: clamped to [0, 1] (ES 2.0.25 section 2.3); NaN becomes 0."""
    v = to_float(value, what)
    if math.isnan(v):
        return 0.0
    return min(max(v, 0.0), 1.0)


def buffer_bytes(data: Any) -> np.ndarray | None:
    """A BufferSource (NumPy array, bytes, bytearray, memoryview, array.array) as flat uint8.

    Returns None for anything else (the caller raises TypeError)."""
    # one copy of the caller's bytes (the buffer keeps its own; later changes to the source
    # must not reach it)
    if isinstance(data, np.ndarray):
        flat = np.ascontiguousarray(data).reshape(-1)
        return np.array(flat.view(np.uint8), dtype=np.uint8, copy=True)
    if isinstance(data, (bytes, bytearray, memoryview, array.array)):
        return np.array(np.frombuffer(memoryview(data).cast("B"), dtype=np.uint8), copy=True)
    return None


def float_sequence(values: Any, what: str = "value") -> np.ndarray:
    """Float32List (Float32Array or sequence of numbers) -> float32 1-D array."""
    if isinstance(values, (str, bytes)) or values is None:
        raise TypeError(f"{what} must be a Float32Array or a sequence of numbers")
    if isinstance(values, np.ndarray) and values.dtype.kind not in "biuf":
        raise TypeError(f"{what} must be a Float32Array or a sequence of numbers")
    try:
        with np.errstate(over="ignore"):  # doubles beyond float32 become +-inf, as in JS
            arr = np.asarray(values, dtype=np.float32)
    except OverflowError:  # ints beyond the double range in a sequence: convert one by one
        arr = np.array([to_float(v, what) for v in values], dtype=np.float32)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{what} must be a Float32Array or a sequence of numbers") from exc
    return arr.reshape(-1)


def int_sequence(values: Any, what: str = "value") -> np.ndarray:
    if isinstance(values, (str, bytes)) or values is None:
        raise TypeError(f"{what} must be an Int32Array or a sequence of numbers")
    try:
        arr = np.asarray(values)
        if arr.dtype.kind not in "biuf":  # complex, strings, objects: not numbers
            raise TypeError(f"{what} must be an Int32Array or a sequence of numbers")
        if arr.dtype.kind == "f":
            # WebIDL ToInt32 per element: NaN/inf -> 0, truncate, wrap modulo 2**32
            arr = np.where(np.isfinite(arr), np.trunc(arr), 0.0)
            arr = np.fmod(arr, 2.0**32).astype(np.int64)
        arr = arr.astype(np.int64).astype(np.int32)
    except OverflowError:  # ints beyond 64 bits in a sequence: WebIDL ToInt32 one by one
        arr = np.array([to_int(v, what) for v in values], dtype=np.int32)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{what} must be an Int32Array or a sequence of numbers") from exc
    return arr.reshape(-1)


# -- names (WebGL 1.0 sections 6.20-6.22) ------------------------------------------------------
# WebGL 1.0 section 6.20: the GLSL ES source character set.  Quotes, backslash, '$', '@' and
# '`' are outside it (conformance invalid-passed-params checks each of them).
_GLSL_CHARS = re.compile(r"[A-Za-z0-9_.\[\] \t\n\v\f\r!#%&()*+,\-/:;<=>?^{|}~]*")
MAX_NAME_LENGTH = 256


def name_error(name: str) -> str | None:
    """'length' / 'chars' when a name passed to the API is invalid (INVALID_VALUE)."""
    if len(name) > MAX_NAME_LENGTH:
        return "length"
    if not _GLSL_CHARS.fullmatch(name):
        return "chars"
    return None


def is_reserved_name(name: str) -> bool:
    return name.startswith("webgl_") or name.startswith("_webgl_")


# -- textures -----------------------------------------------------------------------------------
def is_pot(n: int) -> bool:
    return n > 0 and (n & (n - 1)) == 0


def max_level(size: int) -> int:
    """log2 of the largest size: the highest legal level number."""
    return max(int(size).bit_length() - 1, 0)


def _mip_complete(levels: dict, base_w: int, base_h: int, fmt: int, gl_type: int) -> bool:
    w, h, level = base_w, base_h, 0
    while True:
        lv = levels.get(level)
        if lv is None or lv.width != w or lv.height != h:
            return False
        if lv.internal_format != fmt or lv.type != gl_type:
            return False
        if w == 1 and h == 1:
            return True
        w, h, level = max(w // 2, 1), max(h // 2, 1), level + 1


def texture_complete(tex: WebGLTexture, npot_ok: bool = False) -> bool:
    """ES 2.0.25 section 3.7.10 plus WebGL's NPOT rule (section 5.14.8 / ES 3.8.2);
    ``npot_ok``: a WebGL 2 context, where ES 3.0 has no NPOT restriction."""
    if not tex._faces:
        return False
    base = tex._faces[0].get(0)
    if base is None or base.width == 0 or base.height == 0:
        return False
    if tex._target == E.TEXTURE_CUBE_MAP:
        if base.width != base.height:
            return False
        for face in tex._faces:
            lv = face.get(0)
            if lv is None or (lv.width, lv.height) != (base.width, base.height):
                return False
            if lv.internal_format != base.internal_format or lv.type != base.type:
                return False
    mipmapped = tex._min_filter not in (E.NEAREST, E.LINEAR)
    npot = not (is_pot(base.width) and is_pot(base.height))
    if npot and not npot_ok and (
        mipmapped or tex._wrap_s != E.CLAMP_TO_EDGE or tex._wrap_t != E.CLAMP_TO_EDGE
    ):
        return False
    if mipmapped:
        for face in tex._faces:
            if not _mip_complete(face, base.width, base.height, base.internal_format, base.type):
                return False
    return True


# -- framebuffers -------------------------------------------------------------------------------
# the unsized colour-renderable (format, type) pairs: the same in WebGL 1 and 2
COLOR_RENDERABLE_TEXTURE = formats_webgl2.COLOR_RENDERABLE_TEXTURE
COLOR_RENDERABLE_RB = {E.RGBA4: "RGBA4", E.RGB565: "RGB565", E.RGB5_A1: "RGB5_A1"}
# attachment point -> the one renderbuffer format WebGL 1.0 section 6.6 allows there
DEPTH_STENCIL_POINT_FORMATS = {
    E.DEPTH_ATTACHMENT: E.DEPTH_COMPONENT16,
    E.STENCIL_ATTACHMENT: E.STENCIL_INDEX8,
    E.DEPTH_STENCIL_ATTACHMENT: E.DEPTH_STENCIL,
}


def attachment_size(att: Attachment) -> tuple[int, int] | None:
    obj = att.obj
    if isinstance(obj, WebGLRenderbuffer):
        return obj._width, obj._height
    lv = obj._level(att.tex_target, att.level)
    return None if lv is None else (lv.width, lv.height)


# Formats extensions make colour-renderable: (format, type) or renderbuffer internal format ->
# (stored format string, the extensions any one of which enables it).  OES_texture_float
# and OES_texture_half_float imply rendering to their textures in WebGL 1 implementations
# that allow it (WEBGL_color_buffer_float / EXT_color_buffer_half_float, "Issues"), as
# Chromium does.
HALF_FLOAT_OES = 0x8D61
SRGB_ALPHA_EXT = 0x8C42
RGBA32F_EXT = 0x8814
RGBA16F_EXT = 0x881A
RGB16F_EXT = 0x881B
SRGB8_ALPHA8_EXT = 0x8C43
UNSIGNED_INT_24_8_WEBGL = 0x84FA
_FLOAT_EXTS = ("WEBGL_color_buffer_float", "OES_texture_float")
_HALF_EXTS = ("EXT_color_buffer_half_float", "OES_texture_half_float")
FLOAT_COLOR_FORMATS = frozenset({"RGBA32F", "RGB32F", "RGBA16F", "RGB16F"})
EXT_COLOR_TEXTURE = {
    (E.RGBA, E.FLOAT): ("RGBA32F", _FLOAT_EXTS),
    (E.RGB, E.FLOAT): ("RGB32F", _FLOAT_EXTS),
    (E.RGBA, HALF_FLOAT_OES): ("RGBA16F", _HALF_EXTS),
    (E.RGB, HALF_FLOAT_OES): ("RGB16F", _HALF_EXTS),
    (SRGB_ALPHA_EXT, E.UNSIGNED_BYTE): ("SRGB8_ALPHA8", ("EXT_sRGB",)),
}
# "A+B": both needed.  Chromium (differential probe): RGBA16F_EXT renderbuffers need
# OES_texture_half_float besides EXT_color_buffer_half_float, RGB16F_EXT ones are
# INVALID_ENUM in WebGL 1 (the extension's constant exists, the format does not).
EXT_COLOR_RB = {
    RGBA32F_EXT: ("RGBA32F", ("WEBGL_color_buffer_float",)),
    RGBA16F_EXT: ("RGBA16F", ("EXT_color_buffer_half_float+OES_texture_half_float",)),
    SRGB8_ALPHA8_EXT: ("SRGB8_ALPHA8", ("EXT_sRGB",)),
}
# WEBGL_depth_texture: (format, type) of a depth texture -> (attachment point, depth bits)
DEPTH_TEXTURES = {
    (E.DEPTH_COMPONENT, E.UNSIGNED_SHORT): (E.DEPTH_ATTACHMENT, 16),
    (E.DEPTH_COMPONENT, E.UNSIGNED_INT): (E.DEPTH_ATTACHMENT, 24),
    (E.DEPTH_STENCIL, UNSIGNED_INT_24_8_WEBGL): (E.DEPTH_STENCIL_ATTACHMENT, 24),
}


def ext_format(table: dict, key: Any, exts: Any) -> str | None:
    entry = table.get(key)
    if entry is None or not any(all(p in exts for p in e.split("+")) for e in entry[1]):
        return None
    return entry[0]


def color_format_of(att: Attachment, exts: Any = frozenset()) -> str | None:
    """The stored format string of a colour attachment, None if not colour-renderable."""
    if "WEBGL2" in exts:  # a WebGL 2 context's formats (formats_webgl2.py)
        return formats_webgl2.color_format_of(att, exts)
    obj = att.obj
    if isinstance(obj, WebGLRenderbuffer):
        f = obj._internal_format
        return COLOR_RENDERABLE_RB.get(f) or ext_format(EXT_COLOR_RB, f, exts)
    lv = obj._level(att.tex_target, att.level)
    if lv is None:
        return None
    key = (lv.internal_format, lv.type)
    return COLOR_RENDERABLE_TEXTURE.get(key) or ext_format(EXT_COLOR_TEXTURE, key, exts)


def _depth_point_ok(point: int, att: Attachment, exts: Any) -> bool:
    obj = att.obj
    if isinstance(obj, WebGLRenderbuffer):
        return obj._internal_format == DEPTH_STENCIL_POINT_FORMATS[point]
    lv = obj._level(att.tex_target, att.level)
    if lv is None or "WEBGL_depth_texture" not in exts:
        return False
    entry = DEPTH_TEXTURES.get((lv.internal_format, lv.type))
    return entry is not None and entry[0] == point


def framebuffer_status(fb: WebGLFramebuffer, exts: Any = frozenset()) -> int:
    """checkFramebufferStatus for a framebuffer object (ES 2.0.25 section 4.4.5, WebGL 1.0
    section 6.6); ``exts``: the context's enabled extensions (formats they make renderable,
    WEBGL_draw_buffers' colour points, WEBGL_depth_texture)."""
    if "WEBGL2" in exts:  # a WebGL 2 context's rules (formats_webgl2.py)
        return formats_webgl2.framebuffer_status(fb, exts)
    atts = fb._attachments
    if not atts:
        return E.FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
    sizes = []
    images: set[tuple] = set()
    for point, att in atts.items():
        size = attachment_size(att)
        if size is None or size[0] == 0 or size[1] == 0:
            return E.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
        if point in DEPTH_STENCIL_POINT_FORMATS:
            if not _depth_point_ok(point, att, exts):
                return E.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
        elif color_format_of(att, exts) is None:
            return E.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
        else:  # one image on two colour points (EXT_draw_buffers: unsupported)
            image = (id(att.obj), att.tex_target, att.level)
            if image in images:
                return E.FRAMEBUFFER_UNSUPPORTED
            images.add(image)
        sizes.append(size)
    depthish = sum(p in atts for p in DEPTH_STENCIL_POINT_FORMATS)
    if depthish > 1:
        return E.FRAMEBUFFER_UNSUPPORTED  # WebGL 1.0 section 6.6
    if any(s != sizes[0] for s in sizes):
        return E.FRAMEBUFFER_INCOMPLETE_DIMENSIONS
    return E.FRAMEBUFFER_COMPLETE
