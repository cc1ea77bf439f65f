"""Differential scenes for the fixed-function extensions (EXT_blend_minmax,
EXT_polygon_offset_clamp, EXT_depth_clamp, EXT_clip_control, WEBGL_polygon_mode): the same
calls on pywebgl and on Chromium (ANGLE on SwiftShader offers all five), compared pixel for
pixel by ``test_fixed_function_chromium.py`` against ``data/fixed_function_oracle.npz``.

Re-record after changing a scene (needs /usr/bin/chromium and Playwright's Python package):
``python3 -m tests.extensions.record_fixed_function [NAME ...]``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tests.differential.scenes import (
    FS_COLOR,
    VS_COLOR,
    Spec,
    attrib,
    clear,
    color_draw,
    program,
    quad,
)

SCENES: dict[str, Spec] = {}


def scene(**kw: Any):
    def register(fn):
        SCENES[fn.__name__] = Spec(fn, **kw)
        return fn

    return register


def _tri(points: list[tuple[float, float, float]]) -> np.ndarray:
    return np.asarray(points, np.float32)


# -- EXT_blend_minmax ----------------------------------------------------------------------------
@scene(w=48, h=32, tol=0, note="exact: min/max of two RGBA8-encoded values, factors unused")
def blend_minmax_equations(gl: Any) -> None:
    ext = gl.getExtension("EXT_blend_minmax")
    clear(gl, 0.2, 0.5, 0.7, 0.6)
    gl.enable(gl.BLEND)
    prog = program(gl, VS_COLOR, FS_COLOR)
    cases = [
        (ext.MIN_EXT, ext.MIN_EXT, gl.ONE, gl.ONE),
        (ext.MAX_EXT, ext.MAX_EXT, gl.SRC_ALPHA, gl.ZERO),
        (ext.MIN_EXT, ext.MAX_EXT, gl.ZERO, gl.ZERO),
        (ext.MAX_EXT, ext.MIN_EXT, gl.CONSTANT_COLOR, gl.ONE_MINUS_DST_ALPHA),
        (ext.MAX_EXT, gl.FUNC_ADD, gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA),
        (gl.FUNC_SUBTRACT, ext.MIN_EXT, gl.ONE, gl.ONE),
    ]
    gl.blendColor(0.1, 0.9, 0.3, 0.5)
    for i, (eq_rgb, eq_a, src, dst) in enumerate(cases):
        gl.blendEquationSeparate(eq_rgb, eq_a)
        gl.blendFunc(src, dst)
        x0, x1 = -1 + i / 3, -1 + (i + 1) / 3
        pos = quad(x0, -1, x1, 1)
        # a colour gradient across the strip: each channel crosses the clear colour
        col = np.array([[0.0, 1.0, 0.3, 0.0], [1.0, 0.0, 0.9, 1.0], [1.0, 0.2, 0.5, 0.8],
                        [0.0, 1.0, 0.3, 0.0], [1.0, 0.2, 0.5, 0.8], [0.1, 0.6, 0.1, 0.4]],
                       np.float32)  # fmt: skip
        attrib(gl, prog, "a_pos", pos, 3)
        attrib(gl, prog, "a_col", col, 4)
        gl.uniform1f(gl.getUniformLocation(prog, "u_ps"), 1.0)
        gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.getError()


# -- EXT_polygon_offset_clamp --------------------------------------------------------------------
@scene(w=64, h=32, tol=0, note="exact: which of two differently clamped offsets wins")
def polygon_offset_clamp_slopes(gl: Any) -> None:
    ext = gl.getExtension("EXT_polygon_offset_clamp")
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    gl.enable(gl.POLYGON_OFFSET_FILL)
    prog = program(gl, VS_COLOR, FS_COLOR)
    # each strip: window z 0.2 .. 0.8 across its 8 columns (slope 0.075 per pixel); drawn
    # once with offset clamp a (depth ALWAYS), then again with clamp b under ``func``
    u22 = float(1 << 22)  # 2**22 units of 2**-24: 0.25
    cases = [(64, 0, 0.1, 0.3, gl.GREATER), (64, 0, 0.25, 0.5, gl.GREATER),
             (-64, 0, -0.25, -0.5, gl.LESS), (0, u22, 0.1, 0.0, gl.GREATER),
             (-8, -3, -0.05, 0.0, gl.LESS), (64, 0, 0.1, 0.1, gl.EQUAL),
             (16, 0, 0.0, 0.2, gl.LESS), (-16, 0, -0.3, -0.3, gl.EQUAL)]  # fmt: skip
    for i, (factor, units, clamp_a, clamp_b, func) in enumerate(cases):
        x0, x1 = -1 + i / 4, -1 + (i + 1) / 4
        pos = np.array([[x0, 0, -0.6], [x1, 0, 0.6], [x1, 1, 0.6],
                        [x0, 0, -0.6], [x1, 1, 0.6], [x0, 1, -0.6]], np.float32)  # fmt: skip
        gl.depthFunc(gl.ALWAYS)
        ext.polygonOffsetClampEXT(factor, units, clamp_a)
        color_draw(gl, gl.TRIANGLES, pos, [0.2, 0.2, 0.2, 1], prog=prog)
        gl.depthFunc(func)
        ext.polygonOffsetClampEXT(factor, units, clamp_b)
        color_draw(gl, gl.TRIANGLES, pos, [1, 0.5, 0, 1], prog=prog)
    # bottom half: bands of slopes (rows) offset by factor 2 under clamps (columns), then a
    # flat probe at window z 0.55: its edge in each cell moves with the clamped offset
    clamps = (0.0, 0.01, 0.02, 0.04, 0.08, -0.02, 0.005, 1e-4)
    for j, a in enumerate((0.05, 0.1, 0.2, 0.3, 0.45, 0.6, 0.8, 1.0)):
        y0, y1 = -1 + j / 8, -1 + (j + 1) / 8
        for i, c in enumerate(clamps):
            x0, x1 = -1 + i / 4, -1 + (i + 1) / 4
            pos = np.array([[x0, y0, -a], [x1, y0, a], [x1, y1, a],
                            [x0, y0, -a], [x1, y1, a], [x0, y1, -a]], np.float32)  # fmt: skip
            gl.depthFunc(gl.ALWAYS)
            ext.polygonOffsetClampEXT(2, 0, c)
            color_draw(gl, gl.TRIANGLES, pos, [0.1, 0.2 + j / 10, 0.6, 1], prog=prog)
    gl.disable(gl.POLYGON_OFFSET_FILL)
    gl.depthFunc(gl.LESS)
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 0, 0.1), [1, 1, 0.2, 1], prog=prog)
    gl.polygonOffset(0, 0)


# -- EXT_depth_clamp ---------------------------------------------------------------------------
@scene(w=64, h=32, tol=0, note="exact: coverage and depth order of primitives past near/far")
def depth_clamp_past_near_far(gl: Any) -> None:
    ext = gl.getExtension("EXT_depth_clamp")
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.LEQUAL)
    prog = program(gl, VS_COLOR, FS_COLOR)
    gl.enable(ext.DEPTH_CLAMP_EXT)
    # a triangle crossing the far plane and one crossing the near plane: not clipped
    color_draw(gl, gl.TRIANGLES, _tri([(-1, -1, 3), (0, -1, -0.2), (-0.5, 1, 1.5)]),
               [1, 0, 0, 1], prog=prog)  # fmt: skip
    color_draw(gl, gl.TRIANGLES, _tri([(0, -1, -3), (1, -1, 0.4), (0.5, 1, -1.5)]),
               [0, 1, 0, 1], prog=prog)  # fmt: skip
    # a full-screen layer exactly at the far plane: LEQUAL passes where the clamped depth is 1
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 0, 1.0), [0, 0, 1, 1], prog=prog)
    # a layer at the near plane: passes only where clamped depth is 0
    gl.depthFunc(gl.LESS)
    color_draw(gl, gl.TRIANGLES, quad(-1, 0, 1, 1, -0.999), [1, 1, 0, 1], prog=prog)
    gl.disable(ext.DEPTH_CLAMP_EXT)
    # the same geometry without the clamp is clipped
    gl.depthFunc(gl.ALWAYS)
    gl.viewport(0, 0, 16, 16)
    color_draw(gl, gl.TRIANGLES, _tri([(-1, -1, 3), (1, -1, -0.2), (0, 1, 1.5)]),
               [1, 0, 1, 1], prog=prog)  # fmt: skip


@scene(w=32, h=32, tol=0, note="exact: depth clamped to a narrow depthRange before the test")
def depth_clamp_depth_range(gl: Any) -> None:
    ext = gl.getExtension("EXT_depth_clamp")
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    prog = program(gl, VS_COLOR, FS_COLOR)
    gl.enable(ext.DEPTH_CLAMP_EXT)
    gl.depthRange(0.25, 0.75)
    gl.depthFunc(gl.ALWAYS)
    # a slope over the whole screen from z_ndc -2 to 2: window z 0.25 .. 0.75 clamped
    color_draw(gl, gl.TRIANGLES, np.array([[-1, -1, -2], [1, -1, 2], [1, 1, 2],
                                          [-1, -1, -2], [1, 1, 2], [-1, 1, -2]], np.float32),
               [0.5, 0.5, 0.5, 1], prog=prog)  # fmt: skip
    gl.depthRange(0.0, 1.0)
    gl.disable(ext.DEPTH_CLAMP_EXT)
    gl.depthFunc(gl.LESS)
    # probes at window z 0.24 / 0.26 / 0.74 / 0.76 in four rows
    for j, zw in enumerate((0.24, 0.26, 0.74, 0.76)):
        color_draw(gl, gl.TRIANGLES, quad(-1, -1 + j / 2, 1, -1 + (j + 1) / 2, zw * 2 - 1),
                   [j % 2, 1 - j % 2, j / 3, 1], prog=prog)  # fmt: skip


@scene(w=32, h=32, tol=0, note="exact: lines and points past near/far are kept and clamped")
def depth_clamp_lines_points(gl: Any) -> None:
    ext = gl.getExtension("EXT_depth_clamp")
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    prog = program(gl, VS_COLOR, FS_COLOR)
    gl.enable(ext.DEPTH_CLAMP_EXT)
    color_draw(gl, gl.LINES, np.array([[-0.9, -0.9, -3, 1], [0.9, 0.5, 3, 1],
                                      [-0.9, 0.2, 4, 1], [0.9, -0.7, 1.5, 2]], np.float32),
               [0, 0, 1, 1], prog=prog)  # fmt: skip
    color_draw(gl, gl.POINTS, np.array([[0.5, 0.5, -3, 1], [-0.5, 0.5, 5, 1]], np.float32),
               [0, 1, 0, 1], psize=3, prog=prog)  # fmt: skip
    gl.disable(ext.DEPTH_CLAMP_EXT)
    gl.depthFunc(gl.LEQUAL)  # passes where the clamped depth is 1 (the far-plane pieces)
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1, 1.0), [1, 0, 0, 1], prog=prog)


# -- EXT_clip_control ------------------------------------------------------------------------------
VS_FACING = """
attribute vec4 a_pos; attribute vec4 a_col; varying vec4 v_col; uniform float u_ps;
void main() { gl_Position = a_pos; v_col = a_col; gl_PointSize = u_ps; }
"""
FS_FACING = """
precision mediump float; varying vec4 v_col;
void main() {
  gl_FragColor = gl_FrontFacing ? v_col : vec4(v_col.bgr * 0.5, 1.0);
  gl_FragColor.a = fract(gl_FragCoord.y / 8.0);
}"""


@scene(w=64, h=32, tol=1, note="<= 1: varyings interpolated; coverage and facing exact")
def clip_control_origin_facing(gl: Any) -> None:
    ext = gl.getExtension("EXT_clip_control")
    clear(gl)
    prog = program(gl, VS_FACING, FS_FACING)
    tris = _tri([(-0.9, -0.9, 0), (-0.2, -0.7, 0), (-0.6, 0.8, 0),  # CCW
                 (0.1, 0.9, 0), (0.8, -0.5, 0), (0.3, -0.9, 0)])  # CW  # fmt: skip
    col = [[1, 0.2, 0.1, 1]] * 3 + [[0.1, 0.9, 0.4, 1]] * 3
    ext.clipControlEXT(ext.UPPER_LEFT_EXT, ext.NEGATIVE_ONE_TO_ONE_EXT)
    gl.viewport(0, 0, 32, 32)
    color_draw(gl, gl.TRIANGLES, tris, col, prog=prog)
    ext.clipControlEXT(ext.UPPER_LEFT_EXT, ext.ZERO_TO_ONE_EXT)
    gl.enable(gl.CULL_FACE)
    gl.cullFace(gl.BACK)
    gl.viewport(32, 0, 32, 32)
    color_draw(gl, gl.TRIANGLES, tris, col, prog=prog)
    gl.disable(gl.CULL_FACE)
    # points and lines flip too
    ext.clipControlEXT(ext.UPPER_LEFT_EXT, ext.NEGATIVE_ONE_TO_ONE_EXT)
    gl.viewport(0, 0, 64, 32)
    color_draw(gl, gl.LINES, _tri([(-1, 0.9, 0), (1, 0.2, 0)]), [1, 1, 0, 1], prog=prog)
    color_draw(gl, gl.POINTS, _tri([(0.5, 0.7, 0)]), [0, 1, 1, 1], psize=4.0, prog=prog)


@scene(w=32, h=32, tol=0, note="exact: depth order with z_ndc in [0, 1] and its near plane")
def clip_control_zero_to_one_depth(gl: Any) -> None:
    ext = gl.getExtension("EXT_clip_control")
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.LESS)
    prog = program(gl, VS_COLOR, FS_COLOR)
    ext.clipControlEXT(ext.LOWER_LEFT_EXT, ext.ZERO_TO_ONE_EXT)
    # a slope z = -0.5 .. 1 (its z < 0 part is clipped by the near plane z = 0)
    color_draw(gl, gl.TRIANGLES, np.array([[-1, -1, -0.5], [1, -1, 1], [1, 1, 1],
                                          [-1, -1, -0.5], [1, 1, 1], [-1, 1, -0.5]], np.float32),
               [1, 0, 0, 1], prog=prog)  # fmt: skip
    for j, z in enumerate((0.05, 0.3, 0.6, 0.9)):
        color_draw(gl, gl.TRIANGLES, quad(-1, -1 + j / 2, 1, -1 + (j + 1) / 2, z),
                   [0, 1 - j / 4, j / 4, 1], prog=prog)  # fmt: skip
    ext.clipControlEXT(ext.LOWER_LEFT_EXT, ext.NEGATIVE_ONE_TO_ONE_EXT)
    gl.depthFunc(gl.EQUAL)
    # z 0.5 in [-1, 1] mode is window 0.75 = z 0.75 in [0, 1] mode: EQUAL hits the same values
    ext.clipControlEXT(ext.LOWER_LEFT_EXT, ext.ZERO_TO_ONE_EXT)
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 0, 1, 0.75), [1, 1, 1, 1], prog=prog)
    ext.clipControlEXT(ext.LOWER_LEFT_EXT, ext.NEGATIVE_ONE_TO_ONE_EXT)
    color_draw(gl, gl.TRIANGLES, quad(0, -1, 1, 1, 0.5), [1, 1, 0, 1], prog=prog)


# -- WEBGL_polygon_mode --------------------------------------------------------------------------
@scene(w=64, h=64, tol=0, note="exact: each triangle's edges rasterised as lines")
def polygon_mode_wireframe(gl: Any) -> None:
    ext = gl.getExtension("WEBGL_polygon_mode")
    clear(gl)
    prog = program(gl, VS_FACING, FS_FACING)
    ext.polygonModeWEBGL(gl.FRONT_AND_BACK, ext.LINE_WEBGL)
    rng = np.random.default_rng(12)
    pts = rng.uniform(-0.95, 0.95, (24, 2))
    tris = np.concatenate([pts, np.zeros((24, 1))], axis=1).astype(np.float32)
    col = rng.uniform(0.2, 1.0, (24, 4)).astype(np.float32)
    col[:, 3] = 1
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)  # overlapping edges (shared or crossing) add up
    color_draw(gl, gl.TRIANGLES, tris * 0.5 - 0.5, col * 0.5, prog=prog)
    gl.enable(gl.CULL_FACE)
    gl.cullFace(gl.FRONT)
    color_draw(gl, gl.TRIANGLES, tris * 0.5 + [0.5, 0.5, 0], col * 0.5, prog=prog)
    gl.cullFace(gl.BACK)
    color_draw(gl, gl.TRIANGLE_STRIP, tris[:8] * 0.5 + [0.5, -0.5, 0], col[:8] * 0.5, prog=prog)
    gl.disable(gl.CULL_FACE)
    color_draw(gl, gl.TRIANGLE_FAN, tris[:7] * 0.5 + [-0.5, 0.5, 0], col[:7] * 0.5, prog=prog)
    ext.polygonModeWEBGL(gl.FRONT_AND_BACK, ext.FILL_WEBGL)
    color_draw(gl, gl.TRIANGLES, _tri([(0.8, 0.8, 0), (0.95, 0.8, 0), (0.9, 0.95, 0)]),
               [0.2, 0.2, 0.9, 1], prog=prog)  # fmt: skip


@scene(
    w=64,
    h=64,
    xfail="the edges are clipped as lines, and pywebgl clips lines only at the guard band "
    "(pipeline/clip.py clip_lines) where Chromium clips them to the view volume: a few pixels "
    "along the clipped part differ, as for LINES with the same end points",
)
def polygon_mode_clipped_edges(gl: Any) -> None:
    ext = gl.getExtension("WEBGL_polygon_mode")
    clear(gl)
    prog = program(gl, VS_FACING, FS_FACING)
    ext.polygonModeWEBGL(gl.FRONT_AND_BACK, ext.LINE_WEBGL)
    color_draw(gl, gl.TRIANGLES, _tri([(-1.5, -0.2, 0), (0.3, 1.6, 0), (0.9, -1.3, 0)]),
               [0.8, 0.8, 0.8, 1], prog=prog)  # fmt: skip


@scene(w=32, h=32, tol=0, note="exact: LINE-mode edges take POLYGON_OFFSET_LINE's units")
def polygon_mode_line_offset(gl: Any) -> None:
    ext = gl.getExtension("WEBGL_polygon_mode")
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.LESS)
    prog = program(gl, VS_COLOR, FS_COLOR)
    tris = _tri([(-0.8, -0.8, 0.2), (0.8, -0.6, 0.2), (0.1, 0.9, 0.2)])
    color_draw(gl, gl.TRIANGLES, tris, [0.3, 0.3, 0.3, 1], prog=prog)  # filled reference
    ext.polygonModeWEBGL(gl.FRONT_AND_BACK, ext.LINE_WEBGL)
    gl.polygonOffset(0, -4)
    gl.enable(gl.POLYGON_OFFSET_FILL)  # no effect on LINE mode
    color_draw(gl, gl.TRIANGLES, tris, [1, 0, 0, 1], prog=prog)
    gl.enable(ext.POLYGON_OFFSET_LINE_WEBGL)
    color_draw(gl, gl.TRIANGLES, tris[[0, 2, 1]], [0, 1, 0, 1], prog=prog)
    gl.polygonOffset(0, 4)  # pushed behind: fails against the filled triangle, passes outside
    color_draw(gl, gl.TRIANGLES, _tri([(-0.9, 0.9, 0.2), (-0.1, 0.95, 0.2), (-0.95, -0.2, 0.2)]),
               [0, 0, 1, 1], prog=prog)  # fmt: skip


@scene(
    w=32,
    h=32,
    xfail="depth ties between LINE-mode edges offset by factor * m and the filled triangle: "
    "pywebgl's line z is interpolated along the segment's projection (pipeline/setup.py "
    "setup_lines), SwiftShader's along the major axis of its line parallelogram; 1-4 edge "
    "pixels win the other way",
)
def polygon_mode_line_offset_slope(gl: Any) -> None:
    ext = gl.getExtension("WEBGL_polygon_mode")
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.LESS)
    prog = program(gl, VS_COLOR, FS_COLOR)
    tris = _tri([(-0.8, -0.8, 0.2), (0.8, -0.6, -0.5), (0.1, 0.9, 0.7)])
    color_draw(gl, gl.TRIANGLES, tris, [0.3, 0.3, 0.3, 1], prog=prog)
    ext.polygonModeWEBGL(gl.FRONT_AND_BACK, ext.LINE_WEBGL)
    gl.enable(ext.POLYGON_OFFSET_LINE_WEBGL)
    gl.polygonOffset(-1, 0)
    color_draw(gl, gl.TRIANGLES, tris, [1, 0, 0, 1], prog=prog)
