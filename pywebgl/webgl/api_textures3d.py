"""3D and 2D-array textures on a WebGL 2 context (ES 3.0.6 sections 3.8.3-3.8.6; WebGL 2.0
section 3.7.6): texImage3D, texSubImage3D, texStorage3D, copyTexSubImage3D and the compressed
3D uploads.

A level of a TEXTURE_3D or TEXTURE_2D_ARRAY texture is one ``TextureLevel`` whose ``depth``
is its layer count and whose arrays carry the layers first: (d, h, w, 4) colour, (d, h, w)
depth, in the storage kinds of ``texture_formats_webgl2``.  A 3D level halves its depth with
the level; a 2D array keeps its layer count.  ``framebufferTextureLayer`` attaches one layer
(a view of that array), so rendering into it writes the texture.  Sampling them needs
GLSL ES 3.00's sampler3D / sampler2DArray: the pipeline's samplers do not read these levels
yet (see the README), and generateMipmap of them is not implemented (INVALID_OPERATION).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.webgl import compressed as C
from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import texture_formats_webgl2 as T2
from pywebgl.webgl import validate as V
from pywebgl.webgl.api_textures import source_to_rgba
from pywebgl.webgl.api_webgl2_textures import LAYERED, is_offset, is_view
from pywebgl.webgl.objects import TextureLevel

_LAYERED = frozenset(LAYERED)


def _max_size(target: int) -> tuple[int, int]:
    """(largest width/height, largest depth) of a level 0."""
    if target == E2.TEXTURE_3D:
        return limits.MAX_3D_TEXTURE_SIZE, limits.MAX_3D_TEXTURE_SIZE
    return limits.MAX_TEXTURE_SIZE, limits.MAX_ARRAY_TEXTURE_LAYERS


class Texture3DAPI:
    def _layered_target(self: Any, target: Any, fn: str) -> tuple[int, Any] | None:
        tex = self._texture_for_target(target, fn, _LAYERED)
        return None if tex is None else (V.to_int(target, "target"), tex)

    def _layered_level(self: Any, target: Any, level: int, fn: str) -> TextureLevel | None:
        """The defined level a sub-image call writes into, else None after the GL error."""
        found = self._layered_target(target, fn)
        if found is None:
            return None
        t, tex = found
        lv = tex._level(t, level)
        if lv is None:
            self._error(E.INVALID_OPERATION, f"{fn}: level not defined")
        return lv

    def _check_volume(self: Any, t: int, level: int, w: int, h: int, d: int, fn: str) -> bool:
        size, layers = _max_size(t)
        if level < 0 or level > V.max_level(size):
            self._error(E.INVALID_VALUE, f"{fn}: level")
            return False
        depth_limit = layers >> level if t == E2.TEXTURE_3D else layers
        if min(w, h, d) < 0 or max(w, h) > size >> level or d > depth_limit:
            self._error(E.INVALID_VALUE, f"{fn}: width/height/depth")
            return False
        return True

    def _volume_data(self: Any, fn: str, data: Any, src_offset: Any, w: int, h: int, d: int,
                     f: int, ty: int, ifmt: int) -> tuple[np.ndarray, Any] | None:
        """Stored (d, h, w, ...) data of a client block / null / PBO / image source."""
        if data is not None and not is_view(data) and not is_offset(data):
            if self._buffers2.pixel_unpack is not None:
                self._error(E.INVALID_OPERATION, f"{fn}: a PIXEL_UNPACK_BUFFER is bound")
                return None
            source = source_to_rgba(data)  # an image of d layers stacked top to bottom
            if source.shape[0] < h * d or source.shape[1] < w:
                self._error(E.INVALID_VALUE, f"{fn}: the source is smaller than the volume")
                return None
            layers = [self._source_data(fn, source[i * h:(i + 1) * h, :w], f, ty, ifmt)
                      for i in range(d)]
            if any(layer is None for layer in layers):
                return None
            return np.stack(layers) if d else T2.empty(w, h, ifmt, 0)[0], None
        ps = self._pixel_store
        if (ps.unpack_flip_y or ps.unpack_premultiply_alpha) and data is not None:
            self._error(E.INVALID_OPERATION, f"{fn}: UNPACK_FLIP_Y / PREMULTIPLY_ALPHA with "
                        "3D data (WebGL 2.0 section 5.x)")
            return None
        self._layered_now = True
        try:
            block = self._client_block(fn, data, src_offset, w, h, d, f, ty)
        finally:
            self._layered_now = False
        if block is None:
            return None
        if block is False:
            return T2.empty(w, h, ifmt, d)
        got, stencil = self._decode_block(block, w, h, f, ty, ifmt, False)
        if d == 1:  # one image: keep the layer axis
            got = got[None]
            stencil = None if stencil is None else stencil[None]
        return got, stencil

    def texImage3D(self: Any, target: int, level: int, internalformat: int, width: int,
                   height: int, depth: int, border: int, format: int, type: int,  # noqa: A002
                   source: Any = None, srcOffset: int = 0) -> None:  # noqa: N803
        fn = "texImage3D"
        lvl, ifmt, f, ty = (V.to_int(v) for v in (level, internalformat, format, type))
        w, h, d, b = (V.to_int(v) for v in (width, height, depth, border))
        found = self._layered_target(target, fn)
        if found is None:
            return
        t, tex = found
        if not self._check_types(fn, ifmt, f, ty):
            return
        if t == E2.TEXTURE_3D and T2.stored_kind(ifmt) == "depth":
            self._error(E.INVALID_OPERATION, f"{fn}: a depth format in a 3D texture")
            return
        if tex._immutable_levels:
            self._error(E.INVALID_OPERATION, f"{fn}: the texture is immutable (texStorage3D)")
            return
        if not self._check_volume(t, lvl, w, h, d, fn):
            return
        if b != 0:
            self._error(E.INVALID_VALUE, f"{fn}: border must be 0")
            return
        if not self._level_fits(tex, t, lvl, w, h * max(d, 1), fn, T2.texel_bytes(ifmt)):
            return
        got = self._volume_data(fn, source, srcOffset, w, h, d, f, ty, ifmt)
        if got is None:
            return
        self._flush_renderer()
        tex._faces[0][lvl] = TextureLevel(w, h, ifmt, ty, got[0], got[1], depth=d)

    def texSubImage3D(self: Any, target: int, level: int, xoffset: int, yoffset: int,
                      zoffset: int, width: int, height: int, depth: int,
                      format: int, type: int, source: Any = None,  # noqa: A002
                      srcOffset: int = 0) -> None:  # noqa: N803
        fn = "texSubImage3D"
        lvl, f, ty = V.to_int(level), V.to_int(format), V.to_int(type)
        x, y, z = V.to_int(xoffset), V.to_int(yoffset), V.to_int(zoffset)
        w, h, d = V.to_int(width), V.to_int(height), V.to_int(depth)
        lv = self._layered_level(target, lvl, fn)
        if lv is None:
            return
        if not self._check_types(fn, lv.internal_format, f, ty):
            return
        if min(x, y, z, w, h, d) < 0 or x + w > lv.width or y + h > lv.height or (
            z + d > lv.depth
        ):
            self._error(E.INVALID_VALUE, f"{fn}: box outside the level")
            return
        if source is None:
            self._error(E.INVALID_VALUE, f"{fn}: no pixels")
            return
        got = self._volume_data(fn, source, srcOffset, w, h, d, f, ty, lv.internal_format)
        if got is None:
            return
        self._flush_renderer()
        lv.data[z:z + d, y:y + h, x:x + w] = got[0]
        if lv.stencil is not None and got[1] is not None:
            lv.stencil[z:z + d, y:y + h, x:x + w] = got[1]

    def texStorage3D(self: Any, target: int, levels: int, internalformat: int, width: int,
                     height: int, depth: int) -> None:
        fn = "texStorage3D"
        n, ifmt = V.to_int(levels), V.to_int(internalformat)
        w, h, d = V.to_int(width), V.to_int(height), V.to_int(depth)
        found = self._layered_target(target, fn)
        if found is None:
            return
        t, tex = found
        sized = T2.lookup(ifmt)
        if sized is None:
            self._error(E.INVALID_ENUM, f"{fn}: internalformat is not a sized format")
            return
        if n < 1 or min(w, h, d) < 1:
            self._error(E.INVALID_VALUE, f"{fn}: levels/width/height/depth below 1")
            return
        size, layers = _max_size(t)
        if max(w, h) > size or d > layers:
            self._error(E.INVALID_VALUE, f"{fn}: width/height/depth")
            return
        if t == E2.TEXTURE_3D and sized.kind == "depth":
            self._error(E.INVALID_OPERATION, f"{fn}: a depth format in a 3D texture")
            return
        if tex._immutable_levels:
            self._error(E.INVALID_OPERATION, f"{fn}: the texture is immutable already")
            return
        biggest = max(w, h, d) if t == E2.TEXTURE_3D else max(w, h)
        if n > biggest.bit_length():
            self._error(E.INVALID_OPERATION, f"{fn}: more levels than the size has")
            return
        def dims(k: int) -> tuple[int, int, int]:
            return (max(w >> k, 1), max(h >> k, 1), max(d >> k, 1) if t == E2.TEXTURE_3D else d)
        total = sum(a * b * c for a, b, c in (dims(k) for k in range(n)))
        if not self._storage.allows(total * T2.texel_bytes(ifmt), 0):
            self._error(E.OUT_OF_MEMORY, f"{fn}: out of texture memory")
            return
        self._flush_renderer()
        face = tex._faces[0]
        face.clear()
        for k in range(n):
            lw, lh, ld = dims(k)
            data, stencil = T2.empty(lw, lh, ifmt, ld)
            face[k] = TextureLevel(lw, lh, ifmt, sized.types[0], data, stencil, depth=ld)
        tex._immutable_levels = n

    def copyTexSubImage3D(self: Any, target: int, level: int, xoffset: int, yoffset: int,
                          zoffset: int, x: int, y: int, width: int, height: int) -> None:
        """The read framebuffer's rectangle into layer ``zoffset`` (ES 3.0.6 3.8.5)."""
        fn = "copyTexSubImage3D"
        lvl, xo, yo, z = (V.to_int(v) for v in (level, xoffset, yoffset, zoffset))
        xi, yi, w, h = (V.to_int(v) for v in (x, y, width, height))
        lv = self._layered_level(target, lvl, fn)
        if lv is None:
            return
        if min(xo, yo, z, w, h) < 0 or xo + w > lv.width or yo + h > lv.height or (
            z >= lv.depth
        ):
            self._error(E.INVALID_VALUE, f"{fn}: rectangle outside the level")
            return
        kind = T2.stored_kind(lv.internal_format)
        with self._reading():
            # ES 3.0.6 section 3.8.5: fixed-point colour copies into fixed-point formats,
            # float into float; integer and depth formats take no colour copy
            if kind not in ("rgba8", "srgb8", "float") or (kind == "float") != (
                self._reads_float()
            ):
                self._error(E.INVALID_OPERATION, f"{fn}: the read buffer's component type "
                            "does not match the texture's")
                return
            got = self._read_framebuffer_rect(xi, yi, w, h, fn)
        if got is None:
            return
        rgba, _, (rows, cols) = got
        self._flush_renderer()
        dest = lv.data[z, yo:yo + h, xo:xo + w]
        block = rgba[rows, cols]
        if kind == "float":
            block = block.astype(np.float32) / np.float32(255.0)
        sized = T2.lookup(lv.internal_format)
        if sized is not None and sized.channels < 4:  # channels the format lacks read as 0/1
            block = block.copy()
            block[..., sized.channels:3] = 0
            block[..., 3] = 255 if kind != "float" else 1.0
        dest[rows, cols] = block

    # -- compressed (ES 3.0.6 section 3.8.6: 2D arrays only) -----------------------------
    def compressedTexImage3D(self: Any, target: int, level: int, internalformat: int,
                             width: int, height: int, depth: int, border: int, data: Any,
                             srcOffset: int = 0, srcLengthOverride: int = 0) -> None:  # noqa: N803
        fn = "compressedTexImage3D"
        lvl, ifmt = V.to_int(level), V.to_int(internalformat)
        w, h, d, b = (V.to_int(v) for v in (width, height, depth, border))
        found = self._layered_target(target, fn)
        if found is None:
            return
        t, tex = found
        fmt = C.FORMATS.get(ifmt)
        if fmt is None or not self._extension_enabled(fmt.extension):
            self._error(E.INVALID_ENUM, f"{fn}: compressed format not enabled")
            return
        if t == E2.TEXTURE_3D:
            self._error(E.INVALID_OPERATION, f"{fn}: compressed formats are 2D-array only")
            return
        if not self._check_volume(t, lvl, w, h, d, fn) or b != 0:
            if b != 0:
                self._error(E.INVALID_VALUE, f"{fn}: border must be 0")
            return
        layers = _compressed_layers(self, ifmt, data, srcOffset, srcLengthOverride, (w, h, d), fn)
        if layers is None:
            return
        self._flush_renderer()
        data3 = np.stack(layers) if layers else np.zeros((0, h, w, 4), np.uint8)
        tex._faces[0][lvl] = TextureLevel(w, h, ifmt, 0, data3, depth=d)

    def compressedTexSubImage3D(self: Any, target: int, level: int, xoffset: int,
                                yoffset: int, zoffset: int, width: int, height: int,
                                depth: int, format: int, data: Any,  # noqa: A002
                                srcOffset: int = 0, srcLengthOverride: int = 0) -> None:  # noqa: N803
        fn = "compressedTexSubImage3D"
        lvl, f = V.to_int(level), V.to_int(format)
        x, y, z = V.to_int(xoffset), V.to_int(yoffset), V.to_int(zoffset)
        w, h, d = V.to_int(width), V.to_int(height), V.to_int(depth)
        found = self._layered_target(target, fn)
        if found is None:
            return
        t, tex = found
        fmt = C.FORMATS.get(f)
        if fmt is None or not self._extension_enabled(fmt.extension):
            self._error(E.INVALID_ENUM, f"{fn}: compressed format not enabled")
            return
        lv = tex._level(t, lvl)
        if lv is None or lv.internal_format != f:
            self._error(E.INVALID_OPERATION, f"{fn}: no level of that format")
            return
        if min(x, y, z, w, h, d) < 0 or x + w > lv.width or y + h > lv.height or (
            z + d > lv.depth
        ):
            self._error(E.INVALID_VALUE, f"{fn}: box outside the level")
            return
        bw, bh = fmt.block_width, fmt.block_height
        if x % bw or y % bh or (w % bw and x + w != lv.width) or (h % bh and y + h != lv.height):
            self._error(E.INVALID_OPERATION, f"{fn}: not on block boundaries")
            return
        layers = _compressed_layers(self, f, data, srcOffset, srcLengthOverride, (w, h, d), fn)
        if layers is None:
            return
        self._flush_renderer()
        for i, layer in enumerate(layers):
            lv.data[z + i, y:y + h, x:x + w] = layer


def _compressed_layers(ctx: Any, ifmt: int, data: Any, src_offset: Any, length: Any,
                       size: tuple[int, int, int], fn: str) -> list[np.ndarray] | None:
    """The ``d`` decoded RGBA layers of a w x h x d compressed upload, or None after the GL
    error (the data must hold exactly d images of the format's size, ES 3.0.6 section
    3.8.6)."""
    w, h, d = size
    fmt = C.FORMATS[ifmt]
    raw = _compressed_bytes(ctx, data, src_offset, length, fn)
    if raw is None:
        return None
    per_layer = C.byte_length(fmt, w, h)
    if raw.size != per_layer * d:
        ctx._error(E.INVALID_VALUE, f"{fn}: data size does not match the dimensions")
        return None
    return [C.decode(ifmt, raw[i * per_layer:(i + 1) * per_layer], w, h)
            for i in range(d)]


def _compressed_bytes(ctx: Any, data: Any, src_offset: Any, length: Any,
                      fn: str) -> np.ndarray | None:
    if ctx._buffers2.pixel_unpack is not None or is_offset(data):
        ctx._error(E.INVALID_OPERATION, f"{fn}: compressed uploads from a PIXEL_UNPACK_BUFFER "
                   "are not supported")
        return None
    raw = V.buffer_bytes(data)
    if raw is None:
        raise TypeError(f"{fn}: data must be an ArrayBufferView")
    size = data.dtype.itemsize if isinstance(data, np.ndarray) else 1
    off = (V.to_int(src_offset) & 0xFFFFFFFF) * size
    n = (V.to_int(length) & 0xFFFFFFFF) * size
    if off > raw.size or off + n > raw.size:
        ctx._error(E.INVALID_VALUE, f"{fn}: srcOffset/srcLengthOverride outside data")
        return None
    return raw[off:off + n] if n else raw[off:]
