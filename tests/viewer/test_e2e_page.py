"""End-to-end: the real page in headless Chromium against a fake lesson host (fast; checks
the page machinery: frames, WebGL replay, side-by-side diff, input, errors, tabs)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from .conftest import FakeHost, fake_factory, fake_thumbnail, make_fake_lesson
from .e2e_support import (
    ServerThread,
    grab,
    launch,
    new_page,
    open_lesson,
    require_browser,
    screenshot,
    wait_frames,
)


@pytest.fixture(scope="module")
def env():
    sync_playwright = require_browser()
    from pywebgl.viewer.server import create_app

    lessons = {
        "fake01": make_fake_lesson("fake01"),
        "boom": make_fake_lesson("boom", raise_after=3),
    }
    app = create_app(lessons, host_factory=fake_factory, thumbnail_renderer=fake_thumbnail, fps=30)
    with ServerThread(app) as server, sync_playwright() as pw:
        browser = launch(pw)
        try:
            yield server, browser
        finally:
            browser.close()


def test_fake_lesson_in_all_modes_input_and_errors(env):
    server, browser = env
    page = new_page(browser)
    try:
        open_lesson(page, server.url, "fake01", "software")
        # controls generated from the declaration, same ids and defaults
        assert page.is_checked("#lighting")
        assert page.input_value("#alpha") == "0.5"
        assert page.input_value("#texture") == "b"
        assert "keyCode 37" in page.inner_text("#pv-keys")
        # hold "faster" (keyCode 39): the bar grows.  Frames shown may predate the key's
        # arrival at the lesson, so wait for the bar itself before releasing the key (the
        # bar stops growing on key-up; its length is angle % 32).
        page.keyboard.down("ArrowRight")
        page.wait_for_function(
            "() => { const c = document.getElementById('pv-soft').getContext('2d');"
            " return c.getImageData(0, 15, 1, 1).data[0] === 255; }",
            timeout=10000,
        )
        page.keyboard.up("ArrowRight")
        soft = grab(page, "pv-soft")
        assert soft[15, :, 0].max() == 255
        # the checkbox turns the bar red
        page.uncheck("#lighting")
        page.wait_for_function(
            "() => { const c = document.getElementById('pv-soft').getContext('2d');"
            " const d = c.getImageData(0, 15, 1, 1).data; return d[0] === 255 && d[1] === 0; }",
            timeout=10000,
        )
        # malformed message: an error on the page, and the page keeps working
        page.evaluate("pv.ws.send('{this is not json')")
        page.wait_for_selector("#pv-errors li[data-code=bad-message]", timeout=5000)
        page.evaluate("pv.ws.send(JSON.stringify({type: 'control', id: 'nope', value: 1}))")
        page.wait_for_selector("#pv-errors li[data-code=unknown-control]", timeout=5000)
        page.check("#lighting")
        page.wait_for_function(
            "() => { const c = document.getElementById('pv-soft').getContext('2d');"
            " const d = c.getImageData(0, 15, 1, 1).data; return d[1] === 255; }",
            timeout=10000,
        )
        # switch to side by side: browser WebGL replays the same picture, difference 0
        page.check("#pv-mode-both")
        page.wait_for_function(
            "pv.state.hello.mode === 'both' && pv.state.diff !== null", timeout=10000
        )
        page.keyboard.down("ArrowRight")
        wait_frames(page, 3)
        page.keyboard.up("ArrowRight")
        wait_frames(page, 1)
        diff = page.evaluate("pv.state.diff")
        assert diff["total"] == 32 * 32 and diff["differing"] == 0, diff
        assert page.evaluate("pv.state.glErrors.length") == 0
        assert not page.evaluate("pv.state.glMessages"), page.evaluate("pv.state.glMessages")
        gl = grab(page, "pv-gl")
        np.testing.assert_array_equal(gl, grab(page, "pv-soft"))
        assert "0 of 1024 pixels differ" in page.inner_text("#pv-diff-text")
        screenshot(page, "fake-both")
        # mouse drag goes to the lesson (canvas-relative coordinates)
        left, top = page.evaluate(
            "(() => { const c = document.getElementById('pv-gl'); const r = c.getBoundingClientRect();"
            " return [r.left + c.clientLeft, r.top + c.clientTop]; })()"
        )
        page.mouse.move(left + 10, top + 20)
        page.mouse.down()
        page.mouse.move(left + 30, top + 25)
        page.mouse.up()
        # the events travel page -> websocket -> session -> lesson: poll, do not guess a delay
        for _ in range(100):
            host = FakeHost.instances[-1]
            if any(e[0] == "mouseup" for e in host.events):
                break
            page.wait_for_timeout(100)
        downs = [e for e in host.events if e[0] == "mousedown"]
        # (the browser reports whole-pixel clientX/Y, the canvas may sit at a fractional offset)
        assert downs and abs(downs[-1][1] - 10) <= 1 and abs(downs[-1][2] - 20) <= 1, downs
        assert any(e[0] == "mousemove" for e in host.events) and any(
            e[0] == "mouseup" for e in host.events
        )
    finally:
        page.close()


def test_lesson_error_shown_and_tabs_are_independent(env):
    server, browser = env
    first = new_page(browser)
    second = new_page(browser)
    try:
        open_lesson(first, server.url, "fake01", "webgl")
        second.goto(f"{server.url}lesson/boom?mode=software")
        second.wait_for_selector("#pv-errors li[data-code=lesson-error]", timeout=15000)
        assert "ZeroDivisionError" in second.inner_text("#pv-errors")
        assert server.session_count() == 2
        # the other tab is unaffected
        first.keyboard.down("ArrowRight")
        wait_frames(first, 2)
        first.keyboard.up("ArrowRight")
        second.close()
        first.wait_for_function("true")  # let the server notice
        for _ in range(50):
            if server.session_count() == 1:
                break
            first.wait_for_timeout(100)
        assert server.session_count() == 1  # closing a tab frees its state
    finally:
        first.close()
        if not second.is_closed():
            second.close()


def test_index_lists_lessons_with_thumbnails(env):
    server, browser = env
    page = new_page(browser)
    try:
        page.goto(server.url)
        page.wait_for_selector("#pv-lessons li")
        assert page.locator("#pv-lessons li").count() == 2
        assert "Draws a bar" in page.inner_text("#pv-lessons")
        page.wait_for_function("document.querySelector('.pv-thumb').naturalWidth === 8")
        links = page.eval_on_selector_all(
            "#pv-lessons a", "els => els.map(e => e.getAttribute('href'))"
        )
        assert "/lesson/fake01?mode=both" in links
    finally:
        page.close()
    assert json.loads("{}") == {}


def test_page_reconnects_and_restores_its_controls(env):
    server, browser = env
    page = new_page(browser)
    try:
        open_lesson(page, server.url, "fake01", "software")
        page.fill("#alpha", "0.125")
        page.uncheck("#lighting")
        page.wait_for_timeout(300)
        first = page.evaluate("pv.state.hello.session")
        hosts_before = len(FakeHost.instances)
        page.evaluate("pv.ws.close()")  # the connection drops (server restart, network ...)
        page.wait_for_function(
            f"pv.state.hello.session !== {first} && pv.state.connected", timeout=15000
        )
        # the new session got the page's current field values, not the defaults (poll: the
        # values travel over the new connection)
        for _ in range(100):
            host = FakeHost.instances[-1]
            if len(FakeHost.instances) > hosts_before and host.values.get("lighting") is False:
                break
            page.wait_for_timeout(100)
        assert len(FakeHost.instances) > hosts_before  # a new session, with a new lesson host
        assert host.values["alpha"] == "0.125" and host.values["lighting"] is False
        assert page.input_value("#alpha") == "0.125"
    finally:
        page.close()
