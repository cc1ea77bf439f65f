"""SVG images for `<img>` and `createImageBitmap`: a small rasterizer of SVG's basic shapes.

Pillow reads no SVG, and the pages that upload one (the Khronos textures/svg_image pages,
texture-upload-size) draw with the basic shapes of SVG 1.1 chapter 9. This renders those:
``<svg>`` with ``width``/``height`` (px or unitless) and ``viewBox`` (``preserveAspectRatio``
xMidYMid meet, SVG 1.1 section 7.8), ``<g>``, ``<rect>`` (``rx``/``ry``), ``<circle>``,
``<ellipse>``, ``<line>``, ``<polygon>``, ``<polyline>``, with ``fill``, ``fill-opacity``,
``stroke``, ``stroke-width``, ``stroke-opacity`` and ``opacity`` as attributes or in ``style``,
inherited through groups. Shapes are drawn 4x supersampled and box-filtered (edges on pixel
boundaries stay exact), each composited source-over in document order.

Anything else that draws (``path``, ``text``, ``image``, gradients, transforms) is refused
with :class:`SvgError` rather than drawn wrong: the page sees the image fail to load.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from typing import Any

import numpy as np

MAX_SIDE = 8192  # pixels per side of a rasterized SVG
SUPERSAMPLE = 4
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_INHERITED = ("fill", "fill-opacity", "stroke", "stroke-width", "stroke-opacity")
_SHAPES = {"rect", "circle", "ellipse", "line", "polygon", "polyline"}
_IGNORED = {"title", "desc", "metadata", "style"}  # never drawn


class SvgError(ValueError):
    """An SVG this rasterizer cannot draw faithfully."""


def looks_like_svg(data: bytes) -> bool:
    head = data[:2048].lstrip().lower()
    return head.startswith((b"<svg", b"<?xml", b"<!doctype svg")) and b"<svg" in head


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _length(text: str | None, default: float | None = None) -> float | None:
    if text is None:
        return default
    match = re.fullmatch(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(px)?\s*", text)
    if not match:
        raise SvgError(f"unsupported SVG length {text!r}")
    return float(match.group(1))


def _style(element: ET.Element, inherited: dict[str, str]) -> dict[str, str]:
    style = dict(inherited)
    for name in (*_INHERITED, "opacity"):
        if name in element.attrib:
            style[name] = element.attrib[name].strip()
    for item in element.attrib.get("style", "").split(";"):
        if ":" in item:
            key, value = item.split(":", 1)
            style[key.strip()] = value.strip()
    return style


def _color(text: str, opacity: float) -> tuple[int, int, int, int] | None:
    """A paint value -> RGBA bytes, or None for ``none``."""
    from PIL import ImageColor

    text = text.strip().lower()
    if text in ("none", "transparent"):
        return None
    if text == "currentcolor":
        text = "black"
    alpha = 1.0
    match = re.fullmatch(r"rgba\(([^,]+),([^,]+),([^,]+),([^)]+)\)", text.replace(" ", ""))
    if match:
        text = f"rgb({match.group(1)},{match.group(2)},{match.group(3)})"
        alpha = float(match.group(4))
    try:
        r, g, b = ImageColor.getrgb(text)[:3]
    except ValueError as exc:
        raise SvgError(f"unsupported SVG colour {text!r}") from exc
    a = round(255 * min(max(alpha * opacity, 0.0), 1.0))
    return (r, g, b, a) if a else None


def _points(text: str) -> list[tuple[float, float]]:
    values = [float(v) for v in _NUMBER.findall(text)]
    return list(zip(values[0::2], values[1::2], strict=False))


def _canvas_size(root: ET.Element, width: int | None, height: int | None) -> tuple[int, int]:
    view = [float(v) for v in _NUMBER.findall(root.attrib.get("viewBox", ""))]
    w = _length(root.attrib.get("width"))
    h = _length(root.attrib.get("height"))
    if w is None and h is None and len(view) == 4:
        # no natural size (HTML: an image with only a viewBox has none); the caller's size
        w, h = width, height
    elif w is None and len(view) == 4 and view[3]:
        w = h * view[2] / view[3]  # type: ignore[operator]
    elif h is None and len(view) == 4 and view[2]:
        h = w * view[3] / view[2]
    if width is not None and height is not None:
        w, h = width, height
    if w is None or h is None:
        return 0, 0
    size = (round(w), round(h))
    if min(size) < 0 or max(size) > MAX_SIDE:
        raise SvgError(f"SVG size {size[0]}x{size[1]} outside 0..{MAX_SIDE}")
    return size


def rasterize_svg(data: bytes, width: int | None = None, height: int | None = None) -> np.ndarray:
    """SVG bytes -> (h, w, 4) straight RGBA uint8, top row first, at its natural size or at
    ``width`` x ``height`` (the viewBox scaled into it). An SVG with no natural size and no
    size given is 0x0."""
    from PIL import Image, ImageDraw

    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        raise SvgError(f"malformed SVG: {exc}") from exc
    if _local(root.tag) != "svg":
        raise SvgError("not an SVG document")
    w, h = _canvas_size(root, width, height)
    if not w or not h:
        return np.zeros((h, w, 4), np.uint8)
    scale_x = scale_y = float(SUPERSAMPLE)
    offset_x = offset_y = 0.0
    view = [float(v) for v in _NUMBER.findall(root.attrib.get("viewBox", ""))]
    if len(view) == 4 and view[2] > 0 and view[3] > 0:
        fit = min(w / view[2], h / view[3])  # xMidYMid meet
        scale_x = scale_y = fit * SUPERSAMPLE
        offset_x = ((w - view[2] * fit) / 2 - view[0] * fit) * SUPERSAMPLE
        offset_y = ((h - view[3] * fit) / 2 - view[1] * fit) * SUPERSAMPLE
    big = (w * SUPERSAMPLE, h * SUPERSAMPLE)
    out = Image.new("RGBA", big, (0, 0, 0, 0))

    def xy(x: float, y: float) -> tuple[float, float]:
        return (x * scale_x + offset_x, y * scale_y + offset_y)

    def paint(draw_shape: Any, color: tuple[int, int, int, int]) -> None:
        nonlocal out
        mask = Image.new("L", big, 0)
        draw_shape(ImageDraw.Draw(mask))
        layer = Image.new("RGBA", big, color[:3] + (0,))
        layer.putalpha(mask.point(lambda v, a=color[3]: v * a // 255))
        out = Image.alpha_composite(out, layer)

    def visit(element: ET.Element, inherited: dict[str, str], opacity: float) -> None:
        for child in element:
            tag = _local(child.tag)
            if tag in _IGNORED:
                continue
            if "transform" in child.attrib:
                raise SvgError("SVG transforms are not supported")
            style = _style(child, inherited)
            alpha = opacity * float(style.pop("opacity", "1"))
            if tag == "g":
                visit(child, style, alpha)
            elif tag in _SHAPES:
                shape(tag, child.attrib, style, alpha)
            else:
                raise SvgError(f"SVG element <{tag}> is not supported")

    def shape(tag: str, a: dict[str, str], style: dict[str, str], alpha: float) -> None:
        num = lambda name: _length(a.get(name), 0.0) or 0.0  # noqa: E731
        fill = _color(style.get("fill", "black"), alpha * float(style.get("fill-opacity", "1")))
        stroke = _color(style.get("stroke", "none"),
                        alpha * float(style.get("stroke-opacity", "1")))
        stroke_w = max(1, round((_length(style.get("stroke-width"), 1.0) or 0.0) * scale_x))
        if tag == "rect":
            x0, y0 = xy(num("x"), num("y"))
            x1, y1 = xy(num("x") + num("width"), num("y") + num("height"))
            if x1 <= x0 or y1 <= y0:
                return
            box = (x0, y0, x1 - 1, y1 - 1)  # Pillow's box is inclusive
            radius = max(num("rx"), num("ry")) * scale_x
            if radius:
                draws = [(fill, lambda d: d.rounded_rectangle(box, radius, fill=255)),
                         (stroke, lambda d: d.rounded_rectangle(box, radius, outline=255,
                                                                 width=stroke_w))]
            else:
                draws = [(fill, lambda d: d.rectangle(box, fill=255)),
                         (stroke, lambda d: d.rectangle(box, outline=255, width=stroke_w))]
        elif tag in ("circle", "ellipse"):
            rx = num("r") if tag == "circle" else num("rx")
            ry = num("r") if tag == "circle" else num("ry")
            x0, y0 = xy(num("cx") - rx, num("cy") - ry)
            x1, y1 = xy(num("cx") + rx, num("cy") + ry)
            if x1 <= x0 or y1 <= y0:
                return
            box = (x0, y0, x1 - 1, y1 - 1)
            draws = [(fill, lambda d: d.ellipse(box, fill=255)),
                     (stroke, lambda d: d.ellipse(box, outline=255, width=stroke_w))]
        elif tag == "line":
            ends = [xy(num("x1"), num("y1")), xy(num("x2"), num("y2"))]
            draws = [(stroke, lambda d: d.line(ends, fill=255, width=stroke_w))]
        else:
            pts = [xy(x, y) for x, y in _points(a.get("points", ""))]
            if len(pts) < 2:
                return
            closed = pts + pts[:1] if tag == "polygon" else pts
            draws = [(fill, lambda d: d.polygon(pts, fill=255)),
                     (stroke, lambda d: d.line(closed, fill=255, width=stroke_w))]
        for color, draw_shape in draws:
            if color is not None:
                paint(draw_shape, color)

    root_style = _style(root, {})
    visit(root, root_style, float(root_style.pop("opacity", "1")))
    # box filter on premultiplied colour, so a half-covered edge keeps its colour
    small = out.convert("RGBa").reduce(SUPERSAMPLE).convert("RGBA")
    return np.ascontiguousarray(np.asarray(small, dtype=np.uint8))
