"""GLSL ES 3.00 operators, statements and types, executed (3.00.6 sections 4-6)."""

from __future__ import annotations

import numpy as np
import pytest
from es3_helpers import HEAD, errors3, ok3, vs3

I32 = np.int32

LANES = {"x": np.array([-7.0, -1.0, 0.0, 2.0, 5.0, 9.0], np.float32)}
DECL_X = "in float x;"


def test_int_division_truncates_and_modulo_takes_the_dividend_sign() -> None:
    r = vs3(DECL_X, "int i = int(x); r = ivec2(i / 2, i % 3);", "ivec2", 6, LANES)
    assert r.tolist() == [[-3, -1], [0, -1], [0, 0], [1, 2], [2, 2], [4, 0]]


def test_integer_division_by_zero_is_zero() -> None:
    r = vs3(DECL_X, "int z = int(x) * 0; r = ivec2(7 / z, 7 % z);", "ivec2", 6, LANES)
    assert r.tolist() == [[0, 0]] * 6


def test_uint_arithmetic_wraps_modulo_2_32() -> None:
    r = vs3(DECL_X, "uint u = uint(x + 7.0); r = uvec3(u - 8u, u * 0x80000000u, 7u / 2u);",
            "uvec3", 6, LANES)
    assert r.dtype == np.uint32
    u = (LANES["x"] + 7).astype(np.uint32)
    assert r.tolist() == [[(int(v) - 8) % 2**32, (int(v) * 2**31) % 2**32, 3] for v in u]


def test_int_arithmetic_wraps() -> None:
    r = vs3("", "int big = 2147483647; r = big + 1;", "int")
    assert r[0] == -2147483648


def test_bitwise_and_shift_operators() -> None:
    r = vs3(DECL_X, "int i = int(x); uint u = uint(i);"
            "r = ivec4(i & 6, i | 8, i ^ 5, ~i);", "ivec4", 6, LANES)
    x = LANES["x"].astype(I32)
    assert r.tolist() == np.stack([x & 6, x | 8, x ^ 5, ~x], axis=1).tolist()
    s = vs3(DECL_X, "int i = int(x); uint u = uint(i);"
            "r = uvec3(u >> 28u, uint(i >> 1), uint(i) << 3);", "uvec3", 6, LANES)
    u = x.astype(np.uint32)
    assert s.tolist() == np.stack([u >> 28, (x >> 1).astype(np.uint32), u << 3],
                                  axis=1).tolist()


def test_compound_integer_assignments() -> None:
    r = vs3("", "ivec2 v = ivec2(13, -13); v %= 5; v <<= 2; v |= 1; v ^= ivec2(3);"
            "uint u = 40u; u /= 3u; u >>= 1u; r = ivec3(v, int(u));", "ivec3")
    assert r[0].tolist() == [((13 % 5) << 2 | 1) ^ 3, ((-3) << 2 | 1) ^ 3, 6]


def test_no_implicit_conversions() -> None:
    errors3(HEAD + "void main() { uint u = 1; }\n")
    errors3(HEAD + "void main() { int i = 1u; }\n")
    errors3(HEAD + "void main() { uint u = 1u + 1; }\n")
    errors3(HEAD + "void main() { float f = 1.0 & 2.0; }\n")


def test_switch_with_fallthrough_default_and_divergent_lanes() -> None:
    body = """
    int i = int(x); int acc = 0;
    switch (i) {
      case -7: acc += 1;
      case -1: acc += 10; break;
      case 2: { acc = 100; break; }
      default: acc = -1;
      case 9: acc += 1000;
    }
    r = acc;"""
    r = vs3(DECL_X, body, "int", 6, LANES)
    assert r.tolist() == [11, 10, 999, 100, 999, 1000]


def test_switch_rules_of_section_6_2() -> None:
    errors3(HEAD + "void main() { float f = 1.0; switch (f) { case 1: break; } }\n")
    errors3(HEAD + "void main() { int i = 1; switch (i) { case 1u: break; } }\n")
    errors3(HEAD + "void main() { int i = 1; switch (i) { case 1: case 1: break; } }\n")
    errors3(HEAD + "void main() { int i = 1; int j = 1;"
            " switch (i) { case j: break; } }\n")
    errors3(HEAD + "void main() { int i = 1; switch (i) { i = 2; case 1: break; } }\n")
    errors3(HEAD + "void main() { int i = 1; switch (i) { case 1: break; case 2: } }\n")
    errors3(HEAD + "void main() { case 1: ; }\n")
    ok3(HEAD + "void main() { int i = 1; switch (i) { } }\n")


def test_while_and_do_while_with_per_lane_trip_counts() -> None:
    body = """
    int n = int(x) + 7; int k = 0; int s = 0;
    while (k < n) { k++; if (k == 3) continue; s += k; if (s > 20) break; }
    int d = 0; do { d++; } while (d < n);
    r = ivec2(s, d);"""
    r = vs3(DECL_X, body, "ivec2", 6, LANES)
    expect = []
    for n in (LANES["x"].astype(int) + 7):
        k = s = 0
        while k < n:
            k += 1
            if k == 3:
                continue
            s += k
            if s > 20:
                break
        expect.append([s, max(n, 1)])
    assert r.tolist() == expect


def test_general_for_loops_need_no_appendix_a_form() -> None:
    body = """
    float acc = 0.0;
    for (float f = abs(x); f < 10.0; f = f * 2.0 + 1.0) { acc += 1.0; }
    int i = 0;
    for (; ; ) { if (++i >= 4) break; }
    r = vec2(acc, float(i));"""
    r = vs3(DECL_X, body, "vec2", 6, LANES)
    assert r.tolist() == [[1.0, 4.0], [3.0, 4.0], [4.0, 4.0], [2.0, 4.0], [1.0, 4.0],
                          [1.0, 4.0]]


def test_a_runaway_loop_stops_at_the_draw_budget() -> None:
    from pywebgl.glsl.watchdog import ShaderTimeout, budget, shading

    cs = ok3(HEAD + "in float x;\nvoid main() { float f = 0.0; while (x >= 0.0) { f += 1.0; }"
             " gl_Position = vec4(f); }\n")
    with budget(0.2, owner="draw"), pytest.raises(ShaderTimeout), shading():
        cs.unit.code.fn(1, {"x": np.zeros(1, np.float32)}, {}, {}, {}, {}, False)


def test_return_and_discard_inside_general_loops() -> None:
    src = HEAD + """precision highp float;
in float v; out vec4 o;
float f(float t) { float a = 0.0; while (true) { a += 1.0; if (a > t) return a; } }
void main() {
  int k = 0;
  do { k++; if (v > 1.5 && k == 2) discard; } while (k < 3);
  o = vec4(f(v), float(k), 0.0, 1.0);
}
"""
    from es3_helpers import fs3
    out = fs3(src, 3, {"v": np.array([0.5, 1.0, 2.0], np.float32)})
    assert out["color"][:2, :2].tolist() == [[1.0, 3.0], [2.0, 3.0]]
    assert out["discard"].tolist() == [False, False, True]


def test_array_constructors_length_assignment_and_comparison() -> None:
    body = """
    float a[3] = float[3](1.0, 2.0, x);
    float b[] = float[](1.0, 2.0, 3.0);
    float c[3];
    c = b;
    bool same = (a == c);
    r = vec4(float(a.length()), float(b.length()), same ? 1.0 : 0.0, c[2]);"""
    r = vs3(DECL_X, body, "vec4", 6, LANES)
    assert r[:, :2].tolist() == [[3.0, 3.0]] * 6
    assert r[:, 2].tolist() == [float(v == 3.0) for v in LANES["x"]]
    assert r[:, 3].tolist() == [3.0] * 6


def test_length_of_vectors_and_matrices_is_a_constant() -> None:
    r = vs3("", "vec3 v; mat4 m; int n[v.length() + m.length()]; r = n.length();", "int")
    assert r[0] == 7


def test_functions_take_and_return_arrays() -> None:
    decls = ("int[2] twice(int a[2]) { return int[2](a[0] * 2, a[1] * 2); }\n"
             "void bump(inout int a[2]) { a[1] += 5; }")
    r = vs3(decls, "int a[2] = int[2](3, 4); bump(a); int b[2] = twice(a);"
            " r = ivec2(b[0], b[1]);", "ivec2")
    assert r[0].tolist() == [6, 18]


def test_array_constructor_arguments_must_match() -> None:
    assert "does not match" in errors3(HEAD + "void main() { float a[2] = float[2](1.0, 2); }\n")
    assert "needs 2 arguments" in errors3(HEAD + "void main() { float a[2] = float[2](1.0); }\n")


def test_dynamic_indexing_is_allowed_except_for_sampler_arrays() -> None:
    r = vs3(DECL_X, "int a[4] = int[4](10, 20, 30, 40); int i = int(x) & 3; r = a[i];",
            "int", 6, LANES)
    assert r.tolist() == [[10, 20, 30, 40][int(v) & 3] for v in LANES["x"]]
    errors3(HEAD + "uniform sampler2D s[2]; in float x;\n"
            "void main() { gl_Position = texture(s[int(x)], vec2(0.0)); }\n")


def test_sequence_and_ternary_reject_arrays_and_void() -> None:
    errors3(HEAD + "void main() { float a[2]; float b[2] = (true, a); }\n")
    errors3(HEAD + "void f() {}\nvoid main() { true ? f() : f(); }\n")
    errors3(HEAD + "const int n = (1, 2);\nvoid main() {}\n")  # not a constant expression
    r = vs3("struct S { float f; };", "S a = S(1.0); S b = S(2.0); r = (false ? a : b).f;",
            "float")
    assert r[0] == 2.0


def test_default_precision_of_3_00() -> None:
    errors3(HEAD + "out vec4 o;\nvoid main() { o = vec4(1.0); }\n", "fragment")
    ok3(HEAD + "precision mediump float;\nuniform sampler2D a;\nuniform samplerCube b;\n"
        "out vec4 o;\nvoid main() { o = texture(a, vec2(0.0)) + texture(b, vec3(1.0)); }\n",
        "fragment")
    log = errors3(HEAD + "precision mediump float;\nuniform sampler3D s;\nout vec4 o;\n"
                  "void main() { o = texture(s, vec3(0.0)); }\n", "fragment")
    assert "No precision specified for (sampler3D)" in log


def test_qualifier_order_of_section_4_7() -> None:
    ok3(HEAD + "invariant flat out int a;\nvoid main() { a = 1; }\n")
    errors3(HEAD + "flat invariant out int a;\nvoid main() { a = 1; }\n")


def test_non_square_matrices() -> None:
    r = vs3("", """mat2x3 a = mat2x3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
    mat3x2 b = transpose(a);
    vec3 v = a * vec2(1.0, 1.0);
    vec2 w = vec3(1.0, 0.0, 1.0) * a;
    mat3 c = a * b;
    mat2 d = b * a;
    mat4x3 e = mat4x3(a);
    mat2x3 o = outerProduct(vec3(1.0, 2.0, 3.0), vec2(1.0, 10.0));
    r = vec4(v.z, w.y, c[2][2], d[1][0] + e[3][2] * 100.0 + float(a.length()) * 1000.0
             + o[1][2] * 10000.0);""", "vec4")
    a = np.array([[1.0, 2, 3], [4, 5, 6]]).T  # the 3x2 matrix whose columns were given
    assert r[0].tolist() == [(a @ [1, 1])[2], (np.array([1, 0, 1]) @ a)[1], (a @ a.T)[2, 2],
                             (a.T @ a)[0, 1] + 0 + 2000 + 300000]
    errors3(HEAD + "void main() { mat2x3 a; mat2x3 b = a * a; }\n")
    errors3(HEAD + "void main() { mat2x3 a; vec3 v = a * vec3(1.0); }\n")
