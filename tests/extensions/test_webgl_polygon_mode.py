"""WEBGL_polygon_mode: polygonModeWEBGL(FRONT_AND_BACK, LINE_WEBGL | FILL_WEBGL),
POLYGON_MODE_WEBGL and the POLYGON_OFFSET_LINE_WEBGL capability.  In LINE mode each
triangle that survives culling is rasterised as its three edges, as line segments (the
extension, after ANGLE_polygon_mode; OpenGL 4.5 section 14.6.4)."""

from __future__ import annotations

import numpy as np
import pytest

from tests.extensions.drawing import FS_FACING, clear, context, draw, pixels, quad

POLYGON_MODE_WEBGL, POLYGON_OFFSET_LINE_WEBGL = 0x0B40, 0x2A02
LINE_WEBGL, FILL_WEBGL = 0x1B01, 0x1B02
RED, GREEN = (1, 0, 0, 1), (0, 1, 0, 1)


def test_state_unknown_before_enabling() -> None:
    gl = context("numpy")
    for pname in (POLYGON_MODE_WEBGL, POLYGON_OFFSET_LINE_WEBGL):
        assert gl.getParameter(pname) is None
        assert gl.getError() == gl.INVALID_ENUM
    gl.enable(POLYGON_OFFSET_LINE_WEBGL)
    assert gl.getError() == gl.INVALID_ENUM
    assert gl.isEnabled(POLYGON_OFFSET_LINE_WEBGL) is False
    assert gl.getError() == gl.INVALID_ENUM


def test_state_and_errors() -> None:
    gl = context("numpy")
    ext = gl.getExtension("WEBGL_polygon_mode")
    assert (ext.POLYGON_MODE_WEBGL, ext.POLYGON_OFFSET_LINE_WEBGL) == (0x0B40, 0x2A02)
    assert (ext.LINE_WEBGL, ext.FILL_WEBGL) == (LINE_WEBGL, FILL_WEBGL)
    assert gl.getParameter(POLYGON_MODE_WEBGL) == FILL_WEBGL
    assert gl.getParameter(POLYGON_OFFSET_LINE_WEBGL) is False
    ext.polygonModeWEBGL(gl.FRONT_AND_BACK, ext.LINE_WEBGL)
    assert gl.getParameter(POLYGON_MODE_WEBGL) == LINE_WEBGL
    for face, mode in ((gl.FRONT, FILL_WEBGL), (gl.BACK, FILL_WEBGL), (gl.FRONT_AND_BACK, 0),
                       (gl.FRONT_AND_BACK, 0x1B00)):  # fmt: skip  (0x1B00: GL's POINT mode)
        ext.polygonModeWEBGL(face, mode)
        assert gl.getError() == gl.INVALID_ENUM
    assert gl.getParameter(POLYGON_MODE_WEBGL) == LINE_WEBGL  # failed calls changed nothing
    gl.enable(ext.POLYGON_OFFSET_LINE_WEBGL)
    assert gl.isEnabled(POLYGON_OFFSET_LINE_WEBGL) and gl.getParameter(POLYGON_OFFSET_LINE_WEBGL)
    gl.disable(ext.POLYGON_OFFSET_LINE_WEBGL)
    assert gl.getParameter(POLYGON_OFFSET_LINE_WEBGL) is False
    assert gl.getError() == gl.NO_ERROR


def test_line_mode_draws_the_edges_as_lines(path: str) -> None:
    """Each triangle in LINE mode is exactly the LINES draw of (v0 v1, v1 v2, v2 v0)."""
    gl = context(path, 48, 48)
    ext = gl.getExtension("WEBGL_polygon_mode")
    rng = np.random.default_rng(3)
    tris = rng.uniform(-0.95, 0.95, (30, 2))
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)  # count overlapping fragments
    color = (0.125, 0.125, 0.125, 1)
    clear(gl)
    edges = tris.reshape(-1, 3, 2)[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
    draw(gl, gl.LINES, edges, color)
    want = pixels(gl)
    clear(gl)
    ext.polygonModeWEBGL(gl.FRONT_AND_BACK, ext.LINE_WEBGL)
    draw(gl, gl.TRIANGLES, tris, color)
    got = pixels(gl)
    assert np.array_equal(got, want)
    assert (got[..., 0] > 32).any()  # some pixels got several edge fragments
    # strips and fans: the edges of each of their triangles
    clear(gl)
    draw(gl, gl.TRIANGLE_STRIP, tris[:5], color)
    strip = [tris[[0, 1, 2]], tris[[2, 1, 3]], tris[[2, 3, 4]]]
    got = pixels(gl)
    clear(gl)
    ext.polygonModeWEBGL(gl.FRONT_AND_BACK, ext.FILL_WEBGL)
    draw(gl, gl.LINES, np.concatenate([t[[0, 1, 1, 2, 2, 0]] for t in strip]), color)
    assert np.array_equal(got, pixels(gl))


def test_quad_outline_leaves_the_inside_empty(path: str) -> None:
    """conformance/extensions/webgl-polygon-mode.html: the unit quad in LINE mode draws its
    diagonal and nothing inside the two triangles."""
    gl = context(path, 32, 32)
    ext = gl.getExtension("WEBGL_polygon_mode")
    clear(gl, (1, 1, 1, 1))
    gl.enable(gl.DEPTH_TEST)
    ext.polygonModeWEBGL(gl.FRONT_AND_BACK, ext.LINE_WEBGL)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1), RED)
    px = pixels(gl)
    assert (px[17:30, 2:15] == 255).all() and (px[2:15, 17:30] == 255).all()
    diagonal = px[np.arange(32), np.arange(32)]
    assert (diagonal == [255, 0, 0, 255]).all()
    # polygon offset: POLYGON_OFFSET_FILL does not apply in LINE mode, POLYGON_OFFSET_LINE does
    gl.polygonOffset(0, -2)
    gl.enable(gl.POLYGON_OFFSET_FILL)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1), GREEN)
    assert (pixels(gl)[np.arange(32), np.arange(32)] == [255, 0, 0, 255]).all()
    gl.enable(ext.POLYGON_OFFSET_LINE_WEBGL)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1), GREEN)
    assert (pixels(gl)[np.arange(32), np.arange(32)] == [0, 255, 0, 255]).all()
    # back to FILL: the offset is POLYGON_OFFSET_FILL's again
    ext.polygonModeWEBGL(gl.FRONT_AND_BACK, ext.FILL_WEBGL)
    gl.disable(gl.POLYGON_OFFSET_FILL)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1), (0, 0, 1, 1))
    assert (pixels(gl)[np.arange(32), np.arange(32)] == [0, 255, 0, 255]).all()
    assert (pixels(gl)[20, 5] == [0, 0, 255, 255]).all()


@pytest.mark.parametrize(("cull", "visible"), [("FRONT", "cw"), ("BACK", "ccw"), (None, "both")])
def test_culling_happens_before_the_edges(path: str, cull: str | None, visible: str) -> None:
    gl = context(path, 32, 32, fs=FS_FACING)
    ext = gl.getExtension("WEBGL_polygon_mode")
    ext.polygonModeWEBGL(gl.FRONT_AND_BACK, ext.LINE_WEBGL)
    clear(gl)
    if cull:
        gl.enable(gl.CULL_FACE)
        gl.cullFace(getattr(gl, cull))
    ccw = np.array([[-0.9, -0.9], [-0.1, -0.9], [-0.5, 0.9]])
    cw = np.array([[0.1, -0.9], [0.5, 0.9], [0.9, -0.9]])
    draw(gl, gl.TRIANGLES, np.concatenate([ccw, cw]), GREEN)
    px = pixels(gl)
    left, right = (px[:, :16, 1] == 255).any(), (px[:, 16:, 1] == 255).any()
    assert (left, right) == {"cw": (False, True), "ccw": (True, False), "both": (True, True)}[
        visible
    ]
    # edge fragments are line fragments: gl_FrontFacing is true (as Chromium draws them)
    assert not (px[..., 2] == 255).any()
    gl.enable(gl.CULL_FACE)
    gl.cullFace(gl.FRONT_AND_BACK)
    clear(gl)
    draw(gl, gl.TRIANGLES, np.concatenate([ccw, cw]), GREEN)
    draw(gl, gl.LINES, ccw[:2], RED)  # lines are never culled
    assert (pixels(gl)[..., 1] == 0).all() and (pixels(gl)[..., 0] == 255).any()


def test_points_and_lines_are_not_affected(path: str) -> None:
    gl = context(path, 16, 16)
    ext = gl.getExtension("WEBGL_polygon_mode")
    results = []
    for mode in (FILL_WEBGL, LINE_WEBGL):
        ext.polygonModeWEBGL(gl.FRONT_AND_BACK, mode)
        clear(gl)
        draw(gl, gl.POINTS, np.array([[-0.5, -0.5], [0.5, 0.5]]), GREEN)
        draw(gl, gl.LINE_LOOP, np.array([[-0.8, -0.8], [0.8, -0.6], [0.0, 0.7]]), RED)
        results.append(pixels(gl))
    assert np.array_equal(*results)
