"""EXT_clip_control: clipControlEXT(origin, depth), CLIP_ORIGIN_EXT / CLIP_DEPTH_MODE_EXT.
UPPER_LEFT_EXT negates y_d (the image flips vertically; the area sign used for facing is
negated too, so facing is unchanged); ZERO_TO_ONE_EXT makes the view volume 0 <= z_c <= w_c
and z_w = (f - n) z_d + n (OpenGL 4.5 sections 13.5, 13.6.1 and 14.6.1)."""

from __future__ import annotations

import numpy as np
import pytest

from tests.extensions.drawing import FS_FACING, clear, context, draw, pixels, quad

CLIP_ORIGIN_EXT, CLIP_DEPTH_MODE_EXT = 0x935C, 0x935D
LOWER_LEFT_EXT, UPPER_LEFT_EXT = 0x8CA1, 0x8CA2
NEGATIVE_ONE_TO_ONE_EXT, ZERO_TO_ONE_EXT = 0x935E, 0x935F
RED, GREEN, BLUE = (1, 0, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1)


def test_parameters_unknown_before_enabling() -> None:
    gl = context("numpy")
    for pname in (CLIP_ORIGIN_EXT, CLIP_DEPTH_MODE_EXT):
        assert gl.getParameter(pname) is None
        assert gl.getError() == gl.INVALID_ENUM


def test_state_and_errors() -> None:
    gl = context("numpy")
    ext = gl.getExtension("EXT_clip_control")
    assert (ext.LOWER_LEFT_EXT, ext.UPPER_LEFT_EXT) == (LOWER_LEFT_EXT, UPPER_LEFT_EXT)
    assert (ext.NEGATIVE_ONE_TO_ONE_EXT, ext.ZERO_TO_ONE_EXT) == (0x935E, 0x935F)
    assert (ext.CLIP_ORIGIN_EXT, ext.CLIP_DEPTH_MODE_EXT) == (CLIP_ORIGIN_EXT, CLIP_DEPTH_MODE_EXT)
    assert gl.getParameter(CLIP_ORIGIN_EXT) == LOWER_LEFT_EXT
    assert gl.getParameter(CLIP_DEPTH_MODE_EXT) == NEGATIVE_ONE_TO_ONE_EXT
    for origin in (LOWER_LEFT_EXT, UPPER_LEFT_EXT):
        for depth in (NEGATIVE_ONE_TO_ONE_EXT, ZERO_TO_ONE_EXT):
            ext.clipControlEXT(origin, depth)
            assert gl.getParameter(CLIP_ORIGIN_EXT) == origin
            assert gl.getParameter(CLIP_DEPTH_MODE_EXT) == depth
    assert gl.getError() == gl.NO_ERROR
    for bad in ((gl.FRONT, ZERO_TO_ONE_EXT), (UPPER_LEFT_EXT, 0), (ZERO_TO_ONE_EXT, LOWER_LEFT_EXT)):
        ext.clipControlEXT(*bad)
        assert gl.getError() == gl.INVALID_ENUM
    # a failed call changes nothing
    assert gl.getParameter(CLIP_ORIGIN_EXT) == UPPER_LEFT_EXT
    assert gl.getParameter(CLIP_DEPTH_MODE_EXT) == ZERO_TO_ONE_EXT
    with pytest.raises(TypeError):
        ext.clipControlEXT(UPPER_LEFT_EXT)


def _scene(gl, cull: bool) -> np.ndarray:
    clear(gl)
    if cull:
        gl.enable(gl.CULL_FACE)
    ccw = np.array([[-0.9, -0.9], [-0.2, -0.7], [-0.6, 0.8]])
    cw = np.array([[0.1, 0.9], [0.8, -0.5], [0.3, -0.9]])
    draw(gl, gl.TRIANGLES, np.concatenate([ccw, cw]), GREEN)  # FS_FACING: back ones blue
    draw(gl, gl.LINES, np.array([[-1, 0.9], [1, 0.2]]), RED)
    draw(gl, gl.POINTS, np.array([[0.5, 0.6]]), (1, 1, 0, 1))
    return pixels(gl)


@pytest.mark.parametrize("cull", [False, True])
def test_upper_left_origin_flips_the_image_and_keeps_facing(path: str, cull: bool) -> None:
    gl = context(path, 32, 32, fs=FS_FACING)
    ext = gl.getExtension("EXT_clip_control")
    want = _scene(gl, cull)[::-1]
    ext.clipControlEXT(ext.UPPER_LEFT_EXT, ext.NEGATIVE_ONE_TO_ONE_EXT)
    got = _scene(gl, cull)
    assert np.array_equal(got, want)
    assert (got[..., 2] == 255).any() != cull  # the CW triangle: back-facing (or culled)
    assert (got[..., 1] == 255).sum() > 50


def test_zero_to_one_depth_mapping(path: str) -> None:
    """z_ndc 0.5 maps to window 0.5 in ZERO_TO_ONE_EXT mode, window 0.75 by default."""
    gl = context(path, 16, 16)
    ext = gl.getExtension("EXT_clip_control")
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.ALWAYS)
    ext.clipControlEXT(ext.LOWER_LEFT_EXT, ext.ZERO_TO_ONE_EXT)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1, 0.5), RED)  # window 0.5
    ext.clipControlEXT(ext.LOWER_LEFT_EXT, ext.NEGATIVE_ONE_TO_ONE_EXT)
    gl.depthFunc(gl.EQUAL)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 0, 1, 0.0), GREEN)  # window 0.5: equal
    draw(gl, gl.TRIANGLES, quad(0, -1, 1, 1, 0.5), BLUE)  # window 0.75: not equal
    px = pixels(gl)
    assert (px[:, :8] == [0, 255, 0, 255]).all() and (px[:, 8:] == [255, 0, 0, 255]).all()
    # with a depth range: z_w = (f - n) z_d + n
    gl.depthRange(0.2, 0.6)
    ext.clipControlEXT(ext.LOWER_LEFT_EXT, ext.ZERO_TO_ONE_EXT)
    gl.depthFunc(gl.ALWAYS)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1, 0.25), RED)  # 0.4 * 0.25 + 0.2 = 0.3
    gl.depthRange(0, 1)
    ext.clipControlEXT(ext.LOWER_LEFT_EXT, ext.NEGATIVE_ONE_TO_ONE_EXT)
    gl.depthFunc(gl.LESS)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 0, 1, -0.402), GREEN)  # window 0.299: in front
    draw(gl, gl.TRIANGLES, quad(0, -1, 1, 1, -0.398), BLUE)  # window 0.301: behind
    px = pixels(gl)
    assert (px[:, :8] == [0, 255, 0, 255]).all() and (px[:, 8:] == [255, 0, 0, 255]).all()


def test_zero_to_one_near_plane_is_z_zero(path: str) -> None:
    """A quad at z_c = -0.1 is inside the default volume and outside the [0, 1] one."""
    gl = context(path, 8, 8)
    ext = gl.getExtension("EXT_clip_control")
    clear(gl)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1, -0.1), RED)
    assert (pixels(gl) == [255, 0, 0, 255]).all()
    clear(gl)
    ext.clipControlEXT(ext.LOWER_LEFT_EXT, ext.ZERO_TO_ONE_EXT)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1, -0.1), RED)
    draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1, 0.0), GREEN)  # on the near plane: kept
    assert (pixels(gl) == [0, 255, 0, 255]).all()
    # a triangle crossing z = 0 is cut there: its z < 0 half disappears
    clear(gl)
    draw(gl, gl.TRIANGLES, np.array([[-1, -1, -1], [1, -1, 1], [1, 1, 1], [-1, -1, -1],
                                     [1, 1, 1], [-1, 1, -1]]), BLUE)  # fmt: skip
    px = pixels(gl)
    assert (px[:, 5:, 2] == 255).all() and (px[:, :3, 2] == 0).all()
