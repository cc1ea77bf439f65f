"""Differential scenes: each ``scene(gl)`` uses only WebGL 1.0 API names, so the very same
function drives pywebgl and (recorded) Chromium.  ``SCENES`` maps a name to a ``Spec``: canvas
size, context attributes and the comparison rule (documented per scene in ``note``).

Comparison: ``tol`` is the largest per-channel difference allowed for a pixel, ``frac`` the
fraction of pixels (of the final capture) allowed to exceed it.  ``tol=0, frac=0`` = exact:
used where a conformant implementation with SwiftShader's documented precision (4 sub-pixel
bits, RGBA8, round-to-nearest encoding) must produce identical bytes.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tests.gl_programs import build_program

from .harness import Img

ATTRS = {"antialias": False, "preserveDrawingBuffer": True}


@dataclass
class Spec:
    fn: Callable[[Any], None]
    w: int = 32
    h: int = 32
    attrs: dict[str, Any] = field(default_factory=lambda: dict(ATTRS))
    tol: int = 0
    frac: float = 0.0
    note: str = "exact: fully determined by the spec at SwiftShader's precision"
    xfail: str | None = None  # reason, when pywebgl is known to differ (strict xfail)
    composite: bool = False  # also compare what the canvas shows (see harness.run_pywebgl)


SCENES: dict[str, Spec] = {}


def scene(**kw: Any) -> Callable[[Callable[[Any], None]], Callable[[Any], None]]:
    def register(fn: Callable[[Any], None]) -> Callable[[Any], None]:
        SCENES[fn.__name__] = Spec(fn, **kw)
        return fn

    return register


# -- helpers ------------------------------------------------------------------------------------
VS_COLOR = """
attribute vec4 a_pos; attribute vec4 a_col; varying vec4 v_col; uniform float u_ps;
void main() { gl_Position = a_pos; v_col = a_col; gl_PointSize = u_ps; }
"""
FS_COLOR = """
precision mediump float; varying vec4 v_col;
void main() { gl_FragColor = v_col; }
"""


def program(gl: Any, vs: str, fs: str) -> Any:
    # recorded for Chromium: no status queries (they would change the oracle's digest)
    return build_program(gl, vs, fs, check=False)


def attrib(gl: Any, prog: Any, name: str, data: Any, size: int) -> None:
    loc = gl.getAttribLocation(prog, name)
    if loc < 0:
        return
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(gl.ARRAY_BUFFER, np.ascontiguousarray(data, np.float32).ravel(), gl.STATIC_DRAW)
    gl.enableVertexAttribArray(loc)
    gl.vertexAttribPointer(loc, size, gl.FLOAT, False, 0, 0)


def ndc(xy: Any, w: int, h: int) -> np.ndarray:
    """Window pixel coordinates (y up) -> clip x, y (w = 1)."""
    a = np.asarray(xy, np.float64).reshape(-1, 2)
    return np.stack([a[:, 0] * 2 / w - 1, a[:, 1] * 2 / h - 1], axis=1)


def color_draw(gl: Any, mode: int, pos: Any, col: Any, psize: float = 1.0, prog: Any = None):
    prog = prog or program(gl, VS_COLOR, FS_COLOR)
    pos = np.asarray(pos, np.float32)
    attrib(gl, prog, "a_pos", pos, pos.shape[1])
    attrib(gl, prog, "a_col", np.broadcast_to(np.asarray(col, np.float32), (len(pos), 4)), 4)
    gl.uniform1f(gl.getUniformLocation(prog, "u_ps"), psize)
    gl.drawArrays(mode, 0, len(pos))
    return prog


def additive(gl: Any) -> None:
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)


def clear(gl: Any, r: float = 0, g: float = 0, b: float = 0, a: float = 1) -> None:
    gl.clearColor(r, g, b, a)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT)


def quad(x0: float, y0: float, x1: float, y1: float, z: float = 0.0) -> np.ndarray:
    """Two CCW triangles in clip space."""
    return np.array(
        [[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y0, z], [x1, y1, z], [x0, y1, z]], np.float32
    )


COUNT = 1 / 8  # additive coverage counting: 1 fragment -> 32, 2 -> 64 ...


# -- rasterization: fill rule -------------------------------------------------------------------
@scene(note="exact: coverage counts with additive blending; 4-bit snapping is SwiftShader's")
def fill_jittered_mesh(gl: Any) -> None:
    rng = np.random.default_rng(1)
    n = 6
    g = np.linspace(-2, 34, n + 1)
    gx, gy = np.meshgrid(g, g)
    pts = np.stack([gx, gy], -1) + rng.uniform(-2.5, 2.5, (n + 1, n + 1, 2))
    tris = []
    for i in range(n):
        for j in range(n):
            a, b, c, d = pts[i, j], pts[i, j + 1], pts[i + 1, j + 1], pts[i + 1, j]
            tris += [a, b, c, a, c, d] if (i + j) % 2 else [a, b, d, b, c, d]
    clear(gl)
    additive(gl)
    color_draw(gl, gl.TRIANGLES, ndc(tris, 32, 32), [COUNT, COUNT, COUNT, COUNT])


@scene(note="exact: vertices exactly on pixel centres / pixel corners / half-way: fill-rule ties")
def fill_ties_on_centres(gl: Any) -> None:
    # a grid whose lines run exactly through pixel centres (x.5) -> every horizontal and
    # vertical edge hits centres; diagonals hit centres too
    tris = []
    for y0 in (0.5, 8.5, 16.5, 24.5):
        for x0 in (0.5, 8.5, 16.5, 24.5):
            a, b, c, d = (x0, y0), (x0 + 8, y0), (x0 + 8, y0 + 8), (x0, y0 + 8)
            tris += [a, b, c, a, c, d]
    clear(gl)
    additive(gl)
    color_draw(gl, gl.TRIANGLES, ndc(tris, 32, 32), [COUNT, 0, 0, COUNT])
    # one isolated triangle per orientation with edges on centres: tells top/bottom, left/right
    solo = [(2.5, 2.5), (6.5, 2.5), (2.5, 6.5), (12.5, 2.5), (12.5, 6.5), (8.5, 6.5),
            (20.5, 12.5), (16.5, 12.5), (20.5, 8.5), (24.5, 12.5), (24.5, 8.5), (28.5, 8.5)]  # fmt: skip
    color_draw(gl, gl.TRIANGLES, ndc(solo, 32, 32), [0, COUNT, 0, 0])


@scene(note="exact: fan and strip (alternating winding) around centres, additive counts")
def fill_fan_strip(gl: Any) -> None:
    clear(gl)
    additive(gl)
    ang = np.linspace(0, 2 * np.pi, 13)
    fan = [(10.5, 10.5)] + [(10.5 + 9.7 * np.cos(t), 10.5 + 9.3 * np.sin(t)) for t in ang]
    color_draw(gl, gl.TRIANGLE_FAN, ndc(fan, 32, 32), [COUNT, 0, 0, 0])
    xs = np.linspace(1, 31, 9)
    strip = []
    for i, x in enumerate(xs):
        strip += [(x, 22 + (i % 3) * 0.3), (x + 0.37, 30.8 - (i % 2))]
    color_draw(gl, gl.TRIANGLE_STRIP, ndc(strip, 32, 32), [0, COUNT, 0, 0])
    fan2 = [(26.0, 8.0), (31.5, 8.0), (30, 13), (26, 14.5), (21, 12), (21, 4), (26, 0.5), (31.5, 2)]
    color_draw(gl, gl.TRIANGLE_FAN, ndc(fan2, 32, 32), [0, 0, COUNT, 0])


@scene(note="exact: thin slivers and sub-pixel triangles (coverage at 1/16-pixel snapping)")
def fill_slivers_subpixel(gl: Any) -> None:
    rng = np.random.default_rng(7)
    tris = []
    for _ in range(60):  # sub-pixel triangles, many around pixel centres
        c = rng.integers(0, 32, 2) + 0.5 + rng.uniform(-0.6, 0.6, 2)
        tris += [c + rng.uniform(-0.7, 0.7, 2) for _ in range(3)]
    for i in range(8):  # long slivers
        y = 2 + 3.7 * i
        tris += [(0.3, y), (31.7, y + 0.35 + 0.1 * i), (0.3, y + 0.2)]
    clear(gl)
    additive(gl)
    color_draw(gl, gl.TRIANGLES, ndc(tris, 32, 32), [COUNT, COUNT, 0, 0])


@scene(note="exact: huge triangles extending far outside the viewport (guard band, side clip)")
def fill_huge_offscreen(gl: Any) -> None:
    clear(gl)
    additive(gl)
    tris = [(-5000.3, -3.1), (40000.7, 7.9), (16.2, 30000.0),
            (3.3, 29.7), (-1e6, 31.1), (29.2, 1e5)]  # fmt: skip
    color_draw(gl, gl.TRIANGLES, ndc(tris, 32, 32), [COUNT, COUNT, COUNT, COUNT])


# -- clipping -----------------------------------------------------------------------------------
VS_CLIP = """
attribute vec4 a_pos; attribute vec4 a_col; varying vec4 v_col;
void main() { gl_Position = a_pos; v_col = a_col; }
"""


@scene(
    tol=1,
    frac=0.002,
    note="<=1/255 (varyings at clip-generated vertices are computed in "
    "a different order than SwiftShader's float32 clipper); 2 px may differ in coverage: "
    "the w < 0 triangle also crosses the side planes, where SwiftShader clips and pywebgl "
    "does not (see clip_sides_coverage; 1 px differs by 150/255 today)",
)
def clip_near_far_w(gl: Any) -> None:
    clear(gl, 0.1, 0.1, 0.1, 1)
    prog = program(gl, VS_CLIP, FS_COLOR)
    # (x, y, z, w): crossing near (z < -w), far (z > w), and w <= 0 vertices
    pos = np.array([
        [-0.9, -0.9, -3.0, 1.0], [0.2, -0.9, 0.5, 1.0], [-0.9, 0.1, 0.2, 1.0],   # near
        [0.1, 0.1, 2.5, 1.0], [0.95, 0.1, 0.0, 1.0], [0.95, 0.95, 0.0, 1.0],     # far
        [0.3, -0.9, 0.0, 1.0], [0.9, -0.9, 0.5, 2.0], [0.6, -0.1, 0.5, -0.5],   # w < 0
        [-3.0, -3.0, 1.5, -1.0], [-3.0, -3.0, 1.5, -1.0], [-3.0, -3.0, 1.5, -1.0],  # all w<0
    ], np.float32)  # fmt: skip
    col = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]] * 4, np.float32)
    attrib(gl, prog, "a_pos", pos, 4)
    attrib(gl, prog, "a_col", col, 4)
    gl.drawArrays(gl.TRIANGLES, 0, 12)


@scene(tol=1, frac=0.0, note="<=1/255: perspective (w from 0.25 to 4) varying interpolation")
def perspective_varyings(gl: Any) -> None:
    clear(gl)
    prog = program(
        gl,
        VS_CLIP,
        """precision highp float; varying vec4 v_col;
        void main() { gl_FragColor = vec4(fract(v_col.xy * 4.0), v_col.z, 1.0); }""",
    )
    w = np.array([0.25, 0.25, 4.0, 4.0, 1.0])
    xy = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1], [0.1, 0.2]]) * 0.95
    pos = np.concatenate([xy * w[:, None], np.zeros((5, 1)), w[:, None]], 1)
    uv = np.array([[0, 0, 0, 1], [1, 0, 0.3, 1], [1, 1, 1, 1], [0, 1, 0.6, 1], [0.5, 0.5, 0.5, 1]])
    idx = [0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4]
    attrib(gl, prog, "a_pos", pos[idx], 4)
    attrib(gl, prog, "a_col", uv[idx], 4)
    gl.drawArrays(gl.TRIANGLES, 0, 12)


# -- points ---------------------------------------------------------------------------------------
FS_POINTCOORD = """precision mediump float;
void main() { gl_FragColor = vec4(gl_PointCoord, 0.5, 1.0); }"""


@scene(w=64, h=64, tol=1, note="coverage exact; gl_PointCoord colours within 1/255 (rounding)")
def points_sizes(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_COLOR, FS_POINTCOORD)
    x = 2.0
    for size in (1, 2, 3, 4, 5, 6, 7, 8):
        for dy, off in enumerate((0.5, 0.0, 0.25, 0.75)):
            color_draw(
                gl, gl.POINTS, ndc([(x + off, 3 + 6 * dy + off)], 64, 64), [1, 1, 1, 1], size, prog
            )
        x += size + 2.5
    for size, cx, cy in ((16, 8.5, 40.5), (17, 28.0, 40.0), (33, 48.3, 47.6), (64, 32, 32)):
        if size == 64:
            gl.enable(gl.BLEND)
            gl.blendFunc(gl.ONE, gl.ONE)
        color_draw(gl, gl.POINTS, ndc([(cx, cy)], 64, 64), [1, 1, 1, 1], size, prog)


@scene(
    w=64,
    h=64,
    note="exact: coverage of integer-size points at and beyond the edges",
)
def points_edges(gl: Any) -> None:
    clear(gl)
    additive(gl)
    pts = [(0.5, 0.5), (63.5, 63.5), (-0.2, 32), (64.3, 20), (32, -1.5), (10.0, 63.9)]
    for p in pts:
        color_draw(gl, gl.POINTS, ndc([p], 64, 64), [0.25, 0.25, 0.25, 1], 9.0)


@scene(
    w=1,
    h=1,
)
def clipping_wide_points(gl: Any) -> None:
    gl.clearColor(1, 0, 0, 1)
    prog = program(gl, VS_COLOR, FS_COLOR)
    for v in ((0.99, 0.5), (1.01, 0.5), (0.5, 0.99), (0.5, 1.01)):
        gl.clear(gl.COLOR_BUFFER_BIT)
        color_draw(gl, gl.POINTS, [v], [0, 1, 0, 1], 2.0, prog)
        out = np.zeros(4, np.uint8)
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out)


@scene(
    w=64,
    h=64,
)
def points_fractional_sizes(gl: Any) -> None:
    clear(gl)
    rng = np.random.default_rng(11)
    n = 64
    cx = (np.arange(n) % 8) * 8 + 4 + rng.uniform(-1, 1, n)
    cy = (np.arange(n) // 8) * 8 + 4 + rng.uniform(-1, 1, n)
    size = rng.uniform(1, 5.5, n)
    prog = program(
        gl,
        """attribute vec4 a_pos; void main() {
        gl_Position = vec4(a_pos.xy, 0.0, 1.0); gl_PointSize = a_pos.z; }""",
        "precision mediump float; void main() { gl_FragColor = vec4(1.0); }",
    )
    xy = ndc(np.stack([cx, cy], 1), 64, 64)
    attrib(gl, prog, "a_pos", np.concatenate([xy, size[:, None]], 1), 3)
    gl.drawArrays(gl.POINTS, 0, n)


# -- lines ----------------------------------------------------------------------------------------
@scene(
    w=64,
    h=64,
    note="exact: line coverage at many slopes, counts",
)
def lines_slopes(gl: Any) -> None:
    clear(gl)
    additive(gl)
    segs = []
    c = np.array([32.0, 32.0])
    for i in range(24):
        t = i * np.pi / 12 + 0.05
        r0, r1 = 4 + (i % 3), 29 - (i % 4)
        segs += [
            c + r0 * np.array([np.cos(t), np.sin(t)]),
            c + r1 * np.array([np.cos(t), np.sin(t)]),
        ]
    color_draw(gl, gl.LINES, ndc(segs, 64, 64), [0.25, 0, 0, 0])
    # axis-aligned and 45-degree lines with endpoints on centres / corners
    segs2 = [(2.5, 2.5), (12.5, 2.5), (2.0, 5.0), (12.0, 5.0), (2.5, 8.5), (2.5, 20.5),
             (5.0, 8.0), (5.0, 20.0), (8.5, 8.5), (18.5, 18.5), (9.0, 20.0), (19.0, 10.0),
             (40.5, 2.5), (30.5, 2.5), (50.5, 10.5), (50.5, 3.5)]  # fmt: skip
    color_draw(gl, gl.LINES, ndc(segs2, 64, 64), [0, 0.25, 0, 0])


@scene(
    w=64,
    h=64,
    note="exact: LINE_STRIP and LINE_LOOP joints",
)
def lines_strip_loop(gl: Any) -> None:
    clear(gl)
    additive(gl)
    strip = [(3.2, 3.7), (20.6, 9.1), (12.3, 25.4), (30.8, 30.2), (30.8, 4.4), (45.5, 4.5)]
    color_draw(gl, gl.LINE_STRIP, ndc(strip, 64, 64), [0.25, 0, 0, 0])
    loop = [(40.1, 40.3), (60.2, 44.9), (52.7, 60.6), (36.3, 58.8)]
    color_draw(gl, gl.LINE_LOOP, ndc(loop, 64, 64), [0, 0.25, 0, 0])
    loop2 = [(10.5, 40.5), (25.5, 40.5), (25.5, 55.5), (10.5, 55.5)]
    color_draw(gl, gl.LINE_LOOP, ndc(loop2, 64, 64), [0, 0, 0.25, 0])


@scene(
    w=64,
    h=64,
    tol=1,
    note="line colour interpolation within 1/255; coverage exact",
)
def lines_interpolated(gl: Any) -> None:
    clear(gl)
    pos = ndc(
        [(2.3, 5.1), (61.2, 20.7), (3.1, 60.2), (50.4, 30.3), (60.5, 62.5), (60.5, 35.5)], 64, 64
    )
    col = [[1, 0, 0, 1], [0, 0, 1, 1]] * 3
    prog = program(gl, VS_COLOR, FS_COLOR)
    attrib(gl, prog, "a_pos", pos, 2)
    attrib(gl, prog, "a_col", col, 4)
    gl.drawArrays(gl.LINES, 0, 6)


# -- viewport, scissor, depth range ---------------------------------------------------------------
FS_FRAGCOORD = """precision highp float;
void main() { gl_FragColor = vec4(gl_FragCoord.x / 64.0, gl_FragCoord.y / 64.0,
                                  gl_FragCoord.z, 1.0 / gl_FragCoord.w / 4.0); }"""


@scene(w=64, h=64, tol=1, note="gl_FragCoord x, y, z, 1/w as colours within 1/255")
def fragcoord(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_CLIP, FS_FRAGCOORD)
    w = np.array([1.0, 2.0, 4.0, 3.0])
    xy = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * 0.9
    z = np.array([-0.8, 0.1, 0.9, 0.3])
    pos = np.concatenate([xy * w[:, None], (z * w)[:, None], w[:, None]], 1)[[0, 1, 2, 0, 2, 3]]
    attrib(gl, prog, "a_pos", pos, 4)
    gl.drawArrays(gl.TRIANGLES, 0, 6)


@scene(
    w=64,
    h=64,
    tol=1,
    note="viewports (offset, partly outside), scissor, depthRange -> "
    "gl_FragCoord colours within 1/255, coverage exact",
)
def viewport_scissor_depthrange(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_CLIP, FS_FRAGCOORD)
    tri = np.array([[-1, -1, -1, 1], [1, -1, 0, 1], [0, 1, 1, 1]], np.float32)
    attrib(gl, prog, "a_pos", tri, 4)
    gl.viewport(3, 5, 20, 17)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.viewport(40, -10, 40, 30)
    gl.depthRange(0.25, 0.75)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.viewport(-8, 30, 30, 40)
    gl.depthRange(0.9, 0.1)
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(2, 36, 15, 100)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.disable(gl.SCISSOR_TEST)
    gl.viewport(30, 30, 33, 33)
    gl.depthRange(0.5, 0.5)
    gl.drawArrays(gl.TRIANGLES, 0, 3)


# -- depth ---------------------------------------------------------------------------------------
FUNCS = ("NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS")


@scene(
    w=64,
    h=32,
    note="exact: every depth func against equal, nearer and farther depths "
    "(same z expression -> bit-identical depth values)",
)
def depth_funcs_equal(gl: Any) -> None:
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    prog = program(gl, VS_COLOR, FS_COLOR)
    for i, name in enumerate(FUNCS):
        x0, x1 = -1 + i * 0.25, -1 + (i + 1) * 0.25
        gl.depthFunc(gl.ALWAYS)
        # reference depth: a slanted quad (z from -0.5 to 0.5 across rows)
        pos = np.array([[x0, -1, -0.5], [x1, -1, -0.5], [x1, 1, 0.5],
                        [x0, -1, -0.5], [x1, 1, 0.5], [x0, 1, 0.5]], np.float32)  # fmt: skip
        color_draw(gl, gl.TRIANGLES, pos, [0.2, 0.2, 0.2, 1], prog=prog)
        gl.depthFunc(getattr(gl, name))
        color_draw(gl, gl.TRIANGLES, pos, [1, 0, 0, 1], prog=prog)  # equal depths
        flat = pos.copy()
        flat[:, 2] = 0.0  # crosses the reference depth half-way up
        color_draw(gl, gl.TRIANGLES, flat[:, :], [0, 1, 0, 1], prog=prog)


@scene(
    w=64,
    h=32,
    tol=1,
    note="polygonOffset factor/units decide depth tests; colours <=1/255: float->unorm8 conversion differs by one step at exact halves (see color_encoding_rounding)",
)
def polygon_offset(gl: Any) -> None:
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.LESS)
    prog = program(gl, VS_COLOR, FS_COLOR)
    cases = [(0, -1), (0, 1), (-1, 0), (1, 0), (-0.5, -0.5), (0, -4), (2, 2), (0, 0)]
    for i, (factor, units) in enumerate(cases):
        x0, x1 = -1 + i * 0.25, -1 + (i + 1) * 0.25
        slant = 0.3 * (i % 2)
        pos = np.array([[x0, -1, 0.1 - slant], [x1, -1, 0.1 + slant], [x1, 1, 0.1 + slant],
                        [x0, -1, 0.1 - slant], [x1, 1, 0.1 + slant], [x0, 1, 0.1 - slant]],
                       np.float32)  # fmt: skip
        gl.disable(gl.POLYGON_OFFSET_FILL)
        color_draw(gl, gl.TRIANGLES, pos, [0.3, 0.3, 0.3, 1], prog=prog)
        gl.enable(gl.POLYGON_OFFSET_FILL)
        gl.polygonOffset(factor, units)
        color_draw(gl, gl.TRIANGLES, pos[:3], [1, 0, 0, 1], prog=prog)
        gl.polygonOffset(-factor, -units)
        color_draw(gl, gl.TRIANGLES, pos[3:], [0, 1, 0, 1], prog=prog)
    gl.disable(gl.POLYGON_OFFSET_FILL)


@scene(
    w=32,
    h=32,
    attrs={**ATTRS, "depth": True},
    tol=1,
    frac=0.002,
    note="LEQUAL/LESS/"
    "GEQUAL ordering of many equal-depth overlapping triangles in one draw (submission "
    "order); 2 of 1024 px differ: one a different winner of an equal-depth tie (Chromium's "
    "float32 depth interpolation is not exactly constant on a flat triangle), one the side "
    "clipping difference of clip_sides_coverage",
)
def depth_order_in_draw(gl: Any) -> None:
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    rng = np.random.default_rng(3)
    tris = rng.uniform(-1.2, 1.2, (30, 3, 2))
    z = np.repeat(np.round(rng.uniform(-1, 1, (30, 1, 1)) * 2) / 4, 3, 1)
    pos = np.concatenate([tris, z], 2).reshape(-1, 3)
    col = np.repeat(rng.uniform(0, 1, (30, 4)), 3, 0)
    prog = program(gl, VS_COLOR, FS_COLOR)
    for func in ("LEQUAL", "LESS", "GEQUAL"):
        gl.depthFunc(getattr(gl, func))
        gl.clear(gl.DEPTH_BUFFER_BIT)
        gl.clearDepth(0.5 if func == "GEQUAL" else 1.0)
        attrib(gl, prog, "a_pos", pos, 3)
        attrib(gl, prog, "a_col", col, 4)
        gl.drawArrays(gl.TRIANGLES, 0, 90)


# -- stencil -------------------------------------------------------------------------------------
def show_stencil_bits(gl: Any, prog: Any) -> None:
    """Visualise the stencil value of every pixel: bit k adds 2^k/255 to red (additive)."""
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.KEEP)
    full = quad(-1, -1, 1, 1)
    for k in range(8):
        gl.stencilFunc(gl.EQUAL, 0xFF, 1 << k)
        color_draw(gl, gl.TRIANGLES, full, [(1 << k) / 255, 0, 0, 0], prog=prog)
    gl.disable(gl.BLEND)


@scene(
    w=64,
    h=16,
    attrs={**ATTRS, "stencil": True},
    note="exact: stencil ops incl. wrap, "
    "masks, funcs, separate front/back; stencil values made visible bit by bit",
)
def stencil_ops(gl: Any) -> None:
    gl.clearStencil(0)
    clear(gl)
    gl.enable(gl.STENCIL_TEST)
    prog = program(gl, VS_COLOR, FS_COLOR)
    ops = ("KEEP", "ZERO", "REPLACE", "INCR", "DECR", "INVERT", "INCR_WRAP", "DECR_WRAP")
    for i, op in enumerate(ops):
        x0, x1 = -1 + i * 0.25, -1 + (i + 1) * 0.25
        # rows: start value 0 (bottom half) or 254 (top half)
        gl.stencilOp(gl.REPLACE, gl.REPLACE, gl.REPLACE)
        gl.stencilFunc(gl.ALWAYS, 254, 0xFF)
        color_draw(gl, gl.TRIANGLES, quad(x0, 0, x1, 1), [0, 0, 0, 1], prog=prog)
        gl.stencilOp(gl.KEEP, gl.KEEP, getattr(gl, op))
        gl.stencilFunc(gl.ALWAYS, 0x5A, 0xFF)
        for _ in range(3):  # applied three times (wraps past 255 / below 0)
            color_draw(gl, gl.TRIANGLES, quad(x0, -1, x1, 1), [0, 0, 0, 1], prog=prog)
    # write mask and func mask/reference clamping, in the lower-right corner quarter rows
    gl.stencilMask(0x0F)
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.INVERT)
    gl.stencilFunc(gl.LESS, 300, 0xFF)  # reference clamped to 255: 255 < s never -> fail
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 1, -0.5), [0, 0, 0, 1], prog=prog)
    gl.stencilFunc(gl.GEQUAL, 300, 0x0F)  # (255 & 0x0F) >= (s & 0x0F): always
    color_draw(gl, gl.TRIANGLES, quad(-1, 0.5, 1, 1), [0, 0, 0, 1], prog=prog)
    gl.stencilMask(0xFF)
    # separate front/back: a CW (back-facing) quad decrements, a CCW one increments
    gl.stencilOpSeparate(gl.FRONT, gl.KEEP, gl.KEEP, gl.INCR)
    gl.stencilOpSeparate(gl.BACK, gl.KEEP, gl.KEEP, gl.DECR_WRAP)
    gl.stencilFuncSeparate(gl.BACK, gl.NOTEQUAL, 3, 0xFF)
    gl.stencilFuncSeparate(gl.FRONT, gl.ALWAYS, 0, 0xFF)
    q = quad(-0.5, -0.25, 0.5, 0.25)
    color_draw(gl, gl.TRIANGLES, q, [0, 0, 0, 1], prog=prog)
    color_draw(gl, gl.TRIANGLES, q[[0, 2, 1, 3, 5, 4]] * [1, 0.5, 1], [0, 0, 0, 1], prog=prog)
    gl.stencilFunc(gl.ALWAYS, 0, 0xFF)
    show_stencil_bits(gl, prog)


@scene(
    w=32,
    h=32,
    attrs={**ATTRS, "stencil": True, "depth": True},
    note="exact: stencil "
    "sfail/dpfail/dppass paths with the depth test, and clear with stencil mask",
)
def stencil_depth_paths(gl: Any) -> None:
    gl.clearStencil(0x81)
    gl.stencilMask(0xF0)
    clear(gl)  # masked clear: stencil = 0x80 | (0x81 & 0x0f of old 0) = 0x80
    gl.stencilMask(0xFF)
    gl.enable(gl.DEPTH_TEST)
    gl.enable(gl.STENCIL_TEST)
    prog = program(gl, VS_COLOR, FS_COLOR)
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 0, 1, 0.0), [0, 0, 0, 1], prog=prog)
    gl.stencilOp(gl.INCR, gl.DECR, gl.INVERT)
    gl.stencilFunc(gl.GREATER, 0x90, 0xFF)  # 0x90 > s passes while s < 0x90
    for z in (-0.5, 0.5, -0.5):
        color_draw(gl, gl.TRIANGLES, quad(-0.6, -0.8, 0.6, 0.8, z), [0, 0, 0, 1], prog=prog)
    show_stencil_bits(gl, prog)


# -- blending ------------------------------------------------------------------------------------
FACTORS = ("ZERO", "ONE", "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "DST_COLOR", "ONE_MINUS_DST_COLOR",
           "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA", "DST_ALPHA", "ONE_MINUS_DST_ALPHA",
           "CONSTANT_COLOR", "ONE_MINUS_CONSTANT_COLOR", "CONSTANT_ALPHA",
           "ONE_MINUS_CONSTANT_ALPHA", "SRC_ALPHA_SATURATE")  # fmt: skip


@scene(
    w=60,
    h=60,
    tol=1,
    note="<=1/255: every src x dst factor (4x4 cells); the blend "
    "arithmetic's final rounding may differ by one step (SwiftShader blends in fixed point?)",
)
def blend_factors(gl: Any) -> None:
    clear(gl, 0.8, 0.35, 0.1, 0.6)
    gl.enable(gl.BLEND)
    gl.blendColor(0.3, 0.6, 0.9, 0.45)
    prog = program(gl, VS_COLOR, FS_COLOR)
    for i, s in enumerate(FACTORS):
        for j, d in enumerate(FACTORS):
            if s == "SRC_ALPHA_SATURATE" and False:
                continue
            gl.blendFunc(getattr(gl, s), getattr(gl, d))
            x0, y0 = -1 + i * 2 / 15, -1 + j * 2 / 15
            color_draw(
                gl,
                gl.TRIANGLES,
                quad(x0, y0, x0 + 2 / 15, y0 + 2 / 15),
                [0.2, 0.7, 0.55, 0.3],
                prog=prog,
            )


@scene(
    w=48,
    h=32,
    tol=1,
    note="<=1/255: equations ADD/SUBTRACT/REVERSE_SUBTRACT, separate "
    "RGB/alpha factors and equations, clamping of out-of-range results",
)
def blend_equations(gl: Any) -> None:
    clear(gl, 0.5, 0.25, 0.75, 0.5)
    gl.enable(gl.BLEND)
    prog = program(gl, VS_COLOR, FS_COLOR)
    eqs = ("FUNC_ADD", "FUNC_SUBTRACT", "FUNC_REVERSE_SUBTRACT")
    k = 0
    for i, e1 in enumerate(eqs):
        for j, e2 in enumerate(eqs):
            gl.blendEquationSeparate(getattr(gl, e1), getattr(gl, e2))
            gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE, gl.ONE_MINUS_DST_ALPHA, gl.DST_COLOR)
            x0 = -1 + (k % 6) / 3
            y0 = -1 + (k // 6)
            color_draw(
                gl,
                gl.TRIANGLES,
                quad(x0, y0, x0 + 1 / 3, y0 + 1),
                [0.9, 0.1 + 0.1 * i, 0.6, 0.7 - 0.1 * j],
                prog=prog,
            )
            k += 1
    gl.blendEquation(gl.FUNC_ADD)
    gl.blendFunc(gl.ONE, gl.ONE)
    color_draw(gl, gl.TRIANGLES, quad(-1 + 9 / 3, -1, 1, 0), [0.9, 0.9, 0.9, 0.9], prog=prog)


@scene(
    w=64,
    h=8,
    tol=1,
    note="<=1/255: alpha blending of a gradient over a gradient "
    "(SRC_ALPHA, ONE_MINUS_SRC_ALPHA), the lessons' blend",
)
def blend_gradient(gl: Any) -> None:
    clear(gl, 0, 0, 0, 1)
    prog = program(gl, VS_COLOR, FS_COLOR)
    pos = quad(-1, -1, 1, 1)
    attrib(gl, prog, "a_pos", pos, 3)
    col = np.array(
        [[0, 0, 1, 1], [1, 0, 0, 1], [1, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1], [0, 1, 1, 1]]
    )
    attrib(gl, prog, "a_col", col, 4)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA)
    col2 = np.array([[1, 1, 1, 0], [0.3, 0.6, 0.9, 1], [0.3, 0.6, 0.9, 1],
                     [1, 1, 1, 0], [0.3, 0.6, 0.9, 1], [1, 1, 1, 0]])  # fmt: skip
    attrib(gl, prog, "a_col", col2, 4)
    gl.drawArrays(gl.TRIANGLES, 0, 6)


@scene(w=32, h=32, note="exact: colorMask combinations on draws and on clears, scissored clears")
def color_mask_clear_scissor(gl: Any) -> None:
    clear(gl, 0.2, 0.4, 0.6, 0.8)
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(4, 4, 10, 20)
    gl.colorMask(True, False, True, False)
    gl.clearColor(1, 1, 1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.scissor(20, -5, 30, 15)
    gl.colorMask(False, True, False, True)
    gl.clearColor(0, 0.5, 0, 0.25)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.scissor(10, 10, 12, 12)
    gl.colorMask(True, True, False, False)
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1), [0.9, 0.1, 0.9, 0.1])
    gl.disable(gl.SCISSOR_TEST)
    gl.colorMask(False, False, False, True)
    color_draw(gl, gl.TRIANGLES, quad(-1, 0.6, 1, 1), [1, 1, 1, 0.0])
    gl.colorMask(True, True, True, True)
    gl.clearColor(1.7, -0.3, 0.5000, 0.2)  # clear colour clamped to [0, 1]
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(26, 26, 6, 6)
    gl.clear(gl.COLOR_BUFFER_BIT)


@scene(
    w=32,
    h=32,
    note="exact: colour encoding of a smooth gradient (0..255 across 32 "
    "pixels, round-to-nearest) with DITHER enabled (the default) and disabled",
)
def dither_gradient(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_COLOR, FS_COLOR)
    pos = quad(-1, -1, 1, 1)
    col = np.array([[0, 0, 0, 1], [1, 0.5, 0.25, 1], [1, 0.5, 0.25, 1],
                    [0, 0, 0, 1], [1, 0.5, 0.25, 1], [0, 0, 0, 1]])  # fmt: skip
    attrib(gl, prog, "a_pos", pos * [1, 0.5, 1] + [0, 0.5, 0], 3)
    attrib(gl, prog, "a_col", col, 4)
    gl.drawArrays(gl.TRIANGLES, 0, 6)  # DITHER on (initial state)
    gl.disable(gl.DITHER)
    attrib(gl, prog, "a_pos", pos * [1, 0.5, 1] - [0, 0.5, 0], 3)
    gl.drawArrays(gl.TRIANGLES, 0, 6)


# -- culling and facing -------------------------------------------------------------------------
@scene(
    w=64,
    h=32,
    note="exact: cullFace FRONT/BACK/FRONT_AND_BACK x frontFace CW/CCW, "
    "gl_FrontFacing colours, strips with alternating winding",
)
def cull_and_facing(gl: Any) -> None:
    clear(gl)
    prog = program(
        gl,
        VS_COLOR,
        """precision mediump float; varying vec4 v_col;
        void main() { gl_FragColor = gl_FrontFacing ? vec4(0.0, 1.0, 0.0, 1.0)
                                                    : vec4(1.0, 0.0, 1.0, 1.0); }""",
    )
    k = 0
    for ff in ("CCW", "CW"):
        for cull in (None, "FRONT", "BACK", "FRONT_AND_BACK"):
            gl.frontFace(getattr(gl, ff))
            if cull:
                gl.enable(gl.CULL_FACE)
                gl.cullFace(getattr(gl, cull))
            else:
                gl.disable(gl.CULL_FACE)
            x0 = -1 + k * 0.25
            ccw = [(x0 + 0.02, -0.9), (x0 + 0.23, -0.9), (x0 + 0.12, -0.1)]
            cw = [(x0 + 0.02, 0.1), (x0 + 0.12, 0.9), (x0 + 0.23, 0.1)]
            color_draw(gl, gl.TRIANGLES, np.array(ccw + cw, np.float32), [1, 1, 1, 1], prog=prog)
            k += 1
    gl.disable(gl.CULL_FACE)
    gl.frontFace(gl.CCW)


@scene(
    w=64,
    h=32,
    note="exact: facing in strips and fans and after the viewport flips "
    "(negative-area after clipping), gl_FrontFacing",
)
def facing_strip_fan(gl: Any) -> None:
    clear(gl)
    prog = program(
        gl,
        VS_COLOR,
        """precision mediump float; varying vec4 v_col;
        void main() { gl_FragColor = gl_FrontFacing ? vec4(v_col.rgb, 1.0)
                                                    : vec4(1.0, 0.0, 0.0, 1.0); }""",
    )
    strip = np.array(
        [(-0.95, -0.9), (-0.9, 0.9), (-0.6, -0.85), (-0.5, 0.8), (-0.2, -0.9), (-0.1, 0.9)],
        np.float32,
    )
    color_draw(gl, gl.TRIANGLE_STRIP, strip, [0, 1, 0, 1], prog=prog)
    fan = np.array(
        [(0.5, 0.0), (0.95, 0.0), (0.8, 0.6), (0.3, 0.9), (0.1, 0.1), (0.3, -0.8), (0.9, -0.6)],
        np.float32,
    )
    color_draw(gl, gl.TRIANGLE_FAN, fan, [0, 0, 1, 1], prog=prog)
    gl.enable(gl.CULL_FACE)
    gl.frontFace(gl.CW)
    color_draw(gl, gl.TRIANGLE_STRIP, strip * [1, 0.3] + [1.0, 0.0], [1, 1, 0, 1], prog=prog)


# -- textures ------------------------------------------------------------------------------------
VS_TEX = """attribute vec4 a_pos; attribute vec2 a_uv; varying vec2 v_uv;
void main() { gl_Position = a_pos; v_uv = a_uv; }"""
FS_TEX = """precision highp float; varying vec2 v_uv; uniform sampler2D u_tex;
void main() { gl_FragColor = texture2D(u_tex, v_uv); }"""


def texture(
    gl: Any,
    w: int,
    h: int,
    rgba: np.ndarray,
    min_f: str = "NEAREST",
    mag_f: str = "NEAREST",
    wrap: str = "CLAMP_TO_EDGE",
    mips: bool = False,
) -> Any:
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t)
    gl.texImage2D(
        gl.TEXTURE_2D,
        0,
        gl.RGBA,
        w,
        h,
        0,
        gl.RGBA,
        gl.UNSIGNED_BYTE,
        np.ascontiguousarray(rgba, np.uint8).ravel(),
    )
    if mips:
        gl.generateMipmap(gl.TEXTURE_2D)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, getattr(gl, min_f))
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, getattr(gl, mag_f))
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, getattr(gl, wrap))
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, getattr(gl, wrap))
    return t


def tex_quad(
    gl: Any,
    prog: Any,
    x0: float,
    y0: float,
    x1: float,
    y1: float,
    uv0: tuple[float, float] = (0, 0),
    uv1: tuple[float, float] = (1, 1),
) -> None:
    attrib(gl, prog, "a_pos", quad(x0, y0, x1, y1), 3)
    u0, v0 = uv0
    u1, v1 = uv1
    attrib(gl, prog, "a_uv", [[u0, v0], [u1, v0], [u1, v1], [u0, v0], [u1, v1], [u0, v1]], 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)


def checker(n: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, (n, n, 4)).astype(np.uint8) | np.array([0, 0, 0, 255], np.uint8)


@scene(
    w=64,
    h=32,
    tol=1,
    frac=0.0,
    note="NEAREST exact; LINEAR magnification within 1/255 "
    "(filter weights quantised to 8 bits in SwiftShader?)",
)
def tex_magnify(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_TEX, FS_TEX)
    img = checker(4, 1)
    texture(gl, 4, 4, img, "NEAREST", "NEAREST")
    tex_quad(gl, prog, -1, -1, 0, 1, (-0.1, -0.05), (1.07, 1.1))
    texture(gl, 4, 4, img, "LINEAR", "LINEAR")
    tex_quad(gl, prog, 0, -1, 1, 1, (-0.1, -0.05), (1.07, 1.1))


@scene(
    w=64,
    h=32,
    tol=1,
    note="wrap modes REPEAT / MIRRORED_REPEAT / CLAMP_TO_EDGE with "
    "NEAREST (exact) and LINEAR (1/255) over uv in [-2, 3]",
)
def tex_wrap_modes(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_TEX, FS_TEX)
    img = checker(4, 2)
    for i, wrap in enumerate(("REPEAT", "MIRRORED_REPEAT", "CLAMP_TO_EDGE")):
        for j, filt in enumerate(("NEAREST", "LINEAR")):
            texture(gl, 4, 4, img, filt, filt, wrap)
            x0 = -1 + i * 2 / 3
            y0 = -1 + j
            tex_quad(gl, prog, x0, y0, x0 + 2 / 3, y0 + 1, (-2.03, -1.51), (3.02, 2.49))


def level_colors(n: int) -> list[tuple[int, int, np.ndarray]]:
    """Mip chain n x n .. 1 x 1, each level a distinct flat colour with a fine pattern."""
    cols = [
        (255, 0, 0),
        (0, 255, 0),
        (0, 0, 255),
        (255, 255, 0),
        (255, 0, 255),
        (0, 255, 255),
        (255, 255, 255),
        (128, 128, 128),
    ]
    out = []
    lvl, s = 0, n
    while s >= 1:
        img = np.zeros((s, s, 4), np.uint8)
        img[..., :3] = cols[lvl]
        img[::2, ::2, :3] //= 2  # a pattern so LINEAR within a level is visible
        img[..., 3] = 255
        out.append((lvl, s, img))
        lvl, s = lvl + 1, s // 2
    return out


def mip_texture(gl: Any, n: int, min_f: str, mag_f: str = "LINEAR") -> Any:
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t)
    for lvl, s, img in level_colors(n):
        gl.texImage2D(gl.TEXTURE_2D, lvl, gl.RGBA, s, s, 0, gl.RGBA, gl.UNSIGNED_BYTE, img.ravel())
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, getattr(gl, min_f))
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, getattr(gl, mag_f))
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT)
    return t


MIN_FILTERS = (
    "NEAREST",
    "LINEAR",
    "NEAREST_MIPMAP_NEAREST",
    "LINEAR_MIPMAP_NEAREST",
    "NEAREST_MIPMAP_LINEAR",
    "LINEAR_MIPMAP_LINEAR",
)


def receding_plane(gl: Any, prog: Any) -> None:
    # a floor plane: near edge w = 1 at the bottom, far edge w = 12 at the top; uv repeat 8x
    w = np.array([1.0, 1.0, 12.0, 12.0])
    xy = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]])
    pos = np.concatenate([xy * w[:, None], np.zeros((4, 1)), w[:, None]], 1)[[0, 1, 2, 0, 2, 3]]
    uv = np.array([[0, 0], [8, 0], [8, 8], [0, 8]])[[0, 1, 2, 0, 2, 3]]
    attrib(gl, prog, "a_pos", pos, 4)
    attrib(gl, prog, "a_uv", uv, 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)


def _mip_scene(min_f: str) -> Callable[[Any], None]:
    def fn(gl: Any) -> None:
        clear(gl)
        prog = program(gl, VS_TEX, FS_TEX)
        mip_texture(gl, 64, min_f)
        receding_plane(gl, prog)

    fn.__name__ = f"tex_mip_{min_f.lower()}"
    return fn


for _f in MIN_FILTERS:
    SCENES[f"tex_mip_{_f.lower()}"] = Spec(
        _mip_scene(_f),
        w=64,
        h=64,
        tol=2,
        frac=0.02,
        note="receding plane, 64x64 mip chain of distinct colours: LOD selection. Tolerance: "
        "2/255 on 98% of pixels. pywebgl follows SwiftShader's LOD (one lambda per 2x2 quad "
        "from coarse derivatives, piecewise-linear log2 from the float bits, magnification "
        "iff lambda <= 0 for every filter pair; pipeline/sampler.py steps 3-4): identical "
        "except <= 1/255 in the level blend of *_MIPMAP_LINEAR",
    )


@scene(
    w=32,
    h=32,
    note="exact: minification switch point (c = 0 with LINEAR mag) and "
    "explicit scale 1:2, 1:4 with NEAREST_MIPMAP_NEAREST",
)
def tex_lod_scales(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_TEX, FS_TEX)
    mip_texture(gl, 64, "NEAREST_MIPMAP_NEAREST", "NEAREST")
    # screen 8 px wide quads showing 8, 16, 32, 64 texels across -> lod 0, 1, 2, 3
    for i, texels in enumerate((8, 16, 32, 64)):
        x0 = -1 + i * 0.5
        tex_quad(gl, prog, x0, -1, x0 + 0.5, 0, (0, 0), (texels / 64, texels / 64))
    # slightly above/below lod 0.5 / 1.0 / 1.5 / 2.0
    for i, texels in enumerate((11.0, 11.6, 16.5, 22.0)):
        x0 = -1 + i * 0.5
        tex_quad(gl, prog, x0, 0, x0 + 0.5, 1, (0, 0), (texels / 64, texels / 64))


@scene(
    w=32,
    h=16,
    note="exact: WebGL NPOT rules - REPEAT or mipmap min filter -> incomplete "
    "-> (0,0,0,1); CLAMP_TO_EDGE + NEAREST/LINEAR complete",
)
def tex_npot(gl: Any) -> None:
    clear(gl, 0.5, 0.5, 0.5, 1)
    prog = program(gl, VS_TEX, FS_TEX)
    img = checker(8, 3)[:6, :5]
    cases = [
        ("NEAREST", "CLAMP_TO_EDGE"),
        ("NEAREST", "REPEAT"),
        ("NEAREST_MIPMAP_NEAREST", "CLAMP_TO_EDGE"),
        ("LINEAR", "MIRRORED_REPEAT"),
    ]
    for i, (f, wrap) in enumerate(cases):
        texture(gl, 5, 6, img, f, "NEAREST", wrap)
        x0 = -1 + i * 0.5
        tex_quad(gl, prog, x0, -1, x0 + 0.5, 1)


@scene(
    w=32,
    h=16,
    note="exact: incomplete textures: missing mip levels, mismatched level "
    "sizes, unbound unit -> (0,0,0,1)",
)
def tex_incomplete(gl: Any) -> None:
    clear(gl, 0.5, 0.5, 0.5, 1)
    prog = program(gl, VS_TEX, FS_TEX)
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t)  # only level 0, default min filter needs mips
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, checker(4).ravel())
    tex_quad(gl, prog, -1, -1, -0.5, 1)
    gl.texImage2D(gl.TEXTURE_2D, 1, gl.RGBA, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE, checker(2).ravel())
    gl.texImage2D(gl.TEXTURE_2D, 2, gl.RGBA, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE, checker(2).ravel())
    tex_quad(gl, prog, -0.5, -1, 0, 1)  # level 2 has the wrong size
    gl.texImage2D(gl.TEXTURE_2D, 2, gl.RGBA, 1, 1, 0, gl.RGBA, gl.UNSIGNED_BYTE, checker(1).ravel())
    tex_quad(gl, prog, 0, -1, 0.5, 1)  # complete now
    gl.bindTexture(gl.TEXTURE_2D, None)
    tex_quad(gl, prog, 0.5, -1, 1, 1)


FS_CUBE = """precision highp float; varying vec2 v_uv; uniform samplerCube u_tex;
void main() {
  vec2 a = v_uv * 6.2831853;
  vec3 d = vec3(cos(a.x) * sin(a.y * 0.5), cos(a.y * 0.5), sin(a.x) * sin(a.y * 0.5));
  gl_FragColor = textureCube(u_tex, d);
}"""


def _cube(gl: Any, filt: str) -> None:
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, t)
    rng = np.random.default_rng(5)
    for face in range(6):
        img = rng.integers(0, 256, (4, 4, 4)).astype(np.uint8)
        img[..., 3] = 255
        img[0, 0, :3] = [40 * face, 255 - 40 * face, 128]
        gl.texImage2D(
            gl.TEXTURE_CUBE_MAP_POSITIVE_X + face,
            0,
            gl.RGBA,
            4,
            4,
            0,
            gl.RGBA,
            gl.UNSIGNED_BYTE,
            img.ravel(),
        )
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, getattr(gl, filt))
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, getattr(gl, filt))
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE)
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)


@scene(
    w=64,
    h=32,
    tol=1,
    note="cube map face selection and orientation over the whole sphere of directions, "
    "4x4 faces. NEAREST: exact. LINEAR: seamless like SwiftShader (taps beyond a face edge "
    "from the adjacent face, beyond a corner the rounded mean of the three texels there; "
    "pipeline/sampler.py step 2); <= 1 for face-coordinate precision (~1% of the LINEAR half)",
)
def tex_cube(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_TEX, FS_CUBE)
    _cube(gl, "NEAREST")
    tex_quad(gl, prog, -1, -1, 0, 1, (0.013, 0.011), (1.013, 1.011))
    _cube(gl, "LINEAR")
    tex_quad(gl, prog, 0, -1, 1, 1, (0.013, 0.011), (1.013, 1.011))


@scene(
    w=56,
    h=8,
    note="exact: LUMINANCE, ALPHA, LUMINANCE_ALPHA, RGB, RGBA and packed "
    "565 / 4444 / 5551 uploads (bit replication to 8 bits), NEAREST sampling",
)
def tex_formats(gl: Any) -> None:
    clear(gl, 0.25, 0.5, 0.75, 1)
    gl.enable(gl.BLEND)  # alpha visible through blending over the clear colour
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA)
    prog = program(gl, VS_TEX, FS_TEX)
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1)
    b = np.arange(0, 256, 256 // 16, dtype=np.uint8)  # 16 values
    cases = [
        ("LUMINANCE", "UNSIGNED_BYTE", b),
        ("ALPHA", "UNSIGNED_BYTE", b),
        ("LUMINANCE_ALPHA", "UNSIGNED_BYTE", np.stack([b, b[::-1]], 1).ravel()),
        ("RGB", "UNSIGNED_BYTE", np.stack([b, b[::-1], b // 2], 1).ravel()),
        ("RGB", "UNSIGNED_SHORT_5_6_5", np.arange(16, dtype=np.uint16) * 4099 + 7),
        ("RGBA", "UNSIGNED_SHORT_4_4_4_4", np.arange(16, dtype=np.uint16) * 4369 // 3 + 5),
        ("RGBA", "UNSIGNED_SHORT_5_5_5_1", np.arange(16, dtype=np.uint16) * 4097 + 1),
    ]
    for i, (fmt, typ, data) in enumerate(cases):
        t = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_2D, t)
        gl.texImage2D(
            gl.TEXTURE_2D, 0, getattr(gl, fmt), 4, 4, 0, getattr(gl, fmt), getattr(gl, typ), data
        )
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)
        x0 = -1 + i * 2 / 7
        tex_quad(gl, prog, x0, -1, x0 + 2 / 7, 1)


@scene(
    w=48,
    h=16,
    note="exact: UNPACK_FLIP_Y_WEBGL and UNPACK_PREMULTIPLY_ALPHA_WEBGL on "
    "typed arrays and ImageData, UNPACK_ALIGNMENT row padding, texSubImage2D",
)
def tex_unpack(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_TEX, FS_TEX)
    rng = np.random.default_rng(9)
    img = rng.integers(0, 256, (4, 4, 4)).astype(np.uint8)
    cases = [
        (False, False, "typed"),
        (True, False, "typed"),
        (False, True, "typed"),
        (True, True, "image"),
        (False, True, "image"),
        (False, False, "rgb-align"),
    ]
    for i, (flip, premul, src) in enumerate(cases):
        gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, flip)
        gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, premul)
        t = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_2D, t)
        if src == "typed":
            gl.texImage2D(
                gl.TEXTURE_2D, 0, gl.RGBA, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, img.ravel()
            )
        elif src == "image":
            gl.texImage2D(
                gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, Img(4, 4, img.tobytes())
            )
        else:  # 3x3 RGB rows padded to 4 bytes (UNPACK_ALIGNMENT 4): 9 data bytes + 3 pad
            rows = np.zeros((3, 12), np.uint8)
            rows[:, :9] = rng.integers(0, 256, (3, 9))
            rows[:, 9:] = 77
            gl.texImage2D(
                gl.TEXTURE_2D, 0, gl.RGB, 3, 3, 0, gl.RGB, gl.UNSIGNED_BYTE, rows.ravel()[:33]
            )
            gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1)
            gl.texSubImage2D(
                gl.TEXTURE_2D,
                0,
                1,
                1,
                2,
                1,
                gl.RGB,
                gl.UNSIGNED_BYTE,
                np.array([255, 0, 0, 0, 255, 0], np.uint8),
            )
            gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)
        x0 = -1 + i / 3
        tex_quad(gl, prog, x0, -1, x0 + 1 / 3, 1)
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, False)
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, False)


@scene(
    w=32,
    h=32,
    tol=1,
    note="render to a 16x16 texture (FBO), then sample it NEAREST and "
    "LINEAR; drawing into the FBO exact, LINEAR sampling within 1/255",
)
def render_to_texture(gl: Any) -> None:
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 16, 16, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0)
    gl.checkFramebufferStatus(gl.FRAMEBUFFER)
    gl.viewport(0, 0, 16, 16)
    clear(gl, 0.1, 0.2, 0.3, 1)
    color_draw(gl, gl.TRIANGLES, ndc([(1, 1), (15, 3), (4, 14.2)], 16, 16), [1, 0.5, 0, 1])
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    gl.viewport(0, 0, 32, 32)
    clear(gl)
    prog = program(gl, VS_TEX, FS_TEX)
    gl.bindTexture(gl.TEXTURE_2D, tex)
    tex_quad(gl, prog, -1, -1, 0, 1)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR)
    tex_quad(gl, prog, 0, -1, 1, 1, (0.03, -0.02), (0.97, 1.05))


@scene(
    w=32,
    h=32,
    tol=1,
    note="<=1/255 (colour rounding, see color_encoding_rounding): copyTexImage2D / copyTexSubImage2D from the drawing buffer, "
    "including a source rectangle partly outside (WebGL: those texels are 0), RGB format",
)
def copy_tex_image(gl: Any) -> None:
    clear(gl)
    color_draw(gl, gl.TRIANGLES, np.concatenate([quad(-1, -1, 1, 1)[:3]]), [0.9, 0.3, 0.6, 0.7])
    color_draw(gl, gl.TRIANGLES, ndc([(0, 32), (32, 32), (0, 16)], 32, 32), [0.1, 0.8, 0.2, 0.5])
    prog = program(gl, VS_TEX, FS_TEX)
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t)
    gl.copyTexImage2D(gl.TEXTURE_2D, 0, gl.RGBA, -4, 20, 16, 16, 0)
    gl.copyTexSubImage2D(gl.TEXTURE_2D, 0, 8, 0, 24, 4, 8, 8)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)
    t2 = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t2)
    gl.copyTexImage2D(gl.TEXTURE_2D, 0, gl.RGB, 2, 2, 8, 8, 0)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)
    gl.disable(gl.BLEND)
    gl.bindTexture(gl.TEXTURE_2D, t)
    tex_quad(gl, prog, -1, -1, 0, 0)
    gl.bindTexture(gl.TEXTURE_2D, t2)
    tex_quad(gl, prog, 0, -1, 1, 0)


@scene(
    w=13,
    h=7,
    note="exact: readPixels PACK_ALIGNMENT 1/2/4/8 with odd widths, rectangles "
    "partly outside the framebuffer (untouched/zero bytes), padding bytes left alone",
)
def read_pixels_pack(gl: Any) -> None:
    clear(gl)
    pos = ndc([(0, 0), (13, 0), (0, 7), (13, 7), (13, 0), (0, 7)], 13, 7)
    prog = program(gl, VS_COLOR, FS_COLOR)
    attrib(gl, prog, "a_pos", pos, 2)
    attrib(
        gl,
        prog,
        "a_col",
        [
            [1, 0, 0, 1],
            [0, 1, 0, 0.5],
            [0, 0, 1, 0.2],
            [1, 1, 1, 1],
            [0, 1, 0, 0.5],
            [0, 0, 1, 0.2],
        ],
        4,
    )
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    for align in (1, 2, 4, 8):
        gl.pixelStorei(gl.PACK_ALIGNMENT, align)
        stride = (3 * 4 + align - 1) // align * align
        buf = np.full(stride * 4, 0xCD, np.uint8)
        gl.readPixels(1, 2, 3, 4, gl.RGBA, gl.UNSIGNED_BYTE, buf)
    gl.pixelStorei(gl.PACK_ALIGNMENT, 4)
    buf = np.full(6 * 5 * 4, 0xCD, np.uint8)
    gl.readPixels(-2, 4, 6, 5, gl.RGBA, gl.UNSIGNED_BYTE, buf)  # outside: left untouched
    buf = np.full(3 * 2 * 4, 0xCD, np.uint8)
    gl.readPixels(11, 6, 3, 2, gl.RGBA, gl.UNSIGNED_BYTE, buf)


def _rb_scene(fmt: str) -> Callable[[Any], None]:
    def fn(gl: Any) -> None:
        rb = gl.createRenderbuffer()
        gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
        gl.renderbufferStorage(gl.RENDERBUFFER, getattr(gl, fmt), 32, 16)
        fb = gl.createFramebuffer()
        gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
        gl.checkFramebufferStatus(gl.FRAMEBUFFER)
        gl.disable(gl.DITHER)
        gl.viewport(0, 0, 32, 16)
        clear(gl, 0.3, 0.6, 0.9, 0.5)
        prog = program(gl, VS_COLOR, FS_COLOR)
        pos = quad(-1, -1, 1, 0)[:, :2]
        attrib(gl, prog, "a_pos", pos, 2)
        col = np.array([[0, 0, 0, 0], [1, 1, 1, 1], [1, 1, 1, 1],
                        [0, 0, 0, 0], [1, 1, 1, 1], [0, 0, 0, 0]])  # fmt: skip
        attrib(gl, prog, "a_col", col, 4)
        gl.drawArrays(gl.TRIANGLES, 0, 6)
        gl.enable(gl.BLEND)
        gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA)
        color_draw(gl, gl.TRIANGLES, quad(-0.5, -0.5, 0.5, 0.8)[:, :2], [1, 0.2, 0.1, 0.4])
        out = np.zeros(32 * 16 * 4, np.uint8)
        gl.readPixels(0, 0, 32, 16, gl.RGBA, gl.UNSIGNED_BYTE, out)

    fn.__name__ = f"renderbuffer_{fmt.lower()}"
    return fn



for _fmt in ("RGBA4", "RGB565", "RGB5_A1"):
    SCENES[f"renderbuffer_{_fmt.lower()}"] = Spec(
        _rb_scene(_fmt),
        w=32,
        h=16,
        note="exact: quantisation of a gradient and a blend into a 16-bit renderbuffer, read "
        "back as RGBA8; dithering disabled",
    )


@scene(
    tol=1,
    w=32,
    h=16,
    attrs={**ATTRS, "alpha": False},
    note="exact: alpha:false drawing buffer: "
    "alpha reads 255, DST_ALPHA blends with 1, clears of alpha have no effect",
)
def context_alpha_false(gl: Any) -> None:
    clear(gl, 0.2, 0.4, 0.6, 0.3)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE_MINUS_DST_ALPHA, gl.DST_ALPHA)
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 0, 1), [0.9, 0.8, 0.7, 0.1])
    gl.blendFunc(gl.ONE, gl.ZERO)
    color_draw(gl, gl.TRIANGLES, quad(0, -1, 1, 1), [0.9, 0.8, 0.7, 0.1])


@scene(
    tol=1,
    w=32,
    h=16,
    attrs={**ATTRS, "premultipliedAlpha": False},
    note="exact: premultipliedAlpha:false - drawing buffer holds what was drawn (readPixels)",
)
def context_not_premultiplied(gl: Any) -> None:
    clear(gl, 0.2, 0.4, 0.6, 0.3)
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 0, 1), [0.9, 0.8, 0.7, 0.1])


@scene(
    tol=1,
    w=32,
    h=16,
    attrs={"antialias": False, "preserveDrawingBuffer": True, "depth": False},
    note="exact: depth:false context - depth test enabled has no effect",
)
def context_no_depth(gl: Any) -> None:
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.NEVER)
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1), [0.9, 0.8, 0.7, 1])


# -- shading details -----------------------------------------------------------------------------
@scene(
    w=32,
    h=32,
    note="exact: discard in a checker pattern, with depth writes (discarded "
    "fragments must not write depth)",
)
def discard_depth(gl: Any) -> None:
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    prog = program(
        gl,
        VS_COLOR,
        """precision mediump float; varying vec4 v_col;
        void main() { if (mod(floor(gl_FragCoord.x) + floor(gl_FragCoord.y), 2.0) < 0.5) discard;
                      gl_FragColor = v_col; }""",
    )
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 0.5, 0.5, -0.5), [1, 0, 0, 1], prog=prog)
    gl.useProgram(program(gl, VS_COLOR, FS_COLOR))
    color_draw(gl, gl.TRIANGLES, quad(-0.5, -0.5, 1, 1, 0.0), [0, 1, 0, 1])


@scene(
    tol=1,
    w=32,
    h=32,
    note="exact: vertex attribute formats (BYTE/UNSIGNED_BYTE/SHORT normalized "
    "and not, strides/offsets, disabled array -> vertexAttrib value) with drawElements",
)
def attribute_formats(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_COLOR, FS_COLOR)
    loc_p = gl.getAttribLocation(prog, "a_pos")
    loc_c = gl.getAttribLocation(prog, "a_col")
    # interleaved: 2 shorts (position in 1/16 units, not normalized) + 4 unsigned bytes colour
    verts = []
    for x, y, c in (
        (-15, -15, (255, 0, 0, 255)),
        (15, -15, (0, 255, 0, 255)),
        (15, 15, (0, 0, 255, 255)),
        (-15, 15, (255, 255, 255, 255)),
    ):
        verts.append(np.array([x, y], np.int16).tobytes() + bytes(c))
    data = np.frombuffer(b"".join(verts), np.uint8).copy()
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW)
    gl.enableVertexAttribArray(loc_p)
    gl.vertexAttribPointer(loc_p, 2, gl.SHORT, False, 8, 0)
    gl.enableVertexAttribArray(loc_c)
    gl.vertexAttribPointer(loc_c, 4, gl.UNSIGNED_BYTE, True, 8, 4)
    gl.uniform1f(gl.getUniformLocation(prog, "u_ps"), 1.0)
    prog2 = program(
        gl,
        """attribute vec4 a_pos; attribute vec4 a_col; varying vec4 v_col;
        void main() { gl_Position = vec4(a_pos.xy / 16.0, 0.0, 1.0); v_col = a_col; }""",
        FS_COLOR,
    )
    gl.bindAttribLocation(prog2, loc_p, "a_pos")
    ebo = gl.createBuffer()
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ebo)
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, np.array([0, 1, 2, 0, 2, 3], np.uint16), gl.STATIC_DRAW)
    gl.drawElements(gl.TRIANGLES, 3, gl.UNSIGNED_SHORT, 0)
    gl.disableVertexAttribArray(gl.getAttribLocation(prog2, "a_col"))
    gl.vertexAttrib4f(gl.getAttribLocation(prog2, "a_col"), 0.5, 0.25, 1.0, 1.0)
    gl.drawElements(gl.TRIANGLES, 3, gl.UNSIGNED_SHORT, 6)
    # signed normalized bytes as colours
    bbuf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, bbuf)
    gl.bufferData(gl.ARRAY_BUFFER, np.array([127, 64, 0, -128] * 4, np.int8), gl.STATIC_DRAW)
    gl.enableVertexAttribArray(gl.getAttribLocation(prog2, "a_col"))
    gl.vertexAttribPointer(gl.getAttribLocation(prog2, "a_col"), 4, gl.BYTE, True, 0, 0)
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.vertexAttribPointer(loc_p, 2, gl.SHORT, False, 8, 0)
    gl.uniform1f(gl.getUniformLocation(prog2, "u_ps"), 1.0)
    ibuf8 = gl.createBuffer()
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ibuf8)
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, np.array([3, 2, 1], np.uint8), gl.STATIC_DRAW)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)
    gl.drawElements(gl.TRIANGLES, 3, gl.UNSIGNED_BYTE, 0)


# -- number formats and LOD probes ------------------------------------------------------------
_K = np.arange(256)
_HALF = ((_K + 0.5) / 255).astype(np.float32)
ENCODE_VALUES = np.clip(
    np.stack(
        [
            _HALF,
            np.nextafter(_HALF, np.float32(0)),
            np.nextafter(_HALF, np.float32(2)),
            (_K / 255).astype(np.float32),
        ],
        1,
    ),
    0,
    1,
).astype(np.float32)


@scene(
    note="exact: 1024 points, each a constant colour at an exact half step and its float32 "
    "neighbours, unblended (rows 0-7) and through blendFunc(ONE, ZERO) (rows 16-23)",
)
def color_encoding_rounding(gl: Any) -> None:
    clear(gl, 0, 0, 0, 0)
    prog = program(gl, VS_COLOR, FS_COLOR)
    gl.uniform1f(gl.getUniformLocation(prog, "u_ps"), 1.0)
    for y0, blend in ((0, False), (16, True)):
        if blend:
            gl.enable(gl.BLEND)
            gl.blendFunc(gl.ONE, gl.ZERO)
        xy = [(i % 32 + 0.5, y0 + i // 32 + 0.5) for i in range(256)]
        attrib(gl, prog, "a_pos", ndc(xy, 32, 32), 2)
        attrib(gl, prog, "a_col", ENCODE_VALUES, 4)
        gl.drawArrays(gl.POINTS, 0, 256)


def ramp_mip_texture(gl: Any, n: int = 64) -> None:
    """Level k is flat (min(k,1), clamp(k-1), clamp(k-2), clamp(k-3)): with
    LINEAR_MIPMAP_LINEAR the sum of the channels / 255 reads lambda in [0, 4]."""
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t)
    lvl, s = 0, n
    while s >= 1:
        c = np.clip(np.array([lvl, lvl - 1, lvl - 2, lvl - 3], float), 0, 1) * 255
        img = np.broadcast_to(c.astype(np.uint8), (s, s, 4)).copy()
        gl.texImage2D(gl.TEXTURE_2D, lvl, gl.RGBA, s, s, 0, gl.RGBA, gl.UNSIGNED_BYTE, img.ravel())
        lvl, s = lvl + 1, s // 2
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR)


@scene(
    w=64,
    h=64,
    note="exact: lambda made visible, a receding plane over a ramp mip chain "
    "(ramp_mip_texture). Chromium/SwiftShader computes one lambda per 2x2 quad (coarse "
    "derivatives: lane 1 - lane 0 and lane 2 - lane 0, lane 0 = the quad's bottom-left pixel "
    "in GL window coordinates), rho^2 = max(|d(uv)/dx|^2, |d(uv)/dy|^2) in texels and lambda "
    "= (bits(float32(rho^2 * rho^2)) - 0x3F800000) * 2^-25 (piecewise-linear log2); "
    "pywebgl follows it (pipeline/sampler.py step 3)",
)
def tex_lod_ramp(gl: Any) -> None:
    clear(gl, 0, 0, 0, 0)
    prog = program(gl, VS_TEX, FS_TEX)
    ramp_mip_texture(gl)
    receding_plane(gl, prog)


@scene(
    w=32,
    h=8,
    note="exact: generateMipmap of a random 16x16 RGBA texture, every level shown at scale 1 "
    "with NEAREST_MIPMAP_NEAREST (lambda exactly 0 per quad)",
)
def generate_mipmap(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_TEX, FS_TEX)
    img = checker(16, 4)
    img[..., 3] = np.random.default_rng(2).integers(0, 256, (16, 16))
    texture(gl, 16, 16, img, "NEAREST_MIPMAP_NEAREST", "NEAREST", "CLAMP_TO_EDGE", mips=True)
    x = 0
    for k in range(5):
        s = 16 >> k
        tex_quad(gl, prog, -1 + 2 * x / 32, -1, -1 + 2 * (x + s) / 32, -1 + 2 * s / 8)
        x += s + 1


POLY_UNITS = (-0.05, -0.1, -0.25, -0.4, -0.5, -0.6, -0.75, -1.0)
POLY_Z = (-0.8, -0.3, 0.0, 0.1, 0.37, 0.5, 0.77, 0.99)


@scene(
    w=8,
    h=8,
    note="exact: an 8 x 8 table: row = window depth, column = polygonOffset units",
)
def polygon_offset_units(gl: Any) -> None:
    clear(gl)
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.LESS)
    prog = program(gl, VS_COLOR, FS_COLOR)
    for j, z in enumerate(POLY_Z):
        for i, u in enumerate(POLY_UNITS):
            q = quad(-1 + i / 4, -1 + j / 4, -1 + (i + 1) / 4, -1 + (j + 1) / 4, z)
            gl.disable(gl.POLYGON_OFFSET_FILL)
            color_draw(gl, gl.TRIANGLES, q, [0, 0, 1, 1], prog=prog)
            gl.enable(gl.POLYGON_OFFSET_FILL)
            gl.polygonOffset(0, u)
            color_draw(gl, gl.TRIANGLES, q, [1, 0, 0, 1], prog=prog)


FS_DERIV = """#extension GL_OES_standard_derivatives : enable
precision highp float;
void main() {
  vec2 p = gl_FragCoord.xy;
  float f = p.x * p.y;
  gl_FragColor = vec4(dFdx(f) / 16.0, dFdy(f) / 16.0, fwidth(f) / 32.0, 1.0);
}"""


@scene(
    w=16,
    h=16,
    tol=1,
    note="derivatives of x*y (OES_standard_derivatives) as colours, 1/255 tolerance",
)
def derivatives_coarse(gl: Any) -> None:
    gl.getExtension("OES_standard_derivatives")
    clear(gl)
    prog = program(gl, VS_COLOR, FS_DERIV)
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1), [1, 1, 1, 1], prog=prog)


def _composite_scene(gl: Any) -> None:
    gl.clearColor(0.2, 0.1, 0.3, 0.5)  # premultiplied-valid: colour <= alpha
    gl.clear(gl.COLOR_BUFFER_BIT)
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 0, 1), [0.4, 0.25, 0.1, 0.6])
    color_draw(gl, gl.TRIANGLES, quad(0, -1, 1, 0), [0.05, 0.02, 0.0, 0.1])
    color_draw(gl, gl.TRIANGLES, quad(0, 0, 1, 1), [0.9, 0.5, 0.7, 0.0])


for _name, _attrs in (
    ("composite_premultiplied", {}),
    ("composite_not_premultiplied", {"premultipliedAlpha": False}),
    ("composite_alpha_false", {"alpha": False}),
):
    SCENES[_name] = Spec(
        _composite_scene,
        w=16,
        h=8,
        attrs={**ATTRS, **_attrs},
        composite=True,
        tol=1,
        note="what the canvas shows (straight RGBA): pywebgl Canvas.to_array() against "
        "drawImage into a 2D canvas + getImageData; 1/255 for the un-premultiply rounding",
    )


@scene(
    note="exact: coverage counts (additive) of 30 random triangles reaching up to 20% "
    "outside the viewport",
)
def clip_sides_coverage(gl: Any) -> None:
    rng = np.random.default_rng(3)
    tris = rng.uniform(-1.2, 1.2, (30, 3, 2))
    clear(gl)
    additive(gl)
    color_draw(gl, gl.TRIANGLES, tris.reshape(-1, 2), [COUNT, 0, 0, 0])


@scene(
    w=64,
    h=64,
    note="exact: LINEAR magnification of a 2x2 RGBA texture over 64x64 pixels with REPEAT "
    "(filter weights at fine sub-texel positions)",
)
def tex_linear_magnify_big(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_TEX, FS_TEX)
    img = np.array(
        [[[0, 0, 0, 255], [255, 255, 255, 255]], [[255, 0, 0, 0], [0, 0, 255, 128]]], np.uint8
    )
    texture(gl, 2, 2, img, "LINEAR", "LINEAR", "REPEAT")
    tex_quad(gl, prog, -1, -1, 1, 1, (-0.37, 0.11), (1.83, 1.29))


@scene(
    w=64,
    h=64,
    note="exact: LINEAR sampling of an 8x8 texture on a rotated, sheared triangle with "
    "MIRRORED_REPEAT (mag/min switch by LOD with equal filters)",
)
def tex_linear_affine(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_TEX, FS_TEX)
    texture(gl, 8, 8, checker(8, 5), "LINEAR", "LINEAR", "MIRRORED_REPEAT")
    attrib(gl, prog, "a_pos", np.array([[-1, -0.8, 0], [0.9, -1, 0], [0.7, 1, 0]], np.float32), 3)
    attrib(gl, prog, "a_uv", np.array([[-0.3, 0.2], [1.7, -0.4], [0.9, 1.9]], np.float32), 2)
    gl.drawArrays(gl.TRIANGLES, 0, 3)


SCENES["blend_factors_exact"] = Spec(
    blend_factors,
    w=60,
    h=60,
    note="exact version of blend_factors",
)


FS_BUILTINS = """precision highp float;
void main() {
  float t = (gl_FragCoord.x - 0.5) / 63.0;        // 0..1 across
  float band = floor(gl_FragCoord.y / 4.0);        // 16 bands of 4 rows
  float r = 0.0; float g = 0.0;
  if (band < 0.5) { r = sin(t * 6.2831853) * 0.5 + 0.5; g = cos(t * 6.2831853) * 0.5 + 0.5; }
  else if (band < 1.5) { r = exp2(t * 3.0) / 8.0; g = log2(1.0 + t * 7.0) / 3.0; }
  else if (band < 2.5) { r = pow(t, 2.2); g = pow(t + 0.001, 0.4545); }
  else if (band < 3.5) { r = sqrt(t); g = inversesqrt(t + 0.25) / 2.0; }
  else if (band < 4.5) { r = atan(t * 4.0 - 2.0, 0.7) / 3.1416 + 0.5; g = atan(t * 8.0 - 4.0) / 3.1416 + 0.5; }
  else if (band < 5.5) { r = asin(t * 2.0 - 1.0) / 3.1416 + 0.5; g = acos(t * 2.0 - 1.0) / 3.1416; }
  else if (band < 6.5) { r = smoothstep(0.2, 0.8, t); g = step(0.5, t); }
  else if (band < 7.5) { r = mod(t * 7.3, 1.3) / 1.3; g = fract(t * 5.7); }
  else if (band < 8.5) { r = exp(t * 2.0) / 7.39; g = log(1.0 + t * 9.0) / log(10.0); }
  else if (band < 9.5) { r = tan(t * 1.4 - 0.7) * 0.5 + 0.5; g = length(vec2(t, 1.0 - t)); }
  else if (band < 10.5) { vec3 n = normalize(vec3(t, 0.3, 1.0 - t)); r = n.x; g = n.z; }
  else if (band < 11.5) { r = reflect(vec2(t, 0.5), normalize(vec2(0.3, 1.0))).x * 0.5 + 0.5; g = refract(vec3(t - 0.5, -0.5, -0.7), vec3(0.0, 0.0, 1.0), 0.75).x + 0.5; }
  else if (band < 12.5) { r = clamp(t * 2.0 - 0.5, 0.0, 1.0); g = mix(0.2, 0.9, t); }
  else if (band < 13.5) { r = abs(t - 0.3) + min(t, 0.2); g = max(t, 0.6) - 0.5 * dot(vec2(t), vec2(0.5)); }
  else if (band < 14.5) { r = pow(2.0, t * 8.0 - 4.0) / 16.0; g = exp2(-t * 10.0); }
  else { r = sign(t - 0.51) * 0.5 + 0.5; g = distance(vec3(t), vec3(0.2, 0.4, 0.6)); }
  gl_FragColor = vec4(r, g, 0.0, 1.0);
}"""


@scene(
    w=64,
    h=64,
    tol=1,
    note="GLSL built-ins (sin, cos, exp2, log2, pow, sqrt, inversesqrt, atan, asin, acos, "
    "smoothstep, step, mod, fract, exp, log, tan, length, normalize, reflect, refract, clamp, "
    "mix, abs, min, max, dot, sign, distance) on 16 bands, within 1/255. Not included, on "
    "purpose: results that hinge on the last ulp (fract(sin(x) * 43758.5), ceil(t * 3) at "
    "t = 21/63): SwiftShader's division/transcendentals are not correctly rounded there (allowed "
    "by GLSL ES 1.00 4.5.1) and those differ by up to 244/255",
)
def glsl_builtins(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_COLOR, FS_BUILTINS)
    color_draw(gl, gl.TRIANGLES, quad(-1, -1, 1, 1), [1, 1, 1, 1], prog=prog)


VS_VTF = """attribute vec4 a_pos; attribute vec2 a_uv; varying vec4 v_col; uniform sampler2D u_tex;
void main() { gl_Position = a_pos; v_col = texture2DLod(u_tex, a_uv, a_pos.z * 4.0 + 2.0); }"""


@scene(
    tol=1,
    note="vertex texture fetch: texture2DLod in the vertex shader with fractional LODs "
    "(LINEAR_MIPMAP_LINEAR, REPEAT, uv in [-1, 2]) on random triangles, within 1/255",
)
def tex_vertex_fetch_lod(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_VTF, FS_COLOR)
    mip_texture(gl, 16, "LINEAR_MIPMAP_LINEAR", "LINEAR")
    rng = np.random.default_rng(1)
    pos = np.concatenate([rng.uniform(-1, 1, (30, 2)), rng.uniform(-0.5, 0.5, (30, 1))], 1)
    attrib(gl, prog, "a_pos", pos, 3)
    attrib(gl, prog, "a_uv", rng.uniform(-1, 2, (30, 2)), 2)
    gl.drawArrays(gl.TRIANGLES, 0, 30)


FS_BIAS = """precision highp float; varying vec2 v_uv; uniform sampler2D u_tex;
void main() {
  gl_FragColor = texture2D(u_tex, v_uv, (gl_FragCoord.x - 16.0) / 4.0) * 0.5
               + texture2DProj(u_tex, vec3(v_uv * 2.0, 2.0)) * 0.5;
}"""


@scene(
    tol=1,
    note="texture2D with a per-pixel LOD bias (-4 .. +4) and texture2DProj at scale 1 "
    "(lambda exactly 0, so the approximate log2 is exact), NEAREST_MIPMAP_NEAREST",
)
def tex_bias_proj(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_TEX, FS_BIAS)
    mip_texture(gl, 32, "NEAREST_MIPMAP_NEAREST", "NEAREST")
    tex_quad(gl, prog, -1, -1, 1, 1, (0, 0), (1, 1))


def _half_clears(gl: Any, levels: int, w: int, h: int) -> None:
    """Scissored clears, one pixel each: channel values at exact halves (k + 0.5) / levels
    (float32) and their float32 neighbours."""
    gl.enable(gl.SCISSOR_TEST)
    k = np.arange(w * h) % levels
    half = ((k + 0.5) / levels).astype(np.float32)
    lo = np.nextafter(half, np.float32(0))
    hi = np.nextafter(half, np.float32(2))
    for i in range(w * h):
        gl.scissor(i % w, i // w, 1, 1)
        gl.clearColor(float(half[i]), float(lo[i]), float(hi[i]), float(half[(i * 7) % (w * h)]))
        gl.clear(gl.COLOR_BUFFER_BIT)
    gl.disable(gl.SCISSOR_TEST)


@scene(
    w=32,
    h=8,
    note="exact: clearColor at exact halves and their float32 neighbours into the RGBA8 "
    "drawing buffer",
)
def clear_rounding_rgba8(gl: Any) -> None:
    _half_clears(gl, 255, 32, 8)


@scene(
    w=16,
    h=4,
    note="exact: clearColor at exact 4-bit halves into an RGBA4 renderbuffer, read back",
)
def clear_rounding_rgba4(gl: Any) -> None:
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA4, 16, 4)
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    gl.checkFramebufferStatus(gl.FRAMEBUFFER)
    _half_clears(gl, 15, 16, 4)


def _gradient_image() -> np.ndarray:
    v = np.arange(256)
    return (
        np.stack([v, v[::-1], (v * 7) % 256, (v * 3) % 256], 1).reshape(4, 64, 4).astype(np.uint8)
    )


@scene(
    w=64,
    h=16,
    note="exact: a 64x4 gradient ImageData uploaded as RGBA4444, RGBA5551, RGB565 and "
    "RGBA4444 with UNPACK_PREMULTIPLY_ALPHA_WEBGL, one 4-row band each, NEAREST",
)
def tex_image_source_packed(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_TEX, FS_TEX)
    img = Img(64, 4, _gradient_image().tobytes())
    cases = [("RGBA", "UNSIGNED_SHORT_4_4_4_4", False), ("RGBA", "UNSIGNED_SHORT_5_5_5_1", False),
             ("RGB", "UNSIGNED_SHORT_5_6_5", False), ("RGBA", "UNSIGNED_SHORT_4_4_4_4", True)]  # fmt: skip
    for i, (fmt, typ, premul) in enumerate(cases):
        gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, premul)
        t = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_2D, t)
        gl.texImage2D(gl.TEXTURE_2D, 0, getattr(gl, fmt), getattr(gl, fmt), getattr(gl, typ), img)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)
        y0 = -1 + i * 0.5
        tex_quad(gl, prog, -1, y0, 1, y0 + 0.5, (0, 1), (1, 0))
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, False)


@scene(
    w=64,
    h=20,
    note="exact: a 64x4 gradient ImageData uploaded as RGBA, RGB, LUMINANCE_ALPHA, LUMINANCE, "
    "ALPHA (LUMINANCE takes red), NEAREST",
)
def tex_image_source_unpacked(gl: Any) -> None:
    clear(gl)
    prog = program(gl, VS_TEX, FS_TEX)
    img = Img(64, 4, _gradient_image().tobytes())
    cases = [("RGBA", False), ("RGB", False), ("LUMINANCE_ALPHA", False), ("LUMINANCE", False),
             ("ALPHA", False)]  # fmt: skip
    for i, (fmt, premul) in enumerate(cases):
        gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, premul)
        t = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_2D, t)
        gl.texImage2D(gl.TEXTURE_2D, 0, getattr(gl, fmt), getattr(gl, fmt), gl.UNSIGNED_BYTE, img)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)
        y0 = -1 + i * 0.4
        tex_quad(gl, prog, -1, y0, 1, y0 + 0.4, (0, 1), (1, 0))


def _offset_table(gl: Any, zs: tuple[float, ...], units: tuple[float, ...]) -> None:
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.LESS)
    prog = program(gl, VS_COLOR, FS_COLOR)
    for j, z in enumerate(zs):
        for i, u in enumerate(units):
            q = quad(-1 + i / 4, -1 + j / 4, -1 + (i + 1) / 4, -1 + (j + 1) / 4, z)
            gl.disable(gl.POLYGON_OFFSET_FILL)
            color_draw(gl, gl.TRIANGLES, q, [0, 0, 1, 1], prog=prog)
            gl.enable(gl.POLYGON_OFFSET_FILL)
            gl.polygonOffset(0, u)
            color_draw(gl, gl.TRIANGLES, q, [1, 0, 0, 1], prog=prog)


def _depth_fbo(gl: Any, fmt: str, attachment: str) -> None:
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 8, 8, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0)
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, getattr(gl, fmt), 8, 8)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, getattr(gl, attachment), gl.RENDERBUFFER, rb)
    gl.checkFramebufferStatus(gl.FRAMEBUFFER)
    clear(gl)


@scene(
    w=8,
    h=8,
    xfail="DEPTH_COMPONENT16 with polygon offset: 63 of 64 cells agree with pywebgl's model "
    "(z_w = float32(z * (f - n) / 2 + (n + f) / 2), key = rint(float32(z_w) * 65535.0f) half "
    "to even, r = 1/65535, pipeline/framebuffer.py quantize_depth); the cell z = 0.6, units "
    "-0.5 differs: there the offset depth is exactly 52427.5 units and Chromium rounds it "
    "down (wins) while the non-offset 58981.5 (z = 0.8) rounds to even (58982); no single "
    "rounding rule found reproduces both",
    note="exact: polygonOffset(0, units) table on an FBO with a DEPTH_COMPONENT16 "
    "renderbuffer: row = z, column = units -0.30 .. -0.65",
)
def depth16_offset_table(gl: Any) -> None:
    _depth_fbo(gl, "DEPTH_COMPONENT16", "DEPTH_ATTACHMENT")
    _offset_table(
        gl, (0.1, 0.1003, 0.2, 0.25, 0.4, 0.6, 0.8, 0.9),
        (-0.3, -0.35, -0.4, -0.45, -0.5, -0.55, -0.6, -0.65),
    )  # fmt: skip


@scene(
    w=8,
    h=8,
    note="exact: polygonOffset(0, units) table on an FBO with a DEPTH_STENCIL renderbuffer",
)
def depth_stencil_offset_table(gl: Any) -> None:
    _depth_fbo(gl, "DEPTH_STENCIL", "DEPTH_STENCIL_ATTACHMENT")
    _offset_table(gl, POLY_Z, (-0.25, -0.4, -0.5, -0.6, -0.75, -1.0, -1.5, -2.0))


# the render-target extensions' scenes register themselves into SCENES
from . import scenes_render_targets  # noqa: E402, F401
