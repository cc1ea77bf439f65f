"""Text for the JavaScript windows' 2D canvas: ``fillText``/``strokeText`` coverage masks and
``measureText`` metrics, rasterized by Pillow with a real font (DejaVu, Debian
``fonts-dejavu-core``).

``rasterize(text, font)`` returns the glyphs' coverage (uint8, 0..255) positioned relative to
the text's origin on the alphabetic baseline at the start of the advance, and the
TextMetrics numbers (HTML "Drawing text to the bitmap", "measureText") the JavaScript side
needs to align it (``textAlign`` moves the origin by the advance width, ``textBaseline`` by
the em box or font box).  The shim composites the mask with its fill or stroke style.

``python3 -m pywebgl.pages.text < request.json`` is the same for a Node process without the
bridge: stdin ``{"text": ..., "font": {...}, "stroke": width?}``, stdout one JSON line (the
metrics, mask size and offset) then ``w*h`` mask bytes.  Bad input exits with status 1 and
one line on stderr.
"""

from __future__ import annotations

import functools
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

FONT_DIRS = (
    "/usr/share/fonts/truetype/dejavu",
    "/usr/share/fonts/dejavu",
    "/usr/local/share/fonts",
    "/Library/Fonts",
)
# CSS generic family -> DejaVu face stem; named families map to the generic they resemble.
FACES = {"sans-serif": "DejaVuSans", "serif": "DejaVuSerif", "monospace": "DejaVuSansMono"}
SERIF_NAMES = ("serif", "times", "georgia", "garamond", "cambria", "palatino", "book antiqua")
MONO_NAMES = ("monospace", "courier", "consolas", "menlo", "monaco", "mono")
MAX_SIZE_PX = 1024.0  # larger fonts are drawn at this size (a canvas is rarely bigger)
MAX_TEXT = 4096  # characters per call


@dataclass(frozen=True)
class Font:
    """The parts of a CSS font the rasterizer uses (the JavaScript side parses the shorthand)."""

    families: tuple[str, ...] = ("sans-serif",)
    size: float = 10.0  # px
    bold: bool = False
    italic: bool = False

    @classmethod
    def from_json(cls, value: Any) -> Font:
        if not isinstance(value, dict):
            raise ValueError("font must be an object")
        families = value.get("families", ["sans-serif"])
        if isinstance(families, str):
            families = [families]
        if not isinstance(families, list) or not all(isinstance(f, str) for f in families):
            raise ValueError("font.families must be a list of strings")
        size = value.get("size", 10.0)
        if not isinstance(size, (int, float)) or not math.isfinite(size) or size < 0:
            raise ValueError(f"font.size must be a finite number >= 0, not {size!r}")
        return cls(tuple(families) or ("sans-serif",), float(size), bool(value.get("bold")),
                   bool(value.get("italic")))


def generic_family(families: tuple[str, ...]) -> str:
    """The generic family (sans-serif, serif or monospace) drawn for a CSS family list: the
    first name that names or resembles one; sans-serif otherwise (so Arial, Helvetica)."""
    for name in families:
        key = name.strip().strip("'\"").lower()
        if any(word in key for word in MONO_NAMES):
            return "monospace"
        if key == "sans-serif" or "sans" in key:
            return "sans-serif"
        if any(word in key for word in SERIF_NAMES):
            return "serif"
    return "sans-serif"


def face_file(generic: str, bold: bool, italic: bool) -> str:
    """The DejaVu file name of a face, e.g. ``DejaVuSans-BoldOblique.ttf``."""
    stem = FACES[generic]
    slant = ("Italic" if generic == "serif" else "Oblique") if italic else ""
    style = ("Bold" if bold else "") + slant
    return f"{stem}-{style}.ttf" if style else f"{stem}.ttf"


@functools.lru_cache(maxsize=64)
def load_font(generic: str, bold: bool, italic: bool, size: float) -> Any:
    """A Pillow font for the face at ``size`` px: the DejaVu file from a font directory or
    Pillow's own search, else Pillow's built-in font at that size."""
    from PIL import ImageFont

    name = face_file(generic, bold, italic)
    candidates = [str(Path(d) / name) for d in FONT_DIRS if (Path(d) / name).is_file()]
    candidates.append(name)  # Pillow searches the system font directories itself
    for candidate in candidates:
        try:
            return ImageFont.truetype(candidate, size=size)
        except OSError:
            continue
    return ImageFont.load_default(size=size)


@dataclass
class TextRaster:
    """Coverage of ``text`` drawn with its origin (alphabetic baseline, start) at (0, 0):
    ``mask[row, col]`` covers pixel (``left + col``, ``top + row``), y growing down."""

    mask: np.ndarray  # uint8 (h, w)
    left: int
    top: int
    metrics: dict[str, float]

    def header(self) -> dict[str, Any]:
        h, w = self.mask.shape
        return {"w": int(w), "h": int(h), "left": self.left, "top": self.top,
                "metrics": self.metrics}


def rasterize(text: str, font: Font, stroke: float = 0.0) -> TextRaster:
    """The coverage mask and TextMetrics of ``text`` in ``font`` (HTML text preparation
    algorithm: tabs and newlines become spaces).  With ``stroke`` > 0 (a line width in px)
    the mask is the glyph outlines' band instead (``strokeText``): the glyphs grown by half
    the width minus the glyphs shrunk by it."""
    from PIL import Image, ImageChops, ImageDraw, ImageFilter

    text = "".join(" " if c in "\t\n\f\r" else c for c in str(text)[:MAX_TEXT])
    size = min(font.size, MAX_SIZE_PX)
    generic = generic_family(font.families)
    pil_font = load_font(generic, font.bold, font.italic, max(size, 1.0))
    scale = size / max(size, 1.0)  # sizes below 1 px: metrics scaled, nothing visible drawn
    ascent, descent = (float(v) for v in pil_font.getmetrics())
    width = float(pil_font.getlength(text)) if text else 0.0
    # Pillow's box holds the glyph cells; the ink inside it gives the actual bounding box
    grow = max(1, round(stroke / 2)) if stroke > 0 else 0
    if text.strip() and size >= 1.0:
        left, top, right, bottom = pil_font.getbbox(text, anchor="ls")
        left, top, right, bottom = left - grow, top - grow, right + grow, bottom + grow
    else:
        left = top = right = bottom = 0
    mask = np.zeros((0, 0), np.uint8)
    ink = (0, 0, 0, 0)  # left, top, right, bottom of the fill's ink, from the origin
    if right > left and bottom > top:
        fill = Image.new("L", (right - left, bottom - top), 0)
        ImageDraw.Draw(fill).text((-left, -top), text, fill=255, font=pil_font, anchor="ls")
        mask = np.asarray(fill, dtype=np.uint8).copy()
        rows, cols = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
        if rows.size:
            ink = (left + int(cols[0]), top + int(rows[0]), left + int(cols[-1]) + 1,
                   top + int(rows[-1]) + 1)
        if grow:  # the outline band: the glyphs grown by `grow` minus the glyphs shrunk by it
            inner = fill.filter(ImageFilter.MinFilter(2 * grow + 1))
            outer = Image.new("L", fill.size, 0)
            ImageDraw.Draw(outer).text((-left, -top), text, fill=255, font=pil_font, anchor="ls",
                                       stroke_width=grow, stroke_fill=255)
            mask = np.asarray(ImageChops.subtract(outer, inner), dtype=np.uint8).copy()
    # the em box: the font's ascent:descent split of one em (CSS em square)
    em_ascent = size * ascent / (ascent + descent) if ascent + descent > 0 else size * 0.8
    metrics = {
        "width": width * scale,
        "actualBoundingBoxLeft": float(-ink[0]) * scale,
        "actualBoundingBoxRight": float(ink[2]) * scale,
        "actualBoundingBoxAscent": float(-ink[1]) * scale,
        "actualBoundingBoxDescent": float(ink[3]) * scale,
        "fontBoundingBoxAscent": ascent * scale,
        "fontBoundingBoxDescent": descent * scale,
        "emHeightAscent": em_ascent,
        "emHeightDescent": size - em_ascent,
        "hangingBaseline": 0.8 * ascent * scale,
        "alphabeticBaseline": 0.0,
        "ideographicBaseline": -descent * scale,
    }
    if not mask.any():
        return TextRaster(np.zeros((0, 0), np.uint8), 0, 0, metrics)
    return TextRaster(mask, int(left), int(top), metrics)


@functools.lru_cache(maxsize=256)
def _cached(text: str, font: Font, stroke: float) -> TextRaster:
    return rasterize(text, font, stroke)


def rasterize_request(request: Any) -> TextRaster:
    """``rasterize`` for a decoded ``{"text": str, "font": {...}, "stroke": width?}`` request
    (cached per (text, font, stroke)); ValueError for a malformed one."""
    if not isinstance(request, dict) or not isinstance(request.get("text"), str):
        raise ValueError('expected {"text": string, "font": {...}}')
    stroke = request.get("stroke", 0)
    if not isinstance(stroke, (int, float)) or not math.isfinite(stroke) or stroke < 0:
        raise ValueError(f"stroke must be a line width >= 0, not {stroke!r}")
    return _cached(request["text"], Font.from_json(request.get("font", {})), float(stroke))


def main() -> int:
    try:
        raster = rasterize_request(json.loads(sys.stdin.buffer.read() or b"null"))
    except ValueError as exc:
        print(f"pywebgl: error: {exc}", file=sys.stderr)
        return 1
    out = sys.stdout.buffer
    out.write(json.dumps(raster.header()).encode() + b"\n")
    out.write(np.ascontiguousarray(raster.mask).tobytes())
    out.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
