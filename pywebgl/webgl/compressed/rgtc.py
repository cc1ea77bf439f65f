"""RGTC (BC4, BC5) decoding: EXT_texture_compression_rgtc (Khronos Data Format
Specification 1.3, section 19 "RGTC Compressed Texture Image Formats").

A BC4 block is a BC3 alpha block holding red; BC5 is two of them, red then green.  Unsigned
blocks decode to unorm8 (R, G or 0, 0, 255), interpolated values truncated as BC3 alpha's
are.  Signed blocks hold two's-complement endpoints; the six or four values between them
(((8 - k) red0 + (k - 1) red1) / 7, or / 5 with -1.0 and 1.0 for codes 6 and 7 when
red0 <= red1, DFS 19.2) are truncated towards zero to an integer and, like the endpoints,
mapped to max(v, -127) / 127 (-128 is -1.0 too, but interpolates as -128): the spec leaves
the precision of interpolated values to the implementation, and this is what Chromium (ANGLE
on SwiftShader) computes.  Signed
blocks decode to float32 (R, G or 0, 0, 1), the storage contract's kind for signed data."""

from __future__ import annotations

import numpy as np

from pywebgl.webgl.compressed.blocks import assemble, lookup, split
from pywebgl.webgl.compressed.s3tc import bc3_alpha, bc3_alpha_indices

COMPRESSED_RED_RGTC1_EXT = 0x8DBB
COMPRESSED_SIGNED_RED_RGTC1_EXT = 0x8DBC
COMPRESSED_RED_GREEN_RGTC2_EXT = 0x8DBD
COMPRESSED_SIGNED_RED_GREEN_RGTC2_EXT = 0x8DBE


def _towards_zero(num: np.ndarray, den: int) -> np.ndarray:
    """Integer division truncating towards zero (C's), not towards -infinity."""
    return np.sign(num) * (np.abs(num) // den)


def _signed_channel(blocks: np.ndarray, offset: int) -> np.ndarray:
    """A signed BC4 block at ``offset`` -> (n, 16) float32 in [-1, 1]."""
    r0 = blocks[:, offset].view(np.int8).astype(np.int64)[:, None]
    r1 = blocks[:, offset + 1].view(np.int8).astype(np.int64)[:, None]
    k = np.arange(8)[None, :]
    eight = _towards_zero((8 - k) * r0 + (k - 1) * r1, 7)
    six = _towards_zero((6 - k) * r0 + (k - 1) * r1, 5)
    six = np.where(k == 6, -127, np.where(k == 7, 127, six))
    palette = np.where(r0 > r1, eight, six)
    palette[:, 0], palette[:, 1] = r0[:, 0], r1[:, 0]
    palette = np.maximum(palette, -127) / 127.0  # -128 is -1.0 too
    return lookup(palette.astype(np.float32), bc3_alpha_indices(blocks, offset))


def _decode(data: np.ndarray, width: int, height: int, channels: int, signed: bool
            ) -> np.ndarray:  # fmt: skip
    """BC4 (red) or BC5 (red then green, 8 bytes each) -> RGBA with blue 0 and alpha 1:
    uint8 for the unsigned formats, float32 in [-1, 1] for the signed ones."""
    blocks = split(data, width, height, 8 * channels)
    dtype, one, channel = (np.float32, 1.0, _signed_channel) if signed else (
        np.uint8, 255, bc3_alpha)  # fmt: skip
    texels = np.zeros((blocks.shape[0], 16, 4), dtype=dtype)
    for c in range(channels):
        texels[:, :, c] = channel(blocks, 8 * c)
    texels[:, :, 3] = one
    return assemble(texels, width, height)


def decode_bc4(data: np.ndarray, width: int, height: int) -> np.ndarray:
    return _decode(data, width, height, 1, signed=False)


def decode_bc5(data: np.ndarray, width: int, height: int) -> np.ndarray:
    return _decode(data, width, height, 2, signed=False)


def decode_bc4_signed(data: np.ndarray, width: int, height: int) -> np.ndarray:
    return _decode(data, width, height, 1, signed=True)


def decode_bc5_signed(data: np.ndarray, width: int, height: int) -> np.ndarray:
    return _decode(data, width, height, 2, signed=True)
