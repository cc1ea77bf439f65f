"""Query objects (ES 3.0.6 section 4.1.7 occlusion queries, 2.15.2 transform-feedback
queries; WebGL 2.0 sections 3.2, 5.26).

* ANY_SAMPLES_PASSED / ANY_SAMPLES_PASSED_CONSERVATIVE: whether any fragment of the draws
  between beginQuery and endQuery passed the scissor, stencil and depth tests (and was not
  discarded).  While one is active the context's renderer is wrapped (``OcclusionRenderer``,
  as ``timer_queries.TimingRenderer`` wraps it for timer queries): until a draw has passed,
  each draw first runs into a scratch target, a float32 colour buffer filled with NaN beside
  copies of the depth and stencil buffers, with blending off and every colour channel
  written; any pixel that is no longer NaN is a sample that passed.  The real draw follows,
  so the buffers see exactly the draw they would have seen.  (A shader that outputs NaN in
  all four channels is not counted.)
* TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN counts the primitives transform feedback writes;
  pywebgl has no transform feedback capture yet, so it counts 0.
* TIME_ELAPSED_EXT (with EXT_disjoint_timer_query_webgl2 enabled) measures as
  ``timer_queries.py`` says, through its ``TimerState``.
* The result is available at the next task boundary after endQuery (WebGL 2.0 section 5.26:
  never in the task that ended it), like the timer queries; QUERY_RESULT before that is 0.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from pywebgl.renderer import ColorAttachment
from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import timer_queries as T
from pywebgl.webgl import validate as V
from pywebgl.webgl.extensions.ext_disjoint_timer_query_webgl2 import (
    NAME as TIMER_EXTENSION,
)
from pywebgl.webgl.extensions.ext_disjoint_timer_query_webgl2 import (
    QUERY_COUNTER_BITS_EXT,
    TIME_ELAPSED_EXT,
    TIMESTAMP_EXT,
)
from pywebgl.webgl.objects_webgl2 import WebGLQuery
from pywebgl.webgl.state import snapshot_fixed

OCCLUSION = frozenset({E2.ANY_SAMPLES_PASSED, E2.ANY_SAMPLES_PASSED_CONSERVATIVE})
TARGETS = OCCLUSION | {E2.TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN}


def _flush(renderer: Any) -> None:
    flush = getattr(renderer, "flush", None)
    if flush is not None:
        flush()


def samples_passed(renderer: Any, call: Any) -> int:
    """How many pixels ``call`` would write (see the module doc); runs it into scratch."""
    target = call.target
    _flush(renderer)  # the depth and stencil buffers as the draw will see them
    scratch = np.full((target.height, target.width, 4), np.nan, dtype=np.float32)
    probe = dataclasses.replace(
        target, color=scratch, color_format="RGBA32F", is_default=False,
        draw_buffers=[ColorAttachment(scratch, "RGBA32F")],
        depth=None if target.depth is None else target.depth.copy(),
        stencil=None if target.stencil is None else target.stencil.copy(),
    )
    state = snapshot_fixed(call.state)
    state.blend, state.color_mask, state.dither = False, (True, True, True, True), False
    renderer.draw(dataclasses.replace(call, target=probe, state=state))
    _flush(renderer)
    return int(np.count_nonzero(~np.isnan(scratch).all(axis=-1)))


class OcclusionRenderer:
    """Wraps the context's renderer while an occlusion query is active."""

    def __init__(self, inner: Any, query: WebGLQuery) -> None:
        self.inner = inner
        self.query: WebGLQuery | None = query

    def draw(self, call: Any) -> None:
        query = self.query
        if query is not None and query._counter == 0 and call.target is not None:
            query._counter = samples_passed(self.inner, call)
        self.inner.draw(call)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)


class QueryAPI:
    def _query_targets(self: Any) -> frozenset[int]:
        if self._extension_enabled(TIMER_EXTENSION):
            return TARGETS | {TIME_ELAPSED_EXT}
        return TARGETS

    def createQuery(self: Any) -> WebGLQuery:
        return WebGLQuery(self, self._new_id())

    def isQuery(self: Any, query: WebGLQuery | None) -> bool:
        if query is None or not isinstance(query, WebGLQuery):
            return self._is(query, WebGLQuery, needs_bind=False)
        return self._is(query, WebGLQuery, needs_bind=False) and query._target is not None

    def deleteQuery(self: Any, query: WebGLQuery | None) -> None:
        if not self._owned_for_delete(query, WebGLQuery, "query"):
            return
        if query._active and query._target == TIME_ELAPSED_EXT:
            T.state_of(self).stop(self, keep_result=False)
            self._misc2.active_queries.pop(TIME_ELAPSED_EXT, None)
            query._active = False
        elif query._active:  # ES 3.0.6 section 4.1.7: deleting an active query ends it
            self._end_query(query._target)
        query._deleted = True

    def beginQuery(self: Any, target: int, query: WebGLQuery) -> None:
        t = V.to_int(target)
        if t not in self._query_targets():
            self._error(E.INVALID_ENUM, "beginQuery: target")
            return
        if not self._check_object(query, WebGLQuery, "query", bind=True):
            return
        active = self._misc2.active_queries
        busy = (t in OCCLUSION and any(k in active for k in OCCLUSION)) or t in active
        if busy or query._active or (query._target is not None and query._target != t):
            self._error(E.INVALID_OPERATION, "beginQuery: a query of that target is active, "
                        "or the query is active or has another target")
            return
        query._target, query._active = t, True
        query._counter, query._result, query._available = 0, None, False
        active[t] = query
        if t == TIME_ELAPSED_EXT:
            T.state_of(self).start(self, query)
        if t in OCCLUSION:
            self._flush_renderer()  # earlier deferred draws are not this query's
            self._renderer_impl = OcclusionRenderer(self.renderer, query)

    def endQuery(self: Any, target: int) -> None:
        t = V.to_int(target)
        if t not in self._query_targets():
            self._error(E.INVALID_ENUM, "endQuery: target")
            return
        if t not in self._misc2.active_queries:
            self._error(E.INVALID_OPERATION, "endQuery: no active query of that target")
            return
        self._end_query(t)

    def _end_query(self: Any, target: int) -> None:
        query = self._misc2.active_queries.pop(target)
        query._active = False
        if target == TIME_ELAPSED_EXT:  # the timer's own pending list makes it available
            T.state_of(self).stop(self)
            return
        if target in OCCLUSION:
            self._flush_renderer()
            impl = self._renderer_impl
            if isinstance(impl, OcclusionRenderer) and impl.query is query:
                self._renderer_impl = impl.inner
            while impl is not None:  # another wrapper went on top meanwhile: disarm ours
                if isinstance(impl, OcclusionRenderer) and impl.query is query:
                    impl.query = None
                impl = getattr(impl, "inner", None)
            query._result = 1 if query._counter else 0
        else:
            query._result = query._counter
        self._pending_queries.append(query)

    def getQuery(self: Any, target: int, pname: int) -> WebGLQuery | None:
        t, p = V.to_int(target), V.to_int(pname)
        timer = self._extension_enabled(TIMER_EXTENSION)
        if timer and t in (TIME_ELAPSED_EXT, TIMESTAMP_EXT) and p == QUERY_COUNTER_BITS_EXT:
            return T.COUNTER_BITS
        if timer and t == TIMESTAMP_EXT and p == E2.CURRENT_QUERY:
            return None  # a timestamp is never active
        if t not in self._query_targets():
            self._error(E.INVALID_ENUM, "getQuery: target")
            return None
        if p != E2.CURRENT_QUERY:
            self._error(E.INVALID_ENUM, "getQuery: pname")
            return None
        return self._misc2.active_queries.get(t)

    def getQueryParameter(self: Any, query: WebGLQuery, pname: int) -> Any:
        if not self._check_object(query, WebGLQuery, "query"):
            return None
        p = V.to_int(pname)
        if p not in (E2.QUERY_RESULT, E2.QUERY_RESULT_AVAILABLE):
            self._error(E.INVALID_ENUM, "getQueryParameter: pname")
            return None
        if query._active or query._target is None:
            self._error(E.INVALID_OPERATION, "getQueryParameter: the query is active or was "
                        "never begun")
            return None
        if p == E2.QUERY_RESULT_AVAILABLE:
            return query._available
        return int(query._result or 0) if query._available else 0
