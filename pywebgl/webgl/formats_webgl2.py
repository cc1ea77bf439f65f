"""The ES 3.0 renderbuffer formats and framebuffer completeness of a WebGL 2 context
(ES 3.0.6 sections 4.4.2-4.4.4, table 3.13; WebGL 2.0 section 5.x "Framebuffer Object
Attachments").

A WebGL 2 context's ``_enabled_extensions`` holds ``WEBGL2`` (one of its core names), and the
framebuffer checks shared with WebGL 1 (``validate.framebuffer_status``,
``validate.color_format_of``) answer from here when they see it.

Renderbuffers store what the pipeline can render to (``renderer.ColorAttachment`` formats):
RGBA8, RGB8, RGBA4, RGB565, RGB5_A1 and SRGB8_ALPHA8 as uint8 RGBA, and with
EXT_color_buffer_float RGBA16F and RGBA32F as float32 RGBA; depth as float32, stencil as
uint8.  The ES 3.0 formats the pipeline has no storage for yet (R8, RG8, RGB10_A2, the
one- and two-channel float formats, R11F_G11F_B10F and every integer format) are
INVALID_ENUM for renderbufferStorage, a deliberate gap this landing names.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import texture_formats_webgl2 as T2
from pywebgl.webgl.objects import WebGLRenderbuffer

WEBGL2 = "WEBGL2"  # the marker name in a WebGL 2 context's _enabled_extensions
COLOR_BUFFER_FLOAT = "EXT_color_buffer_float"


@dataclass(frozen=True)
class RenderbufferFormat:
    color: str | None  # ColorAttachment format string, None for depth/stencil formats
    bits: tuple[int, int, int, int, int, int]  # r, g, b, a, depth, stencil as reported
    extension: str | None = None  # needed to be accepted (EXT_color_buffer_float)

    @property
    def float_color(self) -> bool:
        return self.color in ("RGBA16F", "RGBA32F")


RENDERBUFFER_FORMATS: dict[int, RenderbufferFormat] = {
    E2.RGBA8: RenderbufferFormat("RGBA8", (8, 8, 8, 8, 0, 0)),
    E2.RGB8: RenderbufferFormat("RGB8", (8, 8, 8, 0, 0, 0)),
    E.RGBA4: RenderbufferFormat("RGBA4", (4, 4, 4, 4, 0, 0)),
    E.RGB565: RenderbufferFormat("RGB565", (5, 6, 5, 0, 0, 0)),
    E.RGB5_A1: RenderbufferFormat("RGB5_A1", (5, 5, 5, 1, 0, 0)),
    E2.SRGB8_ALPHA8: RenderbufferFormat("SRGB8_ALPHA8", (8, 8, 8, 8, 0, 0)),
    E2.RGBA16F: RenderbufferFormat("RGBA16F", (16, 16, 16, 16, 0, 0), COLOR_BUFFER_FLOAT),
    E2.RGBA32F: RenderbufferFormat("RGBA32F", (32, 32, 32, 32, 0, 0), COLOR_BUFFER_FLOAT),
    E.DEPTH_COMPONENT16: RenderbufferFormat(None, (0, 0, 0, 0, 16, 0)),
    E2.DEPTH_COMPONENT24: RenderbufferFormat(None, (0, 0, 0, 0, 24, 0)),
    E2.DEPTH_COMPONENT32F: RenderbufferFormat(None, (0, 0, 0, 0, 32, 0)),
    E2.DEPTH24_STENCIL8: RenderbufferFormat(None, (0, 0, 0, 0, 24, 8)),
    E2.DEPTH32F_STENCIL8: RenderbufferFormat(None, (0, 0, 0, 0, 32, 8)),
    E.DEPTH_STENCIL: RenderbufferFormat(None, (0, 0, 0, 0, 24, 8)),  # WebGL's DEPTH24_STENCIL8
    E.STENCIL_INDEX8: RenderbufferFormat(None, (0, 0, 0, 0, 0, 8)),
}


def renderbuffer_format(f: int, exts: Any) -> RenderbufferFormat | None:
    fmt = RENDERBUFFER_FORMATS.get(f)
    if fmt is None or (fmt.extension is not None and fmt.extension not in exts):
        return None
    return fmt


def depth_bits_of(fmt: RenderbufferFormat) -> int:
    """The pipeline's depth key kind: 16-bit fixed point, else float keys (24)."""
    return 16 if fmt.bits[4] == 16 else (24 if fmt.bits[4] else 0)


# (format, type) of texture levels -> stored colour format (ES 3.0.6 table 3.13, the
# unsized formats of table 3.2 that are colour-renderable)
COLOR_RENDERABLE_TEXTURE = {
    (E.RGBA, E.UNSIGNED_BYTE): "RGBA8",
    (E.RGB, E.UNSIGNED_BYTE): "RGB8",
    (E.RGBA, E.UNSIGNED_SHORT_4_4_4_4): "RGBA4",
    (E.RGBA, E.UNSIGNED_SHORT_5_5_5_1): "RGB5_A1",
    (E.RGB, E.UNSIGNED_SHORT_5_6_5): "RGB565",
}
FLOAT_COLOR_TEXTURE = {(E.RGBA, E.FLOAT): "RGBA32F", (E.RGBA, E2.HALF_FLOAT): "RGBA16F"}
# (format, type) of depth texture levels -> (has depth, has stencil)
DEPTH_TEXTURES = {
    (E.DEPTH_COMPONENT, E.UNSIGNED_SHORT): (True, False),
    (E.DEPTH_COMPONENT, E.UNSIGNED_INT): (True, False),
    (E.DEPTH_STENCIL, E2.UNSIGNED_INT_24_8): (True, True),
}


def attachment_size(att: Any) -> tuple[int, int] | None:
    obj = att.obj
    if isinstance(obj, WebGLRenderbuffer):
        return obj._width, obj._height
    lv = obj._level(att.tex_target, att.level)
    return None if lv is None else (lv.width, lv.height)


def _image(att: Any) -> tuple:
    return id(att.obj), att.tex_target, att.level, att.layer


def layer_missing(att: Any) -> bool:
    """A framebufferTextureLayer attachment whose layer the level does not have."""
    if att.layer is None:
        return False
    lv = att.obj._level(att.tex_target, att.level)
    return lv is None or att.layer >= lv.depth


def framebuffer_status(fb: Any, exts: Any) -> int:
    """checkFramebufferStatus of a framebuffer object on a WebGL 2 context (ES 3.0.6 section
    4.4.4 with WebGL 2.0's rules: attachments of one size, else INCOMPLETE_DIMENSIONS; depth
    and stencil attachments that are both present must be the same image, else
    UNSUPPORTED)."""
    atts = fb._attachments
    if not atts:
        return E.FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
    sizes, samples = [], set()
    for point, att in atts.items():
        size = attachment_size(att)
        if size is None or size[0] == 0 or size[1] == 0 or layer_missing(att):
            return E.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
        depth, stencil = depth_stencil_of(att, exts)
        if point == E.DEPTH_ATTACHMENT and not depth:
            return E.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
        if point == E.STENCIL_ATTACHMENT and not stencil:
            return E.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
        if point not in (E.DEPTH_ATTACHMENT, E.STENCIL_ATTACHMENT) and (
            color_format_of(att, exts) is None
        ):
            return E.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
        sizes.append(size)
        samples.add(getattr(att.obj, "_samples", 0))
    d, s = atts.get(E.DEPTH_ATTACHMENT), atts.get(E.STENCIL_ATTACHMENT)
    if d is not None and s is not None and _image(d) != _image(s):
        return E.FRAMEBUFFER_UNSUPPORTED
    if any(size != sizes[0] for size in sizes):
        return E.FRAMEBUFFER_INCOMPLETE_DIMENSIONS
    if len(samples) > 1:
        return E2.FRAMEBUFFER_INCOMPLETE_MULTISAMPLE
    return E.FRAMEBUFFER_COMPLETE


def depth_stencil_of(att: Any, exts: Any) -> tuple[bool, bool]:
    """Whether an attached image has depth / stencil."""
    obj = att.obj
    if isinstance(obj, WebGLRenderbuffer):
        fmt = RENDERBUFFER_FORMATS.get(obj._internal_format)
        return (fmt is not None and fmt.bits[4] > 0), (fmt is not None and fmt.bits[5] > 0)
    lv = obj._level(att.tex_target, att.level)
    if lv is None:
        return False, False
    sized = T2.lookup(lv.internal_format)
    if sized is not None:
        return sized.kind == "depth", sized.kind == "depth" and sized.channels == 2
    return DEPTH_TEXTURES.get((lv.internal_format, lv.type), (False, False))


def color_format_of(att: Any, exts: Any) -> str | None:
    """The stored format of a colour attachment on a WebGL 2 context, None when the image is
    not colour-renderable there."""
    obj = att.obj
    if isinstance(obj, WebGLRenderbuffer):
        fmt = renderbuffer_format(obj._internal_format, exts)
        return None if fmt is None else fmt.color
    lv = obj._level(att.tex_target, att.level)
    if lv is None:
        return None
    sized = T2.lookup(lv.internal_format)
    if sized is not None:  # ES 3.0.6 table 3.13's colour-renderable column (as stored)
        if sized.renderable in ("RGBA16F", "RGBA32F") and COLOR_BUFFER_FLOAT not in exts:
            return None
        return sized.renderable
    key = (lv.internal_format, lv.type)
    found = COLOR_RENDERABLE_TEXTURE.get(key)
    if found is None and COLOR_BUFFER_FLOAT in exts:  # float textures (ES 3.0 table 3.2)
        found = FLOAT_COLOR_TEXTURE.get(key)
    return found
