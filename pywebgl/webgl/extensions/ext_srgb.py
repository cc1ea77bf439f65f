"""EXT_sRGB: SRGB_EXT / SRGB_ALPHA_EXT textures (format == internalformat, UNSIGNED_BYTE),
stored as the sRGB-encoded bytes and decoded to linear before filtering when sampled;
generateMipmap on them is INVALID_OPERATION in WebGL 1 (``texel_formats.py``).  The
framebuffer side (SRGB8_ALPHA8_EXT renderbuffers, encoding on write,
FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING_EXT) lives with the render targets."""

from __future__ import annotations

from pywebgl.webgl import texel_formats as TF
from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_sRGB(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    SRGB_EXT = TF.SRGB_EXT
    SRGB_ALPHA_EXT = TF.SRGB_ALPHA_EXT
    SRGB8_ALPHA8_EXT = TF.SRGB8_ALPHA8_EXT
    FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING_EXT = TF.FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING_EXT


EXTENSION = Extension("EXT_sRGB", EXT_sRGB)
