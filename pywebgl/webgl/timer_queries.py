"""Timer queries (EXT_disjoint_timer_query): what they measure and when results appear.

* ``TIME_ELAPSED_EXT`` measures the real time our pipeline spends on the commands between
  ``beginQueryEXT`` and ``endQueryEXT``: ``time.perf_counter_ns()`` around every renderer call
  (clear, draw, readPixels, the deferred-colour flush), through a ``TimingRenderer`` that
  wraps the context's renderer while a query is active; ``endQueryEXT`` first flushes the
  deferred colour work so it is counted.  Validation and bookkeeping are not counted: they
  are the API layer, not the GPU's work.
* ``TIMESTAMP_EXT`` (``queryCounterEXT``, ``getParameter(TIMESTAMP_EXT)``) is
  ``perf_counter_ns`` since this module was imported, plus one, once every earlier
  command has finished (deferred work flushed): positive, increasing, and exact in a
  JavaScript number (below 2^53 for 104 days).
* Results become available at the next *task boundary*, never in the task that ended the
  query (the extension's rule "results must not be available until control has returned to
  the browser's event loop"): in Python that is ``Canvas.present()`` (hosts call it after each
  animation frame) or an explicit ``task_boundary(ctx)``; from JavaScript, the bridge calls
  ``task_boundary`` when the Node event loop has turned after a query ended
  (``node/lib/extensions.js``).  ``finish()`` does not make them available.
* Our clock is never disjoint: ``GPU_DISJOINT_EXT`` is always false.
"""

from __future__ import annotations

import time
from typing import Any

from pywebgl.webgl.objects import WebGLObject

_EPOCH = time.perf_counter_ns()
COUNTER_BITS = 64


def timestamp() -> int:
    return time.perf_counter_ns() - _EPOCH + 1


class WebGLTimerQueryEXT(WebGLObject):
    _kind = "WebGLTimerQueryEXT"

    def __init__(self, context: Any, object_id: int) -> None:
        super().__init__(context, object_id)
        self._target: int | None = None  # fixed at first begin/queryCounter (GLES 3.0 4.1.9)
        self._elapsed = 0  # nanoseconds measured so far
        self._result: int | None = None  # set when the query ends
        self._available = False  # the result may be read (a task boundary has passed)


class TimingRenderer:
    """Wraps a renderer while a TIME_ELAPSED query is active; adds the time its calls take
    to the query.  Anything it does not time is the inner renderer's (``__getattr__``)."""

    def __init__(self, inner: Any, query: WebGLTimerQueryEXT) -> None:
        self.inner = inner
        self.query: WebGLTimerQueryEXT | None = query

    def _timed(self, fn: Any, *args: Any) -> Any:
        query = self.query
        if query is None:  # its query ended while another wrapper sat on top: pass through
            return fn(*args)
        start = time.perf_counter_ns()
        try:
            return fn(*args)
        finally:
            query._elapsed += time.perf_counter_ns() - start

    def clear(self, *args: Any) -> Any:
        return self._timed(self.inner.clear, *args)

    def draw(self, *args: Any) -> Any:
        return self._timed(self.inner.draw, *args)

    def read_pixels(self, *args: Any) -> Any:
        return self._timed(self.inner.read_pixels, *args)

    def __getattr__(self, name: str) -> Any:
        member = getattr(self.inner, name)
        if name in ("flush", "read_pixels_into") and callable(member):
            return lambda *args: self._timed(member, *args)
        return member


class TimerState:
    """Per context: the active TIME_ELAPSED query and the queries waiting for a task boundary."""

    def __init__(self) -> None:
        self.active: WebGLTimerQueryEXT | None = None
        self.pending: list[WebGLTimerQueryEXT] = []

    def start(self, ctx: Any, query: WebGLTimerQueryEXT) -> None:
        ctx._flush_renderer()  # earlier deferred work is not this query's
        self.active = query
        query._elapsed = 0
        query._result = None
        query._available = False
        ctx._renderer_impl = TimingRenderer(ctx.renderer, query)

    def stop(self, ctx: Any, *, keep_result: bool = True) -> None:
        query = self.active
        if query is None:
            return
        ctx._flush_renderer()  # the deferred colour of the query's draws, timed
        impl = ctx._renderer_impl
        if isinstance(impl, TimingRenderer) and impl.query is query:
            ctx._renderer_impl = impl.inner
        else:  # another wrapper (insight's recorder) was installed on top meanwhile
            while impl is not None:
                if isinstance(impl, TimingRenderer) and impl.query is query:
                    impl.query = None
                impl = getattr(impl, "inner", None)
        self.active = None
        if keep_result:
            query._result = query._elapsed
            self.pending.append(query)

    def stamp(self, ctx: Any, query: WebGLTimerQueryEXT) -> None:
        ctx._flush_renderer()  # a timestamp is taken once earlier commands completed
        query._result = timestamp()
        query._available = False
        self.pending.append(query)

    def task_boundary(self) -> None:
        for query in self.pending:
            query._available = True
        self.pending.clear()


TIMESTAMP_EXT = 0x8E28
GPU_DISJOINT_EXT = 0x8FBB
# getParameter pnames both timer-query extensions add (ParameterAPI.getParameter reads them
# from the extension's ``_parameters``)
PARAMETERS = {
    TIMESTAMP_EXT: lambda ctx: timestamp(),
    GPU_DISJOINT_EXT: lambda ctx: False,
}


def start(ctx: Any) -> None:
    """A new timer-query extension object (first enable, or after a restore): no query is
    active, so drop any timing wrapper and start with no queries."""
    impl = ctx.__dict__.get("_renderer_impl")
    if isinstance(impl, TimingRenderer):
        ctx._renderer_impl = impl.inner
    ctx._timer_queries = TimerState()


def state_of(ctx: Any) -> TimerState:
    st = ctx.__dict__.get("_timer_queries")
    if st is None:
        st = ctx._timer_queries = TimerState()
    return st


def task_boundary(ctx: Any) -> None:
    """Make the results of queries that ended before now available (see the module doc);
    a WebGL 2 context's core queries and fences follow the same boundary
    (``_on_task_boundary``: ``queries.py``, ``sync.py``)."""
    st = ctx.__dict__.get("_timer_queries")
    if st is not None:
        st.task_boundary()
    hook = getattr(ctx, "_on_task_boundary", None)
    if hook is not None:
        hook()
