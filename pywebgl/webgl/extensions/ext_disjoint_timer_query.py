"""EXT_disjoint_timer_query: timer queries measuring the real time our pipeline spends
(``pywebgl/webgl/timer_queries.py`` says what is measured and when results appear).

Errors follow the extension (and GLES 3.0 section 4.1.9 it builds on): an unknown target is
INVALID_ENUM; beginning while a TIME_ELAPSED query is active, beginning or counting with a
query of the other target, with a deleted query, ending with no active query, and reading the
result of the active query are INVALID_OPERATION; a query of another context is
INVALID_OPERATION.  A query name becomes a query object at its first begin/queryCounter, so
``isQueryEXT`` is false before.  Deleting the active query ends it.
"""

from __future__ import annotations

from typing import Any

from pywebgl.webgl import enums as E
from pywebgl.webgl import timer_queries as T
from pywebgl.webgl.extensions import Extension, ExtensionObject
from pywebgl.webgl.timer_queries import WebGLTimerQueryEXT

GPU_DISJOINT_EXT = T.GPU_DISJOINT_EXT
TIMESTAMP_EXT = T.TIMESTAMP_EXT


class EXT_disjoint_timer_query(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    QUERY_COUNTER_BITS_EXT = 0x8864
    CURRENT_QUERY_EXT = 0x8865
    QUERY_RESULT_EXT = 0x8866
    QUERY_RESULT_AVAILABLE_EXT = 0x8867
    TIME_ELAPSED_EXT = 0x88BF
    TIMESTAMP_EXT = TIMESTAMP_EXT
    GPU_DISJOINT_EXT = GPU_DISJOINT_EXT

    _parameters = T.PARAMETERS  # getParameter(TIMESTAMP_EXT / GPU_DISJOINT_EXT)

    def __init__(self, gl: Any) -> None:
        super().__init__(gl)
        T.start(gl)

    # -- objects ------------------------------------------------------------------------------
    def _query_ok(self, gl: Any, query: Any, fn: str) -> bool:
        if not isinstance(query, WebGLTimerQueryEXT):
            raise TypeError(f"{fn}: query must be a WebGLTimerQueryEXT")
        if query._context is not gl:
            gl._error(E.INVALID_OPERATION, f"{fn}: the query belongs to another context")
            return False
        if query._deleted:
            gl._error(E.INVALID_OPERATION, f"{fn}: the query was deleted")
            return False
        return True

    def createQueryEXT(self) -> WebGLTimerQueryEXT | None:
        gl = self._live()
        if gl is None:
            return None
        return WebGLTimerQueryEXT(gl, gl._new_id())

    def deleteQueryEXT(self, query: WebGLTimerQueryEXT | None) -> None:
        gl = self._live()
        if gl is None or not gl._owned_for_delete(query, WebGLTimerQueryEXT, "deleteQueryEXT"):
            return
        st = T.state_of(gl)
        if st.active is query:
            st.stop(gl, keep_result=False)
        query._deleted = True

    def isQueryEXT(self, query: WebGLTimerQueryEXT | None) -> bool:
        gl = self._live()
        if gl is None or query is None:
            return False
        if not isinstance(query, WebGLTimerQueryEXT):
            raise TypeError("isQueryEXT: query must be a WebGLTimerQueryEXT or None")
        return query._context is gl and not query._deleted and query._target is not None

    # -- measuring ----------------------------------------------------------------------------
    def _live_for(self, target: int, wanted: int, fn: str) -> Any:
        """The live context when ``target`` is the one target ``fn`` takes; None on a lost
        context (no error) or after INVALID_ENUM for any other target."""
        gl = self._live()
        if gl is not None and target != wanted:
            name = "TIME_ELAPSED_EXT" if wanted == self.TIME_ELAPSED_EXT else "TIMESTAMP_EXT"
            gl._error(E.INVALID_ENUM, f"{fn}: target must be {name}")
            return None
        return gl

    def beginQueryEXT(self, target: int, query: WebGLTimerQueryEXT) -> None:
        gl = self._live_for(target, self.TIME_ELAPSED_EXT, "beginQueryEXT")
        if gl is None:
            return
        if not self._query_ok(gl, query, "beginQueryEXT"):
            return
        st = T.state_of(gl)
        if st.active is not None:
            gl._error(E.INVALID_OPERATION, "beginQueryEXT: a query is already active")
            return
        if query._target not in (None, target):
            gl._error(E.INVALID_OPERATION, "beginQueryEXT: the query is a TIMESTAMP_EXT query")
            return
        query._target = target
        st.start(gl, query)

    def endQueryEXT(self, target: int) -> None:
        gl = self._live_for(target, self.TIME_ELAPSED_EXT, "endQueryEXT")
        if gl is None:
            return
        st = T.state_of(gl)
        if st.active is None:
            gl._error(E.INVALID_OPERATION, "endQueryEXT: no TIME_ELAPSED_EXT query is active")
            return
        st.stop(gl)

    def queryCounterEXT(self, query: WebGLTimerQueryEXT, target: int) -> None:
        gl = self._live_for(target, self.TIMESTAMP_EXT, "queryCounterEXT")
        if gl is None:
            return
        if not self._query_ok(gl, query, "queryCounterEXT"):
            return
        if query._target not in (None, target):
            gl._error(E.INVALID_OPERATION, "queryCounterEXT: the query is a TIME_ELAPSED_EXT query")
            return
        query._target = target
        T.state_of(gl).stamp(gl, query)

    # -- reading ------------------------------------------------------------------------------
    def getQueryEXT(self, target: int, pname: int) -> Any:
        gl = self._live()
        if gl is None:
            return None
        if target not in (self.TIME_ELAPSED_EXT, self.TIMESTAMP_EXT):
            gl._error(E.INVALID_ENUM, "getQueryEXT: unknown target")
            return None
        if pname == self.CURRENT_QUERY_EXT:
            # a timestamp query ends as it starts: never current
            return T.state_of(gl).active if target == self.TIME_ELAPSED_EXT else None
        if pname == self.QUERY_COUNTER_BITS_EXT:
            return T.COUNTER_BITS
        gl._error(E.INVALID_ENUM, "getQueryEXT: unknown pname")
        return None

    def getQueryObjectEXT(self, query: WebGLTimerQueryEXT, pname: int) -> Any:
        gl = self._live()
        if gl is None:
            return None
        if not self._query_ok(gl, query, "getQueryObjectEXT"):
            return None
        if query._target is None or T.state_of(gl).active is query:
            gl._error(E.INVALID_OPERATION, "getQueryObjectEXT: the query has not ended")
            return None
        if pname == self.QUERY_RESULT_AVAILABLE_EXT:
            return query._available
        if pname == self.QUERY_RESULT_EXT:
            return query._result if query._available else 0
        gl._error(E.INVALID_ENUM, "getQueryObjectEXT: unknown pname")
        return None


EXTENSION = Extension("EXT_disjoint_timer_query", EXT_disjoint_timer_query)
