"""The texture formats of a WebGL 2 context (ES 3.0.6 tables 3.2 and 3.13): which
format/type pairs each internal format takes, how client texels decode, how a level is
stored, and which levels may be filtered.

Levels keep the texel storage contract of ``pywebgl.renderer.TEXTURE_STORAGE``, every
channel a format lacks filled as ES 3.0.6 table 3.11 reads it back (R -> (r, 0, 0, 1),
RG -> (r, g, 0, 1), RGB -> (r, g, b, 1)):

* ``rgba8``: uint8 (h, w, 4) unorm -- R8, RG8, RGB8, RGBA8, RGB565, RGBA4, RGB5_A1 and the
  unsized formats;
* ``srgb8``: uint8 (h, w, 4) sRGB-encoded colour, linear alpha -- SRGB8, SRGB8_ALPHA8;
* ``float``: float32 (h, w, 4) -- the snorm, 16F, 32F, R11F_G11F_B10F, RGB9_E5 and RGB10_A2
  formats, each value rounded to what its format keeps (binary16, the 11/10-bit floats, the
  shared exponent, 10/2-bit unorm, 8-bit snorm);
* ``int`` / ``uint``: int32 / uint32 (h, w, 4) -- the integer formats, as uploaded (not
  normalised).  Sampling them needs GLSL ES 3.00's isampler / usampler: a float sampler
  sees such a texture as incomplete (ES 3.0.6 section 3.8.13);
* ``depth``: float32 (h, w) depth in [0, 1] and uint8 (h, w) stencil for the depth-stencil
  formats -- DEPTH_COMPONENT16/24/32F, DEPTH24_STENCIL8, DEPTH32F_STENCIL8.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import formats as F

_UB, _B, _US, _S, _UI, _I = (E.UNSIGNED_BYTE, E.BYTE, E.UNSIGNED_SHORT, E.SHORT,
                             E.UNSIGNED_INT, E.INT)
_F, _HF = E.FLOAT, E2.HALF_FLOAT


@dataclass(frozen=True)
class TextureFormat:
    format: int  # the client format it takes
    types: tuple[int, ...]
    kind: str  # rgba8, srgb8, float, int, uint, depth
    channels: int  # components stored (1..4; depth formats: 1, depth-stencil: 2)
    renderable: str | None = None  # the ColorAttachment format when colour-renderable
    filter: str = "yes"  # yes / never (integer, depth) / OES_texture_float_linear
    rounding: str = ""  # float storage: f16, r11g11b10, rgb9e5, unorm10_2, snorm8


_FL = "OES_texture_float_linear"
SIZED: dict[int, TextureFormat] = {
    E2.R8: TextureFormat(E2.RED, (_UB,), "rgba8", 1),
    E2.RG8: TextureFormat(E2.RG, (_UB,), "rgba8", 2),
    E2.RGB8: TextureFormat(E.RGB, (_UB,), "rgba8", 3, "RGB8"),
    E2.RGBA8: TextureFormat(E.RGBA, (_UB,), "rgba8", 4, "RGBA8"),
    E.RGB565: TextureFormat(E.RGB, (_UB, E.UNSIGNED_SHORT_5_6_5), "rgba8", 3, "RGB565"),
    E.RGBA4: TextureFormat(E.RGBA, (_UB, E.UNSIGNED_SHORT_4_4_4_4), "rgba8", 4, "RGBA4"),
    E.RGB5_A1: TextureFormat(E.RGBA, (_UB, E.UNSIGNED_SHORT_5_5_5_1,
                                      E2.UNSIGNED_INT_2_10_10_10_REV), "rgba8", 4, "RGB5_A1"),
    E2.SRGB8: TextureFormat(E.RGB, (_UB,), "srgb8", 3),
    E2.SRGB8_ALPHA8: TextureFormat(E.RGBA, (_UB,), "srgb8", 4, "SRGB8_ALPHA8"),
    E2.R8_SNORM: TextureFormat(E2.RED, (_B,), "float", 1, rounding="snorm8"),
    E2.RG8_SNORM: TextureFormat(E2.RG, (_B,), "float", 2, rounding="snorm8"),
    E2.RGB8_SNORM: TextureFormat(E.RGB, (_B,), "float", 3, rounding="snorm8"),
    E2.RGBA8_SNORM: TextureFormat(E.RGBA, (_B,), "float", 4, rounding="snorm8"),
    E2.RGB10_A2: TextureFormat(E.RGBA, (E2.UNSIGNED_INT_2_10_10_10_REV,), "float", 4,
                               rounding="unorm10_2"),
    E2.R16F: TextureFormat(E2.RED, (_HF, _F), "float", 1, rounding="f16"),
    E2.RG16F: TextureFormat(E2.RG, (_HF, _F), "float", 2, rounding="f16"),
    E2.RGB16F: TextureFormat(E.RGB, (_HF, _F), "float", 3, rounding="f16"),
    E2.RGBA16F: TextureFormat(E.RGBA, (_HF, _F), "float", 4, "RGBA16F", rounding="f16"),
    E2.R32F: TextureFormat(E2.RED, (_F,), "float", 1, filter=_FL),
    E2.RG32F: TextureFormat(E2.RG, (_F,), "float", 2, filter=_FL),
    E2.RGB32F: TextureFormat(E.RGB, (_F,), "float", 3, filter=_FL),
    E2.RGBA32F: TextureFormat(E.RGBA, (_F,), "float", 4, "RGBA32F", filter=_FL),
    E2.R11F_G11F_B10F: TextureFormat(E.RGB, (E2.UNSIGNED_INT_10F_11F_11F_REV, _HF, _F),
                                     "float", 3, rounding="r11g11b10"),
    E2.RGB9_E5: TextureFormat(E.RGB, (E2.UNSIGNED_INT_5_9_9_9_REV, _HF, _F), "float", 3,
                              rounding="rgb9e5"),
    E.DEPTH_COMPONENT16: TextureFormat(E.DEPTH_COMPONENT, (_US, _UI), "depth", 1,
                                       filter="never"),
    E2.DEPTH_COMPONENT24: TextureFormat(E.DEPTH_COMPONENT, (_UI,), "depth", 1, filter="never"),
    E2.DEPTH_COMPONENT32F: TextureFormat(E.DEPTH_COMPONENT, (_F,), "depth", 1, filter="never"),
    E2.DEPTH24_STENCIL8: TextureFormat(E.DEPTH_STENCIL, (E2.UNSIGNED_INT_24_8,), "depth", 2,
                                       filter="never"),
    E2.DEPTH32F_STENCIL8: TextureFormat(E.DEPTH_STENCIL, (E2.FLOAT_32_UNSIGNED_INT_24_8_REV,),
                                        "depth", 2, filter="never"),
}
_INTEGER = {  # internal format -> (format, type, channels)
    E2.R8UI: (E2.RED_INTEGER, _UB, 1), E2.R8I: (E2.RED_INTEGER, _B, 1),
    E2.R16UI: (E2.RED_INTEGER, _US, 1), E2.R16I: (E2.RED_INTEGER, _S, 1),
    E2.R32UI: (E2.RED_INTEGER, _UI, 1), E2.R32I: (E2.RED_INTEGER, _I, 1),
    E2.RG8UI: (E2.RG_INTEGER, _UB, 2), E2.RG8I: (E2.RG_INTEGER, _B, 2),
    E2.RG16UI: (E2.RG_INTEGER, _US, 2), E2.RG16I: (E2.RG_INTEGER, _S, 2),
    E2.RG32UI: (E2.RG_INTEGER, _UI, 2), E2.RG32I: (E2.RG_INTEGER, _I, 2),
    E2.RGB8UI: (E2.RGB_INTEGER, _UB, 3), E2.RGB8I: (E2.RGB_INTEGER, _B, 3),
    E2.RGB16UI: (E2.RGB_INTEGER, _US, 3), E2.RGB16I: (E2.RGB_INTEGER, _S, 3),
    E2.RGB32UI: (E2.RGB_INTEGER, _UI, 3), E2.RGB32I: (E2.RGB_INTEGER, _I, 3),
    E2.RGBA8UI: (E2.RGBA_INTEGER, _UB, 4), E2.RGBA8I: (E2.RGBA_INTEGER, _B, 4),
    E2.RGBA16UI: (E2.RGBA_INTEGER, _US, 4), E2.RGBA16I: (E2.RGBA_INTEGER, _S, 4),
    E2.RGBA32UI: (E2.RGBA_INTEGER, _UI, 4), E2.RGBA32I: (E2.RGBA_INTEGER, _I, 4),
    E2.RGB10_A2UI: (E2.RGBA_INTEGER, E2.UNSIGNED_INT_2_10_10_10_REV, 4),
}
_UNSIGNED = (_UB, _US, _UI, E2.UNSIGNED_INT_2_10_10_10_REV)
for _f, (_fmt, _t, _n) in _INTEGER.items():
    SIZED[_f] = TextureFormat(_fmt, (_t,), "uint" if _t in _UNSIGNED else "int", _n,
                              filter="never")

# ES 3.0.6 table 3.2: the unsized internal formats (internalformat == format) and their types
UNSIZED: dict[int, tuple[int, ...]] = {
    E.RGBA: (_UB, E.UNSIGNED_SHORT_4_4_4_4, E.UNSIGNED_SHORT_5_5_5_1),
    E.RGB: (_UB, E.UNSIGNED_SHORT_5_6_5),
    E.LUMINANCE_ALPHA: (_UB,),
    E.LUMINANCE: (_UB,),
    E.ALPHA: (_UB,),
}
FORMATS = frozenset({f.format for f in SIZED.values()} | set(UNSIZED))
TYPES = frozenset({t for f in SIZED.values() for t in f.types} | {t for ts in UNSIZED.values()
                                                                   for t in ts})
# client component counts and element types
COMPONENTS = {E2.RED: 1, E2.RED_INTEGER: 1, E2.RG: 2, E2.RG_INTEGER: 2, E.RGB: 3,
              E2.RGB_INTEGER: 3, E.RGBA: 4, E2.RGBA_INTEGER: 4, E.LUMINANCE: 1,
              E.LUMINANCE_ALPHA: 2, E.ALPHA: 1, E.DEPTH_COMPONENT: 1, E.DEPTH_STENCIL: 1}
ELEMENTS = {_UB: np.uint8, _B: np.int8, _US: np.uint16, _S: np.int16, _UI: np.uint32,
            _I: np.int32, _F: np.float32, _HF: np.float16}
PACKED = {  # packed types: (element dtype, the whole pixel in one element)
    E.UNSIGNED_SHORT_5_6_5: np.uint16, E.UNSIGNED_SHORT_4_4_4_4: np.uint16,
    E.UNSIGNED_SHORT_5_5_5_1: np.uint16, E2.UNSIGNED_INT_2_10_10_10_REV: np.uint32,
    E2.UNSIGNED_INT_10F_11F_11F_REV: np.uint32, E2.UNSIGNED_INT_5_9_9_9_REV: np.uint32,
    E2.UNSIGNED_INT_24_8: np.uint32,
}
# the ArrayBufferView element type each type needs (WebGL 2.0 section 3.7.6)
VIEW_TYPES = {**{t: np.dtype(d) for t, d in ELEMENTS.items()},
              _HF: np.dtype(np.uint16),
              **{t: np.dtype(d) for t, d in PACKED.items()},
              E2.FLOAT_32_UNSIGNED_INT_24_8_REV: None}  # no view (null data only)


# ES 3.0.6 section 3.8.10: sized formats generateMipmap takes (colour-renderable and
# filterable without extensions)
MIPMAPPABLE = frozenset({E2.R8, E2.RG8, E2.RGB8, E2.RGBA8, E.RGB565, E.RGBA4, E.RGB5_A1,
                         E2.RGB10_A2, E2.SRGB8_ALPHA8})


def lookup(internalformat: int) -> TextureFormat | None:
    return SIZED.get(internalformat)


def bytes_per_pixel(fmt: int, gl_type: int) -> int:
    if gl_type in PACKED:
        return np.dtype(PACKED[gl_type]).itemsize
    if gl_type == E2.FLOAT_32_UNSIGNED_INT_24_8_REV:
        return 8
    return COMPONENTS[fmt] * np.dtype(ELEMENTS[gl_type]).itemsize


def format_type_error(internalformat: int, fmt: int, gl_type: int) -> int:
    """0, or the error texImage* records: INVALID_ENUM for an unknown format or type,
    INVALID_VALUE for an unknown internal format (ES 3.0.6 section 3.8.3, as Chromium),
    INVALID_OPERATION for a combination table 3.2 / 3.13 does not list."""
    if fmt not in FORMATS or gl_type not in TYPES:
        return E.INVALID_ENUM
    sized = SIZED.get(internalformat)
    if sized is not None:
        return 0 if sized.format == fmt and gl_type in sized.types else E.INVALID_OPERATION
    if internalformat in UNSIZED:
        return 0 if internalformat == fmt and gl_type in UNSIZED[fmt] else E.INVALID_OPERATION
    return E.INVALID_VALUE


def stored_kind(internalformat: int) -> str:
    sized = SIZED.get(internalformat)
    return "rgba8" if sized is None else sized.kind


# -- decoding ------------------------------------------------------------------------------
def _fill(comp: np.ndarray, fmt: int, one: float | int) -> np.ndarray:
    """(h, w, c) components of ``fmt`` -> (h, w, 4) with table 3.11's fill."""
    if fmt in (E.LUMINANCE, E.LUMINANCE_ALPHA, E.ALPHA):
        return F.components_to_rgba(comp, fmt)
    h, w, c = comp.shape
    out = np.zeros((h, w, 4), dtype=comp.dtype)
    out[..., 3] = one
    out[..., :c] = comp
    return out


def _small_float(bits: np.ndarray, mantissa: int) -> np.ndarray:
    """Unsigned 5-bit-exponent floats (the 11- and 10-bit floats of ES 3.0.6 2.1.3)."""
    e = (bits >> mantissa) & 0x1F
    m = (bits & ((1 << mantissa) - 1)).astype(np.float64)
    normal = (1.0 + m / (1 << mantissa)) * np.exp2(e.astype(np.float64) - 15)
    out = np.where(e == 0, m / (1 << mantissa) * 2.0 ** -14, normal)
    out = np.where(e == 31, np.where(m == 0, np.inf, np.nan), out)
    return out.astype(np.float32)


def _to_small_float(v: np.ndarray, mantissa: int) -> np.ndarray:
    """Round non-negative floats to a 5-bit-exponent float with ``mantissa`` bits."""
    v = np.nan_to_num(np.clip(v.astype(np.float64), 0.0, None), posinf=np.inf)
    e = np.floor(np.log2(np.maximum(v, 2.0 ** -14)))
    step = np.exp2(e - mantissa)
    out = np.round(v / step) * step
    top = (2 - 2.0 ** -mantissa) * 2.0 ** 15
    return np.where(np.isinf(v), np.inf, np.minimum(out, top)).astype(np.float32)


def _rgb9e5(v: np.ndarray) -> np.ndarray:
    """Round to the shared-exponent format (ES 3.0.6 section 3.8.3.2's encoding)."""
    v = np.clip(np.nan_to_num(v.astype(np.float64)), 0.0, 65408.0)
    top = v.max(axis=-1, keepdims=True)
    exp = np.maximum(-16, np.floor(np.log2(np.maximum(top, 2.0 ** -30)))) + 16
    step = np.exp2(exp - 15 - 9)
    big = np.round(top / step) == 512
    step = np.where(big, step * 2, step)
    return (np.round(v / step) * step).astype(np.float32)


def round_float(values: np.ndarray, rounding: str) -> np.ndarray:
    """Float texels as a ``rounding`` format keeps them."""
    if rounding == "f16":
        return values.astype(np.float16).astype(np.float32)
    if rounding == "r11g11b10":
        out = values.copy()
        out[..., 0] = _to_small_float(values[..., 0], 6)
        out[..., 1] = _to_small_float(values[..., 1], 6)
        out[..., 2] = _to_small_float(values[..., 2], 5)
        return out
    if rounding == "rgb9e5":
        out = values.copy()
        out[..., :3] = _rgb9e5(values[..., :3])
        return out
    return values


def decode(raw: np.ndarray, width: int, height: int, fmt: int, gl_type: int,
           internalformat: int) -> tuple[np.ndarray, np.ndarray | None]:
    """Client texels (``raw``: the rows of one image, tightly packed) -> level data (and
    stencil for depth-stencil formats), stored as the internal format says."""
    sized = SIZED.get(internalformat)
    kind = "rgba8" if sized is None else sized.kind
    n = width * height
    if gl_type in PACKED:
        words = raw.view(PACKED[gl_type])[:n].reshape(height, width)
        return _decode_packed(words, gl_type, sized), _packed_stencil(words, gl_type)
    if gl_type == E2.FLOAT_32_UNSIGNED_INT_24_8_REV:
        pairs = raw.view(np.uint32)[: 2 * n].reshape(height, width, 2)
        depth = np.clip(pairs[..., 0].view(np.float32), 0.0, 1.0)
        return np.ascontiguousarray(depth), (pairs[..., 1] & 0xFF).astype(np.uint8)
    dtype = ELEMENTS[gl_type]
    comp = raw.view(dtype)[: n * COMPONENTS[fmt]].reshape(height, width, COMPONENTS[fmt])
    if kind == "depth":
        if gl_type == _F:
            return np.clip(comp[..., 0], 0.0, 1.0).astype(np.float32), None
        top = float(np.iinfo(dtype).max)
        return (comp[..., 0].astype(np.float64) / top).astype(np.float32), None
    if kind in ("int", "uint"):
        return _fill(comp.astype(np.int32 if kind == "int" else np.uint32), fmt, 1), None
    if kind in ("rgba8", "srgb8"):
        return _fill(comp.astype(np.uint8), fmt, 255), None
    if gl_type == _B:  # snorm: max(c / 127, -1) (ES 3.0.6 equation 2.2)
        values = np.maximum(comp.astype(np.float32) / np.float32(127.0), np.float32(-1.0))
    else:
        values = comp.astype(np.float32)
    return round_float(_fill(values, fmt, 1.0), sized.rounding), None


def _decode_packed(words: np.ndarray, gl_type: int, sized: TextureFormat | None) -> np.ndarray:
    w = words.astype(np.uint32)
    if gl_type in (E.UNSIGNED_SHORT_5_6_5, E.UNSIGNED_SHORT_4_4_4_4, E.UNSIGNED_SHORT_5_5_5_1):
        return F.decode_packed(words, gl_type)
    if gl_type == E2.UNSIGNED_INT_2_10_10_10_REV:
        parts = np.stack([w & 0x3FF, (w >> 10) & 0x3FF, (w >> 20) & 0x3FF, w >> 30], axis=-1)
        if sized is not None and sized.kind == "uint":
            return parts.astype(np.uint32)
        rgba = parts / np.array([1023.0, 1023.0, 1023.0, 3.0])
        if sized is not None and sized.kind == "rgba8":  # RGB5_A1 from 10/10/10/2
            return np.rint(rgba * 255).astype(np.uint8)
        return rgba.astype(np.float32)
    if gl_type == E2.UNSIGNED_INT_10F_11F_11F_REV:
        out = np.ones(words.shape + (4,), np.float32)
        out[..., 0] = _small_float(w & 0x7FF, 6)
        out[..., 1] = _small_float((w >> 11) & 0x7FF, 6)
        out[..., 2] = _small_float(w >> 22, 5)
        return out
    if gl_type == E2.UNSIGNED_INT_5_9_9_9_REV:
        scale = np.exp2((w >> 27).astype(np.float64) - 15 - 9)
        out = np.ones(words.shape + (4,), np.float32)
        for c in range(3):
            out[..., c] = ((w >> (9 * c)) & 0x1FF) * scale
        return out
    # UNSIGNED_INT_24_8: depth in the high 24 bits
    return ((w >> 8).astype(np.float64) / float((1 << 24) - 1)).astype(np.float32)


def _packed_stencil(words: np.ndarray, gl_type: int) -> np.ndarray | None:
    if gl_type == E2.UNSIGNED_INT_24_8:
        return (words & 0xFF).astype(np.uint8)
    return None


def empty(width: int, height: int, internalformat: int,
          layers: int | None = None) -> tuple[np.ndarray, np.ndarray | None]:
    """A new level's storage (zeros; alpha 1 where the format has none)."""
    sized = SIZED.get(internalformat)
    kind = "rgba8" if sized is None else sized.kind
    lead = () if layers is None else (layers,)
    if kind == "depth":
        stencil = np.zeros(lead + (height, width), np.uint8) if sized.channels == 2 else None
        return np.zeros(lead + (height, width), np.float32), stencil
    dtype = {"rgba8": np.uint8, "srgb8": np.uint8, "float": np.float32, "int": np.int32,
             "uint": np.uint32}[kind]
    data = np.zeros(lead + (height, width, 4), dtype)
    channels = sized.channels if sized is not None else (
        4 if internalformat in (E.RGBA, E.LUMINANCE_ALPHA, E.ALPHA) else 3)
    if channels < 4:
        data[..., 3] = 255 if dtype == np.uint8 else 1
    return data, None


def texel_bytes(internalformat: int) -> int:
    """Bytes one stored texel takes (the storage budget, ``memory.py``)."""
    kind = stored_kind(internalformat)
    return {"float": 16, "int": 16, "uint": 16, "depth": 5}.get(kind, 4)
