"""WEBGL_compressed_texture_s3tc_srgb: the S3TC formats holding sRGB-encoded colour
(``api_compressed.py``; the texels keep their sRGB encoding, decoded to linear on sample)."""

from __future__ import annotations

from pywebgl.webgl.compressed import s3tc
from pywebgl.webgl.extensions import Extension, ExtensionObject


class WEBGL_compressed_texture_s3tc_srgb(ExtensionObject):  # noqa: N801 - the WebGL name
    COMPRESSED_SRGB_S3TC_DXT1_EXT = s3tc.COMPRESSED_SRGB_S3TC_DXT1_EXT
    COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT = s3tc.COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT
    COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT = s3tc.COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT
    COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT = s3tc.COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT


EXTENSION = Extension("WEBGL_compressed_texture_s3tc_srgb", WEBGL_compressed_texture_s3tc_srgb)
