"""Texel formats the texture extensions add: FLOAT (OES_texture_float), HALF_FLOAT_OES
(OES_texture_half_float), SRGB_EXT / SRGB_ALPHA_EXT (EXT_sRGB) and DEPTH_COMPONENT /
DEPTH_STENCIL (WEBGL_depth_texture): which format/type pairs each enables, how their client
data unpacks, and how a level of each is stored (``TextureLevel``, ``TEXTURE_STORAGE`` in
``pywebgl.renderer``):

* FLOAT / HALF_FLOAT_OES: float32 (h, w, 4); a Float32Array is stored as given, a
  Uint16Array of binary16 values widened exactly; DOM sources become ``byte / 255``
  (rounded to binary16 for HALF_FLOAT_OES).  Values are never clamped.
* SRGB_EXT / SRGB_ALPHA_EXT: the bytes as uploaded (format == internalformat, UNSIGNED_BYTE);
  the sampler decodes them to linear.
* DEPTH_COMPONENT (UNSIGNED_SHORT / UNSIGNED_INT) and DEPTH_STENCIL (UNSIGNED_INT_24_8_WEBGL):
  float32 (h, w) zeros plus uint8 (h, w) stencil for DEPTH_STENCIL; the data must be null
  (WEBGL_depth_texture: only rendering fills them).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl.webgl import enums as E
from pywebgl.webgl import formats as F
from pywebgl.webgl import texture_formats_webgl2 as T2
from pywebgl.webgl.compressed import FORMATS

HALF_FLOAT_OES = 0x8D61
SRGB_EXT = 0x8C40
SRGB_ALPHA_EXT = 0x8C42
SRGB8_ALPHA8_EXT = 0x8C43
FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING_EXT = 0x8210
UNSIGNED_INT_24_8_WEBGL = 0x84FA
TEXTURE_MAX_ANISOTROPY_EXT = 0x84FE
MAX_TEXTURE_MAX_ANISOTROPY_EXT = 0x84FF
MIRROR_CLAMP_TO_EDGE_EXT = 0x8743

#: MAX_TEXTURE_MAX_ANISOTROPY_EXT (what SwiftShader reports)
MAX_ANISOTROPY = 16.0

FLOAT_TYPES = {E.FLOAT: "OES_texture_float", HALF_FLOAT_OES: "OES_texture_half_float"}
#: float type -> the extension that makes LINEAR filtering of it complete
LINEAR_EXTENSIONS = {
    E.FLOAT: "OES_texture_float_linear",
    HALF_FLOAT_OES: "OES_texture_half_float_linear",
}
SRGB_FORMATS = {SRGB_EXT: E.RGB, SRGB_ALPHA_EXT: E.RGBA}  # -> the format they unpack as
DEPTH_FORMATS = {
    E.DEPTH_COMPONENT: (E.UNSIGNED_SHORT, E.UNSIGNED_INT),
    E.DEPTH_STENCIL: (UNSIGNED_INT_24_8_WEBGL,),
}
_DEPTH_EXT = "WEBGL_depth_texture"
_SRGB_EXT = "EXT_sRGB"


def storage_kind(internal_format: int, gl_type: int) -> str:
    """The ``TEXTURE_STORAGE`` name of a level of this internal format and type."""
    sized = T2.lookup(internal_format)  # a WebGL 2 sized format (texture_formats_webgl2.py)
    if sized is not None:
        return sized.kind
    compressed = FORMATS.get(internal_format)  # decoded at upload (api_compressed.py)
    if compressed is not None:
        return "float" if compressed.kind == "float32" else "srgb8" if compressed.srgb else "rgba8"
    if gl_type in FLOAT_TYPES:
        return "float"
    if internal_format in SRGB_FORMATS:
        return "srgb8"
    if internal_format in DEPTH_FORMATS:
        return "depth"
    return "rgba8"


def filter_requirement(internal_format: int, gl_type: int) -> str | None:
    """What LINEAR filtering of a level needs: None (always allowed), an extension name, or
    "never" (integer and depth formats, ES 3.0.6 section 3.8.13)."""
    sized = T2.lookup(internal_format)
    if sized is not None:
        return None if sized.filter == "yes" else sized.filter
    if FORMATS.get(internal_format) is not None:
        return None  # compressed float formats filter (api_compressed.py)
    return LINEAR_EXTENSIONS.get(gl_type) if gl_type in FLOAT_TYPES else None


def is_extension_format(fmt: int, gl_type: int) -> bool:
    return gl_type in FLOAT_TYPES or fmt in SRGB_FORMATS or fmt in DEPTH_FORMATS


def texture_formats(ctx: Any) -> set[int]:
    """Formats (= internal formats) texImage2D accepts on this context."""
    out = set(F.FORMAT_COMPONENTS)
    if ctx._extension_enabled(_SRGB_EXT):
        out.update(SRGB_FORMATS)
    if ctx._extension_enabled(_DEPTH_EXT):
        out.update(DEPTH_FORMATS)
    return out


def format_type_error(ctx: Any, fmt: int, gl_type: int) -> int:
    """0, or the error texImage2D / texSubImage2D records for this format/type pair:
    INVALID_ENUM for a value no enabled extension defines, INVALID_OPERATION for a pair no
    table allows (ES 2.0.25 table 3.4 and the extensions' additions to it)."""
    types = set(F.TEXTURE_TYPES)
    for t, ext in FLOAT_TYPES.items():
        if ctx._extension_enabled(ext):
            types.add(t)
    if ctx._extension_enabled(_DEPTH_EXT):
        types.update((E.UNSIGNED_SHORT, E.UNSIGNED_INT, UNSIGNED_INT_24_8_WEBGL))
    if fmt not in texture_formats(ctx) or gl_type not in types:
        return E.INVALID_ENUM
    if fmt in DEPTH_FORMATS:
        ok = gl_type in DEPTH_FORMATS[fmt]
    elif fmt in SRGB_FORMATS:
        ok = gl_type == E.UNSIGNED_BYTE
    elif gl_type in FLOAT_TYPES:
        ok = fmt in F.FORMAT_COMPONENTS
    else:
        ok = gl_type in F.TEXTURE_TYPES and F.format_type_valid(fmt, gl_type)
    return 0 if ok else E.INVALID_OPERATION


def texel_bytes(fmt: int, gl_type: int) -> int:
    """Bytes one stored texel takes (the storage budget, ``memory.py``)."""
    kind = storage_kind(fmt, gl_type)
    return {"float": 16, "depth": 5 if fmt == E.DEPTH_STENCIL else 4}.get(kind, 4)


def client_element(gl_type: int) -> tuple[Any, int]:
    """The ArrayBufferView element type a float upload needs and its size in bytes."""
    return (np.float32, 4) if gl_type == E.FLOAT else (np.uint16, 2)


def unpack_float_view(
    raw: np.ndarray, width: int, height: int, fmt: int, gl_type: int, alignment: int
) -> np.ndarray:
    """Client bytes of FLOAT / HALF_FLOAT_OES texels -> float32 (h, w, 4) RGBA (row 0 the
    first row in memory), rows padded to ``alignment`` (ES 2.0.25 section 3.6.2)."""
    comps = F.FORMAT_COMPONENTS[fmt]
    _, size = client_element(gl_type)
    bpp = comps * size
    if width == 0 or height == 0:
        return np.zeros((height, width, 4), dtype=np.float32)
    stride = F.row_stride(width, bpp, alignment)
    need = stride * height
    flat = raw[:need]
    if flat.size < need:  # the last row carries no padding
        flat = np.concatenate([flat, np.zeros(need - flat.size, dtype=np.uint8)])
    rows = np.ascontiguousarray(flat.reshape(height, stride)[:, : width * bpp])
    values = rows.view("<f4" if gl_type == E.FLOAT else "<f2").astype(np.float32)
    return F.components_to_rgba(values.reshape(height, width, comps), fmt)


def round_half(values: np.ndarray) -> np.ndarray:
    """float32 values as binary16 holds them (round to nearest even; out of range -> inf)."""
    with np.errstate(over="ignore"):
        return values.astype(np.float16).astype(np.float32)


def float_source(rgba: np.ndarray, fmt: int, gl_type: int, premultiply: bool) -> np.ndarray:
    """A DOM-like source's straight RGBA bytes -> float32 level data (``byte / 255``,
    premultiplied in float when asked, reduced to ``fmt``'s components, binary16-rounded for
    HALF_FLOAT_OES)."""
    values = rgba.astype(np.float32) * np.float32(1.0 / 255.0)
    if premultiply:
        values[..., :3] *= values[..., 3:4]
    values = F.quantize_rgba(values, fmt, E.FLOAT)
    return round_half(values) if gl_type == HALF_FLOAT_OES else values


def premultiply_float(values: np.ndarray) -> np.ndarray:
    out = values.copy()
    out[..., :3] *= out[..., 3:4]
    return out


def empty_level(width: int, height: int, fmt: int, gl_type: int) -> tuple[np.ndarray, Any]:
    """The zero-initialised (data, stencil) of a null-data level of an extension format
    (WebGL 1.0 section 5.14.8: texImage2D with null initialises to 0)."""
    kind = storage_kind(fmt, gl_type)
    if kind == "depth":
        stencil = np.zeros((height, width), dtype=np.uint8) if fmt == E.DEPTH_STENCIL else None
        return np.zeros((height, width), dtype=np.float32), stencil
    if kind == "float":
        data = np.zeros((height, width, 4), dtype=np.float32)
        if fmt in (E.RGB, E.LUMINANCE):
            data[..., 3] = 1.0  # no alpha stored: reads as 1
        return data, None
    data = np.zeros((height, width, 4), dtype=np.uint8)
    if fmt == SRGB_EXT:
        data[..., 3] = 255
    return data, None


def from_framebuffer(rgba: np.ndarray, fmt: int, gl_type: int) -> np.ndarray:
    """copyTexSubImage2D into a float or sRGB level: the framebuffer's RGBA bytes as the
    level stores them (float: ``byte / 255``; sRGB: the bytes, reduced to ``fmt``)."""
    if gl_type in FLOAT_TYPES:
        return float_source(rgba, fmt, gl_type, False)
    return F.quantize_rgba(rgba, SRGB_FORMATS.get(fmt, fmt), E.UNSIGNED_BYTE)


def level_data(
    ctx: Any, source: np.ndarray | None, pixels: Any, w: int, h: int, fmt: int, gl_type: int,
    fn: str,
) -> np.ndarray | None:
    """texImage2D / texSubImage2D data of an extension format: from a DOM-like source's RGBA
    bytes, an ArrayBufferView or null (zeros), with the unpack state applied; None after
    recording an error (ArrayBufferView type mismatch or too small: INVALID_OPERATION,
    WebGL 1.0 section 5.14.8)."""
    ps = ctx._pixel_store
    if fmt in SRGB_FORMATS:  # bytes, unpacked as RGB / RGBA
        base = SRGB_FORMATS[fmt]
        if source is not None:
            return ctx._source_pixels(source, base, gl_type)
        if pixels is None:
            return empty_level(w, h, fmt, gl_type)[0]
        return ctx._unpack_view(pixels, w, h, base, gl_type, fn)
    if source is not None:
        data = float_source(source, fmt, gl_type, ps.unpack_premultiply_alpha)
        return np.ascontiguousarray(data[::-1] if ps.unpack_flip_y else data)
    if pixels is None:
        return empty_level(w, h, fmt, gl_type)[0]
    want, size = client_element(gl_type)
    if not isinstance(pixels, np.ndarray):
        if isinstance(pixels, (bytes, bytearray, memoryview)):
            ctx._error(E.INVALID_OPERATION, f"{fn}: ArrayBufferView type mismatch")
            return None
        raise TypeError(f"{fn}: pixels must be an ArrayBufferView (NumPy array) or None")
    if pixels.dtype != want:
        ctx._error(E.INVALID_OPERATION, f"{fn}: ArrayBufferView type mismatch")
        return None
    raw = np.frombuffer(np.ascontiguousarray(pixels).tobytes(), dtype=np.uint8)
    bpp = F.FORMAT_COMPONENTS[fmt] * size
    if raw.size < F.required_bytes(w, h, bpp, ps.unpack_alignment):
        ctx._error(E.INVALID_OPERATION, f"{fn}: ArrayBufferView too small")
        return None
    data = unpack_float_view(raw, w, h, fmt, gl_type, ps.unpack_alignment)
    if ps.unpack_premultiply_alpha and fmt in (E.RGBA, E.LUMINANCE_ALPHA):
        data = premultiply_float(data)
        if gl_type == HALF_FLOAT_OES:
            data = round_half(data)
    return np.ascontiguousarray(data[::-1] if ps.unpack_flip_y else data)


def halve_float_level(img: np.ndarray, gl_type: int) -> np.ndarray:
    """generateMipmap of float levels: the mean of 2x2 blocks in float32 (a dimension
    already 1 stays 1), rounded to binary16 for HALF_FLOAT_OES."""
    out = img.astype(np.float32)
    h, w = out.shape[0] // 2 * 2, out.shape[1] // 2 * 2  # odd (NPOT) sizes halve to the floor
    if out.shape[0] > 1:
        out = (out[0:h:2] + out[1:h:2]) * np.float32(0.5)
    if out.shape[1] > 1:
        out = (out[:, 0:w:2] + out[:, 1:w:2]) * np.float32(0.5)
    out = np.ascontiguousarray(out)
    return round_half(out) if gl_type == HALF_FLOAT_OES else out


# -- texImage2D / texSubImage2D of the extension formats -----------------------------------------
def depth_image_allowed(ctx: Any, target: int, level: int, fmt: int, no_data: bool) -> bool:
    """WEBGL_depth_texture: depth textures are TEXTURE_2D, level 0, with null data; else
    INVALID_OPERATION (recorded).  True for every other format."""
    if fmt not in DEPTH_FORMATS or (target == E.TEXTURE_2D and level == 0 and no_data):
        return True
    ctx._error(E.INVALID_OPERATION, "texImage2D: depth textures are 2D, level 0, without data")
    return False


def new_level(
    ctx: Any, source: np.ndarray | None, pixels: Any, w: int, h: int, fmt: int, gl_type: int
) -> tuple[np.ndarray, np.ndarray | None] | None:
    """texImage2D's (data, stencil) of an extension format, or None after an error."""
    if fmt in DEPTH_FORMATS:
        return empty_level(w, h, fmt, gl_type)
    data = level_data(ctx, source, pixels, w, h, fmt, gl_type, "texImage2D")
    return None if data is None else (data, None)


def sub_level_data(
    ctx: Any, source: np.ndarray | None, pixels: Any, w: int, h: int, fmt: int, gl_type: int
) -> np.ndarray | None:
    """texSubImage2D's data of an extension format, or None after an error: depth textures
    INVALID_OPERATION (WEBGL_depth_texture: only rendering fills them), no data
    INVALID_VALUE."""
    if fmt in DEPTH_FORMATS:
        ctx._error(E.INVALID_OPERATION, "texSubImage2D: depth texture")
        return None
    if source is None and pixels is None:
        ctx._error(E.INVALID_VALUE, "texSubImage2D: no pixels")
        return None
    return level_data(ctx, source, pixels, w, h, fmt, gl_type, "texSubImage2D")


# -- texture parameters the extensions add ------------------------------------------------------
ANISOTROPIC = "EXT_texture_filter_anisotropic"
_MIRROR_CLAMP = "EXT_texture_mirror_clamp_to_edge"


def wrap_modes(ctx: Any) -> frozenset[int]:
    """TEXTURE_WRAP_S / _T values texParameter accepts on this context."""
    from pywebgl.webgl import validate as V

    if ctx._extension_enabled(_MIRROR_CLAMP):
        return frozenset(V.WRAP_MODES) | {MIRROR_CLAMP_TO_EDGE_EXT}
    return frozenset(V.WRAP_MODES)


def tex_parameter_extension(ctx: Any, target: Any, pname: int, param: Any, fn: str) -> bool:
    """TEXTURE_MAX_ANISOTROPY_EXT (EXT_texture_filter_anisotropic): a float >= 1.0, else
    INVALID_VALUE; kept as set (the sampler clamps it to MAX_TEXTURE_MAX_ANISOTROPY_EXT).
    True when ``pname`` was this parameter (handled, error or not)."""
    if pname != TEXTURE_MAX_ANISOTROPY_EXT or not ctx._extension_enabled(ANISOTROPIC):
        return False
    try:
        value = float(param)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{fn}: param must be a number") from exc
    tex = ctx._texture_for_target(target, fn)
    if tex is None:
        return True
    if not value >= 1.0:  # NaN too
        ctx._error(E.INVALID_VALUE, f"{fn}: TEXTURE_MAX_ANISOTROPY_EXT must be >= 1.0")
        return True
    tex._max_anisotropy = value
    return True


def can_generate_mipmap(ctx: Any, internal_format: int, gl_type: int) -> bool:
    """generateMipmap's format rule: never for depth (WEBGL_depth_texture) or sRGB (EXT_sRGB
    in WebGL 1) textures; FLOAT only once OES_texture_float_linear makes it filterable;
    HALF_FLOAT_OES always (Chromium: half float is colour-renderable with
    OES_texture_half_float, conformance oes-texture-half-float-linear)."""
    kind = storage_kind(internal_format, gl_type)
    if kind in ("depth", "srgb8"):
        return False
    if gl_type == E.FLOAT:
        return ctx._extension_enabled(LINEAR_EXTENSIONS[E.FLOAT])
    return True
