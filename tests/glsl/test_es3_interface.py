"""GLSL ES 3.00 shader interface: in/out, layout(location), fragment outputs, flat integer
varyings, built-in variables, uniform blocks (std140) and the linker's 3.00 rules."""

from __future__ import annotations

import numpy as np
import pytest
from es3_helpers import FS_HEAD, HEAD, errors3, fs3, link3, ok3, vs3

from pywebgl.glsl import compile_shader, link_program

VS = HEAD + "in vec4 p;\nvoid main() { gl_Position = p; }\n"
FS = FS_HEAD + "out vec4 o;\nvoid main() { o = vec4(1.0); }\n"


def test_fragment_outputs_by_location() -> None:
    src = FS_HEAD + """
layout(location = 2) out vec4 c2;
layout(location = 0) out vec4 c0;
layout(location = 3) out ivec2 c3;
void main() { c0 = vec4(0.25); c2 = vec4(0.5); c3 = ivec2(7, -2); }
"""
    out = fs3(src, 2)
    data = np.broadcast_to(out["data"], (2, 4, 4))
    assert data[0].tolist() == [[0.25] * 4, [0, 0, 0, 0], [0.5] * 4, [7, -2, 0, 1]]
    assert np.broadcast_to(out["color"], (2, 4))[0].tolist() == [0.25] * 4


def test_one_output_without_location_is_location_0() -> None:
    out = fs3(FS_HEAD + "out vec3 c;\nvoid main() { c = vec3(0.5); }\n")
    assert "data" not in out
    assert np.asarray(out["color"])[0].tolist() == [0.5, 0.5, 0.5, 1.0]


def test_output_arrays_take_consecutive_locations() -> None:
    out = fs3(FS_HEAD + "layout(location = 1) out vec4 c[2];\n"
              "void main() { c[0] = vec4(1.0); c[1] = vec4(2.0); }\n")
    assert np.asarray(out["data"])[0, 1:].tolist() == [[1.0] * 4, [2.0] * 4]


@pytest.mark.parametrize("decls, message", [
    ("out vec4 a; out vec4 b;", "must explicitly specify all locations"),
    ("layout(location = 1) out vec4 a; layout(location = 1) out vec4 b;",
     "conflicting output locations"),
    ("layout(location = 0) out vec4 a[2]; layout(location = 1) out vec4 b;",
     "conflicting output locations"),
    ("layout(location = 8) out vec4 a;", "MAX_DRAW_BUFFERS"),
    ("out mat2 a;", "cannot be structures or matrices"),
    ("out bool a;", "outputs cannot be of type 'bool'"),
    ("out vec4 a = vec4(1.0);", "cannot initialize"),
])
def test_fragment_output_errors(decls: str, message: str) -> None:
    assert message in errors3(FS_HEAD + decls + "\nvoid main() {}\n", "fragment")


def test_vertex_input_layout_location_overrides_bindings() -> None:
    vs = HEAD + "layout(location = 3) in vec4 p;\nin vec4 q;\nvoid main() { gl_Position = p + q; }\n"
    linked = link3(vs, FS, {"p": 0, "q": 1})
    assert linked.ok, linked.info_log
    assert {a.name: a.location for a in linked.attributes} == {"p": 3, "q": 1}


@pytest.mark.parametrize("decls, message", [
    ("in vec4 a[2];", "cannot be arrays or structures"),
    ("in bool b;", "inputs cannot be of type 'bool'"),
    ("layout(location = 1) in vec4 a; layout(location = 1) in vec4 b;",
     "conflicting attribute locations"),
    ("layout(location = 1) uniform vec4 u;", "layout(location) only qualifies"),
    ("out int i;", "must be qualified 'flat'"),
    ("flat in vec4 f;", "'flat' only qualifies vertex outputs and fragment inputs"),
])
def test_vertex_interface_errors(decls: str, message: str) -> None:
    assert message in errors3(HEAD + decls + "\nvoid main() { gl_Position = vec4(0.0); }\n")


def test_inputs_are_read_only() -> None:
    assert "can't modify an input" in errors3(HEAD + "in vec4 p;\nvoid main() { p = vec4(0.0);"
                                              " }\n")


def test_flat_integer_varyings_keep_every_bit() -> None:
    vs = HEAD + ("in float x;\nflat out int i;\nflat out uvec2 u;\nout vec2 f;\n"
                 "void main() { i = int(x) * 65536 + 1; u = uvec2(0xFFFFFFFFu, uint(x));"
                 " f = vec2(x); gl_Position = vec4(0.0); }\n")
    fs = FS_HEAD + ("flat in int i;\nflat in uvec2 u;\nin vec2 f;\nout vec4 o;\n"
                    "void main() { o = vec4(float(i == int(f.x) * 65536 + 1),"
                    " float(u.x == 0xFFFFFFFFu), float(u.y == uint(int(f.x))), float(i >> 16)); }\n")
    linked = link3(vs, fs)
    assert linked.ok, linked.info_log
    slots = {s.name: s for s in linked.executable.varyings}
    assert slots["i"].flat and slots["u"].flat and not slots["f"].flat
    exe = linked.executable
    x = np.array([[300.0, 0, 0, 1], [-5.0, 0, 0, 1]], np.float32)
    vout = exe.run_vertex({0: x}, {}, {}, 2)
    # the rasterizer copies flat columns unchanged: feed the vertex outputs straight through
    frag = exe.run_fragment(vout.varyings, np.zeros((2, 4), np.float32), np.ones(2, bool),
                            None, {}, {}, False)
    assert np.asarray(frag.color).tolist() == [[1, 1, 1, 300], [1, 1, 1, -5]]


def test_gl_vertex_id_and_instance_id() -> None:
    r = vs3("", "r = ivec2(gl_VertexID, gl_InstanceID);", "ivec2", 3,
            builtins={"gl_VertexID": np.array([4, 5, 6], np.int32),
                      "gl_InstanceID": np.array([2], np.int32)})
    assert r.tolist() == [[4, 2], [5, 2], [6, 2]]
    assert "undeclared identifier" in errors3(FS_HEAD + "out vec4 o;\n"
                                              "void main() { o = vec4(gl_VertexID); }\n",
                                              "fragment")


def test_gl_frag_depth_defaults_to_the_fragment_depth() -> None:
    src = FS_HEAD + "out vec4 o;\nvoid main() { if (gl_FragCoord.x > 1.0) gl_FragDepth = 0.25;" \
        " o = vec4(1.0); }\n"
    cs = ok3(src, "fragment")
    assert cs.unit.writes_frag_depth
    fc = np.array([[0.5, 0, 0.75, 1], [2.5, 0, 0.75, 1]], np.float32)
    out = cs.unit.code.fn(2, {}, {}, {}, {}, {"gl_FragCoord": fc}, False)
    assert np.asarray(out["depth"]).tolist() == [0.75, 0.25]


def test_link_needs_the_same_version() -> None:
    vs1 = compile_shader("attribute vec4 p;\nvoid main() { gl_Position = p; }\n", "vertex",
                         max_version=300)
    linked = link_program(vs1, compile_shader(FS, "fragment", max_version=300), {})
    assert not linked.ok and "same version" in linked.info_log


def test_link_matches_interpolation_but_not_invariance() -> None:
    vs = HEAD + "invariant out float v;\nvoid main() { v = 1.0; gl_Position = vec4(v); }\n"
    fs = FS_HEAD + "%s in float v;\nout vec4 o;\nvoid main() { o = vec4(v); }\n"
    assert link3(vs, fs % "").ok
    linked = link3(vs, fs % "flat")
    assert not linked.ok and "Interpolation qualifiers of varying 'v'" in linked.info_log


BLOCK = """
layout(std140) uniform Params {
    float a;
    vec3 b;
    mat3 c;
    float d[2];
    vec2 e;
    layout(row_major) mat2 f;
    S s;
} params;
"""


def test_std140_offsets_of_a_uniform_block() -> None:
    cs = ok3(HEAD + "struct S { vec2 x; float y; };\n" + BLOCK +
             "void main() { gl_Position = vec4(params.a); }\n")
    (info,) = cs.unit.blocks
    got = {m.name: (m.offset, m.array_stride, m.matrix_stride, m.row_major)
           for m in info.members}
    # ES 3.0 section 2.12.6.4, worked by hand: vec3 aligns to 16, mat3 = 3 columns of 16,
    # array elements and matrices stride 16, a struct aligns to 16 and pads to 16
    assert got == {
        "Params.a": (0, 0, 0, False),
        "Params.b": (16, 0, 0, False),
        "Params.c": (32, 0, 16, False),
        "Params.d[0]": (80, 16, 0, False),
        "Params.e": (112, 0, 0, False),
        "Params.f": (128, 0, 16, True),
        "Params.s.x": (160, 0, 0, False),
        "Params.s.y": (168, 0, 0, False),
    }
    assert info.size == 176


def test_block_members_are_read_under_their_block_keys() -> None:
    src = HEAD + ("uniform Light { vec4 color; float k[2]; };\n"
                  "uniform Other { vec4 v; } inst;\n"
                  "out vec4 r;\nvoid main() { r = color * k[1] + inst.v; gl_Position = r; }\n")
    cs = ok3(src)
    uniforms = {"Light.color": np.array([[1, 2, 3, 4]], np.float32),
                "Light.k": np.array([0.0, 2.0], np.float32),
                "Other.v": np.array([[1, 1, 1, 1]], np.float32)}
    out = cs.unit.code.fn(1, {}, uniforms, {}, {}, {}, False)
    assert np.asarray(out["varyings"]["r"]).tolist() == [[3, 5, 7, 9]]
    linked = link3(src, FS)
    # listed under their GL names (a member alone without an instance name, as the Khronos
    # conformance2/buffers/uniform-buffers.html queries them), valued under the keys above
    names = {(u.name, u.base_name) for u in linked.uniforms}
    assert names >= {("color", "Light.color"), ("k[0]", "Light.k"), ("Other.v", "Other.v")}


@pytest.mark.parametrize("decl, message", [
    ("layout(packed) uniform B { float a; };", "not allowed in WebGL 2.0"),
    ("layout(shared) uniform B { float a; };", "not allowed in WebGL 2.0"),
    ("uniform B { sampler2D s; };", "samplers are not allowed in uniform blocks"),
    ("uniform B { float a = 1.0; };", "cannot be initialized"),
    ("in B { float a; };", "interface blocks are not allowed"),
    ("uniform B { float a; }; uniform B { float c; };", "redefinition"),
])
def test_uniform_block_errors(decl: str, message: str) -> None:
    assert message in errors3(HEAD + decl + "\nvoid main() { gl_Position = vec4(0.0); }\n")


def test_uniform_blocks_must_match_across_stages() -> None:
    vs = HEAD + "uniform B { highp float a; };\nvoid main() { gl_Position = vec4(a); }\n"
    fs = FS_HEAD + "uniform B { %s float a; };\nout vec4 o;\nvoid main() { o = vec4(a); }\n"
    assert link3(vs, fs % "highp").ok
    linked = link3(vs, fs % "mediump")
    assert not linked.ok and "uniform block 'B' differs" in linked.info_log


def test_std140_non_square_matrices_take_their_major_vectors() -> None:
    cs = ok3(HEAD + "uniform B { mat2x3 a; layout(row_major) mat2x3 b; float c; };\n"
             "void main() { gl_Position = vec4(a[0], c); }\n")
    (info,) = cs.unit.blocks
    # column-major: 2 columns of 16 bytes; row-major: 3 rows of 16 bytes
    assert [(m.name, m.offset) for m in info.members] == [("B.a", 0), ("B.b", 32), ("B.c", 80)]
    assert info.size == 96


def test_struct_varyings_travel_packed() -> None:
    decl = "struct S { vec3 dir; mat2 m; int id; uvec2 u; };\n"
    vs = HEAD + decl + ("in float x;\nflat out S s;\n"
                        "void main() { s = S(vec3(x, 2.0, 3.0), mat2(x), int(x) - 7,"
                        " uvec2(0xFFFFFFFFu, 5u)); gl_Position = vec4(0.0); }\n")
    fs = FS_HEAD + decl + ("flat in S s;\nout vec4 o;\n"
                           "void main() { o = vec4(s.dir.x + s.dir.z, s.m[1][1], float(s.id),"
                           " float(s.u.x == 0xFFFFFFFFu && s.u.y == 5u)); }\n")
    linked = link3(vs, fs)
    assert linked.ok, linked.info_log
    exe = linked.executable
    assert [(v.name, v.components, v.flat) for v in exe.varyings] == [("s", 10, True)]
    vout = exe.run_vertex({0: np.array([[1.5, 0, 0, 1], [3.0, 0, 0, 1]], np.float32)},
                          {}, {}, 2)
    frag = exe.run_fragment(vout.varyings, np.zeros((2, 4), np.float32), np.ones(2, bool),
                            None, {}, {}, False)
    assert np.asarray(frag.color).tolist() == [[4.5, 1.5, -6.0, 1.0], [6.0, 3.0, -4.0, 1.0]]


@pytest.mark.parametrize("decl", [
    "struct S { float k[2]; };\nout S s;",
    "struct T { float f; };\nstruct S { T t; };\nout S s;",
    "struct S { float f; };\nout S s[2];",
])
def test_struct_varyings_hold_no_arrays_or_structs(decl: str) -> None:
    # sections 4.3.4 / 4.3.6 (dEQP linkage.varying.rules.invalid_type_*)
    assert "cannot be arrays of structures" in errors3(
        HEAD + decl + "\nvoid main() { gl_Position = vec4(0.0); }\n")


def test_the_pipeline_supplies_vertex_and_instance_ids() -> None:
    from types import SimpleNamespace

    from pywebgl.pipeline.vertex_stage import shade_vertices

    vs = HEAD + ("flat out ivec2 ids;\n"
                 "void main() { ids = ivec2(gl_VertexID, gl_InstanceID); gl_Position = vec4(0); }\n")
    fs = FS_HEAD + "flat in ivec2 ids;\nout vec4 o;\nvoid main() { o = vec4(ids, 0, 1); }\n"
    linked = link3(vs, fs)
    assert linked.executable.vertex_builtins == ("gl_InstanceID", "gl_VertexID")
    for indices, expect_ids in ((None, [2, 3, 4]), (np.array([7, 5, 7, 9]), [5, 7, 9])):
        call = SimpleNamespace(count=3 if indices is None else 4, first=2, indices=indices,
                               instance_count=2, attributes={}, executable=linked.executable,
                               uniforms={}, draw_id=0)
        batch = shade_vertices(call, {})
        got = np.ascontiguousarray(batch.varyings).view(np.int32)
        assert got.tolist() == [[v, i] for i in (0, 1) for v in expect_ids]


def test_integer_inputs_keep_exact_integer_attribute_values() -> None:
    vs = HEAD + ("in ivec2 i;\nin uint u;\nflat out ivec2 oi;\nflat out uint ou;\n"
                 "void main() { oi = i; ou = u; gl_Position = vec4(0.0); }\n")
    fs = FS_HEAD + ("flat in ivec2 oi;\nflat in uint ou;\nout vec4 o;\n"
                    "void main() { o = vec4(float(oi.x == 16777217), float(ou == 4000000001u),"
                    " float(oi.y), 1.0); }\n")
    linked = link3(vs, fs, {"i": 0, "u": 1})
    assert linked.ok, linked.info_log
    exe = linked.executable
    attrs = {0: np.array([[16777217, -3, 0, 1]], np.int32),
             1: np.array([[4000000001, 0, 0, 1]], np.uint32)}
    vout = exe.run_vertex(attrs, {}, {}, 1)
    frag = exe.run_fragment(vout.varyings, np.zeros((1, 4), np.float32), np.ones(1, bool),
                            None, {}, {}, False)
    assert np.asarray(frag.color).tolist() == [[1.0, 1.0, -3.0, 1.0]]


def test_the_link_result_lists_the_programs_uniform_blocks() -> None:
    vs = HEAD + "uniform A { vec4 a; };\nuniform B { float b[3]; };\n" \
        "void main() { gl_Position = a + vec4(b[2]); }\n"
    fs = FS_HEAD + "uniform B { float b[3]; };\nout vec4 o;\nvoid main() { o = vec4(b[0]); }\n"
    linked = link3(vs, fs)
    assert linked.ok, linked.info_log
    assert [(b.name, b.size) for b in linked.uniform_blocks] == [("A", 16), ("B", 48)]
    assert [(m.name, m.offset, m.array_stride) for m in linked.uniform_blocks[1].members] == \
        [("B.b[0]", 0, 16)]
