"""Code generation for the GLSL ES 3.00 constructs (``codegen_numpy`` covers the rest; its
module docstring describes values, lane masks and loops).

* integers: uint is uint32; ``/`` truncates (0 for ``x / 0``), ``%`` takes the dividend's
  sign (3.00.6 section 5.9 leaves negative operands undefined; this is C's rule, as GPUs
  compute it), ``<<``/``>>`` shift by the right operand modulo 32 (wider shifts are undefined)
  in the left operand's type (``>>`` is arithmetic for int, logical for uint);
* array constructors stack their arguments on the array axis; ``.length()`` is folded;
* ``switch`` (6.2): the selector is evaluated once; each label opens the lanes whose value
  matches (fall-through keeps lanes open), ``break`` closes them until the end of the switch;
* loops of any shape (6.3): ``while True`` over a live-lane mask; the condition narrows the
  mask, ``break``/``return``/``discard`` leave it for good, ``continue`` only for the rest of
  the body; the draw's time budget (``watchdog``) is checked every ``CHECK_EVERY``
  iterations, so a runaway loop ends as a lost context rather than a hang.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import ast
from .codegen_numpy import Emitter, FunctionGen, has_side_effects, jumps_in, zero_value
from .types_es3 import SAMPLER_INFO
from .watchdog import CHECK_EVERY

U32 = np.uint32
# (``/`` on int keeps codegen_numpy's _idiv: the same truncating division)
_INT_OPS = {"%": "_imod", "&": "np.bitwise_and", "|": "np.bitwise_or", "^": "np.bitwise_xor",
            "<<": "_shl", ">>": "_shr"}


# ------------------------------------------------------------------ runtime helpers --

def _idiv3(a: Any, b: Any) -> np.ndarray:
    """int / int truncating toward zero, uint / uint; ``x / 0`` is 0."""
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype == U32:
        safe = np.where(b == 0, U32(1), b)
        return np.where(b == 0, U32(0), np.floor_divide(a, safe)).astype(U32)
    a64, b64 = a.astype(np.int64), b.astype(np.int64)
    safe = np.where(b64 == 0, 1, b64)
    q = np.abs(a64) // np.abs(safe) * np.sign(a64) * np.sign(safe)
    return np.where(b64 == 0, 0, q).astype(np.int32)


def _imod(a: Any, b: Any) -> np.ndarray:
    a, b = np.asarray(a), np.asarray(b)
    dt = a.dtype if a.ndim >= b.ndim else b.dtype
    q = _idiv3(a, b)
    with np.errstate(all="ignore"):
        return np.where(b == 0, 0, a - q * b).astype(dt)


def _shl(a: Any, b: Any) -> np.ndarray:
    a = np.asarray(a)
    return np.left_shift(a, (np.asarray(b) & 31).astype(a.dtype))


def _shr(a: Any, b: Any) -> np.ndarray:
    a = np.asarray(a)
    return np.right_shift(a, (np.asarray(b) & 31).astype(a.dtype))


def _arr(*items: Any) -> Any:
    """Array constructor: element values (lane axis first) stacked on axis 1."""
    if isinstance(items[0], dict):
        return {f: _arr(*(it[f] for it in items)) for f in items[0]}
    k = max(np.shape(x)[0] for x in items)
    return np.stack([np.broadcast_to(x, (k,) + np.shape(x)[1:]) for x in items], axis=1)


def _matr(c: int, r: int, *args: Any) -> np.ndarray:
    """matCxR constructor (section 5.4.2): a scalar fills the diagonal; a matrix copies its
    overlapping part into the identity; otherwise components fill column by column."""
    from .codegen_numpy import _cv, _vec

    if len(args) == 1:
        a = np.asarray(args[0])
        k = a.shape[0]
        if a.ndim == 1:
            out = np.zeros((k, c, r), dtype=np.float32)
            d = np.arange(min(c, r))
            out[:, d, d] = _cv(a, "float")[:, None]
            return out
        if a.ndim == 3:
            out = np.zeros((k, c, r), dtype=np.float32)
            d = np.arange(min(c, r))
            out[:, d, d] = 1.0
            cc, rr = min(c, a.shape[1]), min(r, a.shape[2])
            out[:, :cc, :rr] = a[:, :cc, :rr]
            return out
    flat = _vec("float", c * r, *args)
    return flat.reshape(flat.shape[0], c, r)


def _packv(v: Any) -> np.ndarray:
    """A struct varying (dict of field values, lane axis first) as float32 columns: the
    fields in declaration order, integer fields as their bits (they are flat)."""
    parts = []
    for x in v.values():
        if isinstance(x, dict):
            parts.append(_packv(x))
            continue
        x = np.asarray(x)
        x = x.reshape(x.shape[0], -1)
        parts.append(_bits(x) if x.dtype != np.float32 else x)
    k = max(p.shape[0] for p in parts)
    return np.concatenate([np.broadcast_to(p, (k, p.shape[1])) for p in parts], axis=1)


def _unpackv(a: np.ndarray, spec: tuple) -> dict:
    """The inverse of ``_packv``: ``spec`` is ((field, shape, dtype name | nested spec), ...)."""
    out: dict[str, Any] = {}
    col = 0
    m = a.shape[0]
    for name, shape, kind in spec:
        width = int(np.prod(shape)) if not isinstance(kind, tuple) else shape
        part = np.ascontiguousarray(a[:, col:col + width])
        col += width
        if isinstance(kind, tuple):
            out[name] = _unpackv(part, kind)
        else:
            if kind != "float32":
                part = part.view(np.dtype(kind))
            out[name] = part.reshape((m,) + tuple(shape))
    return out


def varying_spec(t: Any, lead: tuple[int, ...] = ()) -> tuple:
    """``_unpackv``'s spec for a struct type: (field, lane shape, dtype name) per basic
    field, (field, column count, nested spec) per struct field; fields of an array of
    structs carry its axis first (``lead``), as the kernels store them."""
    from .codegen_numpy import elem_shape

    lead = lead + ((t.array,) if t.array is not None else ())
    spec: list[tuple] = []
    for name, ft in t.struct.fields:
        if ft.struct is not None:
            inner = varying_spec(ft, lead)
            spec.append((name, _spec_width(inner), inner))
            continue
        shape = lead + ((ft.array,) if ft.array is not None else ()) + elem_shape(ft)
        kind = {"float": "float32", "int": "int32", "uint": "uint32", "bool": "int32"}[ft.kind]
        spec.append((name, shape, kind))
    return tuple(spec)


def _spec_width(spec: tuple) -> int:
    return sum(shape if isinstance(kind, tuple) else int(np.prod(shape))
               for _, shape, kind in spec)


def _bits(x: Any) -> np.ndarray:
    """An int/uint varying's bit pattern as float32 (flat varyings are copied, never
    interpolated, so the bits arrive intact)."""
    return np.ascontiguousarray(x).view(np.float32)


def _out4(x: Any) -> np.ndarray:
    """A fragment output (float, int or uint; 1-4 components) as float32 RGBA: missing
    components are (0, 0, 0, 1); integer values converted (integer colour buffers are the
    API layer's to add)."""
    x = np.asarray(x)
    if x.ndim == 1:
        x = x[:, None]
    out = np.zeros((x.shape[0], 4), dtype=np.float32)
    out[:, 3] = 1.0
    out[:, : x.shape[1]] = x
    return out


def _fdata(count: int, outs: list[tuple[int, Any, int | None]]) -> np.ndarray:
    """(m | 1, count, 4) float32: each output's RGBA at its location (arrays take
    consecutive locations, section 4.3.8.2), zeros where no output is."""
    cols: dict[int, np.ndarray] = {}
    for loc, v, array in outs:
        if array is None:
            cols[loc] = _out4(v)
        else:
            for i in range(array):
                cols[loc + i] = _out4(np.asarray(v)[:, i])
    k = max(c.shape[0] for c in cols.values())
    data = np.zeros((k, count, 4), dtype=np.float32)
    for loc, c in cols.items():
        data[:, loc] = c
    return data


def frag_outputs_source(unit: Any) -> tuple[str, str]:
    """The kernel's ``'color'`` expression and extra result items for 3.00 ``out``s."""
    outs = unit.frag_outputs_es3
    if not outs:
        return "np.zeros((1, 4), dtype=F32)", ""
    items = ", ".join(f"({s.location or 0}, {s.uid}, {s.type.array!r})" for s in outs)
    data = f"_fdata({max(unit.frag_outputs, 1)}, [{items}])"
    if unit.frag_outputs == 1:
        return f"{data}[:, 0]", ""
    return f"{data}[:, 0]", f", 'data': {data}"


def helpers_es3() -> dict[str, Any]:
    from . import runtime_es3

    return {"_idiv3": _idiv3, "_imod": _imod, "_shl": _shl, "_shr": _shr, "_arr": _arr,
            "_matr": _matr, "_packv": _packv, "_unpackv": _unpackv,
            "_bits": _bits, "_out4": _out4, "_fdata": _fdata, "_rt3": runtime_es3,
            "U32": U32}


# ------------------------------------------------------------------------ expressions --

class ExprES3:
    """Expression methods mixed ahead of ``Emitter``."""

    def arith(self: Any, op: str, ta: Any, tb: Any, a_e: Any, b_e: Any,
              a: str | None = None, b: str | None = None) -> str:
        if op in _INT_OPS or (op == "/" and ta.kind == "uint"):
            if a is None:
                a = self.ex(a_e)
            if b is None:
                b = self.ex(b_e)
            if ta.is_scalar and tb.is_vector:
                a = f"({a})[:, None]" if not (a_e is not None and a_e.const is not None) \
                    else a
            elif tb.is_scalar and ta.is_vector:
                b = f"({b})[:, None]" if not (b_e is not None and b_e.const is not None) \
                    else b
            fn = "_idiv3" if op == "/" else _INT_OPS[op]
            return f"{fn}({a}, {b})"
        return super().arith(op, ta, tb, a_e, b_e, a, b)  # type: ignore[misc]

    def ex_Binary(self: Any, e: ast.Binary) -> str:
        if e.op in _INT_OPS:
            return self.arith(e.op, e.left.type, e.right.type, e.left, e.right)
        return super().ex_Binary(e)  # type: ignore[misc]

    def ex_Unary(self: Any, e: ast.Unary) -> str:
        if e.op == "~":
            return f"np.invert({self.ex(e.operand)})"
        return super().ex_Unary(e)  # type: ignore[misc]

    def ex_Assign(self: Any, e: ast.Assign, as_statement: bool = False) -> str:
        op = e.op[:-1]
        if op not in _INT_OPS and not (op == "/" and e.target.type.kind == "uint"):
            return super().ex_Assign(e, as_statement)  # type: ignore[misc]
        root, steps = self.lvalue(e.target)
        cur = self.t()
        self.emit(f"{cur} = {self.lread(root, steps)}")
        val = self.arith(op, e.target.type, e.value.type, None, e.value, a=cur)
        v = self.t()
        self.emit(f"{v} = {val}")
        self.store(root, steps, v)
        return v

    def ex_Length(self: Any, e: ast.Length) -> str:
        """(Folded by the checker unless the base has side effects, which run here.)"""
        self.emit(f"_ = {self.ex(e.base)}")
        return self.const(np.array([e.length], dtype=np.int32))

    def ex_UIntLit(self: Any, e: ast.UIntLit) -> str:
        return self.const(e.const)

    def ctor(self: Any, e: ast.Call) -> str:
        t = e.type
        if t is not None and t.is_array:
            return f"_arr({', '.join(self.ex(a) for a in e.args)})"
        if t is not None and t.is_matrix:
            return f"_matr({t.size}, {t.rows}, {', '.join(self.ex(a) for a in e.args)})"
        return super().ctor(e)  # type: ignore[misc]

    def ex_Call(self: Any, e: ast.Call) -> str:
        if e.kind != "builtin":
            return super().ex_Call(e)  # type: ignore[misc]
        from . import runtime_es3

        sig = e.target
        if sig.name == "modf":
            return self.modf_call(e)
        if not hasattr(runtime_es3, sig.runtime):  # a 1.00 built-in
            return super().ex_Call(e)  # type: ignore[misc]
        args = [self.ex(a) for a in e.args]
        kw = ""
        if sig.params and sig.params[0] in SAMPLER_INFO:
            kind, _, dim, shadow = SAMPLER_INFO[sig.params[0]]
            kw = f", dim={dim!r}, shadow={shadow}"
            if sig.needs_quads:
                kw += f", quads={'_Q' if self.stage == 'fragment' else 'False'}"
            call = f"_rt3.{sig.runtime}({', '.join(args)}{kw})"
            if kind != "float" and sig.name != "textureSize":  # isampler*/usampler*
                return f"_cv({call}, {kind!r})"
            return call
        return f"_rt3.{sig.runtime}({', '.join(args)})"

    def user_call(self: Any, e: ast.Call) -> str:
        """As ``Emitter.user_call``, but an ``out``/``inout`` argument's l-value (its index
        expressions, which may have side effects in 3.00) is evaluated once, in argument
        order (section 6.1.1), and read from for ``inout``."""
        f = e.target
        args = [self.mask]
        lvs = []
        for (q, pt, _), a in zip(f.params, e.args, strict=True):
            if q in ("out", "inout"):
                root, steps = self.lvalue(a)
                lvs.append((root, steps))
                if q == "out":
                    args.append(self.const(zero_value(pt)))
                else:
                    cur = self.t()
                    self.emit(f"{cur} = {self.lread(root, steps)}")
                    args.append(cur)
            else:
                v = self.ex(a)
                if has_side_effects(a):  # evaluated now, before later arguments
                    tmp = self.t()
                    self.emit(f"{tmp} = {v}")
                    v = tmp
                args.append(v)
        return self.emit_user_call(f.uid, args, lvs)

    def modf_call(self: Any, e: ast.Call) -> str:
        """modf(x, out i): the fraction is returned, the whole part stored into ``i``."""
        x = self.ex(e.args[0])
        r = self.t("_r")
        root, steps = self.lvalue(e.args[1])
        self.emit(f"{r} = _rt3.modf({x})")
        self.store(root, steps, f"{r}[1]")
        return f"{r}[0]"


class EmitterES3(ExprES3, Emitter):
    pass


# ------------------------------------------------------------------------- statements --

class FunctionGenES3(ExprES3, FunctionGen):
    def stmt(self, s: ast.Stmt, level: str | None = None) -> None:
        if isinstance(s, ast.Switch):
            self.switch_stmt(s)
        elif isinstance(s, ast.For) and s.plan is None:
            self.general_loop(s.init, s.cond, s.cond_decl, s.step, s.body, test_first=True)
        elif isinstance(s, ast.While):
            self.general_loop(None, s.cond, s.cond_decl, None, s.body, test_first=True)
        elif isinstance(s, ast.DoWhile):
            self.general_loop(None, s.cond, None, None, s.body, test_first=False)
        elif isinstance(s, ast.Case):  # handled by switch_stmt
            pass
        else:
            super().stmt(s, level)

    def _live(self, base: str, names: dict[str, str], j: set[str]) -> str:
        expr = base
        if "break" in j:
            expr = f"_andnot({expr}, {names['B']})"
        if "return" in j:
            expr = f"_andnot({expr}, _R)"
        if "discard" in j:
            expr = f"_andnot({expr}, _D)"
        return expr

    def general_loop(self, init: ast.Stmt | None, cond: ast.Expr | None,
                     cond_decl: ast.VarDecl | None, step: ast.Expr | None, body: ast.Stmt,
                     test_first: bool) -> None:
        if init is not None:
            self.stmt(init)
        j = set(jumps_in(body, self.memo))
        if isinstance(body, ast.Jump):
            j.add(body.kind)
        k = self.t("")
        names = {"B": f"_B{k}", "C": f"_C{k}"}
        live, count = f"_L{k}", f"_n{k}"
        saved = self.mask, self.full
        self.emit(f"{names['B']} = False")
        self.emit(f"{live} = {self.mask}")
        self.emit(f"{count} = 0")
        self.emit("while True:")
        self.ind += 1
        self.emit(f"{count} += 1")
        self.emit(f"if {count} % {CHECK_EVERY} == 0:")
        self.emit("    _check()")
        self.mask, self.full = live, False

        def test() -> None:
            if cond_decl is not None:
                self.stmt(cond_decl)
                c = cond_decl.declarators[0].sym.uid
            elif cond is not None:
                c = self.ex(cond)
            else:
                return
            self.emit(f"{live} = _mand({live}, {c})")
            self.emit(f"if not _any({live}):")
            self.emit("    break")

        if test_first:
            test()
        body_mask = f"_M{k}"
        self.emit(f"{body_mask} = {live}")
        if "continue" in j:
            self.emit(f"{names['C']} = False")
        self.mask = body_mask
        self.loops.append(names)
        self.block(body.stmts if isinstance(body, ast.Block) else [body])
        self.loops.pop()
        self.mask = live
        self.emit(f"{live} = {self._live(live, names, j)}")
        self.emit(f"if not _any({live}):")
        self.emit("    break")
        if step is not None:
            v = self.ex(step)
            if has_side_effects(step) and not isinstance(step, (ast.Assign, ast.Postfix,
                                                                ast.Unary, ast.Call)):
                self.emit(f"_ = {v}")
        if not test_first:
            test()
        self.ind -= 1
        self.mask, self.full = saved

    def switch_stmt(self, s: ast.Switch) -> None:
        k = self.t("")
        sel = f"_s{k}"
        self.emit(f"{sel} = {self.ex(s.selector)}")
        names = {"B": f"_B{k}", "C": self.loops[-1]["C"] if self.loops else f"_C{k}"}
        open_ = f"_O{k}"
        saved = self.mask, self.full
        base = self.mask
        self.emit(f"{names['B']} = False")
        self.emit(f"{open_} = False")
        labels = [x for x in s.body.stmts if isinstance(x, ast.Case)]
        values = [self.ex(x.value) for x in labels if x.value is not None]
        any_value = " | ".join(f"({sel} == {v})" for v in values) or "False"
        self.loops.append(names)
        body_mask = f"_M{k}"
        for x in s.body.stmts:
            if isinstance(x, ast.Case):
                hit = f"({sel} == {self.ex(x.value)})" if x.value is not None else \
                    f"~({any_value})" if values else "True"
                self.emit(f"{open_} = _or({open_}, _mand({base}, np.asarray({hit}).reshape(-1)))")
                self.emit(f"{body_mask} = _andnot({open_}, {names['B']})")
                self.mask, self.full = body_mask, False
                continue
            self.mask, self.full = body_mask, False
            self.stmt(x)
            jx = jumps_in(x, self.memo) | ({x.kind} if isinstance(x, ast.Jump) else set())
            if jx:
                parts = self._live(body_mask, names, set(jx))
                if "continue" in jx and len(self.loops) > 1:
                    parts = f"_andnot({parts}, {names['C']})"
                self.emit(f"{body_mask} = {parts}")
        self.loops.pop()
        self.mask, self.full = saved


class _Dialect:
    """What ``codegen_numpy.generate`` needs to emit a GLSL ES 3.00 kernel."""

    emitter_cls = EmitterES3
    gen_cls = FunctionGenES3
    helpers = staticmethod(helpers_es3)
    frag_outputs_source = staticmethod(frag_outputs_source)
    varying_spec = staticmethod(varying_spec)


ES3 = _Dialect()


def generate_es3(unit: Any) -> Any:
    from .codegen_numpy import generate

    return generate(unit, ES3)
