"""Framebuffers and renderbuffers (ES 2.0.25 section 4.4; WebGL 1.0 sections 5.14.6-5.14.7,
6.6).  WebGL 1.0 has four separate attachment points: COLOR_ATTACHMENT0, DEPTH_ATTACHMENT,
STENCIL_ATTACHMENT and DEPTH_STENCIL_ATTACHMENT; completeness is computed in
``validate.framebuffer_status``."""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.renderer import ColorAttachment, RenderTarget
from pywebgl.webgl import draw_buffers as DB
from pywebgl.webgl import enums as E
from pywebgl.webgl import validate as V
from pywebgl.webgl.memory import storage_bytes
from pywebgl.webgl.objects import (
    Attachment,
    WebGLFramebuffer,
    WebGLRenderbuffer,
    WebGLTexture,
)

# renderbuffer format -> (r, g, b, a, depth, stencil) bits as reported
_RB_BITS = {
    E.RGBA4: (4, 4, 4, 4, 0, 0),
    E.RGB565: (5, 6, 5, 0, 0, 0),
    E.RGB5_A1: (5, 5, 5, 1, 0, 0),
    E.DEPTH_COMPONENT16: (0, 0, 0, 0, 16, 0),
    E.STENCIL_INDEX8: (0, 0, 0, 0, 0, 8),
    E.DEPTH_STENCIL: (0, 0, 0, 0, 24, 8),
    V.RGBA32F_EXT: (32, 32, 32, 32, 0, 0),  # WEBGL_color_buffer_float
    V.RGBA16F_EXT: (16, 16, 16, 16, 0, 0),  # EXT_color_buffer_half_float
    V.SRGB8_ALPHA8_EXT: (8, 8, 8, 8, 0, 0),  # EXT_sRGB
}


class FramebufferAPI:
    # -- binding --------------------------------------------------------------------------
    def bindFramebuffer(self: Any, target: int, framebuffer: WebGLFramebuffer | None) -> None:
        if V.to_int(target, "target") != E.FRAMEBUFFER:
            self._error(E.INVALID_ENUM, "bindFramebuffer: target")
            return
        if framebuffer is not None:
            if not self._check_object(framebuffer, WebGLFramebuffer, "framebuffer", bind=True):
                return
            framebuffer._ever_bound = True
        self._framebuffers.framebuffer = framebuffer

    def bindRenderbuffer(self: Any, target: int, renderbuffer: WebGLRenderbuffer | None) -> None:
        if V.to_int(target, "target") != E.RENDERBUFFER:
            self._error(E.INVALID_ENUM, "bindRenderbuffer: target")
            return
        if renderbuffer is not None:
            if not self._check_object(
                renderbuffer, WebGLRenderbuffer, "renderbuffer", bind=True
            ):
                return
            renderbuffer._ever_bound = True
        self._framebuffers.renderbuffer = renderbuffer

    # -- renderbuffer storage -------------------------------------------------------------
    def renderbufferStorage(
        self: Any, target: int, internalformat: int, width: int, height: int
    ) -> None:
        t, f = V.to_int(target), V.to_int(internalformat)
        w, h = V.to_int(width), V.to_int(height)
        if t != E.RENDERBUFFER:
            self._error(E.INVALID_ENUM, "renderbufferStorage: target")
            return
        ext_format = V.ext_format(V.EXT_COLOR_RB, f, self._enabled_extensions)
        if f not in V.RENDERBUFFER_FORMATS and ext_format is None:
            self._error(E.INVALID_ENUM, "renderbufferStorage: internalformat")
            return
        if w < 0 or h < 0 or w > limits.MAX_RENDERBUFFER_SIZE or h > limits.MAX_RENDERBUFFER_SIZE:
            self._error(E.INVALID_VALUE, "renderbufferStorage: width/height")
            return
        rb = self._framebuffers.renderbuffer
        if rb is None:
            self._error(E.INVALID_OPERATION, "renderbufferStorage: no renderbuffer bound")
            return
        float_rb = ext_format is not None and ext_format != "SRGB8_ALPHA8"
        per_pixel = ((4 if f in V.COLOR_RENDERABLE_RB or ext_format else 0)
                     + (12 if float_rb else 0)
                     + (4 if f in (E.DEPTH_COMPONENT16, E.DEPTH_STENCIL) else 0)
                     + (1 if f in (E.STENCIL_INDEX8, E.DEPTH_STENCIL) else 0))
        if not self._storage.allows(w * h * per_pixel, storage_bytes(rb)):  # memory.py
            self._error(E.OUT_OF_MEMORY, "renderbufferStorage: out of memory")
            return
        self._flush_renderer()  # deferred draws may target the old storage
        rb._internal_format, rb._width, rb._height = f, w, h
        rb._color = rb._depth = rb._stencil = None
        # WebGL 1.0 section 4.1: new storage reads as the attachments' clear defaults: colour
        # 0 (alpha-less formats read alpha 1), depth 1.0, stencil 0.
        if f in V.COLOR_RENDERABLE_RB or ext_format is not None:
            rb._color = np.zeros((h, w, 4), dtype=np.float32 if float_rb else np.uint8)
            if _RB_BITS[f][3] == 0:
                rb._color[..., 3] = 1.0 if float_rb else 255
        if f in (E.DEPTH_COMPONENT16, E.DEPTH_STENCIL):
            rb._depth = np.ones((h, w), dtype=np.float32)
        if f in (E.STENCIL_INDEX8, E.DEPTH_STENCIL):
            rb._stencil = np.zeros((h, w), dtype=np.uint8)

    def getRenderbufferParameter(self: Any, target: int, pname: int) -> Any:
        t, p = V.to_int(target), V.to_int(pname)
        if t != E.RENDERBUFFER:
            self._error(E.INVALID_ENUM, "getRenderbufferParameter: target")
            return None
        rb = self._framebuffers.renderbuffer
        if rb is None:
            self._error(E.INVALID_OPERATION, "getRenderbufferParameter: no renderbuffer bound")
            return None
        bits = _RB_BITS[rb._internal_format] if rb._width and rb._height else (0,) * 6
        table = {
            E.RENDERBUFFER_WIDTH: rb._width,
            E.RENDERBUFFER_HEIGHT: rb._height,
            E.RENDERBUFFER_INTERNAL_FORMAT: rb._internal_format,
            E.RENDERBUFFER_RED_SIZE: bits[0],
            E.RENDERBUFFER_GREEN_SIZE: bits[1],
            E.RENDERBUFFER_BLUE_SIZE: bits[2],
            E.RENDERBUFFER_ALPHA_SIZE: bits[3],
            E.RENDERBUFFER_DEPTH_SIZE: bits[4],
            E.RENDERBUFFER_STENCIL_SIZE: bits[5],
        }
        if p not in table:
            self._error(E.INVALID_ENUM, "getRenderbufferParameter: pname")
            return None
        return table[p]

    # -- attachments ------------------------------------------------------------------------
    def _attach_target(self: Any, target: Any, attachment: Any, fn: str) -> tuple | None:
        t, a = V.to_int(target), V.to_int(attachment)
        if t != E.FRAMEBUFFER:
            self._error(E.INVALID_ENUM, f"{fn}: target")
            return None
        if not DB.attachment_point_ok(self, a):
            self._error(E.INVALID_ENUM, f"{fn}: attachment")
            return None
        fb = self._framebuffers.framebuffer
        if fb is None:
            self._error(E.INVALID_OPERATION, f"{fn}: default framebuffer bound")
            return None
        return fb, a

    def framebufferTexture2D(
        self: Any, target: int, attachment: int, textarget: int, texture: WebGLTexture | None,
        level: int,
    ) -> None:  # fmt: skip
        tt, lvl = V.to_int(textarget), V.to_int(level)
        if texture is not None and not isinstance(texture, WebGLTexture):  # WebIDL first
            raise TypeError("framebufferTexture2D: texture must be a WebGLTexture or None")
        found = self._attach_target(target, attachment, "framebufferTexture2D")
        if found is None:
            return
        fb, a = found
        if texture is None:
            fb._attachments.pop(a, None)
            return
        if tt not in V.TEXTURE_IMAGE_TARGETS:
            self._error(E.INVALID_ENUM, "framebufferTexture2D: textarget")
            return
        if not self._check_object(texture, WebGLTexture, "texture", bind=True):
            return
        if lvl != 0 and not (  # ES 2.0.25 section 4.4.3; OES_fbo_render_mipmap: any level
            self._extension_enabled("OES_fbo_render_mipmap") and 0 <= lvl <= _max_level(tt)
        ):
            self._error(E.INVALID_VALUE, "framebufferTexture2D: level")
            return
        want = E.TEXTURE_2D if tt == E.TEXTURE_2D else E.TEXTURE_CUBE_MAP
        if texture._target != want:
            self._error(E.INVALID_OPERATION, "framebufferTexture2D: textarget/texture mismatch")
            return
        fb._attachments[a] = Attachment(texture, tt, lvl)

    def framebufferRenderbuffer(
        self: Any, target: int, attachment: int, renderbuffertarget: int,
        renderbuffer: WebGLRenderbuffer | None,
    ) -> None:  # fmt: skip
        if renderbuffer is not None and not isinstance(renderbuffer, WebGLRenderbuffer):
            raise TypeError("framebufferRenderbuffer: renderbuffer must be a WebGLRenderbuffer")
        found = self._attach_target(target, attachment, "framebufferRenderbuffer")
        if found is None:
            return
        fb, a = found
        if V.to_int(renderbuffertarget) != E.RENDERBUFFER:
            self._error(E.INVALID_ENUM, "framebufferRenderbuffer: renderbuffertarget")
            return
        if renderbuffer is None:
            fb._attachments.pop(a, None)
            return
        if not self._check_object(renderbuffer, WebGLRenderbuffer, "renderbuffer", bind=True):
            return
        if not renderbuffer._ever_bound:
            self._error(E.INVALID_OPERATION, "framebufferRenderbuffer: renderbuffer never bound")
            return
        fb._attachments[a] = Attachment(renderbuffer)

    def checkFramebufferStatus(self: Any, target: int) -> int:
        if V.to_int(target) != E.FRAMEBUFFER:
            self._error(E.INVALID_ENUM, "checkFramebufferStatus: target")
            return 0
        fb = self._framebuffers.framebuffer
        if fb is None:
            return E.FRAMEBUFFER_COMPLETE
        return V.framebuffer_status(fb, self._enabled_extensions)

    def getFramebufferAttachmentParameter(
        self: Any, target: int, attachment: int, pname: int
    ) -> Any:
        p = V.to_int(pname)
        found = self._attach_target(target, attachment, "getFramebufferAttachmentParameter")
        if found is None:
            return None
        fb, a = found
        att = fb._attachments.get(a)
        if p == E.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE:
            if att is None:
                return E.NONE
            return E.TEXTURE if isinstance(att.obj, WebGLTexture) else E.RENDERBUFFER
        if p == E.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME and att is not None:
            return att.obj
        if att is not None:
            found, value = self._attachment_format_query(a, att, p)
            if found:
                return value
        if att is not None and isinstance(att.obj, WebGLTexture):
            if p == E.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL:
                return att.level
            if p == E.FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE:
                return 0 if att.tex_target == E.TEXTURE_2D else att.tex_target
        # ES 2.0.25 section 6.1.3: with OBJECT_TYPE NONE every other pname (OBJECT_NAME
        # included, as conformance object-deletion-behaviour checks) is INVALID_ENUM.
        self._error(E.INVALID_ENUM, "getFramebufferAttachmentParameter: pname")
        return None

    def _attachment_format_query(self: Any, point: int, att: Attachment, p: int) -> tuple:
        """(True, value) for FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE_EXT (WEBGL_color_buffer_float,
        EXT_color_buffer_half_float) and FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING_EXT (EXT_sRGB)
        when their extension is enabled; the component type of a DEPTH_STENCIL_ATTACHMENT is
        INVALID_OPERATION (ES 3.0 section 6.1.13: it has two)."""
        exts = self._enabled_extensions
        if p == COMPONENT_TYPE and exts & {"WEBGL_color_buffer_float",
                                            "EXT_color_buffer_half_float"}:
            if point == E.DEPTH_STENCIL_ATTACHMENT:
                self._error(E.INVALID_OPERATION, "getFramebufferAttachmentParameter: the "
                            "component type of a depth-stencil attachment")
                return True, None
            fmt = V.color_format_of(att, exts) if DB.color_point_index(point) is not None else None
            return True, E.FLOAT if fmt in V.FLOAT_COLOR_FORMATS else UNSIGNED_NORMALIZED
        if p == COLOR_ENCODING and "EXT_sRGB" in exts:
            return True, SRGB_EXT if _is_srgb(att) else LINEAR
        return False, None

    # -- render targets -----------------------------------------------------------------------
    def _framebuffer_target(self: Any, fn: str) -> RenderTarget | None:
        """The current framebuffer as a RenderTarget; INVALID_FRAMEBUFFER_OPERATION if
        incomplete (ES 2.0.25 section 4.4.5)."""
        fb = self._framebuffers.framebuffer
        if fb is None:
            return self._default_target()
        exts = self._enabled_extensions
        if V.framebuffer_status(fb, exts) != E.FRAMEBUFFER_COMPLETE:
            self._error(E.INVALID_FRAMEBUFFER_OPERATION, f"{fn}: framebuffer incomplete")
            return None
        return _fbo_target(fb, exts)


COMPONENT_TYPE = 0x8211  # FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE_EXT
UNSIGNED_NORMALIZED = 0x8C17  # UNSIGNED_NORMALIZED_EXT
COLOR_ENCODING = 0x8210  # FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING_EXT
SRGB_EXT = 0x8C40
LINEAR = 0x2601


def _is_srgb(att: Attachment) -> bool:
    """Whether the attached image is sRGB-encoded (EXT_sRGB's COLOR_ENCODING)."""
    obj = att.obj
    if isinstance(obj, WebGLRenderbuffer):
        return obj._internal_format == V.SRGB8_ALPHA8_EXT
    lv = obj._level(att.tex_target, att.level)
    return lv is not None and lv.internal_format in (SRGB_EXT, V.SRGB_ALPHA_EXT)


def _max_level(tex_target: int) -> int:
    """The highest mip level of a texture image target (log2 of the maximum size)."""
    cube = tex_target != E.TEXTURE_2D
    size = limits.MAX_CUBE_MAP_TEXTURE_SIZE if cube else limits.MAX_TEXTURE_SIZE
    return size.bit_length() - 1


def _color_attachment(att: Attachment, exts: Any) -> ColorAttachment:
    obj = att.obj
    fmt = V.color_format_of(att, exts)
    assert fmt is not None
    if isinstance(obj, WebGLTexture):
        lv = obj._level(att.tex_target, att.level)
        assert lv is not None
        return ColorAttachment(lv.data, fmt)
    return ColorAttachment(obj._color, fmt)


def _fbo_target(fb: WebGLFramebuffer, exts: Any = frozenset()) -> RenderTarget:
    color = depth = stencil = None
    color_format = "RGBA8"
    depth_bits = stencil_bits = 0
    width = height = 0
    colors: dict[int, ColorAttachment] = {}
    for point, att in fb._attachments.items():
        obj = att.obj
        size = V.attachment_size(att)
        assert size is not None
        width, height = size
        index = DB.color_point_index(point)
        if index is not None:
            colors[index] = _color_attachment(att, exts)
        elif isinstance(obj, WebGLTexture):  # WEBGL_depth_texture: the level's arrays
            lv = obj._level(att.tex_target, att.level)
            assert lv is not None
            depth = lv.data
            depth_bits = V.DEPTH_TEXTURES[(lv.internal_format, lv.type)][1]
            if lv.stencil is not None:  # DEPTH_STENCIL: the level's stencil array
                stencil, stencil_bits = lv.stencil, 8
        else:
            if obj._depth is not None:
                depth = obj._depth
                depth_bits = _RB_BITS[obj._internal_format][4]
            if obj._stencil is not None:
                stencil = obj._stencil
                stencil_bits = 8
    if 0 in colors:
        color, color_format = colors[0].data, colors[0].format
    draw_buffers: list[ColorAttachment | None] = []
    bufs = fb._draw_buffers
    if bufs != [E.COLOR_ATTACHMENT0] or any(i > 0 for i in colors):
        # the i-th draw buffer writes COLOR_ATTACHMENTi (drawBuffersWEBGL allows no other)
        draw_buffers = [colors.get(i) if b != E.NONE else None for i, b in enumerate(bufs)]
        while draw_buffers and draw_buffers[-1] is None:
            draw_buffers.pop()
        if not draw_buffers:
            draw_buffers = [None]
        elif len(draw_buffers) == 1 and draw_buffers[0] is not None:
            draw_buffers = []  # just COLOR_ATTACHMENT0: the single-buffer path
    return RenderTarget(
        width=width, height=height, color=color, depth=depth, stencil=stencil,
        depth_bits=depth_bits, stencil_bits=stencil_bits, color_format=color_format,
        is_default=False, draw_buffers=draw_buffers,
    )  # fmt: skip
