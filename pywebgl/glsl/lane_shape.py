"""Which expressions the NumPy kernel holds with one lane and which with all of them.

``codegen_numpy`` keeps a lane-invariant value (uniforms, constants and what is computed only
from them) as a lane-1 array, and ``runtime.py`` treats such an argument specially where the
2x2 quads matter: the derivatives of a lane-1 value are 0 (even of inf or NaN), and an
implicit-LOD texture lookup with a lane-1 coordinate samples with zero derivatives.  The
compiled back end (``codegen_numba``) evaluates a split point's arguments on every lane, so
for those built-ins it must know which shape the NumPy kernel would have had:

* ``"varying"``: surely one value per lane (it reads a varying or ``gl_FragCoord`` /
  ``gl_PointCoord`` through broadcasting operations, or a local variable every assignment of
  which is such a value, its declaration included: a greatest fixed point);
* ``"uniform"``: surely lane-1 (constants and uniforms only);
* ``None``: it depends on the control flow at run time (the compiled back end declines).
"""

from __future__ import annotations

from typing import Any

from . import ast
from .codegen_numpy import has_side_effects

_LANE_BUILTINS = ("gl_FragCoord", "gl_PointCoord")


class LaneShapes:
    def __init__(self, unit: Any) -> None:
        self.inits: dict[Any, ast.Expr | None] = {}
        self.writes: dict[Any, list[ast.Expr]] = {}
        self.unknown: set[Any] = set()
        for f in unit.functions:
            if f.decl is not None and f.decl.body is not None:
                self._stmt(f.decl.body)
        lane = {s for s, init in self.inits.items() if init is not None and s not in self.unknown}
        self.lane_vars: set[Any] = lane
        changed = True
        while changed:  # drop variables with an assignment not surely per lane
            changed = False
            for s in list(self.lane_vars):
                values = [self.inits[s], *self.writes.get(s, [])]
                if any(self.shape(v) != "varying" for v in values):
                    self.lane_vars.discard(s)
                    changed = True

    def _stmt(self, s: Any) -> None:
        if isinstance(s, ast.Block):
            for x in s.stmts:
                self._stmt(x)
        elif isinstance(s, ast.VarDecl):
            for d in s.declarators:
                if d.sym is not None:
                    self.inits[d.sym] = d.init
                    self._expr(d.init)
        elif isinstance(s, ast.ExprStmt):
            self._expr(s.expr)
        elif isinstance(s, ast.If):
            self._expr(s.cond)
            self._stmt(s.then)
            if s.other is not None:
                self._stmt(s.other)
        elif isinstance(s, ast.For):
            if s.init is not None:
                self._stmt(s.init)
            self._expr(s.cond)
            self._expr(s.step)
            self._stmt(s.body)
        elif isinstance(s, ast.Jump):
            self._expr(s.value)

    def _expr(self, e: Any) -> None:
        if not isinstance(e, ast.Expr):
            return
        if isinstance(e, ast.Assign):
            if isinstance(e.target, ast.Ident) and e.op == "=":
                self.writes.setdefault(e.target.sym, []).append(e.value)
        if isinstance(e, ast.Call) and e.kind == "user":
            for (q, _, _), a in zip(e.target.params, e.args, strict=True):
                if q in ("out", "inout"):
                    root = a
                    while isinstance(root, (ast.Field, ast.Index)):
                        root = root.base
                    if isinstance(root, ast.Ident):
                        self.unknown.add(root.sym)
        for attr in ("left", "right", "cond", "then", "other", "base", "index", "operand",
                     "target", "value"):
            self._expr(getattr(e, attr, None))
        for a in getattr(e, "args", None) or ():
            self._expr(a)

    def shape(self, e: ast.Expr | None) -> str | None:
        """``"varying"``, ``"uniform"`` or None for an expression (module docstring)."""
        if e is None:
            return None
        if e.const is not None:
            return "uniform"
        if isinstance(e, ast.Ident):
            sym = e.sym
            if sym.storage == "varying" or (sym.builtin and sym.name in _LANE_BUILTINS):
                return "varying"
            if sym.storage == "uniform" and not sym.builtin:
                return "uniform"
            return "varying" if sym in self.lane_vars else None
        if isinstance(e, (ast.Assign, ast.Comma, ast.Postfix)) or has_side_effects(e):
            return None
        if isinstance(e, ast.Call) and e.kind == "user":
            return None
        if isinstance(e, ast.Ternary):
            parts = [self.shape(x) for x in (e.cond, e.then, e.other)]
            if parts[0] == "varying" or parts[1] == parts[2] == "varying":
                return "varying"
            return "uniform" if all(p == "uniform" for p in parts) else None
        subs = [getattr(e, a, None) for a in ("left", "right", "base", "index", "operand")]
        subs = [x for x in subs if isinstance(x, ast.Expr)] + list(getattr(e, "args", None) or ())
        parts = [self.shape(x) for x in subs if not (x.type is not None and x.type.is_sampler)]
        if "varying" in parts:
            return "varying"  # broadcasting against one per-lane operand gives all lanes
        return "uniform" if parts and all(p == "uniform" for p in parts) else None
