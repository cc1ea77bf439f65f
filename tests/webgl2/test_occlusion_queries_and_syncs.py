"""Occlusion queries count real fragments (scissor, depth, stencil and discard decide) and,
like fence syncs, become available only at the next task boundary (WebGL 2.0 sections 5.26,
5.27); a draw inside a query still draws exactly what it would without one."""

from __future__ import annotations

import pytest

from pywebgl import Canvas
from pywebgl.webgl.timer_queries import task_boundary
from tests.gl_programs import bind_quad, build_program

VS = "attribute vec2 p; uniform float z; void main() { gl_Position = vec4(p, z, 1.0); }"
FS = """precision mediump float; uniform float cut;
void main() { if (gl_FragCoord.x < cut) discard; gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); }
"""


@pytest.fixture
def scene():
    gl = Canvas(16, 16).getContext("webgl2", {"antialias": False, "stencil": True})
    prog = build_program(gl, VS, FS, attributes=["p"])
    bind_quad(gl)
    return gl, prog


def _passed(gl, prog, *, z=0.0, cut=-1.0, target=None) -> int:
    gl.uniform1f(gl.getUniformLocation(prog, "z"), z)
    gl.uniform1f(gl.getUniformLocation(prog, "cut"), cut)
    q = gl.createQuery()
    gl.beginQuery(target or gl.ANY_SAMPLES_PASSED, q)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    gl.endQuery(target or gl.ANY_SAMPLES_PASSED)
    assert gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE) is False
    assert gl.getQueryParameter(q, gl.QUERY_RESULT) == 0  # not available yet
    gl.finish()
    assert gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE) is False  # finish is no boundary
    task_boundary(gl)
    assert gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE) is True
    assert gl.getError() == gl.NO_ERROR
    return gl.getQueryParameter(q, gl.QUERY_RESULT)


def test_visible_draw_passes(scene):
    gl, prog = scene
    assert _passed(gl, prog) == 1
    assert _passed(gl, prog, target=gl.ANY_SAMPLES_PASSED_CONSERVATIVE) == 1


def test_scissored_discarded_and_depth_failed_draws_pass_nothing(scene):
    gl, prog = scene
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(0, 0, 0, 0)
    assert _passed(gl, prog) == 0
    gl.scissor(15, 15, 1, 1)
    assert _passed(gl, prog) == 1
    gl.disable(gl.SCISSOR_TEST)
    assert _passed(gl, prog, cut=100.0) == 0  # every fragment discarded
    assert _passed(gl, prog, cut=15.0) == 1  # one column survives
    gl.enable(gl.DEPTH_TEST)
    gl.clearDepth(0.25)
    gl.clear(gl.DEPTH_BUFFER_BIT)
    assert _passed(gl, prog, z=0.0) == 0  # depth 0.5 behind 0.25
    assert _passed(gl, prog, z=-0.9) == 1  # depth 0.05 in front
    gl.disable(gl.DEPTH_TEST)
    gl.enable(gl.STENCIL_TEST)
    gl.stencilFunc(gl.EQUAL, 1, 0xFF)
    assert _passed(gl, prog) == 0  # stencil is 0 everywhere


def test_the_query_does_not_change_the_draw(scene):
    gl, prog = scene
    gl.enable(gl.DEPTH_TEST)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)
    gl.clearColor(0.5, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
    _passed(gl, prog, z=-0.5, cut=8.0)
    inside = gl.readPixels(0, 0, 16, 16, gl.RGBA, gl.UNSIGNED_BYTE)
    assert (inside[:, :8] == [128, 0, 0, 255]).all() and (inside[:, 8:] == [128, 255, 0, 255]).all()
    _passed(gl, prog, z=-0.5)  # the depth buffer kept the first draw's depth: LESS fails
    again = gl.readPixels(0, 0, 16, 16, gl.RGBA, gl.UNSIGNED_BYTE)
    assert (again[:, 8:] == inside[:, 8:]).all() and (again[:, :8] == [128, 255, 0, 255]).all()


def test_transform_feedback_primitives_written_is_zero_without_capture(scene):
    gl, prog = scene
    q = gl.createQuery()
    gl.beginQuery(gl.TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, q)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    gl.endQuery(gl.TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN)
    gl.canvas.present()
    assert gl.getQueryParameter(q, gl.QUERY_RESULT) == 0
    assert gl.isQuery(q) and gl.getQuery(gl.TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN,
                                         gl.CURRENT_QUERY) is None


def test_is_query_needs_a_begin_and_delete_ends_an_active_query(scene):
    gl, prog = scene
    q = gl.createQuery()
    assert not gl.isQuery(q)
    gl.beginQuery(gl.ANY_SAMPLES_PASSED, q)
    assert gl.isQuery(q) and gl.getQuery(gl.ANY_SAMPLES_PASSED, gl.CURRENT_QUERY) is q
    gl.deleteQuery(q)
    assert gl.getQuery(gl.ANY_SAMPLES_PASSED, gl.CURRENT_QUERY) is None and not gl.isQuery(q)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)  # the renderer is unwrapped again
    assert type(gl.renderer).__name__ != "OcclusionRenderer"
    assert gl.getError() == gl.NO_ERROR


def test_fence_signals_at_the_next_task_boundary(scene):
    gl, _ = scene
    sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0)
    assert gl.isSync(sync)
    assert gl.getSyncParameter(sync, gl.OBJECT_TYPE) == gl.SYNC_FENCE
    assert gl.getSyncParameter(sync, gl.SYNC_STATUS) == gl.UNSIGNALED
    assert gl.clientWaitSync(sync, gl.SYNC_FLUSH_COMMANDS_BIT, 0) == gl.TIMEOUT_EXPIRED
    gl.finish()
    assert gl.getSyncParameter(sync, gl.SYNC_STATUS) == gl.UNSIGNALED
    gl.canvas.present()
    assert gl.getSyncParameter(sync, gl.SYNC_STATUS) == gl.SIGNALED
    assert gl.clientWaitSync(sync, 0, 0) == gl.ALREADY_SIGNALED
    assert gl.getSyncParameter(sync, gl.SYNC_FLAGS) == 0
    gl.deleteSync(sync)
    assert not gl.isSync(sync)
    assert gl.clientWaitSync(sync, 0, 0) == gl.WAIT_FAILED
    assert gl.getError() == gl.INVALID_VALUE


def test_timer_queries_on_core_query_objects():
    gl = Canvas(4, 4).getContext("webgl2")
    q = gl.createQuery()
    gl.beginQuery(0x88BF, q)  # TIME_ELAPSED_EXT: an enum only once the extension is enabled
    assert gl.getError() == gl.INVALID_ENUM
    ext = gl.getExtension("EXT_disjoint_timer_query_webgl2")
    assert ext is not None and Canvas().getContext("webgl").getExtension(
        "EXT_disjoint_timer_query_webgl2") is None
    gl.beginQuery(ext.TIME_ELAPSED_EXT, q)
    assert gl.getQuery(ext.TIME_ELAPSED_EXT, gl.CURRENT_QUERY) is q
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.endQuery(ext.TIME_ELAPSED_EXT)
    stamp = gl.createQuery()
    ext.queryCounterEXT(stamp, ext.TIMESTAMP_EXT)
    assert gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE) is False
    task_boundary(gl)
    assert gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE) is True
    assert gl.getQueryParameter(q, gl.QUERY_RESULT) > 0
    assert gl.getQueryParameter(stamp, gl.QUERY_RESULT) > 0 and gl.isQuery(stamp)
    assert gl.getQuery(ext.TIMESTAMP_EXT, ext.QUERY_COUNTER_BITS_EXT) == 64
    assert gl.getParameter(ext.GPU_DISJOINT_EXT) is False
    assert gl.getParameter(ext.TIMESTAMP_EXT) > 0
    ext.queryCounterEXT(q, ext.TIMESTAMP_EXT)  # q is a TIME_ELAPSED_EXT query
    assert gl.getError() == gl.INVALID_OPERATION
