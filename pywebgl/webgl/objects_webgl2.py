"""The object types WebGL 2 adds (WebGL 2.0 sections 3.2-3.6): queries, samplers, syncs,
transform feedbacks and vertex arrays.  Same rules as ``objects.py``: each belongs to the
context that made it (``_context``, None once a loss invalidated it), has a context-unique
``_id`` and a ``_deleted`` flag."""

from __future__ import annotations

from typing import Any

from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl.objects import WebGLObject, WebGLVertexArrayObjectOES


class WebGLVertexArrayObject(WebGLVertexArrayObjectOES):
    """A core vertex array object (ES 3.0.6 section 2.10): the same state as
    OES_vertex_array_object's object, so the vertex-array bookkeeping (which arrays still
    refer to a deleted buffer) covers both."""

    _kind = "WebGLVertexArrayObject"


class WebGLQuery(WebGLObject):
    """A query object (ES 3.0.6 section 2.14).  Its target is fixed by the first beginQuery;
    the result becomes available at the next task boundary after endQuery (WebGL 2.0 section
    5.26), as ``timer_queries.py`` does for EXT_disjoint_timer_query."""

    _kind = "WebGLQuery"

    def __init__(self, context: Any, object_id: int) -> None:
        super().__init__(context, object_id)
        self._target: int | None = None
        self._active = False
        self._counter = 0  # samples passed / primitives written since beginQuery
        self._elapsed = 0  # TIME_ELAPSED_EXT nanoseconds (timer_queries.TimerState)
        self._result: int | None = None  # the ended query's value (pending until available)
        self._available = False
        self._ended_at = -1  # the context's task counter when it ended


class WebGLSampler(WebGLObject):
    """A sampler object (ES 3.0.6 section 3.8.2): the texture parameters it overrides on the
    units it is bound to."""

    _kind = "WebGLSampler"

    def __init__(self, context: Any, object_id: int) -> None:
        super().__init__(context, object_id)
        self._params: dict[int, int | float] = {
            E.TEXTURE_MIN_FILTER: E.NEAREST_MIPMAP_LINEAR,
            E.TEXTURE_MAG_FILTER: E.LINEAR,
            E.TEXTURE_WRAP_S: E.REPEAT,
            E.TEXTURE_WRAP_T: E.REPEAT,
            E2.TEXTURE_WRAP_R: E.REPEAT,
            E2.TEXTURE_MIN_LOD: -1000.0,
            E2.TEXTURE_MAX_LOD: 1000.0,
            E2.TEXTURE_COMPARE_MODE: E.NONE,
            E2.TEXTURE_COMPARE_FUNC: E.LEQUAL,
        }


class WebGLSync(WebGLObject):
    """A fence sync object (ES 3.0.6 section 5.2).  It is signaled at the first task boundary
    after fenceSync (WebGL 2.0 section 5.27: a sync never signals within the task that made
    it, so polling loops see the frame end)."""

    _kind = "WebGLSync"

    def __init__(self, context: Any, object_id: int, created_at: int) -> None:
        super().__init__(context, object_id)
        self._created_at = created_at  # the context's task counter at fenceSync
        self._signaled = False


class WebGLTransformFeedback(WebGLObject):
    """A transform feedback object (ES 3.0.6 section 2.15.1): its indexed
    TRANSFORM_FEEDBACK_BUFFER bindings and whether it is active or paused."""

    _kind = "WebGLTransformFeedback"

    def __init__(self, context: Any, object_id: int, bindings: list[Any]) -> None:
        super().__init__(context, object_id)
        self._ever_bound = False
        self._bindings = bindings  # state_webgl2.IndexedBinding per index
        self._active = False
        self._paused = False
        self._program: Any = None
        self._primitive_mode = 0
