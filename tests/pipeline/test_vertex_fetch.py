"""Vertex fetch (ES 2.0.25 section 2.8, table 2.7), unique-vertex shading, assembly."""

from __future__ import annotations

import numpy as np
import pytest
from fakes import PassThrough, attr, draw_call, target, window_to_clip

from pywebgl.pipeline import gl
from pywebgl.pipeline.assemble import assemble
from pywebgl.pipeline.software_renderer import SoftwareRenderer
from pywebgl.pipeline.vertex_fetch import fetch_attribute, unique_vertices
from pywebgl.renderer import AttributeSource


def src(raw: np.ndarray, gltype, size, normalized=False, stride=0, offset=0):
    return AttributeSource(
        True,
        np.zeros(4, np.float32),
        raw.view(np.uint8).reshape(-1),
        size,
        gltype,
        normalized,
        stride,
        offset,
    )


@pytest.mark.parametrize(
    "gltype,dtype,bits,signed",
    [
        (gl.BYTE, np.int8, 8, True),
        (gl.UNSIGNED_BYTE, np.uint8, 8, False),
        (gl.SHORT, np.int16, 16, True),
        (gl.UNSIGNED_SHORT, np.uint16, 16, False),
    ],
)
@pytest.mark.parametrize("normalized", [False, True])
def test_integer_types(gltype, dtype, bits, signed, normalized):
    info = np.iinfo(dtype)
    vals = np.array([info.min, info.min + 1, 0, 1, info.max - 1, info.max], dtype)
    out = fetch_attribute(src(vals, gltype, 1, normalized), None, 0, 6)
    if not normalized:
        want = vals.astype(np.float32)
    elif signed:  # ES 2.0.25 table 2.7: (2c + 1) / (2^b - 1)
        want = (2 * vals.astype(np.float64) + 1) / (2**bits - 1)
    else:
        want = vals.astype(np.float64) / (2**bits - 1)
    np.testing.assert_allclose(out[:, 0], want, rtol=1e-6)
    assert (out[:, 1:3] == 0).all() and (out[:, 3] == 1).all()


def test_sizes_default_to_0001():
    data = np.arange(12, dtype=np.float32)
    for size in (1, 2, 3, 4):
        out = fetch_attribute(src(data, gl.FLOAT, size), None, 0, 12 // size)
        np.testing.assert_array_equal(out[:, :size], data.reshape(-1, size))
        assert (out[:, size:3] == 0).all()
        if size < 4:
            assert (out[:, 3] == 1).all()


def test_interleaved_stride_offset_first_and_indices():
    # struct { float pos[3]; uint8 color[4]; } -> 16-byte stride
    n = 5
    buf = np.zeros(n * 16, np.uint8)
    pos = np.arange(n * 3, dtype=np.float32).reshape(n, 3)
    col = (np.arange(n * 4).reshape(n, 4) * 10).astype(np.uint8)
    for i in range(n):
        buf[i * 16 : i * 16 + 12] = pos[i].view(np.uint8)
        buf[i * 16 + 12 : i * 16 + 16] = col[i]
    p = AttributeSource(True, np.zeros(4, np.float32), buf, 3, gl.FLOAT, False, 16, 0)
    c = AttributeSource(True, np.zeros(4, np.float32), buf, 4, gl.UNSIGNED_BYTE, True, 16, 12)
    np.testing.assert_array_equal(fetch_attribute(p, None, 1, 3)[:, :3], pos[1:4])
    np.testing.assert_allclose(fetch_attribute(c, None, 0, n), col / 255.0, rtol=1e-6)
    ids = np.array([4, 0, 2])
    np.testing.assert_array_equal(fetch_attribute(p, ids, 0, 3)[:, :3], pos[ids])


def test_disabled_array_gives_current_value():
    s = AttributeSource(False, np.array([0.1, 0.2, 0.3, 0.4], np.float32))
    out = fetch_attribute(s, None, 0, 7)
    assert out.shape == (7, 4) and np.allclose(out, [0.1, 0.2, 0.3, 0.4])


def test_unique_vertices():
    ids, rows = unique_vertices(6, 0, np.array([3, 1, 3, 3, 7, 1]))
    assert ids.tolist() == [1, 3, 7] and rows.tolist() == [1, 0, 1, 1, 2, 0]


class CountingVS(PassThrough):
    def __init__(self):
        super().__init__()
        self.vertex_lanes = 0

    def run_vertex(self, attributes, uniforms, samplers, n):
        self.vertex_lanes += n
        return super().run_vertex(attributes, uniforms, samplers, n)


def test_indexed_draw_shades_each_vertex_once_and_matches_arrays():
    w = h = 16
    verts = window_to_clip([[0, 0], [16, 0], [16, 16], [0, 16]], w, h)
    col = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1]], np.float32)
    idx = np.array([0, 1, 2, 0, 2, 3] * 5)
    exe = CountingVS()
    t = target(w, h)
    SoftwareRenderer().draw(draw_call(exe, gl.TRIANGLES, verts, col, indices=idx, tgt=t))
    assert exe.vertex_lanes == 4
    t2 = target(w, h)
    SoftwareRenderer().draw(
        draw_call(PassThrough(), gl.TRIANGLES, verts[idx[:6]], col[idx[:6]], tgt=t2)
    )
    np.testing.assert_array_equal(t.color, t2.color)


def test_draw_with_constant_colour_attribute():
    w = h = 4
    t = target(w, h)
    call = draw_call(
        PassThrough(), gl.TRIANGLES, window_to_clip([[0, 0], [8, 0], [0, 8]], w, h), tgt=t
    )
    call.attributes[1] = AttributeSource(False, np.array([0.0, 0.5, 1.0, 1.0], np.float32))
    SoftwareRenderer().draw(call)
    assert (t.color == [0, 128, 255, 255]).all()


@pytest.mark.parametrize(
    "mode,n,expect",
    [
        (gl.POINTS, 5, [[0], [1], [2], [3], [4]]),
        (gl.LINES, 5, [[0, 1], [2, 3]]),
        (gl.LINE_STRIP, 4, [[0, 1], [1, 2], [2, 3]]),
        (gl.LINE_LOOP, 3, [[0, 1], [1, 2], [2, 0]]),
        (gl.TRIANGLES, 7, [[0, 1, 2], [3, 4, 5]]),
        (gl.TRIANGLE_STRIP, 5, [[0, 1, 2], [2, 1, 3], [2, 3, 4]]),
        (gl.TRIANGLE_FAN, 5, [[0, 1, 2], [0, 2, 3], [0, 3, 4]]),
        (gl.TRIANGLES, 2, []),
        (gl.LINE_LOOP, 1, []),
    ],
)
def test_assembly(mode, n, expect):
    b = assemble(mode, np.arange(n))
    assert b.verts.tolist() == expect
    assert b.prim.tolist() == list(range(len(expect)))


def test_attr_helper_roundtrip():
    a = attr(np.array([[1, 2], [3, 4]], np.float32))
    assert fetch_attribute(a, None, 0, 2)[:, :2].tolist() == [[1, 2], [3, 4]]


@pytest.mark.parametrize("seed", range(6))
def test_indexed_fetch_equals_one_vertex_at_a_time(seed):
    """Indexed fetch (rows of a strided view of the buffer, or the byte gather when an index
    runs past the end) against fetching each vertex alone, for every type, normalization,
    size, odd strides and unaligned offsets."""
    rng = np.random.default_rng(seed)
    for gltype, nbytes in ((gl.BYTE, 1), (gl.UNSIGNED_BYTE, 1), (gl.SHORT, 2),
                           (gl.UNSIGNED_SHORT, 2), (gl.FLOAT, 4)):  # fmt: skip
        size = int(rng.integers(1, 5))
        stride = int(rng.choice([0, size * nbytes + int(rng.integers(0, 7))]))
        offset = int(rng.integers(0, 9))
        data = rng.integers(0, 256, 300, dtype=np.uint8)
        if gltype == gl.FLOAT:  # finite floats only (NaN payloads compare unequal)
            data[3::4] &= 0x3F
        src = AttributeSource(enabled=True, constant=np.zeros(4, np.float32), data=data,
                              size=size, type=gltype, normalized=bool(rng.random() < 0.5),
                              stride=stride, offset=offset)  # fmt: skip
        step = stride or size * nbytes
        rows = (data.nbytes - offset - size * nbytes) // step + 1
        for top in (rows, rows + 3):  # all inside; some past the end (read as zero bytes)
            ids = np.unique(rng.integers(0, top, 12)).astype(np.int64)
            got = fetch_attribute(src, ids, 0, ids.shape[0])
            for k, i in enumerate(ids.tolist()):
                one = fetch_attribute(src, np.array([i], np.int64), 0, 1)
                if i < rows:
                    one = fetch_attribute(src, None, i, 1)  # the contiguous path
                np.testing.assert_array_equal(got[k], one[0])
