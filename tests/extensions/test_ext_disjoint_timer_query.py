"""EXT_disjoint_timer_query: the query lifecycle and its errors (the extension and GLES 3.0
section 4.1.9), what TIME_ELAPSED_EXT measures (the renderer's work, deferred colour
included), timestamps, and results available only after a task boundary."""

from __future__ import annotations

import time

import numpy as np
import pytest

from pywebgl.webgl import Canvas, WebGLRenderingContext, timer_queries
from pywebgl.webgl import enums as E
from pywebgl.webgl.timer_queries import WebGLTimerQueryEXT, task_boundary


def context(size: int = 8) -> tuple[Canvas, WebGLRenderingContext, object]:
    canvas = Canvas(size, size)
    gl = canvas.getContext("webgl")
    return canvas, gl, gl.getExtension("EXT_disjoint_timer_query")


def test_constants_and_initial_state():
    _, gl, ext = context()
    assert (ext.QUERY_COUNTER_BITS_EXT, ext.CURRENT_QUERY_EXT, ext.QUERY_RESULT_EXT) == (
        0x8864, 0x8865, 0x8866)
    assert (ext.QUERY_RESULT_AVAILABLE_EXT, ext.TIME_ELAPSED_EXT, ext.TIMESTAMP_EXT,
            ext.GPU_DISJOINT_EXT) == (0x8867, 0x88BF, 0x8E28, 0x8FBB)  # fmt: skip
    assert ext.isQueryEXT(None) is False
    assert ext.getQueryEXT(ext.TIME_ELAPSED_EXT, ext.CURRENT_QUERY_EXT) is None
    assert ext.getQueryEXT(ext.TIMESTAMP_EXT, ext.CURRENT_QUERY_EXT) is None
    assert ext.getQueryEXT(ext.TIME_ELAPSED_EXT, ext.QUERY_COUNTER_BITS_EXT) == 64
    assert ext.getQueryEXT(ext.TIMESTAMP_EXT, ext.QUERY_COUNTER_BITS_EXT) == 64
    assert gl.getParameter(ext.GPU_DISJOINT_EXT) is False
    assert gl.getError() == E.NO_ERROR
    ext.getQueryEXT(0x1234, ext.CURRENT_QUERY_EXT)
    assert gl.getError() == E.INVALID_ENUM
    ext.getQueryEXT(ext.TIME_ELAPSED_EXT, ext.QUERY_RESULT_EXT)
    assert gl.getError() == E.INVALID_ENUM


def test_parameters_need_the_extension():
    gl = Canvas(1, 1).getContext("webgl")
    gl.getParameter(0x8E28)
    assert gl.getError() == E.INVALID_ENUM
    gl.getParameter(0x8FBB)
    assert gl.getError() == E.INVALID_ENUM


def test_elapsed_query_lifecycle_and_errors():
    _, gl, ext = context()
    q = ext.createQueryEXT()
    assert isinstance(q, WebGLTimerQueryEXT)
    assert ext.isQueryEXT(q) is False  # a name, not yet a query object
    with pytest.raises(TypeError):
        ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, None)
    ext.beginQueryEXT(ext.TIMESTAMP_EXT, q)
    assert gl.getError() == E.INVALID_ENUM
    ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, q)
    assert gl.getError() == E.NO_ERROR and ext.isQueryEXT(q) is True
    ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, q)
    assert gl.getError() == E.INVALID_OPERATION  # already active
    for pname in (ext.QUERY_RESULT_AVAILABLE_EXT, ext.QUERY_RESULT_EXT):
        assert ext.getQueryObjectEXT(q, pname) is None
        assert gl.getError() == E.INVALID_OPERATION  # the active query
    assert ext.getQueryEXT(ext.TIME_ELAPSED_EXT, ext.CURRENT_QUERY_EXT) is q
    ext.endQueryEXT(ext.TIME_ELAPSED_EXT)
    assert gl.getError() == E.NO_ERROR
    assert ext.getQueryObjectEXT(q, ext.QUERY_RESULT_AVAILABLE_EXT) is False
    assert gl.getError() == E.NO_ERROR
    ext.getQueryObjectEXT(q, 0x1234)
    assert gl.getError() == E.INVALID_ENUM
    ext.endQueryEXT(ext.TIME_ELAPSED_EXT)
    assert gl.getError() == E.INVALID_OPERATION  # nothing active
    ext.queryCounterEXT(q, ext.TIMESTAMP_EXT)
    assert gl.getError() == E.INVALID_OPERATION  # an elapsed query cannot count
    ext.queryCounterEXT(q, ext.TIME_ELAPSED_EXT)
    assert gl.getError() == E.INVALID_ENUM
    ext.deleteQueryEXT(q)
    assert gl.getError() == E.NO_ERROR and ext.isQueryEXT(q) is False
    ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, q)
    assert gl.getError() == E.INVALID_OPERATION
    ext.getQueryObjectEXT(q, ext.QUERY_RESULT_AVAILABLE_EXT)
    assert gl.getError() == E.INVALID_OPERATION
    ext.deleteQueryEXT(q)  # twice: ignored
    ext.deleteQueryEXT(None)
    assert gl.getError() == E.NO_ERROR


def test_timestamp_queries_are_never_current_and_targets_do_not_mix():
    _, gl, ext = context()
    elapsed, stamp = ext.createQueryEXT(), ext.createQueryEXT()
    ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, elapsed)
    ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, stamp)
    assert gl.getError() == E.INVALID_OPERATION  # another query is active
    assert ext.getQueryEXT(ext.TIME_ELAPSED_EXT, ext.CURRENT_QUERY_EXT) is elapsed
    ext.queryCounterEXT(stamp, ext.TIMESTAMP_EXT)
    assert gl.getError() == E.NO_ERROR
    assert ext.getQueryEXT(ext.TIMESTAMP_EXT, ext.CURRENT_QUERY_EXT) is None
    ext.endQueryEXT(ext.TIME_ELAPSED_EXT)
    assert ext.getQueryEXT(ext.TIME_ELAPSED_EXT, ext.CURRENT_QUERY_EXT) is None
    ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, stamp)
    assert gl.getError() == E.INVALID_OPERATION  # a TIMESTAMP_EXT query now
    with pytest.raises(TypeError):
        ext.queryCounterEXT(None, ext.TIMESTAMP_EXT)


def test_deleting_the_active_query_ends_it_and_other_contexts_cannot_touch_it():
    _, gl, ext = context()
    _, gl2, ext2 = context()
    q = ext.createQueryEXT()
    ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, q)
    ext2.deleteQueryEXT(q)
    assert gl2.getError() == E.INVALID_OPERATION
    ext2.beginQueryEXT(ext2.TIME_ELAPSED_EXT, q)
    assert gl2.getError() == E.INVALID_OPERATION
    assert ext.isQueryEXT(q) and ext2.isQueryEXT(q) is False
    ext.deleteQueryEXT(q)
    assert gl.getError() == E.NO_ERROR
    assert ext.getQueryEXT(ext.TIME_ELAPSED_EXT, ext.CURRENT_QUERY_EXT) is None
    assert type(gl.renderer).__name__ != "TimingRenderer"  # the wrapper went with it


def test_results_wait_for_a_task_boundary_not_for_finish():
    canvas, gl, ext = context()
    q = ext.createQueryEXT()
    ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, q)
    gl.clear(gl.COLOR_BUFFER_BIT)
    ext.endQueryEXT(ext.TIME_ELAPSED_EXT)
    gl.finish()
    assert ext.getQueryObjectEXT(q, ext.QUERY_RESULT_AVAILABLE_EXT) is False
    assert ext.getQueryObjectEXT(q, ext.QUERY_RESULT_EXT) == 0
    canvas.present()  # the frame boundary a host marks after each animation frame
    assert ext.getQueryObjectEXT(q, ext.QUERY_RESULT_AVAILABLE_EXT) is True
    assert ext.getQueryObjectEXT(q, ext.QUERY_RESULT_EXT) > 0
    stamp = ext.createQueryEXT()
    ext.queryCounterEXT(stamp, ext.TIMESTAMP_EXT)
    assert ext.getQueryObjectEXT(stamp, ext.QUERY_RESULT_AVAILABLE_EXT) is False
    task_boundary(gl)
    assert ext.getQueryObjectEXT(stamp, ext.QUERY_RESULT_AVAILABLE_EXT) is True


class _Clock:
    """perf_counter_ns stand-in: every reading is 1000 ns after the previous one."""

    def __init__(self) -> None:
        self.now = 0

    def __call__(self) -> int:
        self.now += 1000
        return self.now


class _Recorder:
    """A renderer that only records what it was asked to do (with a deferred-work flush)."""

    def __init__(self) -> None:
        self.calls: list[str] = []

    def clear(self, target, request) -> None:
        self.calls.append("clear")

    def draw(self, call) -> None:
        self.calls.append("draw")

    def flush(self) -> None:
        self.calls.append("flush")

    def read_pixels(self, target, x, y, w, h):
        self.calls.append("read")
        return np.zeros((h, w, 4), np.uint8)


def test_elapsed_time_is_the_renderer_work_between_begin_and_end(monkeypatch):
    """With a clock that advances 1000 ns per reading, the result is 1000 ns per renderer
    call made while the query was active: the two clears and the flush endQueryEXT makes so
    the deferred colour work is counted -- not the clear before begin, nor state calls."""
    recorder = _Recorder()
    gl = WebGLRenderingContext(Canvas(4, 4), renderer=recorder)
    ext = gl.getExtension("EXT_disjoint_timer_query")
    gl.clear(gl.COLOR_BUFFER_BIT)
    monkeypatch.setattr(timer_queries.time, "perf_counter_ns", _Clock())
    q = ext.createQueryEXT()
    ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, q)
    recorder.calls.clear()
    gl.clearColor(1, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.enable(gl.BLEND)
    gl.clear(gl.COLOR_BUFFER_BIT)
    ext.endQueryEXT(ext.TIME_ELAPSED_EXT)
    assert recorder.calls == ["clear", "clear", "flush"]
    gl.clear(gl.COLOR_BUFFER_BIT)  # after the end: not counted
    task_boundary(gl)
    assert ext.getQueryObjectEXT(q, ext.QUERY_RESULT_EXT) == 3 * 1000


def test_elapsed_time_of_a_real_draw_lies_within_the_wall_time():
    canvas, gl, ext = context(64)
    gl.clearColor(0, 0, 1, 1)
    q = ext.createQueryEXT()
    before = time.perf_counter_ns()
    ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, q)
    gl.clear(gl.COLOR_BUFFER_BIT)
    ext.endQueryEXT(ext.TIME_ELAPSED_EXT)
    wall = time.perf_counter_ns() - before
    canvas.present()
    result = ext.getQueryObjectEXT(q, ext.QUERY_RESULT_EXT)
    assert 0 < result <= wall
    assert np.all(canvas.to_array()[..., 2] == 255)  # the work measured was really done


def test_timestamps_increase_and_getparameter_reads_the_clock():
    _, gl, ext = context()
    a, b = ext.createQueryEXT(), ext.createQueryEXT()
    ext.queryCounterEXT(a, ext.TIMESTAMP_EXT)
    now = gl.getParameter(ext.TIMESTAMP_EXT)
    gl.clear(gl.COLOR_BUFFER_BIT)
    ext.queryCounterEXT(b, ext.TIMESTAMP_EXT)
    task_boundary(gl)
    first = ext.getQueryObjectEXT(a, ext.QUERY_RESULT_EXT)
    second = ext.getQueryObjectEXT(b, ext.QUERY_RESULT_EXT)
    assert 0 < first <= now <= second < 2**53
    assert gl.getError() == E.NO_ERROR


def test_a_lost_context_answers_as_webgl_says_and_a_restore_starts_afresh():
    canvas, gl, ext = context()
    canvas.addEventListener("webglcontextlost", lambda e: e.preventDefault())
    q = ext.createQueryEXT()
    ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, q)
    lose = gl.getExtension("WEBGL_lose_context")
    lose.loseContext()
    assert ext.createQueryEXT() is None
    assert ext.isQueryEXT(q) is False
    assert ext.getQueryEXT(ext.TIME_ELAPSED_EXT, ext.CURRENT_QUERY_EXT) is None
    lose.restoreContext()
    canvas.process_pending_restore()
    again = gl.getExtension("EXT_disjoint_timer_query")
    assert again is not ext
    assert again.getQueryEXT(again.TIME_ELAPSED_EXT, again.CURRENT_QUERY_EXT) is None
    assert type(gl.renderer).__name__ != "TimingRenderer"
    fresh = again.createQueryEXT()
    again.beginQueryEXT(again.TIME_ELAPSED_EXT, fresh)
    assert gl.getError() == E.NO_ERROR
