"""EXT_polygon_offset_clamp: polygonOffsetClampEXT(factor, units, clamp) and
POLYGON_OFFSET_CLAMP_EXT.  The offset o = m * factor + r * units becomes min(o, clamp) for
clamp > 0 and max(o, clamp) for clamp < 0; polygonOffset(factor, units) is
polygonOffsetClampEXT(factor, units, 0) (EXT_polygon_offset_clamp, section 3.6.4)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pywebgl.pipeline import compiled
from pywebgl.pipeline import setup as S
from pywebgl.pipeline.batches import KIND_TRIANGLE, PrimitiveBatch, WindowVertices
from pywebgl.renderer import FixedFunctionState
from tests.extensions.drawing import clear, context, draw, pixels

POLYGON_OFFSET_CLAMP_EXT = 0x8E1B


def test_parameter_unknown_before_enabling() -> None:
    gl = context("numpy")
    assert gl.getParameter(POLYGON_OFFSET_CLAMP_EXT) is None
    assert gl.getError() == gl.INVALID_ENUM
    assert gl.getError() == gl.NO_ERROR


def test_state_set_and_reset_by_polygon_offset() -> None:
    gl = context("numpy")
    ext = gl.getExtension("EXT_polygon_offset_clamp")
    assert ext.POLYGON_OFFSET_CLAMP_EXT == POLYGON_OFFSET_CLAMP_EXT
    assert gl.getParameter(ext.POLYGON_OFFSET_CLAMP_EXT) == 0.0
    ext.polygonOffsetClampEXT(1.0, 2.0, 3.0)
    assert [gl.getParameter(p) for p in (gl.POLYGON_OFFSET_FACTOR, gl.POLYGON_OFFSET_UNITS,
                                         POLYGON_OFFSET_CLAMP_EXT)] == [1.0, 2.0, 3.0]  # fmt: skip
    ext.polygonOffsetClampEXT(-1.5, 0, -0.25)
    assert gl.getParameter(POLYGON_OFFSET_CLAMP_EXT) == -0.25
    gl.polygonOffset(4.0, 5.0)
    assert gl.getParameter(POLYGON_OFFSET_CLAMP_EXT) == 0.0
    assert isinstance(gl.getParameter(POLYGON_OFFSET_CLAMP_EXT), float)
    ext.polygonOffsetClampEXT(0, 0, float("nan"))  # any float is accepted, no error
    assert math.isnan(gl.getParameter(POLYGON_OFFSET_CLAMP_EXT))
    assert gl.getError() == gl.NO_ERROR
    with pytest.raises(TypeError):
        ext.polygonOffsetClampEXT(1, 2)  # the IDL's argument count
    with pytest.raises(TypeError):
        ext.polygonOffsetClampEXT(1, 2, "3")


def test_lost_context_ignores_the_call() -> None:
    gl = context("numpy")
    ext = gl.getExtension("EXT_polygon_offset_clamp")
    gl.getExtension("WEBGL_lose_context").loseContext()
    assert ext.polygonOffsetClampEXT(1, 2, 3) is None
    assert gl._fixed.polygon_offset_clamp == 0.0


def test_clamped_slope_offsets_decide_depth_test(path: str) -> None:
    """conformance/extensions/ext-polygon-offset-clamp.html's draw: a z slope of 1/w per
    pixel offset by factor w (o = 1): clamped at 0.25 (red, ALWAYS) then at 0.5 (green,
    GREATER); green wins where z + 0.25 < 1 (the offset depth is clamped to [0, 1]), i.e.
    the left three quarters."""
    w = 32
    gl = context(path, w, 8)
    ext = gl.getExtension("EXT_polygon_offset_clamp")
    gl.enable(gl.POLYGON_OFFSET_FILL)
    clear(gl, (0, 0, 0, 1), depth=0.0)
    gl.enable(gl.DEPTH_TEST)
    strip = np.array([[-1, -1, -1], [1, -1, 1], [-1, 1, -1], [1, 1, 1]], np.float32)
    gl.depthFunc(gl.ALWAYS)
    ext.polygonOffsetClampEXT(w, 0, 0.25)
    draw(gl, gl.TRIANGLE_STRIP, strip, (1, 0, 0, 1))
    gl.depthFunc(gl.GREATER)
    ext.polygonOffsetClampEXT(w, 0, 0.5)
    draw(gl, gl.TRIANGLE_STRIP, strip, (0, 1, 0, 1))
    px = pixels(gl)
    assert (px[:, : 3 * w // 4 - 1] == [0, 255, 0, 255]).all()
    assert (px[:, 3 * w // 4 + 1 :] == [255, 0, 0, 255]).all()
    # a negative clamp limits a negative offset: max(o, -0.25) pulls z 0.5 to 0.25 only
    clear(gl, (0, 0, 0, 1))
    gl.depthFunc(gl.ALWAYS)
    ext.polygonOffsetClampEXT(0, -(1 << 23), -0.25)  # units: -0.5, clamped to -0.25
    draw(gl, gl.TRIANGLE_STRIP, np.array([[-1, -1], [1, -1], [-1, 1], [1, 1]]), (1, 0, 0, 1))
    gl.depthFunc(gl.LESS)
    gl.polygonOffset(0, 0)
    for z_ndc, color in ((-0.49, (0, 0, 1, 1)), (-0.51, (0, 1, 0, 1))):  # window 0.255, 0.245
        flat = np.array([[-1, -1, z_ndc], [1, -1, z_ndc], [-1, 1, z_ndc], [1, 1, z_ndc]])
        draw(gl, gl.TRIANGLE_STRIP, flat, color)
    assert (pixels(gl) == [0, 255, 0, 255]).all()


def _clamped(o: np.ndarray, clamp: float) -> np.ndarray:
    if clamp > 0:
        return np.where(o > clamp, clamp, o)
    if clamp < 0:
        return np.where(o < clamp, clamp, o)
    return o


@pytest.mark.parametrize("clamp", [0.0, 0.02, -0.02, 1e-7, -1e-7, math.inf, float("nan")])
@pytest.mark.parametrize("t", [3, 17])
def test_every_setup_path_clamps_the_same(clamp: float, t: int) -> None:
    """The z plane's constant term carries the clamped offset, identically in the Python
    scalar setup (<= 4 triangles), the vectorised NumPy setup and the compiled kernel.  The
    offset has the clamp's sign (so the clamp limits it), the opposite one for NaN."""
    rng = np.random.default_rng(t)
    n = 3 * t
    fx = rng.integers(0, 600, n).astype(np.int64)
    fy = rng.integers(0, 600, n).astype(np.int64)
    z = rng.uniform(0, 1, n)
    win = WindowVertices(fx, fy, fx / 16.0, fy / 16.0, z, np.ones(n))
    prims = PrimitiveBatch(KIND_TRIANGLE, np.arange(n).reshape(t, 3), np.arange(t))
    rect = (0, 0, 40, 40)
    plain = FixedFunctionState(viewport=(0, 0, 40, 40))
    sign = -1.0 if clamp < 0 else 1.0
    state = FixedFunctionState(viewport=(0, 0, 40, 40), polygon_offset_fill=True,
                               polygon_offset=(1.5 * sign, 300.0 * sign),
                               polygon_offset_clamp=clamp)  # fmt: skip
    base = S.setup_triangles(prims, win, plain, rect, 24, compiled=False)
    got = S.setup_triangles(prims, win, state, rect, 24, compiled=False)
    m = np.maximum(np.abs(base.planes[7]), np.abs(base.planes[8]))
    o = m * (1.5 * sign) + (300.0 * sign) * 2.0**-24
    want = base.planes[6] + _clamped(o, clamp)
    np.testing.assert_array_equal(got.planes[6], want)
    applied = got.planes[6] - base.planes[6]
    if math.isfinite(clamp) and clamp != 0:
        assert (np.abs(applied) <= abs(clamp) * (1 + 1e-9)).all()
        assert (np.sign(applied) == sign).all()
        assert (np.abs(applied) < np.abs(o) * (1 - 1e-9)).any()  # some offsets were limited
    else:  # 0, inf, NaN: no limit
        np.testing.assert_allclose(applied, o, rtol=1e-9, atol=1e-15)
    if compiled.available():
        fast = S.setup_triangles(prims, win, state, rect, 24, compiled=True)
        np.testing.assert_array_equal(fast.planes.view(np.uint8), got.planes.view(np.uint8))
