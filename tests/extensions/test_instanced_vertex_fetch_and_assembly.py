"""The pipeline side of ANGLE_instanced_arrays on hand-computed values: per-instance fetch
(divisor, stride, offset, normalized bytes, disabled arrays) over instance x vertex lanes,
and assembly of one run of rows per instance, instance major."""

from __future__ import annotations

import numpy as np

from pywebgl.pipeline import gl
from pywebgl.pipeline.assemble import assemble
from pywebgl.pipeline.vertex_fetch import fetch_instanced, instanced_draw
from pywebgl.renderer import AttributeSource

CONST = np.array([9, 8, 7, 6], np.float32)


def test_divisor_three_of_normalized_bytes_with_stride_and_offset():
    # 2 components per element, 3 bytes stride, starting at byte 1: element e = bytes
    # (1 + 3e, 2 + 3e)
    data = np.arange(40, dtype=np.uint8) * 5
    src = AttributeSource(True, CONST, data, 2, gl.UNSIGNED_BYTE, True, 3, 1, divisor=3)
    out = fetch_instanced(src, None, 0, 2, 7)  # 2 vertices x 7 instances
    assert out.shape == (14, 4)
    elements = np.arange(7) // 3  # 0 0 0 1 1 1 2
    want = np.zeros((14, 4), np.float32)
    for lane in range(14):
        e = elements[lane // 2]
        want[lane] = [data[1 + 3 * e] / 255, data[2 + 3 * e] / 255, 0, 1]
    np.testing.assert_array_equal(out, want.astype(np.float32))


def test_per_vertex_arrays_repeat_for_each_instance():
    data = np.array([10, 20, 30, 40, 50], np.float32).view(np.uint8)
    src = AttributeSource(True, CONST, data, 1, gl.FLOAT)
    out = fetch_instanced(src, np.array([4, 1]), 0, 2, 3)  # drawElements rows 4 and 1
    np.testing.assert_array_equal(out[:, 0], [50, 20] * 3)
    np.testing.assert_array_equal(out[:, 1:], np.tile([0, 0, 1], (6, 1)))
    first = fetch_instanced(src, None, 2, 3, 2)  # drawArrays first 2
    np.testing.assert_array_equal(first[:, 0], [30, 40, 50, 30, 40, 50])


def test_disabled_array_gives_its_constant_whatever_the_divisor():
    src = AttributeSource(False, CONST, None, divisor=2)
    np.testing.assert_array_equal(fetch_instanced(src, None, 0, 3, 4), np.tile(CONST, (12, 1)))
    assert not instanced_draw({0: src}, 1)
    assert instanced_draw({0: src}, 2)
    enabled = AttributeSource(True, CONST, np.zeros(16, np.uint8), divisor=1)
    assert instanced_draw({0: enabled}, 1)  # one instance, element 0


def test_strip_instances_assemble_apart_in_instance_order():
    rows = np.arange(12)  # 3 instances x 4 rows
    b = assemble(gl.TRIANGLE_STRIP, rows, instances=3)
    assert b.verts.tolist() == [
        [0, 1, 2], [2, 1, 3],
        [4, 5, 6], [6, 5, 7],
        [8, 9, 10], [10, 9, 11],
    ]
    assert b.prim.tolist() == list(range(6))
    loop = assemble(gl.LINE_LOOP, np.arange(6), instances=2)
    assert loop.verts.tolist() == [[0, 1], [1, 2], [2, 0], [3, 4], [4, 5], [5, 3]]
    pts = assemble(gl.POINTS, np.array([5, 3, 7, 6]), instances=2)
    assert pts.verts.reshape(-1).tolist() == [5, 3, 7, 6]
