"""WEBGL_color_buffer_float: RGBA32F_EXT renderbuffers and RGBA/FLOAT textures as colour
attachments, fragment colours unclamped on them, readPixels RGBA/FLOAT, and the attachment
query FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE_EXT (FLOAT or UNSIGNED_NORMALIZED_EXT).
Blending such an attachment needs EXT_float_blend.  Rules: ``validate.EXT_COLOR_*``,
``api_framebuffers``, ``api_draw``; storing: ``pipeline/color_targets.py``."""

from __future__ import annotations

from pywebgl.webgl.extensions import Extension, ExtensionObject


class WEBGL_color_buffer_float(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    RGBA32F_EXT = 0x8814
    FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE_EXT = 0x8211
    UNSIGNED_NORMALIZED_EXT = 0x8C17


EXTENSION = Extension("WEBGL_color_buffer_float", WEBGL_color_buffer_float)
