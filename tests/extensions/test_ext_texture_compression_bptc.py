"""EXT_texture_compression_bptc: BC7 and BC6H blocks built bit by bit from the layouts of the
Khronos Data Format Specification ("BPTC Compressed Texture Image Formats"), their texels
computed from the spec's formulas, the extension's API rules, and a BC7 texture drawn."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl import Canvas
from pywebgl.webgl.compressed import bptc
from tests.gl_programs import bind_quad, build_program

BC7_WEIGHTS4 = [0, 4, 9, 13, 17, 21, 26, 30, 34, 38, 43, 47, 51, 55, 60, 64]
BC7_WEIGHTS2 = [0, 21, 43, 64]
BC7_WEIGHTS3 = [0, 9, 18, 27, 37, 46, 55, 64]


class Bits:
    """Little-endian bit writer for one 128-bit block."""

    def __init__(self) -> None:
        self.value = 0
        self.pos = 0

    def put(self, value: int, count: int) -> Bits:
        assert 0 <= value < (1 << count)
        self.value |= value << self.pos
        self.pos += count
        return self

    def block(self) -> np.ndarray:
        assert self.pos <= 128
        return np.frombuffer(self.value.to_bytes(16, "little"), dtype=np.uint8).copy()


def interp(e0: int, e1: int, w: int) -> int:
    return ((64 - w) * e0 + w * e1 + 32) >> 6


def texels(img: np.ndarray) -> np.ndarray:
    """(16, 4) texels of a 4x4 image in index order i = x + 4 y."""
    return img.reshape(16, 4)


# -- BC7 ---------------------------------------------------------------------------------------
def test_bc7_mode6_one_subset_seven_bit_endpoints_with_p_bits():
    r, g, b, a = (0x10, 0x70), (0x7F, 0x00), (0x40, 0x41), (0x7F, 0x20)
    p0, p1 = 1, 0
    idx = [i % 8 for i in range(16)]  # texel 0 is the anchor: 3 bits
    bits = Bits().put(1 << 6, 7)
    for pair in (r, g, b, a):
        bits.put(pair[0], 7).put(pair[1], 7)
    bits.put(p0, 1).put(p1, 1)
    for i, v in enumerate(idx):
        bits.put(v, 3 if i == 0 else 4)
    out = texels(bptc.decode_bc7(bits.block(), 4, 4))
    e0 = [(c[0] << 1) | p0 for c in (r, g, b, a)]  # 8 bits: no replication left
    e1 = [(c[1] << 1) | p1 for c in (r, g, b, a)]
    want = [[interp(e0[c], e1[c], BC7_WEIGHTS4[v]) for c in range(4)] for v in idx]
    np.testing.assert_array_equal(out, want)


def test_bc7_mode1_two_subsets_shared_p_bits_and_anchor():
    partition = 13  # 0xFF00: rows 2-3 are subset 1, its anchor is texel 15
    ends = {  # channel -> (s0e0, s0e1, s1e0, s1e1), 6 bits
        "r": (0, 63, 10, 20), "g": (5, 6, 63, 0), "b": (32, 1, 2, 3)}  # fmt: skip
    spb = (1, 0)
    idx = [(3 * i) % 8 for i in range(16)]
    idx[0] &= 3
    idx[15] &= 3
    bits = Bits().put(1 << 1, 2).put(partition, 6)
    for ch in "rgb":
        for v in ends[ch]:
            bits.put(v, 6)
    bits.put(spb[0], 1).put(spb[1], 1)
    for i, v in enumerate(idx):
        bits.put(v, 2 if i in (0, 15) else 3)
    out = texels(bptc.decode_bc7(bits.block(), 4, 4))

    def expand(v6: int, p: int) -> int:
        v7 = (v6 << 1) | p
        return (v7 << 1) | (v7 >> 6)

    for i in range(16):
        s = 1 if i >= 8 else 0
        for c, ch in enumerate("rgb"):
            e0 = expand(ends[ch][2 * s], spb[s])
            e1 = expand(ends[ch][2 * s + 1], spb[s])
            assert out[i, c] == interp(e0, e1, BC7_WEIGHTS3[idx[i]]), (i, ch)
        assert out[i, 3] == 255


def test_bc7_mode4_rotation_and_index_selection():
    # rotation 2 swaps alpha and green; index selection 1: colour uses the 3-bit indices
    rgb0, rgb1, a0, a1 = (31, 0, 16), (0, 31, 8), 0, 63
    idx2 = [i % 4 for i in range(16)]
    idx3 = [(i * 5) % 8 for i in range(16)]
    idx2[0] &= 1
    idx3[0] &= 3
    bits = Bits().put(1 << 4, 5).put(2, 2).put(1, 1)
    for c in range(3):
        bits.put(rgb0[c], 5).put(rgb1[c], 5)
    bits.put(a0, 6).put(a1, 6)
    for i, v in enumerate(idx2):
        bits.put(v, 1 if i == 0 else 2)
    for i, v in enumerate(idx3):
        bits.put(v, 2 if i == 0 else 3)
    out = texels(bptc.decode_bc7(bits.block(), 4, 4))
    x5 = lambda v: (v << 3) | (v >> 2)  # noqa: E731
    x6 = lambda v: (v << 2) | (v >> 4)  # noqa: E731
    for i in range(16):
        colour = [interp(x5(rgb0[c]), x5(rgb1[c]), BC7_WEIGHTS3[idx3[i]]) for c in range(3)]
        alpha = interp(x6(a0), x6(a1), BC7_WEIGHTS2[idx2[i]])
        want = [colour[0], alpha, colour[2], colour[1]]
        np.testing.assert_array_equal(out[i], want)


def test_bc7_mode0_three_subsets_follow_the_partition_table():
    partition = 0  # subsets: 0011 0011 0221 2222; anchors 0, 3, 15
    subset = [0, 0, 1, 1, 0, 0, 1, 1, 0, 2, 2, 1, 2, 2, 2, 2]
    grey = [(0, 15), (4, 4), (15, 0)]  # subset -> (e0, e1) 4-bit, same in R, G, B
    bits = Bits().put(1, 1).put(partition, 4)
    for _ch in range(3):
        for e0, e1 in grey:
            bits.put(e0, 4).put(e1, 4)
    for _p in range(6):
        bits.put(0, 1)
    idx = [7 if i not in (0, 3, 15) else 3 for i in range(16)]
    for i, v in enumerate(idx):
        bits.put(v, 2 if i in (0, 3, 15) else 3)
    out = texels(bptc.decode_bc7(bits.block(), 4, 4))
    x5 = lambda v: (v << 3) | (v >> 2)  # noqa: E731 - 4 bits + p-bit, replicated
    for i in range(16):
        e0, e1 = grey[subset[i]]
        want = interp(x5(e0 << 1), x5(e1 << 1), BC7_WEIGHTS3[idx[i]])
        assert list(out[i]) == [want, want, want, 255], i


def test_bc7_reserved_mode_decodes_to_transparent_black():
    out = bptc.decode_bc7(np.zeros(16, np.uint8), 4, 4)
    assert not out.any()


def test_bc7_image_crops_partial_blocks_in_raster_order():
    blocks = []
    for level in (10, 20, 30, 40):  # mode 6 with both endpoints = level: a flat block
        bits = Bits().put(1 << 6, 7)
        for _ in range(4):
            bits.put(level, 7).put(level, 7)
        blocks.append(bits.put(0, 2).block())
    img = bptc.decode_bc7(np.concatenate(blocks), 7, 6)
    assert img.shape == (6, 7, 4)
    assert img[0, 0, 0] == 20 and img[0, 6, 0] == 40 and img[5, 0, 0] == 60 and img[5, 6, 0] == 80


# -- BC6H --------------------------------------------------------------------------------------
def half(bits: int) -> float:
    return float(np.array([bits], np.uint16).view(np.float16)[0])


def bc6h_mode3(e0: tuple[int, int, int], e1: tuple[int, int, int], idx: list[int]) -> np.ndarray:
    bits = Bits().put(0b00011, 5)
    for v in e0:
        bits.put(v & 1023, 10)
    for v in e1:
        bits.put(v & 1023, 10)
    for i, v in enumerate(idx):
        bits.put(v, 3 if i == 0 else 4)
    return bits.block()


def test_bc6h_unsigned_mode3_unquantize_interpolate_and_finish():
    idx = list(range(8)) + list(range(15, 7, -1))
    data = bc6h_mode3((0, 512, 1023), (1023, 100, 0), idx)
    out = texels(bptc.decode_bc6h_unsigned(data, 4, 4))

    def unq(x: int) -> int:  # the unsigned unquantization of a 10-bit endpoint
        return 0 if x == 0 else 0xFFFF if x == 1023 else ((x << 15) + 0x4000) >> 9

    for i, v in enumerate(idx):
        for c, (a, b) in enumerate(zip((0, 512, 1023), (1023, 100, 0), strict=True)):
            i16 = interp(unq(a), unq(b), BC7_WEIGHTS4[v])
            assert out[i, c] == half((i16 * 31) >> 6), (i, c)
        assert out[i, 3] == 1.0
    assert out[8, 0] == 65504.0  # index 15 on the 0xFFFF endpoint: the largest half


def test_bc6h_signed_mode3_sign_extends_and_keeps_the_sign():
    idx = [0] + [15] * 15
    data = bc6h_mode3((-300, 0, 511), (300, -511, -1), idx)
    out = texels(bptc.decode_bc6h_signed(data, 4, 4))

    def unq(x: int) -> int:  # signed unquantization of a 10-bit endpoint
        s, m = (x < 0), abs(x)
        u = 0 if m == 0 else 0x7FFF if m >= 511 else ((m << 15) + 0x4000) >> 9
        return -u if s else u

    def finish(i: int) -> float:
        return half((((-i) * 31) >> 5) | 0x8000 if i < 0 else (i * 31) >> 5)

    for c, (a, b) in enumerate(zip((-300, 0, 511), (300, -511, -1), strict=True)):
        assert out[0, c] == finish(interp(unq(a), unq(b), 0))
        assert out[1, c] == finish(interp(unq(a), unq(b), 64))
    assert out[0, 0] < 0 and out[1, 1] < 0 and out[0, 2] > 0


def test_bc6h_mode0_transformed_endpoints_in_two_subsets():
    # mode 0: 10-bit base E0, 5-bit signed deltas; partition 0 (0xCCCC: columns 2-3 subset 1)
    r0, g0, b0 = 100, 200, 300
    deltas = {"r1": 3, "g1": -2, "b1": 15, "r2": -16, "g2": 1, "b2": 0, "r3": 5, "g3": -5,
              "b3": 7}  # fmt: skip
    d = {k: v & 31 for k, v in deltas.items()}
    bit = lambda name, k: (d[name] >> k) & 1  # noqa: E731
    bits = Bits().put(0, 2).put(bit("g2", 4), 1).put(bit("b2", 4), 1).put(bit("b3", 4), 1)
    bits.put(r0, 10).put(g0, 10).put(b0, 10).put(d["r1"], 5).put(bit("g3", 4), 1)
    bits.put(d["g2"] & 15, 4).put(d["g1"], 5).put(bit("b3", 0), 1).put(d["g3"] & 15, 4)
    bits.put(d["b1"], 5).put(bit("b3", 1), 1).put(d["b2"] & 15, 4).put(d["r2"], 5)
    bits.put(bit("b3", 2), 1).put(d["r3"], 5).put(bit("b3", 3), 1).put(0, 5)  # partition 0
    assert bits.pos == 82
    idx = [0, 0, 0, 0] * 4  # every texel on endpoint 0 of its subset (anchors 0 and 15)
    for i, v in enumerate(idx):
        bits.put(v, 2 if i in (0, 15) else 3)
    out = texels(bptc.decode_bc6h_unsigned(bits.block(), 4, 4))
    unq = lambda x: ((x << 15) + 0x4000) >> 9  # noqa: E731 - 10-bit unsigned, 0 < x < 1023
    e2 = [(base + deltas[f"{c}2"]) & 1023 for c, base in zip("rgb", (r0, g0, b0), strict=True)]
    for i in range(16):
        want = (r0, g0, b0) if i % 4 < 2 else e2
        for c in range(3):
            assert out[i, c] == half((unq(want[c]) * 31) >> 6), (i, c)


def test_bc6h_reserved_mode_decodes_to_opaque_black():
    data = Bits().put(0b10011, 5).put((1 << 100) - 1, 100).block()
    out = bptc.decode_bc6h_signed(data, 4, 4)
    assert (out[..., :3] == 0).all() and (out[..., 3] == 1).all()


# -- API ---------------------------------------------------------------------------------------
@pytest.fixture
def gl():
    return Canvas(8, 8).getContext("webgl")


def test_extension_constants_and_enabling(gl):
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t)
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, 0x8E8C, 4, 4, 0, np.zeros(16, np.uint8))
    assert gl.getError() == gl.INVALID_ENUM  # not enabled yet
    assert "EXT_texture_compression_bptc" in gl.getSupportedExtensions()
    ext = gl.getExtension("EXT_texture_compression_bptc")
    assert ext is gl.getExtension("ext_texture_compression_bptc")
    assert (ext.COMPRESSED_RGBA_BPTC_UNORM_EXT, ext.COMPRESSED_SRGB_ALPHA_BPTC_UNORM_EXT,
            ext.COMPRESSED_RGB_BPTC_SIGNED_FLOAT_EXT,
            ext.COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT) == (0x8E8C, 0x8E8D, 0x8E8E, 0x8E8F)  # fmt: skip
    listed = set(gl.getParameter(gl.COMPRESSED_TEXTURE_FORMATS).tolist())
    assert {0x8E8C, 0x8E8D, 0x8E8E, 0x8E8F} <= listed


def test_upload_size_alignment_and_sub_image_errors(gl):
    ext = gl.getExtension("EXT_texture_compression_bptc")
    gl.bindTexture(gl.TEXTURE_2D, gl.createTexture())
    fmt = ext.COMPRESSED_RGBA_BPTC_UNORM_EXT
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, fmt, 8, 8, 0, np.zeros(48, np.uint8))
    assert gl.getError() == gl.INVALID_VALUE  # 4 blocks are 64 bytes
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, fmt, 6, 6, 0, np.zeros(64, np.uint8))
    assert gl.getError() == gl.INVALID_OPERATION  # base level not a multiple of 4
    gl.compressedTexImage2D(gl.TEXTURE_2D, 1, fmt, 2, 2, 0, np.zeros(16, np.uint8))
    assert gl.getError() == gl.NO_ERROR  # level 1 of a 4x4 base
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, fmt, 8, 8, 0, np.zeros(64, np.uint8))
    assert gl.getError() == gl.NO_ERROR
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 2, 0, 4, 4, fmt, np.zeros(16, np.uint8))
    assert gl.getError() == gl.INVALID_OPERATION  # offset not on a block boundary
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 4, 4, 4, 4, ext.COMPRESSED_RGB_BPTC_SIGNED_FLOAT_EXT,
                               np.zeros(16, np.uint8))  # fmt: skip
    assert gl.getError() == gl.INVALID_OPERATION  # format differs from the level's
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 4, 4, 4, 4, fmt, np.zeros(16, np.uint8))
    assert gl.getError() == gl.NO_ERROR


def test_bc6h_level_keeps_float_texels(gl):
    ext = gl.getExtension("EXT_texture_compression_bptc")
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    data = bc6h_mode3((0, 0, 0), (1023, 1023, 1023), [0] + [15] * 15)
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, ext.COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT, 4, 4,
                            0, data)  # fmt: skip
    assert gl.getError() == gl.NO_ERROR
    level = tex._level(gl.TEXTURE_2D, 0)
    assert level.data.dtype == np.float32
    assert level.data[0, 0, 0] == 0.0 and level.data[0, 1, 0] == 65504.0


VS = "attribute vec2 p; varying vec2 uv; void main() { uv = p * 0.5 + 0.5; gl_Position = vec4(p, 0.0, 1.0); }"
FS = ("precision mediump float; uniform sampler2D t; varying vec2 uv; "
      "void main() { gl_FragColor = texture2D(t, uv); }")  # fmt: skip


def draw_texture(gl) -> np.ndarray:
    """Draw the bound TEXTURE_2D over the 4x4 canvas with NEAREST filtering; its pixels."""
    build_program(gl, VS, FS)
    bind_quad(gl)
    for name in (gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER):
        gl.texParameteri(gl.TEXTURE_2D, name, gl.NEAREST)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    out = np.zeros((4, 4, 4), np.uint8)
    gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, out)
    assert gl.getError() == gl.NO_ERROR
    return out


def test_bc7_texture_draws_its_decoded_texels():
    pytest.importorskip("pywebgl.pipeline.software_renderer")
    gl = Canvas(4, 4).getContext("webgl")
    ext = gl.getExtension("EXT_texture_compression_bptc")
    bits = Bits().put(1 << 6, 7)
    for e0, e1 in ((0, 127), (127, 0), (64, 64), (127, 127)):
        bits.put(e0, 7).put(e1, 7)
    bits.put(1, 1).put(1, 1)
    for i in range(16):
        bits.put(i & 7 if i == 0 else i, 3 if i == 0 else 4)
    data = bits.block()
    gl.bindTexture(gl.TEXTURE_2D, gl.createTexture())
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, ext.COMPRESSED_RGBA_BPTC_UNORM_EXT, 4, 4, 0, data)
    gl.clearColor(0, 0, 0, 0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.disable(gl.BLEND)
    out = draw_texture(gl)
    np.testing.assert_array_equal(out, bptc.decode_bc7(data, 4, 4))
    assert out[0, 0, 0] == 1 and out[3, 3, 0] == 255  # e0 red 0|p, e1 red 127|p


def test_teximage2d_refuses_an_enabled_compressed_internalformat(gl):
    gl.bindTexture(gl.TEXTURE_2D, gl.createTexture())
    args = (4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    gl.texImage2D(gl.TEXTURE_2D, 0, 0x8E8C, *args)
    assert gl.getError() == gl.INVALID_ENUM  # extension not enabled: an unknown enum
    ext = gl.getExtension("EXT_texture_compression_bptc")
    gl.texImage2D(gl.TEXTURE_2D, 0, ext.COMPRESSED_RGBA_BPTC_UNORM_EXT, *args)
    assert gl.getError() == gl.INVALID_OPERATION  # conformance: INVALID_VALUE or _OPERATION
