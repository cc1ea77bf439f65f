"""pywebgl's BPTC and ASTC decoders against Chromium's pixels for rows of random blocks
(``bptc_astc_chromium.py``, data/bptc_astc_chromium.npz): BC7 byte for byte, BC6H and linear
ASTC within one 8-bit step, sRGB ASTC within one sRGB code, the error colour where Chromium
shows it."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.webgl.compressed import astc, bptc
from tests.differential.harness import skip_unless_live_browser

from .bptc_astc_chromium import blocks, cases, chromium_pixels, load

MAGENTA = [255, 0, 255, 255]


def srgb_to_linear8(encoded: np.ndarray) -> np.ndarray:
    c = encoded / 255.0
    return np.round(np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4) * 255)


def test_bc7_random_blocks_match_chromium_exactly():
    fmt = bptc.COMPRESSED_RGBA_BPTC_UNORM_EXT
    row = blocks(fmt)
    np.testing.assert_array_equal(bptc.decode_bc7(row, 4 * len(row), 4), load()[fmt])


def test_bc6h_unsigned_random_blocks_match_chromium():
    fmt = bptc.COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT
    row = blocks(fmt)
    ours = np.round(np.clip(bptc.decode_bc6h_unsigned(row, 4 * len(row), 4), 0.0, 1.0) * 255)
    # half float -> 8-bit colour buffer: one step for the conversion's rounding
    assert np.abs(ours - load()[fmt]).max() <= 1


@pytest.mark.parametrize("srgb", [False, True], ids=["linear", "srgb"])
def test_astc_random_blocks_match_chromium_in_every_footprint(srgb):
    stored = load()
    for enum, name, bw, bh, is_srgb, _fn in astc.ROWS:
        if is_srgb != srgb:
            continue
        row = blocks(enum)
        theirs = stored[enum].astype(int)
        ours = astc.decode(row, bw * len(row), bh, bw, bh, srgb).astype(int)
        assert (ours != MAGENTA).any(axis=-1).sum() > bw * bh, name  # some legal blocks
        # UNORM16 -> 8 bits: one step for the rounding
        assert np.abs(ours[..., 3] - theirs[..., 3]).max() <= 1, name
        if not srgb:
            assert np.abs(ours - theirs).max() <= 1, name
            continue
        # Chromium samples sRGB texels decoded to linear.  pywebgl keeps the top 8 bits of the
        # sRGB value (KDFS "Weight Application"); SwiftShader lands a neighbouring sRGB code
        # for a few texels, so allow one code either side (plus rounding).
        rgb = ours[..., :3]
        lo = srgb_to_linear8(np.maximum(rgb - 1, 0)) - 1
        hi = srgb_to_linear8(np.minimum(rgb + 1, 255)) + 1
        assert ((lo <= theirs[..., :3]) & (theirs[..., :3] <= hi)).all(), name


def test_stored_pixels_are_what_chromium_draws():
    skip_unless_live_browser()
    live, stored = chromium_pixels(), load()
    assert sorted(live) == sorted(stored) == sorted(cases())
    for fmt, px in live.items():
        np.testing.assert_array_equal(px, stored[fmt], err_msg=hex(fmt))
