"""EXT_depth_clamp: the DEPTH_CLAMP_EXT capability.  Enabled, primitives are not clipped
against the near and far planes and window z is clamped to the depth range before the
depth test (EXT_depth_clamp, after ARB_depth_clamp: OpenGL 4.5 sections 13.5 and 15.2.2)."""

from __future__ import annotations

import numpy as np
import pytest

from tests.extensions.drawing import clear, context, draw, pixels, quad

DEPTH_CLAMP_EXT = 0x864F
WHITE, RED, GREEN, BLUE = (1, 1, 1, 1), (1, 0, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1)


def test_capability_unknown_before_enabling() -> None:
    gl = context("numpy")
    for call in (lambda: gl.enable(DEPTH_CLAMP_EXT), lambda: gl.disable(DEPTH_CLAMP_EXT)):
        call()
        assert gl.getError() == gl.INVALID_ENUM
    assert gl.isEnabled(DEPTH_CLAMP_EXT) is False
    assert gl.getError() == gl.INVALID_ENUM
    assert gl.getParameter(DEPTH_CLAMP_EXT) is None
    assert gl.getError() == gl.INVALID_ENUM
    assert gl._fixed.depth_clamp is False  # the failed enable changed nothing


def test_capability_once_enabled() -> None:
    gl = context("numpy")
    ext = gl.getExtension("EXT_depth_clamp")
    assert ext.DEPTH_CLAMP_EXT == DEPTH_CLAMP_EXT
    assert gl.isEnabled(DEPTH_CLAMP_EXT) is False and gl.getParameter(DEPTH_CLAMP_EXT) is False
    gl.enable(ext.DEPTH_CLAMP_EXT)
    assert gl.isEnabled(DEPTH_CLAMP_EXT) is True and gl.getParameter(DEPTH_CLAMP_EXT) is True
    gl.disable(ext.DEPTH_CLAMP_EXT)
    assert gl.isEnabled(DEPTH_CLAMP_EXT) is False
    assert gl.getError() == gl.NO_ERROR


@pytest.mark.parametrize("z", [2.0, -2.0, 1e6])
def test_quad_past_near_or_far_is_drawn_only_with_the_clamp(path: str, z: float) -> None:
    """conformance/extensions/ext-depth-clamp.html: a full-screen quad at z = +-2."""
    gl = context(path)
    ext = gl.getExtension("EXT_depth_clamp")
    clear(gl, WHITE)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1, z), RED)
    assert (pixels(gl) == 255).all()  # clipped
    gl.enable(ext.DEPTH_CLAMP_EXT)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1, z), RED)
    assert (pixels(gl) == [255, 0, 0, 255]).all()


def test_clamped_depth_is_the_far_and_near_value(path: str) -> None:
    """Depth written past the far plane is 1, past the near plane 0: probes at window z
    0.999 (LESS) and 0 (GEQUAL) show which."""
    gl = context(path, 16, 16)
    ext = gl.getExtension("EXT_depth_clamp")
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    gl.enable(ext.DEPTH_CLAMP_EXT)
    gl.depthFunc(gl.ALWAYS)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 0, 1, 5.0), RED)  # left: beyond far
    draw(gl, gl.TRIANGLES, quad(0, -1, 1, 1, -5.0), GREEN)  # right: before near
    gl.disable(ext.DEPTH_CLAMP_EXT)
    gl.depthFunc(gl.LESS)
    draw(gl, gl.TRIANGLES, quad(-1, 0, 1, 1, 0.998), BLUE)  # window 0.999: passes left only
    gl.depthFunc(gl.GEQUAL)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 0, -1.0), WHITE)  # window 0: passes right only
    px = pixels(gl)
    assert (px[8:, :8] == [0, 0, 255, 255]).all() and (px[8:, 8:] == [0, 255, 0, 255]).all()
    assert (px[:8, :8] == [255, 0, 0, 255]).all() and (px[:8, 8:] == 255).all()


def test_triangle_crossing_near_and_far_keeps_its_whole_coverage(path: str) -> None:
    """Not clipped: the coverage equals that of the same triangle flattened to z = 0."""
    gl = context(path, 32, 32)
    ext = gl.getExtension("EXT_depth_clamp")
    tri = np.array([[-0.9, -0.8, -3.0], [0.8, -0.9, 0.2], [0.1, 0.9, 4.0]], np.float32)
    flat = tri.copy()
    flat[:, 2] = 0
    clear(gl)
    draw(gl, gl.TRIANGLES, flat, RED)
    want = pixels(gl)
    clear(gl)
    draw(gl, gl.TRIANGLES, tri, RED)
    clipped = pixels(gl)
    assert (clipped[..., 0] > 0).sum() < (want[..., 0] > 0).sum()  # without: near/far cut it
    clear(gl)
    gl.enable(ext.DEPTH_CLAMP_EXT)
    draw(gl, gl.TRIANGLES, tri, RED)
    assert np.array_equal(pixels(gl), want)
    # lines and points are not clipped against near/far either
    clear(gl)
    draw(gl, gl.LINES, np.array([[-0.9, 0.5, -4.0], [0.9, 0.5, 4.0]]), GREEN)
    draw(gl, gl.POINTS, np.array([[0.5, -0.5, 9.0]]), BLUE)
    px = pixels(gl)
    assert (px[..., 1] == 255).sum() >= 28 and (px[..., 2] == 255).sum() == 9


def test_narrow_depth_range_clamps_before_the_test(path: str) -> None:
    """With depthRange(0.25, 0.75) a slope from z_ndc -2 to 2 stores 0.25 .. 0.75 (clamped,
    not clipped); probes at window z 0.24 / 0.26 / 0.74 / 0.76 (LESS) pass or fail."""
    gl = context(path, 32, 32)
    ext = gl.getExtension("EXT_depth_clamp")
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    gl.enable(ext.DEPTH_CLAMP_EXT)
    gl.depthRange(0.25, 0.75)
    gl.depthFunc(gl.ALWAYS)
    slope = np.array([[-1, -1, -2], [1, -1, 2], [1, 1, 2], [-1, -1, -2], [1, 1, 2], [-1, 1, -2]])
    draw(gl, gl.TRIANGLES, slope, RED)
    gl.depthRange(0.0, 1.0)
    gl.disable(ext.DEPTH_CLAMP_EXT)
    gl.depthFunc(gl.LESS)
    probes = [(0.24, GREEN), (0.26, BLUE), (0.74, GREEN), (0.76, BLUE)]
    for j, (zw, color) in enumerate(probes):
        draw(gl, gl.TRIANGLES, quad(-1, -1 + j / 2, 1, -1 + (j + 1) / 2, zw * 2 - 1), color)
    px = pixels(gl)
    # window z of the slope at column c: clamp(0.5 + (c + 0.5 - 16) / 16 * 0.5, .25, .75)
    zc = np.clip(0.5 + (np.arange(32) + 0.5 - 16) / 16 * 0.5, 0.25, 0.75)
    for j, (zw, color) in enumerate(probes):
        rows = px[8 * j + 1 : 8 * j + 7]
        passed = zw < zc
        assert (rows[:, passed, :3] == np.array(color[:3]) * 255).all(), j
        assert (rows[:, ~passed, :3] == [255, 0, 0]).all(), j
    assert (zc == 0.25).sum() == 8 and (zc == 0.75).sum() == 8  # the clamp is exercised


def test_restored_context_forgets_the_extension_and_its_state() -> None:
    """A restored context starts with default state and no extensions enabled (WebGL 1.0
    section 5.15.3): DEPTH_CLAMP_EXT is an unknown cap again until getExtension."""
    gl = context("numpy")
    canvas = gl.canvas
    canvas.addEventListener("webglcontextlost", lambda e: e.preventDefault())
    ext = gl.getExtension("EXT_depth_clamp")
    gl.enable(ext.DEPTH_CLAMP_EXT)
    lose = gl.getExtension("WEBGL_lose_context")
    lose.loseContext()
    assert gl.isEnabled(DEPTH_CLAMP_EXT) is False  # lost: every is* query is false
    lose.restoreContext()
    canvas.process_pending_restore()
    gl.getError()
    gl.enable(DEPTH_CLAMP_EXT)
    assert gl.getError() == gl.INVALID_ENUM
    gl.getExtension("EXT_depth_clamp")
    assert gl.isEnabled(DEPTH_CLAMP_EXT) is False
