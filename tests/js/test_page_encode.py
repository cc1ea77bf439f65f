"""``python3 -m pywebgl.pages.encode``: the canvas ``toDataURL`` encoder of the runtimes.

JPEG has no alpha, so the bitmap is composited onto black first (HTML, "serialising bitmaps
to a file"); PNG keeps the pixels exactly.  Mistakes are one line and status 1."""

from __future__ import annotations

import io
import subprocess
import sys

import numpy as np
from PIL import Image

from pywebgl.pages.encode import encode


def _decode(data: bytes) -> np.ndarray:
    with Image.open(io.BytesIO(data)) as image:
        return np.asarray(image.convert("RGBA"))


def test_png_keeps_the_pixels_and_jpeg_composites_onto_black() -> None:
    rgba = np.zeros((16, 32, 4), np.uint8)  # two 16x16 JPEG blocks, one colour each
    rgba[..., :] = (255, 255, 255, 128)  # white at half alpha
    rgba[:, 16:] = (10, 200, 30, 255)
    assert np.array_equal(_decode(encode(rgba, "image/png")), rgba)
    jpeg = encode(rgba, "image/jpeg")
    assert jpeg[:2] == b"\xff\xd8"
    got = _decode(jpeg).astype(int)
    assert (got[..., 3] == 255).all()
    # flat areas survive JPEG within a few levels: 255 * 128/255 = 128 on the left
    assert np.abs(got[8, 8, :3] - 128).max() <= 3
    assert np.abs(got[8, 24, :3] - (10, 200, 30)).max() <= 6


def test_the_command_line_form_and_its_mistakes() -> None:
    pixels = bytes([0, 0, 255, 255]) * 4
    done = subprocess.run([sys.executable, "-m", "pywebgl.pages.encode", "image/jpeg", "2", "2",
                           "0.5"], input=pixels, capture_output=True)  # fmt: skip
    assert done.returncode == 0 and done.stdout[:2] == b"\xff\xd8"
    for argv, message in (
        (["image/jpeg", "2", "3"], "expected 2x3 RGBA pixels, got 16 bytes"),
        (["image/gif", "2", "2"], "unsupported image type 'image/gif'"),
        (["image/png"], "pywebgl: error:"),
    ):
        done = subprocess.run([sys.executable, "-m", "pywebgl.pages.encode", *argv],
                              input=pixels, capture_output=True, text=False)  # fmt: skip
        assert done.returncode == 1
        assert message in done.stderr.decode()
        assert b"Traceback" not in done.stderr
