"""Signature table of the GLSL ES 3.00 built-in functions (The OpenGL ES Shading Language
3.00.6, section 8), expanded to concrete types as ``builtins.py`` does for 1.00.

3.00 keeps 1.00's math (8.1-8.6) minus the 1.00 texture functions (``texture2D`` & co. are
gone: section 8.8 has ``texture``, ``textureLod``, ``texelFetch`` ... overloaded on the
sampler type), makes ``dFdx``/``dFdy``/``fwidth`` core (fragment only), and adds integer
forms, trunc/round/roundEven/modf/isnan/isinf, the hyperbolic functions, bit casts,
pack/unpack, outerProduct/transpose/determinant/inverse.  ``runtime`` names a function of
``runtime_es3`` when it has one, else of ``runtime``.
"""

from __future__ import annotations

from .builtins import BUILTIN_FUNCTIONS, FRAGMENT, GEN_TYPES, BuiltinSignature
from .types_es3 import SAMPLER_INFO, mat_name

GEN_I = ("int", "ivec2", "ivec3", "ivec4")
GEN_U = ("uint", "uvec2", "uvec3", "uvec4")
GEN_B = ("bool", "bvec2", "bvec3", "bvec4")
SQUARE = ("mat2", "mat3", "mat4")
_V = {"float": ("float", "vec2", "vec3", "vec4"), "int": GEN_I, "uint": GEN_U}
_G4 = {"float": "vec4", "int": "ivec4", "uint": "uvec4"}
_1_00_ONLY = ("texture2D", "texture2DProj", "texture2DLod", "texture2DProjLod", "textureCube",
              "textureCubeLod", "dFdx", "dFdy", "fwidth")


def _build() -> dict[str, tuple[BuiltinSignature, ...]]:
    table: dict[str, list[BuiltinSignature]] = {}
    for name, sigs in BUILTIN_FUNCTIONS.items():
        if name not in _1_00_ONLY:
            table[name] = list(sigs)

    def add(name: str, params: tuple[str, ...], returns: str, runtime: str | None = None,
            stages: frozenset[str] | None = None, needs_quads: bool = False) -> None:
        entries = table.setdefault(name, [])
        if any(e.params == params for e in entries):
            return
        kw = {"stages": stages} if stages is not None else {}
        entries.append(BuiltinSignature(name, params, returns, runtime or name,
                                        needs_quads=needs_quads, **kw))

    # 8.3 common functions: integer forms and the 3.00 additions
    for ti in GEN_I:
        add("abs", (ti,), ti, "iabs")
        add("sign", (ti,), ti, "isign")
    for gen, scalar in ((GEN_I, "int"), (GEN_U, "uint")):
        for t in gen:
            for name, rt in (("min", "imin"), ("max", "imax")):
                add(name, (t, t), t, rt)
                add(name, (t, scalar), t, rt)
            add("clamp", (t, t, t), t, "iclamp")
            add("clamp", (t, scalar, scalar), t, "iclamp")
    for t, b in zip(GEN_TYPES, GEN_B, strict=True):
        add("mix", (t, t, b), t, "bmix")
        for name in ("trunc", "round", "roundEven"):
            add(name, (t,), t)
        add("modf", (t, t), t)  # the second parameter is ``out`` (codegen_es3.modf_call)
        add("isnan", (t,), b)
        add("isinf", (t,), b)
    for t, ti, tu in zip(GEN_TYPES, GEN_I, GEN_U, strict=True):
        add("floatBitsToInt", (t,), ti)
        add("floatBitsToUint", (t,), tu)
        add("intBitsToFloat", (ti,), t)
        add("uintBitsToFloat", (tu,), t)
    # 8.1 hyperbolic functions
    for name in ("sinh", "cosh", "tanh", "asinh", "acosh", "atanh"):
        for t in GEN_TYPES:
            add(name, (t,), t)
    # 8.4 packing
    for kind in ("Snorm", "Unorm", "Half"):
        add(f"pack{kind}2x16", ("vec2",), "uint")
        add(f"unpack{kind}2x16", ("uint",), "vec2")
    # 8.6 matrix functions; outerProduct(vecR c, vecC r) is matCxR
    for m in SQUARE:
        add("determinant", (m,), "float")
        add("inverse", (m,), m)
    for c in (2, 3, 4):
        for r in (2, 3, 4):
            m, mt = mat_name(c, r), mat_name(r, c)
            add("outerProduct", (f"vec{r}", f"vec{c}"), m)
            add("transpose", (m,), mt)
            add("matrixCompMult", (m, m), m)
    # 8.7 vector relational functions for uvec
    for u in GEN_U[1:]:
        b = "bvec" + u[-1]
        for name in ("lessThan", "lessThanEqual", "greaterThan", "greaterThanEqual", "equal",
                     "notEqual"):
            add(name, (u, u), b)
    # 8.9 fragment processing functions: core in 3.00
    for name, rt in (("dFdx", "dfdx"), ("dFdy", "dfdy"), ("fwidth", "fwidth")):
        for t in GEN_TYPES:
            add(name, (t,), t, rt, stages=FRAGMENT, needs_quads=True)
    _textures(add)
    return {name: tuple(entries) for name, entries in table.items()}


def _textures(add) -> None:  # noqa: ANN001 - the table's add()
    """Section 8.8 for every sampler type (``SAMPLER_INFO``): texture, textureProj,
    textureLod, textureOffset, texelFetch, texelFetchOffset, textureSize, textureGrad and
    their combinations."""
    for s, (kind, width, dim, shadow) in SAMPLER_INFO.items():
        ret = "float" if shadow else _G4[kind]
        coord = "vec" + str(width)
        size_t = "ivec2" if dim in ("2D", "Cube") else "ivec3"
        add("textureSize", (s, "int"), size_t, "textureSize")
        add("texture", (s, coord), ret, "texture", needs_quads=True)
        if not (dim == "Cube" and shadow) and not (dim == "2DArray" and shadow):
            add("texture", (s, coord, "float"), ret, "texture", stages=FRAGMENT,
                needs_quads=True)
        if not (shadow and dim in ("Cube", "2DArray")):
            add("textureLod", (s, coord, "float"), ret, "textureLod")
        if dim in ("2D", "3D") and not shadow:
            projs = ("vec3", "vec4") if dim == "2D" else ("vec4",)
        elif dim == "2D" and shadow:
            projs = ("vec4",)
        else:
            projs = ()
        for p in projs:
            add("textureProj", (s, p), ret, "textureProj", needs_quads=True)
            add("textureProj", (s, p, "float"), ret, "textureProj", stages=FRAGMENT,
                needs_quads=True)
            add("textureProjLod", (s, p, "float"), ret, "textureProjLod")
        grad = "vec3" if dim in ("3D", "Cube") else "vec2"
        add("textureGrad", (s, coord, grad, grad), ret, "textureGrad")
        if dim != "Cube":
            off = "ivec3" if dim == "3D" else "ivec2"
            if not (shadow and dim == "2DArray"):  # (section 8.8 has no such overload)
                add("textureOffset", (s, coord, off), ret, "textureOffset", needs_quads=True)
                add("textureOffset", (s, coord, off, "float"), ret, "textureOffset",
                    stages=FRAGMENT, needs_quads=True)
            add("textureGradOffset", (s, coord, grad, grad, off), ret, "textureGradOffset")
            if not (shadow and dim == "2DArray"):
                add("textureLodOffset", (s, coord, "float", off), ret, "textureLodOffset")
            if not shadow:
                fetch = "ivec2" if dim == "2D" else "ivec3"
                add("texelFetch", (s, fetch, "int"), ret, "texelFetch")
                add("texelFetchOffset", (s, fetch, "int", off), ret, "texelFetchOffset")
            for p in projs:
                add("textureProjOffset", (s, p, off), ret, "textureProjOffset",
                    needs_quads=True)
                add("textureProjLodOffset", (s, p, "float", off), ret,
                    "textureProjLodOffset")


BUILTIN_FUNCTIONS_ES3: dict[str, tuple[BuiltinSignature, ...]] = _build()
_BY_PARAMS = {(s.name, s.params): s for sigs in BUILTIN_FUNCTIONS_ES3.values() for s in sigs}


def lookup(name: str, arg_types: tuple[str, ...]) -> BuiltinSignature | None:
    """The 3.00 built-in ``name`` whose parameter types equal ``arg_types`` exactly."""
    return _BY_PARAMS.get((name, tuple(arg_types)))


def is_builtin(name: str) -> bool:
    return name in BUILTIN_FUNCTIONS_ES3
