"""GLSL ES 3.00 built-in functions (3.00.6 section 8), executed against NumPy references."""

from __future__ import annotations

import numpy as np
import pytest
from es3_helpers import FS_HEAD, HEAD, errors3, fs3, vs3

F32 = np.float32
X = {"x": np.array([-2.5, -1.5, -0.5, 0.5, 1.5, 2.5, 3.7], F32)}
DECL = "in float x;"


def test_rounding_functions() -> None:
    r = vs3(DECL, "r = vec3(trunc(x), round(x), roundEven(x));", "vec3", 7, X)
    x = X["x"]
    assert r[:, 0].tolist() == np.trunc(x).tolist()
    assert r[:, 2].tolist() == np.rint(x).tolist()  # halves to even
    assert np.all(np.abs(r[:, 1] - x) <= 0.5)


def test_modf_returns_the_fraction_and_stores_the_whole_part() -> None:
    r = vs3(DECL, "float w; float f = modf(x, w); r = vec2(f, w);", "vec2", 7, X)
    x = X["x"]
    np.testing.assert_allclose(r[:, 0], x - np.trunc(x), atol=1e-6)
    assert r[:, 1].tolist() == np.trunc(x).tolist()


def test_isnan_isinf_and_bit_casts() -> None:
    r = vs3(DECL, "float z = x - x; float inf = 1.0 / z; float nan = z / z;"
            "r = ivec4(isnan(nan), isinf(inf), floatBitsToInt(x), int(floatBitsToUint(-x) >> 31u));",
            "ivec4", 7, X)
    assert r[:, :2].tolist() == [[1, 1]] * 7
    assert r[:, 2].tolist() == X["x"].view(np.int32).tolist()
    assert r[:, 3].tolist() == [int(v > 0) for v in X["x"]]
    back = vs3(DECL, "r = vec2(intBitsToFloat(floatBitsToInt(x)),"
               " uintBitsToFloat(0x3F800000u));", "vec2", 7, X)
    assert back[:, 0].tolist() == X["x"].tolist() and back[0, 1] == 1.0


def test_integer_min_max_clamp_abs_sign() -> None:
    r = vs3(DECL, "int i = int(x * 2.0); r = ivec4(min(i, 1), max(i, ivec2(-2).x),"
            " clamp(i, -3, 3), abs(i) * sign(i));", "ivec4", 7, X)
    i = (X["x"] * 2).astype(np.int32)
    assert r.tolist() == np.stack([np.minimum(i, 1), np.maximum(i, -2), np.clip(i, -3, 3),
                                   np.abs(i) * np.sign(i)], axis=1).tolist()
    u = vs3("", "r = uvec2(min(7u, 3u), clamp(uvec2(9u), 2u, 5u).y);", "uvec2")
    assert u.dtype == np.uint32 and u[0].tolist() == [3, 5]


def test_mix_with_a_bool_selector() -> None:
    r = vs3(DECL, "r = mix(vec2(1.0, 2.0), vec2(x), bvec2(x > 0.0, true));", "vec2", 7, X)
    assert r[:, 0].tolist() == [1.0 if v <= 0 else v for v in X["x"]]
    assert r[:, 1].tolist() == X["x"].tolist()


def test_hyperbolic_functions() -> None:
    r = vs3(DECL, "r = vec4(sinh(x), cosh(x), tanh(x), asinh(x));", "vec4", 7, X)
    x = X["x"].astype(np.float64)
    np.testing.assert_allclose(r, np.stack([np.sinh(x), np.cosh(x), np.tanh(x),
                                            np.arcsinh(x)], axis=1), rtol=1e-6)


def test_pack_and_unpack() -> None:
    r = vs3("", "r = uvec3(packSnorm2x16(vec2(-1.0, 0.5)), packUnorm2x16(vec2(0.0, 1.0)),"
            " packHalf2x16(vec2(1.0, -2.0)));", "uvec3")
    assert r[0].tolist() == [(16384 << 16) | 0x8001, 0xFFFF0000, (0xC000 << 16) | 0x3C00]
    v = vs3("", "r = vec4(unpackSnorm2x16(0x7FFF8001u), unpackHalf2x16(0xC0003C00u));", "vec4")
    assert v[0].tolist() == [-1.0, 1.0, 1.0, -2.0]
    w = vs3("", "r = unpackUnorm2x16(packUnorm2x16(vec2(0.25, 0.75)));", "vec2")
    np.testing.assert_allclose(w[0], [0.25, 0.75], atol=1 / 65535)


def test_matrix_functions() -> None:
    r = vs3("", "mat3 m = mat3(2.0, 1.0, 0.0, 0.0, 3.0, 1.0, 1.0, 0.0, 4.0);"
            " mat3 t = transpose(m); mat3 inv = inverse(m); mat3 o = outerProduct(vec3(1, 2, 3),"
            " vec3(4, 5, 6)); r = vec4(determinant(m), t[0][1], (m * inv)[1][1], o[2][1]);",
            "vec4")
    m = np.array([[2.0, 1, 0], [0, 3, 1], [1, 0, 4]]).T  # rows of the GLSL columns
    np.testing.assert_allclose(r[0], [np.linalg.det(m), m.T[1, 0], 1.0, 2.0 * 6.0],
                               rtol=1e-5)


class RecordingSampler:
    """A sampler that answers each lookup with its coordinate (and records the call)."""

    supports_compare = False

    def __init__(self, size: tuple[int, ...] = (8, 4)) -> None:
        self.calls: list[dict] = []
        self._size = size

    def size(self, level: int) -> tuple[int, ...]:
        return tuple(max(1, s >> level) for s in self._size)

    def sample(self, coords: np.ndarray, **kw: object) -> np.ndarray:
        self.calls.append({"coords": np.array(coords), **kw})
        out = np.zeros((coords.shape[0], 4), F32)
        out[:, : coords.shape[1]] = coords
        out[:, 3] = 1.0
        return out


def _fs(body: str, decls: str, samplers: dict, m: int = 1) -> np.ndarray:
    src = FS_HEAD + decls + "\nout vec4 o;\nvoid main() {\n" + body + "\n}\n"
    return np.asarray(fs3(src, m, samplers=samplers)["color"])


def test_texture_lod_proj_and_grad_reach_the_sampler() -> None:
    s = RecordingSampler()
    out = _fs("o = texture(s, vec2(0.25, 0.5)) + textureLod(s, vec2(0.5), 2.0)"
              " + textureProj(s, vec3(1.0, 2.0, 4.0)) + textureGrad(s, vec2(0.0), vec2(1.0),"
              " vec2(0.0, 1.0));", "uniform sampler2D s;", {"s": [s]})
    assert out[0, :2].tolist() == [0.25 + 0.5 + 0.25, 0.5 + 0.5 + 0.5]
    assert s.calls[1]["lod"].tolist() == [2.0]
    assert s.calls[3]["ddx"].tolist() == [[1.0, 1.0]] and s.calls[3]["ddy"].tolist() == [[0, 1]]


def test_texture_size_and_texel_fetch() -> None:
    s = RecordingSampler((8, 4))
    out = _fs("ivec2 a = textureSize(s, 0); ivec2 b = textureSize(s, 1);"
              " o = vec4(vec2(a), vec2(b));", "uniform sampler2D s;", {"s": [s]})
    assert out[0].tolist() == [8, 4, 4, 2]
    fetched = _fs("o = texelFetch(s, ivec2(3, 1), 0) + texelFetch(s, ivec2(9, 0), 0);",
                  "uniform sampler2D s;", {"s": [s]})
    # the texel centre (3.5 / 8, 1.5 / 4) at level 0; (9, 0) is outside: 0
    assert fetched[0].tolist() == [3.5 / 8, 1.5 / 4, 0.0, 1.0]
    assert s.calls[-1]["lod"].tolist() == [0.0]


def test_texel_fetch_uses_the_samplers_fetch_when_it_has_one() -> None:
    class Fetching(RecordingSampler):
        def fetch(self, texels: np.ndarray, level: np.ndarray) -> np.ndarray:
            out = np.zeros((texels.shape[0], 4), F32)
            out[:, :2] = texels
            out[:, 2] = level
            return out

    out = _fs("o = vec4(texelFetchOffset(s, ivec2(3, 1), 1, ivec2(-1, 2)));",
              "uniform highp isampler2D s;", {"s": [Fetching()]})
    assert out[0].tolist() == [2, 3, 1, 0]  # an isampler: integer texels


def test_shadow_lookup_compares_against_the_reference() -> None:
    s = RecordingSampler()
    out = _fs("o = vec4(texture(s, vec3(0.5, 0.25, 0.4)), texture(s, vec3(0.5, 0.25, 0.6)),"
              " 0.0, 1.0);", "uniform highp sampler2DShadow s;", {"s": [s]})
    assert out[0, :2].tolist() == [1.0, 0.0]  # ref <= texel.r (0.5)


def test_texture_offset_shifts_by_texels() -> None:
    s = RecordingSampler((8, 4))
    _fs("o = textureOffset(s, vec2(0.5), ivec2(2, -1));", "uniform sampler2D s;", {"s": [s]})
    assert s.calls[0]["coords"].tolist() == [[0.5 + 2 / 8, 0.5 - 1 / 4]]


def test_3d_and_array_samplers_pass_three_coordinates() -> None:
    s = RecordingSampler((4, 4, 4))
    out = _fs("o = texture(a, vec3(0.1, 0.2, 3.0)) + texture(b, vec3(0.3, 0.4, 0.5));",
              "uniform highp sampler2DArray a;\nuniform highp sampler3D b;",
              {"a": [s], "b": [s]})
    np.testing.assert_allclose(out[0, :3], [0.4, 0.6, 3.5])


def test_1_00_lookup_names_are_not_3_00_built_ins() -> None:
    errors3(FS_HEAD + "uniform sampler2D s;\nout vec4 o;\n"
            "void main() { o = texture2DLod(s, vec2(0.0), 0.0); }\n", "fragment")


@pytest.mark.parametrize("call", ["texture(s, vec2(0.0), 1.0)", "dFdx(1.0)"])
def test_fragment_only_built_ins(call: str) -> None:
    assert "not available in vertex shaders" in errors3(
        HEAD + f"uniform sampler2D s;\nvoid main() {{ gl_Position = vec4({call}); }}\n")
