"""Back end: checked fragment shader -> scalar Python source for Numba (``@njit(cache=True)``).

The second generator beside ``codegen_numpy``, which stays the definition and the oracle:
every lane computed here equals the NumPy lane bit for bit (``tests/glsl/test_compiled_
backend.py``).  Layout of the generated module (written to a real file, ``backend.py``):

* **Segments**: njit functions ``seg0, seg1, ...``, each one loop ``for i in range(m)`` over
  the fragment lanes, running the shader's statements on scalar locals (a vecN is N float32
  locals ``v_<uid>_<c>``, a matC C*C in column-major order).  Uniforms and constants are loaded
  once before the loop.
* **Split points**: built-ins with no exact scalar form (``sin``, ``pow``, ``exp2`` ...:
  NumPy's float32 loops are SIMD approximations; texture lookups, whose level of detail needs
  the 2x2 quad; ``dFdx``/``dFdy``/``fwidth``) end a segment: the segment writes their arguments
  for all lanes into arrays, the plain-Python driver calls ``runtime.py`` on those arrays (the
  same function the NumPy kernel calls, so the same values), and the next segment reads the
  results.  Locals that live across segments are kept in per-kind state arrays (one row per
  component).  Arguments are evaluated for every lane, as the NumPy kernel evaluates them for
  every lane under a mask, so inactive lanes of a quad give the same derivatives.
* **Control flow** inside a segment is native Python (per-lane semantics are GLSL's); an
  ``if`` whose arms contain a split point runs its arms under mask variables (the chunk guard
  ``if m1 and m2:``).  ``discard`` clears ``v_kept`` and ``v_alive``; every statement after
  one that may discard or return is guarded by ``v_alive``.  Appendix A loops run natively
  over their index table (computed here, at most ``MAX_LOOP_TRIPS`` iterations).

Arrays and structs are flattened into their components (elements, then fields in order);
dynamic indices (Appendix A: loop indices) select among them.  What is not covered makes
``generate`` raise ``Decline`` with a reason, and the program's fragment stage stays on
NumPy: matrix products (NumPy's matmul is BLAS, whose rounding cannot be reproduced),
4-component reductions (``scalar_builtins``), gl_FragData, gl_FragDepthEXT, gl_DepthRange,
samplers inside structs or indexed dynamically, split points inside loops, functions, nested
control flow or expressions with side effects, loops longer than ``MAX_LOOP_TRIPS``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import ast, scalar_builtins
from .codegen_numpy import has_side_effects, jumps_in
from .lane_shape import LaneShapes
from .types import Type

F32 = np.float32
MAX_LOOP_TRIPS = 1024  # per loop, and the product over nested loops
MAX_NESTING = 40  # Python indentation stays far below its limit
SPLIT_BUILTINS = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "pow_", "exp", "log",
                  "exp2", "log2", "dfdx", "dfdy", "fwidth"}
_KINDS = {"float": "f", "int": "i", "bool": "b"}
_ZERO = {"f": "np.float32(0.0)", "i": "np.int32(0)", "b": "False"}
_NJIT = "@njit(cache=True, nogil=True, error_model='numpy', boundscheck=False)"


class Decline(Exception):  # noqa: N818 - a verdict, not an error
    """The program uses something this generator does not cover (message: what)."""


@dataclass
class Segment:
    lines: list[str] = field(default_factory=list)
    tail: list[str] = field(default_factory=list)  # unguarded split arguments, all lanes
    allocs: list[str] = field(default_factory=list)  # driver lines before the segment runs
    after: list[str] = field(default_factory=list)  # driver lines after it (the split call)


@dataclass
class ScalarProgram:
    """A generated fragment program: module ``source`` (its driver is ``run``) and the
    constant tables passed to it."""

    source: str
    segments: int
    splits: int
    kf: np.ndarray  # float32 constants (exact bits)
    ki: np.ndarray  # int32 constants
    loop_tables: dict[str, np.ndarray]
    inputs: frozenset[str] = frozenset()  # of VY, FC, FF, PC: the lane inputs it reads


def _type_kind(t: Type) -> str:
    """The scalar kind of a basic type's components ('f', 'i', 'b')."""
    kind = _KINDS.get(t.kind) if t.struct is None and t.array is None else None
    if kind is None:
        raise Decline("structs and arrays in this position")
    return kind


def comp_kinds(t: Type) -> list[str]:
    """The kinds of a value's scalar components in layout order: array elements, struct
    fields in declaration order, matrix columns (``codegen_numpy``'s flattening)."""
    if t.array is not None:
        return comp_kinds(t.element()) * t.array
    if t.struct is not None:
        out: list[str] = []
        for _, ft in t.struct.fields:
            out += comp_kinds(ft)
        return out
    kind = _KINDS.get(t.kind)
    if kind is None:
        raise Decline("samplers in structs or arrays")
    return [kind] * (t.size * t.size if t.is_matrix else t.size)


def _width(t: Type) -> int:
    return len(comp_kinds(t))


def field_span(t: Type, name: str) -> tuple[int, int, Type]:
    """(first component, width, type) of struct field ``name``."""
    off = 0
    for f, ft in t.struct.fields:
        w = _width(ft)
        if f == name:
            return off, w, ft
        off += w
    raise Decline(f"field {name}")  # pragma: no cover - the checker resolves fields


def element_shape(t: Type) -> tuple[int, int]:
    """(elements, components per element) of what ``t[i]`` indexes."""
    if t.array is not None:
        return t.array, _width(t.element())
    if t.is_matrix:
        return t.size, t.size
    return t.size, 1


class Gen:
    def __init__(self, unit: Any) -> None:
        self.unit = unit
        self.segs: list[Segment] = [Segment()]
        self.ntmp = 0
        self.kf: dict[int, int] = {}  # float32 bits -> index in KF
        self.ki: dict[int, int] = {}
        self.kinds: dict[str, str] = {}  # variable component name -> kind
        self.uniforms: dict[str, tuple[str, Type]] = {}  # uid -> (argument name, type)
        self.samplers: dict[str, tuple[str, Type]] = {}
        self.split_of: dict[int, tuple[str, int, str]] = {}  # id(call) -> (R name, width, kind)
        self.nsplit = 0
        self.guard: list[str] = []
        self.ind = 2
        self.loops = 0
        self.trips = 1
        self.memo: dict = {"_discarding": True}
        self.jumpy = bool(unit.may_discard) or self._returns(unit.main.decl.body)
        self.chunk_open = False
        self.funcs: list[tuple[str, list[str]]] = []  # (return flag, result names) expanded
        self.shapes = LaneShapes(unit)
        self.open_chunk()

    # -- emission ---------------------------------------------------------------------------
    @staticmethod
    def _returns(body: ast.Stmt) -> bool:
        return "return" in jumps_in(body, {"_discarding": False})

    def emit(self, line: str) -> None:
        if self.ind - 2 > MAX_NESTING:
            raise Decline("control flow nested too deeply")
        self.segs[-1].lines.append("    " * self.ind + line)

    def tmp(self, expr: str) -> str:
        self.ntmp += 1
        name = f"t{self.ntmp}"
        self.emit(f"{name} = {expr}")
        return name

    def cf(self, v: Any) -> str:
        bits = int(np.asarray(v, dtype=F32).view(np.uint32))
        k = self.kf.setdefault(bits, len(self.kf))
        return f"kf_{k}"

    def ci(self, v: Any) -> str:
        k = self.ki.setdefault(int(np.int32(v)), len(self.ki))
        return f"ki_{k}"

    def const_comps(self, value: Any, t: Type) -> list[str]:
        if isinstance(value, dict):  # a struct (or array of structs: fields carry the axis)
            if t.array is not None:
                return [c for k in range(t.array) for c in self.const_comps(
                    {f: np.asarray(v)[:, k] for f, v in value.items()}, t.element())]
            return [c for f, ft in t.struct.fields for c in self.const_comps(value[f], ft)]
        flat = np.asarray(value).reshape(-1)
        kinds = comp_kinds(t)
        if len(flat) != len(kinds):
            raise Decline("this constant")
        out = []
        for x, kind in zip(flat, kinds, strict=True):
            if kind == "f":
                out.append(self.cf(x))
            elif kind == "i":
                out.append(self.ci(x))
            else:
                out.append("True" if bool(x) else "False")
        return out

    def var(self, uid: str, t: Type) -> list[str]:
        kinds = comp_kinds(t)
        names = [f"v_{uid}_{c}" for c in range(len(kinds))]
        for n, kind in zip(names, kinds, strict=True):
            self.kinds[n] = kind
        return names

    def flag(self, name: str) -> str:
        self.kinds[name] = "b"
        return name

    def open_chunk(self) -> None:
        self.ind = 2
        if self.guard:
            self.emit("if " + " and ".join(self.guard) + ":")
            self.ind = 3
        self.chunk_open = True

    def close_chunk(self) -> None:
        if self.chunk_open and self.guard:
            self.ind = 3
            self.emit("pass")
        self.chunk_open = False
        self.ind = 2

    def set_guard(self, guard: list[str]) -> None:
        self.close_chunk()
        self.guard = guard
        self.open_chunk()

    # -- split points -----------------------------------------------------------------------
    def splits_in(self, e: ast.Expr | None, out: list[ast.Call]) -> list[ast.Call]:
        """Split calls of an expression, innermost first (evaluation order)."""
        if e is None or e.const is not None:
            return out
        if isinstance(e, ast.Call):
            for a in e.args:
                self.splits_in(a, out)
            if e.kind == "builtin" and self.is_split(e):
                out.append(e)
            return out
        for attr in ("left", "right", "cond", "then", "other", "base", "index", "operand",
                     "target", "value"):
            sub = getattr(e, attr, None)
            if isinstance(sub, ast.Expr):
                self.splits_in(sub, out)
        return out

    @staticmethod
    def is_split(e: ast.Call) -> bool:
        rt = e.target.runtime
        return rt in SPLIT_BUILTINS or rt.startswith("texture")

    def hoist(self, exprs: list[ast.Expr | None], root_assign: ast.Expr | None = None) -> None:
        """Evaluate the split calls of a statement's expressions before the statement."""
        calls: list[ast.Call] = []
        for e in exprs:
            self.splits_in(e, calls)
        if not calls:
            return
        if self.loops or self.funcs:
            raise Decline("a built-in without a scalar form inside a loop or function")
        for e in exprs:
            if e is None:
                continue
            inner = e.value if (e is root_assign and isinstance(e, ast.Assign)) else e
            if has_side_effects(inner) or (isinstance(e, ast.Assign) and e is not root_assign):
                raise Decline("a built-in without a scalar form in an expression with side "
                              "effects")
        for c in calls:
            self.split(c)

    def split(self, e: ast.Call) -> None:
        sig = e.target
        rt = sig.runtime
        k = self.nsplit
        self.nsplit += 1
        self.close_chunk()
        seg = self.segs[-1]
        # the arguments, for every lane (unguarded), written to A<k>_<j>
        saved = self.ind
        self.ind = 2
        start = len(seg.lines)
        names: list[str] = []
        driver: list[str] = []
        # the NumPy kernel treats a lane-1 coordinate / derivative argument specially
        # (lane_shape.py): pass one lane where it had one, decline where it cannot be known
        quad_arg = next((a for a in e.args if not a.type.is_sampler), None) \
            if (sig.needs_quads or rt in ("dfdx", "dfdy", "fwidth")) else None
        lane = self.shapes.shape(quad_arg) if quad_arg is not None else "varying"
        if lane is None:
            raise Decline(f"{sig.name} of a value whose lane shape in the NumPy kernel "
                          "depends on the control flow")
        for j, a in enumerate(e.args):
            if a.type.is_sampler:
                names.append(self.sampler_ref(a))
                continue
            comps = self.ex(a)
            an = f"A{k}_{j}"
            dt = {"f": "np.float32", "i": "np.int32", "b": "np.bool_"}[_type_kind(a.type)]
            shape = "m" if len(comps) == 1 else f"(m, {len(comps)})"
            driver.append(f"{an} = np.empty({shape}, {dt})")
            for c, v in enumerate(comps):
                self.emit(f"{an}[i] = {v}" if len(comps) == 1 else f"{an}[i, {c}] = {v}")
            # one lane where the NumPy kernel had one (the values of all lanes are equal)
            names.append(f"{an}[:1]" if a is quad_arg and lane == "uniform" else an)
        seg.tail += seg.lines[start:]
        del seg.lines[start:]
        self.ind = saved
        if rt.startswith("texture"):
            width = 4
            kw = ", quads=Q" if sig.needs_quads else ""
            call = f"_rt.{rt}({', '.join(names)}{kw})"
        else:
            width = _width(e.type)
            call = f"_rt.{rt}({', '.join(names)})"
        r = f"R{k}"
        seg.allocs += driver
        seg.after.append(f"{r} = _lanes({call}, m, {width})")
        self.split_of[id(e)] = (r, width, _type_kind(e.type))
        self.segs.append(Segment())
        self.open_chunk()

    def sampler_ref(self, a: ast.Expr) -> str:
        if isinstance(a, ast.Ident) and a.sym.storage == "uniform":
            return self.sampler_arg(a.sym)
        if isinstance(a, ast.Index) and isinstance(a.base, ast.Ident) and \
                a.index.const is not None and a.base.sym.storage == "uniform":
            k = int(np.asarray(a.index.const).reshape(-1)[0])
            k = min(max(k, 0), a.base.type.array - 1)
            return f"{self.sampler_arg(a.base.sym)}[{k}]"
        raise Decline("a sampler that is not a uniform or a constant element of one")

    def sampler_arg(self, sym: Any) -> str:
        if sym.uid not in self.samplers:
            self.samplers[sym.uid] = (f"S{len(self.samplers)}_{sym.name}", sym)
        return self.samplers[sym.uid][0]

    # -- expressions ------------------------------------------------------------------------
    def ex(self, e: ast.Expr) -> list[str]:
        if e.type is None:
            raise Decline("an untyped expression")
        if e.const is not None:
            return self.const_comps(e.const, e.type)
        fn = getattr(self, "ex_" + type(e).__name__, None)
        if fn is None:
            raise Decline(f"expression {type(e).__name__}")
        return fn(e)

    def ex_Ident(self, e: ast.Ident) -> list[str]:
        sym = e.sym
        st = sym.storage
        t = sym.type
        if sym.builtin:
            return self.builtin_var(sym.name, t)
        if st == "uniform":
            return self.uniform_comps(sym.name, t)
        if st == "varying":
            off = self.varying_offset(sym.name)
            return [self.tmp(f"VY[i, {off + c}]") for c in range(_width(t))]
        return self.var(sym.uid, t)

    def uniform_arg(self, key: str, t: Type) -> str:
        """The driver argument holding uniform leaf ``key`` (a basic type or an array of
        one) flattened, as ``codegen_numpy.uniform_loader`` reads it."""
        if key not in self.uniforms:
            self.uniforms[key] = (f"U{len(self.uniforms)}", t)
        return self.uniforms[key][0]

    def uniform_comps(self, key: str, t: Type) -> list[str]:
        if t.struct is not None:
            if t.array is not None:
                return [c for k in range(t.array)
                        for c in self.uniform_comps(f"{key}[{k}]", t.element())]
            return [c for f, ft in t.struct.fields
                    for c in self.uniform_comps(f"{key}.{f}", ft)]
        if t.is_sampler:
            raise Decline("samplers in structs")
        arg = self.uniform_arg(key, t)
        return [f"{arg}_{c}" for c in range(_width(t))]

    def varying_offset(self, name: str) -> int:
        off = 0
        for s, _ in self.unit.globals:
            if s.storage == "varying" and s.used:
                if s.name == name:
                    return off
                off += s.type.components * (s.type.array or 1)
        raise Decline(f"varying {name}")  # pragma: no cover - the linker packs these

    def builtin_var(self, name: str, t: Type) -> list[str]:
        if name == "gl_FragCoord":
            return [self.tmp(f"FC[i, {c}]") for c in range(4)]
        if name == "gl_FrontFacing":
            return [self.tmp("FF[i]")]
        if name == "gl_PointCoord":
            return [self.tmp(f"PC[i, {c}]") for c in range(2)]
        if name == "gl_FragColor":
            return self.var("gl_FragColor", t)
        raise Decline(f"built-in variable {name}")

    def ex_Binary(self, e: ast.Binary) -> list[str]:
        op = e.op
        if op in ("+", "-", "*", "/"):
            return self.arith(op, e.left.type, e.right.type, self.ex(e.left), self.ex(e.right))
        if op in ("<", ">", "<=", ">="):
            a, b = self.ex(e.left), self.ex(e.right)
            return [self.tmp(f"{a[0]} {op} {b[0]}")]
        if op in ("==", "!="):
            a, b = self.ex(e.left), self.ex(e.right)
            eq = " and ".join(f"({x} == {y})" for x, y in zip(a, b, strict=True))
            return [self.tmp(eq if op == "==" else f"not ({eq})")]
        if op in ("&&", "||"):
            a = self.ex(e.left)[0]
            r = self.tmp(a)
            self.emit(f"if {'' if op == '&&' else 'not '}{r}:")
            self.ind += 1
            b = self.ex(e.right)[0]
            self.emit(f"{r} = {b}")
            self.ind -= 1
            return [r]
        if op == "^^":
            a, b = self.ex(e.left), self.ex(e.right)
            return [self.tmp(f"{a[0]} != {b[0]}")]
        raise Decline(f"operator {op}")

    def arith(self, op: str, ta: Type, tb: Type, a: list[str], b: list[str]) -> list[str]:
        if op == "*" and (ta.is_matrix and not tb.is_scalar or tb.is_matrix and not
                          ta.is_scalar):
            raise Decline("matrix products")
        if len(a) == 1 and len(b) > 1:
            a = a * len(b)
        elif len(b) == 1 and len(a) > 1:
            b = b * len(a)
        kind = _type_kind(ta)
        out = []
        for x, y in zip(a, b, strict=True):
            if kind == "f":
                out.append(self.tmp(f"{x} {op} {y}"))
            elif op == "/":
                out.append(self.tmp(f"_idiv({x}, {y})"))
            else:
                out.append(self.tmp(f"np.int32({x} {op} {y})"))
        return out

    def ex_Unary(self, e: ast.Unary) -> list[str]:
        if e.op in ("++", "--"):
            return self.incdec(e.operand, e.op, True)
        v = self.ex(e.operand)
        if e.op == "+":
            return v
        if e.op == "!":
            return [self.tmp(f"not {v[0]}")]
        if e.op == "-":
            if _type_kind(e.type) == "i":
                return [self.tmp(f"np.int32(-{x})") for x in v]
            return [self.tmp(f"-{x}") for x in v]
        raise Decline(f"operator {e.op}")

    def ex_Postfix(self, e: ast.Postfix) -> list[str]:
        return self.incdec(e.operand, e.op, False)

    def incdec(self, target: ast.Expr, op: str, prefix: bool) -> list[str]:
        t = target.type
        one = self.cf(1.0) if t.kind == "float" else self.ci(1)
        lv = self.lvalue(target)
        old = [self.tmp(x) for x in self.lread(lv)]
        new = self.arith(op[0], t, Type("float" if t.kind == "float" else "int"), old, [one])
        self.store(lv, new)
        return new if prefix else old

    def ex_Assign(self, e: ast.Assign) -> list[str]:
        lv = self.lvalue(e.target)
        if e.op == "=":
            val = self.ex(e.value)
        else:
            op = e.op[:-1]
            if op not in ("+", "-", "*", "/"):
                raise Decline(f"operator {e.op}")
            cur = [self.tmp(x) for x in self.lread(lv)]
            val = self.arith(op, e.target.type, e.value.type, cur, self.ex(e.value))
        val = [self.tmp(v) for v in val]  # the value before the store (a = a.yx)
        self.store(lv, val)
        return val

    def ex_Ternary(self, e: ast.Ternary) -> list[str]:
        c = self.ex(e.cond)[0]
        rs = [self.tmp(_ZERO[kind]) for kind in comp_kinds(e.type)]
        self.emit(f"if {c}:")
        self.ind += 1
        for r, v in zip(rs, self.ex(e.then), strict=True):
            self.emit(f"{r} = {v}")
        self.ind -= 1
        self.emit("else:")
        self.ind += 1
        for r, v in zip(rs, self.ex(e.other), strict=True):
            self.emit(f"{r} = {v}")
        self.ind -= 1
        return rs

    def ex_Comma(self, e: ast.Comma) -> list[str]:
        self.ex(e.left)
        return self.ex(e.right)

    def ex_Index(self, e: ast.Index) -> list[str]:
        bt = e.base.type
        n, w = element_shape(bt)
        if e.index.const is not None:
            k = min(max(int(np.asarray(e.index.const).reshape(-1)[0]), 0), n - 1)
            return self.ex(e.base)[k * w:(k + 1) * w]
        if bt.array is not None and bt.struct is None and isinstance(e.base, ast.Ident) \
                and e.base.sym.storage == "uniform":  # a flat uniform array: read in place
            arg = self.uniform_arg(e.base.sym.name, bt)
            ix = self.ex(e.index)[0]
            k = self.tmp(f"min(max({ix}, 0), {n - 1}) * {w}")
            return [self.tmp(f"{arg}[{k} + {c}]") for c in range(w)]
        base = self.ex(e.base)
        ix = self.ex(e.index)[0]
        return [self.tmp(_chain(ix, [base[k * w + r] for k in range(n)])) for r in range(w)]

    def ex_Field(self, e: ast.Field) -> list[str]:
        base = self.ex(e.base)
        if e.swizzle is None:
            off, w, _ = field_span(e.base.type, e.name)
            return base[off:off + w]
        return [base[c] for c in e.swizzle]

    def ex_Call(self, e: ast.Call) -> list[str]:
        if e.kind == "ctor":
            return self.ctor(e)
        if e.kind != "builtin":
            return self.inline(e)
        if id(e) in self.split_of:
            r, w, _ = self.split_of[id(e)]
            return [self.tmp(f"{r}[i, {c}]") for c in range(w)] if w > 1 else \
                [self.tmp(f"{r}[i]")]
        args = [self.ex(a) for a in e.args]
        out = scalar_builtins.emit(self, e.target.runtime, args)
        if out is None:
            raise Decline(f"built-in {e.target.name}")
        return out

    def convert(self, v: str, src: str, dst: str) -> str:
        if src == dst:
            return v
        if dst == "f":
            return self.tmp(f"np.float32({v})")
        if dst == "i":
            return self.tmp(f"_f2i({v})" if src == "f" else f"np.int32({v})")
        return self.tmp(f"{v} != 0")

    def ctor(self, e: ast.Call) -> list[str]:
        t: Type = e.type
        if t.is_struct:
            return [c for a in e.args for c in self.ex(a)]
        dst = _type_kind(t)
        parts: list[list[str]] = []
        for a in e.args:
            comps = self.ex(a)
            parts.append([self.convert(c, _type_kind(a.type), dst) for c in comps])
        if t.is_matrix:
            c = t.size
            if len(e.args) == 1 and e.args[0].type.is_scalar:
                zero = _ZERO[dst] if dst != "f" else self.cf(0.0)
                return [parts[0][0] if col == row else zero
                        for col in range(c) for row in range(c)]
            if len(e.args) == 1 and e.args[0].type.is_matrix:
                s = e.args[0].type.size
                src = parts[0]
                return [src[col * s + row] if col < s and row < s else
                        (self.cf(1.0) if col == row else self.cf(0.0))
                        for col in range(c) for row in range(c)]
        flat = [x for p in parts for x in p]
        n = _width(t)
        if len(e.args) == 1 and len(flat) == 1 and n > 1:
            return flat * n
        return flat[:n]

    def inline(self, e: ast.Call) -> list[str]:
        """A user function call, expanded in place (GLSL ES has no recursion): parameters
        are fresh copies, the body runs inside ``for _f in range(1):`` so that ``return``
        is a ``break``; ``out``/``inout`` values are stored after it (section 6.1)."""
        f = e.target
        if f.decl is None or f.decl.body is None or len(self.funcs) >= 16:
            raise Decline("this user function")
        vals = [self.ex(a) for a in e.args]
        outs = []
        for (q, _pt, _), a, p, v in zip(f.params, e.args, f.param_syms, vals, strict=True):
            names = self.var(p.uid, p.type)
            for n, x in zip(names, v, strict=True):
                self.emit(f"{n} = {x if q != 'out' else _ZERO[self.kinds[n]]}")
            if q in ("out", "inout"):
                outs.append((names, a))
        lvs = [(names, self.lvalue(a)) for names, a in outs]
        k = self.ntmp = self.ntmp + 1
        ret = [] if f.ret.is_void else [self.tmp(_ZERO[kind]) for kind in comp_kinds(f.ret)]
        fret = self.flag(f"v_fr{k}")
        self.emit(f"{fret} = False")
        self.emit(f"for _f{k} in range(1):")
        self.ind += 1
        self.funcs.append((fret, ret))
        saved_loops, self.loops = self.loops, 0
        self.block(f.decl.body.stmts)
        self.emit("pass")
        self.loops = saved_loops
        self.funcs.pop()
        self.ind -= 1
        for names, lv in lvs:
            self.store(lv, names)
        return ret

    # -- l-values ---------------------------------------------------------------------------
    def lvalue(self, e: ast.Expr) -> tuple[list[str], Any]:
        """(the root variable's components, the written component indices) or, below a
        dynamic index, (components, (index temp, [indices for each index value]))."""
        steps: list[ast.Expr] = []
        while not isinstance(e, ast.Ident):
            if not isinstance(e, (ast.Field, ast.Index)):
                raise Decline("this l-value")
            steps.append(e)
            e = e.base
        sym = e.sym
        if sym.storage in ("uniform", "varying", "attribute") or (
                sym.builtin and sym.name != "gl_FragColor"):
            raise Decline("this l-value")  # pragma: no cover - the checker rejects these
        base = self.ex_Ident(e)
        choices = [list(range(len(base)))]  # one list, or one per value of the index
        ix = None
        for step in reversed(steps):
            bt = step.base.type
            if isinstance(step, ast.Field) and step.swizzle is not None:
                choices = [[c[j] for j in step.swizzle] for c in choices]
            elif isinstance(step, ast.Field):
                off, w, _ = field_span(bt, step.name)
                choices = [c[off:off + w] for c in choices]
            else:
                n, w = element_shape(bt)
                if step.index.const is not None:
                    k = min(max(int(np.asarray(step.index.const).reshape(-1)[0]), 0), n - 1)
                    choices = [c[k * w:(k + 1) * w] for c in choices]
                elif ix is not None:
                    raise Decline("two dynamic indices in one l-value")
                else:
                    ix = self.tmp(f"min(max({self.ex(step.index)[0]}, 0), {n - 1})")
                    choices = [choices[0][k * w:(k + 1) * w] for k in range(n)]
        if ix is None:
            return base, choices[0]
        return base, (ix, choices)

    def lread(self, lv: tuple[list[str], Any]) -> list[str]:
        base, sel = lv
        if isinstance(sel, tuple):
            ix, choices = sel
            return [_chain(ix, [base[c[j]] for c in choices]) for j in range(len(choices[0]))]
        return [base[c] for c in sel]

    def store(self, lv: tuple[list[str], Any], val: list[str]) -> None:
        base, sel = lv
        if isinstance(sel, tuple):
            ix, choices = sel
            if len(val) == 1 and len(choices[0]) > 1:
                val = val * len(choices[0])
            for k, c in enumerate(choices):
                self.emit(f"if {ix} == {k}:")
                for j, v in zip(c, val, strict=True):
                    self.emit(f"    {base[j]} = {v}")
            return
        if len(val) == 1 and len(sel) > 1:
            val = val * len(sel)
        for c, v in zip(sel, val, strict=True):
            self.emit(f"{base[c]} = {v}")

    # -- statements -------------------------------------------------------------------------
    def block(self, stmts: list[ast.Stmt]) -> None:
        opened = 0
        for s in stmts:
            self.stmt(s)
            if isinstance(s, ast.Jump):
                break  # the rest of the block is unreachable
            j = jumps_in(s, self.memo)
            if j & {"discard", "return"}:
                stop = self.funcs[-1][0] if self.funcs else "not v_alive"
                if self.loops or self.funcs:
                    self.emit(f"if {stop}:")
                    self.emit("    break")
                elif self.chunk_open and self.ind == (3 if self.guard else 2) and \
                        self.guard[:1] == ["v_alive"]:
                    self.set_guard(self.guard)  # a new chunk re-tests v_alive
                else:
                    self.emit("if v_alive:")
                    self.ind += 1
                    opened += 1
        if opened:
            self.emit("pass")
        self.ind -= opened

    def stmt(self, s: ast.Stmt) -> None:
        self.emit(f"# glsl:{s.line}")
        if isinstance(s, ast.Block):
            self.block(s.stmts)
        elif isinstance(s, ast.VarDecl):
            for d in s.declarators:
                if d.sym is None:
                    continue
                self.hoist([d.init])
                names = self.var(d.sym.uid, d.sym.type)
                if d.init is not None:
                    vals = self.ex(d.init)
                    for n, v in zip(names, vals, strict=True):
                        self.emit(f"{n} = {v}")
                else:
                    for n in names:
                        self.emit(f"{n} = {_ZERO[self.kinds[n]]}")
        elif isinstance(s, ast.ExprStmt):
            self.hoist([s.expr], s.expr)
            self.ex(s.expr)
        elif isinstance(s, (ast.EmptyStmt, ast.PrecisionDecl, ast.StructDecl,
                            ast.InvariantDecl)):
            pass
        elif isinstance(s, ast.If):
            self.if_stmt(s)
        elif isinstance(s, ast.For):
            self.for_stmt(s)
        elif isinstance(s, ast.Jump):
            self.jump(s)
        else:
            raise Decline(f"statement {type(s).__name__}")

    def has_split(self, s: ast.Stmt | None) -> bool:
        if s is None:
            return False
        if isinstance(s, ast.Block):
            return any(self.has_split(x) for x in s.stmts)
        if isinstance(s, ast.If):
            return bool(self.splits_in(s.cond, [])) or self.has_split(s.then) or \
                self.has_split(s.other)
        if isinstance(s, ast.For):
            return True  # loops are native; a split inside declines (hoist)
        exprs: list[Any] = []
        if isinstance(s, ast.ExprStmt):
            exprs = [s.expr]
        elif isinstance(s, ast.VarDecl):
            exprs = [d.init for d in s.declarators]
        elif isinstance(s, ast.Jump):
            exprs = [s.value]
        return any(self.splits_in(e, []) for e in exprs)

    def arm_stmts(self, s: ast.Stmt | None) -> list[ast.Stmt]:
        if s is None:
            return []
        return s.stmts if isinstance(s, ast.Block) else [s]

    def if_stmt(self, s: ast.If) -> None:
        self.hoist([s.cond])
        if s.cond.const is not None:
            taken = s.then if bool(np.asarray(s.cond.const).reshape(-1)[0]) else s.other
            self.block(self.arm_stmts(taken))
            return
        arms_split = self.has_split(s.then) or self.has_split(s.other)
        c = self.ex(s.cond)[0]
        if not arms_split:
            self.emit(f"if {c}:")
            self.ind += 1
            self.block(self.arm_stmts(s.then))
            self.emit("pass")
            self.ind -= 1
            if s.other is not None:
                self.emit("else:")
                self.ind += 1
                self.block(self.arm_stmts(s.other))
                self.emit("pass")
                self.ind -= 1
            return
        if self.ind != (3 if self.guard else 2):
            raise Decline("a built-in without a scalar form under nested control flow")
        k = self.ntmp = self.ntmp + 1
        mt, me = self.flag(f"v_m{k}t"), self.flag(f"v_m{k}e")
        self.emit(f"{mt} = {c}")
        self.emit(f"{me} = not {c}")
        outer = list(self.guard)
        self.set_guard(outer + [mt])
        self.block(self.arm_stmts(s.then))
        if s.other is not None:
            self.set_guard(outer + [me])
            self.block(self.arm_stmts(s.other))
        self.set_guard(outer)

    def for_stmt(self, s: ast.For) -> None:
        plan = s.plan
        if plan is None:
            raise Decline("a loop without an Appendix A plan")
        values = _loop_values(plan)
        if values is None or self.trips * max(len(values), 1) > MAX_LOOP_TRIPS:
            raise Decline(f"a loop of more than {MAX_LOOP_TRIPS} iterations")
        idx = plan.index
        is_float = idx.type.kind == "float"
        table = self.ntmp = self.ntmp + 1
        name = f"LT{table}"
        self.loop_tables[name] = np.array(values, dtype=np.float32 if is_float else np.int32)
        (iv,) = self.var(idx.uid, idx.type)
        self.emit(f"for _k{table} in range({len(values)}):")
        self.ind += 1
        self.emit(f"{iv} = {name}[_k{table}]")
        self.loops += 1
        saved = self.trips
        self.trips *= max(len(values), 1)
        self.block(self.arm_stmts(s.body))
        self.emit("pass")
        self.trips = saved
        self.loops -= 1
        self.ind -= 1

    def jump(self, s: ast.Jump) -> None:
        if s.kind in ("break", "continue"):
            self.emit(s.kind)
            return
        if s.kind == "discard":
            self.emit("v_kept = False")
            self.emit("v_alive = False")
            for fret, _ in self.funcs:  # leave every function being expanded
                self.emit(f"{fret} = True")
        elif self.funcs:  # return from an expanded function
            fret, ret = self.funcs[-1]
            if s.value is not None:
                for r, v in zip(ret, self.ex(s.value), strict=True):
                    self.emit(f"{r} = {v}")
            self.emit(f"{fret} = True")
        else:  # return in main
            self.emit("v_alive = False")
        if self.loops or self.funcs:
            self.emit("break")


def _chain(ix: str, options: list[str]) -> str:
    """``options[clamp(ix)]`` as one expression (the index is already clamped, or is
    clamped here the way ``codegen_numpy._ix`` does: below 0 -> first, past the end -> last)."""
    expr = options[-1]
    for k in range(len(options) - 2, -1, -1):
        expr = f"({options[k]} if {ix} <= {k} else {expr})"
    return expr


def _loop_values(plan: Any) -> list | None:
    """The index sequence of an Appendix A loop (``codegen_numpy._loop``), or None past
    ``MAX_LOOP_TRIPS`` values."""
    import operator

    ops = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge,
           "==": operator.eq, "!=": operator.ne}
    test = ops[plan.relop]
    out: list = []
    if plan.index.type.kind == "float":
        i, lim, st = F32(plan.start), F32(plan.limit), F32(plan.step)
        with np.errstate(all="ignore"):
            while test(i, lim):
                out.append(i)
                if len(out) > MAX_LOOP_TRIPS:
                    return None
                i = F32(i + st)
        return out

    def wrap(v: int) -> int:
        return ((v + 0x80000000) & 0xFFFFFFFF) - 0x80000000

    i, lim, st = wrap(int(plan.start)), wrap(int(plan.limit)), wrap(int(plan.step))
    while test(i, lim):
        out.append(i)
        if len(out) > MAX_LOOP_TRIPS:
            return None
        i = wrap(i + st)
    return out


# ----------------------------------------------------------------------------- module --

_HELPERS = f'''
{_NJIT}
def _idiv(a, b):
    """codegen_numpy._idiv: truncating int division, x / 0 = 0, int32 wrapping."""
    if b == 0:
        return np.int32(0)
    a64 = np.int64(a)
    b64 = np.int64(b)
    q = a64 // b64
    if (a64 - q * b64) != 0 and ((a64 < 0) != (b64 < 0)):
        q += 1
    return np.int32(q)


{_NJIT}
def _f2i(x):
    """float32 -> int32 as NumPy's astype on x86: truncation, INT_MIN when out of range."""
    if not (x >= np.float32(-2147483648.0) and x < np.float32(2147483648.0)):
        return np.int32(-2147483648)
    return np.int32(x)
'''


def _lanes(v: Any, m: int, width: int) -> np.ndarray:
    """A runtime result as a C-contiguous (m,) or (m, width) array (lane-1 broadcast)."""
    shape = (m,) if width == 1 else (m, width)
    a = np.asarray(v)
    if a.shape != shape:
        a = np.broadcast_to(a.reshape(a.shape[:1] + shape[1:]) if a.ndim else a, shape)
    if a.dtype == np.bool_ or a.dtype == np.int32:
        return np.ascontiguousarray(a)
    return np.ascontiguousarray(a, dtype=np.float32)


def generate(unit: Any) -> ScalarProgram:
    """The scalar program of a checked fragment shader; ``Decline`` when not covered."""
    if unit.stage != "fragment":
        raise Decline("vertex shaders")
    if unit.writes_frag_data or unit.writes_frag_depth:
        raise Decline("gl_FragData / gl_FragDepthEXT")
    for name in ("gl_DepthRange", "gl_DrawID", "gl_FragData"):
        if name in unit.builtins_used:
            raise Decline(name)
    g = Gen(unit)
    g.loop_tables: dict[str, np.ndarray] = {}
    g.emit("v_kept = True")
    g.emit("v_alive = True")
    g.flag("v_kept")
    g.flag("v_alive")
    for n in g.var("gl_FragColor", Type("vec4")):
        g.emit(f"{n} = {g.cf(0.0)}")
    if g.jumpy:
        g.set_guard(["v_alive"])
    for sym, init in unit.globals:
        if sym.storage in ("global", "const", "local") and not sym.builtin:
            if init is not None:
                g.hoist([init])
                vals = g.ex(init)
            else:
                vals = None
            for c, n in enumerate(g.var(sym.uid, sym.type)):
                g.emit(f"{n} = {vals[c] if vals else _ZERO[g.kinds[n]]}")
    g.block(unit.main.decl.body.stmts)
    g.set_guard([])
    g.emit("OUT[i, 0] = v_gl_FragColor_0")
    for c in range(1, 4):
        g.emit(f"OUT[i, {c}] = v_gl_FragColor_{c}")
    g.emit("KEPT[i] = v_kept")
    kf, ki = constants(g)
    text = "\n".join(line for seg in g.segs for line in seg.lines + seg.tail)
    inputs = frozenset(x for x in ("VY", "FC", "FF", "PC") if re.search(rf"\b{x}\[", text))
    return ScalarProgram(_module(g), len(g.segs), g.nsplit, kf, ki, g.loop_tables, inputs)


_NAME = re.compile(r"\b(v_\w+|kf_\d+|ki_\d+|U\d+_\d+|U\d+|LT\d+|A\d+_\d+|R\d+|VY|FC|FF|PC|OUT|"
                   r"KEPT)\b")
_WRITE = re.compile(r"^\s*(v_\w+) = ")


def _module(g: Gen) -> str:
    segs = g.segs
    used = [set(_NAME.findall("\n".join(s.lines + s.tail))) for s in segs]
    written = [{m.group(1) for line in s.lines for m in [_WRITE.match(line)] if m}
               for s in segs]
    # state rows for variables that live across segments
    rows: dict[str, tuple[str, int]] = {}
    counts = {"f": 0, "i": 0, "b": 0}
    for name, kind in g.kinds.items():
        if sum(name in u for u in used) > 1:
            rows[name] = (kind, counts[kind])
            counts[kind] += 1
    state = {"f": "SF", "i": "SI", "b": "SB"}
    uni_args = {arg: (key, t) for key, (arg, t) in g.uniforms.items()}
    out = ["# generated by pywebgl/glsl/codegen_numba.py from a GLSL ES 1.00 fragment shader",
           "import numpy as np", "from numba import njit", _HELPERS]
    calls: list[str] = []
    for k, seg in enumerate(segs):
        u = used[k]
        arrays = sorted(x for x in u if re.fullmatch(r"U\d+|LT\d+|A\d+_\d+|R\d+|VY|FC|FF|PC|"
                                                      r"OUT|KEPT", x))
        for x in sorted(u):
            m = re.fullmatch(r"(U\d+)_\d+", x)
            if m and m.group(1) not in arrays:
                arrays.append(m.group(1))
        kinds_here = sorted({rows[n][0] for n in u if n in rows})
        params = ["m", "KF", "KI"] + [state[c] for c in kinds_here] + arrays
        body = [f"def seg{k}({', '.join(params)}):"]
        for x in sorted(u):
            if x.startswith("kf_"):
                body.append(f"    {x} = KF[{x[3:]}]")
            elif x.startswith("ki_"):
                body.append(f"    {x} = KI[{x[3:]}]")
            elif re.fullmatch(r"U\d+_\d+", x):
                a, c = x.split("_")
                body.append(f"    {x} = {a}[{c}]")
        body.append("    for i in range(m):")
        for n in sorted(x for x in u if x.startswith("v_")):
            if n in rows and any(n in used[j] for j in range(k)):
                kind, r = rows[n]
                body.append(f"        {n} = {state[kind]}[{r}, i]")
            else:
                body.append(f"        {n} = {_ZERO[g.kinds[n]]}")
        body += seg.lines + seg.tail
        for n in sorted(x for x in written[k] if x in rows):
            if any(n in used[j] for j in range(k + 1, len(segs))):
                kind, r = rows[n]
                body.append(f"        {state[kind]}[{r}, i] = {n}")
        out += [_NJIT] + body + [""]
        calls += seg.allocs + [f"seg{k}({', '.join(params)})"] + seg.after
    head = ["def run(m, VY, FC, FF, PC, U, T, Q, KF, KI, LTS, _rt, _lanes, _uflat, _sload):"]
    for arg, (key, t) in uni_args.items():
        dt = {"f": "float32", "i": "int32", "b": "bool"}[comp_kinds(t)[0]]
        head.append(f"    {arg} = _uflat(U, {key!r}, {dt!r}, {_elem_shape(t)!r}, "
                    f"{t.array!r})")
    for arg, sym in g.samplers.values():
        head.append(f"    {arg} = _sload(T, {sym.name!r}, {sym.type.array!r})")
    for name in g.loop_tables:
        head.append(f"    {name} = LTS[{name!r}]")
    for kind, n in counts.items():
        if n:
            dt = {"f": "np.float32", "i": "np.int32", "b": "np.bool_"}[kind]
            head.append(f"    {state[kind]} = np.zeros(({n}, m), {dt})")
    head.append("    OUT = np.empty((m, 4), np.float32)")
    head.append("    KEPT = np.empty(m, np.bool_)")
    out += head + ["    " + c for c in calls] + ["    return OUT, KEPT", ""]
    return "\n".join(out)


def _elem_shape(t: Type) -> tuple[int, ...]:
    e = t.element()
    if e.is_matrix:
        return (e.size, e.size)
    return (e.size,) if e.size > 1 else ()


def constants(g: Gen) -> tuple[np.ndarray, np.ndarray]:
    kf = np.zeros(max(len(g.kf), 1), np.uint32)
    for bits, k in g.kf.items():
        kf[k] = bits
    ki = np.zeros(max(len(g.ki), 1), np.int32)
    for v, k in g.ki.items():
        ki[k] = v
    return kf.view(np.float32), ki


__all__ = ["Decline", "ScalarProgram", "generate"]
