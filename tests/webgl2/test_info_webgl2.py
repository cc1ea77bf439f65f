"""``pywebgl info --webgl2``: the strings, the limits WebGL 2 adds and the WebGL 2 extension
list, as a WebGL 2 context reports them; plain ``pywebgl info`` stays WebGL 1's."""

from __future__ import annotations

from pywebgl import cli
from pywebgl.webgl import Canvas, info


def test_webgl2_report_has_its_strings_limits_and_extensions():
    text = info.report(webgl2=True)
    assert "VERSION: WebGL 2.0 (pywebgl)" in text
    assert "SHADING_LANGUAGE_VERSION: WebGL GLSL ES 3.00" in text
    assert "limits WebGL 2 adds:" in text
    line = next(s for s in text.splitlines() if s.strip().startswith("MAX_3D_TEXTURE_SIZE"))
    assert line.split()[-1] == "2048"
    names = Canvas(1, 1).getContext("webgl2").getSupportedExtensions()
    assert f"extensions ({len(names)}):" in text and "  EXT_color_buffer_float" in text
    assert "ANGLE_instanced_arrays" not in text


def test_plain_info_stays_webgl1():
    text = info.report()
    assert "VERSION: WebGL 1.0 (pywebgl)" in text and "limits WebGL 2 adds:" not in text


def test_cli_flag(capsys):
    assert cli.main(["info", "--webgl2"]) == 0
    out = capsys.readouterr().out
    assert "VERSION: WebGL 2.0" in out and "MAX_ARRAY_TEXTURE_LAYERS" in out
