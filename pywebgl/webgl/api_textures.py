"""Textures and pixel storage (ES 2.0.25 sections 3.6-3.8; WebGL 1.0 sections 5.14.8, 6.7-6.8,
6.14-6.19).  Every level is stored expanded to RGBA uint8 (``pywebgl.renderer``); the unpack
state (UNPACK_ALIGNMENT, UNPACK_FLIP_Y_WEBGL, UNPACK_PREMULTIPLY_ALPHA_WEBGL) is applied at
upload.  UNPACK_COLORSPACE_CONVERSION_WEBGL is stored and reported; pywebgl applies no colour
management, so both of its values upload the same pixels.  Compressed uploads:
api_compressed.py."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.webgl import enums as E
from pywebgl.webgl import formats as F
from pywebgl.webgl import texel_formats as TF
from pywebgl.webgl import validate as V
from pywebgl.webgl.compressed import FORMATS as COMPRESSED_FORMATS
from pywebgl.webgl.image_bitmap import bitmap_sources_as_given
from pywebgl.webgl.objects import TextureLevel, WebGLTexture

_PIXEL_STORE_BOOLS = {
    E.UNPACK_FLIP_Y_WEBGL: "unpack_flip_y",
    E.UNPACK_PREMULTIPLY_ALPHA_WEBGL: "unpack_premultiply_alpha",
}


def source_to_rgba(source: Any) -> np.ndarray:
    """A TexImageSource stand-in -> uint8 (h, w, 4) straight RGBA, row 0 = top of the image.

    Accepts a Pillow image, a NumPy (h, w) / (h, w, 1..4) array (uint8, or float in [0, 1]),
    a ``Canvas``, any object with ``to_array()`` returning such an array, or an ImageData-like
    object (``width``, ``height`` and ``data`` holding RGBA bytes, top row first)."""
    try:
        from PIL import Image
    except ImportError:  # pragma: no cover - Pillow is a core dependency
        Image = None  # type: ignore[assignment]
    if Image is not None and isinstance(source, Image.Image):
        return np.asarray(source.convert("RGBA"), dtype=np.uint8).copy()
    if not isinstance(source, np.ndarray) and hasattr(source, "to_array"):
        source = source.to_array()
    elif all(hasattr(source, k) for k in ("width", "height", "data")):  # ImageData-like
        w, h = int(source.width), int(source.height)
        flat = np.frombuffer(bytes(memoryview(source.data).cast("B")), dtype=np.uint8)
        if flat.size != w * h * 4:
            raise TypeError("ImageData-like source: data must hold width * height * 4 bytes")
        source = flat.reshape(h, w, 4)
    if isinstance(source, np.ndarray):
        arr = source
        if arr.ndim == 2:
            arr = arr[:, :, None]
        if arr.ndim != 3 or arr.shape[2] not in (1, 2, 3, 4):
            raise TypeError("image array must be (h, w) or (h, w, 1..4)")
        if arr.dtype.kind == "f":
            arr = np.clip(np.rint(np.nan_to_num(arr) * 255.0), 0, 255).astype(np.uint8)
        elif arr.dtype != np.uint8:
            arr = np.clip(arr, 0, 255).astype(np.uint8)
        fmt = {1: E.LUMINANCE, 2: E.LUMINANCE_ALPHA, 3: E.RGB, 4: E.RGBA}[arr.shape[2]]
        return F.components_to_rgba(arr, fmt)
    raise TypeError(
        f"texImage2D source must be an image, array or canvas, got {type(source).__name__}"
    )


class TextureAPI:
    # -- binding --------------------------------------------------------------------------
    def activeTexture(self: Any, texture: int) -> None:
        t = V.to_int(texture, "texture")
        unit = t - E.TEXTURE0
        if unit < 0 or unit >= limits.MAX_COMBINED_TEXTURE_IMAGE_UNITS:
            self._error(E.INVALID_ENUM, "activeTexture: texture unit out of range")
            return
        self._textures.active = unit

    def _bound_texture(self: Any, target: int) -> WebGLTexture | None:
        units = self._textures
        if target == E.TEXTURE_2D:
            return units.binding_2d[units.active]
        return units.binding_cube[units.active]

    def bindTexture(self: Any, target: int, texture: WebGLTexture | None) -> None:
        t = V.to_int(target, "target")
        if t not in (E.TEXTURE_2D, E.TEXTURE_CUBE_MAP):
            self._error(E.INVALID_ENUM, "bindTexture: target")
            return
        if not self._texture_bindable(texture, t):
            return
        units = self._textures
        if t == E.TEXTURE_2D:
            units.binding_2d[units.active] = texture
        else:
            units.binding_cube[units.active] = texture

    def _texture_bindable(self: Any, texture: WebGLTexture | None, t: int) -> bool:
        """bindTexture's object checks: a live texture of this context whose first binding
        fixes its target (ES 2.0.25 / 3.0.6 section 3.8.1); None always binds."""
        if texture is None:
            return True
        if not self._check_object(texture, WebGLTexture, "texture", bind=True):
            return False
        if texture._target is not None and texture._target != t:
            self._error(E.INVALID_OPERATION, "bindTexture: texture has another target")
            return False
        if texture._target is None:
            texture._set_target(t)
        return True

    # -- parameters ---------------------------------------------------------------------
    _TEXTURE_TARGETS: frozenset[int] = frozenset({E.TEXTURE_2D, E.TEXTURE_CUBE_MAP})

    def _texture_for_target(self: Any, target: Any, fn: str,
                            targets: frozenset[int] | None = None) -> WebGLTexture | None:
        """The texture bound to ``target`` (one of ``targets``, by default every target of
        the context), else None after INVALID_ENUM / INVALID_OPERATION."""
        t = V.to_int(target, "target")
        if t not in (self._TEXTURE_TARGETS if targets is None else targets):
            self._error(E.INVALID_ENUM, f"{fn}: target")
            return None
        tex = self._bound_texture(t)
        if tex is None:
            self._error(E.INVALID_OPERATION, f"{fn}: no texture bound")
            return None
        return tex

    def _tex_parameter(self: Any, target: Any, pname: Any, param: Any, fn: str) -> None:
        p = V.to_int(pname, "pname")
        if TF.tex_parameter_extension(self, target, p, param, fn):
            return
        if isinstance(param, (float, np.floating)) and (
            not math.isfinite(param) or float(param) != int(param)
        ):
            value = -1  # a non-integral float never names an enum
        else:
            value = V.to_int(param, "param")
        tex = self._texture_for_target(target, fn)
        if tex is None:
            return
        wraps = TF.wrap_modes(self)
        allowed = {
            E.TEXTURE_MIN_FILTER: V.MIN_FILTERS,
            E.TEXTURE_MAG_FILTER: V.MAG_FILTERS,
            E.TEXTURE_WRAP_S: wraps,
            E.TEXTURE_WRAP_T: wraps,
        }.get(p)
        if allowed is None:
            self._error(E.INVALID_ENUM, f"{fn}: pname")
            return
        if value not in allowed:
            self._error(E.INVALID_ENUM, f"{fn}: param")
            return
        attr = {
            E.TEXTURE_MIN_FILTER: "_min_filter",
            E.TEXTURE_MAG_FILTER: "_mag_filter",
            E.TEXTURE_WRAP_S: "_wrap_s",
            E.TEXTURE_WRAP_T: "_wrap_t",
        }[p]
        setattr(tex, attr, value)

    def texParameteri(self: Any, target: int, pname: int, param: int) -> None:
        self._tex_parameter(target, pname, param, "texParameteri")

    def texParameterf(self: Any, target: int, pname: int, param: float) -> None:
        self._tex_parameter(target, pname, param, "texParameterf")

    def getTexParameter(self: Any, target: int, pname: int) -> Any:
        p = V.to_int(pname, "pname")
        tex = self._texture_for_target(target, "getTexParameter")
        if tex is None:
            return None
        if p == TF.TEXTURE_MAX_ANISOTROPY_EXT and self._extension_enabled(TF.ANISOTROPIC):
            return float(tex._max_anisotropy)
        attr = {
            E.TEXTURE_MIN_FILTER: "_min_filter",
            E.TEXTURE_MAG_FILTER: "_mag_filter",
            E.TEXTURE_WRAP_S: "_wrap_s",
            E.TEXTURE_WRAP_T: "_wrap_t",
        }.get(p)
        if attr is None:
            self._error(E.INVALID_ENUM, "getTexParameter: pname")
            return None
        return getattr(tex, attr)

    # -- pixel storage -------------------------------------------------------------------
    def pixelStorei(self: Any, pname: int, param: Any) -> None:
        p = V.to_int(pname, "pname")
        ps = self._pixel_store
        if p in (E.PACK_ALIGNMENT, E.UNPACK_ALIGNMENT):
            v = V.to_int(param, "param")
            if v not in (1, 2, 4, 8):
                self._error(E.INVALID_VALUE, "pixelStorei: alignment must be 1, 2, 4 or 8")
                return
            if p == E.PACK_ALIGNMENT:
                ps.pack_alignment = v
            else:
                ps.unpack_alignment = v
        elif p in _PIXEL_STORE_BOOLS:
            setattr(ps, _PIXEL_STORE_BOOLS[p], V.to_bool(param))
        elif p == E.UNPACK_COLORSPACE_CONVERSION_WEBGL:
            v = V.to_int(param, "param")
            if v not in (E.NONE, E.BROWSER_DEFAULT_WEBGL):
                self._error(E.INVALID_VALUE, "pixelStorei: colorspace conversion")
                return
            ps.unpack_colorspace_conversion = v
        else:
            self._error(E.INVALID_ENUM, "pixelStorei: pname")

    # -- image specification helpers ------------------------------------------------------
    def _image_target(self: Any, target: Any, fn: str) -> tuple[int, WebGLTexture] | None:
        """Validate an image target (TEXTURE_2D or a cube face) and find its texture."""
        t = V.to_int(target, "target")
        if t not in V.TEXTURE_IMAGE_TARGETS:
            self._error(E.INVALID_ENUM, f"{fn}: target")
            return None
        tex = self._bound_texture(E.TEXTURE_2D if t == E.TEXTURE_2D else E.TEXTURE_CUBE_MAP)
        if tex is None:
            self._error(E.INVALID_OPERATION, f"{fn}: no texture bound")
            return None
        return t, tex

    def _check_level_size(
        self: Any, t: int, level: int, width: int, height: int, fn: str
    ) -> bool:
        max_size = limits.MAX_TEXTURE_SIZE if t == E.TEXTURE_2D else (
            limits.MAX_CUBE_MAP_TEXTURE_SIZE
        )
        if level < 0 or level > V.max_level(max_size):
            self._error(E.INVALID_VALUE, f"{fn}: level")
            return False
        if width < 0 or height < 0 or width > max_size >> level or height > max_size >> level:
            self._error(E.INVALID_VALUE, f"{fn}: width/height")
            return False
        if t != E.TEXTURE_2D and width != height:
            self._error(E.INVALID_VALUE, f"{fn}: cube map faces must be square")
            return False
        if level > 0 and self._context_kind == "webgl" and not (
            V.is_pot(width) and V.is_pot(height)
        ):
            self._error(E.INVALID_VALUE, f"{fn}: NPOT size at level > 0")  # WebGL 1.0 5.14.8
            return False
        return True

    def _level_fits(self: Any, tex: WebGLTexture, target: int, level: int, w: int, h: int,
                    fn: str, texel_bytes: int = 4) -> bool:
        """Whether a w x h level (``texel_bytes`` per texel as stored) fits the context's
        storage budget (memory.py), the level it replaces given back; else OUT_OF_MEMORY."""
        old = tex._level(target, level)
        if self._storage.allows(w * h * texel_bytes,
                                int(old.data.nbytes) if old is not None else 0):
            return True
        self._error(E.OUT_OF_MEMORY, f"{fn}: out of texture memory")
        return False

    def _check_format_type(self: Any, fmt: int, gl_type: int, fn: str) -> bool:
        """ES 2.0.25 table 3.4, plus the pairs enabled extensions add (texel_formats.py)."""
        err = TF.format_type_error(self, fmt, gl_type)
        if err == E.INVALID_ENUM:
            self._error(E.INVALID_ENUM, f"{fn}: format/type")
            return False
        if err:
            self._error(E.INVALID_OPERATION, f"{fn}: format/type combination")
            return False
        return True

    def _unpack_view(
        self: Any, pixels: Any, width: int, height: int, fmt: int, gl_type: int, fn: str
    ) -> np.ndarray | None:
        """ArrayBufferView pixels -> RGBA levels data, or None after recording an error.

        WebGL 1.0 section 5.14.8: the view's type must match ``type`` (Uint8Array for
        UNSIGNED_BYTE, Uint16Array for the packed types) and hold enough bytes."""
        if isinstance(pixels, np.ndarray):
            want = np.uint8 if gl_type == E.UNSIGNED_BYTE else np.uint16
            if pixels.dtype != want:
                self._error(E.INVALID_OPERATION, f"{fn}: ArrayBufferView type mismatch")
                return None
            raw = np.frombuffer(np.ascontiguousarray(pixels).tobytes(), dtype=np.uint8)
        elif isinstance(pixels, (bytes, bytearray, memoryview)):
            if gl_type != E.UNSIGNED_BYTE:
                self._error(E.INVALID_OPERATION, f"{fn}: ArrayBufferView type mismatch")
                return None
            raw = np.frombuffer(bytes(pixels), dtype=np.uint8)
        else:
            raise TypeError(f"{fn}: pixels must be an ArrayBufferView (NumPy array) or None")
        bpp = F.bytes_per_pixel(fmt, gl_type)
        need = F.required_bytes(width, height, bpp, self._pixel_store.unpack_alignment)
        if raw.size < need:
            self._error(E.INVALID_OPERATION, f"{fn}: ArrayBufferView too small")
            return None
        rgba = F.unpack_client_pixels(
            raw, width, height, fmt, gl_type, self._pixel_store.unpack_alignment
        )
        return self._apply_unpack(rgba, fmt, gl_type)

    def _apply_unpack(self: Any, rgba: np.ndarray, fmt: int, gl_type: int) -> np.ndarray:
        ps = self._pixel_store
        if ps.unpack_premultiply_alpha and fmt in (E.RGBA, E.LUMINANCE_ALPHA):
            rgba = F.quantize_rgba(F.premultiply(rgba, truncate=True), fmt, gl_type)
        if ps.unpack_flip_y:
            rgba = rgba[::-1]
        return np.ascontiguousarray(rgba)

    def _source_pixels(self: Any, rgba: np.ndarray, fmt: int, gl_type: int) -> np.ndarray:
        """A DOM-like source's RGBA -> level data: top row first (WebGL 1.0 section 6.14)."""
        ps = self._pixel_store
        if ps.unpack_premultiply_alpha:
            rgba = F.premultiply(rgba)
        rgba = F.quantize_rgba(rgba, fmt, gl_type, truncate=True)
        if ps.unpack_flip_y:
            rgba = rgba[::-1]
        return np.ascontiguousarray(rgba)

    # -- texImage2D / texSubImage2D ---------------------------------------------------------
    @bitmap_sources_as_given
    def texImage2D(self: Any, target: int, level: int, internalformat: int, *args: Any) -> None:
        """``texImage2D(target, level, internalformat, width, height, border, format, type,
        pixels)`` or ``texImage2D(target, level, internalformat, format, type, source)``."""
        if len(args) == 6:
            width, height, border, fmt, gl_type, pixels = args
            w, h, b = V.to_int(width), V.to_int(height), V.to_int(border)
            source = None
        elif len(args) == 3:
            fmt, gl_type, source = args
            if source is None:
                raise TypeError("texImage2D: source must not be None")
            b = 0
            pixels = None
            source = source_to_rgba(source)
            h, w = source.shape[:2]
        else:
            raise TypeError("texImage2D takes 6 or 9 arguments")
        lvl, ifmt = V.to_int(level), V.to_int(internalformat)
        f, ty = V.to_int(fmt), V.to_int(gl_type)
        found = self._image_target(target, "texImage2D")
        if found is None:
            return
        t, tex = found
        if not self._check_format_type(f, ty, "texImage2D"):
            return
        known = COMPRESSED_FORMATS.get(ifmt)
        if ifmt not in TF.texture_formats(self) and not (
            known is not None and self._extension_enabled(known.extension)
        ):  # an enabled compressed format is a known enum: internalformat != format below
            self._error(E.INVALID_ENUM, "texImage2D: internalformat")
            return
        if not self._check_level_size(t, lvl, w, h, "texImage2D"):
            return
        if b != 0:
            self._error(E.INVALID_VALUE, "texImage2D: border must be 0")
            return
        if ifmt != f:
            self._error(E.INVALID_OPERATION, "texImage2D: internalformat != format")
            return
        if not TF.depth_image_allowed(self, t, lvl, f, pixels is None and source is None):
            return
        if not self._level_fits(tex, t, lvl, w, h, "texImage2D", TF.texel_bytes(f, ty)):
            return
        stencil = None
        if TF.is_extension_format(f, ty):
            got = TF.new_level(self, source, pixels, w, h, f, ty)
            if got is None:
                return
            data, stencil = got
        elif source is not None:
            data = self._source_pixels(source, f, ty)
        elif pixels is None:
            # WebGL: initialised to 0 (as this format stores 0); np.zeros leaves the pages
            # untouched until drawn into, so a big empty level costs no RAM yet
            data = np.zeros((h, w, 4), dtype=np.uint8)
            texel = F.quantize_rgba(np.zeros((1, 1, 4), dtype=np.uint8), f, ty)[0, 0]
            if texel.any():
                data[...] = texel
        else:
            data = self._unpack_view(pixels, w, h, f, ty, "texImage2D")
            if data is None:
                return
        self._flush_renderer()  # deferred draws may sample or render into the old image
        tex._faces[tex._face_index(t)][lvl] = TextureLevel(w, h, f, ty, data, stencil)

    @bitmap_sources_as_given
    def texSubImage2D(self: Any, target: int, level: int, xoffset: int, yoffset: int,
                      *args: Any) -> None:  # fmt: skip
        """``texSubImage2D(target, level, xoffset, yoffset, width, height, format, type,
        pixels)`` or ``texSubImage2D(target, level, xoffset, yoffset, format, type, source)``."""
        if len(args) == 5:
            width, height, fmt, gl_type, pixels = args
            w, h = V.to_int(width), V.to_int(height)
            source = None
        elif len(args) == 3:
            fmt, gl_type, source = args
            pixels = None
            if source is None:
                # conformance tex-sub-image-2d-bad-args: a null source is "no image data",
                # INVALID_VALUE after the other checks (like null pixels in the 9-arg form)
                w = h = 0
            else:
                source = source_to_rgba(source)
                h, w = source.shape[:2]
        else:
            raise TypeError("texSubImage2D takes 7 or 9 arguments")
        lvl, x, y = V.to_int(level), V.to_int(xoffset), V.to_int(yoffset)
        f, ty = V.to_int(fmt), V.to_int(gl_type)
        found = self._image_target(target, "texSubImage2D")
        if found is None:
            return
        t, tex = found
        if not self._check_format_type(f, ty, "texSubImage2D"):
            return
        if lvl < 0 or lvl > V.max_level(limits.MAX_TEXTURE_SIZE):
            self._error(E.INVALID_VALUE, "texSubImage2D: level")
            return
        lv = tex._level(t, lvl)
        if lv is None:
            self._error(E.INVALID_OPERATION, "texSubImage2D: level not defined")
            return
        if w < 0 or h < 0 or x < 0 or y < 0 or x + w > lv.width or y + h > lv.height:
            self._error(E.INVALID_VALUE, "texSubImage2D: rectangle outside the level")
            return
        if f != lv.internal_format or ty != lv.type:  # WebGL 1.0 section 5.14.8
            self._error(E.INVALID_OPERATION, "texSubImage2D: format/type differ from the level")
            return
        if TF.is_extension_format(f, ty):
            data = TF.sub_level_data(self, source, pixels, w, h, f, ty)
            if data is None:
                return
        elif source is not None:
            data = self._source_pixels(source, f, ty)
        elif pixels is None:
            self._error(E.INVALID_VALUE, "texSubImage2D: no pixels")
            return
        else:
            data = self._unpack_view(pixels, w, h, f, ty, "texSubImage2D")
            if data is None:
                return
        self._flush_renderer()  # written in place: deferred draws must see the old texels
        lv.data[y : y + h, x : x + w] = data

    # -- copies from the framebuffer -------------------------------------------------------
    def _read_framebuffer_rect(
        self: Any, x: int, y: int, w: int, h: int, fn: str
    ) -> tuple[np.ndarray, str, tuple[slice, slice]] | None:
        """The current framebuffer's pixels in (x, y, w, h), outside it 0 (WebGL 1.0 "Reading
        Pixels Outside the Framebuffer"), and the (rows, columns) of the block inside it."""
        target = self._framebuffer_target(fn)
        if target is None:
            return None
        if target.color is None:
            self._error(E.INVALID_OPERATION, f"{fn}: framebuffer has no colour attachment")
            return None
        out = np.zeros((h, w, 4), dtype=np.uint8)
        x0, y0 = max(x, 0), max(y, 0)
        x1, y1 = min(x + w, target.width), min(y + h, target.height)
        inside = (slice(y0 - y, max(y1 - y, y0 - y)), slice(x0 - x, max(x1 - x, x0 - x)))
        if x1 > x0 and y1 > y0:
            block = self.renderer.read_pixels(target, x0, y0, x1 - x0, y1 - y0)
            if block.dtype != np.uint8:  # a float attachment: to the 8-bit texture (clamped)
                block = np.rint(np.clip(np.nan_to_num(block), 0.0, 1.0) * 255.0)
            out[inside] = block
        return out, target.color_format, inside

    def _feedback_texture(self: Any, tex: WebGLTexture, face_target: int, level: int) -> bool:
        fb = self._framebuffers.framebuffer
        if fb is None:
            return False
        att = fb._attachments.get(E.COLOR_ATTACHMENT0)
        return (
            att is not None and att.obj is tex and att.tex_target == face_target
            and att.level == level
        )  # fmt: skip

    @staticmethod
    def _copy_format_ok(ifmt: int, color_format: str) -> bool:
        """ES 2.0.25 table 3.9: the destination may not have components the source lacks."""
        has_alpha = F.COLOR_FORMAT_BITS[color_format][3] > 0
        return has_alpha or ifmt not in (E.ALPHA, E.LUMINANCE_ALPHA, E.RGBA)

    def copyTexImage2D(self: Any, target: int, level: int, internalformat: int, x: int, y: int,
                       width: int, height: int, border: int) -> None:  # fmt: skip
        lvl, ifmt = V.to_int(level), V.to_int(internalformat)
        xi, yi, w, h, b = (V.to_int(v) for v in (x, y, width, height, border))
        found = self._image_target(target, "copyTexImage2D")
        if found is None:
            return
        t, tex = found
        if ifmt not in F.FORMAT_COMPONENTS:
            self._error(E.INVALID_ENUM, "copyTexImage2D: internalformat")
            return
        if not self._check_level_size(t, lvl, w, h, "copyTexImage2D"):
            return
        if b != 0:
            self._error(E.INVALID_VALUE, "copyTexImage2D: border must be 0")
            return
        if self._feedback_texture(tex, t, lvl):
            self._error(E.INVALID_OPERATION, "copyTexImage2D: feedback loop")
            return
        if not self._level_fits(tex, t, lvl, w, h, "copyTexImage2D"):
            return
        got = self._read_framebuffer_rect(xi, yi, w, h, "copyTexImage2D")
        if got is None:
            return
        rgba, color_format, _ = got
        if not self._copy_format_ok(ifmt, color_format):
            self._error(E.INVALID_OPERATION, "copyTexImage2D: framebuffer lacks alpha")
            return
        data = F.quantize_rgba(rgba, ifmt, E.UNSIGNED_BYTE)
        self._flush_renderer()
        tex._faces[tex._face_index(t)][lvl] = TextureLevel(w, h, ifmt, E.UNSIGNED_BYTE, data)

    def copyTexSubImage2D(self: Any, target: int, level: int, xoffset: int, yoffset: int,
                          x: int, y: int, width: int, height: int) -> None:  # fmt: skip
        lvl, xo, yo = V.to_int(level), V.to_int(xoffset), V.to_int(yoffset)
        xi, yi, w, h = (V.to_int(v) for v in (x, y, width, height))
        found = self._image_target(target, "copyTexSubImage2D")
        if found is None:
            return
        t, tex = found
        if lvl < 0 or lvl > V.max_level(limits.MAX_TEXTURE_SIZE):
            self._error(E.INVALID_VALUE, "copyTexSubImage2D: level")
            return
        lv = tex._level(t, lvl)
        if lv is None:
            self._error(E.INVALID_OPERATION, "copyTexSubImage2D: level not defined")
            return
        if self._refuse_compressed(lv, "copyTexSubImage2D"):
            return
        if lv.internal_format in TF.DEPTH_FORMATS:  # WEBGL_depth_texture
            self._error(E.INVALID_OPERATION, "copyTexSubImage2D: depth texture")
            return
        if w < 0 or h < 0 or xo < 0 or yo < 0 or xo + w > lv.width or yo + h > lv.height:
            self._error(E.INVALID_VALUE, "copyTexSubImage2D: rectangle outside the level")
            return
        if self._feedback_texture(tex, t, lvl):
            self._error(E.INVALID_OPERATION, "copyTexSubImage2D: feedback loop")
            return
        got = self._read_framebuffer_rect(xi, yi, w, h, "copyTexSubImage2D")
        if got is None:
            return
        rgba, color_format, (rows, cols) = got
        if not self._copy_format_ok(lv.internal_format, color_format):
            self._error(E.INVALID_OPERATION, "copyTexSubImage2D: framebuffer lacks alpha")
            return
        self._flush_renderer()
        # Texels whose source lies outside the framebuffer are left untouched (WebGL 1.0,
        # "Reading Pixels Outside the Framebuffer"); copyTexImage2D makes them 0.
        if TF.is_extension_format(lv.internal_format, lv.type):
            inside = TF.from_framebuffer(rgba[rows, cols], lv.internal_format, lv.type)
        else:
            inside = F.quantize_rgba(rgba[rows, cols], lv.internal_format, lv.type)
        dest = lv.data[yo : yo + h, xo : xo + w]
        dest[rows, cols] = inside

    # -- mipmaps ------------------------------------------------------------------------------
    def generateMipmap(self: Any, target: int) -> None:
        tex = self._texture_for_target(target, "generateMipmap")
        if tex is None:
            return
        base = tex._faces[0].get(0)
        if base is None or base.width == 0 or base.height == 0:
            self._error(E.INVALID_OPERATION, "generateMipmap: level 0 not defined")
            return
        if self._context_kind == "webgl" and not (V.is_pot(base.width) and V.is_pot(base.height)):
            self._error(E.INVALID_OPERATION, "generateMipmap: NPOT level 0")  # WebGL 5.14.8
            return
        if self._refuse_compressed(base, "generateMipmap"):
            return
        kind = TF.storage_kind(base.internal_format, base.type)
        if not TF.can_generate_mipmap(self, base.internal_format, base.type):
            self._error(E.INVALID_OPERATION, "generateMipmap: format cannot be mipmapped")
            return
        if tex._target == E.TEXTURE_CUBE_MAP:
            for face in tex._faces:  # ES 2.0.25 section 3.7.11: must be cube complete
                lv = face.get(0)
                if (
                    lv is None or (lv.width, lv.height) != (base.width, base.height)
                    or lv.internal_format != base.internal_format or lv.type != base.type
                    or lv.width != lv.height
                ):  # fmt: skip
                    self._error(E.INVALID_OPERATION, "generateMipmap: cube not complete")
                    return
        held = sum(lv.data.nbytes for face in tex._faces for k, lv in face.items() if k > 0)
        chain = sum(face[0].data.nbytes for face in tex._faces) // 3  # 1/4 + 1/16 + ... < 1/3
        if not self._storage.allows(chain, held):
            self._error(E.OUT_OF_MEMORY, "generateMipmap: out of texture memory")
            return
        self._flush_renderer()  # level 0 may hold deferred rendering
        for face in tex._faces:
            lv0 = face[0]
            for k in [k for k in face if k > 0]:
                del face[k]
            img = lv0.data
            level = 0
            while img.shape[0] > 1 or img.shape[1] > 1:
                level += 1
                if kind == "float":
                    data = TF.halve_float_level(img, lv0.type)
                else:
                    # Chromium rounds each 2x2 average half to even (scene generate_mipmap)
                    data = F.quantize_rgba(_box_halve(img), lv0.internal_format, lv0.type)
                face[level] = TextureLevel(
                    data.shape[1], data.shape[0], lv0.internal_format, lv0.type, data
                )
                img = data


def _box_halve(img: np.ndarray) -> np.ndarray:
    """Average 2x2 blocks of uint8 texels (a dimension already 1 stays 1), rounding half to
    even as Chromium does.  Integer sums, 256 output rows at a time, so the temporaries stay
    small even for an 8192x8192 level.  An odd dimension (NPOT, WebGL 2) halves to its floor
    (ES 3.0.6 section 3.8.10): the last row / column is left out of the boxes."""
    h, w = img.shape[:2]
    oh, ow = (h // 2 if h > 1 else 1), (w // 2 if w > 1 else 1)
    out = np.empty((oh, ow) + img.shape[2:], dtype=np.uint8)
    rows = 256
    for y in range(0, out.shape[0], rows):
        part = img[2 * y : 2 * min(y + rows, oh)] if h > 1 else img
        total = part.astype(np.uint16)
        div = 1
        if h > 1:
            total = total[0::2] + total[1::2]
            div *= 2
        if w > 1:
            total = total[:, 0 : 2 * ow : 2] + total[:, 1 : 2 * ow : 2]
            div *= 2
        q, r = np.divmod(total, np.uint16(div))
        half = div // 2
        q += (r > half) | ((r == half) & (q & 1).astype(bool))
        out[y : y + rows] = q
    return out
