"""GLSL ES 3.00 lexical rules that differ from 1.00 (The OpenGL ES Shading Language 3.00.6,
section 3): the keyword and reserved-word lists of section 3.8 and unsigned integer literals
(section 4.1.3: a ``u``/``U`` suffix on a decimal, octal or hexadecimal constant).

``lexer.classify`` consults ``KEYWORDS_ES3``/``RESERVED_ES3`` when the preprocessor selected
``#version 300 es``; everything else (pp-numbers, operators, the character set) is shared.
"""

from __future__ import annotations

# WebGL 2.0 section 4.1 ("Maximum Length of Identifiers"): 1024 characters (1.00: 256)
MAX_IDENTIFIER_LENGTH_ES3 = 1024

# Section 3.8: keywords (``true``/``false`` still become BOOL_CONSTANT tokens).
KEYWORDS_ES3: frozenset[str] = frozenset(
    """
    const uniform layout centroid flat smooth break continue do for while switch case default
    if else in out inout float int void bool true false invariant discard return
    mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4
    vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 uint uvec2 uvec3 uvec4
    lowp mediump highp precision sampler2D sampler3D samplerCube sampler2DShadow
    samplerCubeShadow sampler2DArray sampler2DArrayShadow isampler2D isampler3D isamplerCube
    isampler2DArray usampler2D usampler3D usamplerCube usampler2DArray struct
    """.split()
)

# Section 3.8: "The following are the keywords reserved for future use. Using them will
# result in an error" -- 1.00's ``attribute`` and ``varying`` among them.
RESERVED_ES3: frozenset[str] = frozenset(
    """
    attribute varying coherent volatile restrict readonly writeonly resource atomic_uint
    noperspective patch sample subroutine common partition active asm class union enum
    typedef template this goto inline noinline public static extern external interface
    long short double half fixed unsigned superp input output hvec2 hvec3 hvec4 dvec2 dvec3
    dvec4 fvec2 fvec3 fvec4 sampler3DRect filter image1D image2D image3D imageCube iimage1D
    iimage2D iimage3D iimageCube uimage1D uimage2D uimage3D uimageCube image1DArray
    image2DArray iimage1DArray iimage2DArray uimage1DArray uimage2DArray imageBuffer
    iimageBuffer uimageBuffer sampler1D sampler1DShadow sampler1DArray sampler1DArrayShadow
    isampler1D isampler1DArray usampler1D usampler1DArray sampler2DRect sampler2DRectShadow
    isampler2DRect usampler2DRect samplerBuffer isamplerBuffer usamplerBuffer sampler2DMS
    isampler2DMS usampler2DMS sampler2DMSArray isampler2DMSArray usampler2DMSArray trait
    sizeof cast namespace using image1DShadow image2DShadow image1DArrayShadow
    image2DArrayShadow
    """.split()
) | {"samplerExternalOES"}


def unsigned_literal(text: str) -> str | None:
    """The digits of an unsigned integer literal (``12u`` -> ``12``), or None."""
    if len(text) > 1 and text[-1] in "uU" and not text[:-1].lower().endswith("e"):
        body = text[:-1]
        if body and (body[0].isdigit()) and "." not in body:
            return body
    return None
