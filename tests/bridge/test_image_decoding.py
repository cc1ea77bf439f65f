"""Image bytes decoded for the JavaScript windows (``pywebgl.bridge.images.decode_image``) as a
browser shows them: a JPEG turned by its EXIF Orientation tag, 16-bit PNG channels scaled."""

from __future__ import annotations

import io

import numpy as np
import pytest
from PIL import Image

from pywebgl.bridge.images import decode_image

# a 4x2 picture: red left half, blue right half; a top row lighter than the bottom one
_PICTURE = np.zeros((2, 4, 3), np.uint8)
_PICTURE[:, :2, 0] = 255
_PICTURE[:, 2:, 2] = 255
_PICTURE[0, :, 1] = 255


def _jpeg(pixels: np.ndarray, orientation: int) -> bytes:
    image = Image.fromarray(pixels, "RGB")
    exif = Image.Exif()
    exif[0x0112] = orientation  # Orientation
    out = io.BytesIO()
    image.save(out, "JPEG", quality=100, subsampling=0, exif=exif)
    return out.getvalue()


def _decoded(data: bytes) -> np.ndarray:
    pixels = decode_image(data)
    assert not isinstance(pixels, dict), pixels
    return pixels.data.reshape(pixels.meta["h"], pixels.meta["w"], 4)


@pytest.mark.parametrize(("orientation", "turn"), [
    (1, lambda a: a),
    (3, lambda a: np.rot90(a, 2)),
    (6, lambda a: np.rot90(a, -1)),  # shown turned 90 degrees clockwise
    (8, lambda a: np.rot90(a, 1)),
    (2, lambda a: a[:, ::-1]),
])
def test_jpeg_is_turned_as_its_exif_orientation_says(orientation, turn):
    got = _decoded(_jpeg(_PICTURE, orientation))
    want = turn(_PICTURE)
    assert got.shape[:2] == want.shape[:2]
    # JPEG is lossy: within 12 of each channel at these flat colours
    assert np.abs(got[..., :3].astype(int) - want.astype(int)).max() <= 12
    assert (got[..., 3] == 255).all()


def test_16_bit_grey_png_scales_to_8_bits():
    grey = Image.fromarray(np.full((1, 2), 0x4040, np.uint16))
    out = io.BytesIO()
    grey.save(out, "PNG")
    got = _decoded(out.getvalue())
    assert got.tolist() == [[[0x40, 0x40, 0x40, 255], [0x40, 0x40, 0x40, 255]]]


def test_undecodable_bytes_are_an_error_message():
    error = decode_image(b"not an image")
    assert isinstance(error, dict)
    assert "cannot decode image" in error["error"]
