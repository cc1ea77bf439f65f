"""ANGLE_instanced_arrays: the divisor state, instanced draws and their errors, per-instance
attribute fetch in one pass over instance x vertex, primitives in instance-major order.

Pixels are checked against hand-computed colours (each instance lands in its own quarter of
the canvas) and against the draws an instanced draw stands for (one plain draw per instance,
its per-instance attributes given as constant generic values), byte for byte on the NumPy
path and on the compiled kernels.
"""

from __future__ import annotations

import numpy as np
import pytest

from .instanced_drawing import (
    COLOR,
    OFFSET,
    PATHS,
    POSITION,
    QUARTER_COLORS,
    QUARTER_OFFSETS,
    QUARTER_QUAD,
    array,
    context,
    elements,
    errors,
    program,
    quarters,
)

RED, GREEN, BLUE, YELLOW = [255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 0, 255]
BLANK = [0, 0, 0, 0]


def instanced_scene(gl):
    ext = gl.getExtension("ANGLE_instanced_arrays")
    program(gl)
    array(gl, POSITION, QUARTER_QUAD, 2)
    array(gl, OFFSET, QUARTER_OFFSETS, 2)
    ext.vertexAttribDivisorANGLE(OFFSET, 1)
    colors = array(gl, COLOR, QUARTER_COLORS, 4)
    ext.vertexAttribDivisorANGLE(COLOR, 1)
    return ext, colors


# -- the extension object and its state ------------------------------------------------------
def test_offered_enabled_once_with_its_constant():
    gl = context()
    assert "ANGLE_instanced_arrays" in gl.getSupportedExtensions()
    ext = gl.getExtension("ANGLE_instanced_arrays")
    assert ext is gl.getExtension("angle_INSTANCED_arrays")
    assert ext.VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE == 0x88FE
    assert not hasattr(gl, "VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE")  # not a context constant


def test_divisor_query_needs_the_extension():
    gl = context()
    assert gl.getVertexAttrib(0, 0x88FE) is None
    assert errors(gl) == [gl.INVALID_ENUM]
    ext = gl.getExtension("ANGLE_instanced_arrays")
    assert [gl.getVertexAttrib(i, 0x88FE) for i in range(16)] == [0] * 16
    ext.vertexAttribDivisorANGLE(15, 2)
    assert gl.getVertexAttrib(15, ext.VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE) == 2
    ext.vertexAttribDivisorANGLE(16, 1)
    assert errors(gl) == [gl.INVALID_VALUE]
    ext.vertexAttribDivisorANGLE(-1, 1)
    assert errors(gl) == [gl.INVALID_VALUE]


# -- pixels --------------------------------------------------------------------------------
@pytest.mark.parametrize("compiled", PATHS)
def test_instances_read_their_own_elements(compiled):
    gl = context(compiled=compiled)
    ext, _ = instanced_scene(gl)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, 4)
    assert errors(gl) == []
    assert quarters(gl) == [RED, GREEN, BLUE, YELLOW]
    gl.clear(gl.COLOR_BUFFER_BIT)
    elements(gl, [0, 1, 2, 3, 4, 5])
    ext.drawElementsInstancedANGLE(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 0, 3)
    assert errors(gl) == []
    assert quarters(gl) == [RED, GREEN, BLUE, BLANK]  # primcount 3: no fourth instance


@pytest.mark.parametrize("compiled", PATHS)
def test_divisor_two_advances_every_second_instance(compiled):
    gl = context(compiled=compiled)
    ext, _ = instanced_scene(gl)
    ext.vertexAttribDivisorANGLE(COLOR, 2)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, 4)
    assert errors(gl) == []
    assert quarters(gl) == [RED, RED, GREEN, GREEN]


def test_plain_draws_read_instanced_arrays_at_element_zero():
    gl = context()
    ext, colors = instanced_scene(gl)
    gl.drawArrays(gl.TRIANGLES, 0, 6)  # one instance: offset and colour element 0
    assert errors(gl) == []
    assert quarters(gl) == [RED, BLANK, BLANK, BLANK]
    # the colour array now starts past the 4 colours of a 6-vertex draw: only element 0
    # of an instanced array is read, so the range check passes
    gl.bindBuffer(gl.ARRAY_BUFFER, colors)
    gl.vertexAttribPointer(COLOR, 4, gl.FLOAT, False, 0, 48)
    elements(gl, [0, 1, 2, 3, 4, 5])
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 0)
    assert errors(gl) == []
    assert quarters(gl)[0] == YELLOW


def test_disabled_instanced_attribute_gives_its_generic_value():
    gl = context()
    ext, _ = instanced_scene(gl)
    gl.disableVertexAttribArray(COLOR)
    gl.vertexAttrib4f(COLOR, 0, 1, 1, 1)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, 4)
    assert errors(gl) == []
    assert quarters(gl) == [[0, 255, 255, 255]] * 4


STRIP_VS = """
attribute vec2 aPosition;
attribute vec2 aOffset;
attribute vec4 aColor;
varying vec4 vColor;
void main() {
  vColor = aColor;
  gl_Position = vec4(aPosition * 0.6 + aOffset, 0.0, 1.0);
}
"""


def _strip_scene(gl, mode):
    """Five overlapping instances of a 5-vertex strip/fan/loop, blended so that the
    order of every primitive shows."""
    program(gl, STRIP_VS)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA)
    array(gl, POSITION, [-1, -1, 1, -1, -1, 1, 1, 1, 0, 1.5], 2)
    offsets = np.array([[-0.3, -0.2], [0.0, 0.1], [0.25, -0.1], [0.1, 0.3], [-0.2, 0.2]])
    colors = np.array([[1, 0, 0, 0.5], [0, 1, 0, 0.6], [0, 0, 1, 0.4], [1, 1, 0, 0.7],
                       [0, 1, 1, 0.5]])
    return offsets, colors


@pytest.mark.parametrize("compiled", PATHS)
@pytest.mark.parametrize(
    "mode", ["TRIANGLE_STRIP", "TRIANGLE_FAN", "TRIANGLES", "LINE_LOOP", "LINE_STRIP", "POINTS"]
)
def test_instanced_draw_equals_one_draw_per_instance(mode, compiled):
    """Instance-major order, and no strip, fan or loop joins two instances."""
    gl = context(40, 40, compiled=compiled)
    ext = gl.getExtension("ANGLE_instanced_arrays")
    offsets, colors = _strip_scene(gl, mode)
    array(gl, OFFSET, offsets.reshape(-1), 2)
    array(gl, COLOR, colors.reshape(-1), 4)
    ext.vertexAttribDivisorANGLE(OFFSET, 1)
    ext.vertexAttribDivisorANGLE(COLOR, 1)
    ext.drawArraysInstancedANGLE(getattr(gl, mode), 0, 5, 5)
    assert errors(gl) == []
    got = gl.readPixels(0, 0, 40, 40, gl.RGBA, gl.UNSIGNED_BYTE)

    ref = context(40, 40, compiled=compiled)
    _strip_scene(ref, mode)
    for i in range(5):
        ref.vertexAttrib2f(OFFSET, *offsets[i])
        ref.vertexAttrib4f(COLOR, *colors[i])
        ref.drawArrays(getattr(ref, mode), 0, 5)
    want = ref.readPixels(0, 0, 40, 40, ref.RGBA, ref.UNSIGNED_BYTE)
    assert (got != 0).any()
    np.testing.assert_array_equal(got, want)


def test_compiled_and_numpy_paths_agree_on_instanced_elements():
    if len(PATHS) < 2:
        pytest.skip("needs Numba for the compiled path")
    images = []
    for compiled in PATHS:
        gl = context(40, 40, compiled=compiled)
        ext = gl.getExtension("ANGLE_instanced_arrays")
        offsets, colors = _strip_scene(gl, "TRIANGLES")
        gl.disable(gl.BLEND)
        gl.enable(gl.DEPTH_TEST)
        array(gl, OFFSET, offsets.reshape(-1), 2)
        array(gl, COLOR, colors.reshape(-1), 4)
        ext.vertexAttribDivisorANGLE(OFFSET, 1)
        ext.vertexAttribDivisorANGLE(COLOR, 2)
        elements(gl, [0, 1, 2, 2, 1, 3, 2, 3, 4], np.uint8)
        ext.drawElementsInstancedANGLE(gl.TRIANGLES, 9, gl.UNSIGNED_BYTE, 0, 5)
        assert errors(gl) == []
        images.append(gl.readPixels(0, 0, 40, 40, gl.RGBA, gl.UNSIGNED_BYTE))
    np.testing.assert_array_equal(images[0], images[1])


# -- errors --------------------------------------------------------------------------------
def test_draw_errors():
    gl = context()
    ext, _ = instanced_scene(gl)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, -1)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, -1, 4)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, -1, 6, 4)
    ext.drawElementsInstancedANGLE(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 0, -1)
    assert errors(gl) == [gl.INVALID_VALUE]  # one flag per code
    for bad_mode in (0x0008, 0x0007, 0x0009):  # QUAD_STRIP, QUADS, POLYGON
        ext.drawArraysInstancedANGLE(bad_mode, 0, 6, 4)
        assert errors(gl) == [gl.INVALID_ENUM]
    ext.drawElementsInstancedANGLE(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 0, 4)
    assert errors(gl) == [gl.INVALID_OPERATION]  # no element array buffer
    elements(gl, [0, 1, 2, 3, 4, 5])
    ext.drawElementsInstancedANGLE(gl.TRIANGLES, 6, gl.UNSIGNED_INT, 0, 4)
    assert errors(gl) == [gl.INVALID_ENUM]  # UNSIGNED_INT needs OES_element_index_uint
    ext.drawElementsInstancedANGLE(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 1, 4)
    assert errors(gl) == [gl.INVALID_OPERATION]  # unaligned offset


def test_an_active_attribute_needs_divisor_zero():
    gl = context()
    ext, _ = instanced_scene(gl)
    ext.vertexAttribDivisorANGLE(POSITION, 1)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, 4)
    assert errors(gl) == [gl.INVALID_OPERATION]
    elements(gl, [0, 1, 2])
    ext.drawElementsInstancedANGLE(gl.TRIANGLES, 3, gl.UNSIGNED_SHORT, 0, 4)
    assert errors(gl) == [gl.INVALID_OPERATION]
    gl.drawArrays(gl.TRIANGLES, 0, 6)  # the rule is the instanced entry points'
    assert errors(gl) == []
    # a divisor-0 location the program does not read does not count
    ext.vertexAttribDivisorANGLE(POSITION, 1)
    assert gl.getVertexAttrib(5, ext.VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE) == 0
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, 4)
    assert errors(gl) == [gl.INVALID_OPERATION]


def test_primcount_zero_draws_nothing_and_skips_range_checks():
    gl = context()
    ext, _ = instanced_scene(gl)
    gl.clearColor(0, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 10000, 0)
    elements(gl, [0, 1, 2])
    ext.drawElementsInstancedANGLE(gl.TRIANGLES, 10000, gl.UNSIGNED_SHORT, 0, 0)
    assert errors(gl) == []
    assert quarters(gl) == [[0, 0, 0, 255]] * 4


# angle-instanced-arrays-out-of-bounds.html: 9 vertices, an instanced vec2 of divisor d in a
# buffer of k floats covers k // 2 elements, i.e. primcount <= d * (k // 2).
@pytest.mark.parametrize("indexed", [False, True])
@pytest.mark.parametrize(
    ("floats", "divisor", "primcount", "ok"),
    [(0, 1, 0, True), (0, 1, 1, False), (1, 1, 1, False), (2, 1, 1, True), (2, 1, 2, False),
     (2, 3, 3, True), (2, 3, 4, False), (2, 3, 10000, False), (4, 1, 2, True),
     (4, 1, 3, False), (4, 2, 4, True), (4, 2, 5, False)],
)
def test_instanced_attribute_range(indexed, floats, divisor, primcount, ok):
    gl = context()
    ext = gl.getExtension("ANGLE_instanced_arrays")
    program(gl, "attribute vec3 aPosition; attribute vec2 aOffset;"
                "void main() { gl_Position = vec4(aPosition.xy + aOffset, aPosition.z, 1.0); }",
            "void main() { gl_FragColor = vec4(1.0); }",
            {"aPosition": 0, "aOffset": 1})  # fmt: skip
    array(gl, 0, np.zeros(27), 3)
    array(gl, 1, np.zeros(floats), 2)
    ext.vertexAttribDivisorANGLE(1, divisor)
    if indexed:
        elements(gl, [0, 1, 2, 5, 4, 3, 6, 7, 8], np.uint8)
        ext.drawElementsInstancedANGLE(gl.TRIANGLES, 9, gl.UNSIGNED_BYTE, 0, primcount)
    else:
        ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 9, primcount)
    assert errors(gl) == ([] if ok else [gl.INVALID_OPERATION])


def test_too_many_lanes_is_out_of_memory():
    gl = context()
    ext, _ = instanced_scene(gl)
    gl.disableVertexAttribArray(OFFSET)
    gl.disableVertexAttribArray(COLOR)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, 1 << 22)
    assert errors(gl) == [gl.OUT_OF_MEMORY]


def test_methods_of_a_lost_context_do_nothing():
    gl = context()
    ext, _ = instanced_scene(gl)
    gl.getExtension("WEBGL_lose_context").loseContext()
    assert gl.getError() == gl.CONTEXT_LOST_WEBGL
    assert ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, 4) is None
    assert ext.drawElementsInstancedANGLE(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 0, 4) is None
    assert ext.vertexAttribDivisorANGLE(0, 1) is None
    assert gl.getError() == gl.NO_ERROR


# The order Chromium reports errors in when one call has several faults (probed in headless
# Chromium, ANGLE on SwiftShader): the rendering state first, then primcount, the mode, the
# other arguments; the divisor rule only for primcount > 0; with primcount 0 an unaligned
# index offset goes unreported.
def test_error_order_as_chromium():
    gl = context()
    ext, _ = instanced_scene(gl)
    quads, float_type = 0x0007, 0x1406
    for i in (POSITION, OFFSET, COLOR):
        ext.vertexAttribDivisorANGLE(i, 1)
    cases = [
        (lambda: ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 3, 0), gl.NO_ERROR),
        (lambda: ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 0, 2), gl.INVALID_OPERATION),
        (lambda: ext.drawArraysInstancedANGLE(quads, 0, 3, 2), gl.INVALID_ENUM),
        (lambda: ext.drawArraysInstancedANGLE(quads, 0, 3, -1), gl.INVALID_VALUE),
        (lambda: ext.drawElementsInstancedANGLE(gl.TRIANGLES, 3, float_type, 0, -1),
         gl.INVALID_VALUE),
        (lambda: ext.drawElementsInstancedANGLE(gl.TRIANGLES, 3, gl.UNSIGNED_SHORT, 0, 0),
         gl.INVALID_OPERATION),  # no element buffer, even for 0 instances
        (lambda: ext.vertexAttribDivisorANGLE(POSITION, 0), gl.NO_ERROR),
        (lambda: ext.drawElementsInstancedANGLE(gl.TRIANGLES, -1, float_type, 0, 1),
         gl.INVALID_VALUE),
        (lambda: (elements(gl, [0, 1, 2]),
                  ext.drawElementsInstancedANGLE(gl.TRIANGLES, 3, gl.UNSIGNED_SHORT, 1, 0)),
         gl.NO_ERROR),
        (lambda: ext.drawElementsInstancedANGLE(gl.TRIANGLES, 3, gl.UNSIGNED_SHORT, 1, 1),
         gl.INVALID_OPERATION),
        (lambda: (gl.useProgram(None), ext.drawArraysInstancedANGLE(quads, 0, 3, -1)),
         gl.INVALID_OPERATION),
    ]
    for k, (call, want) in enumerate(cases):
        call()
        assert errors(gl) == ([] if want == gl.NO_ERROR else [want]), k
