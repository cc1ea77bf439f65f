"""GLSL ES 3.00 types beyond 1.00 (The OpenGL ES Shading Language 3.00.6, section 4.1):
``uint``/``uvecN`` (32-bit unsigned, arithmetic wraps modulo 2**32, section 4.1.3) and the
sampler types of section 4.1.7.  ``types.BASIC`` includes them; only the 3.00 lexer makes
their names keywords, so a 1.00 shader never meets them.

Each sampler type maps to what its lookups return and the coordinate width of ``texture``:
``SAMPLER_INFO[name] = (result kind, coordinate components, dimensionality, shadow)`` with
dimensionality "2D" | "3D" | "Cube" | "2DArray".
"""

from __future__ import annotations

UINT_TYPES: dict[str, tuple[str, int, bool]] = {
    "uint": ("uint", 1, False),
    "uvec2": ("uint", 2, False),
    "uvec3": ("uint", 3, False),
    "uvec4": ("uint", 4, False),
}

SAMPLER_INFO: dict[str, tuple[str, int, str, bool]] = {
    "sampler2D": ("float", 2, "2D", False),
    "samplerCube": ("float", 3, "Cube", False),
    "sampler3D": ("float", 3, "3D", False),
    "sampler2DArray": ("float", 3, "2DArray", False),
    "sampler2DShadow": ("float", 3, "2D", True),
    "samplerCubeShadow": ("float", 4, "Cube", True),
    "sampler2DArrayShadow": ("float", 4, "2DArray", True),
    "isampler2D": ("int", 2, "2D", False),
    "isampler3D": ("int", 3, "3D", False),
    "isamplerCube": ("int", 3, "Cube", False),
    "isampler2DArray": ("int", 3, "2DArray", False),
    "usampler2D": ("uint", 2, "2D", False),
    "usampler3D": ("uint", 3, "3D", False),
    "usamplerCube": ("uint", 3, "Cube", False),
    "usampler2DArray": ("uint", 3, "2DArray", False),
}

# mat2x2 is mat2 etc. (section 4.1.6); matCxR has C columns of R rows
MATRIX_ALIASES = {"mat2x2": "mat2", "mat3x3": "mat3", "mat4x4": "mat4"}
NON_SQUARE = frozenset({"mat2x3", "mat2x4", "mat3x2", "mat3x4", "mat4x2", "mat4x3"})
MATRIX_TYPES: dict[str, tuple[str, int, bool]] = {
    name: ("float", int(name[3]), True) for name in NON_SQUARE}
MAT_ROWS = {name: int(name[5]) for name in NON_SQUARE}


def mat_name(cols: int, rows: int) -> str:
    return f"mat{cols}" if cols == rows else f"mat{cols}x{rows}"

BASIC_TYPE_KEYWORDS_ES3 = frozenset(
    "void float int bool vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 mat2 mat3 mat4 "
    "uint uvec2 uvec3 uvec4".split()
) | frozenset(SAMPLER_INFO) | frozenset(MATRIX_ALIASES) | NON_SQUARE
