"""Encode a canvas bitmap for ``toDataURL``/``toBlob``: ``python3 -m pywebgl.pages.encode
TYPE WIDTH HEIGHT [QUALITY] < rgba``.

Reads ``WIDTH*HEIGHT*4`` bytes of straight RGBA (rows top-down) on stdin and writes the file's
bytes on stdout: ``image/jpeg`` (Pillow, quality ``QUALITY`` in 0..1, default 0.92 as
browsers use) or ``image/png``.  A format without alpha gets the bitmap composited onto
solid black first (HTML, "serialising bitmaps to a file").  Bad arguments or input exit with
status 1 and one line on stderr.
"""

from __future__ import annotations

import io
import sys

import numpy as np

DEFAULT_JPEG_QUALITY = 0.92


def encode(rgba: np.ndarray, mime: str, quality: float | None = None) -> bytes:
    """The ``mime`` file of ``rgba`` (uint8 (h, w, 4), straight alpha, rows top-down)."""
    from PIL import Image

    buffer = io.BytesIO()
    if mime == "image/png":
        Image.fromarray(rgba, "RGBA").save(buffer, format="PNG")
    elif mime == "image/jpeg":
        alpha = rgba[..., 3:4].astype(np.uint32)
        on_black = ((rgba[..., :3].astype(np.uint32) * alpha + 127) // 255).astype(np.uint8)
        q = DEFAULT_JPEG_QUALITY if quality is None or not 0 <= quality <= 1 else quality
        Image.fromarray(on_black, "RGB").save(buffer, format="JPEG", quality=round(q * 100))
    else:
        raise ValueError(f"unsupported image type {mime!r} (image/png, image/jpeg)")
    return buffer.getvalue()


def main(argv: list[str]) -> int:
    try:
        mime, width, height = argv[0], int(argv[1]), int(argv[2])
        quality = float(argv[3]) if len(argv) > 3 else None
        data = sys.stdin.buffer.read()
        if width < 1 or height < 1 or len(data) != width * height * 4:
            raise ValueError(f"expected {width}x{height} RGBA pixels, got {len(data)} bytes")
        pixels = np.frombuffer(data, dtype=np.uint8).reshape(height, width, 4)
        out = encode(pixels, mime, quality)
    except (IndexError, ValueError) as exc:
        print(f"pywebgl: error: {exc}", file=sys.stderr)
        return 1
    sys.stdout.buffer.write(out)
    sys.stdout.buffer.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
