"""Compressed texture formats: the table the API validates uploads against, and the
decoders that turn an upload into the texel storage a texture level keeps.

``FORMATS`` maps a GL enum to a :class:`CompressedFormat`: its name, block size in texels
and bytes, the extension whose ``getExtension`` enables it, whether its colours are
sRGB-encoded (decoded texel bytes stay encoded; the SRGB storage kind decodes on sample), the
output kind ("unorm8": uint8 RGBA; "float32": float32 RGBA, for signed and 11-bit formats)
and ``decode(data, width, height) -> (height, width, 4)``, a pure function vectorised over all
blocks.  Decoding happens at upload (WebGL 1.0 section 5.14.8 names no way to read a
compressed image back, so keeping only the decoded texels loses nothing observable).

One module per family: ``s3tc`` (BC1-BC3), ``rgtc`` (BC4, BC5), ``etc`` (ETC1, ETC2, EAC),
``bptc`` (BC6H, BC7), ``astc`` (ASTC LDR, every 2D footprint).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from pywebgl.webgl.compressed import astc, bptc, etc, rgtc, s3tc

__all__ = ["CompressedFormat", "FORMATS", "byte_length", "decode", "enabled_formats"]


@dataclass(frozen=True)
class CompressedFormat:
    name: str  # the constant's name on the extension object
    block_width: int
    block_height: int
    block_bytes: int
    extension: str  # the WebGL extension that enables it
    srgb: bool  # decoded bytes are sRGB-encoded colour (alpha linear)
    kind: str  # "unorm8" (uint8 RGBA) or "float32" (float32 RGBA)
    decode: Callable[[np.ndarray, int, int], np.ndarray]


def _table() -> dict[int, CompressedFormat]:
    s3 = "WEBGL_compressed_texture_s3tc"
    s3s = "WEBGL_compressed_texture_s3tc_srgb"
    rg = "EXT_texture_compression_rgtc"
    e1 = "WEBGL_compressed_texture_etc1"
    e2 = "WEBGL_compressed_texture_etc"
    rows = [
        # enum, name, bytes per 4x4 block, extension, sRGB, kind, decoder
        (s3tc.COMPRESSED_RGB_S3TC_DXT1_EXT, "COMPRESSED_RGB_S3TC_DXT1_EXT", 8, s3, False,
         "unorm8", s3tc.decode_bc1_rgb),
        (s3tc.COMPRESSED_RGBA_S3TC_DXT1_EXT, "COMPRESSED_RGBA_S3TC_DXT1_EXT", 8, s3, False,
         "unorm8", s3tc.decode_bc1_rgba),
        (s3tc.COMPRESSED_RGBA_S3TC_DXT3_EXT, "COMPRESSED_RGBA_S3TC_DXT3_EXT", 16, s3, False,
         "unorm8", s3tc.decode_bc2),
        (s3tc.COMPRESSED_RGBA_S3TC_DXT5_EXT, "COMPRESSED_RGBA_S3TC_DXT5_EXT", 16, s3, False,
         "unorm8", s3tc.decode_bc3),
        (s3tc.COMPRESSED_SRGB_S3TC_DXT1_EXT, "COMPRESSED_SRGB_S3TC_DXT1_EXT", 8, s3s, True,
         "unorm8", s3tc.decode_bc1_rgb),
        (s3tc.COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT, "COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT", 8,
         s3s, True, "unorm8", s3tc.decode_bc1_rgba),
        (s3tc.COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT, "COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT", 16,
         s3s, True, "unorm8", s3tc.decode_bc2),
        (s3tc.COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT, "COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT", 16,
         s3s, True, "unorm8", s3tc.decode_bc3),
        (rgtc.COMPRESSED_RED_RGTC1_EXT, "COMPRESSED_RED_RGTC1_EXT", 8, rg, False, "unorm8",
         rgtc.decode_bc4),
        (rgtc.COMPRESSED_SIGNED_RED_RGTC1_EXT, "COMPRESSED_SIGNED_RED_RGTC1_EXT", 8, rg, False,
         "float32", rgtc.decode_bc4_signed),
        (rgtc.COMPRESSED_RED_GREEN_RGTC2_EXT, "COMPRESSED_RED_GREEN_RGTC2_EXT", 16, rg, False,
         "unorm8", rgtc.decode_bc5),
        (rgtc.COMPRESSED_SIGNED_RED_GREEN_RGTC2_EXT, "COMPRESSED_SIGNED_RED_GREEN_RGTC2_EXT",
         16, rg, False, "float32", rgtc.decode_bc5_signed),
        (etc.COMPRESSED_RGB_ETC1_WEBGL, "COMPRESSED_RGB_ETC1_WEBGL", 8, e1, False, "unorm8",
         etc.decode_etc2_rgb),
        (etc.COMPRESSED_R11_EAC, "COMPRESSED_R11_EAC", 8, e2, False, "float32",
         etc.decode_r11),
        (etc.COMPRESSED_SIGNED_R11_EAC, "COMPRESSED_SIGNED_R11_EAC", 8, e2, False, "float32",
         etc.decode_signed_r11),
        (etc.COMPRESSED_RG11_EAC, "COMPRESSED_RG11_EAC", 16, e2, False, "float32",
         etc.decode_rg11),
        (etc.COMPRESSED_SIGNED_RG11_EAC, "COMPRESSED_SIGNED_RG11_EAC", 16, e2, False,
         "float32", etc.decode_signed_rg11),
        (etc.COMPRESSED_RGB8_ETC2, "COMPRESSED_RGB8_ETC2", 8, e2, False, "unorm8",
         etc.decode_etc2_rgb),
        (etc.COMPRESSED_SRGB8_ETC2, "COMPRESSED_SRGB8_ETC2", 8, e2, True, "unorm8",
         etc.decode_etc2_rgb),
        (etc.COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2,
         "COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2", 8, e2, False, "unorm8",
         etc.decode_etc2_punch_through),
        (etc.COMPRESSED_SRGB8_PUNCHTHROUGH_ALPHA1_ETC2,
         "COMPRESSED_SRGB8_PUNCHTHROUGH_ALPHA1_ETC2", 8, e2, True, "unorm8",
         etc.decode_etc2_punch_through),
        (etc.COMPRESSED_RGBA8_ETC2_EAC, "COMPRESSED_RGBA8_ETC2_EAC", 16, e2, False, "unorm8",
         etc.decode_etc2_eac),
        (etc.COMPRESSED_SRGB8_ALPHA8_ETC2_EAC, "COMPRESSED_SRGB8_ALPHA8_ETC2_EAC", 16, e2,
         True, "unorm8", etc.decode_etc2_eac),
    ]  # fmt: skip
    table = {
        enum: CompressedFormat(name, 4, 4, nbytes, ext, srgb, kind, fn)
        for enum, name, nbytes, ext, srgb, kind, fn in rows
    }
    for enum, name, srgb, kind, fn in bptc.ROWS:
        table[enum] = CompressedFormat(name, 4, 4, 16, bptc.EXTENSION_NAME, srgb, kind, fn)
    for enum, name, bw, bh, srgb, fn in astc.ROWS:
        table[enum] = CompressedFormat(name, bw, bh, 16, astc.EXTENSION_NAME, srgb, "unorm8", fn)
    return table


FORMATS: dict[int, CompressedFormat] = _table()


def byte_length(fmt: CompressedFormat, width: int, height: int) -> int:
    """The exact data length of a width x height image: whole blocks (WebGL extension specs,
    "validatedSize": ceil(width / bw) * ceil(height / bh) * bytes per block)."""
    across = (width + fmt.block_width - 1) // fmt.block_width
    down = (height + fmt.block_height - 1) // fmt.block_height
    return across * down * fmt.block_bytes


def decode(internalformat: int, data: np.ndarray, width: int, height: int) -> np.ndarray:
    """Decode ``data`` (uint8, exactly ``byte_length`` bytes) of a format in FORMATS."""
    return FORMATS[internalformat].decode(data, width, height)


def enabled_formats(enabled: Callable[[str], bool]) -> list[int]:
    """The formats whose extension ``enabled(name)`` says is on, in enum order
    (``getParameter(COMPRESSED_TEXTURE_FORMATS)``)."""
    return sorted(e for e, f in FORMATS.items() if enabled(f.extension))
