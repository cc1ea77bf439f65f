"""EXT_color_buffer_half_float: RGBA16F_EXT renderbuffers (with OES_texture_half_float, as
Chromium; RGB16F_EXT is only a constant there) and RGBA or RGB HALF_FLOAT_OES textures as
colour attachments; stored values are rounded to binary16, fragment colours are not clamped,
readPixels reads RGBA/FLOAT and RGBA/HALF_FLOAT_OES, and
FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE_EXT answers FLOAT for them."""

from __future__ import annotations

from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_color_buffer_half_float(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    RGBA16F_EXT = 0x881A
    RGB16F_EXT = 0x881B
    FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE_EXT = 0x8211
    UNSIGNED_NORMALIZED_EXT = 0x8C17


EXTENSION = Extension("EXT_color_buffer_half_float", EXT_color_buffer_half_float)
