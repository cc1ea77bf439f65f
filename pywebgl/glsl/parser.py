"""Recursive-descent parser for GLSL ES 1.00 (grammar of spec section 9) -> ``ast`` nodes.

Binary operators use precedence climbing (one Python frame per precedence level is avoided so
that deep expressions cost few frames); every nesting construct (parentheses, unary operators,
calls, blocks, nested statements) counts towards ``limits.MAX_NESTING_DEPTH`` and deeper input
stops with a clear diagnostic instead of a RecursionError.

Like ANGLE and glslang, parsing stops at the first syntax error (``'x' : syntax error``); the
semantic checker, which runs only on a complete tree, reports as many errors as it can.

GLSL's grammar needs to know which identifiers name types (``S x;`` vs ``S * x;``): the parser
keeps a scoped table of struct names, shadowed by variable and function names (section 4.2.2).
"""

from __future__ import annotations

from typing import Any

from pywebgl.limits import MAX_NESTING_DEPTH

from . import ast
from .tokens import Diagnostic, PreprocessResult, Token, TokenKind

BASIC_TYPE_KEYWORDS = frozenset(
    "void float int bool vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 mat2 mat3 mat4 "
    "sampler2D samplerCube".split()
)
PRECISIONS = frozenset({"lowp", "mediump", "highp"})
STORAGE = frozenset({"const", "attribute", "uniform", "varying"})
PARAM_QUALIFIERS = frozenset({"in", "out", "inout"})
ASSIGN_OPS = frozenset({"=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "^=", "|="})

# Parentheses and unary operators each count one nesting level here but cost ANGLE nothing
# (parentheses) or one tree level (checked by check.tree_too_deep at 256): Chromium accepts
# 1000 nested parentheses and 250 nested "-(", so the parser allows 4x the nominal depth.
PARSER_NESTING_LIMIT = 4 * MAX_NESTING_DEPTH
MAX_TREE_DEPTH = 4 * MAX_NESTING_DEPTH

# Binary operator precedence (section 5.1; larger binds tighter).
BINARY_PREC: dict[str, int] = {
    "||": 1, "^^": 2, "&&": 3, "|": 4, "^": 5, "&": 6, "==": 7, "!=": 7,
    "<": 8, ">": 8, "<=": 8, ">=": 8, "<<": 9, ">>": 9, "+": 10, "-": 10,
    "*": 11, "/": 11, "%": 11,
}  # fmt: skip


class ParseError(Exception):
    def __init__(self, diag: Diagnostic) -> None:
        super().__init__(diag.format())
        self.diag = diag


class Parser:
    def __init__(self, tokens: list[Token]) -> None:
        if not tokens or tokens[-1].kind is not TokenKind.EOF:
            last = tokens[-1] if tokens else None
            tokens = list(tokens) + [Token(TokenKind.EOF, "", last.line if last else 1,
                                           last.string if last else 0)]
        self.toks = tokens
        # source-string number of each line (``#line L S``), for the checker's diagnostics
        self.line_strings: dict[int, int] = {}
        for t in tokens:
            if t.string:
                self.line_strings.setdefault(t.line, t.string)
        self.pos = 0
        self.depth = 0
        # scope stack: name -> True (type name) / False (shadowing non-type)
        self.scopes: list[dict[str, bool]] = [{}]

    # -- token helpers -------------------------------------------------------------------
    @property
    def tok(self) -> Token:
        return self.toks[self.pos]

    def peek(self, k: int = 1) -> Token:
        i = min(self.pos + k, len(self.toks) - 1)
        return self.toks[i]

    def advance(self) -> Token:
        t = self.toks[self.pos]
        if t.kind is not TokenKind.EOF:
            self.pos += 1
        return t

    def is_op(self, text: str, tok: Token | None = None) -> bool:
        t = tok or self.tok
        return t.kind is TokenKind.OPERATOR and t.text == text

    def is_kw(self, text: str, tok: Token | None = None) -> bool:
        t = tok or self.tok
        return t.kind is TokenKind.KEYWORD and t.text == text

    def error(self, tok: Token | None = None, message: str = "syntax error") -> ParseError:
        t = tok or self.tok
        text = t.text if t.kind is not TokenKind.EOF else ""
        if t.kind is TokenKind.EOF and message == "syntax error":
            message = "syntax error: unexpected end of file"
        return ParseError(Diagnostic("ERROR", t.string, t.line, text, message))

    def expect_op(self, text: str) -> Token:
        if not self.is_op(text):
            raise self.error()
        return self.advance()

    def expect_ident(self) -> Token:
        t = self.tok
        if t.kind is TokenKind.RESERVED:
            raise self.error(t, "Illegal use of reserved word")
        if t.kind is not TokenKind.IDENTIFIER:
            raise self.error()
        return self.advance()

    def limit_error(self, tok: Token, message: str) -> ParseError:
        """An implementation-limit error; its column is found later in the source
        (``diagnostics.locate``) from the occurrence of ``tok`` on its line."""
        err = self.error(tok, message)
        i = self.pos
        while i > 0 and self.toks[i] is not tok:
            i -= 1
        occurrence = 1
        j = i - 1
        while j >= 0 and self.toks[j].line == tok.line:
            occurrence += self.toks[j].text == tok.text
            j -= 1
        err.diag.locate = (tok.line, tok.text, occurrence, False)
        return err

    def enter(self) -> None:
        self.depth += 1
        if self.depth > PARSER_NESTING_LIMIT:
            raise self.limit_error(self.tok, f"too deeply nested (limit {PARSER_NESTING_LIMIT})")

    def chain_limit(self, chain: int, tok: Token) -> None:
        """Left-deep chains (``a+b+c``, ``a,b,c``, ``a[0][0]``) deepen the tree without
        nesting the parser; the checker and code generator recurse on them, so bound them."""
        if chain + self.depth > MAX_TREE_DEPTH:
            raise self.limit_error(tok, f"expression too complex (more than {MAX_TREE_DEPTH} "
                                   "nested operations)")

    def leave(self) -> None:
        self.depth -= 1

    # -- scopes ---------------------------------------------------------------------------
    def push(self) -> None:
        self.scopes.append({})

    def pop(self) -> None:
        self.scopes.pop()

    def declare(self, name: str, is_type: bool) -> None:
        self.scopes[-1][name] = is_type

    def is_type_name(self, tok: Token) -> bool:
        if tok.kind is TokenKind.KEYWORD:
            return tok.text in BASIC_TYPE_KEYWORDS
        if tok.kind is TokenKind.IDENTIFIER:
            for scope in reversed(self.scopes):
                if tok.text in scope:
                    return scope[tok.text]
        return False

    def starts_type(self, tok: Token) -> bool:
        return self.is_type_name(tok) or self.is_kw("struct", tok)

    # -- translation unit -------------------------------------------------------------------
    def parse_unit(self) -> ast.TranslationUnit:
        decls: list[ast.Stmt] = []
        while self.tok.kind is not TokenKind.EOF:
            if self.is_op(";"):  # a stray ';' at global scope: not in the grammar (ANGLE too)
                raise self.error()
            decls.append(self.parse_external())
        return ast.TranslationUnit(decls)

    def parse_external(self) -> ast.Stmt:
        return self.parse_declaration(global_scope=True)

    # -- declarations -----------------------------------------------------------------------
    def parse_declaration(self, global_scope: bool) -> ast.Stmt:
        start = self.tok
        if self.is_kw("precision"):
            self.advance()
            prec = self.tok
            if prec.kind is not TokenKind.KEYWORD or prec.text not in PRECISIONS:
                raise self.error()
            self.advance()
            t = self.tok
            if not self.is_type_name(t) or t.kind is not TokenKind.KEYWORD:
                raise self.error()
            self.advance()
            self.expect_op(";")
            return ast.PrecisionDecl(start.line, prec.text, t.text)
        invariant = False
        if self.is_kw("invariant"):
            nxt = self.peek()
            if nxt.kind is TokenKind.IDENTIFIER and not self.is_type_name(nxt):
                # invariant redeclaration: invariant a;  (section 4.6.1; ANGLE's grammar takes
                # one name only: "invariant a, b;" is a syntax error at the comma)
                self.advance()
                t = self.expect_ident()
                names = [(t.text, t.line)]
                self.expect_op(";")
                return ast.InvariantDecl(start.line, names)
            self.advance()
            invariant = True
        qualifier = None
        if self.tok.kind is TokenKind.KEYWORD and self.tok.text in STORAGE:
            qualifier = self.advance().text
        elif self.tok.kind is TokenKind.KEYWORD and self.tok.text in PARAM_QUALIFIERS:
            raise self.error(self.tok, "qualifier not allowed here" if global_scope else
                             "syntax error")
        spec = self.parse_type_spec()
        return self.parse_declaration_body(start, qualifier, spec, invariant,
                                           qualifier is not None or invariant, global_scope)

    def parse_declaration_body(self, start: Token, qualifier: str | None, spec: ast.TypeSpec,
                               invariant: bool, qualified: bool, global_scope: bool,
                               **kw: Any) -> ast.Stmt:
        """What follows a declaration's type: ``;`` (a struct or an empty declaration), a
        function definition or prototype, or declarators up to ``;``.  ``qualified``: any
        qualifier was written; ``kw``: the ES 3.00 VarDecl fields."""
        if self.is_op(";"):
            self.advance()
            if spec.struct is not None and not qualified:
                return ast.StructDecl(start.line, spec)
            return ast.VarDecl(start.line, qualifier, spec, [], invariant, **kw)
        decls: list[ast.Declarator] = []
        # An empty single_declaration may head an init_declarator_list: "float, a = 0.0;" and
        # "struct S { ... }, s;" (GLSL ES 1.00 grammar, section 9: init_declarator_list).
        if not self.is_op(","):
            name_tok = self.expect_ident()
            if self.is_op("("):
                if not global_scope:
                    raise self.error(self.tok, "function definitions are only allowed at "
                                     "global scope")
                if qualified:
                    raise self.error(name_tok, "qualifier not allowed on a function return "
                                     "type" if qualifier != "const" else "syntax error")
                return self.parse_function(spec, name_tok)
            decls.append(self.parse_declarator_rest(name_tok))
        while self.is_op(","):
            self.advance()
            decls.append(self.parse_declarator_rest(self.expect_ident()))
        self.expect_op(";")
        return ast.VarDecl(start.line, qualifier, spec, decls, invariant, **kw)

    def parse_declarator_rest(self, name_tok: Token) -> ast.Declarator:
        d = ast.Declarator(name_tok.text, name_tok.line)
        if self.is_op("["):
            self.advance()
            if self.is_op("]"):
                d.unsized_array = True
            else:
                d.array_size = self.parse_conditional()
            self.expect_op("]")
        if self.is_op("="):
            self.advance()
            d.init = self.parse_assignment()
        self.declare(d.name, False)
        return d

    def parse_array_type_size(self) -> ast.Expr | None:
        """``float[2] x`` (GLSL ES 3.00 syntax) in a parameter or struct member: ANGLE accepts
        it there in ES 1.00 shaders too (not in other declarations)."""
        if not self.is_op("["):
            return None
        self.advance()
        size = self.parse_conditional()
        self.expect_op("]")
        return size

    def parse_type_spec(self, array_ok: bool = False) -> ast.TypeSpec:
        t = self.tok
        precision = None
        if t.kind is TokenKind.KEYWORD and t.text in PRECISIONS:
            precision = t.text
            self.advance()
            t = self.tok
        if self.is_kw("struct"):
            s = self.parse_struct()
            return ast.TypeSpec(s.name, t.line, precision, s)
        if not self.is_type_name(t):
            if t.kind is TokenKind.RESERVED:
                raise self.error(t, "Illegal use of reserved word")
            raise self.error()
        self.advance()
        spec = ast.TypeSpec(t.text, t.line, precision)
        if self.is_op("[") and not array_ok:
            # ``float[3] x`` is GLSL ES 3.00 syntax
            raise self.error(self.tok)
        return spec

    def parse_struct(self) -> ast.StructSpec:
        kw = self.advance()  # 'struct'
        name = ""
        if self.tok.kind in (TokenKind.IDENTIFIER, TokenKind.RESERVED):
            name = self.expect_ident().text
        self.expect_op("{")
        self.enter()
        spec = ast.StructSpec(name, kw.line)
        if self.is_op("}"):
            raise self.error(self.tok, "struct declarations must have at least one member")
        while not self.is_op("}"):
            if self.tok.kind is TokenKind.KEYWORD and (self.tok.text in STORAGE or
                                                        self.tok.text in PARAM_QUALIFIERS or
                                                        self.tok.text == "invariant"):
                raise self.error(self.tok, "qualifiers are not allowed on struct members")
            nested = self.peek(1) if self.tok.text in PRECISIONS else self.tok
            if self.is_kw("struct", nested):
                # ANGLE (WebGL): "Embedded struct definitions are not allowed"
                raise self.error(nested, "Embedded struct definitions are not allowed")
            ftype = self.parse_type_spec(array_ok=True)
            type_size = self.parse_array_type_size()
            members = []
            while True:
                nt = self.expect_ident()
                size = type_size
                if self.is_op("[") and type_size is None:
                    self.advance()
                    if self.is_op("]"):
                        raise self.error(self.tok, "unsized array in struct member")
                    size = self.parse_conditional()
                    self.expect_op("]")
                members.append((nt.text, size, nt.line))
                if self.is_op(","):
                    self.advance()
                    continue
                break
            self.expect_op(";")
            spec.fields.append((ftype, members))
        self.advance()  # '}'
        self.leave()
        if name:
            self.declare(name, True)
        return spec

    def parse_function(self, ret: ast.TypeSpec, name_tok: Token) -> ast.FunctionDecl:
        self.declare(name_tok.text, False)
        self.expect_op("(")
        params: list[ast.Param] = []
        self.push()
        if self.is_kw("void") and self.is_op(")", self.peek()):
            self.advance()
        elif not self.is_op(")"):
            while True:
                params.append(self.parse_param())
                if self.is_op(","):
                    self.advance()
                    continue
                break
        self.expect_op(")")
        body = None
        if self.is_op("{"):
            body = self.parse_block(scoped=False)
        else:
            self.expect_op(";")
        self.pop()
        return ast.FunctionDecl(name_tok.line, ret, name_tok.text, params, body)

    def parse_param(self) -> ast.Param:
        start = self.tok
        const = False
        qual = "in"
        if self.is_kw("const"):
            self.advance()
            const = True
        if self.tok.kind is TokenKind.KEYWORD and self.tok.text in PARAM_QUALIFIERS:
            qual = self.advance().text
        if self.tok.kind is TokenKind.KEYWORD and self.tok.text in STORAGE:
            raise self.error(self.tok, "qualifier not allowed on function parameters")
        spec = self.parse_type_spec(array_ok=True)
        size = self.parse_array_type_size()
        name = None
        line = start.line
        if self.tok.kind in (TokenKind.IDENTIFIER, TokenKind.RESERVED):
            nt = self.expect_ident()
            name = nt.text
            line = nt.line
            self.declare(name, False)
        if self.is_op("[") and size is None:
            self.advance()
            size = self.parse_conditional()
            self.expect_op("]")
        return ast.Param(qual, const, spec, name, line, size)

    # -- statements -------------------------------------------------------------------------
    def parse_block(self, scoped: bool = True) -> ast.Block:
        t = self.expect_op("{")
        self.enter()
        if scoped:
            self.push()
        stmts = []
        while not self.is_op("}"):
            if self.tok.kind is TokenKind.EOF:
                raise self.error()
            stmts.append(self.parse_statement())
        self.advance()
        if scoped:
            self.pop()
        self.leave()
        return ast.Block(t.line, stmts, scoped)

    def is_declaration_start(self) -> bool:
        t = self.tok
        if t.kind is TokenKind.KEYWORD:
            if t.text in STORAGE or t.text in PRECISIONS or t.text in ("precision", "invariant",
                                                                       "struct"):
                return True
            if t.text in PARAM_QUALIFIERS:
                return True
        if self.is_type_name(t):
            # ``vec3(1.0);`` and ``S(1.0).x`` are expression statements (constructors)
            return not self.is_op("(", self.peek())
        return False

    def parse_statement(self) -> ast.Stmt:
        t = self.tok
        self.enter()
        try:
            if self.is_op("{"):
                return self.parse_block()
            if self.is_op(";"):
                self.advance()
                return ast.EmptyStmt(t.line)
            if t.kind is TokenKind.KEYWORD:
                kw = t.text
                if kw == "if":
                    return self.parse_if()
                if kw == "for":
                    return self.parse_for()
                if kw == "while":
                    self.advance()
                    self.expect_op("(")
                    self.push()
                    cond, decl = self.parse_condition()
                    self.expect_op(")")
                    body = self.parse_substatement()
                    self.pop()
                    return ast.While(t.line, cond, decl, body)
                if kw == "do":
                    self.advance()
                    body = self.parse_substatement()
                    if not self.is_kw("while"):
                        raise self.error()
                    self.advance()
                    self.expect_op("(")
                    cond = self.parse_expression()
                    self.expect_op(")")
                    self.expect_op(";")
                    return ast.DoWhile(t.line, body, cond)
                if kw in ("break", "continue", "discard"):
                    self.advance()
                    self.expect_op(";")
                    return ast.Jump(t.line, kw)
                if kw == "return":
                    self.advance()
                    value = None
                    if not self.is_op(";"):
                        value = self.parse_expression()
                    self.expect_op(";")
                    return ast.Jump(t.line, "return", value)
                if kw == "else":
                    raise self.error()
            if self.is_declaration_start():
                return self.parse_declaration(global_scope=False)
            e = self.parse_expression()
            self.expect_op(";")
            return ast.ExprStmt(t.line, e)
        finally:
            self.leave()

    def parse_substatement(self) -> ast.Stmt:
        """Body of if/for/while: a new scope even without braces (section 6.1 / 4.2.2)."""
        if self.is_op("{"):
            return self.parse_block()
        self.push()
        s = self.parse_statement()
        self.pop()
        return s

    def parse_if(self) -> ast.If:
        t = self.advance()
        self.expect_op("(")
        cond = self.parse_expression()
        self.expect_op(")")
        then = self.parse_substatement()
        other = None
        if self.is_kw("else"):
            self.advance()
            other = self.parse_substatement()
        return ast.If(t.line, cond, then, other)

    def parse_condition(self) -> tuple[ast.Expr | None, ast.VarDecl | None]:
        if self.starts_type(self.tok) and not self.is_op("(", self.peek()):
            spec = self.parse_type_spec()
            nt = self.expect_ident()
            self.expect_op("=")
            init = self.parse_assignment()
            d = ast.Declarator(nt.text, nt.line, None, init)
            self.declare(nt.text, False)
            return None, ast.VarDecl(nt.line, None, spec, [d])
        return self.parse_expression(), None

    def parse_for(self) -> ast.For:
        t = self.advance()
        self.expect_op("(")
        self.push()
        init: ast.Stmt | None
        if self.is_op(";"):
            self.advance()
            init = None
        elif self.is_declaration_start():
            init = self.parse_declaration(global_scope=False)
        else:
            e = self.parse_expression()
            self.expect_op(";")
            init = ast.ExprStmt(e.line, e)
        cond = decl = None
        if not self.is_op(";"):
            cond, decl = self.parse_condition()
        self.expect_op(";")
        step = None
        if not self.is_op(")"):
            step = self.parse_expression()
        self.expect_op(")")
        # the body does not open a new scope of its own for names declared in the init
        # (section 6.3: the for-init scope encloses the body; a redeclaration in a
        # brace-less body is still a new nested scope)
        body = self.parse_substatement()
        self.pop()
        return ast.For(t.line, init, cond, decl, step, body)

    # -- expressions ------------------------------------------------------------------------
    def parse_expression(self) -> ast.Expr:
        e = self.parse_assignment()
        chain = 0
        while self.is_op(","):
            t = self.advance()
            r = self.parse_assignment()
            e = ast.Comma(t.line, e, r)
            chain += 1
            self.chain_limit(chain, t)
        return e

    def parse_assignment(self) -> ast.Expr:
        left = self.parse_conditional()
        t = self.tok
        if t.kind is TokenKind.OPERATOR and t.text in ASSIGN_OPS:
            self.advance()
            self.enter()
            value = self.parse_assignment()
            self.leave()
            return ast.Assign(t.line, t.text, left, value)
        return left

    def parse_conditional(self) -> ast.Expr:
        cond = self.parse_binary(1)
        if self.is_op("?"):
            t = self.advance()
            self.enter()
            a = self.parse_expression()
            self.expect_op(":")
            b = self.parse_assignment()
            self.leave()
            return ast.Ternary(t.line, cond, a, b)
        return cond

    def parse_binary(self, min_prec: int) -> ast.Expr:
        left = self.parse_unary()
        chain = 0
        while True:
            t = self.tok
            if t.kind is not TokenKind.OPERATOR:
                return left
            prec = BINARY_PREC.get(t.text)
            if prec is None or prec < min_prec:
                return left
            self.advance()
            self.enter()
            right = self.parse_binary(prec + 1)
            self.leave()
            left = ast.Binary(t.line, t.text, left, right)
            chain += 1
            self.chain_limit(chain, t)

    def parse_unary(self) -> ast.Expr:
        t = self.tok
        if t.kind is TokenKind.OPERATOR and t.text in ("+", "-", "!", "~", "++", "--"):
            self.advance()
            self.enter()
            operand = self.parse_unary()
            self.leave()
            return ast.Unary(t.line, t.text, operand)
        return self.parse_postfix()

    def parse_postfix(self) -> ast.Expr:
        e = self.parse_primary()
        chain = 0
        while True:
            t = self.tok
            if self.is_op("["):
                self.advance()
                self.enter()
                idx = self.parse_expression()
                self.leave()
                self.expect_op("]")
                e = ast.Index(t.line, e, idx)
            elif self.is_op("."):
                self.advance()
                nt = self.tok
                if nt.kind not in (TokenKind.IDENTIFIER, TokenKind.RESERVED):
                    raise self.error()
                self.advance()
                e = ast.Field(nt.line, e, nt.text)
            elif self.is_op("++") or self.is_op("--"):
                self.advance()
                e = ast.Postfix(t.line, t.text, e)
            else:
                return e
            chain += 1
            self.chain_limit(chain, t)

    def parse_call_args(self) -> list[ast.Expr]:
        self.expect_op("(")
        self.enter()
        args: list[ast.Expr] = []
        if self.is_kw("void") and self.is_op(")", self.peek()):
            self.advance()
        elif not self.is_op(")"):
            while True:
                args.append(self.parse_assignment())
                if self.is_op(","):
                    self.advance()
                    continue
                break
        self.expect_op(")")
        self.leave()
        return args

    def parse_primary(self) -> ast.Expr:
        t = self.tok
        k = t.kind
        if k is TokenKind.INT_CONSTANT:
            self.advance()
            return ast.IntLit(t.line, int(t.value or 0))
        if k is TokenKind.FLOAT_CONSTANT:
            self.advance()
            return ast.FloatLit(t.line, float(t.value or 0.0))
        if k is TokenKind.BOOL_CONSTANT:
            self.advance()
            return ast.BoolLit(t.line, bool(t.value))
        if self.is_op("("):
            self.advance()
            self.enter()
            e = self.parse_expression()
            self.leave()
            self.expect_op(")")
            return e
        if self.is_type_name(t) or self.is_kw("struct", t):
            if self.is_kw("struct", t):
                raise self.error()
            spec = self.parse_type_spec()
            if not self.is_op("("):
                raise self.error()
            args = self.parse_call_args()
            return ast.Call(t.line, spec.name, args, spec)
        if k is TokenKind.IDENTIFIER:
            self.advance()
            if self.is_op("("):
                args = self.parse_call_args()
                return ast.Call(t.line, t.text, args, None)
            return ast.Ident(t.line, t.text)
        if k is TokenKind.RESERVED:
            raise self.error(t, "Illegal use of reserved word")
        raise self.error()


def parse_tokens(tokens: list[Token], parser_cls: type | None = None
                 ) -> tuple[ast.TranslationUnit | None, list[Diagnostic]]:
    """Parse a token stream; returns (tree or None, diagnostics).  The tree's
    ``line_strings`` maps a line to its source-string number where that is not 0.
    ``parser_cls``: ``Parser`` or a dialect's subclass (``parser_es3.ParserES3``)."""
    p = (parser_cls or Parser)(tokens)
    try:
        tree = p.parse_unit()
    except ParseError as e:
        return None, [e.diag]
    tree.line_strings = p.line_strings
    return tree, []


def preprocess(source: str, stage: str, extensions: frozenset[str], max_version: int = 100
               ) -> PreprocessResult:
    """The real preprocessor (``preprocess.py``); kept here so callers import one front end."""
    from .preprocess import preprocess as real

    return real(source, stage, extensions, max_version)
