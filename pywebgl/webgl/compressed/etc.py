"""ETC1, ETC2 and EAC decoding: WEBGL_compressed_texture_etc1 and WEBGL_compressed_texture_etc
(Khronos Data Format Specification 1.3, sections 20 "ETC1" and 21 "ETC2"; OpenGL ES 3.0.6
annex C.1).

Blocks are 64-bit big-endian words (bit 63 = the top bit of the first byte).  A texel's
2-bit colour selector and 3-bit EAC selector are stored column-major: texel (x, y) of a block
is number 4 x + y.  ETC1 blocks decode with the ETC2 RGB decoder: ETC2 is a superset, and the
differential-mode overflows ETC1 leaves undefined select ETC2's T, H and planar modes."""

from __future__ import annotations

import numpy as np

from pywebgl.webgl.compressed.blocks import COLUMNS, ROWS, assemble, be_bits, field, lookup, split

COMPRESSED_RGB_ETC1_WEBGL = 0x8D64
COMPRESSED_R11_EAC = 0x9270
COMPRESSED_SIGNED_R11_EAC = 0x9271
COMPRESSED_RG11_EAC = 0x9272
COMPRESSED_SIGNED_RG11_EAC = 0x9273
COMPRESSED_RGB8_ETC2 = 0x9274
COMPRESSED_SRGB8_ETC2 = 0x9275
COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2 = 0x9276
COMPRESSED_SRGB8_PUNCHTHROUGH_ALPHA1_ETC2 = 0x9277
COMPRESSED_RGBA8_ETC2_EAC = 0x9278
COMPRESSED_SRGB8_ALPHA8_ETC2_EAC = 0x9279

#: ETC1 intensity modifier tables (DFS table 20.1): (a, b) for selectors 0 -> +a, 1 -> +b,
#: 2 -> -a, 3 -> -b
ETC1_MODIFIERS = np.array(
    [[2, 8], [5, 17], [9, 29], [13, 42], [18, 60], [24, 80], [33, 106], [47, 183]]
)
#: ETC2 T and H mode distances (DFS table 21.2)
DISTANCES = np.array([3, 6, 11, 16, 23, 32, 41, 64])
#: EAC modifier tables (DFS table 21.3), [table index][selector]
EAC_MODIFIERS = np.array(
    [
        [-3, -6, -9, -15, 2, 5, 8, 14], [-3, -7, -10, -13, 2, 6, 9, 12],
        [-2, -5, -8, -13, 1, 4, 7, 12], [-2, -4, -6, -13, 1, 3, 5, 12],
        [-3, -6, -8, -12, 2, 5, 7, 11], [-3, -7, -9, -11, 2, 6, 8, 10],
        [-4, -7, -8, -11, 3, 6, 7, 10], [-3, -5, -8, -11, 2, 4, 7, 10],
        [-2, -6, -8, -10, 1, 5, 7, 9], [-2, -5, -8, -10, 1, 4, 7, 9],
        [-2, -4, -8, -10, 1, 3, 7, 9], [-2, -5, -7, -10, 1, 4, 6, 9],
        [-3, -4, -7, -10, 2, 3, 6, 9], [-1, -2, -3, -10, 0, 1, 2, 9],
        [-4, -6, -8, -9, 3, 5, 7, 8], [-3, -5, -7, -9, 2, 4, 6, 8],
    ]
)  # fmt: skip

_PIXEL = (COLUMNS * 4 + ROWS).astype(np.uint64)  # ETC's number of texel t = 4 * row + column


def _ext(v: np.ndarray, bits: int) -> np.ndarray:
    """Widen a ``bits``-bit channel to 8 bits by bit replication."""
    return (v << (8 - bits)) | (v >> (2 * bits - 8))


def _selectors(word: np.ndarray) -> np.ndarray:
    """The 2-bit colour selector of every texel (msb in bits 16..31, lsb in 0..15)."""
    w = word[:, None]
    msb = (w >> (np.uint64(16) + _PIXEL)) & np.uint64(1)
    lsb = (w >> _PIXEL) & np.uint64(1)
    return (msb * np.uint64(2) + lsb).astype(np.int64)


def _signed3(v: np.ndarray) -> np.ndarray:
    return np.where(v >= 4, v - 8, v)


def _t_mode(word: np.ndarray, sel: np.ndarray) -> np.ndarray:
    """ETC2 T mode (DFS 21.1.2): paint colours C1, C2 + d, C2, C2 - d."""
    c1 = np.stack([(field(word, 59, 2) << 2) | field(word, 56, 2), field(word, 52, 4),
                   field(word, 48, 4)], axis=1) * 17  # fmt: skip
    c2 = np.stack([field(word, 44, 4), field(word, 40, 4), field(word, 36, 4)], axis=1) * 17
    d = DISTANCES[(field(word, 34, 2) << 1) | field(word, 32, 1)][:, None]
    paint = np.stack([c1, c2 + d, c2, c2 - d], axis=1)
    return lookup(np.clip(paint, 0, 255), sel)


def _h_mode(word: np.ndarray, sel: np.ndarray) -> np.ndarray:
    """ETC2 H mode (DFS 21.1.3): paint colours C1 + d, C1 - d, C2 + d, C2 - d; the distance
    index's low bit is whether C1 >= C2 as 12-bit RGB444 values."""
    r1, g1 = field(word, 59, 4), (field(word, 56, 3) << 1) | field(word, 52, 1)
    b1 = (field(word, 51, 1) << 3) | field(word, 47, 3)
    r2, g2, b2 = field(word, 43, 4), field(word, 39, 4), field(word, 35, 4)
    order = (((r1 << 8) | (g1 << 4) | b1) >= ((r2 << 8) | (g2 << 4) | b2)).astype(np.int64)
    d = DISTANCES[(field(word, 34, 1) << 2) | (field(word, 32, 1) << 1) | order][:, None]
    c1 = np.stack([r1, g1, b1], axis=1) * 17
    c2 = np.stack([r2, g2, b2], axis=1) * 17
    paint = np.stack([c1 + d, c1 - d, c2 + d, c2 - d], axis=1)
    return lookup(np.clip(paint, 0, 255), sel)


def _planar(word: np.ndarray) -> np.ndarray:
    """ETC2 planar mode (DFS 21.1.4): colour O + x (H - O) / 4 + y (V - O) / 4, rounded."""
    o = np.stack([_ext(field(word, 57, 6), 6),
                  _ext((field(word, 56, 1) << 6) | field(word, 49, 6), 7),
                  _ext((field(word, 48, 1) << 5) | (field(word, 43, 2) << 3)
                       | field(word, 39, 3), 6)], axis=1)  # fmt: skip
    h = np.stack([_ext((field(word, 34, 5) << 1) | field(word, 32, 1), 6),
                  _ext(field(word, 25, 7), 7), _ext(field(word, 19, 6), 6)], axis=1)
    v = np.stack([_ext(field(word, 13, 6), 6), _ext(field(word, 6, 7), 7),
                  _ext(field(word, 0, 6), 6)], axis=1)  # fmt: skip
    x, y = COLUMNS[None, :, None], ROWS[None, :, None]
    o, h, v = o[:, None, :], h[:, None, :], v[:, None, :]
    return np.clip((x * (h - o) + y * (v - o) + 4 * o + 2) >> 2, 0, 255)


def etc2_rgb(word: np.ndarray, *, punch_through: bool = False) -> np.ndarray:
    """ETC2 RGB blocks (uint64 words) -> (n, 16, 4) uint8 RGBA.

    With ``punch_through`` (RGB8_PUNCHTHROUGH_ALPHA1, DFS 21.2) bit 33 is the "opaque" flag
    instead of the differential flag (every block is differential); in a non-opaque block
    selector 2 is transparent black, and in differential mode the modifiers +-a become 0."""
    n = word.shape[0]
    sel = _selectors(word)
    bit33 = field(word, 33, 1).astype(bool)
    diff = np.ones(n, dtype=bool) if punch_through else bit33
    opaque = bit33 if punch_through else np.ones(n, dtype=bool)
    flip = field(word, 32, 1).astype(bool)
    # individual mode: two RGB444 base colours; differential: RGB555 + a signed 3-bit delta
    ind1 = np.stack([field(word, 60, 4), field(word, 52, 4), field(word, 44, 4)], axis=1) * 17
    ind2 = np.stack([field(word, 56, 4), field(word, 48, 4), field(word, 40, 4)], axis=1) * 17
    d1 = np.stack([field(word, 59, 5), field(word, 51, 5), field(word, 43, 5)], axis=1)
    d2 = d1 + _signed3(
        np.stack([field(word, 56, 3), field(word, 48, 3), field(word, 40, 3)], axis=1)
    )
    overflow = (d2 < 0) | (d2 > 31)
    base1 = np.where(diff[:, None], _ext(d1, 5), ind1)
    base2 = np.where(diff[:, None], _ext(np.clip(d2, 0, 31), 5), ind2)
    # which sub-block each texel is in: the left/right halves, or top/bottom when flipped
    second = np.where(flip[:, None], ROWS[None, :] >= 2, COLUMNS[None, :] >= 2).astype(np.intp)
    base = lookup(np.stack([base1, base2], axis=1).astype(np.int16), second)
    table = lookup(np.stack([field(word, 37, 3), field(word, 34, 3)], axis=1), second)
    a = np.where(opaque[:, None], ETC1_MODIFIERS[table, 0], 0).astype(np.int16)
    b = ETC1_MODIFIERS[table, 1].astype(np.int16)
    rgb = base + np.choose(sel, [a, b, -a, -b])[:, :, None]
    np.clip(rgb, 0, 255, out=rgb)
    t_mode = diff & overflow[:, 0]
    h_mode = diff & ~overflow[:, 0] & overflow[:, 1]
    planar = diff & ~overflow[:, 0] & ~overflow[:, 1] & overflow[:, 2]
    for mode, decode in ((t_mode, _t_mode), (h_mode, _h_mode)):
        if mode.any():
            rgb[mode] = decode(word[mode], sel[mode])
    if planar.any():
        rgb[planar] = _planar(word[planar])
    out = np.empty((n, 16, 4), dtype=np.uint8)
    out[:, :, :3] = rgb
    out[:, :, 3] = 255
    if punch_through:
        clear = (~opaque & ~planar)[:, None] & (sel == 2)
        out[clear] = 0
    return out


def eac(blocks: np.ndarray, offset: int, kind: str) -> np.ndarray:
    """The EAC block at ``offset`` of each block -> (n, 16) values (DFS 21.3-21.5).

    ``kind`` "alpha8": uint8 clamp(base + modifier * multiplier); "r11": float32 of the
    11-bit clamp(8 base + 4 + modifier * 8 multiplier) / 2047 (modifier alone when the
    multiplier is 0); "signed_r11": float32 of clamp(8 base + modifier * 8 multiplier,
    -1023, 1023) / 1023 with the base two's complement and -128 read as -127."""
    word = be_bits(blocks, offset, 8)
    base = field(word, 56, 8)
    mult = field(word, 52, 4)[:, None]
    table = field(word, 48, 4)[:, None]
    shifts = np.uint64(45) - np.uint64(3) * _PIXEL
    sel = ((word[:, None] >> shifts) & np.uint64(7)).astype(np.int64)
    mod = EAC_MODIFIERS[table, sel]
    if kind == "alpha8":
        return np.clip(base[:, None] + mod * mult, 0, 255).astype(np.uint8)
    step = np.where(mult == 0, mod, mod * mult * 8)
    if kind == "r11":
        return (np.clip(base[:, None] * 8 + 4 + step, 0, 2047) / 2047.0).astype(np.float32)
    signed = np.maximum(np.where(base >= 128, base - 256, base), -127)[:, None]
    return (np.clip(signed * 8 + step, -1023, 1023) / 1023.0).astype(np.float32)


def decode_etc2_rgb(data: np.ndarray, width: int, height: int) -> np.ndarray:
    blocks = split(data, width, height, 8)
    return assemble(etc2_rgb(be_bits(blocks, 0, 8)), width, height)


def decode_etc2_punch_through(data: np.ndarray, width: int, height: int) -> np.ndarray:
    blocks = split(data, width, height, 8)
    return assemble(etc2_rgb(be_bits(blocks, 0, 8), punch_through=True), width, height)


def decode_etc2_eac(data: np.ndarray, width: int, height: int) -> np.ndarray:
    blocks = split(data, width, height, 16)
    texels = etc2_rgb(be_bits(blocks, 8, 8))
    texels[:, :, 3] = eac(blocks, 0, "alpha8")
    return assemble(texels, width, height)


def _eac11(data: np.ndarray, width: int, height: int, channels: int, kind: str) -> np.ndarray:
    blocks = split(data, width, height, 8 * channels)
    texels = np.zeros((blocks.shape[0], 16, 4), dtype=np.float32)
    for c in range(channels):  # red, then green (RG11: two R11 blocks)
        texels[:, :, c] = eac(blocks, 8 * c, kind)
    texels[:, :, 3] = 1.0
    return assemble(texels, width, height)


def decode_r11(data: np.ndarray, width: int, height: int) -> np.ndarray:
    return _eac11(data, width, height, 1, "r11")


def decode_signed_r11(data: np.ndarray, width: int, height: int) -> np.ndarray:
    return _eac11(data, width, height, 1, "signed_r11")


def decode_rg11(data: np.ndarray, width: int, height: int) -> np.ndarray:
    return _eac11(data, width, height, 2, "r11")


def decode_signed_rg11(data: np.ndarray, width: int, height: int) -> np.ndarray:
    return _eac11(data, width, height, 2, "signed_r11")
