"""Framebuffer storage: colour conversion per attachment format, clear, readPixels.

Storage (``pywebgl.renderer``): colour uint8 (h, w, 4) with row 0 at the bottom, depth
float32 (h, w) holding values quantised per target kind (``quantize_depth``: unorm16 for 16
bits, float32 for 24 bits), stencil uint8 (h, w).

Colour formats keep 8-bit storage: a value written to an ``RGBA4``/``RGB565``/``RGB5_A1``
attachment is rounded to that many bits (ES 2.0.25 section 2.1.2: round(c * (2**b - 1)), in
float32 and half to even as Chromium does, see ``encode_color``) and stored widened back to 8
bits as round(q * 255 / (2**b - 1)) - what Chromium's readPixels returns (section 4.3.1: to
float, then to 8 bits) and what texture uploads use; reading converts back to b bits exactly.
``RGB8`` (and 565) attachments have no alpha: it is stored as 255 and reads as 1.  Dithering
is a no-op (allowed by section 4.1.8).
"""

from __future__ import annotations

import numpy as np

from pywebgl.renderer import ClearRequest, RenderTarget

# format -> bits per channel R, G, B, A (0: channel absent, reads 1 for alpha)
FORMAT_BITS: dict[str, tuple[int, int, int, int]] = {
    "RGBA8": (8, 8, 8, 8),
    "RGB8": (8, 8, 8, 0),
    "RGBA4": (4, 4, 4, 4),
    "RGB565": (5, 6, 5, 0),
    "RGB5_A1": (5, 5, 5, 1),
}


def format_bits(fmt: str) -> tuple[int, int, int, int]:
    return FORMAT_BITS.get(fmt, FORMAT_BITS["RGBA8"])


def _widen(q: np.ndarray, b: int) -> np.ndarray:
    """b-bit values -> stored 8 bits, round(q * 255 / (2**b - 1)) (what Chromium reads back;
    the top b bits of the result are q again, so ``decode_*`` shifts them out)."""
    top = (1 << b) - 1
    return ((q.astype(np.uint16) * 255 + (top >> 1)) // top).astype(np.uint8)


_ZERO = np.float32(0.0)
_ONE = np.float32(1.0)
try:  # the ufunc np.clip calls (a SIMD loop), without np.clip's Python layers (~2 us a call)
    from numpy._core.umath import clip as clip_ufunc
except ImportError:  # pragma: no cover - other NumPy layouts
    clip_ufunc = np.clip


def clamp01(c: np.ndarray, out: np.ndarray) -> np.ndarray:
    """``out = min(max(c, 0), 1)`` in float32 with NaN -> 0 (as ``fmin(fmax(c, 0), 1)``; a
    zero may keep its sign, which no colour conversion or blend can observe).  One clip
    pass and a max (NaN propagates) instead of two NaN-aware passes."""
    clip_ufunc(c, _ZERO, _ONE, out=out)
    if out.size and np.isnan(out.max()):
        out[np.isnan(out)] = _ZERO
    return out


def encode_color(c: np.ndarray, fmt: str, clear: bool = False, clamped: bool = False) -> np.ndarray:
    """Float colours (k, 4), clamped to [0, 1] here (NaN -> 0), -> stored uint8 (k, 4).

    Drawn fragments: ``rint(float32(c) * float32(2**b - 1))``, product in float32 and round
    half to even, as Chromium/SwiftShader does (differential scenes color_encoding_rounding,
    renderbuffer_*).  ``clear=True`` (glClear): RGBA8 rounds half up after the float32
    product and sum, ``floor(float32(float32(c * 255) + 0.5))``; smaller formats round half
    to even as fragments do (scenes clear_rounding_rgba8, clear_rounding_rgba4).
    ``clamped``: ``c`` is a C-contiguous float32 scratch array already in [0, 1] (no NaN)
    that the caller gives up: converted in place.
    """
    c = np.asarray(c)
    if clamped and c.dtype == np.float32 and c.flags.c_contiguous:
        x = c
    else:
        x = np.empty(c.shape, np.float32)  # C order whatever the input's layout
        clamp01(c if c.dtype == np.float32 else c.astype(np.float32), x)
    if fmt == "RGBA8":
        x *= np.float32(255.0)
        if clear:
            x += np.float32(0.5)  # float32 sum too: 0.49999997f + 0.5f -> 1.0f
            return np.floor(x, out=x).astype(np.uint8)
        return np.rint(x, out=x).astype(np.uint8)
    out = np.empty(x.shape, np.uint8)
    for ch, b in enumerate(format_bits(fmt)):
        if b == 0:
            out[:, ch] = 255
            continue
        q = np.rint(x[:, ch] * np.float32((1 << b) - 1)).astype(np.uint16)
        out[:, ch] = q if b == 8 else _widen(q, b)
    return out


def decode_color(d: np.ndarray, fmt: str, dtype=np.float32) -> np.ndarray:
    """Stored uint8 (k, 4) -> float colours as the attachment holds them."""
    if fmt == "RGBA8":
        return d.astype(dtype) / dtype(255.0)
    bits = format_bits(fmt)
    out = np.empty(d.shape, dtype)
    for ch, b in enumerate(bits):
        if b == 0:
            out[:, ch] = 1.0
        else:
            out[:, ch] = (d[:, ch] >> (8 - b)).astype(dtype) / dtype((1 << b) - 1)
    return out


_LITTLE = np.little_endian


def encode_planes(c: np.ndarray, fmt: str, inplace: bool = False) -> np.ndarray:
    """Channel-major float colours (4, k) -> stored uint8 (k, 4) (C-contiguous); the
    rounding of ``encode_color`` for drawn fragments (float32 product, half to even).
    ``inplace``: ``c`` is a float32 scratch array the caller gives up (no copy made)."""
    k = c.shape[1]
    c = np.asarray(c, np.float32)
    x = clamp01(c, c if inplace else np.empty(c.shape, np.float32))
    if fmt == "RGBA8":  # all four planes at once
        x *= np.float32(255.0)
        np.rint(x, out=x)  # integral values in [0, 255]
        if _LITTLE:
            # pack the planes into 32-bit pixels (channel i = byte i in memory): contiguous
            # shifts beat the strided (4, k) -> (k, 4) transposing cast
            u = x.astype(np.uint32)
            w = u[0]
            for ch in (1, 2, 3):
                u[ch] <<= 8 * ch
                w |= u[ch]
            return w.view(np.uint8).reshape(k, 4)
        out = np.empty((k, 4), np.uint8)
        out.T[...] = x
        return out
    out = np.empty((k, 4), np.uint8)
    for ch, b in enumerate(format_bits(fmt)):
        if b == 0:
            out[:, ch] = 255
            continue
        q = np.rint(x[ch] * np.float32((1 << b) - 1)).astype(np.uint16)
        out[:, ch] = q if b == 8 else _widen(q, b)
    return out


def decode_planes(d: np.ndarray, fmt: str, dtype=np.float64) -> np.ndarray:
    """Stored uint8 (k, 4) -> channel-major colours (4, k): v / (2**b - 1), divided in
    ``dtype`` (blending uses float32, as Chromium does)."""
    out = np.ascontiguousarray(d.T, dtype=dtype)
    if fmt == "RGBA8":
        out /= dtype(255.0)
        return out
    for ch, b in enumerate(format_bits(fmt)):
        if b == 0:
            out[ch] = 1.0
        elif b == 8:
            out[ch] /= dtype(255.0)
        else:
            out[ch] = (d[:, ch] >> (8 - b)).astype(dtype) / dtype((1 << b) - 1)
    return out


# -- depth storage ----------------------------------------------------------------------------
# Depth is compared as int64 keys ordered like the depth values.  A 16-bit target
# (DEPTH_COMPONENT16) holds unorm16: key = rint(float32(z) * 65535.0f), half to even.  A
# 24-bit target (the drawing buffer and DEPTH_STENCIL attachments) behaves as a float32 depth
# buffer, as Chromium's does (ANGLE backs it with D32_SFLOAT_S8 on SwiftShader; differential
# scenes polygon_offset_units, depth_stencil_offset_table): the key is the bit pattern of
# float32(z) - monotone for z >= 0 - and the polygon offset unit r is 2**-24 (ES 2.0.25
# section 3.5.2 leaves r to the implementation).  Without a depth buffer the keys are 24-bit
# fixed point (never compared).
FLOAT_DEPTH_BITS = 24
_ONE_F32_BITS = int(np.float32(1.0).view(np.int32))


def depth_is_float(depth_bits: int) -> bool:
    return depth_bits == FLOAT_DEPTH_BITS


def depth_unit(depth_bits: int) -> float:
    """The minimum resolvable difference r of polygon offset (section 3.5.2)."""
    if depth_is_float(depth_bits):
        return 2.0**-24
    return 1.0 / float((1 << (depth_bits or 24)) - 1)


def quantize_depth(z: np.ndarray, depth_bits: int) -> np.ndarray:
    """Window z -> int64 depth keys of the target kind (see above)."""
    if depth_is_float(depth_bits):
        f = np.fmin(np.fmax(np.asarray(z, np.float32), np.float32(0.0)), np.float32(1.0))
        return f.view(np.int32).astype(np.int64)
    if depth_bits:  # float32 product, half to even (Chromium, scene depth16_offset_table)
        x = np.asarray(z, np.float32) * np.float32((1 << depth_bits) - 1)
        return np.rint(x).astype(np.int64)
    return np.rint(z * float((1 << 24) - 1)).astype(np.int64)


def depth_key_max(depth_bits: int) -> int:
    """The key of depth 1.0."""
    if depth_is_float(depth_bits):
        return _ONE_F32_BITS
    return (1 << depth_bits) - 1 if depth_bits else 0


def stored_depth_keys(d: np.ndarray, depth_bits: int) -> np.ndarray:
    """Stored float32 depth values -> int64 keys."""
    if depth_is_float(depth_bits):
        return np.ascontiguousarray(d, np.float32).view(np.int32).astype(np.int64)
    return np.rint(d.astype(np.float64) * float((1 << depth_bits) - 1)).astype(np.int64)


def depth_from_keys(zq: np.ndarray, depth_bits: int) -> np.ndarray:
    """int64 keys -> float32 values to store."""
    if depth_is_float(depth_bits):
        return zq.astype(np.int32).view(np.float32)
    return (zq / float((1 << depth_bits) - 1)).astype(np.float32)


def flat_view(a: np.ndarray, last: int | None = None) -> np.ndarray | None:
    """A writable view with the pixel axes merged (None when the layout does not allow one)."""
    shape = (-1, last) if last else (-1,)
    v = a.reshape(shape)
    return v if np.shares_memory(v, a) else None


def clear_rect(target: RenderTarget, request: ClearRequest) -> tuple[int, int, int, int]:
    x0, y0, x1, y1 = 0, 0, target.width, target.height
    if request.scissor.enabled:
        sx, sy, sw, sh = (int(v) for v in request.scissor.box)
        x0, y0 = max(x0, sx), max(y0, sy)
        x1, y1 = min(x1, sx + sw), min(y1, sy + sh)
    return x0, y0, x1, y1


# Clear values are pure functions of (value, format): every frame clears with the same
# ones, so each is encoded once (a handful of small NumPy calls saved per glClear).
_CLEAR_VALUES: dict[tuple, np.ndarray] = {}


def clear_color_value(color: tuple, fmt: str) -> np.ndarray:
    key = ("color", color, fmt)
    v = _CLEAR_VALUES.get(key)
    if v is None:
        if len(_CLEAR_VALUES) > 256:  # bound the cache (animated clear colours)
            _CLEAR_VALUES.clear()
        v = encode_color(np.asarray([color], np.float32), fmt, clear=True)[0]
        v.flags.writeable = False
        _CLEAR_VALUES[key] = v
    return v


def _clear_depth_value(depth: float, depth_bits: int) -> np.ndarray:
    key = ("depth", depth, depth_bits)
    d = _CLEAR_VALUES.get(key)
    if d is None:
        if len(_CLEAR_VALUES) > 256:
            _CLEAR_VALUES.clear()
        z = np.array([min(max(depth, 0.0), 1.0)])
        d = depth_from_keys(quantize_depth(z, depth_bits), depth_bits)[0]
        _CLEAR_VALUES[key] = d
    return d


def clear(target: RenderTarget, request: ClearRequest) -> None:
    """glClear (ES 2.0.25 section 4.2.3): scissor, colour mask, depth mask, stencil writemask."""
    x0, y0, x1, y1 = clear_rect(target, request)
    if x1 <= x0 or y1 <= y0:
        return
    if request.color is not None and target.color is not None and any(request.color_mask):
        value = clear_color_value(tuple(request.color), target.color_format)
        region = target.color[y0:y1, x0:x1]
        mask = list(request.color_mask)
        if all(mask) and target.color.flags.c_contiguous:
            region.view(np.uint32)[...] = value.view(np.uint32)[0]  # one 32-bit fill
        elif all(mask):
            region[...] = value
        else:
            for ch in range(4):
                if mask[ch]:
                    region[..., ch] = value[ch]
    if (
        request.depth is not None
        and target.depth is not None
        and target.depth_bits
        and request.depth_mask
    ):
        target.depth[y0:y1, x0:x1] = _clear_depth_value(float(request.depth), target.depth_bits)
    if request.stencil is not None and target.stencil is not None and target.stencil_bits:
        smax = (1 << target.stencil_bits) - 1
        wm = int(request.stencil_write_mask) & smax
        value = int(request.stencil) & smax
        region = target.stencil[y0:y1, x0:x1]
        if wm == smax:
            region[...] = value
        elif wm:
            region[...] = (region & ~np.uint8(wm)) | np.uint8(value & wm)


def read_pixels(target: RenderTarget, x: int, y: int, width: int, height: int) -> np.ndarray:
    """uint8 (height, width, 4) rows bottom-up; pixels outside the attachment read as 0."""
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, target.width), min(y + height, target.height)
    if (
        target.color is not None
        and (x0, y0, x1, y1) == (x, y, x + width, y + height)
        and (width > 0 and height > 0)
    ):  # wholly inside: one copy, no zero fill first
        return target.color[y0:y1, x0:x1].copy()
    dtype = target.color.dtype if target.color is not None else np.uint8
    out = np.zeros((max(height, 0), max(width, 0), 4), dtype)
    if target.color is None or width <= 0 or height <= 0:
        return out
    if x1 > x0 and y1 > y0:
        out[y0 - y : y1 - y, x0 - x : x1 - x] = target.color[y0:y1, x0:x1]
    return out
