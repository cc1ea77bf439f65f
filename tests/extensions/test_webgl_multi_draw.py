"""WEBGL_multi_draw: the four multiDraw* calls as the sequences of draws they stand for (list
offsets, instanced forms), their errors (drawcount, list bounds, every draw validated before
any is drawn), and the GLSL side: gl_DrawID behind ``#extension GL_ANGLE_multi_draw``.

Pixels are compared byte for byte with the draws the call stands for, issued one by one with
gl_DrawID emulated by a uniform (as conformance webgl-multi-draw.html does), on both renderer
paths; colours are also checked against the hand-computed tile colours.
"""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl.glsl import compile_shader

from .instanced_drawing import (
    COLOR_FS,
    PATHS,
    array,
    context,
    elements,
    errors,
    program,
    tile_row,
)

TILES = 8  # quads in a row, two triangles each
ID_SELECT = """
  float quad = float({id} / 2);
  float c = quad - 3.0 * floor(quad / 3.0);
  vColor = c < 0.5 ? vec4(1, 0, 0, 1) : (c < 1.5 ? vec4(0, 1, 0, 1) : vec4(0, 0, 1, 1));
  vec2 shift = aInstance >= 1.0 ? vec2(0.0, (aInstance - 1.0) * 0.5 - 0.75) : vec2(0.0);
  float scale = aInstance >= 1.0 ? 0.25 : 1.0;
  gl_Position = vec4(aPosition.x, aPosition.y * scale + shift.y, 0.0, 1.0);
"""
DRAW_ID_VS = ("#extension GL_ANGLE_multi_draw : require\n"
              "attribute vec2 aPosition; attribute float aInstance; varying vec4 vColor;\n"
              "void main() {" + ID_SELECT.format(id="gl_DrawID") + "}")
EMULATED_VS = ("uniform int drawID;\n"
               "attribute vec2 aPosition; attribute float aInstance; varying vec4 vColor;\n"
               "void main() {" + ID_SELECT.format(id="drawID") + "}")
LOCATIONS = {"aPosition": 0, "aInstance": 1}
RGB = [[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255]]


def tiles() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A row of TILES quads: non-indexed vertices, indexed vertices, indices."""
    return tile_row(TILES, 0.05)


def scene(compiled, vs, *, indexed, instanced):
    gl = context(64, 64, compiled=compiled)
    ext = gl.getExtension("WEBGL_multi_draw")
    program(gl, vs, COLOR_FS, LOCATIONS)
    flat, verts, idx = tiles()
    array(gl, 0, verts if indexed else flat, 2)
    if indexed:
        elements(gl, idx)
    if instanced:
        array(gl, 1, [1, 2, 3, 4], 1)
        gl.getExtension("ANGLE_instanced_arrays").vertexAttribDivisorANGLE(1, 1)
    return gl, ext


def pixels(gl) -> np.ndarray:
    return gl.readPixels(0, 0, 64, 64, gl.RGBA, gl.UNSIGNED_BYTE)


def tile_colours(gl, y=32) -> list[list[int]]:
    px = pixels(gl)
    return [px[y, int((i + 0.5) * 64 / TILES)].tolist() for i in range(TILES)]


N = 2 * TILES
FIRSTS = np.arange(N, dtype=np.int32) * 3
COUNTS = np.full(N, 3, np.int32)
OFFSETS = np.arange(N, dtype=np.int32) * 6  # bytes of 3 uint16 indices
INSTANCES = np.full(N, 4, np.int32)
PAD = 5  # the lists are also passed inside one larger array at offsets


def packed(*lists):
    """One Int32Array holding the lists one after the other from PAD on, and their offsets."""
    buf = np.concatenate([np.zeros(PAD, np.int32), *lists]).astype(np.int32)
    return buf, [PAD + N * k for k in range(len(lists))]


@pytest.mark.parametrize("compiled", PATHS)
@pytest.mark.parametrize("indexed", [False, True])
@pytest.mark.parametrize("instanced", [False, True])
@pytest.mark.parametrize("at_offsets", [False, True])
def test_multi_draw_equals_its_draws(compiled, indexed, instanced, at_offsets):
    gl, ext = scene(compiled, DRAW_ID_VS, indexed=indexed, instanced=instanced)
    a = OFFSETS if indexed else FIRSTS
    lists = [COUNTS, a] if indexed else [a, COUNTS]
    if instanced:
        lists.append(INSTANCES)
    if at_offsets:
        buf, offs = packed(*lists)
        args = [x for off in offs for x in (buf, off)]
    else:
        args = [x for lst in lists for x in (lst, 0)]
    if indexed:
        args[2:2] = [gl.UNSIGNED_SHORT]
        if instanced:
            ext.multiDrawElementsInstancedWEBGL(gl.TRIANGLES, *args, N)
        else:
            ext.multiDrawElementsWEBGL(gl.TRIANGLES, *args, N)
    elif instanced:
        ext.multiDrawArraysInstancedWEBGL(gl.TRIANGLES, *args, N)
    else:
        ext.multiDrawArraysWEBGL(gl.TRIANGLES, *args, N)
    assert errors(gl) == []
    got = pixels(gl)
    if instanced:  # four rows of tiles, one per instance
        for y in (8, 24, 40, 56):
            assert tile_colours(gl, y) == [RGB[i % 3] for i in range(TILES)]
    else:
        assert tile_colours(gl) == [RGB[i % 3] for i in range(TILES)]

    ref, _ = scene(compiled, EMULATED_VS, indexed=indexed, instanced=instanced)
    angle = ref.getExtension("ANGLE_instanced_arrays")
    loc = ref.getUniformLocation(ref.getParameter(ref.CURRENT_PROGRAM), "drawID")
    for i in range(N):
        ref.uniform1i(loc, i)
        if indexed and instanced:
            angle.drawElementsInstancedANGLE(ref.TRIANGLES, 3, ref.UNSIGNED_SHORT, int(a[i]), 4)
        elif indexed:
            ref.drawElements(ref.TRIANGLES, 3, ref.UNSIGNED_SHORT, int(a[i]))
        elif instanced:
            angle.drawArraysInstancedANGLE(ref.TRIANGLES, int(a[i]), 3, 4)
        else:
            ref.drawArrays(ref.TRIANGLES, int(a[i]), 3)
    np.testing.assert_array_equal(got, pixels(ref))


def test_lists_as_sequences_and_float_arrays():
    gl, ext = scene(False, DRAW_ID_VS, indexed=False, instanced=False)
    ext.multiDrawArraysWEBGL(gl.TRIANGLES, FIRSTS.tolist(), 0,
                             COUNTS.astype(np.float32), 0, N)  # fmt: skip
    assert errors(gl) == []
    assert tile_colours(gl) == [RGB[i % 3] for i in range(TILES)]
    with pytest.raises(TypeError):
        ext.multiDrawArraysWEBGL(gl.TRIANGLES, "0", 0, COUNTS, 0, 1)
    with pytest.raises(TypeError):
        ext.multiDrawArraysWEBGL(gl.TRIANGLES, 3, 0, COUNTS, 0, 1)


def test_gl_draw_id_is_zero_outside_multi_draws():
    gl, _ = scene(False, DRAW_ID_VS, indexed=False, instanced=False)
    gl.drawArrays(gl.TRIANGLES, 6, 6)  # tile 1 would be red at gl_DrawID 0 (quad 0)
    assert tile_colours(gl)[1] == RGB[0]


# -- errors --------------------------------------------------------------------------------
def test_drawcount_and_list_bounds():
    gl, ext = scene(False, DRAW_ID_VS, indexed=True, instanced=True)
    T, S = gl.TRIANGLES, gl.UNSIGNED_SHORT
    cases = [
        (lambda: ext.multiDrawArraysWEBGL(T, [0], 0, [3], 0, -1), gl.INVALID_VALUE),
        (lambda: ext.multiDrawArraysWEBGL(T, [0], 1, [3], 0, 1), gl.INVALID_OPERATION),
        (lambda: ext.multiDrawArraysWEBGL(T, [0], 0, [3], 1, 1), gl.INVALID_OPERATION),
        (lambda: ext.multiDrawArraysWEBGL(T, [0, 3], 0, [3], 0, 2), gl.INVALID_OPERATION),
        (lambda: ext.multiDrawArraysWEBGL(T, [0, 3], -1, [3, 3], 0, 1), gl.INVALID_OPERATION),
        (lambda: ext.multiDrawElementsWEBGL(T, [3], 1, S, [0], 0, 1), gl.INVALID_OPERATION),
        (lambda: ext.multiDrawElementsWEBGL(T, [3], 0, S, [0], 1, 1), gl.INVALID_OPERATION),
        (lambda: ext.multiDrawElementsWEBGL(T, [3], 0, S, [0], 0, -1), gl.INVALID_VALUE),
        (lambda: ext.multiDrawArraysInstancedWEBGL(T, [0], 0, [3], 0, [1], 1, 1),
         gl.INVALID_OPERATION),
        (lambda: ext.multiDrawElementsInstancedWEBGL(T, [3], 0, S, [0], 0, [1], 1, 1),
         gl.INVALID_OPERATION),
        (lambda: ext.multiDrawElementsInstancedWEBGL(T, [3], 0, S, [0], 0, [1], 0, -1),
         gl.INVALID_VALUE),
        # drawcount 0: nothing validated, not even the mode
        (lambda: ext.multiDrawArraysWEBGL(0x0007, [0], 0, [3], 0, 0), gl.NO_ERROR),
        (lambda: ext.multiDrawElementsInstancedWEBGL(T, [3], 0, S, [0], 0, [1], 0, 0),
         gl.NO_ERROR),
        (lambda: ext.multiDrawArraysInstancedWEBGL(T, [0], 0, [3], 0, [1], 0, 1), gl.NO_ERROR),
    ]
    for call, want in cases:
        call()
        assert errors(gl) == ([] if want == gl.NO_ERROR else [want])


def test_one_bad_draw_fails_the_call_before_anything_is_drawn():
    gl, ext = scene(False, DRAW_ID_VS, indexed=False, instanced=False)
    firsts = FIRSTS.copy()
    firsts[5] = 10_000  # past the vertex buffer
    ext.multiDrawArraysWEBGL(gl.TRIANGLES, firsts, 0, COUNTS, 0, N)
    assert errors(gl) == [gl.INVALID_OPERATION]
    assert not pixels(gl).any()
    counts = COUNTS.copy()
    counts[3] = -1
    ext.multiDrawArraysWEBGL(gl.TRIANGLES, FIRSTS, 0, counts, 0, N)
    assert errors(gl) == [gl.INVALID_VALUE]
    ext.multiDrawArraysWEBGL(0x0007, FIRSTS, 0, COUNTS, 0, N)  # QUADS
    assert errors(gl) == [gl.INVALID_ENUM]
    elements(gl, tiles()[2])
    offs = OFFSETS.copy()
    offs[2] = 1  # not a multiple of the index size
    ext.multiDrawElementsWEBGL(gl.TRIANGLES, COUNTS, 0, gl.UNSIGNED_SHORT, offs, 0, N)
    assert errors(gl) == [gl.INVALID_OPERATION]
    assert not pixels(gl).any()


def test_instanced_forms_keep_the_divisor_rule():
    gl, ext = scene(False, DRAW_ID_VS, indexed=False, instanced=True)
    gl.getExtension("ANGLE_instanced_arrays").vertexAttribDivisorANGLE(0, 1)
    ext.multiDrawArraysInstancedWEBGL(gl.TRIANGLES, [0], 0, [3], 0, [2], 0, 1)
    assert errors(gl) == [gl.INVALID_OPERATION]
    ext.multiDrawArraysInstancedWEBGL(gl.TRIANGLES, [0], 0, [3], 0, [-1], 0, 1)
    assert errors(gl) == [gl.INVALID_VALUE]


def test_enabling_it_enables_instanced_arrays():
    gl = context()
    assert "WEBGL_multi_draw" in gl.getSupportedExtensions()
    ext = gl.getExtension("WEBGL_multi_draw")
    assert ext is gl.getExtension("webgl_multi_draw")
    assert gl.getVertexAttrib(0, 0x88FE) == 0 and errors(gl) == []


def test_methods_of_a_lost_context_do_nothing():
    gl, ext = scene(False, DRAW_ID_VS, indexed=False, instanced=False)
    gl.getExtension("WEBGL_lose_context").loseContext()
    assert gl.getError() == gl.CONTEXT_LOST_WEBGL
    assert ext.multiDrawArraysWEBGL(gl.TRIANGLES, FIRSTS, 0, COUNTS, 0, -1) is None
    assert ext.multiDrawElementsInstancedWEBGL(4, "x", 0, 0, "y", 0, "z", 0, 1) is None
    assert gl.getError() == gl.NO_ERROR


# -- GLSL side -----------------------------------------------------------------------------
ON = frozenset({"WEBGL_multi_draw"})


def _log(src: str, stage: str = "vertex", extensions=ON) -> str:
    result = compile_shader(src, stage, extensions)
    return "" if result.ok else result.info_log


def test_gl_draw_id_needs_the_directive_and_the_extension():
    body = "void main() { gl_Position = vec4(float(gl_DrawID)); }"
    assert _log(body) != "" and "gl_DrawID" in _log(body)
    for behaviour in ("enable", "require", "warn"):
        assert _log(f"#extension GL_ANGLE_multi_draw : {behaviour}\n{body}") == ""
    assert "gl_DrawID" in _log(f"#extension GL_ANGLE_multi_draw : disable\n{body}")
    log = _log(f"#extension GL_ANGLE_multi_draw : require\n{body}", extensions=frozenset())
    assert "GL_ANGLE_multi_draw" in log and "0:1" in log


def test_gl_draw_id_is_a_read_only_vertex_int():
    head = "#extension GL_ANGLE_multi_draw : enable\n"
    assert "gl_DrawID" in _log(head + "void main() { gl_DrawID = 1; gl_Position = vec4(0.0); }")
    assert _log(head + "void main() { float f = gl_DrawID; gl_Position = vec4(f); }") != ""
    frag = head + "precision mediump float;\nvoid main() { gl_FragColor = vec4(gl_DrawID); }"
    assert "gl_DrawID" in _log(frag, "fragment")


def test_macro_defined_only_when_enabled_on_the_context():
    src = ("#ifdef GL_ANGLE_multi_draw\n#error defined\n#endif\n"
           "void main() { gl_Position = vec4(0.0); }")
    assert "defined" in _log(src)
    assert _log(src, extensions=frozenset()) == ""


def test_rendering_state_is_checked_once_after_the_lists_as_chromium():
    gl, ext = scene(False, DRAW_ID_VS, indexed=False, instanced=False)
    gl.useProgram(None)
    ext.multiDrawArraysWEBGL(gl.TRIANGLES, [0], 0, [3], 0, -1)
    assert errors(gl) == [gl.INVALID_VALUE]
    ext.multiDrawArraysWEBGL(gl.TRIANGLES, [0], 1, [3], 0, 1)
    assert errors(gl) == [gl.INVALID_OPERATION]
    ext.multiDrawArraysWEBGL(gl.TRIANGLES, [0], 0, [3], 0, 0)  # nothing to draw, no check
    assert errors(gl) == []
    ext.multiDrawArraysWEBGL(0x0007, [0], 0, [3], 0, 1)  # no program before the bad mode
    assert errors(gl) == [gl.INVALID_OPERATION]
