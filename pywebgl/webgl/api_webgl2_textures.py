"""Textures on a WebGL 2 context (ES 3.0.6 sections 3.7-3.8; WebGL 2.0 sections 3.7.6,
5.x): the sized internal formats of ``texture_formats_webgl2`` for texImage2D /
texSubImage2D, immutable storage (texStorage2D: a later texImage2D is INVALID_OPERATION),
the ES 3.0 texture parameters, the ES 3.0 pixel-store parameters and uploads from a
PIXEL_UNPACK_BUFFER.  3D and 2D-array textures: ``api_textures3d.py``.

The data forms of texImage2D / texSubImage2D (WebGL 2.0 IDL): an ArrayBufferView (with an
element offset ``srcOffset``), null, a byte offset into the bound PIXEL_UNPACK_BUFFER, or a
TexImageSource (an image, canvas, array).  With a PIXEL_UNPACK_BUFFER bound every form
but the offset is INVALID_OPERATION, and the offset form without one is too.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import formats as F
from pywebgl.webgl import pixel_store_webgl2 as PS
from pywebgl.webgl import texture_formats_webgl2 as T2
from pywebgl.webgl import validate as V
from pywebgl.webgl.api_textures import source_to_rgba
from pywebgl.webgl.compressed import FORMATS as COMPRESSED_FORMATS
from pywebgl.webgl.objects import TextureLevel, WebGLTexture

LAYERED = (E2.TEXTURE_3D, E2.TEXTURE_2D_ARRAY)
TEXTURE_TARGETS = (E.TEXTURE_2D, E.TEXTURE_CUBE_MAP, *LAYERED)
_PIXEL_STORE = {
    E2.UNPACK_ROW_LENGTH: "unpack_row_length", E2.UNPACK_IMAGE_HEIGHT: "unpack_image_height",
    E2.UNPACK_SKIP_PIXELS: "unpack_skip_pixels", E2.UNPACK_SKIP_ROWS: "unpack_skip_rows",
    E2.UNPACK_SKIP_IMAGES: "unpack_skip_images", E2.PACK_ROW_LENGTH: "pack_row_length",
    E2.PACK_SKIP_PIXELS: "pack_skip_pixels", E2.PACK_SKIP_ROWS: "pack_skip_rows",
}
_WRAPS = frozenset({E.REPEAT, E.CLAMP_TO_EDGE, E.MIRRORED_REPEAT})
_PARAMS = {  # pname -> (attribute, allowed values or None for a number)
    E2.TEXTURE_BASE_LEVEL: ("_base_level", None),
    E2.TEXTURE_MAX_LEVEL: ("_max_level", None),
    E2.TEXTURE_MIN_LOD: ("_min_lod", None),
    E2.TEXTURE_MAX_LOD: ("_max_lod", None),
    E2.TEXTURE_WRAP_R: ("_wrap_r", _WRAPS),
    E2.TEXTURE_COMPARE_MODE: ("_compare_mode", frozenset({E.NONE, E2.COMPARE_REF_TO_TEXTURE})),
    E2.TEXTURE_COMPARE_FUNC: ("_compare_func", frozenset(range(E.NEVER, E.ALWAYS + 1))),
}
_LODS = (E2.TEXTURE_MIN_LOD, E2.TEXTURE_MAX_LOD)
_SOURCE_CHANNELS = {E2.RED: [0], E2.RED_INTEGER: [0], E2.RG: [0, 1], E2.RG_INTEGER: [0, 1],
                    E.RGB: [0, 1, 2], E2.RGB_INTEGER: [0, 1, 2], E.RGBA: [0, 1, 2, 3],
                    E2.RGBA_INTEGER: [0, 1, 2, 3]}


def is_view(data: Any) -> bool:
    return isinstance(data, (np.ndarray, bytes, bytearray, memoryview))


def is_offset(data: Any) -> bool:
    return isinstance(data, (int, float, np.integer, np.floating)) and not isinstance(data, bool)


def _image_args(fn: str, args: tuple[Any, ...], n: int,
                counts: str) -> tuple[list[Any], Any, Any, Any, np.ndarray | None, Any]:
    """The WebGL 2 texImage2D / texSubImage2D overloads (WebGL 2.0 section 3.7.6) after the
    offsets: (format, type, TexImageSource), or ``n`` size arguments, format, type, pixels
    (an ArrayBufferView, a PIXEL_UNPACK_BUFFER offset, null, or a TexImageSource) and an
    optional srcOffset.  Returns (sizes, format, type, pixels, RGBA source, srcOffset); the
    source form's sizes are the source's width and height (and a 0 border)."""
    if len(args) == 3:
        fmt, ty, src = args
        if src is None:
            raise TypeError(f"{fn}: source must not be None")
        source = source_to_rgba(src)
        return [source.shape[1], source.shape[0], 0][:n], fmt, ty, None, source, 0
    if len(args) not in (n + 3, n + 4):
        raise TypeError(f"{fn} takes {counts} arguments")
    fmt, ty, data = args[n:n + 3]
    src_offset = args[n + 3] if len(args) == n + 4 else 0
    if data is None or is_view(data) or is_offset(data):
        return list(args[:n]), fmt, ty, data, None, src_offset
    return list(args[:n]), fmt, ty, None, source_to_rgba(data), src_offset


class Webgl2TextureAPI:
    # -- binding --------------------------------------------------------------------------
    def _bound_texture(self: Any, target: int) -> WebGLTexture | None:
        if target == E2.TEXTURE_3D:
            return self._units2.binding_3d[self._textures.active]
        if target == E2.TEXTURE_2D_ARRAY:
            return self._units2.binding_2d_array[self._textures.active]
        return super()._bound_texture(target)  # type: ignore[misc]

    def bindTexture(self: Any, target: int, texture: WebGLTexture | None) -> None:
        t = V.to_int(target, "target")
        if t not in LAYERED:
            super().bindTexture(target, texture)  # type: ignore[misc]
            return
        if not self._texture_bindable(texture, t):
            return
        table = self._units2.binding_3d if t == E2.TEXTURE_3D else self._units2.binding_2d_array
        table[self._textures.active] = texture

    def deleteTexture(self: Any, texture: WebGLTexture | None) -> None:
        super().deleteTexture(texture)  # type: ignore[misc]
        if texture is not None and texture._deleted and texture._context is self:
            for table in (self._units2.binding_3d, self._units2.binding_2d_array):
                for i, t in enumerate(table):
                    if t is texture:
                        table[i] = None

    _TEXTURE_TARGETS = frozenset(TEXTURE_TARGETS)  # TextureAPI._texture_for_target checks these

    # -- parameters (ES 3.0.6 section 3.8.7, table 3.16) ------------------------------------
    def _tex_parameter(self: Any, target: Any, pname: Any, param: Any, fn: str) -> None:
        p = V.to_int(pname, "pname")
        if p not in _PARAMS:
            super()._tex_parameter(target, pname, param, fn)  # type: ignore[misc]
            return
        tex = self._texture_for_target(target, fn)
        if tex is None:
            return
        attr, allowed = _PARAMS[p]
        if p in _LODS:
            setattr(tex, attr, V.to_float(param))
            return
        f = V.to_float(param) if isinstance(param, (float, np.floating)) else None
        value = int(math.floor(f)) if f is not None and math.isfinite(f) else V.to_int(param)
        if allowed is None:
            if value < 0:
                self._error(E.INVALID_VALUE, f"{fn}: negative level")
                return
        elif value not in allowed:
            self._error(E.INVALID_ENUM, f"{fn}: param")
            return
        setattr(tex, attr, value)

    def getTexParameter(self: Any, target: int, pname: int) -> Any:
        p = V.to_int(pname, "pname")
        extra = _PARAMS.get(p)
        if extra is None and p not in (E2.TEXTURE_IMMUTABLE_FORMAT, E2.TEXTURE_IMMUTABLE_LEVELS):
            return super().getTexParameter(target, pname)  # type: ignore[misc]
        tex = self._texture_for_target(target, "getTexParameter")
        if tex is None:
            return None
        if p == E2.TEXTURE_IMMUTABLE_FORMAT:
            return tex._immutable_levels > 0
        if p == E2.TEXTURE_IMMUTABLE_LEVELS:
            return tex._immutable_levels
        value = getattr(tex, extra[0])
        return float(value) if p in _LODS else int(value)

    def pixelStorei(self: Any, pname: int, param: Any) -> None:
        p = V.to_int(pname, "pname")
        attr = _PIXEL_STORE.get(p)
        if attr is None:
            super().pixelStorei(pname, param)  # type: ignore[misc]
            return
        v = V.to_int(param, "param")
        if v < 0:
            self._error(E.INVALID_VALUE, "pixelStorei: negative value")
            return
        setattr(self._pixel_store2, attr, v)

    # -- client data --------------------------------------------------------------------------
    def _unpack_layout(self: Any, w: int, h: int, d: int, fmt: int, ty: int) -> PS.Layout:
        ps, ps2 = self._pixel_store, self._pixel_store2
        bpp = T2.bytes_per_pixel(fmt, ty)
        element = bpp if ty in T2.PACKED else np.dtype(T2.ELEMENTS.get(ty, np.uint8)).itemsize
        return PS.layout(w, h, d, bpp, alignment=ps.unpack_alignment, element=element,
                         row_length=ps2.unpack_row_length,
                         image_height=ps2.unpack_image_height if d > 1 or self._layered_now
                         else 0,
                         skip_pixels=ps2.unpack_skip_pixels, skip_rows=ps2.unpack_skip_rows,
                         skip_images=ps2.unpack_skip_images if self._layered_now else 0)

    _layered_now = False  # set while a 3D upload runs (api_textures3d.py)

    def _client_block(self: Any, fn: str, data: Any, src_offset: Any, w: int, h: int, d: int,
                      fmt: int, ty: int) -> np.ndarray | None | bool:
        """The uploaded texels as tightly packed bytes (images, rows, row bytes); None after
        an error; False for null data (a zero-filled level)."""
        pbo = self._buffers2.pixel_unpack
        if is_offset(data):
            if pbo is None:
                self._error(E.INVALID_OPERATION, f"{fn}: no PIXEL_UNPACK_BUFFER bound")
                return None
            off = V.to_intptr(data)
            size = np.dtype(T2.PACKED.get(ty, T2.ELEMENTS.get(ty, np.uint8))).itemsize
            if off < 0:
                self._error(E.INVALID_VALUE, f"{fn}: negative offset")
                return None
            if off % size:
                self._error(E.INVALID_OPERATION, f"{fn}: offset not a multiple of the type size")
                return None
            raw = pbo._data[off:]
        else:
            if pbo is not None:
                self._error(E.INVALID_OPERATION, f"{fn}: a PIXEL_UNPACK_BUFFER is bound")
                return None
            if data is None:
                return False
            want = T2.VIEW_TYPES.get(ty)
            if isinstance(data, np.ndarray):
                if want is None or data.dtype != want:
                    self._error(E.INVALID_OPERATION, f"{fn}: ArrayBufferView type mismatch")
                    return None
                itemsize = data.dtype.itemsize
            elif want is None or want != np.dtype(np.uint8):
                self._error(E.INVALID_OPERATION, f"{fn}: ArrayBufferView type mismatch")
                return None
            else:
                itemsize = 1
            raw = V.buffer_bytes(data)
            start = (V.to_int(src_offset) & 0xFFFFFFFF) * itemsize
            if start > raw.size:
                self._error(E.INVALID_VALUE, f"{fn}: srcOffset past the end of the view")
                return None
            raw = raw[start:]
        lay = self._unpack_layout(w, h, d, fmt, ty)
        if raw.size < lay.required:
            self._error(E.INVALID_OPERATION, f"{fn}: not enough data for the image")
            return None
        return PS.gather(raw, lay)

    def _decode_block(self: Any, block: np.ndarray, w: int, h: int, fmt: int, ty: int,
                      ifmt: int, flip: bool) -> tuple[np.ndarray, np.ndarray | None]:
        """Packed bytes of ``block.shape[0]`` images -> stored data (layers stacked when
        there are several images) and stencil."""
        datas, stencils = [], []
        for image in block:
            data, stencil = T2.decode(np.ascontiguousarray(image).reshape(-1), w, h, fmt, ty, ifmt)
            if flip:
                data = data[::-1]
                stencil = None if stencil is None else stencil[::-1]
            datas.append(np.ascontiguousarray(data))
            stencils.append(stencil)
        if len(datas) == 1:
            return datas[0], stencils[0]
        stencil = None if stencils[0] is None else np.stack(stencils)
        return np.stack(datas), stencil

    def _source_data(self: Any, fn: str, source: np.ndarray, fmt: int, ty: int,
                     ifmt: int) -> np.ndarray | None:
        """A TexImageSource (uint8 RGBA, top row first) as level data of ``ifmt``."""
        kind = T2.stored_kind(ifmt)
        ps = self._pixel_store
        rgba = F.premultiply(source) if ps.unpack_premultiply_alpha else source
        if ps.unpack_flip_y:
            rgba = rgba[::-1]
        if kind == "depth":
            self._error(E.INVALID_OPERATION, f"{fn}: depth textures take no image source")
            return None
        if ifmt in T2.UNSIZED:
            return np.ascontiguousarray(F.quantize_rgba(rgba, fmt, ty, truncate=True))
        channels = _SOURCE_CHANNELS[fmt]
        comp = rgba[..., channels]
        if kind in ("rgba8", "srgb8"):
            return T2._fill(comp.astype(np.uint8), fmt, 255)
        if kind in ("int", "uint"):
            return T2._fill(comp.astype(np.int32 if kind == "int" else np.uint32), fmt, 1)
        values = comp.astype(np.float32) / np.float32(255.0)
        return T2.round_float(T2._fill(values, fmt, 1.0), T2.SIZED[ifmt].rounding)

    # -- texImage2D / texSubImage2D / texStorage2D -------------------------------------
    def _check_types(self: Any, fn: str, ifmt: int, fmt: int, ty: int) -> bool:
        err = T2.format_type_error(ifmt, fmt, ty)
        if err:
            self._error(err, f"{fn}: internalformat/format/type")
            return False
        return True

    def texImage2D(self: Any, target: int, level: int, internalformat: int,
                   *args: Any) -> None:
        fn = "texImage2D"
        sizes, fmt, ty, data, source, src_offset = _image_args(fn, args, 3, "6, 9 or 10")
        w, h, border = (V.to_int(v) for v in sizes)
        ifmt, lvl, f, t_ = V.to_int(internalformat), V.to_int(level), V.to_int(fmt), V.to_int(ty)
        found = self._image_target(target, fn)
        if found is None:
            return
        t, tex = found
        if ifmt in COMPRESSED_FORMATS and self._extension_enabled(
            COMPRESSED_FORMATS[ifmt].extension
        ):
            self._error(E.INVALID_OPERATION, f"{fn}: a compressed internalformat")
            return
        if not self._check_types(fn, ifmt, f, t_):
            return
        if tex._immutable_levels:
            self._error(E.INVALID_OPERATION, f"{fn}: the texture is immutable (texStorage2D)")
            return
        if not self._check_level_size(t, lvl, w, h, fn):
            return
        if border != 0:
            self._error(E.INVALID_VALUE, f"{fn}: border must be 0")
            return
        if not self._level_fits(tex, t, lvl, w, h, fn, T2.texel_bytes(ifmt)):
            return
        got = self._level_data(fn, data, source, src_offset, w, h, f, t_, ifmt)
        if got is None:
            return
        level_data, stencil = got
        self._flush_renderer()  # deferred draws may sample or render into the old image
        tex._faces[tex._face_index(t)][lvl] = TextureLevel(w, h, ifmt, t_, level_data, stencil)

    def _level_data(self: Any, fn: str, data: Any, source: np.ndarray | None, src_offset: Any,
                    w: int, h: int, f: int, ty: int,
                    ifmt: int) -> tuple[np.ndarray, np.ndarray | None] | None:
        """Stored data of a w x h image from client data or a TexImageSource (its top-left
        w x h part), or None after an error."""
        if source is not None:
            if self._buffers2.pixel_unpack is not None:
                self._error(E.INVALID_OPERATION, f"{fn}: a PIXEL_UNPACK_BUFFER is bound")
                return None
            img = source[:h, :w]
            if img.shape[:2] != (h, w):
                self._error(E.INVALID_VALUE, f"{fn}: the source is smaller than the image")
                return None
            out = self._source_data(fn, img, f, ty, ifmt)
            return None if out is None else (out, None)
        block = self._client_block(fn, data, src_offset, w, h, 1, f, ty)
        if block is None:
            return None
        if block is False:
            return T2.empty(w, h, ifmt)
        return self._decode_block(block, w, h, f, ty, ifmt, self._pixel_store.unpack_flip_y)

    def texSubImage2D(self: Any, target: int, level: int, xoffset: int, yoffset: int,
                      *args: Any) -> None:
        fn = "texSubImage2D"
        sizes, fmt, ty, data, source, src_offset = _image_args(fn, args, 2, "7, 9 or 10")
        w, h = (V.to_int(v) for v in sizes)
        lvl, x, y = V.to_int(level), V.to_int(xoffset), V.to_int(yoffset)
        f, t_ = V.to_int(fmt), V.to_int(ty)
        found = self._image_target(target, fn)
        if found is None:
            return
        t, tex = found
        lv = tex._level(t, lvl)
        if lv is None:
            if f not in T2.FORMATS or t_ not in T2.TYPES:
                self._error(E.INVALID_ENUM, f"{fn}: format/type")
            else:
                self._error(E.INVALID_OPERATION, f"{fn}: level not defined")
            return
        if not self._check_types(fn, lv.internal_format, f, t_):
            return
        if w < 0 or h < 0 or x < 0 or y < 0 or x + w > lv.width or y + h > lv.height:
            self._error(E.INVALID_VALUE, f"{fn}: rectangle outside the level")
            return
        if source is None and data is None:
            self._error(E.INVALID_VALUE, f"{fn}: no pixels")
            return
        got = self._level_data(fn, data, source, src_offset, w, h, f, t_, lv.internal_format)
        if got is None:
            return
        self._flush_renderer()
        lv.data[y:y + h, x:x + w] = got[0]
        if lv.stencil is not None and got[1] is not None:
            lv.stencil[y:y + h, x:x + w] = got[1]

    def texStorage2D(self: Any, target: int, levels: int, internalformat: int, width: int,
                     height: int) -> None:
        """ES 3.0.6 section 3.8.4: every level allocated at once, then immutable."""
        fn = "texStorage2D"
        t, n, ifmt = V.to_int(target), V.to_int(levels), V.to_int(internalformat)
        w, h = V.to_int(width), V.to_int(height)
        if t not in (E.TEXTURE_2D, E.TEXTURE_CUBE_MAP):
            self._error(E.INVALID_ENUM, f"{fn}: target")
            return
        tex = self._bound_texture(t)
        if tex is None:
            self._error(E.INVALID_OPERATION, f"{fn}: no texture bound")
            return
        if T2.lookup(ifmt) is None:
            self._error(E.INVALID_ENUM, f"{fn}: internalformat is not a sized format")
            return
        if n < 1 or w < 1 or h < 1:
            self._error(E.INVALID_VALUE, f"{fn}: levels/width/height below 1")
            return
        max_size = limits.MAX_TEXTURE_SIZE if t == E.TEXTURE_2D else (
            limits.MAX_CUBE_MAP_TEXTURE_SIZE)
        if max(w, h) > max_size or (t == E.TEXTURE_CUBE_MAP and w != h):
            self._error(E.INVALID_VALUE, f"{fn}: width/height")
            return
        if tex._immutable_levels:
            self._error(E.INVALID_OPERATION, f"{fn}: the texture is immutable already")
            return
        if n > max(w, h).bit_length():
            self._error(E.INVALID_OPERATION, f"{fn}: more levels than the size has")
            return
        faces = 6 if t == E.TEXTURE_CUBE_MAP else 1
        total = sum(max(w >> k, 1) * max(h >> k, 1) for k in range(n)) * faces
        if not self._storage.allows(total * T2.texel_bytes(ifmt), 0):
            self._error(E.OUT_OF_MEMORY, f"{fn}: out of texture memory")
            return
        self._flush_renderer()
        ty = T2.SIZED[ifmt].types[0]
        for face in tex._faces:
            face.clear()
            for k in range(n):
                lw, lh = max(w >> k, 1), max(h >> k, 1)
                data, stencil = T2.empty(lw, lh, ifmt)
                face[k] = TextureLevel(lw, lh, ifmt, ty, data, stencil)
        tex._immutable_levels = n
        tex._max_level = max(tex._max_level, 0)

    def generateMipmap(self: Any, target: int) -> None:
        """ES 3.0.6 section 3.8.10: levels base+1.. from the base level, for an unsized
        format or a sized one that is colour-renderable and filterable; NPOT sizes halve to
        their floor.  3D / 2D-array textures: not implemented yet (INVALID_OPERATION)."""
        fn = "generateMipmap"
        tex = self._texture_for_target(target, fn)
        if tex is None:
            return
        if tex._target in LAYERED:
            self._error(E.INVALID_OPERATION, f"{fn}: 3D and 2D-array mipmaps are not "
                        "implemented yet")
            return
        base = tex._faces[0].get(0)
        sized = None if base is None else T2.lookup(base.internal_format)
        if sized is None:
            super().generateMipmap(target)  # type: ignore[misc]
            return
        float_ok = sized.kind == "float" and "EXT_color_buffer_float" in self._enabled_extensions
        if base.internal_format not in T2.MIPMAPPABLE and not (float_ok and sized.filter == "yes"):
            self._error(E.INVALID_OPERATION, f"{fn}: the format is not colour-renderable and "
                        "filterable")
            return
        if any(face.get(0) is None for face in tex._faces):
            self._error(E.INVALID_OPERATION, f"{fn}: level 0 not defined")
            return
        from pywebgl.webgl.api_textures import _box_halve
        from pywebgl.webgl.texel_formats import halve_float_level

        self._flush_renderer()
        last = tex._immutable_levels or max(base.width, base.height).bit_length()
        for face in tex._faces:
            img = face[0].data
            for k in range(1, last):
                if sized.kind == "float":
                    img = T2.round_float(halve_float_level(img, E.FLOAT), sized.rounding)
                else:
                    img = _box_halve(img)
                face[k] = TextureLevel(img.shape[1], img.shape[0], base.internal_format,
                                       base.type, img)

    def copyTexImage2D(self: Any, target: int, level: int, internalformat: int, *args: Any
                       ) -> None:
        tex = None
        t = V.to_int(target)
        if t in V.TEXTURE_IMAGE_TARGETS:
            tex = self._bound_texture(E.TEXTURE_2D if t == E.TEXTURE_2D else E.TEXTURE_CUBE_MAP)
        if tex is not None and tex._immutable_levels:
            self._error(E.INVALID_OPERATION, "copyTexImage2D: the texture is immutable")
            return
        sized = T2.lookup(V.to_int(internalformat))
        if sized is None or tex is None:
            super().copyTexImage2D(target, level, internalformat, *args)  # type: ignore[misc]
            return
        self._copy_sized(t, tex, V.to_int(level), V.to_int(internalformat), sized, *args)

    def _copy_sized(self: Any, t: int, tex: WebGLTexture, lvl: int, ifmt: int,
                    sized: T2.TextureFormat, x: Any, y: Any, width: Any, height: Any,
                    border: Any) -> None:
        """copyTexImage2D into a sized unorm format (ES 3.0.6 section 3.8.5, table 3.15):
        the read buffer's channels the format keeps, the others filled as table 3.11 says.
        Float, sRGB, integer and depth formats are INVALID_OPERATION from a fixed-point
        read buffer (and pywebgl does not copy into them from float buffers yet)."""
        fn = "copyTexImage2D"
        xi, yi, w, h, b = (V.to_int(v) for v in (x, y, width, height, border))
        if not self._check_level_size(t, lvl, w, h, fn):
            return
        if b != 0:
            self._error(E.INVALID_VALUE, f"{fn}: border must be 0")
            return
        if sized.kind == "float" and "EXT_color_buffer_float" not in self._enabled_extensions:
            self._error(E.INVALID_ENUM, f"{fn}: a float internalformat (as Chromium)")
            return
        read_format = self._read_format() or ("RGBA8" if self._attributes.alpha else "RGB8")
        bits = F.COLOR_FORMAT_BITS.get(read_format, (0, 0, 0, 0))
        want = F.COLOR_FORMAT_BITS.get(sized.renderable or "", None) or (
            (8,) * sized.channels)
        if sized.kind != "rgba8" or self._reads_float() or any(
            b != bits[i] for i, b in enumerate(want[:sized.channels]) if b
        ):  # ES 3.0.6 section 3.8.5: a sized format's component sizes must match the source
            self._error(E.INVALID_OPERATION, f"{fn}: the read buffer cannot be copied into "
                        "this internal format")
            return
        if self._feedback_texture(tex, t, lvl):  # WebGL 1.0 section 6.27
            self._error(E.INVALID_OPERATION, f"{fn}: the level is the read buffer")
            return
        if not self._level_fits(tex, t, lvl, w, h, fn, T2.texel_bytes(ifmt)):
            return
        got = self._read_framebuffer_rect(xi, yi, w, h, fn)
        if got is None:
            return
        rgba = got[0]
        data = T2._fill(np.ascontiguousarray(rgba[..., :sized.channels]), E.RGBA if
                        sized.channels == 4 else {1: E2.RED, 2: E2.RG, 3: E.RGB}[sized.channels],
                        255)
        self._flush_renderer()
        tex._faces[tex._face_index(t)][lvl] = TextureLevel(w, h, ifmt, sized.types[0], data)
