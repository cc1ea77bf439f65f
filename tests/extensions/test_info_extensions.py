"""``pywebgl info`` lists every extension and the limits/parameters the extensions add, read
through getExtension + getParameter at run time (so it follows what has landed)."""

from __future__ import annotations

from pywebgl.webgl import Canvas, info
from pywebgl.webgl.extensions import REGISTRY, Extension, ExtensionObject


def test_the_report_lists_every_extension_and_their_parameters():
    text = info.report()
    names = Canvas(1, 1).getContext("webgl").getSupportedExtensions()
    assert f"extensions ({len(names)}):" in text
    for name in names:
        assert f"\n  {name}\n" in text + "\n"
    assert "WEBGL_debug_renderer_info.UNMASKED_VENDOR_WEBGL" in text
    assert "EXT_disjoint_timer_query.QUERY_COUNTER_BITS_EXT (TIMESTAMP_EXT)     64" in text


class _LimitExtension(ExtensionObject):
    MAX_WIDGETS_TEST = 0x7FF0  # answered by getParameter once enabled
    MAX_UNANSWERED_TEST = 0x7FF1  # not a pname the context knows: left out
    _parameters = {0x7FF0: lambda ctx: 12}


def test_a_new_extensions_limit_is_read_at_run_time(monkeypatch):
    monkeypatch.setitem(REGISTRY, "TEST_limit_extension", Extension("TEST_limit_extension",
                                                                    _LimitExtension))
    gl = Canvas(1, 1).getContext("webgl")
    added = dict(info.extension_parameters(gl))
    assert added["TEST_limit_extension.MAX_WIDGETS_TEST"] == 12
    assert "TEST_limit_extension.MAX_UNANSWERED_TEST" not in added
    assert gl.getError() == 0
