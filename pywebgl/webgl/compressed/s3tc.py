"""S3TC (BC1, BC2, BC3) decoding: WEBGL_compressed_texture_s3tc and, with the same blocks
holding sRGB-encoded colours, WEBGL_compressed_texture_s3tc_srgb (Khronos Data Format
Specification 1.3, section 18 "S3TC Compressed Texture Image Formats").

Colour endpoints are RGB565 widened to 8 bits by bit replication (exact, as the spec
says).  The spec gives the interpolated colours as real numbers ((2 c0 + c1) / 3, and
(c0 + c1) / 2 in BC1's three-colour mode) and leaves their rounding to 8 bits to the
implementation; pywebgl truncates them, as Chromium (ANGLE on SwiftShader) does, so decoded
texels equal Chromium's byte for byte (the conformance suite's reference decoder rounds and
allows a difference of 9).  BC3 alpha interpolation truncates likewise."""

from __future__ import annotations

import numpy as np

from pywebgl.webgl.compressed.blocks import assemble, le_bits, lookup, split

COMPRESSED_RGB_S3TC_DXT1_EXT = 0x83F0
COMPRESSED_RGBA_S3TC_DXT1_EXT = 0x83F1
COMPRESSED_RGBA_S3TC_DXT3_EXT = 0x83F2
COMPRESSED_RGBA_S3TC_DXT5_EXT = 0x83F3
COMPRESSED_SRGB_S3TC_DXT1_EXT = 0x8C4C
COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT = 0x8C4D
COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT = 0x8C4E
COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT = 0x8C4F


def _rgb565(c: np.ndarray) -> np.ndarray:
    """uint16 565 colours (as int32) -> (n, 3) 8-bit channels by bit replication."""
    r, g, b = (c >> 11) & 31, (c >> 5) & 63, c & 31
    return np.stack([(r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2)], axis=1)


def colour_block(blocks: np.ndarray, offset: int, *, punch_through: bool,
                 four_colour_only: bool) -> np.ndarray:  # fmt: skip
    """The BC1 colour block at byte ``offset`` of each block -> (n, 16, 4) uint8 RGBA.

    c0 > c1 selects four colours; otherwise three plus black (DFS 18.1), transparent black
    when ``punch_through`` (BC1 RGBA).  BC2 and BC3 colour blocks always use four colours
    (``four_colour_only``, DFS 18.2/18.3)."""
    c0 = le_bits(blocks, offset, 2).astype(np.int32)
    c1 = le_bits(blocks, offset + 2, 2).astype(np.int32)
    e0, e1 = _rgb565(c0), _rgb565(c1)
    four = ((c0 > c1) | four_colour_only)[:, None]
    n = blocks.shape[0]
    palette = np.empty((n, 4, 4), dtype=np.int32)
    palette[:, 0, :3], palette[:, 1, :3] = e0, e1
    palette[:, 2, :3] = np.where(four, (2 * e0 + e1) // 3, (e0 + e1) // 2)
    palette[:, 3, :3] = np.where(four, (e0 + 2 * e1) // 3, 0)
    palette[:, :, 3] = 255
    if punch_through:
        palette[:, 3, 3] = np.where(four[:, 0], 255, 0)
    bits = le_bits(blocks, offset + 4, 4)
    index = (bits[:, None] >> (np.uint64(2) * np.arange(16, dtype=np.uint64))) & np.uint64(3)
    return lookup(palette.astype(np.uint8), index)


def bc2_alpha(blocks: np.ndarray) -> np.ndarray:
    """BC2's explicit 4-bit alphas (bytes 0-7, texel t in bits 4t..4t+3) -> (n, 16) uint8."""
    a = np.empty((blocks.shape[0], 16), dtype=np.uint8)
    a[:, 0::2] = blocks[:, :8] & 15
    a[:, 1::2] = blocks[:, :8] >> 4
    return a * np.uint8(17)


def bc3_alpha_indices(blocks: np.ndarray, offset: int) -> np.ndarray:
    """The 16 3-bit selectors of a BC3 alpha / BC4 block at ``offset`` -> (n, 16) int64."""
    bits = le_bits(blocks, offset + 2, 6)
    shifts = np.uint64(3) * np.arange(16, dtype=np.uint64)
    return ((bits[:, None] >> shifts) & np.uint64(7)).astype(np.int64)


def bc3_alpha(blocks: np.ndarray, offset: int) -> np.ndarray:
    """A BC3 alpha block (also BC4 unsigned) at ``offset`` -> (n, 16) uint8 (DFS 18.3).

    a0 > a1: six values interpolated between them, ((8 - k) a0 + (k - 1) a1) / 7; else four
    interpolated ((6 - k) a0 + (k - 1) a1) / 5 plus 0 and 255; each truncated."""
    a0 = blocks[:, offset].astype(np.int32)[:, None]
    a1 = blocks[:, offset + 1].astype(np.int32)[:, None]
    k = np.arange(8, dtype=np.int32)[None, :]
    eight = ((8 - k) * a0 + (k - 1) * a1) // 7
    six = np.where(k == 6, 0, np.where(k == 7, 255, ((6 - k) * a0 + (k - 1) * a1) // 5))
    palette = np.where(a0 > a1, eight, six)
    palette[:, 0], palette[:, 1] = a0[:, 0], a1[:, 0]
    return lookup(palette.astype(np.uint8), bc3_alpha_indices(blocks, offset))


def decode_bc1_rgb(data: np.ndarray, width: int, height: int) -> np.ndarray:
    blocks = split(data, width, height, 8)
    texels = colour_block(blocks, 0, punch_through=False, four_colour_only=False)
    return assemble(texels, width, height)


def decode_bc1_rgba(data: np.ndarray, width: int, height: int) -> np.ndarray:
    blocks = split(data, width, height, 8)
    texels = colour_block(blocks, 0, punch_through=True, four_colour_only=False)
    return assemble(texels, width, height)


def decode_bc2(data: np.ndarray, width: int, height: int) -> np.ndarray:
    blocks = split(data, width, height, 16)
    texels = colour_block(blocks, 8, punch_through=False, four_colour_only=True)
    texels[:, :, 3] = bc2_alpha(blocks)
    return assemble(texels, width, height)


def decode_bc3(data: np.ndarray, width: int, height: int) -> np.ndarray:
    blocks = split(data, width, height, 16)
    texels = colour_block(blocks, 8, punch_through=False, four_colour_only=True)
    texels[:, :, 3] = bc3_alpha(blocks, 0)
    return assemble(texels, width, height)
