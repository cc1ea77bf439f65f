"""WEBGL_compressed_texture_s3tc: the DXT1 (RGB and RGBA), DXT3 and DXT5 formats for
compressedTexImage2D / compressedTexSubImage2D (``api_compressed.py``; decoders in
``pywebgl.webgl.compressed.s3tc``)."""

from __future__ import annotations

from pywebgl.webgl.compressed import s3tc
from pywebgl.webgl.extensions import Extension, ExtensionObject


class WEBGL_compressed_texture_s3tc(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    COMPRESSED_RGB_S3TC_DXT1_EXT = s3tc.COMPRESSED_RGB_S3TC_DXT1_EXT
    COMPRESSED_RGBA_S3TC_DXT1_EXT = s3tc.COMPRESSED_RGBA_S3TC_DXT1_EXT
    COMPRESSED_RGBA_S3TC_DXT3_EXT = s3tc.COMPRESSED_RGBA_S3TC_DXT3_EXT
    COMPRESSED_RGBA_S3TC_DXT5_EXT = s3tc.COMPRESSED_RGBA_S3TC_DXT5_EXT


EXTENSION = Extension("WEBGL_compressed_texture_s3tc", WEBGL_compressed_texture_s3tc)
