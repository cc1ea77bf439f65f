"""WEBGL_compressed_texture_etc: the OpenGL ES 3.0 ETC2 and EAC formats
(``api_compressed.py``; decoders in ``pywebgl.webgl.compressed.etc``)."""

from __future__ import annotations

from pywebgl.webgl.compressed import etc
from pywebgl.webgl.extensions import Extension, ExtensionObject


class WEBGL_compressed_texture_etc(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    COMPRESSED_R11_EAC = etc.COMPRESSED_R11_EAC
    COMPRESSED_SIGNED_R11_EAC = etc.COMPRESSED_SIGNED_R11_EAC
    COMPRESSED_RG11_EAC = etc.COMPRESSED_RG11_EAC
    COMPRESSED_SIGNED_RG11_EAC = etc.COMPRESSED_SIGNED_RG11_EAC
    COMPRESSED_RGB8_ETC2 = etc.COMPRESSED_RGB8_ETC2
    COMPRESSED_SRGB8_ETC2 = etc.COMPRESSED_SRGB8_ETC2
    COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2 = etc.COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2
    COMPRESSED_SRGB8_PUNCHTHROUGH_ALPHA1_ETC2 = etc.COMPRESSED_SRGB8_PUNCHTHROUGH_ALPHA1_ETC2
    COMPRESSED_RGBA8_ETC2_EAC = etc.COMPRESSED_RGBA8_ETC2_EAC
    COMPRESSED_SRGB8_ALPHA8_ETC2_EAC = etc.COMPRESSED_SRGB8_ALPHA8_ETC2_EAC


EXTENSION = Extension("WEBGL_compressed_texture_etc", WEBGL_compressed_texture_etc)
