"""EXT_texture_compression_bptc: BC7 (RGBA unorm, linear and sRGB) and BC6H (RGB half float,
signed and unsigned) for compressedTexImage2D / compressedTexSubImage2D
(``api_compressed.py``: the implied base level must be whole 4x4 blocks, sub-images start on
and cover whole blocks unless they reach the level's edge; decoders in
``pywebgl.webgl.compressed.bptc``)."""

from __future__ import annotations

from pywebgl.webgl.compressed import bptc
from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_texture_compression_bptc(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    COMPRESSED_RGBA_BPTC_UNORM_EXT = bptc.COMPRESSED_RGBA_BPTC_UNORM_EXT
    COMPRESSED_SRGB_ALPHA_BPTC_UNORM_EXT = bptc.COMPRESSED_SRGB_ALPHA_BPTC_UNORM_EXT
    COMPRESSED_RGB_BPTC_SIGNED_FLOAT_EXT = bptc.COMPRESSED_RGB_BPTC_SIGNED_FLOAT_EXT
    COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT = bptc.COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT


EXTENSION = Extension("EXT_texture_compression_bptc", EXT_texture_compression_bptc)
