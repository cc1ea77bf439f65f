"""WEBGL_compressed_texture_astc: ASTC LDR blocks built bit by bit from the Khronos Data
Format Specification ("ASTC Compressed Texture Image Formats") with their texels computed
from the spec's formulas (void extent, block modes, trits and quints, dual plane, partitions,
error colour), the extension's API rules, and an ASTC texture drawn."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl import Canvas
from pywebgl.webgl.compressed import astc

MAGENTA = [255, 0, 255, 255]


class Block:
    """A 128-bit block: config fields written upwards from bit 0, weights downwards from 127."""

    def __init__(self) -> None:
        self.value = 0
        self.pos = 0
        self.down = 0

    def put(self, value: int, count: int) -> Block:
        assert 0 <= value < (1 << count)
        self.value |= value << self.pos
        self.pos += count
        return self

    def at(self, pos: int, value: int, count: int) -> Block:
        self.value |= value << pos
        return self

    def weights(self, value: int, count: int) -> Block:
        """``count`` bits of the weight stream: stream bit n is block bit 127 - n."""
        for k in range(count):
            if (value >> k) & 1:
                self.value |= 1 << (127 - self.down - k)
        self.down += count
        return self

    def data(self) -> np.ndarray:
        return np.frombuffer(self.value.to_bytes(16, "little"), dtype=np.uint8).copy()


def unorm16_to_8(c: int) -> int:
    return (c * 255 + 32767) // 65535


def lerp16(c0: int, c1: int, w: int) -> int:
    return (c0 * (64 - w) + c1 * w + 32) >> 6


def decode44(block: Block, srgb: bool = False) -> np.ndarray:
    return astc.decode(block.data(), 4, 4, 4, 4, srgb).reshape(16, 4)


# 4x4 weight grid, weight range 0..3 (2 bits): bits[1:0]=10, rho=4, W=0+4, H=2+2.
MODE_4X4_2BIT = (2 << 5) | 0b10
# the same grid with weight range 0..2 (trits, rho=3) and 0..4 (quints, rho=5)
MODE_4X4_TRIT = (2 << 5) | (1 << 4) | 0b01
MODE_4X4_QUINT = (2 << 5) | (1 << 4) | 0b10


def luminance_block(mode: int, v0: int, v1: int) -> Block:
    """Single partition, CEM 0 (luminance direct), two 8-bit colour values."""
    return Block().put(mode, 11).put(0, 2).put(0, 4).put(v0, 8).put(v1, 8)


# -- void extent -------------------------------------------------------------------------------
def void_extent(rgba16: tuple[int, int, int, int], hdr: int = 0, coords=(0x1FFF,) * 4) -> Block:
    b = Block().put(0x1FC, 9).put(hdr, 1).put(0b11, 2)
    for c in coords:
        b.put(c, 13)
    for c in rgba16:
        b.put(c, 16)
    return b


def test_void_extent_is_one_colour_rounded_or_top_bits_for_srgb():
    colour = (0x1234, 0xFFFF, 0x0080, 0x8000)
    lin, srgb = decode44(void_extent(colour)), decode44(void_extent(colour), srgb=True)
    assert (lin == [unorm16_to_8(c) for c in colour]).all()
    assert (srgb == [c >> 8 for c in colour]).all()


def test_void_extent_hdr_flag_or_bad_extent_is_the_error_colour():
    assert (decode44(void_extent((0, 0, 0, 0), hdr=1)) == MAGENTA).all()
    bad = void_extent((0, 0, 0, 0), coords=(5, 4, 0, 10))  # min s >= max s
    assert (decode44(bad) == MAGENTA).all()
    fine = void_extent((0, 0, 0, 0xFFFF), coords=(4, 5, 0, 10))
    assert (decode44(fine) == [0, 0, 0, 255]).all()


# -- block modes and weights -------------------------------------------------------------------
def test_direct_weights_interpolate_luminance_endpoints():
    w = [i % 4 for i in range(16)]
    b = luminance_block(MODE_4X4_2BIT, 0, 255)
    for v in w:
        b.weights(v, 2)
    out = decode44(b)
    unq = [0, 21, 43, 64]  # 2-bit weights replicated to 6 bits (0, 21, 42, 63), > 32 plus one
    for i in range(16):
        level = unorm16_to_8(lerp16(0, 255 * 257, unq[w[i]]))
        assert list(out[i]) == [level, level, level, 255], i


def test_trit_weights_decode_five_trits_from_eight_bits():
    # trits (1, 2, 0, 0, 0): C = 01001 (t0 = {C1, C0&~C1} = 1, t1 = C[3:2] = 2), T = 9
    b = luminance_block(MODE_4X4_TRIT, 0, 255).weights(9, 8)
    out = decode44(b)
    want = {0: 32, 1: 64}  # the 0..2 weight table: 0, 32, 63 (+1 above 32)
    for i in range(16):
        level = unorm16_to_8(lerp16(0, 65535, want.get(i, 0)))
        assert out[i, 0] == level, i


def test_quint_weights_decode_three_quints_from_seven_bits():
    # quints (3, 4, 1): C = 11101 (C[2:0] = 101: q1 = 4, q0 = C[4:3] = 3), Q[6:5] = 01
    b = luminance_block(MODE_4X4_QUINT, 0, 255).weights(0b0111101, 7)
    out = decode44(b)
    want = {0: 48, 1: 64, 2: 16}  # the 0..4 weight table: 0, 16, 32, 47, 63 (+1 above 32)
    for i in range(16):
        assert out[i, 0] == unorm16_to_8(lerp16(0, 65535, want.get(i, 0))), i


def test_smaller_weight_grid_is_infilled_bilinearly():
    # 2x2 grid: bits[1:0]=10, sel 00 would be W>=4: use sel 11 with bit8=1: W = bit7 + 2,
    # H = bits[6:5] + 2 -> 2x2 with bits 8..5 = 1000; rho=7 (3-bit weights): bit4=1, bits[1:0]=11
    mode = (1 << 8) | (0b11 << 2) | (1 << 4) | 0b11
    grid = [0, 7, 7, 0]  # 3-bit weights -> 0, 63 -> 0, 64
    b = Block().put(mode, 11).put(0, 2).put(0, 4).put(0, 8).put(255, 8)
    for v in grid:
        b.weights(v, 3)
    b.weights(0, 12)  # pad: the weight ISE is 12 bits, under the 24-bit minimum -> illegal
    assert (decode44(b) == MAGENTA).all()
    # a 3x3 grid of 3-bit weights (27 bits) is legal: sel 11, bit8=1, W = 1 + 2, H = 1 + 2
    mode = (1 << 8) | (1 << 7) | (1 << 5) | (0b11 << 2) | (1 << 4) | 0b11
    grid = [0, 7, 0, 7, 0, 7, 0, 7, 0]
    b = Block().put(mode, 11).put(0, 2).put(0, 4).put(0, 8).put(255, 8)
    for v in grid:
        b.weights(v, 3)
    out = decode44(b).reshape(4, 4, 4)[..., 0]
    ds = (1024 + 2) // 3
    for t in range(4):
        for s in range(4):
            gs, gt = (ds * s * 2 + 32) >> 6, (ds * t * 2 + 32) >> 6
            js, fs, jt, ft = gs >> 4, gs & 15, gt >> 4, gt & 15
            p = [64 if grid[min(j, 8)] else 0 for j in
                 (js + 3 * jt, js + 1 + 3 * jt, js + 3 * (jt + 1), js + 1 + 3 * (jt + 1))]  # fmt: skip
            w11 = (fs * ft + 8) >> 4
            f = [16 - fs - ft + w11, fs - w11, ft - w11, w11]
            i = (sum(a * b for a, b in zip(p, f, strict=True)) + 8) >> 4
            assert out[t, s] == unorm16_to_8(lerp16(0, 65535, i)), (s, t)


def test_dual_plane_gives_the_selected_channel_its_own_weights():
    mode = MODE_4X4_2BIT | (1 << 10)  # 32 weights of 2 bits; CCS just below them
    b = luminance_block(mode, 0, 255)
    for i in range(16):
        b.weights(3 if i % 2 else 0, 2).weights(0 if i % 2 else 3, 2)  # plane 0, plane 1
    b.at(128 - 64 - 2, 0, 2)  # CCS 0: red takes plane 1
    out = decode44(b)
    for i in range(16):
        p0, p1 = (255, 0) if i % 2 else (0, 255)
        assert list(out[i]) == [p1, p0, p0, 255], i


# -- partitions and endpoint modes -------------------------------------------------------------
def hash52(p: int) -> int:
    m = 0xFFFFFFFF
    p ^= p >> 15
    p = (p - (p << 17)) & m
    p = (p + (p << 7)) & m
    p = (p + (p << 4)) & m
    p ^= p >> 5
    p = (p + (p << 16)) & m
    p ^= p >> 7
    p ^= p >> 3
    p = (p ^ (p << 6)) & m
    p ^= p >> 17
    return p


def select_partition(seed: int, x: int, y: int, count: int, small: bool) -> int:
    """The spec's select_partition for 2D (z = 0), transcribed with Python integers."""
    if small:
        x, y = x << 1, y << 1
    seed += (count - 1) * 1024
    r = hash52(seed)
    s = [(r >> k) & 0xF for k in (0, 4, 8, 12, 16, 20, 24, 28)]
    s += [(r >> 18) & 0xF, (r >> 22) & 0xF, (r >> 26) & 0xF, ((r >> 30) | (r << 2)) & 0xF]
    s = [v * v for v in s]
    if seed & 1:
        sh1, sh2 = (4 if seed & 2 else 5), (6 if count == 3 else 5)
    else:
        sh1, sh2 = (6 if count == 3 else 5), (4 if seed & 2 else 5)
    s = [v >> sh for v, sh in zip(s, (sh1, sh2) * 4, strict=False)] + [v >> (sh1 if seed & 0x10 else sh2) for v in s[8:]]
    a = (s[0] * x + s[1] * y + (r >> 14)) & 0x3F
    b = (s[2] * x + s[3] * y + (r >> 10)) & 0x3F
    c = (s[4] * x + s[5] * y + (r >> 6)) & 0x3F if count >= 3 else 0
    d = (s[6] * x + s[7] * y + (r >> 2)) & 0x3F if count >= 4 else 0
    if a >= b and a >= c and a >= d:
        return 0
    if b >= c and b >= d:
        return 1
    return 2 if c >= d else 3


@pytest.mark.parametrize("footprint", [(4, 4), (6, 5), (12, 12)])
def test_partition_hash_matches_the_spec_procedure(footprint):
    bw, bh = footprint
    seeds = np.array([0, 1, 2, 3, 17, 300, 511, 777, 1023])
    for count in (2, 3, 4):
        got = astc.partition_of(seeds, count, bw, bh)
        for k, seed in enumerate(seeds):
            want = [select_partition(int(seed), i % bw, i // bw, count, bw * bh < 31)
                    for i in range(bw * bh)]  # fmt: skip
            assert got[k].tolist() == want, (seed, count)


def test_two_partitions_take_their_own_endpoints():
    seed = 77
    b = Block().put(MODE_4X4_2BIT, 11).put(1, 2).put(seed, 10).put(0, 2).put(0, 4)  # shared CEM 0
    b.put(0, 8).put(0, 8).put(255, 8).put(255, 8)
    b.weights(0, 32)
    out = decode44(b)
    part = astc.partition_of(np.array([seed]), 2, 4, 4)[0]
    assert set(part.tolist()) == {0, 1}
    assert (out[:, 0] == np.where(part == 1, 255, 0)).all() and (out[:, 3] == 255).all()


def rgba_endpoints(cem: int, values: list[int]) -> Block:
    """Single partition, 4x4 grid of 2-bit weights all 0 and 3 alternately, 8-bit values."""
    b = Block().put(MODE_4X4_2BIT, 11).put(0, 2).put(cem, 4)
    for v in values:
        b.put(v, 8)
    for i in range(16):
        b.weights(3 * (i % 2), 2)
    return b


@pytest.mark.parametrize(
    ("cem", "values", "e0", "e1"),
    [
        (1, [0x40, 0x85], [0x90] * 3 + [255], [0x95] * 3 + [255]),  # L0 = v0>>2 | v1&0xC0
        (4, [10, 20, 30, 40], [10, 10, 10, 30], [20, 20, 20, 40]),
        (5, [100, 0x7E], [50] * 3 + [255], [49] * 3 + [255]),  # bit transfer: offset -1
        (6, [200, 100, 50, 128], [100, 50, 25, 255], [200, 100, 50, 255]),
        (8, [10, 20, 30, 40, 50, 60], [10, 30, 50, 255], [20, 40, 60, 255]),
        (8, [20, 10, 40, 30, 60, 50], [30, 40, 50, 255], [40, 50, 60, 255]),  # blue contract
        (10, [200, 100, 50, 64, 7, 9], [50, 25, 12, 7], [200, 100, 50, 9]),
        (12, [1, 2, 3, 4, 5, 6, 7, 8], [1, 3, 5, 7], [2, 4, 6, 8]),
    ],
)
def test_ldr_colour_endpoint_modes(cem, values, e0, e1):
    if cem == 5:  # v2, v3 give alpha: (0xFF >> 1) | (0x80 & 0x80) = 255, offset 0
        values = values + [0xFF, 0x80]
    out = decode44(rgba_endpoints(cem, values))
    assert out[0].tolist() == [unorm16_to_8(c * 257) for c in e0]
    assert out[1].tolist() == [unorm16_to_8(c * 257) for c in e1]


def test_hdr_endpoint_mode_and_illegal_blocks_are_magenta():
    assert (decode44(rgba_endpoints(2, [1, 2])) == MAGENTA).all()  # HDR luminance
    assert (decode44(Block()) == MAGENTA).all()  # block mode 0: reserved
    # a 6x4 grid (bits[1:0]=10, sel 00, W = 2 + 4) exceeds the 4-wide footprint
    wide = (2 << 7) | (2 << 5) | 0b10
    assert (decode44(luminance_block(wide, 0, 255)) == MAGENTA).all()
    assert not (astc.decode(luminance_block(wide, 0, 255).data(), 6, 4, 6, 4) == MAGENTA).all()
    dual4 = Block().put(MODE_4X4_2BIT | (1 << 10), 11).put(3, 2)  # dual plane, 4 partitions
    assert (decode44(dual4) == MAGENTA).all()


def test_blocks_tile_the_image_in_raster_order_and_crop():
    colours = [(i * 0x1111, 0, 0, 0xFFFF) for i in (1, 2, 3, 4)]
    data = np.concatenate([void_extent(c).data() for c in colours])
    img = astc.decode(data, 9, 7, 5, 4)
    assert img.shape == (7, 9, 4)
    assert [img[0, 0, 0], img[0, 8, 0], img[6, 0, 0], img[6, 8, 0]] == [
        unorm16_to_8(c[0]) for c in colours
    ]


# -- API ---------------------------------------------------------------------------------------
@pytest.fixture
def gl():
    return Canvas(8, 8).getContext("webgl")


def test_extension_lists_28_formats_and_the_ldr_profile(gl):
    ext = gl.getExtension("WEBGL_compressed_texture_astc")
    assert ext is gl.getExtension("WEBGL_compressed_texture_astc")
    assert ext.getSupportedProfiles() == ["ldr"]
    assert ext.COMPRESSED_RGBA_ASTC_4x4_KHR == 0x93B0
    assert ext.COMPRESSED_RGBA_ASTC_12x12_KHR == 0x93BD
    assert ext.COMPRESSED_SRGB8_ALPHA8_ASTC_4x4_KHR == 0x93D0
    assert ext.COMPRESSED_SRGB8_ALPHA8_ASTC_12x12_KHR == 0x93DD
    names = [n for n in dir(ext) if n.startswith("COMPRESSED_")]
    assert len(names) == 28
    listed = set(gl.getParameter(gl.COMPRESSED_TEXTURE_FORMATS).tolist())
    assert {getattr(ext, n) for n in names} <= listed


def test_lost_context_profiles_are_null(gl):
    ext = gl.getExtension("WEBGL_compressed_texture_astc")
    gl.getExtension("WEBGL_lose_context").loseContext()
    assert ext.getSupportedProfiles() is None


def test_upload_sizes_and_sub_image_alignment(gl):
    ext = gl.getExtension("WEBGL_compressed_texture_astc")
    fmt = ext.COMPRESSED_RGBA_ASTC_5x4_KHR
    gl.bindTexture(gl.TEXTURE_2D, gl.createTexture())
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, fmt, 11, 5, 0, np.zeros(16 * 5, np.uint8))
    assert gl.getError() == gl.INVALID_VALUE  # 3 x 2 blocks: 96 bytes
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, fmt, 11, 5, 0, np.zeros(16 * 6, np.uint8))
    assert gl.getError() == gl.NO_ERROR  # any size: the last blocks are partial
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 4, 0, 5, 4, fmt, np.zeros(16, np.uint8))
    assert gl.getError() == gl.INVALID_OPERATION  # x offset not a multiple of 5
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 5, 0, 5, 3, fmt, np.zeros(16, np.uint8))
    assert gl.getError() == gl.INVALID_OPERATION  # height 3 neither whole nor to the edge
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 10, 4, 1, 1, fmt, np.zeros(16, np.uint8))
    assert gl.getError() == gl.NO_ERROR  # the corner block, reaching both edges


def test_astc_texture_draws_its_decoded_texels():
    pytest.importorskip("pywebgl.pipeline.software_renderer")
    from tests.extensions.test_ext_texture_compression_bptc import draw_texture

    gl = Canvas(4, 4).getContext("webgl")
    ext = gl.getExtension("WEBGL_compressed_texture_astc")
    b = rgba_endpoints(12, [0, 255, 255, 0, 128, 128, 255, 255])
    gl.bindTexture(gl.TEXTURE_2D, gl.createTexture())
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, ext.COMPRESSED_RGBA_ASTC_4x4_KHR, 4, 4, 0,
                            b.data())  # fmt: skip
    out = draw_texture(gl)
    np.testing.assert_array_equal(out, astc.decode(b.data(), 4, 4))
    assert out[0, 0].tolist() == [0, 255, 128, 255] and out[0, 1].tolist() == [255, 0, 128, 255]
