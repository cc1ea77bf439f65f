"""Small-draw fast paths give the same bytes as the general code.

* the resolve without the scratch image (disjoint primitives rasterized in pixel order:
  single triangles, and the fallback when a quad's two triangles are not in pixel order),
  one chunk and several (> 65536 fragments), against the layered path;
* strip/fan assembly from cached index patterns;
* encode_planes' packed RGBA8 store against a per-channel reference.
"""

from __future__ import annotations

import numpy as np
import pytest
from fakes import PassThrough, draw_call, target, window_to_clip

from pywebgl.pipeline import gl
from pywebgl.pipeline.assemble import assemble
from pywebgl.pipeline.framebuffer import encode_planes
from pywebgl.pipeline.software_renderer import SoftwareRenderer
from pywebgl.renderer import FixedFunctionState


def _draws(w, h, seed, n):
    """n single triangles and n two-triangle strips, random depths and colours."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(2 * n):
        k = 3 if i % 2 == 0 else 4
        xy = rng.uniform(0.0, 1.0, size=(k, 2)) * (w, h)  # inside: no clipping
        z = np.full(k, rng.choice([-0.5, 0.0, 0.25, 0.5]))
        pos = window_to_clip(xy, w, h, z=z)
        col = np.repeat(rng.uniform(0, 1, size=(1, 4)), k, axis=0).astype(np.float32)
        out.append((gl.TRIANGLES if k == 3 else gl.TRIANGLE_STRIP, pos, col))
    return out


def _render(draws, w, h, st, early):
    t = target(w, h, depth=0.6, clear=(0.1, 0.2, 0.3, 0.4))
    r = SoftwareRenderer(early_depth=early, compiled=False)  # the NumPy paths under test
    for mode, pos, col in draws:
        r.draw(draw_call(PassThrough(), mode, pos, col, tgt=t, state=st))
    return t


@pytest.mark.parametrize("func", [gl.LESS, gl.LEQUAL, gl.GREATER, gl.GEQUAL, gl.ALWAYS])
@pytest.mark.parametrize("depth_test", [True, False])
def test_direct_resolve_matches_layers(func, depth_test, monkeypatch):
    w, h = 48, 40
    st = FixedFunctionState(viewport=(0, 0, w, h), depth_test=depth_test, depth_func=func)
    draws = _draws(w, h, seed=func + depth_test, n=12)
    calls = []
    real = SoftwareRenderer._resolved_direct

    def spy(self, *args):
        calls.append(1)
        return real(self, *args)

    monkeypatch.setattr(SoftwareRenderer, "_resolved_direct", spy)
    a, b = _render(draws, w, h, st, True), _render(draws, w, h, st, False)
    assert len(calls) >= 8  # most triangles go direct (strips fall back when out of order)
    np.testing.assert_array_equal(a.color, b.color)
    np.testing.assert_array_equal(a.depth, b.depth)


def test_direct_resolve_several_chunks():
    w, h = 400, 400  # one triangle of > 65536 fragments: the resolve's chunks in order
    st = FixedFunctionState(viewport=(0, 0, w, h), depth_test=True, depth_func=gl.LESS)
    xy = np.array([[2.0, 3.0], [398.0, 10.0], [30.0, 395.0]])
    z = np.array([0.1, -0.4, 0.3])
    col = np.array([[0.2, 0.9, 0.4, 1.0]] * 3, np.float32)
    draws = [(gl.TRIANGLES, window_to_clip(xy, w, h, z=z), col)]
    a, b = _render(draws, w, h, st, True), _render(draws, w, h, st, False)
    assert (a.color != b.color).sum() == 0 and (a.color[..., 1] == 230).sum() > 65536
    np.testing.assert_array_equal(a.depth, b.depth)


def _pattern_reference(mode, e):
    n = e.shape[0]
    p = max(n - 2, 0)
    i = np.arange(p)
    if mode == gl.TRIANGLE_STRIP:
        odd = (i & 1).astype(bool)
        cols = [e[np.where(odd, i + 1, i)], e[np.where(odd, i, i + 1)], e[i + 2]]
    else:
        cols = [np.full(p, e[0] if n else 0), e[i + 1], e[i + 2]]
    return np.stack(cols, axis=1).reshape(p, 3)


@pytest.mark.parametrize("mode", [gl.TRIANGLE_STRIP, gl.TRIANGLE_FAN])
def test_strip_fan_patterns(mode):
    rng = np.random.default_rng(mode)
    for n in [0, 1, 2, 3, 4, 5, 9, 5000]:
        for _ in range(2):  # second time from the cache
            e = rng.integers(0, 50, n)
            got = assemble(mode, e).verts
            np.testing.assert_array_equal(got, _pattern_reference(mode, e))
            assert got.flags.c_contiguous and got.flags.writeable


def test_encode_planes_packed_rgba8():
    rng = np.random.default_rng(3)
    c = (rng.random((4, 1001)) * 1.4 - 0.2).astype(np.float32)
    c[0, :50] = np.nan
    c[1, :256] = np.arange(256, dtype=np.float32) / 255  # every level, exact halves
    x = np.fmin(np.fmax(c, np.float32(0)), np.float32(1)) * np.float32(255)
    ref = np.ascontiguousarray(np.rint(x).astype(np.uint8).T)
    got = encode_planes(c, "RGBA8")
    assert got.shape == (1001, 4) and got.flags.c_contiguous
    np.testing.assert_array_equal(got, ref)
