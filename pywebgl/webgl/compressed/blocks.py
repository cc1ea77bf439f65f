"""Block plumbing shared by the decoders: split an upload into its blocks, and lay decoded
blocks out as an image.

Every format handled here stores 4x4 texel blocks row by row of blocks, the first block
holding the texels nearest the first uploaded row (Khronos Data Format Specification 1.3,
sections 18-21).  An image whose width or height is not a multiple of 4 is stored with
whole blocks; the texels past the edge are decoded and dropped."""

from __future__ import annotations

import numpy as np

BLOCK = 4  # every S3TC, RGTC and ETC block is 4x4 texels


def block_count(width: int, height: int) -> tuple[int, int]:
    """(blocks across, blocks down) of a width x height image of 4x4 blocks."""
    return (width + BLOCK - 1) // BLOCK, (height + BLOCK - 1) // BLOCK


def split(data: np.ndarray, width: int, height: int, block_bytes: int) -> np.ndarray:
    """The upload's blocks as a (blocks, block_bytes) uint8 array, in storage order."""
    across, down = block_count(width, height)
    n = across * down
    flat = np.asarray(data, dtype=np.uint8).reshape(-1)
    if flat.size < n * block_bytes:
        raise ValueError(f"{n} blocks of {block_bytes} bytes need {n * block_bytes} bytes")
    return flat[: n * block_bytes].reshape(n, block_bytes)


def assemble(texels: np.ndarray, width: int, height: int) -> np.ndarray:
    """(blocks, 16, C) texels, texel t of a block at row t // 4 and column t % 4 -> the
    (height, width, C) image (row 0 = the first row uploaded)."""
    across, down = block_count(width, height)
    c = texels.shape[-1]
    img = texels.reshape(down, across, BLOCK, BLOCK, c).transpose(0, 2, 1, 3, 4)
    img = img.reshape(down * BLOCK, across * BLOCK, c)
    return np.ascontiguousarray(img[:height, :width])


def le_bits(blocks: np.ndarray, start: int, count: int) -> np.ndarray:
    """Bytes ``start .. start+count-1`` of each block read as one little-endian integer
    (uint64: at most 8 bytes)."""
    out = np.zeros(blocks.shape[0], dtype=np.uint64)
    for k in range(count):  # over the bytes of a block, not over blocks
        out |= blocks[:, start + k].astype(np.uint64) << np.uint64(8 * k)
    return out


def be_bits(blocks: np.ndarray, start: int, count: int) -> np.ndarray:
    """Bytes ``start .. start+count-1`` of each block read as one big-endian integer (uint64)."""
    out = np.zeros(blocks.shape[0], dtype=np.uint64)
    for k in range(count):
        out = (out << np.uint64(8)) | blocks[:, start + k].astype(np.uint64)
    return out


def field(word: np.ndarray, lsb: int, bits: int) -> np.ndarray:
    """Bits ``lsb .. lsb+bits-1`` of each uint64 in ``word``, as int64."""
    return ((word >> np.uint64(lsb)) & np.uint64((1 << bits) - 1)).astype(np.int64)


def lookup(palette: np.ndarray, index: np.ndarray) -> np.ndarray:
    """palette (blocks, P, ...) , index (blocks, 16) -> (blocks, 16, ...): entry
    ``index[b, t]`` of block b's palette.  One flat gather (uint8 RGBA palettes are gathered
    as packed uint32 texels)."""
    n, p = palette.shape[:2]
    rows = index.astype(np.intp) + (np.arange(n, dtype=np.intp) * p)[:, None]
    if palette.dtype == np.uint8 and palette.shape[2:] == (4,):
        packed = np.ascontiguousarray(palette).view(np.uint32).reshape(n * p)
        return packed[rows].view(np.uint8).reshape(n, 16, 4)
    return palette.reshape((n * p, *palette.shape[2:]))[rows]


#: texel t = 4 * row + column of a block, as (row, column) arrays of 16
ROWS = np.arange(16) // BLOCK
COLUMNS = np.arange(16) % BLOCK
