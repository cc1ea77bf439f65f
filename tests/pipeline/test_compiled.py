"""The compiled kernels (pipeline/compiled.py, Numba) against the NumPy path, their oracle:
the same draws through ``SoftwareRenderer(compiled=True)`` and ``(compiled=False)`` must give
identical colour, depth and stencil bytes and the same fragment counts.

* random triangle draws straight into the renderer: every resolve-first mode (each depth
  func, depth writes on and off, no depth test) and the layered path (blending, stencil,
  discard; small chunks), 16-bit (unorm keys) and 24-bit (float32
  keys) depth buffers, perspective w, triangles crossing the near/far planes and the
  viewport, overlapping and disjoint primitives, both facings, gl_FragCoord, quads
  (derivatives, mipmapped textures), NaN and huge coordinates, NaN and infinite colours;
* the deferred-colour command streams of test_deferred.py through the real API and compiler;
* lesson frames (built-in assets) - lesson 4 (overlapping faces), 10 (a world of many
  triangles), 16 (render to texture with a 16-bit depth renderbuffer).
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("numba", reason="the compiled kernels need Numba (pip install '.[fast]')")

from fakes import (  # noqa: E402
    DerivColor,
    FragCoordColor,
    FrontFacingColor,
    PassThrough,
    Textured,
    draw_call,
    target,
)
from test_deferred import run_stream  # noqa: E402

from pywebgl.pipeline import compiled, gl  # noqa: E402
from pywebgl.pipeline.software_renderer import SoftwareRenderer  # noqa: E402
from pywebgl.renderer import FixedFunctionState, StencilFace  # noqa: E402

W, H = 64, 48
FUNCS = [gl.NEVER, gl.LESS, gl.EQUAL, gl.LEQUAL, gl.GREATER, gl.NOTEQUAL, gl.GEQUAL, gl.ALWAYS]


def _mipmapped_texture(rng):
    from pywebgl.renderer import TextureSnapshot

    levels = []
    size = 16
    while size >= 1:
        levels.append(rng.integers(0, 256, (size, size, 4), dtype=np.uint8))
        size //= 2
    return TextureSnapshot(
        target=gl.TEXTURE_2D, levels=[levels], min_filter=gl.LINEAR_MIPMAP_LINEAR,
        mag_filter=gl.LINEAR, wrap_s=gl.REPEAT, wrap_t=gl.REPEAT, complete=True,
    )  # fmt: skip


def _random_draws(seed: int):
    rng = np.random.default_rng(seed)
    draws = []
    for _ in range(int(rng.integers(4, 9))):
        n = int(rng.integers(1, 40))
        pos = np.empty((3 * n, 4))
        w = rng.uniform(0.3, 3.0, 3 * n) if rng.random() < 0.6 else np.ones(3 * n)
        pos[:, 0] = rng.uniform(-1.4, 1.4, 3 * n) * w
        pos[:, 1] = rng.uniform(-1.4, 1.4, 3 * n) * w
        zr = 1.3 if rng.random() < 0.3 else 0.95  # > 1: crossing near and far
        pos[:, 2] = (np.repeat(rng.uniform(-zr, zr, n), 3) + rng.uniform(-0.3, 0.3, 3 * n)) * w
        pos[:, 3] = w
        if rng.random() < 0.15:
            pos[:, 2] = 0.25 * w  # equal depths: ties between primitives and draws
        if rng.random() < 0.05:
            pos[int(rng.integers(3 * n)), 0] = np.nan
        if rng.random() < 0.05:
            pos[int(rng.integers(3 * n)), :2] *= 1e7
        col = rng.uniform(-0.2, 1.2, (3 * n, 4)).astype(np.float32)
        if rng.random() < 0.2:  # NaN and infinite colours: stored as 0 / clamped
            col[int(rng.integers(3 * n)), int(rng.integers(4))] = rng.choice([np.nan, np.inf, -np.inf])
        kind = int(rng.integers(6))
        exe = [PassThrough(), FrontFacingColor(), FragCoordColor(), DerivColor(), Textured(),
               Discarding()][kind]  # fmt: skip
        textures = {"uTex": [_mipmapped_texture(rng)]} if kind == 4 else None
        depth_test = rng.random() < 0.85
        st = FixedFunctionState(
            viewport=(0, 0, W, H),
            depth_test=depth_test,
            depth_func=FUNCS[int(rng.choice(8, p=[.02, .35, .05, .25, .13, .03, .12, .05]))],
            depth_mask=bool(rng.random() < 0.85),
            cull_face_enabled=bool(rng.random() < 0.2),
            # blending and stencil: the layered path (compiled rasterizer chunks)
            blend=bool(rng.random() < 0.25),
            blend_func=(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE),
            stencil_test=bool(rng.random() < 0.15),
            stencil_front=StencilFace(func=gl.EQUAL, zpass=gl.INCR),
            stencil_back=StencilFace(func=gl.EQUAL, zpass=gl.INCR),
        )
        mode = gl.TRIANGLES if rng.random() < 0.7 else gl.TRIANGLE_STRIP
        draws.append((exe, mode, pos, col, st, textures))
    return draws


class Discarding(PassThrough):
    may_discard = True  # "if (vColor.a < 0.5) discard;" (fakes.PassThrough.run_fragment)


def _render(draws, depth_bits: int, compiled_on: bool, defer: bool, chunk: int = 16384):
    t = target(W, H, depth_bits=depth_bits, clear=(0.1, 0.2, 0.3, 0.4), depth=0.7)
    r = SoftwareRenderer(defer=defer, compiled=compiled_on, chunk=chunk)
    for exe, mode, pos, col, st, textures in draws:
        r.draw(draw_call(exe, mode, pos, col, tgt=t, state=st, textures=textures))
    r.flush()
    return t, r.stats


@pytest.mark.parametrize("defer", [False, True])
@pytest.mark.parametrize("depth_bits", [16, 24])
@pytest.mark.parametrize("seed", range(12))
def test_random_draws_match_numpy(seed, depth_bits, defer):
    draws = _random_draws(seed)
    a, sa = _render(draws, depth_bits, True, defer)
    b, sb = _render(draws, depth_bits, False, defer)
    np.testing.assert_array_equal(a.color, b.color)
    np.testing.assert_array_equal(a.depth.view(np.uint32), b.depth.view(np.uint32))
    np.testing.assert_array_equal(a.stencil, b.stencil)
    assert sa == sb


@pytest.mark.parametrize("seed", range(4))
def test_small_chunks_match_numpy(seed):
    """Chunks of a few rows: the compiled rasterizer's resumable spans cut where NumPy's
    chunks end (so the quads per chunk and the shaded-lane counts agree too), and the
    layered path's cross-chunk order."""
    draws = _random_draws(100 + seed)
    for chunk in (70, 333):
        a, sa = _render(draws, 24, True, True, chunk=chunk)
        b, sb = _render(draws, 24, False, True, chunk=chunk)
        np.testing.assert_array_equal(a.color, b.color)
        np.testing.assert_array_equal(a.depth, b.depth)
        np.testing.assert_array_equal(a.stencil, b.stencil)
        assert sa == sb


def test_compiled_path_is_taken():
    """The kernels really run (else the comparisons above would compare NumPy with itself)."""
    draws = _random_draws(3)
    calls = []
    real = compiled.resolve_triangles

    def spy(*args, **kwargs):
        calls.append(1)
        return real(*args, **kwargs)

    try:
        compiled.resolve_triangles = spy
        _render(draws, 24, True, True)
    finally:
        compiled.resolve_triangles = real
    assert calls


def test_many_overlapping_triangles_one_draw():
    """A fan of 400 overlapping triangles over the whole target, LEQUAL and GREATER."""
    rng = np.random.default_rng(7)
    n = 400
    pos = np.empty((3 * n, 4))
    pos[:, :2] = rng.uniform(-1.2, 1.2, (3 * n, 2))
    pos[:, 2] = rng.uniform(-0.9, 0.9, 3 * n)
    pos[:, 3] = 1.0
    col = rng.uniform(0, 1, (3 * n, 4)).astype(np.float32)
    for func in (gl.LEQUAL, gl.GREATER):
        st = FixedFunctionState(viewport=(0, 0, W, H), depth_test=True, depth_func=func)
        draws = [(PassThrough(), gl.TRIANGLES, pos, col, st, None)]
        a, sa = _render(draws, 24, True, False)
        b, sb = _render(draws, 24, False, False)
        np.testing.assert_array_equal(a.color, b.color)
        np.testing.assert_array_equal(a.depth, b.depth)
        assert sa == sb


@pytest.mark.parametrize("defer", [False, True])
@pytest.mark.parametrize("depth_bits", [16, 24])
def test_same_geometry_twice_ties_with_the_buffer(depth_bits, defer):
    """Multi-pass rendering: the second pass of the same triangles ties with the depth the
    first wrote, so the funcs' equality cases decide every pixel (LESS/GREATER keep the first
    colour where the first is in front, LEQUAL/GEQUAL/EQUAL take the second)."""
    rng = np.random.default_rng(11)
    n = 30
    pos = np.empty((3 * n, 4))
    w = rng.uniform(0.5, 2.0, 3 * n)
    pos[:, :2] = rng.uniform(-1.1, 1.1, (3 * n, 2)) * w[:, None]
    pos[:, 2] = rng.uniform(-0.9, 0.9, 3 * n) * w
    pos[:, 3] = w
    first = np.tile(np.float32([1, 0, 0, 1]), (3 * n, 1))
    second = np.tile(np.float32([0, 1, 0, 1]), (3 * n, 1))
    for func in (gl.LESS, gl.LEQUAL, gl.EQUAL, gl.GREATER, gl.GEQUAL):
        st1 = FixedFunctionState(viewport=(0, 0, W, H), depth_test=True, depth_func=gl.LESS)
        st2 = FixedFunctionState(viewport=(0, 0, W, H), depth_test=True, depth_func=func)
        draws = [(PassThrough(), gl.TRIANGLES, pos, first, st1, None),
                 (PassThrough(), gl.TRIANGLES, pos, second, st2, None)]  # fmt: skip
        a, sa = _render(draws, depth_bits, True, defer)
        b, sb = _render(draws, depth_bits, False, defer)
        np.testing.assert_array_equal(a.color, b.color)
        np.testing.assert_array_equal(a.depth, b.depth)
        green = (a.color[..., 1] == 255).mean()
        if func == gl.LESS:
            assert green == 0.0
        elif func in (gl.LEQUAL, gl.EQUAL):
            assert green > 0.3  # (GREATER/GEQUAL also pass where a triangle lies behind)


def test_row_groups_of_a_huge_blended_draw():
    """3000 thin, tall blended triangles: more than rasterize._ROW_BATCH bounding-box rows,
    so the rasterizer works in row groups (the compiled chunks must restart with them)."""
    rng = np.random.default_rng(8)
    n = 3000
    x = np.repeat(rng.uniform(-1.0, 0.95, n), 3) + np.tile([0.0, 0.05, 0.02], n)
    y = np.tile([-0.9, -0.9, 0.95], n)
    pos = np.stack([x, y, rng.uniform(-0.5, 0.5, 3 * n), np.ones(3 * n)], axis=1)
    col = rng.uniform(0, 1, (3 * n, 4)).astype(np.float32)
    st = FixedFunctionState(viewport=(0, 0, W, H), blend=True,
                            blend_func=(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE))  # fmt: skip
    draws = [(PassThrough(), gl.TRIANGLES, pos, col, st, None)]
    a, sa = _render(draws, 24, True, False, chunk=5000)
    b, sb = _render(draws, 24, False, False, chunk=5000)
    np.testing.assert_array_equal(a.color, b.color)
    assert sa == sb and sa["fragments_rasterized"] > 50000


@pytest.mark.parametrize("seed", [0, 3, 5, 9])
def test_api_streams_match_numpy(seed):
    for defer in (True, False):
        a, stats_a = run_stream(seed, defer=defer, calm=True, compiled=True)
        b, stats_b = run_stream(seed, defer=defer, calm=True, compiled=False)
        assert len(a) == len(b)
        for x, y in zip(a, b, strict=True):
            np.testing.assert_array_equal(x, y)
        assert stats_a == stats_b


@pytest.mark.parametrize("lesson", [4, 10, 16])
def test_lesson_frames_match_numpy(lesson):
    from pywebgl import Canvas
    from pywebgl.lessons.host import FORCED_REFERENCE_ATTRIBUTES, LessonHost

    frames = []
    for on in (True, False):
        canvas = Canvas(500, 500)
        canvas.getContext("webgl", FORCED_REFERENCE_ATTRIBUTES,
                          renderer=SoftwareRenderer(defer=True, compiled=on))  # fmt: skip
        host = LessonHost(lesson, canvas=canvas, context_attributes=FORCED_REFERENCE_ATTRIBUTES)
        host.start()
        for _ in range(2):
            host.step(40)
        frames.append(host.frame())
    assert frames[0].any()
    np.testing.assert_array_equal(frames[0], frames[1])


def test_disabled_by_environment(monkeypatch):
    monkeypatch.setitem(compiled._STATE, "ok", compiled._STATE["ok"])  # restored afterwards
    monkeypatch.setenv("PYWEBGL_COMPILED", "0")
    monkeypatch.setitem(compiled._STATE, "tried", False)
    assert compiled.available() is False
    assert SoftwareRenderer().compiled is False
    monkeypatch.delenv("PYWEBGL_COMPILED")
    monkeypatch.setitem(compiled._STATE, "tried", False)
    assert compiled.available() is True


def test_write_rgba8_matches_encode_color():
    """The colour store kernel against framebuffer.encode_color on hard values: NaN, +-inf,
    -0.0, out of range, and exact rounding ties (k + 0.5) / 255."""
    from pywebgl.pipeline.framebuffer import encode_color

    compiled.build()
    rng = np.random.default_rng(5)
    m = 4000
    col = rng.uniform(-0.5, 1.5, (m, 4)).astype(np.float32)
    ties = (rng.integers(0, 255, (m, 4)) + 0.5) / 255.0
    pick = rng.random((m, 4))
    col = np.where(pick < 0.3, ties.astype(np.float32), col)
    specials = np.float32([np.nan, np.inf, -np.inf, -0.0, 0.0, 1.0, 1.0000001, -1e-30])
    col = np.where(pick > 0.9, specials[rng.integers(0, 8, (m, 4))], col).astype(np.float32)
    sel = np.sort(rng.choice(m, m // 2, replace=False))
    for s in (None, sel):
        k = m if s is None else s.shape[0]
        pix = rng.permutation(m)[:k]
        words = np.zeros(m, np.uint32)
        compiled.write_rgba8(words, pix, col, s)
        want = np.zeros(m, np.uint32)
        want[pix] = encode_color(col if s is None else col[s], "RGBA8").view(np.uint32)[:, 0]
        np.testing.assert_array_equal(words, want)


@pytest.mark.parametrize("seed", range(10))
def test_setup_kernel_matches_numpy(seed):
    """compiled.setup_triangles against setup.setup_triangles' NumPy paths (the Python-scalar
    path for <= 4 triangles, the vectorised one above): every field, the plane table and the
    rasterized coverage.  Random snapped triangles: degenerate ones, horizontal and vertical
    edges, both windings, boxes crossing the clip rectangle, every cull mode, polygon offset,
    both front faces and both fill-rule conventions."""
    from pywebgl.pipeline import setup as S
    from pywebgl.pipeline.batches import KIND_TRIANGLE, PrimitiveBatch, WindowVertices
    from pywebgl.pipeline.interpolate import _plane_table
    from pywebgl.pipeline.rasterize import rasterize

    compiled.build()
    rng = np.random.default_rng(seed)
    for t in (1, 2, 3, 4, 5, 12, 40):
        n = 3 * t
        fx = rng.integers(-200, 1200, n)
        fy = rng.integers(-200, 1000, n)
        snap = rng.random(n) < 0.3  # shared coordinates: horizontal / vertical edges
        fx[snap] = fx[0]
        fy[rng.random(n) < 0.3] = fy[1]
        if t > 2:
            fx[3:6], fy[3:6] = fx[0:3], fy[0:3]  # a zero-area duplicate pair? (same winding)
            fx[5] = fx[4]
            fy[5] = fy[4]  # degenerate
        z = rng.uniform(-0.1, 1.1, n)
        win = WindowVertices(fx.astype(np.int64), fy.astype(np.int64), fx / 16.0, fy / 16.0,
                             z, np.ones(n))  # fmt: skip
        prims = PrimitiveBatch(KIND_TRIANGLE, np.arange(n).reshape(t, 3), np.arange(t))
        rect = (int(rng.integers(0, 10)), int(rng.integers(0, 10)), 60, 50)
        for _ in range(4):
            st = FixedFunctionState(
                viewport=(0, 0, 64, 48),
                cull_face_enabled=bool(rng.random() < 0.5),
                cull_face=int(rng.choice([gl.FRONT, gl.BACK, gl.FRONT_AND_BACK])),
                front_face=int(rng.choice([gl.CCW, gl.CW])),
                polygon_offset_fill=bool(rng.random() < 0.4),
                polygon_offset=(float(rng.uniform(-2, 2)), float(rng.uniform(-3, 3))),
            )
            high = bool(rng.random() < 0.3)
            bits = int(rng.choice([16, 24]))
            a = S.setup_triangles(prims, win, st, rect, bits, high, compiled=False)
            b = S.setup_triangles(prims, win, st, rect, bits, high, compiled=True)
            for f in ("verts", "prim", "front", "planes", "edges", "bbox"):
                x, y = getattr(a, f), getattr(b, f)
                if x is None or y is None:  # nothing left to set up (both empty)
                    assert x is None and y is None and a.count == b.count == 0
                    continue
                assert x.shape == y.shape, f
                np.testing.assert_array_equal(x.view(np.uint8), y.view(np.uint8), err_msg=f)
            np.testing.assert_array_equal(_plane_table(a), _plane_table(b))
            ca = [(c.tri, c.px, c.py) for c in rasterize(a, rect)]
            cb = [(c.tri, c.px, c.py) for c in rasterize(b, rect)]
            for x, y in zip(ca, cb, strict=True):
                for u, v in zip(x, y, strict=True):
                    np.testing.assert_array_equal(u, v)


def test_setup_kernel_leaves_clipped_pieces_to_numpy():
    from pywebgl.pipeline.batches import KIND_TRIANGLE, PrimitiveBatch, WindowVertices
    from pywebgl.pipeline.setup import setup_triangles

    compiled.build()
    fx = np.array([0, 160, 0, 160, 160, 0], np.int64)
    fy = np.array([0, 0, 160, 0, 160, 160], np.int64)
    win = WindowVertices(fx, fy, fx / 16.0, fy / 16.0, np.zeros(6), np.ones(6))
    prims = PrimitiveBatch(KIND_TRIANGLE, np.arange(6).reshape(2, 3), np.array([0, 0]))
    assert compiled.setup_triangles(prims.verts, prims.prim, fx, fy, win.z, True, None, None,
                                    (0, 0, 16, 16), False, 16, 8) is None  # fmt: skip
    st = FixedFunctionState(viewport=(0, 0, 16, 16))
    s = setup_triangles(prims, win, st, (0, 0, 16, 16), 24, compiled=True)
    assert s.count == 2  # set up by the NumPy path


def test_a_numba_that_cannot_run_means_numpy(monkeypatch):
    """available() runs one kernel: a Numba that imports but fails to compile or run sends
    the renderer down the NumPy path instead of failing in a draw."""

    def broken(*args, **kwargs):
        raise RuntimeError("LLVM could not compile")

    monkeypatch.setattr(compiled, "write_rgba8", broken)
    monkeypatch.setitem(compiled._STATE, "ok", compiled._STATE["ok"])  # restored afterwards
    monkeypatch.setitem(compiled._STATE, "tried", False)
    assert compiled.available() is False
    assert SoftwareRenderer().compiled is False


def test_state_restored_for_the_rest_of_the_suite():
    """(The two tests above leave available() as they found it.)"""
    assert compiled.available() is True
