"""Chromium's pixels for rows of random BPTC and ASTC blocks: what
test_bptc_astc_decoding_matches_chromium compares pywebgl's decoders with.

Each case is one texture a row of seeded random blocks wide (BC7 and BC6H: 96 blocks; ASTC:
200 blocks of each of the 28 formats, mostly illegal, so the error colour is checked as well
as a few dozen legal blocks), drawn NEAREST on a canvas of its size and read back.  Record
again (headless Chromium, ANGLE on SwiftShader) with
``python3 -m tests.extensions.bptc_astc_chromium``."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pywebgl.webgl.compressed import astc, bptc
from tests.differential.compare import load_pixels, save_pixels
from tests.differential.harness import chromium_page
from tests.extensions.compressed_chromium import draw_in_chromium

DATA = Path(__file__).parent / "data" / "bptc_astc_chromium.npz"


def cases() -> dict[int, tuple[str, int, int, int]]:
    """format -> (extension, block width, block height, blocks in the row)."""
    out = {bptc.COMPRESSED_RGBA_BPTC_UNORM_EXT: (bptc.EXTENSION_NAME, 4, 4, 96),
           bptc.COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT: (bptc.EXTENSION_NAME, 4, 4, 96)}  # fmt: skip
    for enum, _name, bw, bh, _srgb, _fn in astc.ROWS:
        out[enum] = (astc.EXTENSION_NAME, bw, bh, 200)
    return out


def blocks(fmt: int) -> np.ndarray:
    """The seeded random row of blocks for ``fmt``: uint8 (blocks, 16)."""
    count = cases()[fmt][3]
    return np.random.default_rng([5, fmt]).integers(0, 256, (count, 16), dtype=np.uint8)


def chromium_pixels() -> dict[int, np.ndarray]:
    """Draw every case in headless Chromium: {format: uint8 (h, w, 4), row 0 = texture row 0}."""
    with chromium_page() as page:
        return {fmt: draw_in_chromium(page, [ext], fmt, bw * count, bh, blocks(fmt))
                for fmt, (ext, bw, bh, count) in cases().items()}


def load() -> dict[int, np.ndarray]:
    return load_pixels(DATA)


def main() -> None:
    save_pixels(chromium_pixels(), DATA)


if __name__ == "__main__":
    main()
