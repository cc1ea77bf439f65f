"""WEBGL_compressed_texture_etc1: the ETC1 RGB format for compressedTexImage2D (no
sub-image updates, as OES_compressed_ETC1_RGB8_texture says; ``api_compressed.py``)."""

from __future__ import annotations

from pywebgl.webgl.compressed import etc
from pywebgl.webgl.extensions import Extension, ExtensionObject


class WEBGL_compressed_texture_etc1(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    COMPRESSED_RGB_ETC1_WEBGL = etc.COMPRESSED_RGB_ETC1_WEBGL


EXTENSION = Extension("WEBGL_compressed_texture_etc1", WEBGL_compressed_texture_etc1)
