"""readPixels on a WebGL 2 context (ES 3.0.6 section 4.3.1; WebGL 2.0 sections 3.7.10, 5.x):
from the read framebuffer's read buffer, into an ArrayBufferView (from element
``dstOffset``) or, with a PIXEL_PACK_BUFFER bound, into that buffer at a byte offset, laid out
by PACK_ALIGNMENT, PACK_ROW_LENGTH, PACK_SKIP_PIXELS and PACK_SKIP_ROWS.

A fixed-point read buffer reads as RGBA/UNSIGNED_BYTE, a float one (EXT_color_buffer_float)
as RGBA/FLOAT; any other pair of valid enums is INVALID_OPERATION, an unknown enum
INVALID_ENUM.  No read buffer (READ_BUFFER NONE) is INVALID_OPERATION.  Pixels outside the
framebuffer leave their destination bytes untouched (WebGL 1.0 section 5.14.12).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import pixel_store_webgl2 as PS
from pywebgl.webgl import validate as V
from pywebgl.webgl.api_webgl2_textures import is_offset

READ_FORMATS = frozenset({E.ALPHA, E.RGB, E.RGBA, E2.RED, E2.RG, E2.RED_INTEGER,
                          E2.RG_INTEGER, E2.RGB_INTEGER, E2.RGBA_INTEGER})
READ_TYPES = frozenset({E.UNSIGNED_BYTE, E.BYTE, E.UNSIGNED_SHORT, E.SHORT, E.UNSIGNED_INT,
                        E.INT, E.FLOAT, E2.HALF_FLOAT, E.UNSIGNED_SHORT_5_6_5,
                        E.UNSIGNED_SHORT_4_4_4_4, E.UNSIGNED_SHORT_5_5_5_1,
                        E2.UNSIGNED_INT_2_10_10_10_REV, E2.UNSIGNED_INT_10F_11F_11F_REV,
                        E2.UNSIGNED_INT_5_9_9_9_REV})


class Webgl2ReadPixelsAPI:
    def readPixels(self: Any, x: int, y: int, width: int, height: int, format: int,  # noqa: A002
                   type: int, pixels: Any = None, dstOffset: int = 0) -> Any:  # noqa: A002, N803
        fn = "readPixels"
        fmt, ty = V.to_int(format), V.to_int(type)
        xi, yi, w, h = (V.to_int(v) for v in (x, y, width, height))
        if pixels is not None and not is_offset(pixels) and not isinstance(
            pixels, (np.ndarray, bytearray)
        ):
            raise TypeError(f"{fn}: pixels must be an ArrayBufferView (NumPy array) or offset")
        if fmt not in READ_FORMATS or ty not in READ_TYPES:
            self._error(E.INVALID_ENUM, f"{fn}: format/type")
            return None
        with self._reading():
            target = self._framebuffer_target(fn)
            if target is None:
                return None
            if target.color is None:
                self._error(E.INVALID_OPERATION, f"{fn}: no read buffer")
                return None
            float_buffer = self._reads_float()
        want = (E.RGBA, E.FLOAT) if float_buffer else (E.RGBA, E.UNSIGNED_BYTE)
        if (fmt, ty) != want:
            self._error(E.INVALID_OPERATION, f"{fn}: this read buffer reads as "
                        + ("RGBA/FLOAT" if float_buffer else "RGBA/UNSIGNED_BYTE"))
            return None
        if w < 0 or h < 0:
            self._error(E.INVALID_VALUE, f"{fn}: negative size")
            return None
        dtype = np.dtype(np.float32 if float_buffer else np.uint8)
        if pixels is None and self._buffers2.pixel_pack is None:
            # pywebgl's convenience (as on a WebGL 1 context): a new tightly packed array
            result = np.zeros((h, w, 4), dtype)
            raw = result.reshape(-1).view(np.uint8)
            lay = PS.layout(w, h, 1, 4 * dtype.itemsize, alignment=1)
        else:
            dest = self._pack_destination(fn, pixels, dstOffset, dtype)
            if dest is None:
                return None
            raw, result = dest
            ps, ps2 = self._pixel_store, self._pixel_store2
            lay = PS.layout(w, h, 1, 4 * dtype.itemsize, alignment=ps.pack_alignment,
                            element=dtype.itemsize, row_length=ps2.pack_row_length,
                            skip_pixels=ps2.pack_skip_pixels, skip_rows=ps2.pack_skip_rows)
        if raw.size < lay.required:
            self._error(E.INVALID_OPERATION, f"{fn}: destination too small")
            return None
        block = PS.gather(raw, lay)[0].view(dtype).reshape(h, w, 4)  # what is there now
        x0, y0 = max(xi, 0), max(yi, 0)
        x1, y1 = min(xi + w, target.width), min(yi + h, target.height)
        if x1 > x0 and y1 > y0:
            inside = self.renderer.read_pixels(target, x0, y0, x1 - x0, y1 - y0)
            block[y0 - yi:y1 - yi, x0 - xi:x1 - xi] = inside.astype(dtype)
        PS.scatter(raw, block.view(np.uint8).reshape(1, h, w * 4 * dtype.itemsize), lay)
        return result

    def _pack_destination(self: Any, fn: str, pixels: Any, dst_offset: Any,
                          dtype: np.dtype) -> tuple[np.ndarray, Any] | None:
        """(writable uint8 bytes of the destination from its start, what to return)."""
        pbo = self._buffers2.pixel_pack
        if is_offset(pixels):
            if pbo is None:
                self._error(E.INVALID_OPERATION, f"{fn}: no PIXEL_PACK_BUFFER bound")
                return None
            off = V.to_intptr(pixels)
            if off < 0:
                self._error(E.INVALID_VALUE, f"{fn}: negative offset")
                return None
            if off % dtype.itemsize:
                self._error(E.INVALID_OPERATION, f"{fn}: offset not a multiple of the type size")
                return None
            return pbo._data[off:], None
        if pbo is not None or pixels is None:
            self._error(E.INVALID_OPERATION, f"{fn}: a PIXEL_PACK_BUFFER is bound")
            return None
        arr = np.frombuffer(pixels, np.uint8) if isinstance(pixels, bytearray) else pixels
        if arr.dtype != dtype:
            self._error(E.INVALID_OPERATION, f"{fn}: the view's type does not match type")
            return None
        if not arr.flags.c_contiguous:
            raise TypeError(f"{fn}: pixels must be a contiguous array")
        flat = arr.reshape(-1).view(np.uint8)
        start = (V.to_int(dst_offset) & 0xFFFFFFFF) * dtype.itemsize
        if start > flat.size:
            self._error(E.INVALID_VALUE, f"{fn}: dstOffset past the end of the view")
            return None
        return flat[start:], pixels
