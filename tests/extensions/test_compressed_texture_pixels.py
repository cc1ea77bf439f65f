"""Compressed textures drawn through a shader: the canvas shows the decoded texels (NEAREST,
one texel per pixel), sRGB formats are decoded to linear when sampled, signed and 11-bit
formats sample as floats (and filter without OES_texture_float_linear), and the compiled
(Numba) pipeline draws exactly the bytes the NumPy one does."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl import Canvas
from pywebgl.webgl.compressed import etc, rgtc, s3tc

from .test_compressed_texture_decoders import (
    BRIGHT,
    DARK,
    EGRID,
    GRID,
    SUB1,
    SUB2,
    bc1,
    bc3_alpha,
    eac,
    individual,
    rgb565,
)
from .texture_draw import draw_quad, program, texture

pytest.importorskip("pywebgl.glsl")
sr = pytest.importorskip("pywebgl.pipeline.software_renderer")

EXTENSIONS = ("WEBGL_compressed_texture_s3tc", "WEBGL_compressed_texture_s3tc_srgb",
              "EXT_texture_compression_rgtc", "WEBGL_compressed_texture_etc")  # fmt: skip


def context(size: int, compiled: bool = False):
    canvas = Canvas(size, size)
    gl = canvas.getContext("webgl", {"antialias": False, "preserveDrawingBuffer": True},
                           renderer=sr.SoftwareRenderer(compiled=compiled))  # fmt: skip
    for name in EXTENSIONS:
        assert gl.getExtension(name) is not None
    return gl


def draw(gl, fmt: int, data: bytes, size: int, *, filt=None, scale=(1, 1, 1, 1),
         offset=(0, 0, 0, 0)) -> np.ndarray:  # fmt: skip
    """Upload ``data`` as a size x size texture and draw it over the canvas (row 0 of the
    result is the first uploaded row: the quad maps t = 0 to the bottom)."""
    prog = program(gl)
    texture(gl, filt, filt)
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, fmt, size, size, 0, np.frombuffer(data, np.uint8))
    out = draw_quad(gl, prog, scale, offset)
    assert gl.getError() == gl.NO_ERROR
    return out


PALETTE = [(132, 130, 66), (8, 4, 8), (90, 88, 46), (49, 46, 27)]  # BC1 four-colour mode
SEL = [0, 1, 2, 3, 3, 2, 1, 0, 0, 0, 0, 0, 1, 1, 1, 1]


def test_bc1_rgba_draws_its_texels_and_punch_through_alpha():
    gl = context(8)
    red, blue = rgb565(31, 0, 0), rgb565(0, 0, 31)
    data = (bc1(BRIGHT, DARK, SEL) + bc1(red, red, [0] * 16) + bc1(blue, blue, [0] * 16)
            + bc1(DARK, BRIGHT, [3] * 16))  # fmt: skip
    out = draw(gl, s3tc.COMPRESSED_RGBA_S3TC_DXT1_EXT, data, 8)
    for t, s in enumerate(SEL):
        assert out[t // 4, t % 4].tolist() == [*PALETTE[s], 255]
    assert (out[0:4, 4:8] == [255, 0, 0, 255]).all()
    assert (out[4:8, 0:4] == [0, 0, 255, 255]).all()
    assert (out[4:8, 4:8] == 0).all()  # three-colour mode black: transparent


def test_bc3_alpha_ramp_is_drawn():
    gl = context(4)
    ramp = [t % 8 for t in range(16)]
    out = draw(gl, s3tc.COMPRESSED_RGBA_S3TC_DXT5_EXT,
               bc3_alpha(200, 10, ramp) + bc1(BRIGHT, DARK, [0] * 16), 4)  # fmt: skip
    values = [200, 10, 172, 145, 118, 91, 64, 37]
    assert out[..., 3].reshape(16).tolist() == [values[s] for s in ramp]


def test_etc2_eac_colour_and_alpha_are_drawn():
    gl = context(4)
    out = draw(gl, etc.COMPRESSED_RGBA8_ETC2_EAC, eac(100, 3, 13, EGRID) + individual(0), 4)
    alpha = [97, 94, 91, 70, 100, 103, 106, 127]
    for y in range(4):
        for x in range(4):
            rgb = (SUB1 if x < 2 else SUB2)[GRID[y][x]]
            assert out[y, x].tolist() == [*rgb, alpha[EGRID[y][x]]]


def test_srgb_texels_are_decoded_to_linear_when_sampled():
    gl = context(4)
    out = draw(gl, s3tc.COMPRESSED_SRGB_S3TC_DXT1_EXT, bc1(BRIGHT, BRIGHT, [0] * 16), 4)
    # sRGB (132, 130, 66) -> linear ((c / 255 + 0.055) / 1.055) ** 2.4 * 255 = (58.8, 56.9, 14.0)
    assert np.abs(out[..., :3].astype(int) - [59, 57, 14]).max() <= 1  # unorm8 rounding
    assert (out[..., 3] == 255).all()


def test_signed_rgtc_samples_as_signed_floats():
    gl = context(4)
    data = bc3_alpha(0x7F, 0x81, [t % 8 for t in range(16)]) + bc3_alpha(0x80, 0x7F, [6] * 16)
    out = draw(gl, rgtc.COMPRESSED_SIGNED_RED_GREEN_RGTC2_EXT, data, 4,
               scale=(0.5, 0.5, 1, 1), offset=(0.5, 0.5, 0, 0))  # fmt: skip
    red = [1.0, -1.0, 90 / 127, 54 / 127, 18 / 127, -18 / 127, -54 / 127, -90 / 127]
    want = [(red[t % 8] * 0.5 + 0.5) * 255 for t in range(16)]
    assert np.abs(out[..., 0].reshape(16) - np.array(want)).max() <= 0.5 + 1e-3
    assert (out[..., 1] == 0).all()  # green -1.0 -> 0
    assert (out[..., 2] == 0).all() and (out[..., 3] == 255).all()


def test_eac_r11_samples_its_11_bit_values_and_filters_without_float_linear():
    gl = context(4)
    data = eac(100, 2, 13, [[0] * 4] * 4)  # every texel 788 / 2047
    for filt in (gl.NEAREST, gl.LINEAR):
        out = draw(gl, etc.COMPRESSED_R11_EAC, data, 4, filt=filt)
        assert (out[..., 0] == round(788 / 2047 * 255)).all(), filt  # 98.16
        assert (out[..., 3] == 255).all()


FORMAT_DATA = [
    (s3tc.COMPRESSED_RGB_S3TC_DXT1_EXT, bc1(DARK, BRIGHT, SEL) * 4),
    (s3tc.COMPRESSED_RGBA_S3TC_DXT3_EXT, (bytes(range(8)) + bc1(BRIGHT, DARK, SEL)) * 4),
    (s3tc.COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT,
     (bc3_alpha(9, 250, SEL) + bc1(BRIGHT, DARK, SEL[::-1])) * 4),
    (rgtc.COMPRESSED_RED_RGTC1_EXT, bc3_alpha(11, 200, SEL) * 4),
    (rgtc.COMPRESSED_SIGNED_RED_RGTC1_EXT, bc3_alpha(0x90, 0x60, SEL) * 4),
    (etc.COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2, individual(1) * 4),
    (etc.COMPRESSED_SRGB8_ALPHA8_ETC2_EAC, (eac(30, 5, 2, EGRID) + individual(0)) * 4),
    (etc.COMPRESSED_SIGNED_RG11_EAC, (eac(0x90, 4, 7, EGRID) + eac(20, 1, 3, EGRID)) * 4),
]  # fmt: skip


@pytest.mark.parametrize("fmt, data", FORMAT_DATA, ids=[hex(f) for f, _ in FORMAT_DATA])
def test_compiled_pipeline_draws_the_same_bytes(fmt, data):
    pytest.importorskip("numba")
    out = {}
    for compiled in (False, True):
        gl = context(8, compiled)
        out[compiled] = draw(gl, fmt, data, 8, filt=gl.LINEAR, scale=(0.5, 0.5, 0.5, 1),
                             offset=(0.5, 0.5, 0.5, 0))  # fmt: skip
    assert np.array_equal(out[False], out[True])
