"""Colour writes to several draw buffers and to float and sRGB attachments.

A target whose ``RenderTarget.multi()`` is true (WEBGL_draw_buffers' explicit draw-buffer
list, or a colour attachment that is float or sRGB) is drawn on the layered path with
``write_outputs`` as the write step of ``fragment_ops.apply_fragment_ops``: the depth write
as usual, then for each draw buffer i the colour of fragment output i goes through that
attachment's own conversion, blending and colour mask.  8-bit formats use the single-target
code of ``fragment_ops.write_fragments`` unchanged (so the results are those of a
one-attachment draw); the others are here:

* ``RGBA32F`` / ``RGB32F`` (WEBGL_color_buffer_float), ``RGBA16F`` / ``RGB16F``
  (EXT_color_buffer_half_float):
  fragment colours are not clamped (the extensions remove the clamp of ES 2.0.25 section
  3.8.2 for float buffers) and blending works on the stored values unclamped, in float32;
  half-float attachments round the result to binary16 (IEEE round to nearest even) when
  stored.  The RGB formats have no alpha: they store and read 1.
* ``SRGB8_ALPHA8`` (EXT_sRGB): colours are clamped, blending decodes the destination to linear,
  blends in linear space, and the result is encoded linear -> sRGB to 8 bits (EXT_sRGB,
  sections 4.1.8 and 4.2.3: the OpenGL sRGB transfer function, alpha stays linear).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from pywebgl.glsl.interface import FragmentOutput
from pywebgl.pipeline.fragment_ops import TargetViews, blend, write_fragments
from pywebgl.pipeline.framebuffer import clamp01, clear_color_value, clear_rect, depth_from_keys
from pywebgl.pipeline.framebuffer import clear as fb_clear
from pywebgl.renderer import ClearRequest, FixedFunctionState, RenderTarget

FLOAT_FORMATS = frozenset({"RGBA32F", "RGB32F", "RGBA16F", "RGB16F"})
SRGB = "SRGB8_ALPHA8"


def linear_to_srgb(c: np.ndarray) -> np.ndarray:
    """Linear [0, 1] -> sRGB-encoded [0, 1] (EXT_sRGB's transfer function), float32."""
    c = np.asarray(c, np.float32)
    low = c * np.float32(12.92)
    high = np.float32(1.055) * np.power(np.maximum(c, np.float32(0.0031308)),
                                        np.float32(1.0 / 2.4)) - np.float32(0.055)
    return np.where(c <= np.float32(0.0031308), low, high).astype(np.float32)


def srgb_to_linear(c: np.ndarray) -> np.ndarray:
    """sRGB-encoded [0, 1] -> linear [0, 1], float32."""
    c = np.asarray(c, np.float32)
    low = c / np.float32(12.92)
    high = np.power((c + np.float32(0.055)) / np.float32(1.055), np.float32(2.4))
    return np.where(c <= np.float32(0.04045), low, high).astype(np.float32)


_SRGB_DECODE = srgb_to_linear(np.arange(256, dtype=np.float32) / np.float32(255.0))


def store_float(c: np.ndarray, fmt: str) -> np.ndarray:
    """Float colours (k, 4) as a float attachment of ``fmt`` holds them."""
    out = np.array(c, dtype=np.float32)
    if fmt.endswith("16F"):  # binary16, round to nearest even (past 65504: inf, no warning)
        with np.errstate(over="ignore"):
            out = out.astype(np.float16).astype(np.float32)
    if fmt.startswith("RGB") and not fmt.startswith("RGBA"):
        out[:, 3] = 1.0  # no alpha channel: reads 1
    return out


def encode_srgb(c: np.ndarray) -> np.ndarray:
    """Linear colours (k, 4) -> stored sRGB bytes: RGB encoded, alpha linear; clamped to
    [0, 1] first, rounded to nearest."""
    x = clamp01(np.asarray(c, np.float32), np.empty(np.shape(c), np.float32))
    x[:, :3] = linear_to_srgb(x[:, :3])
    return np.rint(x * np.float32(255.0)).astype(np.uint8)


def decode_srgb(d: np.ndarray) -> np.ndarray:
    """Stored sRGB bytes (k, 4) -> linear float32 colours."""
    out = np.empty(d.shape, np.float32)
    out[:, :3] = _SRGB_DECODE[d[:, :3]]
    out[:, 3] = d[:, 3].astype(np.float32) / np.float32(255.0)
    return out


def encode_clear(color: tuple[float, float, float, float], fmt: str) -> np.ndarray:
    """The value ``clear`` stores in a float or sRGB attachment (a (4,) array)."""
    c = np.asarray([color], np.float32)
    if fmt in FLOAT_FORMATS:
        return store_float(c, fmt)[0]
    return encode_srgb(c)[0]


def is_special(fmt: str) -> bool:
    """Formats this module stores (the others are the 8-bit formats of framebuffer.py)."""
    return fmt in FLOAT_FORMATS or fmt == SRGB


def stack_outputs(out: FragmentOutput, target: RenderTarget, frag_outputs: int) -> np.ndarray:
    """The colour each draw buffer receives, (m, n, 4) float32: gl_FragData[i], or
    gl_FragColor broadcast to every draw buffer when the shader enabled GL_EXT_draw_buffers
    (``frag_outputs`` > 1), else to draw buffer 0 only.  n = the draw buffers written."""
    n_targets = len(target.outputs())
    if out.data is not None:
        arrays = out.data[:n_targets]
    else:
        n = min(n_targets, frag_outputs if frag_outputs > 1 else 1)
        arrays = [out.color] * n
    m = out.color.shape[0]
    if not arrays:
        return np.zeros((m, 0, 4), np.float32)
    return np.stack([np.asarray(a, np.float32) for a in arrays], axis=1)


def _attachment_views(views: TargetViews) -> list[TargetViews | None]:
    """One TargetViews (colour only) per draw buffer, cached on ``views``."""
    cached = getattr(views, "_attachment_views", None)
    if cached is None:
        t = views.target
        cached = []
        for att in t.outputs():
            if att is None:
                cached.append(None)
                continue
            sub = RenderTarget(t.width, t.height, att.data, None, None,
                               color_format=att.format, is_default=False)
            cached.append(TargetViews(sub))
        views._attachment_views = cached
    return cached


def write_outputs(
    views: TargetViews,
    state: FixedFunctionState,
    pix: np.ndarray,
    zq: np.ndarray,
    color: np.ndarray,
) -> None:
    """``fragment_ops.write_fragments`` for a ``multi()`` target: fragments on distinct
    pixels that passed every test; ``color`` (k, n, 4), one colour per draw buffer."""
    if state.depth_test and views.has_depth and state.depth_mask:
        views.set_depth(pix, depth_from_keys(zq, views.target.depth_bits))
    if not any(state.color_mask):
        return
    for i, sub in enumerate(_attachment_views(views)):
        if sub is None or i >= color.shape[1]:
            continue
        c = color[:, i]
        fmt = sub.target.color_format
        if is_special(fmt):
            _write_special(sub, state, pix, c, fmt)
        else:  # 8-bit formats: the single-target conversion (no depth: sub has none)
            write_fragments(sub, state, pix, zq, np.ascontiguousarray(c))


def _write_special(sub: TargetViews, state: FixedFunctionState, pix: np.ndarray,
                   color: np.ndarray, fmt: str) -> None:
    mask = state.color_mask
    need_old = state.blend or not all(mask)
    old = sub.get_color(pix) if need_old else None
    if fmt in FLOAT_FORMATS:
        src = np.asarray(color, np.float32)
        if state.blend:  # unclamped source and destination (float buffers)
            src = blend(state, np.ascontiguousarray(src.T), np.ascontiguousarray(
                old.T, dtype=np.float32)).T
        new = store_float(src, fmt)
    else:  # sRGB: blend in linear space
        src = clamp01(np.asarray(color, np.float32), np.empty(color.shape, np.float32))
        if state.blend:
            src = blend(state, np.ascontiguousarray(src.T), np.ascontiguousarray(
                decode_srgb(old).T)).T
        new = encode_srgb(src)
    if not all(mask):
        keep = ~np.array(mask, bool)
        new[:, keep] = old[:, keep]
    sub.set_color(pix, new)


def clear(target: RenderTarget, request: ClearRequest) -> None:
    """glClear of a ``multi()`` target: every draw buffer's attachment gets the clear colour
    in its own format (WEBGL_draw_buffers: clear writes all draw buffers; float attachments
    take the unclamped colour), depth and stencil as ``framebuffer.clear``."""
    color = request.color
    fb_clear(target, replace(request, color=None))
    if color is None or not any(request.color_mask):
        return
    x0, y0, x1, y1 = clear_rect(target, request)
    if x1 <= x0 or y1 <= y0:
        return
    mask = np.array(request.color_mask, bool)
    for att in target.outputs():
        if att is None:
            continue
        if att.format in FLOAT_FORMATS:
            raw = request.color_unclamped if request.color_unclamped is not None else color
            value = encode_clear(tuple(raw), att.format)
        elif att.format == SRGB:
            value = encode_clear(tuple(color), att.format)
        else:
            value = clear_color_value(tuple(color), att.format)
        region = att.data[y0:y1, x0:x1]
        if mask.all():
            region[...] = value
        else:
            region[..., mask] = value[mask]
