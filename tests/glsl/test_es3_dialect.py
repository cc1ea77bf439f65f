"""GLSL ES 3.00 dialect selection and its lexical rules (3.00.6 sections 3.3-3.8, 4.1.3-4.1.4;
WebGL 2.0 section 4.1)."""

from __future__ import annotations

import numpy as np
import pytest
from es3_helpers import FS_HEAD, HEAD, compile3, errors3, ok3, vs3

from pywebgl.glsl import compile_shader
from pywebgl.glsl.preprocess import preprocess

VS_BODY = "in vec4 p;\nvoid main() { gl_Position = p; }\n"


def test_version_300_es_on_the_first_line_selects_es3() -> None:
    assert ok3(HEAD + VS_BODY).version == 300
    assert preprocess(HEAD + VS_BODY, "vertex", max_version=300).version == 300


def test_without_the_directive_the_shader_stays_es1() -> None:
    cs = compile3("attribute vec4 p;\nvoid main() { gl_Position = p; }\n")
    assert cs.ok and cs.version == 100


def test_webgl1_context_rejects_version_300() -> None:
    cs = compile_shader(HEAD + VS_BODY, "vertex")
    assert not cs.ok
    assert "version number 300 not supported (WebGL 1.0 accepts 100)" in cs.info_log


@pytest.mark.parametrize("prefix", ["\n", "// comment\n", "/* two\nlines */"])
def test_version_300_on_a_later_line_is_an_error(prefix: str) -> None:
    # conformance2/glsl3/misplaced-version-directive (section 3.3: "the first line")
    assert "#version 300 es must be on the first line" in errors3(prefix + HEAD + VS_BODY)


def test_a_comment_on_the_first_line_is_whitespace() -> None:
    assert ok3("/* c */ " + HEAD + VS_BODY).version == 300


def test_version_300_needs_the_es_profile() -> None:
    assert "'es' profile" in errors3("#version 300\n" + VS_BODY)


def test_version_macro_is_300() -> None:
    ok3(HEAD + "#if __VERSION__ != 300 || !defined(GL_ES)\n#error wrong\n#endif\n" + VS_BODY)


@pytest.mark.parametrize("word", ["attribute", "varying", "sampler1D", "atomic_uint",
                                  "noperspective"])
def test_reserved_words_of_3_00(word: str) -> None:
    assert "reserved word" in errors3(HEAD + f"{word} vec4 q;\n" + VS_BODY)


@pytest.mark.parametrize("word", ["switch", "uint", "layout", "flat", "centroid", "case"])
def test_3_00_keywords_are_not_identifiers(word: str) -> None:
    errors3(HEAD + f"float {word};\n" + VS_BODY)
    assert compile_shader(f"float {word}x;\n" "void main() {}\n", "vertex").ok


def test_uint_is_an_identifier_in_1_00() -> None:
    assert compile_shader("float uint;\nvoid main() { uint = 1.0; }\n", "vertex").ok


def test_1_00_outputs_and_texture_functions_are_gone() -> None:
    fs = FS_HEAD + "uniform sampler2D s;\nout vec4 o;\nvoid main() { %s }\n"
    assert "'gl_FragColor' : undeclared identifier" in errors3(
        fs % "gl_FragColor = vec4(1.0);", "fragment")
    assert "'texture2D' : no matching overloaded function" in errors3(
        fs % "o = texture2D(s, vec2(0.0));", "fragment")
    ok3(fs % "o = texture(s, vec2(0.0));", "fragment")


def test_unsigned_literals() -> None:
    r = vs3("", "r = uvec3(3u, 0xFFFFFFFFu, 017u);", "uvec3")
    assert r.dtype == np.uint32 and r[0].tolist() == [3, 0xFFFFFFFF, 15]
    assert "does not fit in 32 bits" in errors3(HEAD + "uint u = 4294967296u;\n" + VS_BODY)


def test_signed_literal_too_wide_is_an_error_in_3_00() -> None:
    assert "does not fit in 32 bits" in errors3(HEAD + "int i = 4294967296;\n" + VS_BODY)
    r = vs3("", "r = 0xFFFFFFFF;", "int")  # the bit pattern: -1
    assert r[0] == -1


def test_float_suffix_and_overflow_to_infinity() -> None:
    r = vs3("", "r = vec2(1.5f, 1.0e40);", "vec2")
    assert r[0, 0] == 1.5 and np.isinf(r[0, 1])
    assert not compile_shader("float f = 1.5f;\nvoid main() {}\n", "vertex").ok


def test_webgl2_allows_1024_character_identifiers_in_either_version() -> None:
    name = "a" * 1024
    assert compile_shader(f"float {name};\nvoid main() {{ {name} = 1.0; }}\n", "vertex",
                          max_version=300).ok
    assert not compile_shader(f"float {name}b;\nvoid main() {{}}\n", "vertex",
                              max_version=300).ok
    assert not compile_shader(f"float {'a' * 300};\nvoid main() {{}}\n", "vertex").ok


def test_an_es1_token_cache_does_not_leak_into_es3() -> None:
    # "uint" classified as an identifier by a 1.00 shader first, then as a keyword
    assert compile_shader("float uint;\nvoid main() { uint = 1.0; }\n", "vertex").ok
    errors3(HEAD + "float uint;\n" + VS_BODY)


@pytest.mark.parametrize("word", ["uint", "uvec3", "mat2x3", "mat4x2", "sampler2DArray",
                                  "isampler2D", "samplerCubeShadow"])
def test_es3_type_names_are_plain_identifiers_in_es1(word: str) -> None:
    """GLSL ES 1.00 does not reserve 3.00's type names: a struct, its field and a variable may
    be called ``uint`` (conformance glsl/misc/shader-with-non-reserved-words)."""
    vs = (f"struct {word} {{ vec4 {word}; }};\nstruct Foo {{ {word} {word}; }};\n"
          f"attribute vec4 position;\nvoid main() {{ Foo f; f.{word}.{word} = position;\n"
          f"  gl_Position = f.{word}.{word}; }}\n")
    result = compile_shader(vs, "vertex")
    assert result.ok, result.info_log
    assert not compile_shader("#version 300 es\n" + vs.replace("attribute", "in"), "vertex",
                              max_version=300).ok
