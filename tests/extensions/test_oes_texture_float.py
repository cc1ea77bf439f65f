"""OES_texture_float and OES_texture_half_float (with their _linear pairs): FLOAT /
HALF_FLOAT_OES uploads for every unsized format, float32 storage (half values rounded to
binary16), unclamped sampling, the ArrayBufferView type checks, and the filtering rules."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.pipeline.sampler import TextureSampler
from pywebgl.renderer import TextureSnapshot
from pywebgl.webgl import enums as E
from tests.extensions.texture_draw import context, draw_quad, program, texture

HALF = 0x8D61


def level(gl, tex, lv=0):
    return tex._level(gl.TEXTURE_2D, lv)


@pytest.fixture
def gl():
    return context(2, 2)


def test_float_types_need_their_extension(gl):
    texture(gl)
    data = np.ones(16, dtype=np.float32)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, gl.FLOAT, data)
    assert gl.getError() == gl.INVALID_ENUM
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, HALF, None)
    assert gl.getError() == gl.INVALID_ENUM
    assert gl.getExtension("OES_texture_float") is gl.getExtension("OES_texture_float")
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, gl.FLOAT, data)
    assert gl.getError() == gl.NO_ERROR
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, HALF, None)
    assert gl.getError() == gl.INVALID_ENUM  # half float is a separate extension
    ext = gl.getExtension("OES_texture_half_float")
    assert ext.HALF_FLOAT_OES == HALF
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, HALF, None)
    assert gl.getError() == gl.NO_ERROR
    names = gl.getSupportedExtensions()
    for name in ("OES_texture_float", "OES_texture_half_float", "OES_texture_float_linear",
                 "OES_texture_half_float_linear"):  # fmt: skip
        assert name in names


@pytest.mark.parametrize(
    ("fmt", "comps", "expect"),
    [
        (E.RGBA, (1.5, -2.0, 3.25, 10000.0), (1.5, -2.0, 3.25, 10000.0)),
        (E.RGB, (1.5, -2.0, 3.25), (1.5, -2.0, 3.25, 1.0)),
        (E.LUMINANCE, (7.5,), (7.5, 7.5, 7.5, 1.0)),
        (E.ALPHA, (-4.0,), (0.0, 0.0, 0.0, -4.0)),
        (E.LUMINANCE_ALPHA, (2.0, 0.25), (2.0, 2.0, 2.0, 0.25)),
    ],
)
def test_float_storage_keeps_values_unclamped_per_format(gl, fmt, comps, expect):
    gl.getExtension("OES_texture_float")
    tex = texture(gl)
    data = np.tile(np.array(comps, dtype=np.float32), 4)
    gl.texImage2D(gl.TEXTURE_2D, 0, fmt, 2, 2, 0, fmt, gl.FLOAT, data)
    assert gl.getError() == gl.NO_ERROR
    lv = level(gl, tex)
    assert lv.data.dtype == np.float32 and lv.data.shape == (2, 2, 4)
    np.testing.assert_array_equal(lv.data[1, 1], np.array(expect, dtype=np.float32))


def test_half_float_rounds_to_binary16(gl):
    gl.getExtension("OES_texture_half_float")
    tex = texture(gl)
    values = np.array([0.1, 1.0 / 3.0, 65504.0, -2.5], dtype=np.float32)
    bits = values.astype(np.float16).view(np.uint16)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 1, 1, 0, gl.RGBA, HALF, bits)
    assert gl.getError() == gl.NO_ERROR
    got = level(gl, tex).data[0, 0]
    assert got.dtype == np.float32
    np.testing.assert_array_equal(got, values.astype(np.float16).astype(np.float32))
    assert got[0] != np.float32(0.1)  # 0.1 is not a binary16 value: 0.0999755859375
    assert got[0] == np.float32(0.0999755859375)


def test_array_view_type_must_match_the_type(gl):
    gl.getExtension("OES_texture_float")
    gl.getExtension("OES_texture_half_float")
    tex = texture(gl)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 1, 1, 0, gl.RGBA, gl.FLOAT, np.zeros(4, np.uint8))
    assert gl.getError() == gl.INVALID_OPERATION
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 1, 1, 0, gl.RGBA, HALF, np.zeros(4, np.float32))
    assert gl.getError() == gl.INVALID_OPERATION
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, gl.FLOAT, np.zeros(15, np.float32))
    assert gl.getError() == gl.INVALID_OPERATION  # too small
    assert level(gl, tex) is None  # nothing was defined by the failed calls
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGB, 2, 2, 0, gl.RGB, gl.FLOAT, None)
    assert gl.getError() == gl.NO_ERROR
    np.testing.assert_array_equal(level(gl, tex).data[..., 3], 1.0)  # null: 0, alpha 1
    np.testing.assert_array_equal(level(gl, tex).data[..., :3], 0.0)
    # texSubImage2D: same checks, and format/type must match the level
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 1, 1, gl.RGB, gl.FLOAT, np.zeros(3, np.uint16))
    assert gl.getError() == gl.INVALID_OPERATION
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 1, 1, gl.RGB, HALF, np.zeros(3, np.uint16))
    assert gl.getError() == gl.INVALID_OPERATION
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 1, 0, 1, 1, gl.RGB, gl.FLOAT,
                     np.array([5.0, -6.0, 7.0], np.float32))  # fmt: skip
    assert gl.getError() == gl.NO_ERROR
    np.testing.assert_array_equal(level(gl, tex).data[0, 1], [5.0, -6.0, 7.0, 1.0])


def test_unpack_alignment_flip_and_premultiply(gl):
    gl.getExtension("OES_texture_half_float")
    tex = texture(gl)
    # 1x2 LUMINANCE_ALPHA half: 4 bytes a row; alignment 8 pads the first row to 8 bytes
    rows = np.zeros(4 + 2, dtype=np.uint16)
    rows[0:2] = np.array([2.0, 0.5], np.float16).view(np.uint16)
    rows[4:6] = np.array([4.0, 0.25], np.float16).view(np.uint16)
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 8)
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, True)
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, True)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.LUMINANCE_ALPHA, 1, 2, 0, gl.LUMINANCE_ALPHA, HALF, rows)
    assert gl.getError() == gl.NO_ERROR
    data = level(gl, tex).data
    np.testing.assert_array_equal(data[0, 0], [1.0, 1.0, 1.0, 0.25])  # flipped, 4 * 0.25
    np.testing.assert_array_equal(data[1, 0], [1.0, 1.0, 1.0, 0.5])  # 2 * 0.5


def test_dom_sources_become_byte_over_255(gl):
    gl.getExtension("OES_texture_float")
    gl.getExtension("OES_texture_half_float")
    tex = texture(gl)
    img = np.array([[[255, 128, 0, 255], [51, 0, 0, 102]]], dtype=np.uint8)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.FLOAT, img)
    assert gl.getError() == gl.NO_ERROR
    expect = img.astype(np.float32) * np.float32(1.0 / 255.0)
    np.testing.assert_array_equal(level(gl, tex).data, expect)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.LUMINANCE, gl.LUMINANCE, HALF, img)
    got = level(gl, tex).data
    red = expect[..., 0].astype(np.float16).astype(np.float32)
    np.testing.assert_array_equal(got[..., 0], red)
    np.testing.assert_array_equal(got[..., 3], 1.0)


def test_sampling_returns_stored_values_unclamped(gl):
    gl.getExtension("OES_texture_float")
    prog = program(gl)
    texture(gl)
    data = np.tile(np.array([10000.0, -3.0, 2.0, 4.0], np.float32), 4)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, gl.FLOAT, data)
    # (10000 / 20000, -3 * -0.25, 2 * 0.25, 4 * 0.25) -> (0.5, 0.75, 0.5, 1)
    px = draw_quad(gl, prog, scale=(1 / 20000, -0.25, 0.25, 0.25))
    np.testing.assert_array_equal(px[0, 0], [128, 191, 128, 255])


@pytest.mark.parametrize(("ext", "ty"), [("OES_texture_float", E.FLOAT),
                                         ("OES_texture_half_float", HALF)])  # fmt: skip
def test_linear_filtering_needs_the_linear_extension(gl, ext, ty):
    gl.getExtension(ext)
    prog = program(gl)
    texture(gl, mag_filter=gl.LINEAR)
    if ty == E.FLOAT:
        pixels = np.tile(np.array([0.5, 0.5, 0.5, 1.0], np.float32), 4)
    else:
        pixels = np.tile(np.array([0.5, 0.5, 0.5, 1.0], np.float16).view(np.uint16), 4)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, ty, pixels)
    assert gl.getError() == gl.NO_ERROR
    np.testing.assert_array_equal(draw_quad(gl, prog)[0, 0], [0, 0, 0, 255])  # incomplete
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR)
    np.testing.assert_array_equal(draw_quad(gl, prog)[0, 0], [0, 0, 0, 255])  # min LINEAR too
    gl.getExtension(ext + "_linear")
    np.testing.assert_array_equal(draw_quad(gl, prog)[0, 0], [128, 128, 128, 255])


def test_linear_filter_blends_float_texels_hand_computed():
    """2x1 float texture (-1, 3) with LINEAR: at s = 0.5 (between the texel centres at 0.25
    and 0.75) the blend is 1.0; at s = 0.375, 1/4 of the way: -1 + 4 * 0.25 = 0."""
    img = np.zeros((1, 2, 4), np.float32)
    img[0, 0] = [-1.0, 100.0, 0.0, 1.0]
    img[0, 1] = [3.0, -100.0, 0.0, 1.0]
    snap = TextureSnapshot(E.TEXTURE_2D, [[img]], E.LINEAR, E.LINEAR, E.CLAMP_TO_EDGE,
                           E.CLAMP_TO_EDGE, True, storage="float")  # fmt: skip
    sampler = TextureSampler(snap, compiled=None)
    assert not sampler.compiled  # float storage is filtered in NumPy
    got = sampler.sample(np.array([[0.5, 0.5], [0.375, 0.5]], np.float32))
    np.testing.assert_allclose(got[:, 0], [1.0, 0.0], atol=1e-6)
    np.testing.assert_allclose(got[:, 1], [0.0, 50.0], atol=1e-5)


def test_generate_mipmap_needs_filterable_float(gl):
    gl.getExtension("OES_texture_float")
    tex = texture(gl)
    data = np.arange(16, dtype=np.float32) * np.float32(100.0)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, gl.FLOAT, data)
    gl.generateMipmap(gl.TEXTURE_2D)
    assert gl.getError() == gl.INVALID_OPERATION
    assert level(gl, tex, 1) is None
    gl.getExtension("OES_texture_float_linear")
    gl.generateMipmap(gl.TEXTURE_2D)
    assert gl.getError() == gl.NO_ERROR
    top = level(gl, tex, 1)
    assert top.data.dtype == np.float32 and top.data.shape == (1, 1, 4)
    np.testing.assert_array_equal(top.data[0, 0], data.reshape(4, 4).mean(axis=0))


def test_storage_budget_counts_float_texels_at_16_bytes(gl):
    gl.getExtension("OES_texture_float")
    texture(gl)
    gl._storage.limit = 1000  # one 8x8 float level is 1024 bytes
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 8, 8, 0, gl.RGBA, gl.FLOAT, None)
    assert gl.getError() == gl.OUT_OF_MEMORY
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 7, 7, 0, gl.RGBA, gl.FLOAT, None)
    assert gl.getError() == gl.NO_ERROR


def test_generate_mipmap_of_half_float_rounds_to_binary16(gl):
    gl.getExtension("OES_texture_half_float")  # no _linear needed (as Chromium)
    tex = texture(gl)
    values = np.array([[0.1, 0.2], [0.3, 0.7]], np.float32)
    bits = np.repeat(values.reshape(-1), 4).astype(np.float16).view(np.uint16)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, HALF, bits)
    gl.generateMipmap(gl.TEXTURE_2D)
    assert gl.getError() == gl.NO_ERROR
    stored = values.astype(np.float16).astype(np.float32)
    mean = ((stored[0, 0] + stored[1, 0]) * 0.5 + (stored[0, 1] + stored[1, 1]) * 0.5) * 0.5
    got = level(gl, tex, 1).data[0, 0, 0]
    assert got == np.float32(mean).astype(np.float16).astype(np.float32)


def test_float_level_written_in_place_is_seen_by_the_next_draw(gl):
    """A single-level float texture is sampled in place (its sampler may be reused across
    draws): writing the level's storage -- what rendering into it does -- shows up."""
    gl.getExtension("OES_texture_float")
    prog = program(gl)
    tex = texture(gl)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, gl.FLOAT,
                  np.full(16, 0.5, np.float32))  # fmt: skip
    np.testing.assert_array_equal(draw_quad(gl, prog)[0, 0], [128, 128, 128, 128])
    level(gl, tex).data[...] = 1.0
    np.testing.assert_array_equal(draw_quad(gl, prog)[0, 0], [255, 255, 255, 255])
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 2, 2, gl.RGBA, gl.FLOAT, np.zeros(16, np.float32))
    np.testing.assert_array_equal(draw_quad(gl, prog)[0, 0], [0, 0, 0, 0])
