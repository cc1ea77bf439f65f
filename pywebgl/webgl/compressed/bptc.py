"""BPTC decoders: BC7 (RGBA unorm, 8-bit) and BC6H (RGB half float, signed and unsigned).

The rules are those of the Khronos Data Format Specification, chapter "BPTC Compressed Texture
Image Formats" (the same text as ARB_texture_compression_bptc / EXT_texture_compression_bptc).
Every block is 16 bytes for 4x4 texels.  Decoding is vectorised over blocks: the blocks are
grouped by mode and each group is decoded with array operations on its bits.

``decode_bc7`` returns uint8 (height, width, 4); ``decode_bc6h_unsigned`` and
``decode_bc6h_signed`` return float32 (height, width, 4) holding the binary16 values the
blocks decode to (alpha 1.0).  Row 0 is the first row of blocks in ``data``.
"""

from __future__ import annotations

import numpy as np

from pywebgl.webgl.compressed.blocks import assemble, split

__all__ = ["decode_bc7", "decode_bc6h_signed", "decode_bc6h_unsigned"]

BLOCK_BYTES = 16

# -- tables from the specification ---------------------------------------------------------------
# 2-subset partitions: bit i of each mask is the subset of texel i (i = x + 4 y).
_P2_MASKS = (
    0xCCCC, 0x8888, 0xEEEE, 0xECC8, 0xC880, 0xFEEC, 0xFEC8, 0xEC80,
    0xC800, 0xFFEC, 0xFE80, 0xE800, 0xFFE8, 0xFF00, 0xFFF0, 0xF000,
    0xF710, 0x008E, 0x7100, 0x08CE, 0x008C, 0x7310, 0x3100, 0x8CCE,
    0x088C, 0x3110, 0x6666, 0x366C, 0x17E8, 0x0FF0, 0x718E, 0x399C,
    0xAAAA, 0xF0F0, 0x5A5A, 0x33CC, 0x3C3C, 0x55AA, 0x9696, 0xA55A,
    0x73CE, 0x13C8, 0x324C, 0x3BDC, 0x6996, 0xC33C, 0x9966, 0x0660,
    0x0272, 0x04E4, 0x4E40, 0x2720, 0xC936, 0x936C, 0x39C6, 0x639C,
    0x9336, 0x9CC6, 0x817E, 0xE718, 0xCCF0, 0x0FCC, 0x7744, 0xEE22,
)  # fmt: skip
# 3-subset partitions: the subsets of texels 0..15.
_P3_ROWS = (
    "0011001102212222", "0001001122112221", "0000200122112211", "0222002200110111",
    "0000000011221122", "0011001100220022", "0022002211111111", "0011001122112211",
    "0000000011112222", "0000111111112222", "0000111122222222", "0012001200120012",
    "0112011201120112", "0122012201220122", "0011011211221222", "0011200122002220",
    "0001001101121122", "0111001120012200", "0000112211221122", "0022002200221111",
    "0111011102220222", "0001000122212221", "0000001101220122", "0000110022102210",
    "0122012200110000", "0012001211222222", "0110122112210110", "0000011012211221",
    "0022110211020022", "0110011020022222", "0011012201220011", "0000200022112221",
    "0000000211221222", "0222002200120011", "0011001200220222", "0120012001200120",
    "0000111122220000", "0120120120120120", "0120201212010120", "0011220011220011",
    "0011112222000011", "0101010122222222", "0000000021212121", "0022112200221122",
    "0022001100220011", "0220122102201221", "0101222222220101", "0000212121212121",
    "0101010101012222", "0222011102220111", "0002111200021112", "0000211221122112",
    "0222011101110222", "0002111211120002", "0110011001102222", "0000000021122112",
    "0110011022222222", "0022001100110022", "0022112211220022", "0000000000002112",
    "0002000100020001", "0222122202221222", "0101222222222222", "0111201122012220",
)
# Anchor texels: second subset of 2-subset partitions, second and third of 3-subset ones.
_A2 = (
    15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15,
    15, 2, 8, 2, 2, 8, 8, 15, 2, 8, 2, 2, 8, 8, 2, 2,
    15, 15, 6, 8, 2, 8, 15, 15, 2, 8, 2, 2, 2, 15, 15, 6,
    6, 2, 6, 8, 15, 15, 2, 2, 15, 15, 15, 15, 15, 2, 2, 15,
)  # fmt: skip
_A32 = (
    3, 3, 15, 15, 8, 3, 15, 15, 8, 8, 6, 6, 6, 5, 3, 3,
    3, 3, 8, 15, 3, 3, 6, 10, 5, 8, 8, 6, 8, 5, 15, 15,
    8, 15, 3, 5, 6, 10, 8, 15, 15, 3, 15, 5, 15, 15, 15, 15,
    3, 15, 5, 5, 5, 8, 5, 10, 5, 10, 8, 13, 15, 12, 3, 3,
)  # fmt: skip
_A33 = (
    15, 8, 8, 3, 15, 15, 3, 8, 15, 15, 15, 15, 15, 15, 15, 8,
    15, 8, 15, 3, 15, 8, 15, 8, 3, 15, 6, 10, 15, 15, 10, 8,
    15, 3, 15, 10, 10, 8, 9, 10, 6, 15, 8, 15, 3, 6, 6, 8,
    15, 3, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 3, 15, 15, 8,
)  # fmt: skip

_TEXEL = np.arange(16)
P2 = ((np.array(_P2_MASKS)[:, None] >> _TEXEL) & 1).astype(np.int64)  # (64, 16)
P3 = np.array([[int(c) for c in row] for row in _P3_ROWS], dtype=np.int64)  # (64, 16)
_ANCHOR2 = np.zeros((64, 16), dtype=bool)
_ANCHOR2[:, 0] = True
_ANCHOR2[np.arange(64), _A2] = True
_ANCHOR3 = np.zeros((64, 16), dtype=bool)
_ANCHOR3[:, 0] = True
_ANCHOR3[np.arange(64), _A32] = True
_ANCHOR3[np.arange(64), _A33] = True

# Interpolation factors for 2-, 3- and 4-bit indices (table "BPTC interpolation factors").
WEIGHTS = {
    2: np.array([0, 21, 43, 64]),
    3: np.array([0, 9, 18, 27, 37, 46, 55, 64]),
    4: np.array([0, 4, 9, 13, 17, 21, 26, 30, 34, 38, 43, 47, 51, 55, 60, 64]),
}

# BC7 modes: NS, PB, RB, ISB, CB, AB, EPB, SPB, IB, IB2 (table "Mode-dependent BPTC parameters").
_BC7_MODES = (
    (3, 4, 0, 0, 4, 0, 1, 0, 3, 0),
    (2, 6, 0, 0, 6, 0, 0, 1, 3, 0),
    (3, 6, 0, 0, 5, 0, 0, 0, 2, 0),
    (2, 6, 0, 0, 7, 0, 1, 0, 2, 0),
    (1, 0, 2, 1, 5, 6, 0, 0, 2, 3),
    (1, 0, 2, 0, 7, 8, 0, 0, 2, 2),
    (1, 0, 0, 0, 7, 7, 1, 0, 4, 0),
    (2, 6, 0, 0, 5, 5, 1, 0, 2, 0),
)


# -- bit access --------------------------------------------------------------------------------
def _bits(blocks: np.ndarray) -> np.ndarray:
    """(n, 128) array of the blocks' bits, bit k = bit k % 8 of byte k // 8."""
    return np.unpackbits(blocks, axis=1, bitorder="little").astype(np.int64)


def _field(bits: np.ndarray, start: int, count: int) -> np.ndarray:
    if count == 0:
        return np.zeros(bits.shape[0], dtype=np.int64)
    return bits[:, start : start + count] @ (np.int64(1) << np.arange(count, dtype=np.int64))


def _indices(bits: np.ndarray, start: int, width: int, anchors: np.ndarray) -> np.ndarray:
    """(n, 16) texel indices of ``width`` bits from ``start``, anchors one bit shorter."""
    counts = np.where(anchors, width - 1, width)  # (n, 16)
    offsets = start + np.cumsum(counts, axis=1) - counts
    k = np.arange(width)
    pos = np.minimum(offsets[..., None] + k, 127)
    got = np.take_along_axis(bits, pos.reshape(len(bits), -1), axis=1).reshape(pos.shape)
    got = np.where(k < counts[..., None], got, 0)
    return (got << k).sum(axis=2)


# -- BC7 ---------------------------------------------------------------------------------------
def _bc7_expand(value: np.ndarray, bits: int) -> np.ndarray:
    """Replicate the top bits of a ``bits``-wide value into the low bits of a byte."""
    return (value << (8 - bits)) | (value >> (2 * bits - 8))


def _bc7_mode(bits: np.ndarray, mode: int) -> np.ndarray:
    ns, pb, rb, isb, cb, ab, epb, spb, ib, ib2 = _BC7_MODES[mode]
    n = len(bits)
    pos = mode + 1
    partition = _field(bits, pos, pb)
    pos += pb
    rotation = _field(bits, pos, rb)
    pos += rb
    selection = _field(bits, pos, isb)
    pos += isb
    ends = 2 * ns
    colour = np.empty((n, ends, 4), dtype=np.int64)
    for channel in range(3):
        for e in range(ends):
            colour[:, e, channel] = _field(bits, pos, cb)
            pos += cb
    for e in range(ends):
        colour[:, e, 3] = _field(bits, pos, ab)
        pos += ab
    cbits, abits = cb, ab
    if epb or spb:
        pbit = np.empty((n, ends), dtype=np.int64)
        for e in range(ends):
            if epb or e % 2 == 0:
                p = _field(bits, pos, 1)
                pos += 1
            pbit[:, e] = p  # a shared p-bit serves both endpoints of its subset
        colour = (colour << 1) | pbit[..., None]
        cbits, abits = cb + 1, ab + 1
    colour[..., :3] = _bc7_expand(colour[..., :3], cbits)
    colour[..., 3] = _bc7_expand(colour[..., 3], abits) if ab else 255
    if ns == 1:
        subset = np.zeros((n, 16), dtype=np.int64)
        anchors = np.zeros((n, 16), dtype=bool)
        anchors[:, 0] = True
    elif ns == 2:
        subset, anchors = P2[partition], _ANCHOR2[partition]
    else:
        subset, anchors = P3[partition], _ANCHOR3[partition]
    primary = _indices(bits, pos, ib, anchors)
    pos += 16 * ib - ns
    if ib2:
        secondary = _indices(bits, pos, ib2, anchors)
        swap = (selection == 1)[:, None]
        cw = np.where(swap, WEIGHTS[ib2][secondary], WEIGHTS[ib][primary])
        aw = np.where(swap, WEIGHTS[ib][primary], WEIGHTS[ib2][secondary])
    else:
        cw = aw = WEIGHTS[ib][primary]
    weight = np.concatenate([np.repeat(cw[..., None], 3, axis=2), aw[..., None]], axis=2)
    rows = np.arange(n)[:, None]
    e0 = colour[rows, 2 * subset]  # (n, 16, 4)
    e1 = colour[rows, 2 * subset + 1]
    out = ((64 - weight) * e0 + weight * e1 + 32) >> 6
    if rb:
        for r in (1, 2, 3):  # table "BPTC Rotation bits": swap alpha with R, G or B
            sel = rotation == r
            if sel.any():
                part = out[sel]
                part[..., [r - 1, 3]] = part[..., [3, r - 1]]
                out[sel] = part
    return out


def decode_bc7(data: np.ndarray, width: int, height: int) -> np.ndarray:
    """Decode BC7 blocks to uint8 RGBA (height, width, 4)."""
    blocks = split(data, width, height, BLOCK_BYTES)
    texels = np.zeros((len(blocks), 16, 4), dtype=np.int64)  # reserved mode: (0, 0, 0, 0)
    low = blocks[:, 0].astype(np.int64)
    mode = np.where(low == 0, 8, np.log2(np.maximum(low & -low, 1)).astype(np.int64))
    bits = _bits(blocks)
    for m in range(8):
        sel = mode == m
        if sel.any():
            texels[sel] = _bc7_mode(bits[sel], m)
    return assemble(texels.astype(np.uint8), width, height)


# -- BC6H --------------------------------------------------------------------------------------
# Per mode: transformed endpoints, endpoint bits, delta bits (R, G, B), and the block layout
# (table "Block descriptions for BC6H block modes", LSB first; "r0:9:0" are bits 9..0 of R0,
# taken low bit first; "r0:10:11" is reversed: the first block bit goes to bit 11).
_BC6H_MODES: dict[int, tuple[bool, int, tuple[int, int, int], str]] = {
    0: (True, 10, (5, 5, 5), "m:1:0 g2:4 b2:4 b3:4 r0:9:0 g0:9:0 b0:9:0 r1:4:0 g3:4 g2:3:0 "
        "g1:4:0 b3:0 g3:3:0 b1:4:0 b3:1 b2:3:0 r2:4:0 b3:2 r3:4:0 b3:3 pb:4:0"),
    1: (True, 7, (6, 6, 6), "m:1:0 g2:5 g3:4 g3:5 r0:6:0 b3:0 b3:1 b2:4 g0:6:0 b2:5 b3:2 g2:4 "
        "b0:6:0 b3:3 b3:5 b3:4 r1:5:0 g2:3:0 g1:5:0 g3:3:0 b1:5:0 b2:3:0 r2:5:0 r3:5:0 pb:4:0"),
    2: (True, 11, (5, 4, 4), "m:4:0 r0:9:0 g0:9:0 b0:9:0 r1:4:0 r0:10 g2:3:0 g1:3:0 g0:10 "
        "b3:0 g3:3:0 b1:3:0 b0:10 b3:1 b2:3:0 r2:4:0 b3:2 r3:4:0 b3:3 pb:4:0"),
    6: (True, 11, (4, 5, 4), "m:4:0 r0:9:0 g0:9:0 b0:9:0 r1:3:0 r0:10 g3:4 g2:3:0 g1:4:0 "
        "g0:10 g3:3:0 b1:3:0 b0:10 b3:1 b2:3:0 r2:3:0 b3:0 b3:2 r3:3:0 g2:4 b3:3 pb:4:0"),
    10: (True, 11, (4, 4, 5), "m:4:0 r0:9:0 g0:9:0 b0:9:0 r1:3:0 r0:10 b2:4 g2:3:0 g1:3:0 "
         "g0:10 b3:0 g3:3:0 b1:4:0 b0:10 b2:3:0 r2:3:0 b3:1 b3:2 r3:3:0 b3:4 b3:3 pb:4:0"),
    14: (True, 9, (5, 5, 5), "m:4:0 r0:8:0 b2:4 g0:8:0 g2:4 b0:8:0 b3:4 r1:4:0 g3:4 g2:3:0 "
         "g1:4:0 b3:0 g3:3:0 b1:4:0 b3:1 b2:3:0 r2:4:0 b3:2 r3:4:0 b3:3 pb:4:0"),
    18: (True, 8, (6, 5, 5), "m:4:0 r0:7:0 g3:4 b2:4 g0:7:0 b3:2 g2:4 b0:7:0 b3:3 b3:4 "
         "r1:5:0 g2:3:0 g1:4:0 b3:0 g3:3:0 b1:4:0 b3:1 b2:3:0 r2:5:0 r3:5:0 pb:4:0"),
    22: (True, 8, (5, 6, 5), "m:4:0 r0:7:0 b3:0 b2:4 g0:7:0 g2:5 g2:4 b0:7:0 g3:5 b3:4 "
         "r1:4:0 g3:4 g2:3:0 g1:5:0 g3:3:0 b1:4:0 b3:1 b2:3:0 r2:4:0 b3:2 r3:4:0 b3:3 pb:4:0"),
    26: (True, 8, (5, 5, 6), "m:4:0 r0:7:0 b3:1 b2:4 g0:7:0 b2:5 g2:4 b0:7:0 b3:5 b3:4 "
         "r1:4:0 g3:4 g2:3:0 g1:4:0 b3:0 g3:3:0 b1:5:0 b2:3:0 r2:4:0 b3:2 r3:4:0 b3:3 pb:4:0"),
    30: (False, 6, (6, 6, 6), "m:4:0 r0:5:0 g3:4 b3:0 b3:1 b2:4 g0:5:0 g2:5 b2:5 b3:2 g2:4 "
         "b0:5:0 g3:5 b3:3 b3:5 b3:4 r1:5:0 g2:3:0 g1:5:0 g3:3:0 b1:5:0 b2:3:0 r2:5:0 "
         "r3:5:0 pb:4:0"),
    3: (False, 10, (10, 10, 10), "m:4:0 r0:9:0 g0:9:0 b0:9:0 r1:9:0 g1:9:0 b1:9:0"),
    7: (True, 11, (9, 9, 9), "m:4:0 r0:9:0 g0:9:0 b0:9:0 r1:8:0 r0:10 g1:8:0 g0:10 b1:8:0 "
        "b0:10"),
    11: (True, 12, (8, 8, 8), "m:4:0 r0:9:0 g0:9:0 b0:9:0 r1:7:0 r0:10:11 g1:7:0 g0:10:11 "
         "b1:7:0 b0:10:11"),
    15: (True, 16, (4, 4, 4), "m:4:0 r0:9:0 g0:9:0 b0:9:0 r1:3:0 r0:10:15 g1:3:0 g0:10:15 "
         "b1:3:0 b0:10:15"),
}  # fmt: skip
_BC6H_FIELDS = ("r0", "g0", "b0", "r1", "g1", "b1", "r2", "g2", "b2", "r3", "g3", "b3", "pb")


def _bc6h_layout(layout: str) -> np.ndarray:
    """(82, 13) matrix: block bit -> the power of two it adds to each field."""
    matrix = np.zeros((82, len(_BC6H_FIELDS)), dtype=np.int64)
    pos = 0
    for seg in layout.split():
        name, *ends = seg.split(":")
        a = int(ends[0])
        b = int(ends[1]) if len(ends) > 1 else a
        targets = range(b, a + 1) if a >= b else range(b, a - 1, -1)
        for bit in targets:
            if name != "m":
                matrix[pos, _BC6H_FIELDS.index(name)] = 1 << bit
            pos += 1
    return matrix


_BC6H_MATRICES = {mode: _bc6h_layout(spec[3]) for mode, spec in _BC6H_MODES.items()}


def _sign_extend(value: np.ndarray, bits: int | np.ndarray) -> np.ndarray:
    bits = np.asarray(bits, dtype=np.int64)
    top = np.int64(1) << (bits - 1)
    return (value & ((top << 1) - 1) ^ top) - top


def _bc6h_unquantize(x: np.ndarray, epb: int, signed: bool) -> np.ndarray:
    if not signed:
        if epb >= 15:
            return x
        mid = ((x << 15) + 0x4000) >> (epb - 1)
        return np.where(x == 0, 0, np.where(x == (1 << epb) - 1, 0xFFFF, mid))
    if epb >= 16:
        return x
    mag = np.abs(x)
    mid = ((mag << 15) + 0x4000) >> (epb - 1)
    unq = np.where(mag == 0, 0, np.where(mag >= (1 << (epb - 1)) - 1, 0x7FFF, mid))
    return np.where(x < 0, -unq, unq)


def _bc6h_mode(bits: np.ndarray, mode: int, signed: bool) -> np.ndarray:
    transformed, epb, delta, _ = _BC6H_MODES[mode]
    n = len(bits)
    fields = bits[:, :82] @ _BC6H_MATRICES[mode]  # (n, 13)
    two = mode in (0, 1, 2, 6, 10, 14, 18, 22, 26, 30)
    ends = 4 if two else 2
    e = fields[:, : 3 * ends].reshape(n, ends, 3)
    dbits = np.array(delta if transformed else (epb,) * 3, dtype=np.int64)
    if signed:
        e[:, 0] = _sign_extend(e[:, 0], epb)
    if signed or transformed:
        e[:, 1:] = _sign_extend(e[:, 1:], dbits)
    if transformed:  # the other endpoints are offsets from E0, wrapped at EPB bits
        e[:, 1:] = (e[:, :1] + e[:, 1:]) & ((1 << epb) - 1)
        if signed:
            e[:, 1:] = _sign_extend(e[:, 1:], epb)
    e = _bc6h_unquantize(e, epb, signed)
    if two:
        partition = fields[:, 12] & 31
        subset, anchors = P2[partition], _ANCHOR2[partition]
        index = _indices(bits, 82, 3, anchors)
        weight = WEIGHTS[3][index]
    else:
        subset = np.zeros((n, 16), dtype=np.int64)
        anchors = np.zeros((n, 16), dtype=bool)
        anchors[:, 0] = True
        weight = WEIGHTS[4][_indices(bits, 65, 4, anchors)]
    rows = np.arange(n)[:, None]
    e0, e1 = e[rows, 2 * subset], e[rows, 2 * subset + 1]  # (n, 16, 3)
    w = weight[..., None]
    i = ((64 - w) * e0 + w * e1 + 32) >> 6
    if signed:  # the final unquantization maps the integers to half-float bit patterns
        return np.where(i < 0, (((-i) * 31) >> 5) | 0x8000, (i * 31) >> 5)
    return (i * 31) >> 6


def _decode_bc6h(data: np.ndarray, width: int, height: int, signed: bool) -> np.ndarray:
    blocks = split(data, width, height, BLOCK_BYTES)
    low = blocks[:, 0].astype(np.int64)
    mode = np.where((low & 3) < 2, low & 3, low & 31)
    half = np.zeros((len(blocks), 16, 4), dtype=np.uint16)
    half[..., 3] = 0x3C00  # alpha 1.0; reserved modes decode to (0, 0, 0, 1)
    bits = _bits(blocks)
    for m in _BC6H_MODES:
        sel = mode == m
        if sel.any():
            half[sel, :, :3] = (_bc6h_mode(bits[sel], m, signed) & 0xFFFF).astype(np.uint16)
    texels = half.view(np.float16).astype(np.float32)
    return assemble(texels, width, height)


def decode_bc6h_unsigned(data: np.ndarray, width: int, height: int) -> np.ndarray:
    """Decode BC6H unsigned-float blocks to float32 RGBA (height, width, 4)."""
    return _decode_bc6h(data, width, height, signed=False)


def decode_bc6h_signed(data: np.ndarray, width: int, height: int) -> np.ndarray:
    """Decode BC6H signed-float blocks to float32 RGBA (height, width, 4)."""
    return _decode_bc6h(data, width, height, signed=True)


# -- formats (EXT_texture_compression_bptc) ----------------------------------------------------
COMPRESSED_RGBA_BPTC_UNORM_EXT = 0x8E8C
COMPRESSED_SRGB_ALPHA_BPTC_UNORM_EXT = 0x8E8D
COMPRESSED_RGB_BPTC_SIGNED_FLOAT_EXT = 0x8E8E
COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT = 0x8E8F
EXTENSION_NAME = "EXT_texture_compression_bptc"
# enum, name, sRGB, output kind, decoder: the rows ``compressed.FORMATS`` adds (16-byte 4x4).
ROWS = (
    (COMPRESSED_RGBA_BPTC_UNORM_EXT, "COMPRESSED_RGBA_BPTC_UNORM_EXT", False, "unorm8",
     decode_bc7),
    (COMPRESSED_SRGB_ALPHA_BPTC_UNORM_EXT, "COMPRESSED_SRGB_ALPHA_BPTC_UNORM_EXT", True,
     "unorm8", decode_bc7),
    (COMPRESSED_RGB_BPTC_SIGNED_FLOAT_EXT, "COMPRESSED_RGB_BPTC_SIGNED_FLOAT_EXT", False,
     "float32", decode_bc6h_signed),
    (COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT, "COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT", False,
     "float32", decode_bc6h_unsigned),
)  # fmt: skip
