"""SVG images for <img>/createImageBitmap sources: the basic shapes of SVG 1.1 chapter 9
rasterized at the natural size or a requested one, over the bridge's decode operation; what
cannot be drawn faithfully is an error (the page's image fails to load), never wrong pixels."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.bridge.images import decode_image
from pywebgl.bridge.svg import SvgError, looks_like_svg, rasterize_svg

NS = "xmlns='http://www.w3.org/2000/svg'"


def svg(body: str, attrs: str = "width='4' height='4'") -> bytes:
    return f"<?xml version='1.0'?>\n<svg {NS} {attrs}>{body}</svg>".encode()


def test_rectangles_on_the_pixel_grid_are_exact():
    data = svg("<rect fill='#f00' width='4' height='2'/><rect fill='#0f0' y='2' width='4' "
               "height='2'/>")
    rgba = rasterize_svg(data)
    assert rgba.shape == (4, 4, 4)
    assert (rgba[:2] == [255, 0, 0, 255]).all() and (rgba[2:] == [0, 255, 0, 255]).all()


def test_view_box_scales_into_the_requested_size():
    data = svg("<rect width='50' height='50' fill='blue'/>"
               "<rect x='50' y='50' width='50' height='50' fill='yellow'/>", "viewBox='0 0 100 100'")
    assert rasterize_svg(data).shape == (0, 0, 4)  # no natural size
    rgba = rasterize_svg(data, 10, 10)
    assert rgba[2, 2].tolist() == [0, 0, 255, 255]
    assert rgba[7, 7].tolist() == [255, 255, 0, 255]
    assert rgba[2, 7].tolist() == [0, 0, 0, 0]
    # meet: a 20x10 box keeps the square centred, the sides transparent
    wide = rasterize_svg(data, 20, 10)
    assert wide[2, 7].tolist() == [0, 0, 255, 255] and wide[5, 1].tolist() == [0, 0, 0, 0]


def test_opacity_and_groups_combine():
    data = svg("<g fill='#00f' opacity='0.5'><rect width='4' height='4' fill-opacity='0.5'/></g>")
    assert rasterize_svg(data)[1, 1].tolist() == [0, 0, 255, 64]
    over = svg("<rect width='4' height='4' fill='#f00'/>"
               "<rect width='4' height='4' style='fill: rgba(0, 0, 255, 0.5)'/>")
    r, g, b, a = rasterize_svg(over)[0, 0].tolist()
    assert a == 255 and abs(r - 128) <= 1 and abs(b - 128) <= 1 and g == 0


def test_circle_edges_are_antialiased_but_keep_their_colour():
    rgba = rasterize_svg(svg("<circle cx='8' cy='8' r='6' fill='#0f0'/>", "width='16' height='16'"))
    assert rgba[8, 8].tolist() == [0, 255, 0, 255] and rgba[0, 0].tolist() == [0, 0, 0, 0]
    edge = rgba[(rgba[..., 3] > 0) & (rgba[..., 3] < 255)]
    assert len(edge) >= 8 and (edge[:, :3] == [0, 255, 0]).all()


@pytest.mark.parametrize("body", ["<path d='M0 0 L4 4'/>", "<text>hi</text>",
                                  "<rect width='4' height='4' transform='rotate(45)'/>"])
def test_what_it_cannot_draw_is_refused(body):
    with pytest.raises(SvgError):
        rasterize_svg(svg(body))
    assert "cannot decode SVG" in decode_image(svg(body))["error"]


def test_decode_operation_marks_svg_and_takes_a_size():
    data = svg("<rect width='4' height='4' fill='white'/>")
    assert looks_like_svg(data) and not looks_like_svg(b"\x89PNG\r\n")
    pixels = decode_image(data, 8, 6)
    assert pixels.meta == {"w": 8, "h": 6, "svg": True}
    # without a viewBox the drawing is not scaled: user units stay pixels (SVG 1.1 7.7)
    assert np.all(pixels.data[:4, :4] == 255) and not pixels.data[4:].any()
    assert "error" in decode_image(b"<svg " + NS.encode() + b"><rect")  # malformed XML
