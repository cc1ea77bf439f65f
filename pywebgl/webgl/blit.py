"""blitFramebuffer (ES 3.0.6 section 4.3.3; WebGL 2.0 section 5.x): a rectangle of the read
framebuffer copied, scaled and possibly flipped, to a rectangle of the draw framebuffer.

Each destination pixel whose centre lies in the destination rectangle (clipped to the draw
buffer and the scissor box: blits bypass every other fragment operation and the write masks)
takes the source point mapped linearly from its centre: NEAREST reads the source pixel under
it, LINEAR filters the four nearest ones (clamped to the read buffer).  A destination pixel
whose source pixel lies outside the read buffer is left unchanged.  Colour is converted from
the read buffer's format to each draw buffer's (normalised values, re-quantised; sRGB
decoded and encoded); depth and stencil are copied with NEAREST.

Errors in the order ANGLE checks them: unknown mask bits (INVALID_VALUE), the filter
(INVALID_ENUM), LINEAR with depth or stencil (INVALID_OPERATION), an incomplete read or draw
framebuffer (INVALID_FRAMEBUFFER_OPERATION), a multisampled draw framebuffer or a
multisampled read one with scaling (INVALID_OPERATION), depth / stencil formats that differ
(INVALID_OPERATION), and a blit whose source and destination are the same image
(INVALID_OPERATION, WebGL 2.0's feedback rule).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl.webgl import enums as E
from pywebgl.webgl import validate as V
from pywebgl.webgl.formats import COLOR_FORMAT_BITS
from pywebgl.webgl.objects import WebGLRenderbuffer

_MASK = E.COLOR_BUFFER_BIT | E.DEPTH_BUFFER_BIT | E.STENCIL_BUFFER_BIT


def _to_linear_float(data: np.ndarray, fmt: str) -> np.ndarray:
    out = data.astype(np.float32)
    if data.dtype == np.uint8:
        out /= np.float32(255.0)
        if fmt == "SRGB8_ALPHA8":
            rgb = out[..., :3]
            out[..., :3] = np.where(rgb <= 0.04045, rgb / 12.92,
                                    ((rgb + 0.055) / 1.055) ** 2.4)
    return out


def _store(values: np.ndarray, fmt: str, like: np.ndarray) -> np.ndarray:
    """Linear float RGBA -> the storage of a ``fmt`` attachment (dtype of ``like``)."""
    bits = COLOR_FORMAT_BITS[fmt]
    if like.dtype != np.uint8:
        out = values.astype(np.float16).astype(np.float32) if "16F" in fmt else values.copy()
        if bits[3] == 0:
            out[..., 3] = 1.0
        return out
    v = np.clip(values, 0.0, 1.0)
    if fmt == "SRGB8_ALPHA8":
        rgb = v[..., :3]
        v = v.copy()
        v[..., :3] = np.where(rgb <= 0.0031308, rgb * 12.92,
                              1.055 * np.power(rgb, 1 / 2.4) - 0.055)
    out = np.empty(v.shape, np.uint8)
    for c, b in enumerate(bits):
        if b == 0:
            out[..., c] = 255
            continue
        top = (1 << b) - 1
        q = np.floor(v[..., c] * top + 0.5).astype(np.int64)
        out[..., c] = (q * 255 + top // 2) // top
    return out


def _ds_format(att: Any) -> int | None:
    obj = None if att is None else att.obj
    return obj._internal_format if isinstance(obj, WebGLRenderbuffer) else None


class BlitAPI:
    def blitFramebuffer(self: Any, srcX0: int, srcY0: int, srcX1: int, srcY1: int,  # noqa: N803
                        dstX0: int, dstY0: int, dstX1: int, dstY1: int,  # noqa: N803
                        mask: int, filter: int) -> None:  # noqa: A002 - IDL name
        fn = "blitFramebuffer"
        src = [self._int(v) for v in (srcX0, srcY0, srcX1, srcY1)]
        dst = [self._int(v) for v in (dstX0, dstY0, dstX1, dstY1)]
        m, f = self._int(mask) & 0xFFFFFFFF, self._int(filter)
        if m & ~_MASK:
            self._error(E.INVALID_VALUE, f"{fn}: mask has unknown bits")
            return
        if f not in (E.NEAREST, E.LINEAR):
            self._error(E.INVALID_ENUM, f"{fn}: filter")
            return
        if f == E.LINEAR and m & (E.DEPTH_BUFFER_BIT | E.STENCIL_BUFFER_BIT):
            self._error(E.INVALID_OPERATION, f"{fn}: LINEAR blits colour only")
            return
        draw = self._framebuffer_target(fn)
        if draw is None:
            return
        with self._reading():
            read = self._framebuffer_target(fn)
        if read is None:
            return
        read_fb, draw_fb = self._misc2.read_framebuffer, self._framebuffers.framebuffer
        if not self._blit_allowed(fn, read_fb, draw_fb, src, dst, m):
            return
        self._flush_renderer()  # the arrays below are read and written in place
        rect = self._blit_rect(draw, dst)
        if rect is None:
            return
        if m & E.COLOR_BUFFER_BIT and read.color is not None:
            self._blit_color(read, draw, src, dst, rect, f)
        if m & E.DEPTH_BUFFER_BIT and read.depth is not None and draw.depth is not None:
            self._blit_plane(read.depth, draw.depth, src, dst, rect)
        if m & E.STENCIL_BUFFER_BIT and read.stencil is not None and draw.stencil is not None:
            self._blit_plane(read.stencil, draw.stencil, src, dst, rect)
        self._mark_default_dirty(draw)

    @staticmethod
    def _int(v: Any) -> int:
        return V.to_int(v)

    def _blit_allowed(self: Any, fn: str, read_fb: Any, draw_fb: Any, src: list[int],
                      dst: list[int], m: int) -> bool:
        read_samples = _samples(read_fb)
        if _samples(draw_fb):
            self._error(E.INVALID_OPERATION, f"{fn}: the draw framebuffer is multisampled")
            return False
        if read_samples and (abs(src[2] - src[0]), abs(src[3] - src[1])) != (
            abs(dst[2] - dst[0]), abs(dst[3] - dst[1])
        ):
            self._error(E.INVALID_OPERATION, f"{fn}: a multisample resolve cannot scale")
            return False
        if read_fb is not None and draw_fb is not None:
            for bit, point in ((E.DEPTH_BUFFER_BIT, E.DEPTH_ATTACHMENT),
                               (E.STENCIL_BUFFER_BIT, E.STENCIL_ATTACHMENT)):
                ra, da = read_fb._attachments.get(point), draw_fb._attachments.get(point)
                if m & bit and ra is not None and da is not None and (
                    _ds_format(ra) != _ds_format(da)
                ):
                    self._error(E.INVALID_OPERATION, f"{fn}: depth/stencil formats differ")
                    return False
            if self._blit_same_image(read_fb, draw_fb, m):
                self._error(E.INVALID_OPERATION, f"{fn}: source and destination are one image")
                return False
        elif read_fb is None and draw_fb is None:
            self._error(E.INVALID_OPERATION, f"{fn}: source and destination are one image")
            return False
        return True

    def _blit_same_image(self: Any, read_fb: Any, draw_fb: Any, m: int) -> bool:
        def image(att: Any) -> tuple | None:
            return None if att is None else (id(att.obj), att.tex_target, att.level)

        if m & E.COLOR_BUFFER_BIT:
            src = image(read_fb._attachments.get(read_fb._read_buffer))
            for i, b in enumerate(draw_fb._draw_buffers):
                if b != E.NONE and src is not None and image(
                    draw_fb._attachments.get(E.COLOR_ATTACHMENT0 + i)
                ) == src:
                    return True
        for bit, point in ((E.DEPTH_BUFFER_BIT, E.DEPTH_ATTACHMENT),
                           (E.STENCIL_BUFFER_BIT, E.STENCIL_ATTACHMENT)):
            a = image(read_fb._attachments.get(point))
            if m & bit and a is not None and a == image(draw_fb._attachments.get(point)):
                return True
        return False

    def _blit_rect(self: Any, draw: Any, dst: list[int]) -> tuple[int, int, int, int] | None:
        """The destination pixels written: (x0, y0, x1, y1), clipped."""
        x0, x1 = sorted((dst[0], dst[2]))
        y0, y1 = sorted((dst[1], dst[3]))
        x0, y0, x1, y1 = max(x0, 0), max(y0, 0), min(x1, draw.width), min(y1, draw.height)
        scissor = self._fixed.scissor
        if scissor.enabled:
            sx, sy, sw, sh = scissor.box
            x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
        if x1 <= x0 or y1 <= y0:
            return None
        return x0, y0, x1, y1

    @staticmethod
    def _source_coords(src: list[int], dst: list[int], rect: tuple) -> tuple:
        """Source x of each destination column and y of each row (pixel units)."""
        x0, y0, x1, y1 = rect
        cx = np.arange(x0, x1, dtype=np.float64) + 0.5
        cy = np.arange(y0, y1, dtype=np.float64) + 0.5
        dx, dy = dst[2] - dst[0], dst[3] - dst[1]
        sx = src[0] + (cx - dst[0]) * ((src[2] - src[0]) / dx if dx else 0.0)
        sy = src[1] + (cy - dst[1]) * ((src[3] - src[1]) / dy if dy else 0.0)
        return sx, sy

    def _blit_plane(self: Any, source: np.ndarray, dest: np.ndarray, src: list[int],
                    dst: list[int], rect: tuple) -> None:
        x0, y0, x1, y1 = rect
        sx, sy = self._source_coords(src, dst, rect)
        ix, iy = np.floor(sx).astype(np.int64), np.floor(sy).astype(np.int64)
        h, w = source.shape[:2]
        okx, oky = (ix >= 0) & (ix < w), (iy >= 0) & (iy < h)
        block = dest[y0:y1, x0:x1]
        picked = source[np.clip(iy, 0, h - 1)[:, None], np.clip(ix, 0, w - 1)[None, :]]
        inside = oky[:, None] & okx[None, :]
        if source.ndim == 3:
            inside = inside[..., None]
        block[...] = np.where(inside, picked, block)

    def _blit_color(self: Any, read: Any, draw: Any, src: list[int], dst: list[int],
                    rect: tuple, filt: int) -> None:
        x0, y0, x1, y1 = rect
        sx, sy = self._source_coords(src, dst, rect)
        source = _to_linear_float(read.color, read.color_format)
        h, w = source.shape[:2]
        ix, iy = np.floor(sx).astype(np.int64), np.floor(sy).astype(np.int64)
        inside = ((iy >= 0) & (iy < h))[:, None] & ((ix >= 0) & (ix < w))[None, :]
        if filt == E.NEAREST:
            values = source[np.clip(iy, 0, h - 1)[:, None], np.clip(ix, 0, w - 1)[None, :]]
        else:  # bilinear between the four nearest centres, clamped to the read buffer
            fx, fy = sx - 0.5, sy - 0.5
            lx, ly = np.floor(fx).astype(np.int64), np.floor(fy).astype(np.int64)
            ax, ay = (fx - lx)[None, :, None], (fy - ly)[:, None, None]
            xa, xb = np.clip(lx, 0, w - 1), np.clip(lx + 1, 0, w - 1)
            ya, yb = np.clip(ly, 0, h - 1), np.clip(ly + 1, 0, h - 1)
            def row(y: np.ndarray) -> np.ndarray:
                left, right = source[y[:, None], xa[None, :]], source[y[:, None], xb[None, :]]
                return left * (1 - ax) + right * ax

            values = (row(ya) * (1 - ay) + row(yb) * ay).astype(np.float32)
        for out in draw.outputs():
            if out is None:
                continue
            block = out.data[y0:y1, x0:x1]
            stored = _store(values, out.format, out.data)
            block[...] = np.where(inside[..., None], stored, block)


def _samples(fb: Any) -> int:
    if fb is None:
        return 0
    return max((getattr(att.obj, "_samples", 0) for att in fb._attachments.values()), default=0)

