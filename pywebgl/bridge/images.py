"""Utility work the Node side asks Python for: decoding image files with Pillow (SVG with
``svg.py``) and drawing a 2D canvas's text (``pywebgl.pages.text``)."""

from __future__ import annotations

import numpy as np

from pywebgl.bridge.wire import Pixels


def decode_image(data: bytes, width: int | None = None,
                 height: int | None = None) -> Pixels | dict[str, str]:
    """PNG/JPEG/GIF/... bytes -> straight RGBA pixels, top row first, decoded as the lessons'
    asset files are (the first frame of an animation, the EXIF orientation applied, 16-bit
    channels scaled to 8 bits, transparent GIF pixels as (0, 0, 0, 0)); ``{"error": message}``
    when they are not an image. An SVG is rasterized (``svg.rasterize_svg``) at its natural
    size or at ``width`` x ``height`` when given (an SVG with no natural size is 0x0 without
    them); its pixels carry ``"svg": true``."""
    from pywebgl.bridge.svg import SvgError, looks_like_svg, rasterize_svg
    from pywebgl.lessons.assets import AssetError, decode_image_bytes

    if looks_like_svg(data):
        try:
            rgba = rasterize_svg(data, width, height)
        except SvgError as exc:
            return {"error": f"cannot decode SVG image: {exc}"}
        return Pixels(rgba, {"w": int(rgba.shape[1]), "h": int(rgba.shape[0]), "svg": True})
    try:
        image = decode_image_bytes(data)
    except AssetError as exc:
        return {"error": f"cannot decode image: {exc}"}
    rgba = np.ascontiguousarray(np.asarray(image, dtype=np.uint8))
    return Pixels(rgba, {"w": int(rgba.shape[1]), "h": int(rgba.shape[0])})


def rasterize_text(request: str) -> Pixels | dict[str, str]:
    """A 2D canvas's text (``pywebgl.pages.text``): the coverage mask as raw bytes with its
    size, offset and TextMetrics; ``{"error": message}`` for a malformed request."""
    import json

    from pywebgl.pages.text import rasterize_request

    try:
        raster = rasterize_request(json.loads(request))
    except ValueError as exc:  # json.JSONDecodeError is a ValueError
        return {"error": f"cannot draw text: {exc}"}
    return Pixels(raster.mask, raster.header())
