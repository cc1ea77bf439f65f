"""Abstract syntax tree of a GLSL ES 1.00 translation unit (grammar of spec section 9).

The parser builds these nodes with almost no checks; ``check.py`` annotates them in place:
every expression gets ``type`` (a ``types.Type``, or None after an error) and ``const`` (its
folded value when it is a constant expression, section 4.3.3 / 5.10), identifiers get ``sym``,
calls get ``kind``/``target``.  ``codegen_numpy.py`` reads the annotated tree.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

# ---------------------------------------------------------------------------------- types --


@dataclass
class TypeSpec:
    """A type as written: ``highp vec3``, ``Light``, ``struct S { ... }``, with array size."""

    name: str  # basic type name or struct name ("" for an anonymous struct)
    line: int
    precision: str | None = None
    struct: StructSpec | None = None  # set when the struct is defined right here
    array_size: Expr | None = None  # ``float[3] x`` is not ES 1.00; kept for ``T x[3]``
    resolved: Any = None  # types.Type, set by the checker


@dataclass
class StructSpec:
    name: str
    line: int
    fields: list[tuple[TypeSpec, list[tuple[str, Expr | None, int]]]] = field(default_factory=list)
    resolved: Any = None  # types.StructDef


# ---------------------------------------------------------------------------- expressions --


@dataclass
class Expr:
    line: int

    def __post_init__(self) -> None:
        self.type: Any = None
        self.const: Any = None


@dataclass
class IntLit(Expr):
    value: int = 0


@dataclass
class UIntLit(IntLit):
    """GLSL ES 3.00 ``12u`` (value 0 .. 2**32-1)."""


@dataclass
class Length(Expr):
    """GLSL ES 3.00 ``a.length()`` (section 5.9: arrays; vectors and matrices too)."""

    base: Expr = None  # type: ignore[assignment]


@dataclass
class FloatLit(Expr):
    value: float = 0.0


@dataclass
class BoolLit(Expr):
    value: bool = False


@dataclass
class Ident(Expr):
    name: str = ""

    def __post_init__(self) -> None:
        super().__post_init__()
        self.sym: Any = None


@dataclass
class Binary(Expr):
    op: str = ""
    left: Expr = None  # type: ignore[assignment]
    right: Expr = None  # type: ignore[assignment]


@dataclass
class Unary(Expr):
    op: str = ""  # '-', '+', '!', '~', '++' (prefix), '--' (prefix)
    operand: Expr = None  # type: ignore[assignment]


@dataclass
class Postfix(Expr):
    op: str = ""  # '++' | '--'
    operand: Expr = None  # type: ignore[assignment]


@dataclass
class Assign(Expr):
    op: str = "="  # '=', '+=', '-=', '*=', '/=', ...
    target: Expr = None  # type: ignore[assignment]
    value: Expr = None  # type: ignore[assignment]


@dataclass
class Ternary(Expr):
    cond: Expr = None  # type: ignore[assignment]
    then: Expr = None  # type: ignore[assignment]
    other: Expr = None  # type: ignore[assignment]


@dataclass
class Call(Expr):
    name: str = ""
    args: list[Expr] = field(default_factory=list)
    type_spec: TypeSpec | None = None  # constructor of a basic type keyword or struct name

    def __post_init__(self) -> None:
        super().__post_init__()
        self.kind: str = ""  # 'ctor' | 'builtin' | 'user'
        self.target: Any = None  # BuiltinSignature | check.Function | types.Type


@dataclass
class Index(Expr):
    base: Expr = None  # type: ignore[assignment]
    index: Expr = None  # type: ignore[assignment]


@dataclass
class Field(Expr):
    base: Expr = None  # type: ignore[assignment]
    name: str = ""

    def __post_init__(self) -> None:
        super().__post_init__()
        self.swizzle: tuple[int, ...] | None = None  # component indices for a swizzle


@dataclass
class Comma(Expr):
    left: Expr = None  # type: ignore[assignment]
    right: Expr = None  # type: ignore[assignment]


# ----------------------------------------------------------------------------- statements --


@dataclass
class Stmt:
    line: int


@dataclass
class Declarator:
    name: str
    line: int
    array_size: Expr | None = None
    init: Expr | None = None
    sym: Any = None  # check.Symbol
    unsized_array: bool = False  # ``float a[];`` (an error in ES 1.00)


@dataclass
class VarDecl(Stmt):
    """``[invariant] [qualifier] [precision] type declarator, ...;`` (also global)."""

    qualifier: str | None  # 'const' | 'attribute' | 'uniform' | 'varying' | None
    type_spec: TypeSpec
    declarators: list[Declarator]
    invariant: bool = False
    # GLSL ES 3.00 (qualifier also 'in' | 'out'): layout(...) ids (value or None),
    # 'flat' | 'smooth' | None, centroid, and the qualifier words in source order
    layout: dict[str, int | None] | None = None
    interpolation: str | None = None
    centroid: bool = False
    qualifier_words: tuple[str, ...] = ()


@dataclass
class InterfaceBlock(Stmt):
    """GLSL ES 3.00 section 4.3.7: ``layout(std140) uniform Name { members } inst[N];``."""

    qualifier: str  # 'uniform' ('in'/'out' blocks are errors in ES 3.00)
    block_name: str
    members: list[VarDecl]
    instance: str | None = None
    array_size: Expr | None = None
    layout: dict[str, int | None] | None = None
    resolved: Any = None  # layout_es3.BlockLayout, set by the checker


@dataclass
class LayoutDefault(Stmt):
    """``layout(std140, row_major) uniform;`` (section 4.3.8.3: defaults for later blocks)."""

    qualifier: str
    layout: dict[str, int | None]


@dataclass
class Switch(Stmt):
    """GLSL ES 3.00 section 6.2; the body's statements include ``Case`` labels."""

    selector: Expr
    body: Block


@dataclass
class Case(Stmt):
    value: Expr | None  # None: ``default:``


@dataclass
class PrecisionDecl(Stmt):
    precision: str
    type_name: str


@dataclass
class InvariantDecl(Stmt):
    names: list[tuple[str, int]]


@dataclass
class StructDecl(Stmt):
    """A struct definition with no declarators: ``struct S { ... };``."""

    type_spec: TypeSpec


@dataclass
class Block(Stmt):
    stmts: list[Stmt]
    scoped: bool = True


@dataclass
class ExprStmt(Stmt):
    expr: Expr


@dataclass
class EmptyStmt(Stmt):
    pass


@dataclass
class If(Stmt):
    cond: Expr
    then: Stmt
    other: Stmt | None = None


@dataclass
class For(Stmt):
    init: Stmt | None
    cond: Expr | None
    cond_decl: VarDecl | None  # ``for (...; bool b = e; ...)``
    step: Expr | None
    body: Stmt

    def __post_init__(self) -> None:
        self.plan: Any = None  # check.LoopPlan for an Appendix A loop


@dataclass
class While(Stmt):
    cond: Expr | None
    cond_decl: VarDecl | None
    body: Stmt


@dataclass
class DoWhile(Stmt):
    body: Stmt
    cond: Expr


@dataclass
class Jump(Stmt):
    kind: str  # 'break' | 'continue' | 'return' | 'discard'
    value: Expr | None = None


# ------------------------------------------------------------------------------ functions --


@dataclass
class Param:
    qualifier: str  # 'in' | 'out' | 'inout'
    const: bool
    type_spec: TypeSpec
    name: str | None
    line: int
    array_size: Expr | None = None
    sym: Any = None


@dataclass
class FunctionDecl(Stmt):
    return_spec: TypeSpec
    name: str
    params: list[Param]
    body: Block | None  # None for a prototype

    def __post_init__(self) -> None:
        self.func: Any = None  # check.Function


@dataclass
class TranslationUnit:
    decls: list[Stmt]
    line_strings: dict[int, int] = field(default_factory=dict)
