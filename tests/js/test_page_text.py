"""``pywebgl.pages.text``: the 2D canvas's text for the JavaScript windows (fillText,
strokeText, measureText), Pillow coverage masks with a real font, and its command-line and
bridge forms."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from pywebgl.bridge.images import rasterize_text
from pywebgl.pages.text import Font, face_file, generic_family, load_font, rasterize


def test_family_lists_map_to_a_generic_dejavu_face() -> None:
    assert generic_family(("Arial",)) == "sans-serif"
    assert generic_family(("Times New Roman", "serif")) == "serif"
    assert generic_family(("'Courier New'",)) == "monospace"
    assert generic_family(("NoSuchFont", "monospace")) == "monospace"
    assert face_file("sans-serif", True, True) == "DejaVuSans-BoldOblique.ttf"
    assert face_file("serif", False, True) == "DejaVuSerif-Italic.ttf"
    assert face_file("monospace", False, False) == "DejaVuSansMono.ttf"


def test_a_real_font_is_found() -> None:
    from PIL import ImageFont

    font = load_font("sans-serif", False, False, 20.0)
    if not isinstance(font, ImageFont.FreeTypeFont):
        pytest.skip("no DejaVu font here (Debian fonts-dejavu-core): the built-in font is used")
    assert "DejaVu" in font.getname()[0]


def test_coverage_lies_inside_the_measured_box_and_grows_with_the_size() -> None:
    small = rasterize("1234567890", Font(("Arial",), 20 * 96 / 72))
    m = small.metrics
    h, w = small.mask.shape
    assert small.mask.max() == 255 and (small.mask > 128).sum() > 150
    ys, xs = np.nonzero(small.mask)
    # the ink, in origin coordinates, is exactly the actual bounding box
    assert small.left + xs.min() == -m["actualBoundingBoxLeft"]
    assert small.left + xs.max() + 1 == m["actualBoundingBoxRight"]
    assert small.top + ys.min() == -m["actualBoundingBoxAscent"]
    assert small.top + ys.max() + 1 == m["actualBoundingBoxDescent"]
    # digits sit on the baseline, inside the font's ascent; the advance is about the ink width
    assert 0 <= m["actualBoundingBoxDescent"] <= 1
    assert m["actualBoundingBoxAscent"] <= m["fontBoundingBoxAscent"]
    assert abs(m["width"] - (m["actualBoundingBoxRight"] + m["actualBoundingBoxLeft"])) < 6
    assert m["emHeightAscent"] + m["emHeightDescent"] == pytest.approx(20 * 96 / 72)
    big = rasterize("1234567890", Font(("Arial",), 40 * 96 / 72))
    assert big.metrics["width"] == pytest.approx(2 * m["width"], rel=0.05)
    assert (big.mask > 128).sum() > 3 * (small.mask > 128).sum()


def test_bold_is_wider_stroke_is_an_outline_and_blank_text_has_no_mask() -> None:
    regular = rasterize("Hello", Font(size=30))
    bold = rasterize("Hello", Font(size=30, bold=True))
    assert bold.metrics["width"] > regular.metrics["width"]
    outline = rasterize("O", Font(size=60), stroke=2)
    filled = rasterize("O", Font(size=60))
    assert outline.left <= filled.left - 1 and outline.mask.shape[0] >= filled.mask.shape[0] + 2
    centre = outline.mask[outline.mask.shape[0] // 2, outline.mask.shape[1] // 2]
    assert centre == 0 and outline.mask.max() == 255
    blank = rasterize(" \t", Font(size=30))
    assert blank.mask.shape == (0, 0) and blank.metrics["width"] > 0


def test_bridge_and_command_line_forms_and_their_mistakes() -> None:
    request = {"text": "Hi", "font": {"families": ["serif"], "size": 24, "italic": True}}
    pixels = rasterize_text(json.dumps(request))
    assert pixels.meta["w"] * pixels.meta["h"] == pixels.data.size > 0
    assert rasterize_text('{"text": 3}') == {
        "error": 'cannot draw text: expected {"text": string, "font": {...}}'}
    assert "error" in rasterize_text(json.dumps({"text": "x", "font": {"size": -1}}))
    assert "error" in rasterize_text("not json")
    done = subprocess.run([sys.executable, "-m", "pywebgl.pages.text"],
                          input=json.dumps(request).encode(), capture_output=True)
    assert done.returncode == 0, done.stderr
    header, _, mask = done.stdout.partition(b"\n")
    meta = json.loads(header)
    assert len(mask) == meta["w"] * meta["h"] and meta["metrics"]["width"] > 0
    bad = subprocess.run([sys.executable, "-m", "pywebgl.pages.text"], input=b'{"text": 1}',
                         capture_output=True)
    assert bad.returncode == 1 and bad.stderr.decode().startswith("pywebgl: error: ")
