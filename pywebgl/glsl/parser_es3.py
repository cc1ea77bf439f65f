"""The GLSL ES 3.00 grammar (The OpenGL ES Shading Language 3.00.6, section 9) as changes to
the 1.00 parser (``parser.Parser``).

What 3.00 adds and this parser takes: the 3.00 type keywords (``uint``, ``uvec*``, ``matCxR``,
the new samplers), ``layout(...)``, ``flat``/``smooth``/``centroid``, ``in``/``out`` at global
scope, uniform blocks (4.3.7), array types and array constructors (``float[3] a``,
``float[3](...)``, ``float[](...)``), ``.length()``, unsigned literals, ``switch`` with
``case``/``default`` labels (6.2).  Which combinations are legal is the checker's business
(``check_es3.py``): the parser records the qualifiers in order.
"""

from __future__ import annotations

from . import ast
from .parser import PARAM_QUALIFIERS, PRECISIONS, Parser
from .tokens import Token, TokenKind
from .types_es3 import BASIC_TYPE_KEYWORDS_ES3

STORAGE_ES3 = frozenset({"const", "uniform", "in", "out"})
INTERPOLATION = frozenset({"flat", "smooth"})
QUALIFIER_WORDS = STORAGE_ES3 | INTERPOLATION | {"centroid", "invariant", "layout"}


class ParserES3(Parser):
    def is_type_name(self, tok: Token) -> bool:
        if tok.kind is TokenKind.KEYWORD:
            return tok.text in BASIC_TYPE_KEYWORDS_ES3
        return super().is_type_name(tok)

    def is_declaration_start(self) -> bool:
        t = self.tok
        if t.kind is TokenKind.KEYWORD and t.text in QUALIFIER_WORDS:
            return True
        return super().is_declaration_start()

    # -- qualifiers ------------------------------------------------------------------------
    def parse_layout(self) -> dict[str, int | None]:
        """``layout(id, id = int, ...)`` (section 4.3.8); ids keep their spelling."""
        self.advance()
        self.expect_op("(")
        out: dict[str, int | None] = {}
        while True:
            nt = self.tok
            if nt.kind not in (TokenKind.IDENTIFIER, TokenKind.KEYWORD, TokenKind.RESERVED):
                raise self.error()
            self.advance()
            value = None
            if self.is_op("="):
                self.advance()
                vt = self.tok
                if vt.kind not in (TokenKind.INT_CONSTANT, TokenKind.UINT_CONSTANT):
                    raise self.error(vt, "invalid layout qualifier: only integer literals "
                                     "are allowed as values")
                self.advance()
                value = int(vt.value or 0)
            out[nt.text] = value
            if self.is_op(","):
                self.advance()
                continue
            break
        self.expect_op(")")
        return out

    def parse_qualifiers(self) -> tuple[list[str], dict[str, int | None] | None]:
        words: list[str] = []
        layout: dict[str, int | None] | None = None
        while self.tok.kind is TokenKind.KEYWORD and self.tok.text in QUALIFIER_WORDS:
            if self.tok.text == "layout":
                lay = self.parse_layout()
                layout = {**(layout or {}), **lay}
                words.append("layout")
                continue
            words.append(self.advance().text)
        return words, layout

    # -- declarations ----------------------------------------------------------------------
    def parse_declaration(self, global_scope: bool) -> ast.Stmt:
        start = self.tok
        if self.is_kw("precision"):
            return super().parse_declaration(global_scope)
        if self.is_kw("invariant"):
            nxt = self.peek()
            if nxt.kind is TokenKind.IDENTIFIER and not self.is_type_name(nxt):
                return super().parse_declaration(global_scope)
        words, layout = self.parse_qualifiers()
        storage = [w for w in words if w in STORAGE_ES3]
        qualifier = storage[0] if storage else None
        if len(storage) > 1:
            raise self.error(start, "only one storage qualifier is allowed")
        interp = next((w for w in words if w in INTERPOLATION), None)
        if self.is_op(";") and layout is not None and words == ["layout", qualifier] and \
                qualifier is not None:
            self.advance()
            return ast.LayoutDefault(start.line, qualifier, layout)
        if (qualifier in ("uniform", "in", "out") and self.tok.kind is TokenKind.IDENTIFIER
                and self.is_op("{", self.peek())):
            extra = [w for w in words if w not in ("layout", qualifier)]
            if extra:
                raise self.error(start, f"'{extra[0]}' is not allowed on an interface block")
            return self.parse_block_decl(start, qualifier, layout, global_scope)
        if self.tok.kind is TokenKind.KEYWORD and self.tok.text in PARAM_QUALIFIERS - {"in",
                                                                                     "out"}:
            raise self.error(self.tok, "qualifier not allowed here" if global_scope else
                             "syntax error")
        spec = self.parse_type_spec(array_ok=True)
        spec.array_size = self.parse_array_type_size()
        kw = dict(layout=layout, interpolation=interp, centroid="centroid" in words,
                  qualifier_words=tuple(words))
        invariant = "invariant" in words
        return self.parse_declaration_body(start, qualifier, spec, invariant, bool(words),
                                           global_scope, **kw)

    def parse_array_type_size(self) -> ast.Expr | None:
        """``float[3]`` and (constructors, initialized declarations) ``float[]``: an unsized
        type size is an ``IntLit`` of -1 the checker resolves from the initializer."""
        if not self.is_op("["):
            return None
        t = self.advance()
        if self.is_op("]"):
            self.advance()
            return ast.IntLit(t.line, -1)
        size = self.parse_conditional()
        self.expect_op("]")
        if self.is_op("["):
            raise self.error(self.tok, "arrays of arrays are not allowed in GLSL ES 3.00")
        return size

    def parse_declarator_rest(self, name_tok: Token) -> ast.Declarator:
        d = super().parse_declarator_rest(name_tok)
        if self.is_op("["):
            raise self.error(self.tok, "arrays of arrays are not allowed in GLSL ES 3.00")
        return d

    def parse_block_decl(self, start: Token, qualifier: str, layout: dict | None,
                         global_scope: bool) -> ast.Stmt:
        name = self.advance()
        if not global_scope:
            raise self.error(name, "interface blocks can only be declared at global scope")
        self.expect_op("{")
        self.enter()
        self.push()
        members: list[ast.VarDecl] = []
        if self.is_op("}"):
            raise self.error(self.tok, "interface blocks must have at least one member")
        while not self.is_op("}"):
            m_start = self.tok
            words, m_layout = self.parse_qualifiers()
            if self.is_kw("struct") or (self.tok.text in PRECISIONS and
                                        self.is_kw("struct", self.peek())):
                raise self.error(self.tok, "structure definitions are not allowed in "
                                 "interface blocks")
            spec = self.parse_type_spec(array_ok=True)
            spec.array_size = self.parse_array_type_size()
            decls = [self.parse_declarator_rest(self.expect_ident())]
            while self.is_op(","):
                self.advance()
                decls.append(self.parse_declarator_rest(self.expect_ident()))
            self.expect_op(";")
            storage = [w for w in words if w in STORAGE_ES3]
            members.append(ast.VarDecl(m_start.line, storage[0] if storage else None, spec,
                                       decls, "invariant" in words, layout=m_layout,
                                       qualifier_words=tuple(words)))
        self.advance()  # '}'
        self.pop()
        self.leave()
        instance = None
        size = None
        if self.tok.kind is TokenKind.IDENTIFIER:
            instance = self.advance().text
            if self.is_op("["):
                t = self.advance()
                size = ast.IntLit(t.line, -1) if self.is_op("]") else self.parse_conditional()
                self.expect_op("]")
            self.declare(instance, False)
        self.expect_op(";")
        return ast.InterfaceBlock(start.line, qualifier, name.text, members, instance, size,
                                  layout)

    # -- statements ------------------------------------------------------------------------
    def parse_statement(self) -> ast.Stmt:
        t = self.tok
        if t.kind is TokenKind.KEYWORD and t.text == "switch":
            self.enter()
            try:
                self.advance()
                self.expect_op("(")
                sel = self.parse_expression()
                self.expect_op(")")
                if not self.is_op("{"):
                    raise self.error()
                body = self.parse_block()
                return ast.Switch(t.line, sel, body)
            finally:
                self.leave()
        if t.kind is TokenKind.KEYWORD and t.text in ("case", "default"):
            self.advance()
            value = None
            if t.text == "case":
                value = self.parse_expression()
            self.expect_op(":")
            return ast.Case(t.line, value)
        return super().parse_statement()

    # -- expressions -----------------------------------------------------------------------
    def parse_primary(self) -> ast.Expr:
        t = self.tok
        if t.kind is TokenKind.UINT_CONSTANT:
            self.advance()
            return ast.UIntLit(t.line, int(t.value or 0))
        if self.is_type_name(t) and self.is_op("[", self.peek()):
            spec = self.parse_type_spec(array_ok=True)
            spec.array_size = self.parse_array_type_size()
            if not self.is_op("("):
                raise self.error()
            args = self.parse_call_args()
            return ast.Call(t.line, spec.name, args, spec)
        return super().parse_primary()

    def parse_postfix(self) -> ast.Expr:
        e = super().parse_postfix()
        # ``x.length()``: the 1.00 postfix loop stops at the '(' after a field name
        while isinstance(e, ast.Field) and e.name == "length" and self.is_op("("):
            self.advance()
            self.expect_op(")")
            e = ast.Length(e.line, e.base)
            if self.is_op(".") or self.is_op("[") or self.is_op("++") or self.is_op("--"):
                raise self.error(self.tok)
        return e
