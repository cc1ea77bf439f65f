"""RGTC (BC4, BC5) decoding: EXT_texture_compression_rgtc (Khronos Data Format
Specification 1.3, section 19 "RGTC Compressed Texture Image Formats").

A BC4 block is a BC3 alpha block holding red; BC5 is two of them, red then green.  Unsigned
blocks decode to unorm8 (R, G or 0, 0, 255), rounded to nearest as BC3 alpha is.  Signed
blocks hold two's-complement endpoints; -128 decodes as -127 (so both are -1.0), endpoints
map to e / 127 and the interpolated values are the exact fractions between them (DFS 19.2:
"(8 - k) red0 + (k - 1) red1) / 7" and, when red0 <= red1, "-1.0 and 1.0" for codes 6 and 7).
Those decode to float32 (R, G or 0, 0, 1), the storage contract's kind for signed data."""

from __future__ import annotations

import numpy as np

from pywebgl.webgl.compressed.blocks import assemble, split
from pywebgl.webgl.compressed.s3tc import bc3_alpha, bc3_alpha_indices

COMPRESSED_RED_RGTC1_EXT = 0x8DBB
COMPRESSED_SIGNED_RED_RGTC1_EXT = 0x8DBC
COMPRESSED_RED_GREEN_RGTC2_EXT = 0x8DBD
COMPRESSED_SIGNED_RED_GREEN_RGTC2_EXT = 0x8DBE


def _signed_channel(blocks: np.ndarray, offset: int) -> np.ndarray:
    """A signed BC4 block at ``offset`` -> (n, 16) float32 in [-1, 1]."""
    raw0 = blocks[:, offset].view(np.int8).astype(np.int64)[:, None]
    raw1 = blocks[:, offset + 1].view(np.int8).astype(np.int64)[:, None]
    r0, r1 = np.maximum(raw0, -127), np.maximum(raw1, -127)
    k = np.arange(8)[None, :]
    eight = ((8 - k) * r0 + (k - 1) * r1) / (7.0 * 127.0)
    six = np.where(k == 6, -1.0, np.where(k == 7, 1.0, ((6 - k) * r0 + (k - 1) * r1) / 635.0))
    palette = np.where(raw0 > raw1, eight, six)
    palette[:, 0], palette[:, 1] = r0[:, 0] / 127.0, r1[:, 0] / 127.0
    index = bc3_alpha_indices(blocks, offset)
    return np.take_along_axis(palette, index, axis=1).astype(np.float32)


def decode_bc4(data: np.ndarray, width: int, height: int) -> np.ndarray:
    blocks = split(data, width, height, 8)
    texels = np.zeros((blocks.shape[0], 16, 4), dtype=np.uint8)
    texels[:, :, 0] = bc3_alpha(blocks, 0)
    texels[:, :, 3] = 255
    return assemble(texels, width, height)


def decode_bc5(data: np.ndarray, width: int, height: int) -> np.ndarray:
    blocks = split(data, width, height, 16)
    texels = np.zeros((blocks.shape[0], 16, 4), dtype=np.uint8)
    texels[:, :, 0] = bc3_alpha(blocks, 0)
    texels[:, :, 1] = bc3_alpha(blocks, 8)
    texels[:, :, 3] = 255
    return assemble(texels, width, height)


def decode_bc4_signed(data: np.ndarray, width: int, height: int) -> np.ndarray:
    blocks = split(data, width, height, 8)
    texels = np.zeros((blocks.shape[0], 16, 4), dtype=np.float32)
    texels[:, :, 0] = _signed_channel(blocks, 0)
    texels[:, :, 3] = 1.0
    return assemble(texels, width, height)


def decode_bc5_signed(data: np.ndarray, width: int, height: int) -> np.ndarray:
    blocks = split(data, width, height, 16)
    texels = np.zeros((blocks.shape[0], 16, 4), dtype=np.float32)
    texels[:, :, 0] = _signed_channel(blocks, 0)
    texels[:, :, 1] = _signed_channel(blocks, 8)
    texels[:, :, 3] = 1.0
    return assemble(texels, width, height)
