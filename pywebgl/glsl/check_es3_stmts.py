"""GLSL ES 3.00 statement rules (The OpenGL ES Shading Language 3.00.6, section 6): ``switch``
(6.2) and loops of any shape (6.3, no Appendix A restriction in 3.00); mixed into
``check_es3.CheckerES3`` ahead of ``check.Checker``.
"""

from __future__ import annotations

from typing import Any

from . import ast


class StatementRules:
    """Methods overriding ``check.Checker``'s statement handling (``self`` is the checker)."""

    switch_depth: int

    def _stmt(self: Any, s: ast.Stmt) -> None:
        if isinstance(s, ast.Switch):
            self.switch_stmt(s)
        elif isinstance(s, ast.Case):
            self.err(s.line, "case" if s.value is not None else "default",
                     "case labels are only allowed directly inside a switch statement")
        elif isinstance(s, ast.While):
            self.push()
            self.loop_depth += 1
            try:
                if s.cond_decl is not None:
                    self.var_decl(s.cond_decl, False)
                    d = s.cond_decl.declarators[0]
                    if d.sym is not None and d.sym.type is not None and str(d.sym.type) != "bool":
                        self.err(s.line, "while", "boolean expression expected")
                elif s.cond is not None:
                    self.condition(s.cond, "while")
                self.sub(s.body)
            finally:
                self.loop_depth -= 1
                self.pop()
        elif isinstance(s, ast.DoWhile):
            self.loop_depth += 1
            try:
                self.sub(s.body)
            finally:
                self.loop_depth -= 1
            self.condition(s.cond, "do")
        elif isinstance(s, ast.InterfaceBlock):
            self.err(s.line, s.block_name, "interface blocks can only be declared at global "
                     "scope")
        else:
            super()._stmt(s)  # type: ignore[misc]

    def loop_plan(self: Any, s: ast.For) -> None:
        """Section 6.3: any init; condition (an expression or a declaration); step; body
        (Appendix A's loop restrictions are 1.00 only)."""
        return None

    def jump(self: Any, s: ast.Jump) -> None:
        if s.kind == "break" and self.switch_depth > 0:
            return
        super().jump(s)  # type: ignore[misc]

    def switch_stmt(self: Any, s: ast.Switch) -> None:
        """Section 6.2: an int or uint scalar selector; constant integral case labels of the
        selector's type, each value once, one ``default``; the body starts with a label."""
        t = self.expr(s.selector)
        if t is not None and not (t.is_scalar and t.kind in ("int", "uint")):
            self.err(s.line, "switch", "init-expression in a switch statement must be a "
                     "scalar integer")
            t = None
        stmts = s.body.stmts
        if stmts and not isinstance(stmts[0], ast.Case):
            self.err(stmts[0].line, "switch", "statement before the first label")
        if stmts and isinstance(stmts[-1], ast.Case):
            self.err(stmts[-1].line, "switch", "label at the end of a switch statement "
                     "(no statement after it)")
        seen: set[int] = set()
        has_default = False
        self.push()
        self.switch_depth += 1
        try:
            for x in stmts:
                if not isinstance(x, ast.Case):
                    self.stmt(x)
                    continue
                if x.value is None:
                    if has_default:
                        self.err(x.line, "default", "duplicate default label")
                    has_default = True
                    continue
                ct = self.expr(x.value)
                if ct is None:
                    continue
                if x.value.const is None or not (ct.is_scalar and ct.kind in ("int", "uint")):
                    self.err(x.line, "case", "case label must be a constant integer "
                             "expression")
                    continue
                if t is not None and ct != t:
                    self.err(x.line, "case", "case label type does not match the switch "
                             "selector's type")
                    continue
                v = int(x.value.const.reshape(-1)[0])
                if v in seen:
                    self.err(x.line, "case", f"duplicate case label '{v}'")
                seen.add(v)
        finally:
            self.switch_depth -= 1
            self.pop()
