"""EXT_disjoint_timer_query_webgl2 (WebGL 2 only, WebGL extension registry #33): timer
queries on the core query objects.  ``beginQuery`` / ``endQuery`` take TIME_ELAPSED_EXT
(``queries.py``), ``queryCounterEXT(query, TIMESTAMP_EXT)`` stamps the time, ``getQuery``
answers QUERY_COUNTER_BITS_EXT (64), ``getParameter`` TIMESTAMP_EXT and GPU_DISJOINT_EXT
(never disjoint).  What is measured and when results appear: ``timer_queries.py`` (the same
clock and task boundary as EXT_disjoint_timer_query)."""

from __future__ import annotations

from typing import Any

from pywebgl.webgl import enums as E
from pywebgl.webgl import timer_queries as T
from pywebgl.webgl.extensions import Extension, ExtensionObject

NAME = "EXT_disjoint_timer_query_webgl2"
QUERY_COUNTER_BITS_EXT = 0x8864
TIME_ELAPSED_EXT = 0x88BF
TIMESTAMP_EXT = T.TIMESTAMP_EXT
GPU_DISJOINT_EXT = T.GPU_DISJOINT_EXT


class EXT_disjoint_timer_query_webgl2(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    QUERY_COUNTER_BITS_EXT = QUERY_COUNTER_BITS_EXT
    TIME_ELAPSED_EXT = TIME_ELAPSED_EXT
    TIMESTAMP_EXT = TIMESTAMP_EXT
    GPU_DISJOINT_EXT = GPU_DISJOINT_EXT
    _parameters = T.PARAMETERS  # getParameter(TIMESTAMP_EXT / GPU_DISJOINT_EXT)

    def __init__(self, gl: Any) -> None:
        super().__init__(gl)
        T.start(gl)

    def queryCounterEXT(self, query: Any, target: int) -> None:  # noqa: N802 - IDL name
        gl = self._live()
        if gl is None:
            return
        from pywebgl.webgl.objects_webgl2 import WebGLQuery

        if target != TIMESTAMP_EXT:
            gl._error(E.INVALID_ENUM, "queryCounterEXT: target must be TIMESTAMP_EXT")
            return
        if not gl._check_object(query, WebGLQuery, "query", bind=True):
            return
        if query._active or query._target not in (None, TIMESTAMP_EXT):
            gl._error(E.INVALID_OPERATION, "queryCounterEXT: the query is active or has "
                      "another target")
            return
        query._target = TIMESTAMP_EXT
        T.state_of(gl).stamp(gl, query)


EXTENSION = Extension(NAME, EXT_disjoint_timer_query_webgl2)
