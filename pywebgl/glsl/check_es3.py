"""Semantic rules of GLSL ES 3.00 (The OpenGL ES Shading Language 3.00.6) as changes to the
1.00 checker (``check.Checker``): the shader's interface (``in``/``out`` with ``layout``,
``flat``/``smooth``/``centroid``, 4.3), unsigned and bitwise integer operators (5.9), array
constructors, array assignment and comparison, ``.length()`` (5.4.4, 5.9), ``switch`` (6.2),
loops without Appendix A's restrictions (6.3), the 3.00 built-in variables (7) and functions
(8, ``builtins_es3``), default precisions (4.5.4).

Storage mapping, so the linker and code generator need no second vocabulary: a vertex ``in``
is stored as ``attribute``, a vertex ``out`` or fragment ``in`` as ``varying``, a fragment
``out`` as ``fragout`` (one entry of ``Unit.frag_outputs_es3``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl import limits

from . import ast
from .check import RELOPS, Checker, Symbol
from .check_es3_stmts import StatementRules
from .types import BASIC, BOOL, INT, UINT, Type, vec_type
from .types_es3 import MATRIX_ALIASES, SAMPLER_INFO, mat_name

BITWISE = ("&", "|", "^")
SHIFTS = ("<<", ">>")
INTERFACE = ("attribute", "varying", "fragout", "uniform")


class CheckerES3(StatementRules, Checker):
    version = 300
    basic_types = frozenset(BASIC)

    def __init__(self, *a: Any, **kw: Any) -> None:
        self.frag_outputs: list[Symbol] = []
        self.switch_depth = 0
        super().__init__(*a, **kw)

    def builtin_lookup(self):  # noqa: ANN201 - (lookup, is_builtin) of the 3.00 table
        from .builtins_es3 import is_builtin, lookup

        return lookup, is_builtin

    # -- built-in variables (section 7) and default precisions (4.5.4) ------------------
    def _install_builtins(self) -> None:
        super()._install_builtins()
        g = self.globals_scope
        for name in ("gl_FragColor", "gl_FragData", "gl_FragDepthEXT", "gl_MaxVaryingVectors"):
            g.names.pop(name, None)
        g.precision = {"int": "highp" if self.stage == "vertex" else "mediump",
                       "sampler2D": "lowp", "samplerCube": "lowp"}
        if self.stage == "vertex":
            g.precision["float"] = "highp"
        self.frag_data_size = limits.MAX_DRAW_BUFFERS

        def var(name: str, tname: str, kind: str, prec: str | None = "highp") -> Symbol:
            s = Symbol(name, Type(tname), "builtin", 0, prec, builtin=kind, uid="b_" + name,
                       is_global=True)
            g.names[name] = s
            return s

        consts = {"gl_MaxVertexOutputVectors": limits.MAX_VARYING_VECTORS,
                  "gl_MaxFragmentInputVectors": limits.MAX_VARYING_VECTORS,
                  "gl_MaxDrawBuffers": limits.MAX_DRAW_BUFFERS,
                  "gl_MinProgramTexelOffset": -8, "gl_MaxProgramTexelOffset": 7}
        for name, value in consts.items():
            s = var(name, "int", "const", "mediump")
            s.storage = "const"
            s.const_value = np.array([value], dtype=np.int32)
        if self.stage == "vertex":
            var("gl_VertexID", "int", "in")
            var("gl_InstanceID", "int", "in")
        else:
            var("gl_FragDepth", "float", "out")

    def frag_output_count(self) -> int:
        if self.stage != "fragment":
            return 0
        return max(((s.location or 0) + (s.type.array or 1) for s in self.frag_outputs),
                   default=0)

    def precision_decl(self, d: ast.PrecisionDecl) -> None:
        if d.type_name not in ("float", "int") and d.type_name not in SAMPLER_INFO:
            self.err(d.line, d.type_name, "illegal type argument for default precision "
                     "qualifier")
            return
        self.scope.precision[d.type_name] = d.precision

    def need_precision(self, t: Type, spec: ast.TypeSpec | None, line: int) -> None:
        super().need_precision(t, spec, line)
        e = t.element()
        if e.is_sampler and (spec is None or spec.precision is None) and \
                self.scope.default_precision(e.name) is None:
            # section 4.5.4: only sampler2D and samplerCube have a default precision
            self.err(line, e.name, f"No precision specified for ({e.name})")

    def precision_of(self, t: Type, spec: ast.TypeSpec | None) -> str | None:
        if t.element().kind == "uint" and (spec is None or spec.precision is None):
            return self.scope.default_precision("int")
        return super().precision_of(t, spec)

    def resolve_type(self, spec: ast.TypeSpec) -> Type | None:
        if spec.name in MATRIX_ALIASES and spec.struct is None:
            spec.name = MATRIX_ALIASES[spec.name]
        return super().resolve_type(spec)

    def resolve_return_type(self, spec: ast.TypeSpec) -> Type | None:
        """Section 6.1 of 3.00: functions may return arrays (``float[2] f()``)."""
        t = self.resolve_type(spec)
        if t is None or spec.array_size is None:
            return t
        n = self.array_size(spec.array_size, spec.line)
        return None if n is None else t.with_array(n)

    # -- declarations (section 4.3) ----------------------------------------------------------
    def external(self, d: ast.Stmt) -> None:
        if isinstance(d, ast.InterfaceBlock):
            from .blocks_es3 import declare_block

            declare_block(self, d)
        elif isinstance(d, ast.LayoutDefault):
            if d.qualifier != "uniform":
                self.err(d.line, d.qualifier, "layout qualifier defaults apply to uniform "
                         "blocks only")
            self.block_defaults = {**getattr(self, "block_defaults", {}), **d.layout}
        else:
            super().external(d)

    def var_decl(self, d: ast.VarDecl, is_global: bool) -> None:
        size = d.type_spec.array_size
        if not d.declarators and isinstance(size, ast.IntLit) and size.value == -1:
            # ``int[];``: an unsized array type needs a declarator with an initializer
            self.err(d.line, d.type_spec.name, "implicitly sized array type without a "
                     "variable name")
            return
        super().var_decl(d, is_global)

    def decl_qualifiers_ok(self, d: ast.VarDecl, base: Type, is_global: bool) -> bool:
        q = d.qualifier
        words = d.qualifier_words
        if words:
            order = [w for w in words if w != "layout"]
            rank = {"invariant": 0, "flat": 1, "smooth": 1, "centroid": 2, "in": 3, "out": 3,
                    "uniform": 3, "const": 3}
            if [rank[w] for w in order] != sorted(rank[w] for w in order):
                self.err(d.line, order[0], "qualifiers are in the wrong order (section 4.7: "
                         "invariant, interpolation, storage, precision)")
                return False
        if q in ("in", "out", "uniform") and not is_global:
            self.err(d.line, q, f"{q} can only be declared at global scope")
            return False
        varying_in = (q == "out" and self.stage == "vertex") or (q == "in" and
                                                                   self.stage == "fragment")
        if (d.interpolation or d.centroid) and not varying_in:
            word = d.interpolation or "centroid"
            self.err(d.line, word, f"'{word}' only qualifies vertex outputs and fragment "
                     "inputs")
            return False
        if d.invariant and not (q == "out"):
            self.err(d.line, "invariant", "invariant can only qualify shader outputs")
            return False
        if d.layout is not None and not self.layout_ok(d, q):
            return False
        el = base.element()
        if q in ("in", "out"):
            if el.kind == "bool" or el.is_sampler or el.is_void:
                self.err(d.line, q, f"{'inputs' if q == 'in' else 'outputs'} cannot be of "
                         f"type '{base}'")
                return False
            if q == "in" and self.stage == "vertex" and (base.struct is not None or
                                                         base.is_array or d.declarators
                                                         and any(x.array_size is not None
                                                                 for x in d.declarators)):
                self.err(d.line, "in", "vertex shader inputs cannot be arrays or structures")
                return False
            if q == "out" and self.stage == "fragment" and (el.struct is not None or
                                                            el.is_matrix):
                self.err(d.line, "out", "fragment shader outputs cannot be structures or "
                         "matrices")
                return False
            arrayed = base.is_array or any(x.array_size is not None for x in d.declarators)
            if varying_in and (base.struct is not None and arrayed or el.struct is not None
                               and any(ft.struct is not None or ft.is_array
                                       for _, ft in el.struct.fields)):
                # sections 4.3.4 and 4.3.6: no arrays of structures, no structures holding
                # arrays or structures
                self.err(d.line, q, "vertex outputs and fragment inputs cannot be arrays of "
                         "structures or structures containing arrays or structures")
                return False
            if varying_in and (el.kind in ("int", "uint") or el.contains(
                    lambda t: t.kind in ("int", "uint"))) and d.interpolation != "flat":
                # section 4.3.4/4.3.6: integer varyings must be flat
                self.err(d.line, q, "integer vertex outputs and fragment inputs must be "
                         "qualified 'flat'")
                return False
        if not d.declarators:
            return True
        if base.is_void:
            self.err(d.line, "void", "illegal use of type 'void'")
            return False
        if base.contains_sampler() and q != "uniform":
            self.err(d.line, d.type_spec.name, "samplers must be uniform (or function "
                     "parameters)")
            return False
        return True

    def layout_ok(self, d: ast.VarDecl, q: str | None) -> bool:
        for key, value in d.layout.items():
            if key == "location":
                if not ((q == "in" and self.stage == "vertex") or
                        (q == "out" and self.stage == "fragment")):
                    self.err(d.line, "location", "layout(location) only qualifies vertex "
                             "inputs and fragment outputs")
                    return False
                if value is None:
                    self.err(d.line, "location", "layout(location) needs a value")
                    return False
            elif key in ("std140", "shared", "packed", "row_major", "column_major") and \
                    value is None and q == "uniform" and not d.declarators:
                continue
            else:
                self.err(d.line, key, "invalid layout qualifier for this declaration")
                return False
        return True

    def declare_vars(self, d: ast.VarDecl, base: Type, is_global: bool) -> None:
        spec = d.type_spec
        q = d.qualifier
        self.need_precision(base, spec, d.line)
        prec = self.precision_of(base, spec)
        type_size = None
        if spec.array_size is not None:
            type_size = self.array_size_es3(spec.array_size, d.line)
            if type_size is None:
                return
        storage = {"in": "attribute" if self.stage == "vertex" else "varying",
                   "out": "varying" if self.stage == "vertex" else "fragout"}.get(q, q)
        for decl in d.declarators:
            self.check_name(decl.name, decl.line)
            size = type_size
            if decl.array_size is not None or decl.unsized_array:
                if type_size is not None:
                    self.err(decl.line, decl.name, "arrays of arrays are not allowed")
                    continue
                size = -1 if decl.unsized_array else self.array_size(decl.array_size,
                                                                     decl.line)
                if size is None:
                    continue
            init_t = self.expr(decl.init) if decl.init is not None else None
            if size == -1:  # section 4.1.9: the size comes from the initializer
                if init_t is None or not init_t.is_array:
                    self.err(decl.line, decl.name, "implicitly sized arrays need an array "
                             "initializer")
                    continue
                size = init_t.array
            t = base.with_array(size) if size is not None else base
            if not self.size_ok(t, storage not in ("uniform",), decl.name, decl.line):
                continue
            sym = Symbol(decl.name, t, storage or ("global" if is_global else "local"),
                         decl.line, prec, uid=self.new_uid(decl.name), is_global=is_global,
                         invariant=d.invariant)
            sym.interpolation = d.interpolation or "smooth"
            sym.location = (d.layout or {}).get("location")
            decl.sym = sym
            if decl.init is not None:
                if storage in INTERFACE:
                    article = "an" if q in ("in", "out") else "a"
                    self.err(decl.line, decl.name, f"cannot initialize {article} {q}")
                    init_t = None
                elif init_t is not None and init_t != t:
                    self.err(decl.line, "=", f"cannot convert from '{init_t}' to '{t}'")
                    init_t = None
                elif init_t is not None and q == "const" and decl.init.const is None:
                    self.err(decl.line, "=", f"assigning non-constant to 'const {t}'")
                    init_t = None
                elif init_t is not None and is_global and decl.init.const is None and \
                        not self.global_init_ok(decl.init):
                    self.err(decl.line, "=", "global variable initializers must be constant "
                             "expressions")
                    init_t = None
                if init_t is not None and q == "const":
                    sym.const_value = decl.init.const
            if self.declare_declarator(decl, sym, q, init_t is not None,
                                       storage in INTERFACE) and is_global and \
                    storage == "fragout":
                self.frag_outputs.append(sym)

    def array_size_es3(self, e: ast.Expr, line: int) -> int | None:
        if isinstance(e, ast.IntLit) and e.value == -1:
            return -1
        return self.array_size(e, line)

    def array_size(self, e: ast.Expr, line: int) -> int | None:
        t = self.expr(e)
        if t == UINT and e.const is not None:  # section 4.1.9: int or uint constant
            e.const = e.const.astype(np.int32)
            e.type = INT
        return super().array_size(e, line)

    def check_frag_outputs(self) -> None:
        """Section 4.3.8.2: with several outputs every one needs a location; locations are
        below MAX_DRAW_BUFFERS and do not overlap."""
        outs = self.frag_outputs
        if len(outs) > 1 and any(s.location is None for s in outs):
            s = next(s for s in outs if s.location is None)
            self.err(s.line, s.name, "must explicitly specify all locations when using "
                     "multiple fragment outputs")
            return
        used: dict[int, str] = {}
        for s in outs:
            if s.location is None:
                s.location = 0
            for k in range(s.location, s.location + (s.type.array or 1)):
                if k >= limits.MAX_DRAW_BUFFERS:
                    self.err(s.line, s.name, f"output location {k} is not below "
                             f"MAX_DRAW_BUFFERS ({limits.MAX_DRAW_BUFFERS})")
                    return
                if k in used:
                    self.err(s.line, s.name, f"conflicting output locations with "
                             f"previously defined output '{used[k]}'")
                    return
                used[k] = s.name

    def check_attrib_locations(self) -> None:
        used: dict[int, str] = {}
        for s in self.interface:
            if s.storage != "attribute" or getattr(s, "location", None) is None:
                continue
            n = s.type.size if s.type.is_matrix else 1
            for k in range(s.location, s.location + n):
                if k >= limits.MAX_VERTEX_ATTRIBS:
                    self.err(s.line, s.name, f"attribute location {k} is not below "
                             f"MAX_VERTEX_ATTRIBS ({limits.MAX_VERTEX_ATTRIBS})")
                    return
                if k in used:
                    self.err(s.line, s.name, "conflicting attribute locations with "
                             f"'{used[k]}'")
                    return
                used[k] = s.name

    def run(self, tree: ast.TranslationUnit):  # noqa: ANN201 - Unit | None
        unit = super().run(tree)
        self.check_frag_outputs()
        self.check_attrib_locations()
        if unit is not None:
            unit.version = 300
            unit.frag_outputs_es3 = list(self.frag_outputs)
            unit.frag_outputs = self.frag_output_count()
            unit.writes_frag_depth = "gl_FragDepth" in self.builtins_used
            unit.blocks = list(self.__dict__.get("blocks", []))
        return unit

    def interface_info(self):  # noqa: ANN201 - as Checker.interface_info
        """Fragment outputs are not attributes, uniforms or varyings of the 1.00 reflection
        (``Unit.frag_outputs_es3`` has them)."""
        saved = self.interface
        self.interface = [s for s in saved if s.storage != "fragout"]
        try:
            return super().interface_info()
        finally:
            self.interface = saved

    # -- expressions (section 5) ---------------------------------------------------------------
    def _expr(self, e: ast.Expr) -> Type | None:
        if isinstance(e, ast.UIntLit):
            e.const = np.array([e.value & 0xFFFFFFFF], dtype=np.uint32)
            return UINT
        if isinstance(e, ast.Length):
            return self.length_method(e)
        if isinstance(e, ast.Comma):
            self.expr(e.left)
            rt = self.expr(e.right)
            for side in (e.left, e.right):
                if side.type is not None and self.opaque_operand(side.type):
                    self.err(e.line, ",", "sequence operator is not allowed for void, arrays "
                             "or structs containing arrays (WebGL 2.0 section 5.26)")
                    return None
            # section 4.3.3 of 3.00: a sequence is never a constant expression
            return rt
        return super()._expr(e)

    @staticmethod
    def opaque_operand(t: Type) -> bool:
        return t.is_void or t.is_array or (t.struct is not None and t.contains_array())

    def ternary_refusal(self, t: Type) -> str | None:
        if self.opaque_operand(t):
            return ("ternary operator is not allowed for void, arrays or structs containing "
                    "arrays (WebGL 2.0 section 5.26)")
        return None

    def length_method(self, e: ast.Length) -> Type | None:
        t = self.expr(e.base)
        if t is None:
            return None
        if t.is_array:
            n = t.array
        elif t.is_vector or t.is_matrix:
            n = t.size
        else:
            self.err(e.line, "length", f"'{t}' has no length() (only arrays, vectors and "
                     "matrices)")
            return None
        # section 5.9: the value is a constant expression; a base with side effects
        # (``(a = b).length()``, ``f().length()``) is still evaluated (codegen_es3.ex_Length)
        from .codegen_numpy import has_side_effects

        e.length = n
        if not has_side_effects(e.base):
            e.const = np.array([n], dtype=np.int32)
        return INT

    def binary(self, e: ast.Binary) -> Type | None:
        op = e.op
        if op not in ("%",) + BITWISE + SHIFTS and op not in RELOPS and op not in ("==", "!="):
            return super().binary(e)
        a = self.expr(e.left)
        b = self.expr(e.right)
        if a is None or b is None:
            return None
        t = self.integer_op_type(op, a, b, e.line)
        if op in ("==", "!="):
            if a != b or a.contains_sampler():
                return self.bad_operands(op, a, b, e.line)
            t = BOOL
        elif op in RELOPS:
            if a != b or not a.is_scalar or a.kind == "bool":
                return self.bad_operands(op, a, b, e.line)
            t = BOOL
        if t is not None and e.left.const is not None and e.right.const is not None:
            e.type = t
            self.fold(e)
        return t

    def arith_type(self, op: str, a: Type, b: Type, line: int) -> Type | None:
        """Section 5.10 with non-square matrices: matCxR * matKxC is matKxR, matCxR * vecC
        is vecR, vecR * matCxR is vecC; other operators need equal types (or a scalar)."""
        if op == "*" and a.is_numeric_basic and b.is_numeric_basic and a.kind == b.kind \
                == "float" and (a.is_matrix or b.is_matrix) and not (a.is_scalar or
                                                                    b.is_scalar):
            if a.is_matrix and b.is_matrix and a.size == b.rows:
                return Type(mat_name(b.size, a.rows))
            if a.is_matrix and b.is_vector and a.size == b.size:
                return vec_type("float", a.rows)
            if a.is_vector and b.is_matrix and a.size == b.rows:
                return vec_type("float", b.size)
            return self.bad_operands(op, a, b, line)
        return super().arith_type(op, a, b, line)

    def integer_op_type(self, op: str, a: Type, b: Type, line: int) -> Type | None:
        """Section 5.9: %, &, |, ^ on int/uint scalars and vectors of one signedness (a scalar
        may pair with a vector); << and >> take any signedness on the right, the result
        has the left operand's type."""
        if op in RELOPS or op in ("==", "!="):
            return None
        ints = ("int", "uint")
        if not (a.is_numeric_basic and b.is_numeric_basic and not a.is_matrix and
                not b.is_matrix and a.kind in ints and b.kind in ints):
            return self.bad_operands(op, a, b, line)
        if op in SHIFTS:
            if b.is_vector and (a.is_scalar or a.size != b.size):
                return self.bad_operands(op, a, b, line)
            return a
        if a.kind != b.kind:
            return self.bad_operands(op, a, b, line)
        if a == b or b.is_scalar:
            return a
        if a.is_scalar:
            return b
        return self.bad_operands(op, a, b, line)

    def unary(self, e: ast.Unary) -> Type | None:
        if e.op != "~":
            return super().unary(e)
        t = self.expr(e.operand)
        if t is None:
            return None
        if not (t.is_numeric_basic and not t.is_matrix and t.kind in ("int", "uint")):
            self.err(e.line, "~", f"wrong operand type - no operation '~' exists that takes "
                     f"an operand of type '{t}' (or there is no acceptable conversion)")
            return None
        if e.operand.const is not None:
            e.type = t
            self.fold(e)
        return t

    def assign(self, e: ast.Assign) -> Type | None:
        if e.op == "=":
            lt = self.expr(e.target)
            rt = self.expr(e.value)
            if lt is None or rt is None:
                self.lvalue(e.target, e.op, quiet_types=True)
                return None
            if not self.lvalue(e.target, e.op):
                return None
            if lt != rt:
                self.err(e.line, "=", f"cannot convert from '{rt}' to '{lt}'")
                return None
            if lt.contains_sampler():
                self.err(e.line, "=", "samplers cannot be assigned")
                return None
            return lt  # arrays are l-values in 3.00 (section 5.8)
        op = e.op[:-1]
        if op not in ("%",) + BITWISE + SHIFTS:
            return super().assign(e)
        lt = self.expr(e.target)
        rt = self.expr(e.value)
        if lt is None or rt is None:
            return None
        if not self.lvalue(e.target, e.op):
            return None
        t = self.integer_op_type(op, lt, rt, e.line)
        if t is not None and t != lt:
            return self.bad_operands(e.op, lt, rt, e.line)
        return t

    def lvalue(self, e: ast.Expr, op: str, quiet_types: bool = False) -> bool:
        from .codegen_numpy import lvalue_target

        root = lvalue_target(e)
        while isinstance(root, (ast.Index, ast.Field)):
            root = root.base
        if isinstance(root, ast.Ident) and isinstance(root.sym, Symbol) and \
                root.sym.storage in ("attribute", "varying") and (
                    root.sym.storage == "attribute" or self.stage == "fragment"):
            self.err(e.line, op, f"l-value required \"{root.sym.name}\" (can't modify an "
                     "input)")
            return False
        return super().lvalue(e, op, quiet_types)

    def index(self, e: ast.Index) -> Type | None:
        # section 5.7/12.30 of 3.00: any integer index expression (uint too), dynamic
        # indexing allowed everywhere except for sampler arrays (constant-index-expression)
        bt = self.expr(e.base)
        it = self.expr(e.index)
        if bt is None or it is None:
            return None
        if not (it.is_scalar and it.kind in ("int", "uint")):
            self.err(e.line, "[", "integer expression required for an index")
            return None
        if bt.is_array:
            n, rt = bt.array, bt.element()
        elif bt.is_vector:
            n, rt = bt.size, vec_type(bt.kind, 1)
        elif bt.is_matrix:  # a column: R components of a matCxR
            n, rt = bt.size, vec_type("float", bt.rows)
        else:
            self.err(e.line, "[", f"'{bt}' cannot be indexed (only arrays, vectors and "
                     "matrices can)")
            return None
        if e.index.const is not None:
            k = int(e.index.const.reshape(-1)[0])
            if it.kind == "uint":
                e.index.const = e.index.const.astype(np.int32)
            if k < 0 or k >= n:
                self.err(e.line, "[", f"array index out of range '{k}'")
                return None
        elif bt.is_array and bt.is_sampler:
            self.err(e.line, "[]", "sampler arrays can only be indexed with constant "
                     "integral expressions")
            return None
        if e.base.const is not None and e.index.const is not None:
            e.type = rt
            self.fold(e)
        return rt

    def constructor(self, e: ast.Call, sd: Any = None) -> Type | None:
        spec = e.type_spec
        if spec is not None and spec.array_size is not None:
            return self.array_constructor(e)
        if sd is None and spec is not None and spec.struct is None and spec.name not in BASIC:
            sd = self.scope.lookup_type(spec.name)
        if sd is not None:
            return self.struct_constructor(e, sd)
        return super().constructor(e, sd)

    def struct_constructor(self, e: ast.Call, sd: Any) -> Type | None:
        """Section 5.4.3: one argument per field, of exactly its type (arrays allowed in
        3.00; samplers still not)."""
        e.kind = "ctor"
        t = Type(sd.name, sd)
        e.target = t
        argt = [self.expr(a) for a in e.args]
        if any(a is None for a in argt):
            return None
        if len(argt) != len(sd.fields):
            self.err(e.line, sd.name, "Number of constructor parameters does not match the "
                     "number of structure fields")
            return None
        for (fname, ft), at in zip(sd.fields, argt, strict=True):
            if ft != at:
                self.err(e.line, sd.name, f"Structure constructor arguments do not match "
                         f"structure fields (field '{fname}' is '{ft}', got '{at}')")
                return None
        if t.contains_sampler():
            self.err(e.line, sd.name, "cannot construct a structure containing samplers")
            return None
        if all(a.const is not None for a in e.args):
            e.type = t
            self.fold(e)
        return t

    def array_constructor(self, e: ast.Call) -> Type | None:
        """Section 5.4.4: ``T[n](e0, ..., e(n-1))``, every argument exactly of type T."""
        e.kind = "ctor"
        spec = e.type_spec
        size_e = spec.array_size
        spec.array_size = None
        try:
            base = self.resolve_type(spec)
        finally:
            spec.array_size = size_e
        argt = [self.expr(a) for a in e.args]
        if base is None or any(a is None for a in argt):
            return None
        n = self.array_size_es3(size_e, e.line)
        if n is None:
            return None
        if n == -1:
            n = len(argt)
        if len(argt) != n:
            self.err(e.line, str(base), f"array constructor needs {n} arguments (got "
                     f"{len(argt)})")
            return None
        for a in argt:
            if a != base:
                self.err(e.line, str(base), f"array constructor argument of type '{a}' does "
                         f"not match the element type '{base}'")
                return None
        t = base.with_array(n)
        e.target = t
        if all(a.const is not None for a in e.args) and not t.contains_sampler():
            e.type = t
            self.fold(e)
        return t
