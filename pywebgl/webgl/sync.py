"""Fence sync objects (ES 3.0.6 section 5.2; WebGL 2.0 sections 3.4, 5.27).

pywebgl finishes every command before the call returns, but a WebGL fence must not signal
before control returns to the event loop (WebGL 2.0 section 5.27: "the sync object must not
be signaled until the current task completes"), so a fence signals at the next task boundary
(``Canvas.present()``, the Node event loop turning: ``timer_queries.task_boundary``).  Until
then ``clientWaitSync`` answers TIMEOUT_EXPIRED and SYNC_STATUS is UNSIGNALED; afterwards
ALREADY_SIGNALED and SIGNALED.  No wait ever blocks: MAX_CLIENT_WAIT_TIMEOUT_WEBGL is 0.
"""

from __future__ import annotations

from typing import Any

from pywebgl import limits
from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import validate as V
from pywebgl.webgl.objects_webgl2 import WebGLSync


class SyncAPI:
    def fenceSync(self: Any, condition: int, flags: int) -> WebGLSync | None:
        if V.to_int(condition) != E2.SYNC_GPU_COMMANDS_COMPLETE:
            self._error(E.INVALID_ENUM, "fenceSync: condition")
            return None
        if V.to_int(flags) != 0:
            self._error(E.INVALID_VALUE, "fenceSync: flags must be 0")
            return None
        sync = WebGLSync(self, self._new_id(), self._task)
        self._pending_syncs.append(sync)
        return sync

    def isSync(self: Any, sync: WebGLSync | None) -> bool:
        return self._is(sync, WebGLSync, needs_bind=False)

    def deleteSync(self: Any, sync: WebGLSync | None) -> None:
        if self._owned_for_delete(sync, WebGLSync, "sync"):
            sync._deleted = True

    def clientWaitSync(self: Any, sync: WebGLSync, flags: int, timeout: int) -> int:
        if not self._check_object(sync, WebGLSync, "sync"):
            return E2.WAIT_FAILED
        f, t = V.to_int(flags) & 0xFFFFFFFF, V.to_intptr(timeout)
        if f & ~E2.SYNC_FLUSH_COMMANDS_BIT:
            self._error(E.INVALID_VALUE, "clientWaitSync: flags")
            return E2.WAIT_FAILED
        if t > limits.MAX_CLIENT_WAIT_TIMEOUT_WEBGL:  # WebGL 2.0 section 5.27
            self._error(E.INVALID_OPERATION, "clientWaitSync: timeout above "
                        "MAX_CLIENT_WAIT_TIMEOUT_WEBGL")
            return E2.WAIT_FAILED
        return E2.ALREADY_SIGNALED if sync._signaled else E2.TIMEOUT_EXPIRED

    def waitSync(self: Any, sync: WebGLSync, flags: int, timeout: int) -> None:
        if not self._check_object(sync, WebGLSync, "sync"):
            return
        if V.to_int(flags) != 0:
            self._error(E.INVALID_VALUE, "waitSync: flags must be 0")
            return
        if V.to_intptr(timeout) != E2.TIMEOUT_IGNORED:
            self._error(E.INVALID_VALUE, "waitSync: timeout must be TIMEOUT_IGNORED")
            return
        # the server waits for nothing: every earlier command has completed

    def getSyncParameter(self: Any, sync: WebGLSync, pname: int) -> Any:
        if not self._check_object(sync, WebGLSync, "sync"):
            return None
        p = V.to_int(pname)
        if p == E2.OBJECT_TYPE:
            return E2.SYNC_FENCE
        if p == E2.SYNC_STATUS:
            return E2.SIGNALED if sync._signaled else E2.UNSIGNALED
        if p == E2.SYNC_CONDITION:
            return E2.SYNC_GPU_COMMANDS_COMPLETE
        if p == E2.SYNC_FLAGS:
            return 0
        self._error(E.INVALID_ENUM, "getSyncParameter: pname")
        return None
