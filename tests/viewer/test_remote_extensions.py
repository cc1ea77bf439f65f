"""Extension objects of a RecordingContext: their successful state-changing calls are forwarded
to the browser as ``["EXTENSION.method", args, handle?]``; queries and failed calls are not."""

from __future__ import annotations

import json

from pywebgl.renderer import NullRenderer
from pywebgl.viewer.remote import RemoteCanvas
from pywebgl.viewer.remote_extensions import FORWARDED_EXTENSION_METHODS, RecordedExtension
from pywebgl.webgl import enums as E

TIMER = "EXT_disjoint_timer_query"


def make():
    canvas = RemoteCanvas(4, 4, renderer=NullRenderer())
    return canvas.getContext("webgl")


def test_extension_calls_are_forwarded_like_the_contexts_own():
    gl = make()
    ext = gl.getExtension(TIMER)
    assert isinstance(ext, RecordedExtension)
    assert gl.getExtension(TIMER.lower()) is ext  # the same object on every call
    assert ext.TIME_ELAPSED_EXT == 0x88BF
    q = ext.createQueryEXT()
    ext.beginQueryEXT(ext.TIMESTAMP_EXT, q)  # INVALID_ENUM: not forwarded
    ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, q)
    assert ext.getQueryEXT(ext.TIME_ELAPSED_EXT, ext.CURRENT_QUERY_EXT) is q  # a query
    gl.clear(gl.COLOR_BUFFER_BIT)
    ext.endQueryEXT(ext.TIME_ELAPSED_EXT)
    ext.deleteQueryEXT(q)
    assert gl.getError() == E.INVALID_ENUM
    commands, blobs = gl.take_commands()
    assert commands == [
        ["getExtension", [TIMER]],
        ["getExtension", [TIMER.lower()]],
        [f"{TIMER}.createQueryEXT", [], q._id],
        [f"{TIMER}.beginQueryEXT", [0x88BF, {"o": q._id}]],
        ["clear", [E.COLOR_BUFFER_BIT]],
        [f"{TIMER}.endQueryEXT", [0x88BF]],
        [f"{TIMER}.deleteQueryEXT", [{"o": q._id}]],
    ]
    assert blobs == []
    json.dumps(commands)


def test_what_is_not_forwarded():
    gl = make()
    assert "WEBGL_lose_context" not in FORWARDED_EXTENSION_METHODS
    assert "getQueryEXT" not in FORWARDED_EXTENSION_METHODS[TIMER]
    gl.getExtension("WEBGL_debug_shaders").getTranslatedShaderSource(gl.createShader(gl.VERTEX_SHADER))
    gl.getExtension("KHR_parallel_shader_compile").maxShaderCompilerThreadsKHR(2)
    assert gl.getExtension("NO_such_extension") is None
    commands, _ = gl.take_commands()
    assert [c[0] for c in commands] == ["getExtension", "createShader", "getExtension"]


PAGE = """<html><body><canvas id="c" width="4" height="4"></canvas>
<script type="module">
import { Replayer } from "./webgl-replay.js";
window.r = new Replayer(document.getElementById("c"), {});
window.feed = (header) => window.r.replay(header, new ArrayBuffer(8), 0);
window.ready = true;
</script></body></html>"""


def test_the_page_replays_extension_calls_on_the_browsers_extension_objects():
    """The recorded extension calls, replayed by webgl-replay.js in headless Chromium, reach
    the browser's extension objects (a divisor set there is read back there)."""
    from pathlib import Path

    from .e2e_support import launch, require_browser

    sync_playwright = require_browser()
    static = Path(__file__).resolve().parents[2] / "pywebgl" / "viewer" / "static"
    gl = make()
    timer = gl.getExtension(TIMER)
    q = timer.createQueryEXT()
    timer.beginQueryEXT(timer.TIME_ELAPSED_EXT, q)
    gl.clear(gl.COLOR_BUFFER_BIT)
    timer.endQueryEXT(timer.TIME_ELAPSED_EXT)
    commands, _ = gl.take_commands()
    # a table extension pywebgl may not offer yet, recorded as the recorder writes it
    commands += [["getExtension", ["ANGLE_instanced_arrays"]],
                 ["ANGLE_instanced_arrays.vertexAttribDivisorANGLE", [1, 3]],
                 ["NO_such_extension.method", []]]  # fmt: skip
    with sync_playwright() as pw:
        browser = launch(pw)
        try:
            page = browser.new_page()
            page.route("http://pywebgl.test/**", lambda route: route.fulfill(
                body=PAGE if route.request.url.endswith("page.html")
                else (static / route.request.url.rsplit("/", 1)[1]).read_text(),
                content_type="text/html" if route.request.url.endswith(".html")
                else "text/javascript"))  # fmt: skip
            page.goto("http://pywebgl.test/page.html")
            page.wait_for_function("window.ready")
            report = page.evaluate("(h) => feed(h)", {"cmds": commands, "blobs": []})
            divisor = page.evaluate("() => r.gl.getVertexAttrib(1, 0x88FE)")
            query = page.evaluate(f"() => r.objects.get({q._id}) !== undefined")
        finally:
            browser.close()
    assert report["errors"] == []
    assert report["messages"] == ["NO_such_extension.method: not a WebGL function in this browser"]
    assert divisor == 3
    assert query
