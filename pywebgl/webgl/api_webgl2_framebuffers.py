"""Framebuffers on a WebGL 2 context (ES 3.0.6 sections 4.3.1, 4.4; WebGL 2.0 sections 3.7.4,
5.x): the DRAW_FRAMEBUFFER / READ_FRAMEBUFFER bindings, readBuffer, DEPTH_STENCIL_ATTACHMENT
as the depth and the stencil point at once, the ES 3.0 renderbuffer formats and
renderbufferStorageMultisample, getInternalformatParameter, invalidate(Sub)Framebuffer and
framebufferTextureLayer.

``FramebufferBindings.framebuffer`` (WebGL 1's one binding) is the draw framebuffer; the read
framebuffer is ``_misc2.read_framebuffer``.  The WebGL 1 code that reads pixels (readPixels,
copyTex[Sub]Image2D) runs inside ``_reading()``, which makes the read framebuffer the bound
one and gives ``_framebuffer_target`` the read buffer as its colour.

Multisampled renderbuffers keep one sample per pixel (RENDERBUFFER_SAMPLES reports the count
asked for, rounded up to 4, the one count getInternalformatParameter offers): a draw into one
is the single-sample draw, and a resolve with blitFramebuffer is a copy.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.renderer import ColorAttachment, RenderTarget
from pywebgl.webgl import draw_buffers as DB
from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import formats_webgl2 as F2
from pywebgl.webgl import validate as V
from pywebgl.webgl.memory import storage_bytes
from pywebgl.webgl.objects import Attachment, TextureLevel, WebGLFramebuffer, WebGLTexture

FRAMEBUFFER_TARGETS = (E.FRAMEBUFFER, E2.DRAW_FRAMEBUFFER, E2.READ_FRAMEBUFFER)
_DEPTH_POINTS = (E.DEPTH_ATTACHMENT, E.STENCIL_ATTACHMENT, E.DEPTH_STENCIL_ATTACHMENT)


def _color_point(a: int) -> int | None:
    i = DB.color_point_index(a)
    return i if i is not None and i < limits.MAX_COLOR_ATTACHMENTS else None


class Webgl2FramebufferAPI:
    # -- bindings -------------------------------------------------------------------------
    def _bound_framebuffer(self: Any, target: Any, fn: str) -> tuple[bool, Any]:
        t = V.to_int(target, "target")
        if t not in FRAMEBUFFER_TARGETS:
            self._error(E.INVALID_ENUM, f"{fn}: target")
            return False, None
        if t == E2.READ_FRAMEBUFFER:
            return True, self._misc2.read_framebuffer
        return True, self._framebuffers.framebuffer

    def bindFramebuffer(self: Any, target: int, framebuffer: WebGLFramebuffer | None) -> None:
        t = V.to_int(target, "target")
        if t not in FRAMEBUFFER_TARGETS:
            self._error(E.INVALID_ENUM, "bindFramebuffer: target")
            return
        if framebuffer is not None:
            if not self._check_object(framebuffer, WebGLFramebuffer, "framebuffer", bind=True):
                return
            framebuffer._ever_bound = True
        if t != E2.READ_FRAMEBUFFER:
            self._framebuffers.framebuffer = framebuffer
        if t != E2.DRAW_FRAMEBUFFER:
            self._misc2.read_framebuffer = framebuffer

    def deleteFramebuffer(self: Any, framebuffer: WebGLFramebuffer | None) -> None:
        super().deleteFramebuffer(framebuffer)  # type: ignore[misc]
        if framebuffer is not None and framebuffer._deleted and (
            self._misc2.read_framebuffer is framebuffer
        ):
            self._misc2.read_framebuffer = None

    def _detach_from_bound_framebuffer(self: Any, obj: Any) -> None:
        super()._detach_from_bound_framebuffer(obj)  # type: ignore[misc]
        fb = self._misc2.read_framebuffer
        if fb is not None and fb is not self._framebuffers.framebuffer:
            for point in [p for p, att in fb._attachments.items() if att.obj is obj]:
                del fb._attachments[point]

    # -- attachments -------------------------------------------------------------------------
    def _attach_target(self: Any, target: Any, attachment: Any, fn: str) -> tuple | None:
        ok, fb = self._bound_framebuffer(target, fn)
        if not ok:
            return None
        a = V.to_int(attachment)
        if a not in _DEPTH_POINTS and _color_point(a) is None:  # past MAX_COLOR_ATTACHMENTS
            self._error(E.INVALID_ENUM, f"{fn}: attachment")  # too, as Chromium
            return None
        if fb is None:
            self._error(E.INVALID_OPERATION, f"{fn}: default framebuffer bound")
            return None
        return fb, a

    def _attach_both(self: Any, fn: Any, target: Any, attachment: Any, *args: Any) -> None:
        """ES 3.0.6 section 4.4.2.4: DEPTH_STENCIL_ATTACHMENT attaches (or detaches) the
        image at the depth and at the stencil point."""
        self._call_failed = False
        fn(target, attachment, *args)
        if self._call_failed or V.to_int(attachment) != E.DEPTH_STENCIL_ATTACHMENT:
            return
        _, fb = self._bound_framebuffer(target, "")
        att = fb._attachments.pop(E.DEPTH_STENCIL_ATTACHMENT, None)
        for point in (E.DEPTH_ATTACHMENT, E.STENCIL_ATTACHMENT):
            if att is None:
                fb._attachments.pop(point, None)
            else:
                fb._attachments[point] = Attachment(att.obj, att.tex_target, att.level)

    def framebufferTexture2D(self: Any, target: int, attachment: int, textarget: int,
                             texture: WebGLTexture | None, level: int) -> None:
        base = super().framebufferTexture2D  # type: ignore[misc]
        self._attach_both(base, target, attachment, textarget, texture, level)

    def framebufferRenderbuffer(self: Any, target: int, attachment: int,
                                renderbuffertarget: int, renderbuffer: Any) -> None:
        base = super().framebufferRenderbuffer  # type: ignore[misc]
        self._attach_both(base, target, attachment, renderbuffertarget, renderbuffer)

    def framebufferTextureLayer(self: Any, target: int, attachment: int,
                                texture: WebGLTexture | None, level: int, layer: int) -> None:
        """ES 3.0.6 section 4.4.2.4: one layer of a 3D or 2D-array texture level."""
        fn = "framebufferTextureLayer"
        if texture is not None and not isinstance(texture, WebGLTexture):
            raise TypeError(f"{fn}: texture must be a WebGLTexture or None")
        found = self._attach_target(target, attachment, fn)
        if found is None:
            return
        fb, a = found
        points = (E.DEPTH_ATTACHMENT, E.STENCIL_ATTACHMENT) if (
            a == E.DEPTH_STENCIL_ATTACHMENT) else (a,)
        if texture is None:
            for point in points:
                fb._attachments.pop(point, None)
            return
        if not self._check_object(texture, WebGLTexture, "texture", bind=True):
            return
        lvl, lay = V.to_int(level), V.to_int(layer)
        if texture._target not in (E2.TEXTURE_3D, E2.TEXTURE_2D_ARRAY):
            self._error(E.INVALID_OPERATION, f"{fn}: texture is not a 3D or 2D array texture")
            return
        three_d = texture._target == E2.TEXTURE_3D
        size = limits.MAX_3D_TEXTURE_SIZE if three_d else limits.MAX_TEXTURE_SIZE
        layers = limits.MAX_3D_TEXTURE_SIZE if three_d else limits.MAX_ARRAY_TEXTURE_LAYERS
        if lvl < 0 or lvl > V.max_level(size) or lay < 0 or lay >= layers:
            self._error(E.INVALID_VALUE, f"{fn}: level/layer out of range")
            return
        for point in points:
            fb._attachments[point] = Attachment(texture, texture._target, lvl, lay)

    def checkFramebufferStatus(self: Any, target: int) -> int:
        ok, fb = self._bound_framebuffer(target, "checkFramebufferStatus")
        if not ok:
            return 0
        if fb is None:
            return E.FRAMEBUFFER_COMPLETE
        return F2.framebuffer_status(fb, self._enabled_extensions)

    def getFramebufferAttachmentParameter(self: Any, target: int, attachment: int,
                                          pname: int) -> Any:
        fn = "getFramebufferAttachmentParameter"
        ok, fb = self._bound_framebuffer(target, fn)
        if not ok:
            return None
        a, p = V.to_int(attachment), V.to_int(pname)
        if fb is None:
            return self._default_attachment_parameter(a, p, fn)
        found = self._attach_target(target, attachment, fn)
        if found is None:
            return None
        if a == E.DEPTH_STENCIL_ATTACHMENT:
            d, s = fb._attachments.get(E.DEPTH_ATTACHMENT), fb._attachments.get(
                E.STENCIL_ATTACHMENT)
            if (d is None) != (s is None) or (d is not None and d.obj is not s.obj):
                self._error(E.INVALID_OPERATION, f"{fn}: depth and stencil attachments differ")
                return None
            att = d
        else:
            att = fb._attachments.get(a)
        if att is None:  # ES 3.0.6 section 6.1.13: OBJECT_NAME is null, the rest an error
            if p == E.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE:
                return E.NONE
            if p != E.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME:
                self._error(E.INVALID_OPERATION, f"{fn}: pname of an empty attachment")
            return None
        if p == E.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE:
            return E.TEXTURE if isinstance(att.obj, WebGLTexture) else E.RENDERBUFFER
        if p == E.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME:
            return att.obj
        sizes = self._attachment_sizes(a, att)
        if p in sizes:
            return sizes[p]
        if p == E2.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
            if a == E.DEPTH_STENCIL_ATTACHMENT:
                self._error(E.INVALID_OPERATION, f"{fn}: a depth-stencil attachment has two "
                            "component types")
                return None
            fmt = F2.color_format_of(att, self._enabled_extensions)
            float_like = fmt in V.FLOAT_COLOR_FORMATS or fmt is None and a == E.DEPTH_ATTACHMENT
            return E.FLOAT if float_like else E2.UNSIGNED_NORMALIZED
        if p == E2.FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING:
            srgb = F2.color_format_of(att, self._enabled_extensions) == "SRGB8_ALPHA8"
            return E2.SRGB if srgb else E.LINEAR
        if isinstance(att.obj, WebGLTexture):
            if p == E.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL:
                return att.level
            if p == E.FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE:
                return 0 if att.tex_target == E.TEXTURE_2D else att.tex_target
            if p == E2.FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER:
                return att.layer or 0
        self._error(E.INVALID_ENUM, f"{fn}: pname")
        return None

    def _attachment_sizes(self: Any, point: int, att: Attachment) -> dict[int, int]:
        """FRAMEBUFFER_ATTACHMENT_{RED..STENCIL}_SIZE of an attached image."""
        obj = att.obj
        if isinstance(obj, WebGLTexture):
            fmt = F2.color_format_of(att, self._enabled_extensions)
            from pywebgl.webgl.formats import COLOR_FORMAT_BITS

            rgba = COLOR_FORMAT_BITS.get(fmt, (0, 0, 0, 0)) if fmt else (0, 0, 0, 0)
            depth, stencil = F2.depth_stencil_of(att, self._enabled_extensions)
            lv = obj._level(att.tex_target, att.level)
            dbits = 16 if lv is not None and lv.type == E.UNSIGNED_SHORT else 24
            bits = (*rgba, dbits if depth else 0, 8 if stencil else 0)
        else:
            rb_fmt = F2.RENDERBUFFER_FORMATS.get(obj._internal_format)
            bits = rb_fmt.bits if rb_fmt is not None else (0,) * 6
        if point == E.DEPTH_ATTACHMENT:
            bits = (0, 0, 0, 0, bits[4], 0)
        elif point == E.STENCIL_ATTACHMENT:
            bits = (0, 0, 0, 0, 0, bits[5])
        names = (E2.FRAMEBUFFER_ATTACHMENT_RED_SIZE, E2.FRAMEBUFFER_ATTACHMENT_GREEN_SIZE,
                 E2.FRAMEBUFFER_ATTACHMENT_BLUE_SIZE, E2.FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE,
                 E2.FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, E2.FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE)
        return dict(zip(names, bits, strict=True))

    def _default_attachment_parameter(self: Any, a: int, p: int, fn: str) -> Any:
        """The drawing buffer's attachments (WebGL 2.0 section 5.x: BACK, DEPTH, STENCIL)."""
        attrs = self._attributes
        present = {E.BACK: True, E2.DEPTH: attrs.depth, E2.STENCIL: attrs.stencil}
        if a not in present:
            self._error(E.INVALID_ENUM, f"{fn}: attachment of the default framebuffer")
            return None
        if p == E.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE:
            return E2.FRAMEBUFFER_DEFAULT if present[a] else E.NONE
        if not present[a]:
            self._error(E.INVALID_ENUM, f"{fn}: pname of an absent attachment")
            return None
        color = (8, 8, 8, 8 if attrs.alpha else 0) if a == E.BACK else (0, 0, 0, 0)
        bits = (*color, 24 if a == E2.DEPTH else 0, 8 if a == E2.STENCIL else 0)
        names = (E2.FRAMEBUFFER_ATTACHMENT_RED_SIZE, E2.FRAMEBUFFER_ATTACHMENT_GREEN_SIZE,
                 E2.FRAMEBUFFER_ATTACHMENT_BLUE_SIZE, E2.FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE,
                 E2.FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, E2.FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE)
        table = dict(zip(names, bits, strict=True))
        table[E2.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE] = (
            E2.UNSIGNED_NORMALIZED if a == E.BACK else E.FLOAT if a == E2.DEPTH else E.INT)
        table[E2.FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING] = E.LINEAR
        if p not in table:
            self._error(E.INVALID_ENUM, f"{fn}: pname")
            return None
        return table[p]

    # -- render targets ------------------------------------------------------------------------
    def _framebuffer_target(self: Any, fn: str) -> RenderTarget | None:
        fb = self._framebuffers.framebuffer
        if fb is None:
            target = self._default_target()
            if getattr(self, "_reading_now", False) and self._misc2.default_read_buffer == E.NONE:
                target.color = None
            return target
        exts = self._enabled_extensions
        if F2.framebuffer_status(fb, exts) != E.FRAMEBUFFER_COMPLETE:
            self._error(E.INVALID_FRAMEBUFFER_OPERATION, f"{fn}: framebuffer incomplete")
            return None
        return fbo_target(fb, exts, reading=getattr(self, "_reading_now", False))

    @contextmanager
    def _reading(self: Any) -> Iterator[None]:
        """Run WebGL 1 pixel-reading code against the read framebuffer and read buffer."""
        bindings = self._framebuffers
        draw = bindings.framebuffer
        bindings.framebuffer = self._misc2.read_framebuffer
        self._reading_now = True
        try:
            yield
        finally:
            bindings.framebuffer = draw
            self._reading_now = False

    def copyTexImage2D(self: Any, *args: Any) -> None:
        with self._reading():
            super().copyTexImage2D(*args)  # type: ignore[misc]

    def copyTexSubImage2D(self: Any, *args: Any) -> None:
        with self._reading():
            super().copyTexSubImage2D(*args)  # type: ignore[misc]

    def readBuffer(self: Any, src: int) -> None:
        s = V.to_int(src)
        fb = self._misc2.read_framebuffer
        if s != E.BACK and s != E.NONE and DB.color_point_index(s) is None:
            self._error(E.INVALID_ENUM, "readBuffer: src")
            return
        if fb is None:
            if s not in (E.BACK, E.NONE):
                self._error(E.INVALID_OPERATION, "readBuffer: the default framebuffer reads "
                            "BACK or NONE")
                return
            self._misc2.default_read_buffer = s
            return
        if s == E.BACK or (s != E.NONE and _color_point(s) is None):
            self._error(E.INVALID_OPERATION, "readBuffer: a framebuffer object reads NONE or "
                        "COLOR_ATTACHMENTi (i < MAX_COLOR_ATTACHMENTS)")
            return
        fb._read_buffer = s

    # -- renderbuffers ------------------------------------------------------------------------
    def renderbufferStorage(self: Any, target: int, internalformat: int, width: int,
                            height: int) -> None:
        self._renderbuffer_storage("renderbufferStorage", target, 0, internalformat, width,
                                   height)

    def renderbufferStorageMultisample(self: Any, target: int, samples: int,
                                       internalformat: int, width: int, height: int) -> None:
        self._renderbuffer_storage("renderbufferStorageMultisample", target, samples,
                                   internalformat, width, height)

    def _renderbuffer_storage(self: Any, fn: str, target: Any, samples: Any, internalformat: Any,
                              width: Any, height: Any) -> None:
        t, n, f = V.to_int(target), V.to_int(samples), V.to_int(internalformat)
        w, h = V.to_int(width), V.to_int(height)
        if t != E.RENDERBUFFER:
            self._error(E.INVALID_ENUM, f"{fn}: target")
            return
        fmt = F2.renderbuffer_format(f, self._enabled_extensions)
        if fmt is None:
            self._error(E.INVALID_ENUM, f"{fn}: internalformat")
            return
        if n < 0 or w < 0 or h < 0 or max(w, h) > limits.MAX_RENDERBUFFER_SIZE:
            self._error(E.INVALID_VALUE, f"{fn}: samples/width/height")
            return
        if n > limits.MAX_SAMPLES:  # ES 3.0.6 section 4.4.2.1
            self._error(E.INVALID_OPERATION, f"{fn}: samples above the format's maximum")
            return
        rb = self._framebuffers.renderbuffer
        if rb is None:
            self._error(E.INVALID_OPERATION, f"{fn}: no renderbuffer bound")
            return
        per_pixel = (16 if fmt.float_color else 4 if fmt.color else 0) + (
            4 if fmt.bits[4] else 0) + (1 if fmt.bits[5] else 0)
        if not self._storage.allows(w * h * per_pixel, storage_bytes(rb)):  # memory.py
            self._error(E.OUT_OF_MEMORY, f"{fn}: out of memory")
            return
        self._flush_renderer()  # deferred draws may target the old storage
        rb._internal_format, rb._width, rb._height = f, w, h
        rb._samples = 0 if n == 0 else limits.MAX_SAMPLES
        rb._color = rb._depth = rb._stencil = None
        # WebGL 1.0 section 4.1: new storage reads as the attachments' clear defaults:
        # colour 0 (alpha-less formats alpha 1), depth 1.0, stencil 0
        if fmt.color is not None:
            rb._color = np.zeros((h, w, 4), dtype=np.float32 if fmt.float_color else np.uint8)
            if fmt.bits[3] == 0:
                rb._color[..., 3] = 255
        if fmt.bits[4]:
            rb._depth = np.ones((h, w), dtype=np.float32)
        if fmt.bits[5]:
            rb._stencil = np.zeros((h, w), dtype=np.uint8)

    def getRenderbufferParameter(self: Any, target: int, pname: int) -> Any:
        p = V.to_int(pname)
        rb = self._framebuffers.renderbuffer
        if V.to_int(target) == E.RENDERBUFFER and rb is not None:
            fmt = F2.RENDERBUFFER_FORMATS.get(rb._internal_format)
            if p == E2.RENDERBUFFER_SAMPLES:
                return rb._samples
            sizes = (E.RENDERBUFFER_RED_SIZE, E.RENDERBUFFER_GREEN_SIZE,
                     E.RENDERBUFFER_BLUE_SIZE, E.RENDERBUFFER_ALPHA_SIZE,
                     E.RENDERBUFFER_DEPTH_SIZE, E.RENDERBUFFER_STENCIL_SIZE)
            if p in sizes and fmt is not None:
                return fmt.bits[sizes.index(p)] if rb._width and rb._height else 0
        return super().getRenderbufferParameter(target, pname)  # type: ignore[misc]

    def getInternalformatParameter(self: Any, target: int, internalformat: int,
                                   pname: int) -> Any:
        """ES 3.0.6 section 6.1.15: SAMPLES lists the sample counts renderbufferStorage-
        Multisample accepts for a renderable format, highest first (pywebgl: 4)."""
        fn = "getInternalformatParameter"
        t, f, p = V.to_int(target), V.to_int(internalformat), V.to_int(pname)
        if t != E.RENDERBUFFER:
            self._error(E.INVALID_ENUM, f"{fn}: target")
            return None
        if F2.renderbuffer_format(f, self._enabled_extensions) is None:
            self._error(E.INVALID_ENUM, f"{fn}: internalformat is not renderable")
            return None
        if p != E.SAMPLES:
            self._error(E.INVALID_ENUM, f"{fn}: pname")
            return None
        return np.array([limits.MAX_SAMPLES], dtype=np.int32)

    # -- invalidation (ES 3.0.6 section 4.5) ------------------------------------------------
    def _invalidate(self: Any, fn: str, target: Any, attachments: Any,
                    rect: tuple[int, int] | None) -> None:
        if isinstance(attachments, (str, bytes)) or not hasattr(attachments, "__len__"):
            raise TypeError(f"{fn}: attachments must be a sequence of GLenum")
        ok, fb = self._bound_framebuffer(target, fn)
        if not ok:
            return
        points = [V.to_int(a) for a in attachments]
        allowed = (E2.COLOR, E2.DEPTH, E2.STENCIL) if fb is None else _DEPTH_POINTS
        for a in points:
            if a in allowed or (fb is not None and _color_point(a) is not None):
                continue
            if fb is not None and DB.color_point_index(a) is not None:
                self._error(E.INVALID_OPERATION, f"{fn}: past MAX_COLOR_ATTACHMENTS")
            else:
                self._error(E.INVALID_ENUM, f"{fn}: attachment")
            return
        if rect is not None and (rect[0] < 0 or rect[1] < 0):
            self._error(E.INVALID_VALUE, f"{fn}: negative width/height")
            return
        # the contents become undefined; keeping them is one of the allowed results

    def invalidateFramebuffer(self: Any, target: int, attachments: Any) -> None:
        self._invalidate("invalidateFramebuffer", target, attachments, None)

    def invalidateSubFramebuffer(self: Any, target: int, attachments: Any, x: int, y: int,
                                 width: int, height: int) -> None:
        V.to_int(x), V.to_int(y)
        self._invalidate("invalidateSubFramebuffer", target, attachments,
                         (V.to_int(width), V.to_int(height)))


def fbo_target(fb: WebGLFramebuffer, exts: Any, *, reading: bool = False) -> RenderTarget:
    """A complete framebuffer object as a RenderTarget (WebGL 2): draw buffers from the
    framebuffer's list, depth from the depth point, stencil from the stencil point; with
    ``reading`` the colour is the read buffer's attachment (None for NONE)."""
    colors: dict[int, ColorAttachment] = {}
    depth = stencil = None
    depth_bits = stencil_bits = 0
    width = height = 0
    for point, att in fb._attachments.items():
        width, height = F2.attachment_size(att) or (0, 0)
        index = DB.color_point_index(point)
        if index is not None:
            colors[index] = _color_attachment(att, exts)
            continue
        obj = att.obj
        if isinstance(obj, WebGLTexture):
            lv = _layer_of(obj._level(att.tex_target, att.level), att.layer)
            if point == E.DEPTH_ATTACHMENT:
                bits16 = lv.internal_format == E.DEPTH_COMPONENT16 or lv.type == E.UNSIGNED_SHORT
                depth, depth_bits = lv.data, (16 if bits16 else 24)
            elif lv.stencil is not None:
                stencil, stencil_bits = lv.stencil, 8
        elif point == E.DEPTH_ATTACHMENT:
            depth = obj._depth
            depth_bits = F2.depth_bits_of(F2.RENDERBUFFER_FORMATS[obj._internal_format])
        else:
            stencil, stencil_bits = obj._stencil, 8
    if reading:
        i = DB.color_point_index(fb._read_buffer)
        read = colors.get(i) if i is not None else None
        draw_buffers: list[ColorAttachment | None] = []
    else:
        read = colors.get(0)
        draw_buffers = [colors.get(i) if b != E.NONE else None
                        for i, b in enumerate(fb._draw_buffers)]
        while draw_buffers and draw_buffers[-1] is None:
            draw_buffers.pop()
        if not draw_buffers:
            draw_buffers = [None]
        elif len(draw_buffers) == 1 and draw_buffers[0] is colors.get(0):
            draw_buffers = []  # just COLOR_ATTACHMENT0: the single-buffer path
    return RenderTarget(
        width=width, height=height, color=None if read is None else read.data,
        depth=depth, stencil=stencil, depth_bits=depth_bits, stencil_bits=stencil_bits,
        color_format="RGBA8" if read is None else read.format, is_default=False,
        draw_buffers=draw_buffers,
    )  # fmt: skip


def _color_attachment(att: Attachment, exts: Any) -> ColorAttachment:
    fmt = F2.color_format_of(att, exts)
    obj = att.obj
    if isinstance(obj, WebGLTexture):
        lv = _layer_of(obj._level(att.tex_target, att.level), att.layer)
        return ColorAttachment(lv.data, fmt)
    return ColorAttachment(obj._color, fmt)


def _layer_of(lv: Any, layer: int | None) -> Any:
    """A level, or one layer of a 3D / array level as a level of its own (views)."""
    if layer is None:
        return lv
    stencil = None if lv.stencil is None else lv.stencil[layer]
    return TextureLevel(lv.width, lv.height, lv.internal_format, lv.type, lv.data[layer],
                        stencil)
