"""Signature table of the GLSL ES 1.00 built-in functions (spec section 8, revision 17).

Every generic form is expanded to concrete types: ``genType`` becomes ``float``, ``vec2``,
``vec3`` and ``vec4``; the spec's mixed forms with a ``float`` scalar (``mod(genType, float)``,
``min/max(genType, float)``, ``clamp(genType, float, float)``, ``mix(genType, genType, float)``,
``step(float, genType)``, ``smoothstep(float, float, genType)``) are separate entries (for
``genType = float`` they coincide with the plain form and are listed once).

Overload resolution for built-ins is an exact match on the argument types (GLSL ES 1.00 has no
implicit conversions, section 6.1), see ``lookup``.

``BuiltinSignature.runtime`` names the function in ``pywebgl.glsl.runtime`` that implements the
entry; several entries share one runtime function (the runtime functions broadcast a scalar
argument against vector ones themselves).  Stage restrictions (section 8.7):

* ``texture2D``/``texture2DProj``/``textureCube`` with a ``bias`` argument: fragment only;
* ``texture2DLod``/``texture2DProjLod``/``textureCubeLod``: vertex only;
* ``dFdx``/``dFdy``/``fwidth``: fragment only, and only with ``#extension
  GL_OES_standard_derivatives`` enabled (OES_standard_derivatives spec);
* ``texture2DLodEXT``/``texture2DProjLodEXT``/``textureCubeLodEXT`` and the ``*GradEXT``
  forms: fragment only, with ``#extension GL_EXT_shader_texture_lod`` (its spec).

``needs_quads`` marks the entries that need screen-space derivatives of their arguments (the
derivative functions and the implicit-LOD texture lookups of fragment shaders); the compiler
folds it into ``Executable.uses_derivatives`` / ``uses_implicit_lod``.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "BUILTIN_FUNCTIONS",
    "DERIVATIVES_EXTENSION",
    "EXTENSION_FUNCTIONS",
    "TEXTURE_LOD_EXTENSION",
    "MULTI_DRAW_EXTENSION",
    "BuiltinSignature",
    "is_builtin",
    "lookup",
]

DERIVATIVES_EXTENSION = "GL_OES_standard_derivatives"
TEXTURE_LOD_EXTENSION = "GL_EXT_shader_texture_lod"
# WEBGL_multi_draw's GLSL side: the vertex shader built-in ``highp int gl_DrawID``, the index
# of the draw within a multiDraw* call (0 for every other draw); the checker declares it
# only when ``#extension GL_ANGLE_multi_draw`` enables it (check.Checker._install_builtins)
MULTI_DRAW_EXTENSION = "GL_ANGLE_multi_draw"

BOTH = frozenset({"vertex", "fragment"})
VERTEX = frozenset({"vertex"})
FRAGMENT = frozenset({"fragment"})


@dataclass(frozen=True)
class BuiltinSignature:
    name: str
    params: tuple[str, ...]  # concrete GLSL type names
    returns: str
    runtime: str  # function name in pywebgl.glsl.runtime
    stages: frozenset[str] = BOTH
    extension: str | None = None  # "GL_OES_standard_derivatives" for dFdx/dFdy/fwidth
    needs_quads: bool = False  # dFdx/dFdy/fwidth and implicit-LOD texture lookups


GEN_TYPES = ("float", "vec2", "vec3", "vec4")
VEC_TYPES = ("vec2", "vec3", "vec4")
IVEC_TYPES = ("ivec2", "ivec3", "ivec4")
BVEC_TYPES = ("bvec2", "bvec3", "bvec4")
MAT_TYPES = ("mat2", "mat3", "mat4")


def _build() -> dict[str, tuple[BuiltinSignature, ...]]:
    table: dict[str, list[BuiltinSignature]] = {}

    def add(
        name: str,
        params: tuple[str, ...],
        returns: str,
        runtime: str | None = None,
        *,
        stages: frozenset[str] = BOTH,
        extension: str | None = None,
        needs_quads: bool = False,
    ) -> None:
        sig = BuiltinSignature(
            name, params, returns, runtime or name, stages, extension, needs_quads
        )
        entries = table.setdefault(name, [])
        if any(e.params == params for e in entries):  # mixed form equal to the plain one
            return
        entries.append(sig)

    # 8.1 Angle and trigonometry functions.
    for name in ("radians", "degrees", "sin", "cos", "tan", "asin", "acos"):
        for t in GEN_TYPES:
            add(name, (t,), t)
    for t in GEN_TYPES:
        add("atan", (t, t), t, "atan2")  # atan(y, x)
        add("atan", (t,), t, "atan")  # atan(y_over_x)

    # 8.2 Exponential functions.
    for t in GEN_TYPES:
        add("pow", (t, t), t, "pow_")
    for name in ("exp", "log", "exp2", "log2", "sqrt", "inversesqrt"):
        for t in GEN_TYPES:
            add(name, (t,), t)

    # 8.3 Common functions.
    for t in GEN_TYPES:
        add("abs", (t,), t, "abs_")
        for name in ("sign", "floor", "ceil", "fract"):
            add(name, (t,), t)
    for t in GEN_TYPES:
        add("mod", (t, t), t)
        add("mod", (t, "float"), t)
        add("min", (t, t), t, "min_")
        add("min", (t, "float"), t, "min_")
        add("max", (t, t), t, "max_")
        add("max", (t, "float"), t, "max_")
        add("clamp", (t, t, t), t)
        add("clamp", (t, "float", "float"), t)
        add("mix", (t, t, t), t)
        add("mix", (t, t, "float"), t)
        add("step", (t, t), t)
        add("step", ("float", t), t)
        add("smoothstep", (t, t, t), t)
        add("smoothstep", ("float", "float", t), t)

    # 8.4 Geometric functions.
    for t in GEN_TYPES:
        add("length", (t,), "float")
        add("distance", (t, t), "float")
        add("dot", (t, t), "float")
        add("normalize", (t,), t)
        add("faceforward", (t, t, t), t)
        add("reflect", (t, t), t)
        add("refract", (t, t, "float"), t)
    add("cross", ("vec3", "vec3"), "vec3")

    # 8.5 Matrix functions.
    for m in MAT_TYPES:
        add("matrixCompMult", (m, m), m)

    # 8.6 Vector relational functions.
    for v, iv, bv in zip(VEC_TYPES, IVEC_TYPES, BVEC_TYPES, strict=True):
        for name in ("lessThan", "lessThanEqual", "greaterThan", "greaterThanEqual"):
            add(name, (v, v), bv)
            add(name, (iv, iv), bv)
        for name in ("equal", "notEqual"):
            add(name, (v, v), bv)
            add(name, (iv, iv), bv)
            add(name, (bv, bv), bv)
        add("any", (bv,), "bool", "any_")
        add("all", (bv,), "bool", "all_")
        add("not", (bv,), bv, "not_")

    # 8.7 Texture lookup functions.  Implicit-LOD forms need quads in fragment shaders.
    s2, sc = "sampler2D", "samplerCube"
    add("texture2D", (s2, "vec2"), "vec4", needs_quads=True)
    add("texture2D", (s2, "vec2", "float"), "vec4", stages=FRAGMENT, needs_quads=True)
    for c in ("vec3", "vec4"):
        add("texture2DProj", (s2, c), "vec4", needs_quads=True)
        add("texture2DProj", (s2, c, "float"), "vec4", stages=FRAGMENT, needs_quads=True)
    add("texture2DLod", (s2, "vec2", "float"), "vec4", stages=VERTEX)
    for c in ("vec3", "vec4"):
        add("texture2DProjLod", (s2, c, "float"), "vec4", stages=VERTEX)
    add("textureCube", (sc, "vec3"), "vec4", needs_quads=True)
    add("textureCube", (sc, "vec3", "float"), "vec4", stages=FRAGMENT, needs_quads=True)
    add("textureCubeLod", (sc, "vec3", "float"), "vec4", stages=VERTEX)

    # 8.8 Fragment processing functions (OES_standard_derivatives).
    for name, rt in (("dFdx", "dfdx"), ("dFdy", "dfdy"), ("fwidth", "fwidth")):
        for t in GEN_TYPES:
            add(
                name,
                (t,),
                t,
                rt,
                stages=FRAGMENT,
                extension=DERIVATIVES_EXTENSION,
                needs_quads=True,
            )

    return {name: tuple(entries) for name, entries in table.items()}


BUILTIN_FUNCTIONS: dict[str, tuple[BuiltinSignature, ...]] = _build()


def _build_extension_functions() -> dict[str, tuple[BuiltinSignature, ...]]:
    """Built-ins extensions add beyond section 8; each names its extension, which the
    shader must enable with ``#extension``."""
    s2, sc = "sampler2D", "samplerCube"
    ext, frag = TEXTURE_LOD_EXTENSION, FRAGMENT
    # EXT_shader_texture_lod: explicit LOD and explicit gradients in fragment shaders.
    entries = [
        ("texture2DLodEXT", (s2, "vec2", "float"), "texture2DLod"),
        ("texture2DProjLodEXT", (s2, "vec3", "float"), "texture2DProjLod"),
        ("texture2DProjLodEXT", (s2, "vec4", "float"), "texture2DProjLod"),
        ("textureCubeLodEXT", (sc, "vec3", "float"), "textureCubeLod"),
        ("texture2DGradEXT", (s2, "vec2", "vec2", "vec2"), "texture2DGrad"),
        ("texture2DProjGradEXT", (s2, "vec3", "vec2", "vec2"), "texture2DProjGrad"),
        ("texture2DProjGradEXT", (s2, "vec4", "vec2", "vec2"), "texture2DProjGrad"),
        ("textureCubeGradEXT", (sc, "vec3", "vec3", "vec3"), "textureCubeGrad"),
    ]
    table: dict[str, list[BuiltinSignature]] = {}
    for name, params, runtime in entries:
        sig = BuiltinSignature(name, params, "vec4", runtime, frag, ext)
        table.setdefault(name, []).append(sig)
    return {name: tuple(sigs) for name, sigs in table.items()}


EXTENSION_FUNCTIONS: dict[str, tuple[BuiltinSignature, ...]] = _build_extension_functions()

_BY_PARAMS: dict[tuple[str, tuple[str, ...]], BuiltinSignature] = {
    (s.name, s.params): s
    for table in (BUILTIN_FUNCTIONS, EXTENSION_FUNCTIONS)
    for sigs in table.values()
    for s in sigs
}


def lookup(name: str, arg_types: tuple[str, ...]) -> BuiltinSignature | None:
    """The built-in ``name`` whose parameter types equal ``arg_types`` exactly, else None.

    Stage and extension restrictions are not applied here; the caller checks
    ``sig.stages`` and ``sig.extension`` and reports its own diagnostic.
    """
    return _BY_PARAMS.get((name, tuple(arg_types)))


def is_builtin(name: str) -> bool:
    """True if ``name`` is a built-in function name (any overload, extensions' included)."""
    return name in BUILTIN_FUNCTIONS or name in EXTENSION_FUNCTIONS
