"""Known-answer blocks for every mode of every S3TC, RGTC, ETC1 and ETC2/EAC format.

Each block is built field by field from the Khronos Data Format Specification 1.3 layouts
(sections 18-21) and its texels are the values the spec's formulas give, worked out by hand
in the comments (not by running the decoder's own arithmetic).  Where the spec leaves the
rounding of interpolated S3TC/RGTC values open, the values are truncated, as Chromium's
decoder (ANGLE on SwiftShader) truncates them."""

from __future__ import annotations

import struct

import numpy as np
import pytest

from pywebgl.webgl import compressed as C
from pywebgl.webgl.compressed import etc, rgtc, s3tc


def decode(fmt: int, data: bytes, width: int = 4, height: int = 4) -> np.ndarray:
    return C.decode(fmt, np.frombuffer(data, dtype=np.uint8), width, height)


# -- S3TC --------------------------------------------------------------------------------------
def bc1(c0: int, c1: int, sel: list[int]) -> bytes:
    """A BC1 colour block: two RGB565 endpoints, then selector t in bits 2t..2t+1."""
    return struct.pack("<HHI", c0, c1, sum(s << (2 * t) for t, s in enumerate(sel)))


def rgb565(r: int, g: int, b: int) -> int:
    return (r << 11) | (g << 5) | b


# (16, 32, 8) widens to (132, 130, 66); (1, 1, 1) to (8, 4, 8)
BRIGHT, DARK = rgb565(16, 32, 8), rgb565(1, 1, 1)
SEL = [0, 1, 2, 3, 3, 2, 1, 0, 0, 0, 0, 0, 1, 1, 1, 1]


def test_bc1_four_colour_mode_interpolates_thirds():
    # c0 > c1: colour 2 = (2 c0 + c1) / 3 = (90.7, 88, 46.7), colour 3 = (c0 + 2 c1) / 3 =
    # (49.3, 46, 27.3), truncated
    palette = [(132, 130, 66), (8, 4, 8), (90, 88, 46), (49, 46, 27)]
    for fmt in (s3tc.COMPRESSED_RGB_S3TC_DXT1_EXT, s3tc.COMPRESSED_RGBA_S3TC_DXT1_EXT):
        out = decode(fmt, bc1(BRIGHT, DARK, SEL)).reshape(16, 4)
        assert out.tolist() == [[*palette[s], 255] for s in SEL]


@pytest.mark.parametrize("c0, c1", [(DARK, BRIGHT), (BRIGHT, BRIGHT)])
def test_bc1_three_colour_mode_black_is_transparent_only_in_rgba(c0, c1):
    e0 = (8, 4, 8) if c0 == DARK else (132, 130, 66)
    mid = (70, 67, 37) if c0 == DARK else (132, 130, 66)  # (c0 + c1) / 2
    palette = [e0, (132, 130, 66), mid, (0, 0, 0)]
    rgb = decode(s3tc.COMPRESSED_RGB_S3TC_DXT1_EXT, bc1(c0, c1, SEL)).reshape(16, 4)
    rgba = decode(s3tc.COMPRESSED_RGBA_S3TC_DXT1_EXT, bc1(c0, c1, SEL)).reshape(16, 4)
    assert rgb.tolist() == [[*palette[s], 255] for s in SEL]
    assert rgba.tolist() == [[*palette[s], 0 if s == 3 else 255] for s in SEL]


def test_bc1_endpoints_widen_by_bit_replication():
    out = decode(s3tc.COMPRESSED_RGB_S3TC_DXT1_EXT, bc1(0xFFFF, 0x0000, [0] * 8 + [1] * 8))
    assert out[0, 0].tolist() == [255, 255, 255, 255]
    assert out[3, 3].tolist() == [0, 0, 0, 255]


def test_bc2_explicit_alpha_and_four_colour_block():
    alpha = struct.pack("<Q", sum(t << (4 * t) for t in range(16)))  # texel t: alpha t * 17
    # DARK <= BRIGHT would be BC1's three-colour mode; BC2 always has four colours
    out = decode(s3tc.COMPRESSED_RGBA_S3TC_DXT3_EXT, alpha + bc1(DARK, BRIGHT, SEL))
    palette = [(8, 4, 8), (132, 130, 66), (49, 46, 27), (90, 88, 46)]
    assert out.reshape(16, 4).tolist() == [[*palette[s], 17 * t] for t, s in enumerate(SEL)]


def bc3_alpha(a0: int, a1: int, sel: list[int]) -> bytes:
    """A BC3 alpha / BC4 block: two endpoints, then selector t in bits 3t..3t+2."""
    bits = sum(s << (3 * t) for t, s in enumerate(sel))
    return bytes([a0, a1]) + bits.to_bytes(6, "little")


RAMP = [t % 8 for t in range(16)]


def test_bc3_alpha_eight_value_mode():
    # a0 = 200 > a1 = 10: ((8 - k) a0 + (k - 1) a1) / 7 truncated: 172.9, 145.7, 118.6, 91.4,
    # 64.3, 37.1
    values = [200, 10, 172, 145, 118, 91, 64, 37]
    out = decode(s3tc.COMPRESSED_RGBA_S3TC_DXT5_EXT,
                 bc3_alpha(200, 10, RAMP) + bc1(BRIGHT, DARK, [0] * 16))  # fmt: skip
    assert out[..., 3].reshape(16).tolist() == [values[s] for s in RAMP]
    assert out[..., :3].reshape(16, 3).tolist() == [[132, 130, 66]] * 16


def test_bc3_alpha_six_value_mode_has_zero_and_one():
    # a0 = 11 <= a1 = 200: ((6 - k) a0 + (k - 1) a1) / 5 truncated: 48.8, 86.6, 124.4, 162.2
    values = [11, 200, 48, 86, 124, 162, 0, 255]
    out = decode(s3tc.COMPRESSED_RGBA_S3TC_DXT5_EXT,
                 bc3_alpha(11, 200, RAMP) + bc1(DARK, BRIGHT, [2] * 16))  # fmt: skip
    assert out[..., 3].reshape(16).tolist() == [values[s] for s in RAMP]
    assert out[0, 0, :3].tolist() == [49, 46, 27]  # four-colour mode although c0 <= c1


def test_srgb_s3tc_formats_keep_the_encoded_bytes():
    block = bc1(DARK, BRIGHT, SEL)
    for lin, srgb in ((s3tc.COMPRESSED_RGB_S3TC_DXT1_EXT, s3tc.COMPRESSED_SRGB_S3TC_DXT1_EXT),
                      (s3tc.COMPRESSED_RGBA_S3TC_DXT1_EXT,
                       s3tc.COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT)):  # fmt: skip
        assert np.array_equal(decode(lin, block), decode(srgb, block))
        assert C.FORMATS[srgb].srgb and not C.FORMATS[lin].srgb
    b16 = bc3_alpha(200, 10, RAMP) + block
    assert np.array_equal(decode(s3tc.COMPRESSED_RGBA_S3TC_DXT5_EXT, b16),
                          decode(s3tc.COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT, b16))  # fmt: skip
    assert np.array_equal(decode(s3tc.COMPRESSED_RGBA_S3TC_DXT3_EXT, b16),
                          decode(s3tc.COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT, b16))  # fmt: skip


# -- RGTC --------------------------------------------------------------------------------------
def test_bc4_unsigned_is_red_only():
    out = decode(rgtc.COMPRESSED_RED_RGTC1_EXT, bc3_alpha(11, 200, RAMP))
    values = [11, 200, 48, 86, 124, 162, 0, 255]
    assert out.dtype == np.uint8
    assert out.reshape(16, 4).tolist() == [[values[s], 0, 0, 255] for s in RAMP]


def test_bc5_unsigned_is_red_then_green():
    out = decode(rgtc.COMPRESSED_RED_GREEN_RGTC2_EXT,
                 bc3_alpha(200, 10, RAMP) + bc3_alpha(11, 200, RAMP[::-1]))  # fmt: skip
    red = [200, 10, 172, 145, 118, 91, 64, 37]
    green = [11, 200, 48, 86, 124, 162, 0, 255]
    assert out.reshape(16, 4).tolist() == [
        [red[r], green[g], 0, 255] for r, g in zip(RAMP, RAMP[::-1], strict=True)
    ]


def test_bc4_signed_eight_value_mode():
    # r0 = 127 > r1 = -127: endpoints 1 and -1; between them 127 (9 - 2k) / 7 = 90.7, 54.4,
    # 18.1, -18.1, -54.4, -90.7, truncated towards zero, over 127
    out = decode(rgtc.COMPRESSED_SIGNED_RED_RGTC1_EXT, bc3_alpha(0x7F, 0x81, RAMP))
    values = [1.0, -1.0, 90 / 127, 54 / 127, 18 / 127, -18 / 127, -54 / 127, -90 / 127]
    assert out.dtype == np.float32
    assert out[..., 0].reshape(16).tolist() == [np.float32(values[s]) for s in RAMP]
    assert (out[..., 1:3] == 0).all() and (out[..., 3] == 1).all()


def test_bc4_signed_six_value_mode_and_minus_128():
    # r0 = -128 <= r1 = 127: the endpoint -128 is -1.0, but between them -77, -26, 25, 76
    # (((6 - k) (-128) + (k - 1) 127) / 5, truncated towards zero) over 127, then -1 and +1
    out = decode(rgtc.COMPRESSED_SIGNED_RED_RGTC1_EXT, bc3_alpha(0x80, 0x7F, RAMP))
    values = [-1.0, 1.0, -77 / 127, -26 / 127, 25 / 127, 76 / 127, -1.0, 1.0]
    assert out[..., 0].reshape(16).tolist() == [np.float32(values[s]) for s in RAMP]


def test_bc5_signed_two_channels():
    out = decode(rgtc.COMPRESSED_SIGNED_RED_GREEN_RGTC2_EXT,
                 bc3_alpha(0x7F, 0x81, [0] * 16) + bc3_alpha(0x80, 0x7F, [3] * 16))  # fmt: skip
    assert out.reshape(16, 4).tolist() == [[1.0, np.float32(-26 / 127), 0.0, 1.0]] * 16


# -- ETC1 / ETC2 -------------------------------------------------------------------------------
def word(*fields: tuple[int, int, int]) -> int:
    """(lsb, bits, value) fields -> a 64-bit block word."""
    out = 0
    for lsb, bits, value in fields:
        assert 0 <= value < (1 << bits)
        out |= value << lsb
    return out


def selectors(grid: list[list[int]]) -> int:
    """grid[y][x] 2-bit selectors -> the low 32 bits (texel 4x + y: msb at 16 + j, lsb at j)."""
    out = 0
    for y in range(4):
        for x in range(4):
            j, s = 4 * x + y, grid[y][x]
            out |= ((s >> 1) << (16 + j)) | ((s & 1) << j)
    return out


def block(w: int) -> bytes:
    return w.to_bytes(8, "big")


GRID = [[0, 1, 0, 1], [2, 3, 2, 3], [0, 1, 0, 1], [2, 3, 2, 3]]


def individual(flip: int) -> bytes:
    # R1 8 -> 136, R2 2 -> 34, G1 4 -> 68, G2 12 -> 204, B1 0, B2 15 -> 255;
    # table 3 (13, 42) for sub-block 1, table 0 (2, 8) for sub-block 2
    return block(word((60, 4, 8), (56, 4, 2), (52, 4, 4), (48, 4, 12), (44, 4, 0),
                      (40, 4, 15), (37, 3, 3), (34, 3, 0), (33, 1, 0), (32, 1, flip))
                 | selectors(GRID))  # fmt: skip


SUB1 = {0: (149, 81, 13), 1: (178, 110, 42), 2: (123, 55, 0), 3: (94, 26, 0)}  # (136,68,0)+-
SUB2 = {0: (36, 206, 255), 1: (42, 212, 255), 2: (32, 202, 253), 3: (26, 196, 247)}


@pytest.mark.parametrize("fmt", [etc.COMPRESSED_RGB_ETC1_WEBGL, etc.COMPRESSED_RGB8_ETC2,
                                 etc.COMPRESSED_SRGB8_ETC2])  # fmt: skip
def test_etc_individual_mode_side_by_side_and_flipped(fmt):
    side = decode(fmt, individual(0))
    for y in range(4):
        for x in range(4):
            want = (SUB1 if x < 2 else SUB2)[GRID[y][x]]
            assert side[y, x].tolist() == [*want, 255], (x, y)
    flipped = decode(fmt, individual(1))
    for y in range(4):
        for x in range(4):
            want = (SUB1 if y < 2 else SUB2)[GRID[y][x]]
            assert flipped[y, x].tolist() == [*want, 255], (x, y)


def differential(bit33: int) -> bytes:
    # R1' 20 -> 165, dR -3 -> 17 -> 140; G1' 5 -> 41, dG +3 -> 8 -> 66; B1' 31 -> 255, dB 0;
    # table 7 (47, 183) for sub-block 1, table 1 (5, 17) for sub-block 2
    return block(word((59, 5, 20), (56, 3, 0b101), (51, 5, 5), (48, 3, 3), (43, 5, 31),
                      (40, 3, 0), (37, 3, 7), (34, 3, 1), (33, 1, bit33), (32, 1, 0))
                 | selectors(GRID))  # fmt: skip


DIFF1 = {0: (212, 88, 255), 1: (255, 224, 255), 2: (118, 0, 208), 3: (0, 0, 72)}
DIFF2 = {0: (145, 71, 255), 1: (157, 83, 255), 2: (135, 61, 250), 3: (123, 49, 238)}


def test_etc_differential_mode():
    out = decode(etc.COMPRESSED_RGB8_ETC2, differential(1))
    for y in range(4):
        for x in range(4):
            want = (DIFF1 if x < 2 else DIFF2)[GRID[y][x]]
            assert out[y, x].tolist() == [*want, 255], (x, y)


# T mode: R1' = 0b00010 with dR = 0b101 (-3) overflows red.  R1 = 0b10:0b01 = 9 -> 153,
# G1 3 -> 51, B1 12 -> 204; C2 = (5, 10, 0) -> (85, 170, 0); distance index 0b10:1 = 5 -> 32
T_BLOCK = word((61, 3, 0), (59, 2, 0b10), (58, 1, 1), (56, 2, 0b01), (52, 4, 3), (48, 4, 12),
               (44, 4, 5), (40, 4, 10), (36, 4, 0), (34, 2, 0b10), (33, 1, 1), (32, 1, 1))
T_PAINT = [(153, 51, 204), (117, 202, 32), (85, 170, 0), (53, 138, 0)]
# H mode: red R1' 0b00101 + dR 0b011 fits; green G1' 0b00001 + dG 0b100 (-4) overflows.
# C1 = (5, 0b011:0, 0b1:0b001) = (5, 6, 9) -> (85, 102, 153); C2 = (12, 3, 0) -> (204, 51, 0);
# C1 < C2 as 12-bit values, so the distance index is 1:1:0 = 6 -> 41
H_BLOCK = word((63, 1, 0), (59, 4, 5), (56, 3, 0b011), (53, 3, 0), (52, 1, 0), (51, 1, 1),
               (50, 1, 1), (47, 3, 0b001), (43, 4, 12), (39, 4, 3), (35, 4, 0), (34, 1, 1),
               (33, 1, 1), (32, 1, 1))  # fmt: skip
H_PAINT = [(126, 143, 194), (44, 61, 112), (245, 92, 41), (163, 10, 0)]
# planar: red and green fit, blue B1' 0b00001 + dB 0b101 (-3) overflows.  O = (32, 16, 42)
# -> (130, 32, 170), H = (63, 0, 42) -> (255, 0, 170), V = (0, 127, 42) -> (0, 255, 170)
P_BLOCK = word((63, 1, 0), (57, 6, 0b100000), (56, 1, 0), (55, 1, 0), (49, 6, 0b010000),
               (48, 1, 1), (45, 3, 0), (43, 2, 0b01), (42, 1, 1), (39, 3, 0b010),
               (34, 5, 0b11111), (33, 1, 1), (32, 1, 1), (25, 7, 0), (19, 6, 42), (13, 6, 0),
               (6, 7, 127), (0, 6, 42))  # fmt: skip
# (x, y) -> clamp((x (H - O) + y (V - O) + 4 O + 2) >> 2)
P_TEXELS = {(0, 0): (130, 32, 170), (3, 0): (224, 8, 170), (0, 3): (33, 199, 170),
            (3, 3): (126, 175, 170), (1, 2): (96, 136, 170)}  # fmt: skip


def test_etc2_t_mode():
    out = decode(etc.COMPRESSED_RGB8_ETC2, block(T_BLOCK | selectors(GRID)))
    for y in range(4):
        for x in range(4):
            assert out[y, x].tolist() == [*T_PAINT[GRID[y][x]], 255]


def test_etc2_h_mode():
    out = decode(etc.COMPRESSED_RGB8_ETC2, block(H_BLOCK | selectors(GRID)))
    for y in range(4):
        for x in range(4):
            assert out[y, x].tolist() == [*H_PAINT[GRID[y][x]], 255]


def test_etc2_planar_mode():
    out = decode(etc.COMPRESSED_RGB8_ETC2, block(P_BLOCK))
    for (x, y), rgb in P_TEXELS.items():
        assert out[y, x].tolist() == [*rgb, 255]


def test_etc1_decodes_etc2_modes_like_rgb8():
    for w in (T_BLOCK | selectors(GRID), H_BLOCK, P_BLOCK):
        assert np.array_equal(decode(etc.COMPRESSED_RGB_ETC1_WEBGL, block(w)),
                              decode(etc.COMPRESSED_RGB8_ETC2, block(w)))  # fmt: skip


PUNCH = (etc.COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2,
         etc.COMPRESSED_SRGB8_PUNCHTHROUGH_ALPHA1_ETC2)


@pytest.mark.parametrize("fmt", PUNCH)
def test_punch_through_opaque_block_is_differential(fmt):
    out = decode(fmt, differential(1))
    for y in range(4):
        for x in range(4):
            assert out[y, x].tolist() == [*(DIFF1 if x < 2 else DIFF2)[GRID[y][x]], 255]


@pytest.mark.parametrize("fmt", PUNCH)
def test_punch_through_transparent_block(fmt):
    # bit 33 = 0: still differential (no individual mode); selector 0 is the base colour
    # itself, 1 and 3 are +-b, 2 is transparent black
    out = decode(fmt, differential(0))
    base = {True: (165, 41, 255), False: (140, 66, 255)}
    b = {True: 183, False: 17}
    for y in range(4):
        for x in range(4):
            s, first = GRID[y][x], x < 2
            if s == 2:
                want = [0, 0, 0, 0]
            else:
                m = {0: 0, 1: b[first], 3: -b[first]}[s]
                want = [*(min(max(c + m, 0), 255) for c in base[first]), 255]
            assert out[y, x].tolist() == want, (x, y)


@pytest.mark.parametrize("fmt", PUNCH)
def test_punch_through_t_h_and_planar_modes(fmt):
    t = decode(fmt, block((T_BLOCK & ~(1 << 33)) | selectors(GRID)))
    h = decode(fmt, block((H_BLOCK & ~(1 << 33)) | selectors(GRID)))
    for y in range(4):
        for x in range(4):
            s = GRID[y][x]
            assert t[y, x].tolist() == ([0, 0, 0, 0] if s == 2 else [*T_PAINT[s], 255])
            assert h[y, x].tolist() == ([0, 0, 0, 0] if s == 2 else [*H_PAINT[s], 255])
    planar = decode(fmt, block(P_BLOCK & ~(1 << 33)))  # planar blocks are always opaque
    for (x, y), rgb in P_TEXELS.items():
        assert planar[y, x].tolist() == [*rgb, 255]


# -- EAC -----------------------------------------------------------------------------------------
def eac(base: int, mult: int, table: int, grid: list[list[int]]) -> bytes:
    """An EAC block: base, multiplier, table, then texel 4x + y's selector at bits 45 - 3j."""
    w = word((56, 8, base), (52, 4, mult), (48, 4, table))
    for y in range(4):
        for x in range(4):
            w |= grid[y][x] << (45 - 3 * (4 * x + y))
    return block(w)


EGRID = [[0, 1, 2, 3], [4, 5, 6, 7], [7, 6, 5, 4], [3, 2, 1, 0]]


@pytest.mark.parametrize("fmt", [etc.COMPRESSED_RGBA8_ETC2_EAC,
                                 etc.COMPRESSED_SRGB8_ALPHA8_ETC2_EAC])  # fmt: skip
def test_eac_alpha_with_etc2_colour(fmt):
    # table 13 = (-1, -2, -3, -10, 0, 1, 2, 9), times 3, plus 100
    values = [97, 94, 91, 70, 100, 103, 106, 127]
    out = decode(fmt, eac(100, 3, 13, EGRID) + individual(0))
    for y in range(4):
        for x in range(4):
            assert out[y, x, 3] == values[EGRID[y][x]], (x, y)
            assert out[y, x, :3].tolist() == list((SUB1 if x < 2 else SUB2)[GRID[y][x]])


def test_eac_alpha_clamps():
    # table 0 = (-3, -6, -9, -15, 2, 5, 8, 14) times 15 plus 250: -15 -> 25, +14 -> 460 -> 255
    out = decode(etc.COMPRESSED_RGBA8_ETC2_EAC, eac(250, 15, 0, EGRID) + individual(0))
    assert out[0, 3, 3] == 25 and out[1, 3, 3] == 255


def test_r11_unsigned():
    # 8 * 100 + 4 + modifier * 2 * 8 over 2047
    values = [788, 772, 756, 644, 804, 820, 836, 948]
    out = decode(etc.COMPRESSED_R11_EAC, eac(100, 2, 13, EGRID))
    assert out.dtype == np.float32
    for y in range(4):
        for x in range(4):
            assert out[y, x].tolist() == [np.float32(values[EGRID[y][x]] / 2047), 0, 0, 1]


def test_r11_multiplier_zero_adds_the_bare_modifier_and_clamps():
    out = decode(etc.COMPRESSED_R11_EAC, eac(100, 0, 13, EGRID))
    assert out[0, 3, 0] == np.float32(794 / 2047) and out[1, 3, 0] == np.float32(813 / 2047)
    hi = decode(etc.COMPRESSED_R11_EAC, eac(255, 15, 0, EGRID))
    lo = decode(etc.COMPRESSED_R11_EAC, eac(0, 15, 0, EGRID))
    assert hi[1, 3, 0] == 1.0 and lo[0, 3, 0] == 0.0


def test_signed_r11():
    # base -128 reads as -127: -1016 - 15 * 8 = -1136 clamps to -1023; -1016 + 14 * 8 = -904
    out = decode(etc.COMPRESSED_SIGNED_R11_EAC, eac(0x80, 1, 0, EGRID))
    assert out[0, 3, 0] == -1.0 and out[1, 3, 0] == np.float32(-904 / 1023)
    # multiplier 0: 8 * 50 + 9 = 409
    zero = decode(etc.COMPRESSED_SIGNED_R11_EAC, eac(50, 0, 13, EGRID))
    assert zero[1, 3].tolist() == [np.float32(409 / 1023), 0, 0, 1]


def test_rg11_unsigned_and_signed_take_red_then_green():
    out = decode(etc.COMPRESSED_RG11_EAC, eac(100, 2, 13, EGRID) + eac(255, 15, 0, EGRID))
    # green: 8 * 255 + 4 - 3 * 15 * 8 = 1684
    assert out[0, 0].tolist() == [np.float32(788 / 2047), np.float32(1684 / 2047), 0, 1]
    signed = decode(etc.COMPRESSED_SIGNED_RG11_EAC,
                    eac(50, 0, 13, EGRID) + eac(0x80, 1, 0, EGRID))  # fmt: skip
    assert signed[1, 3].tolist() == [np.float32(409 / 1023), np.float32(-904 / 1023), 0, 1]


# -- block layout -----------------------------------------------------------------------------
def test_blocks_are_stored_row_by_row_and_edges_cropped():
    red, green, blue, white = (rgb565(31, 0, 0), rgb565(0, 63, 0), rgb565(0, 0, 31), 0xFFFF)
    data = b"".join(bc1(c, 0, [0] * 16) for c in (red, green, blue, white))
    img = decode(s3tc.COMPRESSED_RGB_S3TC_DXT1_EXT, data, 6, 5)  # 2 x 2 blocks, cropped
    assert img.shape == (5, 6, 4)
    assert img[0, 0, :3].tolist() == [255, 0, 0] and img[0, 5, :3].tolist() == [0, 255, 0]
    assert img[4, 0, :3].tolist() == [0, 0, 255] and img[4, 5, :3].tolist() == [255, 255, 255]


def test_every_format_decodes_any_bytes_to_its_kind():
    rng = np.random.default_rng(12)
    for enum, fmt in C.FORMATS.items():
        data = rng.integers(0, 256, C.byte_length(fmt, 9, 6), dtype=np.uint8)
        out = C.decode(enum, data, 9, 6)
        assert out.shape == (6, 9, 4), fmt.name
        assert out.dtype == (np.float32 if fmt.kind == "float32" else np.uint8), fmt.name
        if fmt.kind == "float32":  # normalized, but BC6H holds half floats (HDR)
            bound = 65504 if "BPTC" in fmt.name else 1
            assert np.isfinite(out).all() and (np.abs(out) <= bound).all(), fmt.name
        assert C.decode(enum, data[:0], 0, 0).shape == (0, 0, 4)


def test_byte_lengths_count_whole_blocks():
    f8 = C.FORMATS[s3tc.COMPRESSED_RGB_S3TC_DXT1_EXT]
    f16 = C.FORMATS[etc.COMPRESSED_RGBA8_ETC2_EAC]
    assert C.byte_length(f8, 4, 4) == 8 and C.byte_length(f8, 5, 4) == 16
    assert C.byte_length(f16, 1, 1) == 16 and C.byte_length(f16, 9, 9) == 9 * 16
    assert C.byte_length(f8, 0, 0) == 0
