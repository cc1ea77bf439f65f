"""Compressed textures against Chromium: random blocks of every format (every mode occurs)
drawn through a shader, compared with what headless Chromium (ANGLE on SwiftShader) drew for
the same calls (``compressed_chromium.py``, data/compressed_chromium.npz).

S3TC, S3TC sRGB, RGTC, ETC1 and ETC2 must match byte for byte.  EAC R11/RG11 may differ by
1 in 8 bits: pywebgl maps the spec's 11-bit values exactly (v / 2047, and v / 1023 for the
signed formats), while SwiftShader stores them as 16-bit normalised values (v << 5) and adds
the unsigned formats' +4 to signed ones too; the difference never exceeds one step of the
8-bit canvas.  Opt in with PYWEBGL_BROWSER_DIFF=1 to check the stored pixels are still what
Chromium draws."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.webgl import compressed as C
from pywebgl.webgl.compressed import etc
from tests.differential.harness import skip_unless_live_browser

from .compressed_chromium import (
    EXTENSIONS,
    SIZE,
    blocks,
    chromium_pixels,
    formats,
    load,
    scale_offset,
)
from .texture_draw import draw_quad, program, texture

pytest.importorskip("pywebgl.glsl")
EAC11 = {etc.COMPRESSED_R11_EAC, etc.COMPRESSED_SIGNED_R11_EAC, etc.COMPRESSED_RG11_EAC,
         etc.COMPRESSED_SIGNED_RG11_EAC}  # fmt: skip


def pywebgl_pixels(fmt: int) -> np.ndarray:
    from pywebgl import Canvas

    gl = Canvas(SIZE, SIZE).getContext("webgl", {"antialias": False,
                                                 "preserveDrawingBuffer": True})  # fmt: skip
    for name in EXTENSIONS:
        assert gl.getExtension(name) is not None
    prog = program(gl)
    texture(gl)
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, fmt, SIZE, SIZE, 0, blocks(fmt))
    scale, offset = scale_offset(fmt)
    out = draw_quad(gl, prog, scale, offset)
    assert gl.getError() == gl.NO_ERROR
    return out


@pytest.mark.parametrize("fmt", formats(), ids=[C.FORMATS[f].name for f in formats()])
def test_pixels_match_chromium(fmt):
    ours = pywebgl_pixels(fmt).astype(int)
    theirs = load()[fmt].astype(int)
    diff = np.abs(ours - theirs)
    name = C.FORMATS[fmt].name
    if fmt in EAC11 or "BPTC_UNSIGNED_FLOAT" in name or name.startswith("COMPRESSED_RGBA_ASTC"):
        # EAC 11 bits, BC6H half floats, ASTC UNORM16: one step for the 8-bit rounding
        assert diff.max() <= 1
    elif "SRGB8_ALPHA8_ASTC" in name:
        # pywebgl keeps the top 8 bits of the sRGB value (KDFS "Weight Application") and
        # decodes on sampling; SwiftShader lands a neighbouring sRGB code for a few texels,
        # up to 2.3 linear steps near white
        assert diff.max() <= 3
    else:
        assert diff.max() == 0, f"{int((diff.max(axis=-1) > 0).sum())} pixels differ"


def test_stored_pixels_are_what_chromium_draws():
    skip_unless_live_browser()
    live, stored = chromium_pixels(), load()
    assert sorted(live) == sorted(stored)
    for fmt, px in live.items():
        assert np.array_equal(px, stored[fmt]), C.FORMATS[fmt].name
