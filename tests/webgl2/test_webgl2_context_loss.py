"""A lost WebGL 2 context (WebGL 2.0 section 5.15 as it extends WebGL 1.0 section 5.15.2):
every WebGL 2 entry point skips its work, the is* queries answer false, the create* ones
invalidated objects, getFragDataLocation -1, clientWaitSync WAIT_FAILED, getUniformBlockIndex
INVALID_INDEX; an occlusion query's wrapper goes with the lost state."""

from __future__ import annotations

import numpy as np

from pywebgl import Canvas
from pywebgl.webgl import idl
from pywebgl.webgl.context_loss import lose_context


def test_lost_webgl2_entry_points():
    gl = Canvas(4, 4).getContext("webgl2")
    prog, buf = gl.createProgram(), gl.createBuffer()
    assert lose_context(gl)
    assert gl.getError() == gl.CONTEXT_LOST_WEBGL
    lost = type(gl)
    for name in idl.load("webgl2").method_names:
        assert name in lost.__dict__, name  # every IDL operation has its lost form
    for create in ("createQuery", "createSampler", "createTransformFeedback",
                   "createVertexArray"):
        obj = getattr(gl, create)()
        assert obj is not None and obj._context is None
        assert getattr(gl, "is" + create.removeprefix("create"))(obj) is False
    assert gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0) is None
    assert gl.getFragDataLocation(prog, "x") == -1
    assert gl.clientWaitSync(None, 0, 0) == gl.WAIT_FAILED
    assert gl.getUniformBlockIndex(prog, "b") == gl.INVALID_INDEX
    gl.bindBuffer(gl.COPY_READ_BUFFER, buf)
    gl.blitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, 1, 1)
    assert gl.getParameter(gl.MAX_3D_TEXTURE_SIZE) is None
    assert gl.getError() == gl.NO_ERROR


def test_a_query_active_at_the_loss_does_not_outlive_it():
    canvas = Canvas(4, 4)
    gl = canvas.getContext("webgl2")
    canvas.addEventListener("webglcontextlost", lambda e: e.preventDefault())
    lose = gl.getExtension("WEBGL_lose_context")
    gl.beginQuery(gl.ANY_SAMPLES_PASSED, gl.createQuery())
    lose.loseContext()
    lose.restoreContext()
    assert canvas.process_pending_restore()
    assert gl.getQuery(gl.ANY_SAMPLES_PASSED, gl.CURRENT_QUERY) is None
    assert type(gl.renderer).__name__ != "OcclusionRenderer"  # no probe draws any more
    gl.clearColor(0, 1, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE).ravel().tolist() == [0, 255, 0, 255]
    assert np.array_equal(gl.getParameter(gl.VIEWPORT), [0, 0, 4, 4])
