"""EXT_texture_compression_rgtc: the BC4 (red) and BC5 (red-green) formats, unsigned and
signed (``api_compressed.py``; decoders in ``pywebgl.webgl.compressed.rgtc``)."""

from __future__ import annotations

from pywebgl.webgl.compressed import rgtc
from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_texture_compression_rgtc(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    COMPRESSED_RED_RGTC1_EXT = rgtc.COMPRESSED_RED_RGTC1_EXT
    COMPRESSED_SIGNED_RED_RGTC1_EXT = rgtc.COMPRESSED_SIGNED_RED_RGTC1_EXT
    COMPRESSED_RED_GREEN_RGTC2_EXT = rgtc.COMPRESSED_RED_GREEN_RGTC2_EXT
    COMPRESSED_SIGNED_RED_GREEN_RGTC2_EXT = rgtc.COMPRESSED_SIGNED_RED_GREEN_RGTC2_EXT


EXTENSION = Extension("EXT_texture_compression_rgtc", EXT_texture_compression_rgtc)
