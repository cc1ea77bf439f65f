"""GLSL ES 1.00 types (spec section 4.1) as the checker and the code generator see them.

A ``Type`` is a basic type name (``float`` … ``samplerCube``, ``void``) or a struct, optionally
an array of one dimension (section 4.1.9: only one-dimensional arrays).  Struct types are
compared by identity of their ``StructDef`` (two structs with the same name in different scopes
are different types, section 4.1.8); everything else by name.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .types_es3 import MAT_ROWS, MATRIX_TYPES, SAMPLER_INFO, UINT_TYPES

# name -> (scalar kind, vector size or matrix columns, is matrix)
BASIC: dict[str, tuple[str, int, bool]] = {
    "float": ("float", 1, False),
    "vec2": ("float", 2, False),
    "vec3": ("float", 3, False),
    "vec4": ("float", 4, False),
    "int": ("int", 1, False),
    "ivec2": ("int", 2, False),
    "ivec3": ("int", 3, False),
    "ivec4": ("int", 4, False),
    "bool": ("bool", 1, False),
    "bvec2": ("bool", 2, False),
    "bvec3": ("bool", 3, False),
    "bvec4": ("bool", 4, False),
    "mat2": ("float", 2, True),
    "mat3": ("float", 3, True),
    "mat4": ("float", 4, True),
    "sampler2D": ("sampler", 1, False),
    "samplerCube": ("sampler", 1, False),
    "void": ("void", 0, False),
}
# the type names of GLSL ES 1.00: in a 1.00 shader every other name (uint, mat2x3, sampler3D…)
# is an ordinary identifier, a struct's name included (conformance shader-with-non-reserved-words)
BASIC_ES100 = frozenset(BASIC)
# GLSL ES 3.00 (types_es3.py): uint/uvecN and the samplers of section 4.1.7
BASIC.update(UINT_TYPES)
BASIC.update(MATRIX_TYPES)  # matCxR: (float, C columns, matrix); rows in MAT_ROWS
BASIC.update({name: ("sampler", 1, False) for name in SAMPLER_INFO if name not in BASIC})

VEC_NAME = {
    ("float", 1): "float", ("float", 2): "vec2", ("float", 3): "vec3", ("float", 4): "vec4",
    ("int", 1): "int", ("int", 2): "ivec2", ("int", 3): "ivec3", ("int", 4): "ivec4",
    ("bool", 1): "bool", ("bool", 2): "bvec2", ("bool", 3): "bvec3", ("bool", 4): "bvec4",
    ("uint", 1): "uint", ("uint", 2): "uvec2", ("uint", 3): "uvec3", ("uint", 4): "uvec4",
}  # fmt: skip

DTYPE = {"float": "float32", "int": "int32", "uint": "uint32", "bool": "bool"}


@dataclass(eq=False)
class StructDef:
    name: str  # "" for an anonymous struct
    fields: list[tuple[str, Type]] = field(default_factory=list)
    line: int = 0
    # member name -> precision (qualifier or the default in scope); the linker compares them
    precisions: dict[str, str | None] = field(default_factory=dict)

    def field_type(self, name: str) -> Type | None:
        for fname, ftype in self.fields:
            if fname == name:
                return ftype
        return None


@dataclass(frozen=True)
class Type:
    name: str  # basic type name or the struct's name
    struct: StructDef | None = None
    array: int | None = None  # array length; None for a non-array

    # -- classification -------------------------------------------------------------------
    @property
    def is_array(self) -> bool:
        return self.array is not None

    @property
    def is_struct(self) -> bool:
        return self.struct is not None and self.array is None

    @property
    def kind(self) -> str:
        """'float' | 'int' | 'uint' | 'bool' | 'sampler' | 'void' | 'struct'."""
        if self.struct is not None:
            return "struct"
        return BASIC[self.name][0]

    @property
    def size(self) -> int:
        """Components of a vector (1 for a scalar), columns of a matrix."""
        return BASIC[self.name][1] if self.struct is None else 0

    @property
    def rows(self) -> int:
        """Rows of a matrix (its columns' size: R of a matCxR), else ``size``."""
        return MAT_ROWS.get(self.name, self.size) if self.struct is None else 0

    @property
    def is_matrix(self) -> bool:
        return self.struct is None and self.array is None and BASIC[self.name][2]

    @property
    def is_vector(self) -> bool:
        return (self.struct is None and self.array is None and not BASIC[self.name][2]
                and BASIC[self.name][1] > 1)

    @property
    def is_scalar(self) -> bool:
        return (self.struct is None and self.array is None and not BASIC[self.name][2]
                and BASIC[self.name][1] == 1
                and BASIC[self.name][0] in ("float", "int", "uint", "bool"))

    @property
    def is_numeric_basic(self) -> bool:
        """Scalar, vector or matrix (no arrays, structs, samplers, void)."""
        return (self.struct is None and self.array is None
                and BASIC[self.name][0] in ("float", "int", "uint", "bool"))

    @property
    def is_sampler(self) -> bool:
        return self.struct is None and BASIC.get(self.name, ("",))[0] == "sampler"

    @property
    def is_void(self) -> bool:
        return self.name == "void" and self.struct is None

    @property
    def components(self) -> int:
        """Scalar components of one element (a matC has C*C)."""
        if self.struct is not None:
            return sum(t.components * (t.array or 1) for _, t in self.struct.fields)
        kind, size, mat = BASIC[self.name]
        return size * MAT_ROWS.get(self.name, size) if mat else size

    def element(self) -> Type:
        """The type of one element of an array type."""
        if self.array is None:
            return self
        return Type(self.name, self.struct, None)

    def with_array(self, n: int | None) -> Type:
        if n == self.array:
            return self
        return Type(self.name, self.struct, n)

    def contains(self, pred) -> bool:  # noqa: ANN001 - predicate over Type
        if pred(self.element()):
            return True
        if self.struct is not None:
            return any(t.contains(pred) for _, t in self.struct.fields)
        return False

    def contains_array(self) -> bool:
        if self.array is not None:
            return True
        if self.struct is not None:
            return any(t.contains_array() for _, t in self.struct.fields)
        return False

    def contains_sampler(self) -> bool:
        return self.contains(lambda t: t.is_sampler)

    def __str__(self) -> str:
        base = self.name if self.struct is None or self.name else "<anonymous struct>"
        return f"{base}[{self.array}]" if self.array is not None else base

    def __repr__(self) -> str:
        return f"Type({self})"


def vec_type(kind: str, size: int) -> Type:
    return Type(VEC_NAME[(kind, size)])


FLOAT = Type("float")
INT = Type("int")
BOOL = Type("bool")
VOID = Type("void")
VEC4 = Type("vec4")
UINT = Type("uint")
