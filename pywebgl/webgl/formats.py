"""Pixel format conversions at the API boundary (ES 2.0.25 sections 3.6-3.7, 4.3.1).

Everything the renderer sees is RGBA uint8 (``pywebgl.renderer``); this module converts
client data to that layout at upload (texImage2D/texSubImage2D, with UNPACK_ALIGNMENT,
UNPACK_FLIP_Y_WEBGL and UNPACK_PREMULTIPLY_ALPHA_WEBGL) and back at readback (readPixels
with PACK_ALIGNMENT).  All conversions are vectorised over the whole image.
"""

from __future__ import annotations

import numpy as np

from pywebgl.webgl import enums as E

#: texture formats -> number of components per pixel
FORMAT_COMPONENTS = {E.ALPHA: 1, E.LUMINANCE: 1, E.LUMINANCE_ALPHA: 2, E.RGB: 3, E.RGBA: 4}
PACKED_TYPES = {
    E.UNSIGNED_SHORT_5_6_5: E.RGB,
    E.UNSIGNED_SHORT_4_4_4_4: E.RGBA,
    E.UNSIGNED_SHORT_5_5_5_1: E.RGBA,
}
TEXTURE_TYPES = (E.UNSIGNED_BYTE, *PACKED_TYPES)


def format_type_valid(fmt: int, gl_type: int) -> bool:
    """ES 2.0.25 table 3.4: the legal format/type combinations."""
    if gl_type == E.UNSIGNED_BYTE:
        return fmt in FORMAT_COMPONENTS
    return PACKED_TYPES.get(gl_type) == fmt


def bytes_per_pixel(fmt: int, gl_type: int) -> int:
    return 2 if gl_type in PACKED_TYPES else FORMAT_COMPONENTS[fmt]


def row_stride(width: int, bpp: int, alignment: int) -> int:
    """Bytes from one row start to the next (ES 2.0.25 section 3.6.2, equation 3.13)."""
    row = width * bpp
    return (row + alignment - 1) // alignment * alignment


def required_bytes(width: int, height: int, bpp: int, alignment: int) -> int:
    """Bytes a client buffer must hold: the last row needs no padding (WebGL 1.0 5.14.8)."""
    if width <= 0 or height <= 0:
        return 0
    return row_stride(width, bpp, alignment) * (height - 1) + width * bpp


def _expand(bits: np.ndarray, nbits: int) -> np.ndarray:
    """Widen an n-bit unorm value to 8 bits with rounding (v * 255 / (2**n - 1))."""
    top = (1 << nbits) - 1
    return ((bits.astype(np.uint32) * 255 + top // 2) // top).astype(np.uint8)


def _narrow(values: np.ndarray, nbits: int, truncate: bool = False) -> np.ndarray:
    """Quantise 8-bit values to n bits, rounding to nearest (``truncate``: keep the top bits)."""
    if truncate:
        return (values.astype(np.uint16) >> (8 - nbits)).astype(np.uint16)
    top = (1 << nbits) - 1
    return ((values.astype(np.uint32) * top + 127) // 255).astype(np.uint16)


def decode_packed(words: np.ndarray, gl_type: int) -> np.ndarray:
    """uint16 (h, w) packed pixels -> uint8 (h, w, 4) RGBA."""
    w = words.astype(np.uint32)
    out = np.empty(words.shape + (4,), dtype=np.uint8)
    if gl_type == E.UNSIGNED_SHORT_5_6_5:
        out[..., 0] = _expand((w >> 11) & 31, 5)
        out[..., 1] = _expand((w >> 5) & 63, 6)
        out[..., 2] = _expand(w & 31, 5)
        out[..., 3] = 255
    elif gl_type == E.UNSIGNED_SHORT_4_4_4_4:
        for i, shift in enumerate((12, 8, 4, 0)):
            out[..., i] = _expand((w >> shift) & 15, 4)
    else:  # 5_5_5_1
        for i, shift in enumerate((11, 6, 1)):
            out[..., i] = _expand((w >> shift) & 31, 5)
        out[..., 3] = (w & 1) * 255
    return out


def encode_packed(rgba: np.ndarray, gl_type: int, truncate: bool = False) -> np.ndarray:
    """uint8 (..., 4) RGBA -> uint16 (...) packed pixels (rounded, or truncated: see
    ``quantize_rgba``)."""
    r, g, b, a = (rgba[..., i] for i in range(4))

    def n(v: np.ndarray, bits: int) -> np.ndarray:
        return _narrow(v, bits, truncate)

    if gl_type == E.UNSIGNED_SHORT_5_6_5:
        return (n(r, 5) << 11) | (n(g, 6) << 5) | n(b, 5)
    if gl_type == E.UNSIGNED_SHORT_4_4_4_4:
        return (n(r, 4) << 12) | (n(g, 4) << 8) | (n(b, 4) << 4) | n(a, 4)
    return (
        (n(r, 5) << 11)
        | (n(g, 5) << 6)
        | (n(b, 5) << 1)
        | (a >= 128).astype(np.uint16)
    )


def components_to_rgba(comp: np.ndarray, fmt: int) -> np.ndarray:
    """(h, w, c) in ``fmt`` -> RGBA (ES 2.0.25 table 3.12: L -> (L, L, L, 1), ...): uint8
    (1 = 255), or float32 for the float texel types (1 = 1.0)."""
    h, w = comp.shape[:2]
    out = np.empty((h, w, 4), dtype=comp.dtype)
    one = 255 if comp.dtype == np.uint8 else 1.0
    if fmt == E.RGBA:
        out[:] = comp
    elif fmt == E.RGB:
        out[..., :3] = comp
        out[..., 3] = one
    elif fmt == E.LUMINANCE:
        out[..., :3] = comp[..., :1]
        out[..., 3] = one
    elif fmt == E.LUMINANCE_ALPHA:
        out[..., :3] = comp[..., :1]
        out[..., 3] = comp[..., 1]
    elif fmt == E.ALPHA:
        out[..., :3] = 0
        out[..., 3] = comp[..., 0]
    else:  # pragma: no cover - callers validate
        raise ValueError(f"unknown format {fmt:#x}")
    return out


def quantize_rgba(
    rgba: np.ndarray, fmt: int, gl_type: int, truncate: bool = False
) -> np.ndarray:
    """Reduce RGBA uint8 data to what ``fmt``/``gl_type`` can store, expanded back to RGBA.

    Used for image sources (a Pillow image uploaded as RGB/UNSIGNED_SHORT_5_6_5 keeps only
    565 precision), for copyTexImage2D and for generateMipmap's new levels.  LUMINANCE takes
    the red channel, as browsers do for DOM sources.  ``truncate``: narrow 8-bit channels to
    a packed type by keeping the top bits (``v >> (8 - bits)``), which is what Chromium does
    for DOM/ImageData sources (differential scene ``tex_image_source_packed``).
    """
    if gl_type in PACKED_TYPES:
        return decode_packed(encode_packed(rgba, gl_type, truncate), gl_type)
    if fmt == E.RGBA:
        return rgba.copy()
    picks = {E.RGB: [0, 1, 2], E.LUMINANCE: [0], E.LUMINANCE_ALPHA: [0, 3], E.ALPHA: [3]}[fmt]
    return components_to_rgba(rgba[..., picks], fmt)


def unpack_client_pixels(
    data: np.ndarray, width: int, height: int, fmt: int, gl_type: int, alignment: int
) -> np.ndarray:
    """Client bytes (uint8, flat, at least ``required_bytes``) -> RGBA uint8 (h, w, 4).

    Row 0 of the result is the first row in memory (GL convention: the row at t = 0).
    """
    bpp = bytes_per_pixel(fmt, gl_type)
    stride = row_stride(width, bpp, alignment)
    if width == 0 or height == 0:
        return np.zeros((height, width, 4), dtype=np.uint8)
    need = stride * height
    flat = data[:need]
    if flat.size < need:  # the last row carries no padding
        flat = np.concatenate([flat, np.zeros(need - flat.size, dtype=np.uint8)])
    rows = flat.reshape(height, stride)[:, : width * bpp]
    if gl_type in PACKED_TYPES:
        words = np.ascontiguousarray(rows).view("<u2").reshape(height, width)
        return decode_packed(words, gl_type)
    return components_to_rgba(rows.reshape(height, width, bpp), fmt)


def premultiply(rgba: np.ndarray, truncate: bool = False) -> np.ndarray:
    """Multiply colour by alpha (UNPACK_PREMULTIPLY_ALPHA_WEBGL), rounding to nearest.

    ``truncate``: ``c * a // 255``, what Chromium does for ArrayBufferView uploads (image
    sources are rounded; differential scene ``tex_unpack``).
    """
    out = rgba.copy()
    a = rgba[..., 3:4].astype(np.uint32)
    bias = 0 if truncate else 127
    out[..., :3] = ((rgba[..., :3].astype(np.uint32) * a + bias) // 255).astype(np.uint8)
    return out


def unpremultiply(rgba: np.ndarray) -> np.ndarray:
    """Divide colour by alpha (a == 0 gives colour 0), rounding to nearest, clamped to 255."""
    out = rgba.copy()
    a = rgba[..., 3:4].astype(np.uint32)
    safe = np.maximum(a, 1)
    c = (rgba[..., :3].astype(np.uint32) * 255 + safe // 2) // safe
    out[..., :3] = np.where(a > 0, np.minimum(c, 255), 0).astype(np.uint8)
    return out


# Colour-buffer formats of render targets (RenderTarget.color_format) -> bits (r, g, b, a).
COLOR_FORMAT_BITS = {
    "RGBA8": (8, 8, 8, 8),
    "RGB8": (8, 8, 8, 0),
    "RGBA4": (4, 4, 4, 4),
    "RGB565": (5, 6, 5, 0),
    "RGB5_A1": (5, 5, 5, 1),
    # extension attachments (pywebgl/pipeline/color_targets.py)
    "RGBA32F": (32, 32, 32, 32),
    "RGB32F": (32, 32, 32, 0),
    "RGBA16F": (16, 16, 16, 16),
    "RGB16F": (16, 16, 16, 0),
    "SRGB8_ALPHA8": (8, 8, 8, 8),
}


def quantize_color(color: tuple[float, float, float, float], color_format: str) -> np.ndarray:
    """A float RGBA colour as stored in a ``color_format`` buffer, widened to uint8 (4,)."""
    bits = COLOR_FORMAT_BITS[color_format]
    out = np.empty(4, dtype=np.uint8)
    for i, (c, b) in enumerate(zip(color, bits, strict=True)):
        c = min(max(float(c), 0.0), 1.0)
        if b == 0:
            out[i] = 255  # no alpha channel: reads as 1
        else:
            top = (1 << b) - 1
            q = int(np.floor(c * top + 0.5))
            out[i] = (q * 255 + top // 2) // top
    return out


def quantize_depth(value: float, bits: int) -> float:
    """A window depth as a ``bits``-bit fixed-point depth buffer holds it."""
    v = min(max(float(value), 0.0), 1.0)
    if bits <= 0:
        return v
    top = float((1 << bits) - 1)
    return float(np.float32(np.floor(v * top + 0.5) / top))
