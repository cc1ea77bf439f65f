"""The GLSL ES 1.00 preprocessor (spec section 3.4, WebGL 1.0 spec section 6 "GLSL constructs").

``preprocess(source, stage, extensions)`` -> ``PreprocessResult`` (see ``tokens.py``): the token
stream the parser reads, every token carrying the line (after ``#line``) and source-string
number it came from, plus the diagnostics, the ``#extension`` behaviours and the pragmas.

Passes:
1. size limit, newline normalisation (CR, LF and CRLF each end one line, section 3.1);
2. comments become whitespace (a newline inside a block comment still counts as a line but
   does not end a directive) and the WebGL character-set check runs on everything outside
   comments;
3. pp-tokens (``lexer.scan_pp_tokens``), split into lines; directive lines are executed, runs of
   text lines between directives are macro-expanded (C's hide-set algorithm, so no macro expands
   inside its own expansion) and classified into final tokens (``lexer.classify``).

Choices where the spec leaves room follow ANGLE (the compiler in Chrome and Firefox):
``#line L`` makes the *next* line L; a non-preprocessor token before ``#extension`` gives a
warning and the directive still counts, except a late ``disable``, which is an error;
undefined identifiers in ``#if`` are errors; macro names starting ``GL_`` are errors, names
containing ``__`` only a warning (section 3.4 says defining one "does not itself result in an
error"); ``GL_FRAGMENT_PRECISION_HIGH`` is 1 in both stages (section 4.5.4: "when defined, this
macro is available in both the vertex and fragment languages").

What the parser can rely on (the token-stream contract):
* ``tokens`` ends with exactly one EOF token, whose line is the last line of the source (the
  line after a trailing newline);
* ``defined`` is handled inside ``#if``/``#elif`` only; elsewhere it is an ordinary IDENTIFIER;
* RESERVED tokens are *not* reported here: the parser reports their use;
* the reserved operators of section 5.1 (``% ~ << >> & | ^`` and ``%= <<= >>= &= ^= |=``) arrive
  as ordinary OPERATOR tokens for the parser/checker to reject;
* bad constants (``1.0f``, ``08``, ``4294967296``) are reported here and still arrive as
  INT/FLOAT_CONSTANT tokens with value 0, so parsing can continue; a stray ``#`` is reported
  and arrives as OPERATOR ``#``;
* ``extensions`` maps GLSL extension names (``GL_OES_standard_derivatives``) to the behaviour
  the last valid ``#extension`` left, only for extensions the context enabled; ``all`` sets
  every such extension;
* ``diagnostics`` are in source order, lines already mapped through ``#line``.
"""

from __future__ import annotations

import gc
import re
from bisect import bisect_right
from dataclasses import dataclass

from pywebgl.limits import (
    MAX_IDENTIFIER_LENGTH,
    MAX_MACRO_DEPTH,
    MAX_MACRO_EXPANSION_TOKENS,
    MAX_SOURCE_BYTES,
    MAX_TOKENS,
)

from .lexer import (
    LINE_BUMP,
    PP_TOKEN_RE,
    TOKEN_CACHE,
    TOKEN_CACHE_ES3,
    PPToken,
    classify_all,
    make_token,
    parse_int_literal,
    scan_pp_tokens,
    tuples_to_pp_tokens,
)
from .lexer_es3 import MAX_IDENTIFIER_LENGTH_ES3
from .tokens import Diagnostic, PreprocessResult, Token, TokenKind

# WebGL extension name (getExtension) -> GLSL #extension name / macro.
SUPPORTED_EXTENSIONS: dict[str, str] = {
    "OES_standard_derivatives": "GL_OES_standard_derivatives",
    "WEBGL_draw_buffers": "GL_EXT_draw_buffers",
    "EXT_frag_depth": "GL_EXT_frag_depth",
    "EXT_shader_texture_lod": "GL_EXT_shader_texture_lod",
    "WEBGL_multi_draw": "GL_ANGLE_multi_draw",  # gl_DrawID (builtins.MULTI_DRAW_EXTENSION)
}
BEHAVIOURS = ("require", "enable", "warn", "disable")

# Total tokens macro substitution may produce for one shader before we give up, and how deeply
# macro arguments may nest (each level is a recursive expansion): pywebgl.limits.
MAX_EXPANSION_TOKENS = MAX_MACRO_EXPANSION_TOKENS
MAX_DIAGNOSTICS = 500
MAX_EXPR_DEPTH = 100  # parentheses/unary operators nested in one #if expression

_CHARSET_MESSAGES = ("invalid character", "illegal character")
_DIRECTIVE_RE = re.compile(r"[ \t\v\f\x01]*#")
_BLANK = " \t\v\f\x01"
_COMMENT_RE = re.compile(r"//[^\n]*|/\*.*?\*/|/\*", re.DOTALL)
_NEWLINES_RE = re.compile(r"\r\n?")


@dataclass
class _Macro:
    name: str
    params: tuple[str, ...] | None  # None: object-like
    body: list[PPToken]
    predefined: bool = False
    dynamic: str = ""  # "__LINE__" / "__FILE__": value computed at the use

    def signature(self) -> tuple:
        # Section 3.4 via C: a redefinition must have the same parameters and the same
        # replacement tokens with the same whitespace separation.
        return (
            self.params,
            tuple((t.text, t.space if i else False) for i, t in enumerate(self.body)),
        )


class _Abort(Exception):
    """Internal: stop preprocessing (budget exhausted); never escapes ``preprocess``."""


class _Preprocessor:
    def __init__(self, stage: str, extensions: frozenset[str], max_version: int = 100) -> None:
        self.stage = stage
        self.max_version = max_version  # 300: a WebGL 2 context also takes "#version 300 es"
        # WebGL 2.0 section 4.1: identifiers of up to 1024 characters, in either version
        self.ident_limit = MAX_IDENTIFIER_LENGTH_ES3 if max_version >= 300 else \
            MAX_IDENTIFIER_LENGTH
        self.diags: list[Diagnostic] = []
        self.phys: list[int] = []  # physical line of each diagnostic, for the final ordering
        # (first physical line, line delta, string number) from each #line on, for remapping
        # the diagnostics of the comment/character-set pass, which runs before directives
        self.segments: list[tuple[int, int, int]] = [(1, 0, 0)]
        self.string = 0
        self.line_delta = 0  # reported line = physical line + line_delta
        self.macros: dict[str, _Macro] = {}
        self.ext_behaviour: dict[str, str] = {}
        self.pragmas: list[str] = []
        self.version = 100
        self.seen_anything = False  # any directive or token so far (for #version)
        self.seen_code = False  # any non-preprocessor token so far (for #extension)
        self.budget = MAX_EXPANSION_TOKENS
        self.token_count = 0  # pp-tokens of text lines so far (limits.MAX_TOKENS)
        self.invocation: PPToken | None = None  # the macro use being expanded, for errors
        self.depth = 0
        self.charset_lines: set[int] = set()
        self.fn_macros_defined = False  # a function-like macro was ever defined
        self.enabled_glsl_ext = {
            glsl for webgl, glsl in SUPPORTED_EXTENSIONS.items() if webgl in extensions
        }
        one = [PPToken("num", "1", 0)]
        for name, body in (
            ("GL_ES", one),
            ("GL_FRAGMENT_PRECISION_HIGH", one),
            ("__VERSION__", [PPToken("num", "100", 0)]),
        ):
            self.macros[name] = _Macro(name, None, body, predefined=True)
        for name in ("__LINE__", "__FILE__"):
            self.macros[name] = _Macro(name, None, [], predefined=True, dynamic=name)
        for glsl in self.enabled_glsl_ext:
            self.macros[glsl] = _Macro(glsl, None, one, predefined=True)

    # -- diagnostics -------------------------------------------------------------------------
    def report(self, severity: str, phys_line: int, token: str, message: str) -> None:
        if message.startswith(_CHARSET_MESSAGES):  # one character-set error per line
            if phys_line in self.charset_lines:
                return
            self.charset_lines.add(phys_line)
        if len(self.diags) < MAX_DIAGNOSTICS:
            self.phys.append(phys_line)
            self.diags.append(
                Diagnostic(severity, self.string, phys_line + self.line_delta, token, message)
            )
        elif len(self.diags) == MAX_DIAGNOSTICS:
            self.phys.append(phys_line)
            self.diags.append(
                Diagnostic("ERROR", self.string, phys_line + self.line_delta, "",
                           "too many errors, giving up")
            )
            raise _Abort

    def error(self, phys_line: int, token: str, message: str) -> None:
        self.report("ERROR", phys_line, token, message)

    def limit(self, phys_line: int, token: str, message: str, occurrence: int = 1) -> None:
        """An implementation limit was hit at ``token`` (its ``occurrence``-th on the line):
        report it with a column hint and stop preprocessing."""
        n = len(self.diags)
        self.error(phys_line, token, message)
        if len(self.diags) > n:
            self.diags[-1].locate = (phys_line, token, occurrence, True)
        raise _Abort

    def warning(self, phys_line: int, token: str, message: str) -> None:
        self.report("WARNING", phys_line, token, message)

    # -- pass 1: line continuation -------------------------------------------------------------
    def splice_lines(self, src: str) -> str:
        """Remove each backslash-newline (C translation phase 2).  GLSL ES 1.00 has no line
        continuation, but the WebGL 1.0 spec (section "Supported GLSL Constructs", since 2021)
        requires it, and ANGLE splices in every shader version.  The removed newlines come back
        as LINE_BUMPs at the end of the logical line, so later lines keep their numbers."""
        lines = src.split("\n")
        out: list[str] = []
        pending: list[str] = []
        for ln in lines:
            if ln.endswith("\\"):
                pending.append(ln[:-1])
                continue
            if pending:
                out.append("".join(pending) + ln + LINE_BUMP * len(pending))
                pending = []
            else:
                out.append(ln)
        if pending:  # a backslash-newline right before the end of the source
            out.append("".join(pending) + LINE_BUMP * (len(pending) - 1))
        return "\n".join(out)

    @staticmethod
    def _lines(src: str, start: int, end: int) -> int:
        return src.count("\n", start, end) + src.count(LINE_BUMP, start, end)

    # -- pass 2: comments and the character set ----------------------------------------------
    def strip_comments(self, src: str) -> str:
        pieces: list[str] = []
        pos = 0
        line = 1
        for m in _COMMENT_RE.finditer(src):
            start = m.start()
            pieces.append(self.clean(src, pos, start, line))
            line += self._lines(src, pos, start)
            text = m.group()
            if text == "/*":  # no terminator: the comment runs to the end of the source
                self.error(line, "/*", "unterminated /* comment")
                pieces.append(" " + LINE_BUMP * self._lines(src, start, len(src)))
                pos = len(src)
                break
            if text.startswith("/*"):
                n = text.count("\n") + text.count(LINE_BUMP)
                pieces.append(" " + LINE_BUMP * n)
                line += n
            else:  # a // comment: only spliced lines can hide in it
                n = text.count(LINE_BUMP)
                pieces.append(" " + LINE_BUMP * n)
                line += n
            pos = m.end()
        if pos < len(src):
            pieces.append(self.clean(src, pos, len(src), line))
        return "".join(pieces)

    def clean(self, src: str, start: int, end: int, line: int) -> str:
        """``src[start:end]``, text outside comments.  Characters outside the GLSL ES set are
        left in place: they become "other" pp-tokens, an error only where they reach the
        compiler (see ``lexer.classify``), as in ANGLE."""
        return src[start:end]

    # -- pass 3 ------------------------------------------------------------------------------
    def run(self, text: str) -> list[Token]:
        out: list[Token] = []
        # conditional stack entries: [kind, phys_line, skip_block, skip_group, found_valid,
        #                              found_else]
        self.cond: list[list] = []
        block: list[str] = []  # text lines since the last directive
        block_line = 1
        phys = 1
        # ANGLE processes directives met while collecting a function-like macro's arguments
        # (undefined in C): then the block goes on past the directive, whose line is left
        # blank.  ``inv`` tracks that state over the block's lines (only once such macros
        # exist, so sources without them pay nothing).
        inv = (0, False)
        for ln in text.split("\n"):
            if _DIRECTIVE_RE.match(ln):
                if block and inv[0] == 0:
                    self.emit_block("\n".join(block), block_line, out)
                    block = []
                    inv = (0, False)
                if block:
                    block.append(LINE_BUMP * ln.count(LINE_BUMP))
                self.directive(scan_pp_tokens(ln, phys))
                self.seen_anything = True
            elif not self.skipping():
                if not block:
                    block_line = phys
                block.append(ln)
                if self.fn_macros_defined:
                    inv = self.scan_invocation(ln, inv)
                if not self.seen_code and ln.strip(_BLANK):
                    self.seen_anything = self.seen_code = True
            elif block:
                block.append(LINE_BUMP * ln.count(LINE_BUMP))
            phys += 1
            if LINE_BUMP in ln:
                phys += ln.count(LINE_BUMP)
        if block:
            self.emit_block("\n".join(block), block_line, out)
        for entry in self.cond:
            self.error(entry[1], "#" + entry[0],
                       "unterminated conditional directive (#endif missing)")
        out.append(Token(TokenKind.EOF, "", phys - 1 + self.line_delta, self.string))
        return out

    def scan_invocation(self, line: str, state: tuple[int, bool]) -> tuple[int, bool]:
        """Advance (paren depth inside a function-like macro call, macro name just seen) over
        one line; depth > 0 at a directive means the call's arguments continue past it."""
        macros = self.macros
        depth, want_paren = state
        for _ws, ident, _num, op, nl, _other in PP_TOKEN_RE.findall(line):
            if nl:
                continue
            if depth:
                if op == "(":
                    depth += 1
                elif op == ")":
                    depth -= 1
                continue
            if want_paren and op == "(":
                depth = 1
                want_paren = False
                continue
            m = macros.get(ident) if ident else None
            want_paren = m is not None and m.params is not None
        return depth, want_paren

    def emit_block(self, text: str, line: int, out: list[Token]) -> None:
        """Classify the tokens of a run of text lines, straight from the scanner's tuples; from
        the first macro name on, hand the rest to the macro expander."""
        items = PP_TOKEN_RE.findall(text)
        count = len(items) - text.count("\n")  # every item but the newlines is a token
        if self.token_count + count > MAX_TOKENS:
            self.too_many_tokens(items, line, MAX_TOKENS - self.token_count)
        self.token_count += count
        macros = self.macros
        delta, string = self.line_delta, self.string
        cache = TOKEN_CACHE_ES3 if self.version == 300 else TOKEN_CACHE  # (keywords differ)
        make = make_token
        append = out.append
        for i, (ws, ident, num, op, nl, other) in enumerate(items):
            start_line = line
            if ws and LINE_BUMP in ws:  # a multi-line comment (or a splice) before this token
                line += ws.count(LINE_BUMP)
            if nl:
                line += 1
                continue
            tok = ident or op or num or other
            hit = cache.get(tok)
            if hit is not None and not (ident and ident in macros):
                append(make(hit[0], tok, line + delta, string, hit[1]))
                continue
            if ident and ident in macros:
                self.emit(tuples_to_pp_tokens(items, i, start_line), out)
                return
            kind = "id" if ident else "op" if op else "num" if num else "other"
            self.emit([PPToken(kind, tok, line, bool(ws))], out)
        if len(cache) > 200_000:
            cache.clear()

    def too_many_tokens(self, items: list[tuple[str, ...]], line: int, allowed: int) -> None:
        """Report the first token of the block beyond ``limits.MAX_TOKENS``."""
        seen = 0
        on_line: dict[str, int] = {}
        for ws, ident, num, op, nl, other in items:
            if ws and LINE_BUMP in ws:
                line += ws.count(LINE_BUMP)
                on_line = {}
            if nl:
                line += 1
                on_line = {}
                continue
            tok = ident or op or num or other
            on_line[tok] = on_line.get(tok, 0) + 1
            seen += 1
            if seen > allowed:
                self.limit(line, tok, f"too many tokens (limit {MAX_TOKENS})", on_line[tok])
        raise _Abort  # pragma: no cover - the caller counted more than allowed

    def skipping(self) -> bool:
        if not self.cond:
            return False
        top = self.cond[-1]
        return top[2] or top[3]

    # -- macro expansion ---------------------------------------------------------------------
    def emit(self, toks: list[PPToken], out: list[Token]) -> None:
        if any(t.kind == "id" and t.text in self.macros for t in toks):
            toks = self.expand(toks)
        new: list[Diagnostic] = []
        out.extend(classify_all(toks, self.line_delta, self.string, new, self.version == 300,
                                self.ident_limit))
        for d in new:
            self.report(d.severity, d.line - self.line_delta, d.token, d.message)
        if len(out) > MAX_TOKENS:  # macros expanded the text past the limit
            t = out[MAX_TOKENS]
            self.limit(t.line - self.line_delta, t.text,
                       f"too many tokens after macro expansion (limit {MAX_TOKENS})")

    def remap(self, first: int, last: int) -> None:
        """Give diagnostics[first:last], reported with physical lines before any directive ran,
        the line and string numbers that #line directives assign to those lines."""
        starts = [seg[0] for seg in self.segments]
        for i in range(first, last):
            d = self.diags[i]
            _, delta, string = self.segments[bisect_right(starts, self.phys[i]) - 1]
            d.line, d.string = self.phys[i] + delta, string

    def ordered_diagnostics(self) -> list[Diagnostic]:
        order = sorted(range(len(self.diags)), key=self.phys.__getitem__)
        return [self.diags[i] for i in order]

    def expand(self, toks: list[PPToken]) -> list[PPToken]:
        """Prosser's hide-set expansion of a token list (no #/## in GLSL ES)."""
        self.depth += 1
        try:
            if self.depth > MAX_MACRO_DEPTH:
                line = toks[0].line if toks else 0
                self.limit(line, toks[0].text if toks else "",
                           f"macro arguments nested too deeply (limit {MAX_MACRO_DEPTH})")
            return self._expand(toks)
        finally:
            self.depth -= 1

    def _expand(self, toks: list[PPToken]) -> list[PPToken]:
        stack = toks[::-1]  # next token at the end
        out: list[PPToken] = []
        macros = self.macros
        while stack:
            t = stack.pop()
            if t.kind != "id" or t.text not in macros or t.text in t.hide:
                out.append(t)
                continue
            m = macros[t.text]
            if not t.hide and self.depth == 1:  # a macro named in the text itself
                self.invocation = t
            if m.dynamic:
                if m.dynamic == "__LINE__":
                    value = t.line + self.line_delta
                else:
                    value = self.string
                out.append(PPToken("num", str(value), t.line, t.space, t.hide))
                continue
            if m.params is None:
                hide = t.hide | {m.name}
                body = [b.copy(t.line, hide) for b in m.body]
                if body:
                    body[0].space = t.space
                self.spend(len(body), t)
                stack.extend(reversed(body))
                continue
            # function-like: needs '(' next, else it is an ordinary identifier
            if not stack or stack[-1].kind != "op" or stack[-1].text != "(":
                out.append(t)
                continue
            stack.pop()
            args: list[list[PPToken]] = [[]]
            level = 0
            closing: PPToken | None = None
            while stack:
                a = stack.pop()
                if a.kind == "op":
                    if a.text == "(":
                        level += 1
                    elif a.text == ")":
                        if level == 0:
                            closing = a
                            break
                        level -= 1
                    elif a.text == "," and level == 0:
                        args.append([])
                        continue
                args[-1].append(a)
            if closing is None:
                self.error(t.line, t.text, "unterminated macro invocation")
                continue
            if not m.params and len(args) == 1 and not args[0]:
                args = []
            if len(args) != len(m.params):
                few = len(args) < len(m.params)
                self.error(t.line, t.text,
                           f"macro '{m.name}' {'needs' if few else 'takes'} {len(m.params)} "
                           f"argument(s) but {len(args)} given")
                continue
            hide = (t.hide & closing.hide) | {m.name}
            expanded: dict[str, list[PPToken]] = {}
            body: list[PPToken] = []
            for b in m.body:
                if b.kind == "id" and b.text in m.params:
                    if b.text not in expanded:
                        expanded[b.text] = self.expand(args[m.params.index(b.text)])
                    rep = expanded[b.text]
                    first = True
                    for r in rep:
                        body.append(r.copy(t.line, r.hide | hide, b.space if first else None))
                        first = False
                else:
                    body.append(b.copy(t.line, hide))
            if body:
                body[0].space = t.space
            self.spend(len(body), t)
            stack.extend(reversed(body))
        return out

    def spend(self, n: int, t: PPToken) -> None:
        self.budget -= n + 1
        if self.budget < 0:
            outer = self.invocation or t
            self.limit(outer.line, outer.text,
                       f"macro expansion exceeds {MAX_EXPANSION_TOKENS} tokens, giving up")

    # -- directives --------------------------------------------------------------------------
    def directive(self, ln: list[PPToken]) -> None:
        hash_line = ln[0].line
        if len(ln) == 1:
            return  # the null directive
        if not self.skipping():
            for t in ln:  # ANGLE's tokenizer: identifiers beyond 256 characters
                if t.kind == "id" and len(t.text) > self.ident_limit:
                    self.error(t.line, t.text[:32] + "...", "token too long")
                    return
        name_tok = ln[1]
        name = name_tok.text if name_tok.kind == "id" else ""
        args = ln[2:]
        if name in ("if", "ifdef", "ifndef"):
            self.d_if(name, name_tok, args)
            return
        if name in ("else", "elif", "endif"):
            getattr(self, "d_" + name)(name_tok, args)
            return
        if self.skipping():
            return
        handler = getattr(self, "d_" + name, None) if name in _DIRECTIVES else None
        if handler is None:
            self.error(hash_line, name_tok.text, "invalid directive name")
            return
        handler(name_tok, args)

    def d_version(self, name_tok: PPToken, args: list[PPToken]) -> None:
        line = name_tok.line
        if self.seen_anything:
            self.error(line, "version", "#version directive must occur before anything else")
            return
        if not args or args[0].kind != "num":
            self.error(line, "version", "invalid #version directive")
            return
        value, _ = parse_int_literal(args[0].text)
        if value == 300 and self.max_version >= 300:
            # GLSL ES 3.00.6 section 3.4: "#version 300 es"; the profile is required.  As in
            # ANGLE (conformance2/glsl3/misplaced-version-directive) it must be on the first
            # line: not even a comment or a newline before it
            if name_tok.line != 1:
                self.error(line, "version", "#version 300 es must be on the first line")
                return
            if len(args) < 2 or args[1].text != "es":
                self.error(line, args[0].text, "versions above 100 require the 'es' profile")
                return
            if len(args) > 2:
                self.error(args[2].line, args[2].text, "unexpected token after #version 300 es")
                return
            self.version = 300
            self.macros["__VERSION__"] = _Macro("__VERSION__", None, [PPToken("num", "300", 0)],
                                                predefined=True)
            return
        if value != 100:
            accepted = "100 and 300" if self.max_version >= 300 else "100"
            webgl = "WebGL 2.0" if self.max_version >= 300 else "WebGL 1.0"
            self.error(line, args[0].text,
                       f"version number {args[0].text} not supported ({webgl} accepts "
                       f"{accepted})")
            return
        if len(args) > 1:
            self.error(args[1].line, args[1].text, "unexpected token after #version 100")
            return
        self.version = 100

    def d_define(self, name_tok: PPToken, args: list[PPToken]) -> None:
        if not args or args[0].kind != "id":
            tok = args[0] if args else name_tok
            self.error(tok.line, tok.text if args else "define", "invalid macro name")
            return
        mt = args[0]
        name = mt.text
        existing = self.macros.get(name)
        if existing is not None and existing.predefined:
            self.error(mt.line, name, "predefined macro cannot be redefined")
            return
        if name.startswith("GL_"):
            self.error(mt.line, name, "macro names beginning with 'GL_' are reserved")
            return
        if name == "defined":
            self.error(mt.line, name, "'defined' cannot be used as a macro name")
            return
        if "__" in name:
            self.warning(mt.line, name, "macro names containing '__' are reserved")
        rest = args[1:]
        params: tuple[str, ...] | None = None
        if rest and rest[0].kind == "op" and rest[0].text == "(" and not rest[0].space:
            plist: list[str] = []
            i = 1
            ok = False
            if i < len(rest) and rest[i].text == ")":
                ok, i = True, i + 1
            else:
                while i < len(rest):
                    p = rest[i]
                    if p.kind != "id":
                        break
                    if p.text in plist:
                        self.error(p.line, p.text, "duplicate macro parameter name")
                        return
                    plist.append(p.text)
                    i += 1
                    if i < len(rest) and rest[i].text == ",":
                        i += 1
                        if i < len(rest) and rest[i].text == ")":  # "(a, )": ANGLE's parser
                            ok, i = True, i + 1  # takes a trailing comma
                            break
                        continue
                    if i < len(rest) and rest[i].text == ")":
                        ok, i = True, i + 1
                    break
            if not ok:
                bad = rest[i] if i < len(rest) else rest[-1]
                self.error(bad.line, bad.text, "invalid macro parameter list")
                return
            params = tuple(plist)
            rest = rest[i:]
        macro = _Macro(name, params, [PPToken(t.kind, t.text, 0, t.space) for t in rest])
        if existing is not None and existing.signature() != macro.signature():
            self.error(mt.line, name, "macro redefined differently")
            return
        self.macros[name] = macro
        if macro.params is not None:
            self.fn_macros_defined = True

    def d_undef(self, name_tok: PPToken, args: list[PPToken]) -> None:
        if not args or args[0].kind != "id":
            tok = args[0] if args else name_tok
            self.error(tok.line, tok.text if args else "undef", "invalid macro name")
            return
        m = self.macros.get(args[0].text)
        if m is not None and m.predefined:
            self.error(args[0].line, args[0].text, "predefined macro cannot be undefined")
            return
        if len(args) > 1:
            self.error(args[1].line, args[1].text, "unexpected token after #undef")
            return
        self.macros.pop(args[0].text, None)

    # conditionals ----------------------------------------------------------------------------
    def d_if(self, kind: str, name_tok: PPToken, args: list[PPToken]) -> None:
        entry = [kind, name_tok.line, False, False, False, False]
        if self.skipping():
            entry[2] = True  # inside a skipped group: the whole block is skipped, unparsed
        else:
            if kind == "if":
                value = self.eval_condition(name_tok, args)
            else:
                value = self.eval_ifdef(name_tok, args)
                if kind == "ifndef":
                    value = not value
            entry[3] = not value
            entry[4] = bool(value)
        self.cond.append(entry)

    def d_elif(self, name_tok: PPToken, args: list[PPToken]) -> None:
        if not self.cond:
            self.error(name_tok.line, "elif", "#elif without #if")
            return
        top = self.cond[-1]
        if top[2]:
            return
        if top[5]:
            self.error(name_tok.line, "elif", "#elif after #else")
            return
        if top[4]:
            top[3] = True  # an earlier group was taken: not even evaluated
            return
        value = self.eval_condition(name_tok, args)
        top[3] = not value
        top[4] = bool(value)

    def d_else(self, name_tok: PPToken, args: list[PPToken]) -> None:
        if not self.cond:
            self.error(name_tok.line, "else", "#else without #if")
            return
        top = self.cond[-1]
        if top[2]:
            return
        if top[5]:
            self.error(name_tok.line, "else", "#else after #else")
            return
        top[5] = True
        top[3] = top[4]
        top[4] = True
        if args:
            self.error(args[0].line, args[0].text, "unexpected token after #else")

    def d_endif(self, name_tok: PPToken, args: list[PPToken]) -> None:
        if not self.cond:
            self.error(name_tok.line, "endif", "#endif without #if")
            return
        self.cond.pop()
        if args:  # checked in skipped groups too, as ANGLE does
            self.error(args[0].line, args[0].text, "unexpected token after #endif")

    def eval_ifdef(self, name_tok: PPToken, args: list[PPToken]) -> bool:
        if not args or args[0].kind != "id":
            tok = args[0] if args else name_tok
            self.error(tok.line, tok.text, "#ifdef/#ifndef needs a macro name")
            return False
        if len(args) > 1:
            self.error(args[1].line, args[1].text, "unexpected token after macro name")
        return args[0].text in self.macros

    def eval_condition(self, name_tok: PPToken, args: list[PPToken]) -> bool:
        toks = self.replace_defined(args)
        if toks is None:
            return False
        toks = self.expand(toks)
        for t in toks:  # 'defined' produced by a macro: undefined in C, an error in ANGLE
            if t.kind == "id" and t.text == "defined":
                self.error(t.line, t.text, "unexpected token after conditional expression")
                return False
        if not toks:
            self.error(name_tok.line, name_tok.text, "missing expression in #" + name_tok.text)
            return False
        value = _ExprEval(self, toks, name_tok).parse()
        return bool(value)

    def replace_defined(self, toks: list[PPToken]) -> list[PPToken] | None:
        out: list[PPToken] = []
        i = 0
        n = len(toks)
        while i < n:
            t = toks[i]
            if t.kind == "id" and t.text == "defined":
                j = i + 1
                paren = j < n and toks[j].text == "("
                if paren:
                    j += 1
                if j >= n or toks[j].kind != "id":
                    bad = toks[j] if j < n else t
                    self.error(bad.line, bad.text, "'defined' needs a macro name")
                    return None
                value = toks[j].text in self.macros
                j += 1
                if paren:
                    if j >= n or toks[j].text != ")":
                        bad = toks[j] if j < n else toks[j - 1]
                        self.error(bad.line, bad.text, "missing ')' after 'defined(name'")
                        return None
                    j += 1
                out.append(PPToken("num", "1" if value else "0", t.line, t.space))
                i = j
                continue
            out.append(t)
            i += 1
        return out

    # other directives --------------------------------------------------------------------------
    def d_error(self, name_tok: PPToken, args: list[PPToken]) -> None:
        msg = " ".join(t.text for t in args)
        self.error(name_tok.line, "#error", msg)

    def d_pragma(self, name_tok: PPToken, args: list[PPToken]) -> None:
        # Section 3.4: unrecognised pragmas are ignored; we record every one for the compiler
        # (e.g. "STDGL invariant(all)", "optimize(off)", "debug(on)").  As in ANGLE, the
        # known "optimize(x)" / "debug(x)" must say on or off.
        known = bool(args) and args[0].text in ("optimize", "debug")
        if known and (len(args) == 1 or (
                len(args) == 4 and args[1].text == "(" and args[3].text == ")" and
                args[2].kind == "id" and args[2].text not in ("on", "off"))):
            bad = args[2] if len(args) == 4 else args[0]
            self.error(bad.line, bad.text, "invalid pragma value - 'on' or 'off' expected")
        text = ""
        for t in args:
            text += (" " if t.space and text else "") + t.text
        self.pragmas.append(text)

    def d_extension(self, name_tok: PPToken, args: list[PPToken]) -> None:
        line = name_tok.line
        if (len(args) != 3 or args[0].kind != "id" or args[1].text != ":"
                or args[2].kind != "id"):
            bad = args[0].text if args else "extension"
            self.error(line, bad,
                       "invalid #extension directive (expected '#extension name : behavior')")
            return
        name, behaviour = args[0].text, args[2].text
        if behaviour not in BEHAVIOURS:
            self.error(args[2].line, behaviour, "invalid extension behavior")
            return
        if self.seen_code:
            # Section 3.4: "#extension directives must occur before any non-preprocessor
            # tokens".  For WebGL 1.0 shaders ANGLE only warns and honours the directive, except
            # a late 'disable', which it rejects: code before it may already use the extension.
            if behaviour == "disable":
                self.error(line, "extension", "#extension ... : disable must occur before any "
                           "non-preprocessor tokens")
                return
            self.warning(line, "extension",
                         "extension directive should occur before any non-preprocessor tokens")
        if name == "all":
            if behaviour in ("require", "enable"):
                self.error(args[2].line, behaviour,
                           "behavior 'require' or 'enable' cannot be used with 'all'")
                return
            for glsl in self.enabled_glsl_ext:
                self.ext_behaviour[glsl] = behaviour
            return
        if name in self.enabled_glsl_ext:
            self.ext_behaviour[name] = behaviour
            return
        if behaviour == "require":
            self.error(args[0].line, name, "extension is not supported")
        elif behaviour in ("enable", "warn"):
            self.warning(args[0].line, name, "extension is not supported")

    def d_line(self, name_tok: PPToken, args: list[PPToken]) -> None:
        toks = self.expand(args)
        if not toks:
            self.error(name_tok.line, "line", "invalid #line directive")
            return
        # section 3.4: "#line line" / "#line line source-string-number", both constant
        # integer expressions; we accept one or two primary-expression values.
        ev = _ExprEval(self, toks, name_tok)
        line_no = ev.parse_partial()
        if ev.failed:
            return
        string_no = None
        if not ev.at_end():
            string_no = ev.parse_partial()
            if ev.failed:
                return
            if not ev.at_end():
                t = ev.toks[ev.pos]
                self.error(t.line, t.text, "unexpected token in #line directive")
                return
        # Negative numbers are not rejected: ANGLE accepts "#line -1" silently; but numbers
        # beyond INT_MAX are an "integer overflow", and so is a line whose successor would be.
        wide = [t for t in toks if t.kind == "num" and (parse_int_literal(t.text)[0] or 0) < 0]
        if wide or line_no >= 0x7FFFFFFF:
            t = wide[0] if wide else name_tok
            self.error(t.line, t.text, "integer overflow")
            return
        # ANGLE (and GLSL ES 3.00): the line after the directive has number line_no.
        self.line_delta = line_no - (name_tok.line + 1)
        if string_no is not None:
            self.string = string_no
        self.segments.append((name_tok.line + 1, self.line_delta, self.string))


_DIRECTIVES = frozenset(
    ["define", "undef", "error", "pragma", "extension", "version", "line"]
)

# binary operators of #if expressions: precedence (higher binds tighter), as in C
_BINARY = {
    "||": 1, "&&": 2, "|": 3, "^": 4, "&": 5, "==": 6, "!=": 6,
    "<": 7, ">": 7, "<=": 7, ">=": 7, "<<": 8, ">>": 8, "+": 9, "-": 9, "*": 10, "/": 10, "%": 10,
}  # fmt: skip


def _wrap32(v: int) -> int:
    v &= 0xFFFFFFFF
    return v - 0x100000000 if v & 0x80000000 else v


class _ExprEval:
    """Integer constant expressions of #if/#elif/#line (section 3.4: C's operators on integer
    literals; division by zero is an error; && and || short-circuit error reporting)."""

    def __init__(self, pp: _Preprocessor, toks: list[PPToken], where: PPToken) -> None:
        self.pp = pp
        self.toks = toks
        self.pos = 0
        self.where = where
        self.failed = False
        self.depth = 0

    def fail(self, tok: PPToken | None, msg: str) -> int:
        if not self.failed:
            self.failed = True
            t = tok or self.where
            self.pp.error(t.line, t.text if tok else "#" + self.where.text, msg)
        return 0

    def too_deep(self, tok: PPToken) -> int:
        """The #if nesting limit: reported with a column hint (its occurrence on the line)."""
        n = len(self.pp.diags)
        self.fail(tok, f"preprocessor expression nested too deeply (limit {MAX_EXPR_DEPTH})")
        if len(self.pp.diags) > n:
            k = sum(1 for t in self.toks[: self.pos + 1] if t.text == tok.text
                    and t.line == tok.line)
            self.pp.diags[-1].locate = (tok.line, tok.text, k, True)
        return 0

    def at_end(self) -> bool:
        return self.pos >= len(self.toks)

    def parse(self) -> int:
        v = self.parse_partial()
        if not self.failed and not self.at_end():
            t = self.toks[self.pos]
            self.fail(t, "unexpected token in preprocessor expression")
        return 0 if self.failed else v

    def parse_partial(self) -> int:
        # Section 3.4 lists no ?: (nor comma) for #if, and ANGLE rejects them
        return self.binary(1, True)

    def binary(self, min_prec: int, live: bool) -> int:
        left = self.unary(live)
        while not self.failed and not self.at_end():
            t = self.toks[self.pos]
            prec = _BINARY.get(t.text) if t.kind == "op" else None
            if prec is None or prec < min_prec:
                break
            self.pos += 1
            op = t.text
            if op == "&&":
                right = self.binary(prec + 1, live and bool(left))
                left = int(bool(left) and bool(right))
                continue
            if op == "||":
                right = self.binary(prec + 1, live and not left)
                left = int(bool(left) or bool(right))
                continue
            right = self.binary(prec + 1, live)
            if self.failed:
                return 0
            left = self.apply(op, left, right, t, live)
        return left

    def apply(self, op: str, a: int, b: int, t: PPToken, live: bool) -> int:
        if op in ("/", "%"):
            if b == 0:
                if live:
                    return self.fail(t, "division by zero in preprocessor expression")
                return 0
            q = abs(a) // abs(b)
            if (a < 0) != (b < 0):
                q = -q
            return _wrap32(q if op == "/" else a - q * b)  # C truncates towards zero
        if op in ("<<", ">>"):
            if b < 0 or b > 31:
                if live:
                    return self.fail(t, "shift by a negative amount or by 32 or more")
                return 0
            # ANGLE shifts right as unsigned: -1 >> 1 is 0x7fffffff
            return _wrap32(a << b) if op == "<<" else _wrap32((a & 0xFFFFFFFF) >> b)
        r = {
            "+": lambda: a + b, "-": lambda: a - b, "*": lambda: a * b,
            "<": lambda: int(a < b), ">": lambda: int(a > b), "<=": lambda: int(a <= b),
            ">=": lambda: int(a >= b), "==": lambda: int(a == b), "!=": lambda: int(a != b),
            "&": lambda: a & b, "^": lambda: a ^ b, "|": lambda: a | b,
        }[op]()  # fmt: skip
        return _wrap32(r)

    def unary(self, live: bool) -> int:
        if self.at_end():
            return self.fail(None, "unexpected end of preprocessor expression")
        t = self.toks[self.pos]
        if t.kind == "op" and t.text in ("+", "-", "~", "!"):
            self.depth += 1
            if self.depth > MAX_EXPR_DEPTH:
                return self.too_deep(t)
            self.pos += 1
            v = self.unary(live)
            self.depth -= 1
            if t.text == "-":
                return _wrap32(-v)
            if t.text == "~":
                return _wrap32(~v)
            if t.text == "!":
                return int(not v)
            return v
        if t.kind == "op" and t.text == "(":
            self.depth += 1
            if self.depth > MAX_EXPR_DEPTH:
                return self.too_deep(t)
            self.pos += 1
            v = self.binary(1, live)
            self.depth -= 1
            if self.failed:
                return 0
            if self.at_end() or self.toks[self.pos].text != ")":
                return self.fail(self.toks[self.pos] if not self.at_end() else None,
                                 "missing ')' in preprocessor expression")
            self.pos += 1
            return v
        if t.kind == "num":
            self.pos += 1
            text = t.text
            if text[-1:] in ("u", "U") and len(text) > 1:  # ANGLE's #if takes a 'u' suffix
                text = text[:-1]
            value, err = parse_int_literal(text)
            if value is None:
                return self.fail(t, err or "preprocessor expressions allow only integer constants")
            return value
        if t.kind == "id":
            if not live:  # in a short-circuited operand ANGLE ignores it, like x / 0
                self.pos += 1
                return 0
            return self.fail(t, "undefined identifier in preprocessor expression")
        return self.fail(t, "unexpected token in preprocessor expression")


def preprocess(
    source: str, stage: str, extensions: frozenset[str] = frozenset(), max_version: int = 100
) -> PreprocessResult:
    """Preprocess one GLSL ES shader; never raises.  ``stage`` is "vertex" or "fragment";
    ``extensions`` are the WebGL extension names enabled on the context; ``max_version``
    300 accepts ``#version 300 es`` (WebGL 2), which the result's ``version`` reports."""
    pp = _Preprocessor(stage, frozenset(extensions), max_version)
    # Hundreds of thousands of small acyclic objects: the cyclic GC would rescan the growing
    # heap again and again (more than half the run time on a 1 MB source), so pause it.
    gc_was_enabled = gc.isenabled()
    gc.disable()
    try:
        if not isinstance(source, str):
            pp.error(1, "", "shader source is not a string")
            return _result(pp, [Token(TokenKind.EOF, "", 1, 0)])
        nbytes = len(source) if source.isascii() else len(source.encode("utf-8", "surrogatepass"))
        if nbytes > MAX_SOURCE_BYTES:
            pp.diags.append(_too_long(source))
            pp.phys.append(1)
            return _result(pp, [Token(TokenKind.EOF, "", 1, 0)])
        text = _NEWLINES_RE.sub("\n", source) if "\r" in source else source
        if "\x00" in text:  # Chromium hands ANGLE a C string: the source ends at a NUL
            text = text[: text.index("\x00")]
        if LINE_BUMP in text:  # our line marker: the user's is just an invalid character
            text = text.replace(LINE_BUMP, "\x02")
        if "\\\n" in text:
            text = pp.splice_lines(text)
        text = pp.strip_comments(text)
        n_pre = len(pp.diags)
        try:
            tokens = pp.run(text)
        finally:
            pp.remap(0, n_pre)
    except _Abort:
        tokens = [Token(TokenKind.EOF, "", 1, 0)]
    except RecursionError:  # defensive: the passes above are iterative or depth-bounded
        pp.diags.append(Diagnostic("ERROR", 0, 1, "", "shader too deeply nested"))
        pp.phys.append(1)
        tokens = [Token(TokenKind.EOF, "", 1, 0)]
    finally:
        if gc_was_enabled:
            gc.enable()
    return _result(pp, tokens)


def _too_long(source: str) -> Diagnostic:
    """The source-length limit, reported where the first byte beyond it lies."""
    head = source.encode("utf-8", "surrogatepass")[:MAX_SOURCE_BYTES]
    end = len(head.decode("utf-8", "ignore"))
    line = source.count("\n", 0, end) + 1
    column = end - (source.rfind("\n", 0, end) + 1) + 1
    return Diagnostic("ERROR", 0, line, "", f"shader source is larger than {MAX_SOURCE_BYTES} "
                      "bytes", column)


def _result(pp: _Preprocessor, tokens: list[Token]) -> PreprocessResult:
    return PreprocessResult(
        tokens=tokens,
        diagnostics=pp.ordered_diagnostics(),
        version=pp.version,
        extensions=dict(pp.ext_behaviour),
        pragmas=pp.pragmas,
    )
