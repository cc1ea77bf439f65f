"""Utility work the Node side asks Python for: decoding image files with Pillow."""

from __future__ import annotations

import numpy as np

from pywebgl.bridge.wire import Pixels


def decode_image(data: bytes) -> Pixels | dict[str, str]:
    """PNG/JPEG/GIF/... bytes -> straight RGBA pixels, top row first, decoded as the lessons'
    asset files are (the first frame of an animation, the EXIF orientation applied, 16-bit
    channels scaled to 8 bits, transparent GIF pixels as (0, 0, 0, 0));
    ``{"error": message}`` when they are not an image."""
    from pywebgl.lessons.assets import AssetError, decode_image_bytes

    try:
        image = decode_image_bytes(data)
    except AssetError as exc:
        return {"error": f"cannot decode image: {exc}"}
    rgba = np.ascontiguousarray(np.asarray(image, dtype=np.uint8))
    return Pixels(rgba, {"w": int(rgba.shape[1]), "h": int(rgba.shape[0])})
