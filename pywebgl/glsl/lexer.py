"""GLSL ES 1.00 lexical rules (spec section 3): preprocessing tokens and their final classification.

Two layers, both regex driven so that a megabyte of source scans in well under a second:

* ``scan_pp_tokens(text)`` cuts comment-free text into *preprocessing tokens* (identifiers,
  pp-numbers, punctuators, newlines) for ``preprocess.py``;
* ``classify(pp_token, ...)`` turns a token that survived preprocessing into a ``tokens.Token``:
  keyword (section 3.6), reserved keyword (3.6, an error to use), boolean/integer/float constant
  (4.1.3, 4.1.4) or operator (5.1), reporting lexical errors as ``Diagnostic`` objects.

Nothing here raises for any input.
"""

from __future__ import annotations

import re
import struct

from pywebgl.limits import MAX_IDENTIFIER_LENGTH

from .lexer_es3 import KEYWORDS_ES3, RESERVED_ES3, unsigned_literal
from .tokens import Diagnostic, Token, TokenKind

# Section 3.6: keywords of GLSL ES 1.00 (``true``/``false`` become BOOL_CONSTANT tokens).
KEYWORDS: frozenset[str] = frozenset(
    """
    attribute const uniform varying break continue do for while if else in out inout
    float int void bool true false lowp mediump highp precision invariant discard return
    mat2 mat3 mat4 vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 sampler2D samplerCube
    struct
    """.split()
)

# Section 3.6: "The following are the keywords reserved for future use. Using them will result
# in an error."
RESERVED: frozenset[str] = frozenset(
    """
    asm class union enum typedef template this packed goto switch default inline noinline
    volatile public static extern external interface flat long short double half fixed
    unsigned superp input output hvec2 hvec3 hvec4 dvec2 dvec3 dvec4 fvec2 fvec3 fvec4
    sampler1D sampler3D sampler1DShadow sampler2DShadow sampler2DRect sampler3DRect
    sampler2DRectShadow sizeof cast namespace using
    """.split()
) | {"samplerExternalOES"}  # ANGLE lexes it as a type (OES_EGL_image_external, not in WebGL)

# Section 5.1 plus the reserved operators (% ~ << >> & | ^ and their assignments), which the
# lexer still produces so the parser can say "reserved operator"; '#' appears only in
# directives.  Longest first, so the regex alternation is maximal munch.
OPERATORS: tuple[str, ...] = (
    "<<=", ">>=",
    "++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "^^",
    "+=", "-=", "*=", "/=", "%=", "&=", "^=", "|=",
    "+", "-", "*", "/", "%", "<", ">", "=", "!", "~", "&", "|", "^", "?", ":", ";", ",", ".",
    "(", ")", "[", "]", "{", "}", "#",
)  # fmt: skip

# Section 3.1: the GLSL ES source character set.  Anything else outside a comment is an error
# (WebGL 1.0 spec, "Characters Outside the GLSL Source Character Set").
SOURCE_CHARSET = (
    "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_"
    ".+-/*%<>[](){}^|&~=!:;,?#"
    " \t\v\f\r\n"
)
INVALID_CHAR_RE = re.compile("[^" + re.escape(SOURCE_CHARSET) + "]")

# '\x01' is the preprocessor's marker for "a newline inside a block comment": whitespace that
# advances the line counter without ending a directive.
LINE_BUMP = "\x01"

# One match per token, its leading whitespace included (findall gives plain tuples, which is
# about twice as fast as a match object per token and per whitespace run).
PP_TOKEN_RE = re.compile(
    r"([ \t\v\f\x01]*)(?:"
    r"([A-Za-z_][A-Za-z0-9_]*)"  # identifier
    # pp-number (as in C, so "1.0f" or "08" is one bad token rather than two good ones);
    # a hex prefix does not take "e+" so that 0x1e+1 is 0x1e + 1.
    r"|(0[xX][0-9A-Za-z_]*|\.?[0-9](?:[eE][+-]|[0-9A-Za-z_.])*)"
    r"|(" + "|".join(re.escape(op) for op in OPERATORS) + r")"
    r"|(\n)"
    r"|([^ \t\v\f\x01]))",
    re.DOTALL,
)

DECIMAL_RE = re.compile(r"[1-9][0-9]*\Z")
OCTAL_RE = re.compile(r"0[0-7]*\Z")
HEX_RE = re.compile(r"0[xX][0-9a-fA-F]+\Z")
FLOAT_RE = re.compile(r"(?:[0-9]+\.[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?\Z|[0-9]+[eE][+-]?[0-9]+\Z")
FLOAT_MAX = struct.unpack("<f", b"\xff\xff\x7f\x7f")[0]
FLOAT_ROUNDS_TO_INF = 3.4028235677973366e38  # FLOAT_MAX + half an ulp: float32 rounds to inf


class PPToken:
    """A preprocessing token.  ``line`` is the physical line (before ``#line``), ``space`` says
    whether whitespace preceded it, ``hide`` is the macro hide set (names that must not expand
    again in this token; section 3.4 follows C here)."""

    __slots__ = ("kind", "text", "line", "space", "hide")

    def __init__(
        self,
        kind: str,
        text: str,
        line: int,
        space: bool = False,
        hide: frozenset[str] = frozenset(),
    ) -> None:
        self.kind = kind  # "id" | "num" | "op" | "other"
        self.text = text
        self.line = line
        self.space = space
        self.hide = hide

    def copy(self, line: int, hide: frozenset[str], space: bool | None = None) -> PPToken:
        return PPToken(self.kind, self.text, line, self.space if space is None else space, hide)

    def __repr__(self) -> str:  # pragma: no cover - debugging aid
        return f"PPToken({self.kind}, {self.text!r}, {self.line})"


def scan_pp_tokens(text: str, first_line: int = 1) -> list[PPToken]:
    """Cut comment-free text into pp-tokens (newlines only advance the line numbers)."""
    return tuples_to_pp_tokens(PP_TOKEN_RE.findall(text), 0, first_line)


def tuples_to_pp_tokens(items: list[tuple[str, ...]], start: int, line: int) -> list[PPToken]:
    """PPTokens for ``PP_TOKEN_RE.findall`` tuples ``items[start:]``, the first at ``line``."""
    out: list[PPToken] = []
    append = out.append
    bump = LINE_BUMP
    for ws, ident, num, op, nl, other in items[start:] if start else items:
        if ws and bump in ws:
            line += ws.count(bump)
        if ident:
            append(PPToken("id", ident, line, bool(ws)))
        elif op:
            append(PPToken("op", op, line, bool(ws)))
        elif num:
            append(PPToken("num", num, line, bool(ws)))
        elif nl:
            line += 1
        else:
            append(PPToken("other", other, line, bool(ws)))
    return out


OVERFLOW = "integer constant overflow (does not fit in 32 bits)"


def parse_int_literal(text: str) -> tuple[int | None, str | None]:
    """Value of an integer literal (wrapped to int32 as drivers do), or an error message.

    Section 4.1.3 gives no range; like ANGLE we accept up to 32 bits (0xFFFFFFFF wraps to -1).
    A wider literal is ``OVERFLOW`` (the caller decides: ANGLE's compiler warns "Integer
    overflow" and uses UINT_MAX, i.e. -1; its preprocessor's ``#if`` rejects it).
    """
    if DECIMAL_RE.match(text):
        v = int(text, 10)
    elif HEX_RE.match(text):
        v = int(text, 16)
    elif OCTAL_RE.match(text):
        v = int(text, 8)
    else:
        return None, None
    if v > 0xFFFFFFFF:
        return None, OVERFLOW
    if v >= 0x80000000:
        v -= 0x100000000
    return v, None


def number_error(text: str) -> str:
    """Why a pp-number is not a GLSL ES 1.00 constant."""
    low = text.lower()
    if (low.endswith("f") and not low.startswith("0x")) and FLOAT_RE.match(text[:-1]):
        return "floating-point suffix is not allowed in GLSL ES 1.00"
    if low.endswith("u") and (DECIMAL_RE.match(text[:-1]) or HEX_RE.match(text[:-1])
                              or OCTAL_RE.match(text[:-1])):
        return "unsigned integer suffix is not allowed in GLSL ES 1.00"
    if re.fullmatch(r"0[0-9]+", text):
        return "invalid octal constant"
    if low.startswith("0x"):
        return "invalid hexadecimal constant"
    return "invalid number"


def classify(
    tok: PPToken, line: int, string: int, diags: list[Diagnostic], es3: bool = False,
    ident_limit: int = MAX_IDENTIFIER_LENGTH,
) -> Token:
    """Final token for a pp-token that reached the parser, at reported ``line``/``string``;
    ``es3``: the GLSL ES 3.00 keyword lists and literals (``lexer_es3``); ``ident_limit``:
    the longest identifier (WebGL 1.0: 256, WebGL 2.0 section 4.1: 1024, either version)."""
    kind = tok.kind
    text = tok.text
    keywords, reserved = (KEYWORDS_ES3, RESERVED_ES3) if es3 else (KEYWORDS, RESERVED)
    if kind == "id":
        if text in keywords:
            if text == "true" or text == "false":
                return Token(TokenKind.BOOL_CONSTANT, text, line, string, text == "true")
            return Token(TokenKind.KEYWORD, text, line, string)
        if text in reserved:
            # The parser reports the use ("Illegal use of reserved word"); not reported here so
            # that the info log has one line per problem.
            return Token(TokenKind.RESERVED, text, line, string)
        if len(text) > ident_limit:
            # WebGL 1.0 spec: identifiers longer than 256 characters fail compilation (WebGL
            # 2.0 section 4.1: 1024 characters)
            diags.append(Diagnostic("ERROR", string, line, text[:32] + "...",
                                    f"identifier longer than {ident_limit} characters"))
        return Token(TokenKind.IDENTIFIER, text, line, string)
    if kind == "num":
        value, err = parse_int_literal(text)
        if value is not None:
            return Token(TokenKind.INT_CONSTANT, text, line, string, value)
        if err is OVERFLOW and es3:  # ES 3.00 section 4.1.3: a compile-time error
            diags.append(Diagnostic("ERROR", string, line, text, OVERFLOW))
            return Token(TokenKind.INT_CONSTANT, text, line, string, 0)
        if err is OVERFLOW:
            diags.append(Diagnostic("WARNING", string, line, text, "Integer overflow"))
            return Token(TokenKind.INT_CONSTANT, text, line, string, -1)
        if err is not None:
            diags.append(Diagnostic("ERROR", string, line, text, err))
            return Token(TokenKind.INT_CONSTANT, text, line, string, 0)
        if es3:
            es3_tok = classify_es3_number(text, line, string, diags)
            if es3_tok is not None:
                return es3_tok
        if FLOAT_RE.match(text):
            v = float(text)
            if es3 and v > FLOAT_MAX:
                return float_es3(text, v, line, string, diags)
            if v > FLOAT_MAX:
                diags.append(Diagnostic("WARNING", string, line, text,
                                        "float constant overflow, clamped to the largest float"))
                v = FLOAT_MAX
            return Token(TokenKind.FLOAT_CONSTANT, text, line, string, v)
        diags.append(Diagnostic("ERROR", string, line, text, number_error(text)))
        is_float = "." in text or (not text.lower().startswith("0x") and "e" in text.lower())
        if is_float:
            return Token(TokenKind.FLOAT_CONSTANT, text, line, string, 0.0)
        return Token(TokenKind.INT_CONSTANT, text, line, string, 0)
    if kind == "op":
        if text == "#":
            diags.append(Diagnostic("ERROR", string, line, "#",
                                    "'#' is only allowed at the start of a directive"))
        return Token(TokenKind.OPERATOR, text, line, string)
    # A character outside the source character set (section 3.1) that reached the compiler
    # proper.  Like ANGLE, such characters are only an error here: inside comments, skipped
    # #if groups, #pragma lines and unused #define bodies they are accepted.
    diags.append(Diagnostic("ERROR", string, line, invalid_char_shown(text),
                            invalid_char_message(text)))
    return Token(TokenKind.OPERATOR, text, line, string)


def invalid_char_shown(ch: str) -> str:
    return ch if ch.isprintable() else f"\\x{ord(ch):02x}"


def invalid_char_message(ch: str) -> str:
    if ch == "\\":
        return "illegal character '\\' (only a backslash-newline is allowed)"
    return "invalid character (not in the GLSL ES character set)"


def _token_factory():
    """``Token(kind, text, line, string, value)``, built without the frozen-dataclass
    ``__init__`` (five ``object.__setattr__`` calls, a third of the lexer's time on a 1 MB
    source) when ``Token`` is a plain frozen dataclass; otherwise the class itself."""
    if "__slots__" in Token.__dict__ or hasattr(Token, "__post_init__"):
        return Token
    new = object.__new__

    def make(kind: TokenKind, text: str, line: int, string: int, value: object) -> Token:
        t = new(Token)
        t.__dict__.update(kind=kind, text=text, line=line, string=string, value=value)
        return t

    probe = make(TokenKind.INT_CONSTANT, "1", 2, 3, 1)
    return make if probe == Token(TokenKind.INT_CONSTANT, "1", 2, 3, 1) else Token


make_token = _token_factory()

# Diagnostic-free classifications by token text (a pp-token's kind is a function of its text).
TOKEN_CACHE: dict[str, tuple[TokenKind, object]] = {}
TOKEN_CACHE_ES3: dict[str, tuple[TokenKind, object]] = {}


def classify_es3_number(text: str, line: int, string: int, diags: list[Diagnostic]
                        ) -> Token | None:
    """GLSL ES 3.00 section 4.1.3/4.1.4: ``12u``/``0x1Fu`` unsigned constants and the ``f``
    suffix of floating-point constants; None for other pp-numbers."""
    digits = unsigned_literal(text)
    if digits is not None:
        value, err = parse_int_literal(digits)
        if value is not None:
            return Token(TokenKind.UINT_CONSTANT, text, line, string, value & 0xFFFFFFFF)
        if err is OVERFLOW:
            diags.append(Diagnostic("ERROR", string, line, text, OVERFLOW))
            return Token(TokenKind.UINT_CONSTANT, text, line, string, 0)
        return None
    if text[-1] in "fF" and not text.lower().startswith("0x") and FLOAT_RE.match(text[:-1]):
        return float_es3(text, float(text[:-1]), line, string, diags)
    return None


def float_es3(text: str, v: float, line: int, string: int, diags: list[Diagnostic]) -> Token:
    """GLSL ES 3.00.6 section 4.1.4: a value too large for single precision "is converted to
    positive (negative) infinity" (1.00 clamps, as ANGLE does there)."""
    if v >= FLOAT_ROUNDS_TO_INF:
        diags.append(Diagnostic("WARNING", string, line, text,
                                "float constant overflow, converted to infinity"))
        v = float("inf")
    elif v > FLOAT_MAX:
        v = FLOAT_MAX  # (what single precision rounds it to)
    return Token(TokenKind.FLOAT_CONSTANT, text, line, string, v)


def classify_all(
    toks: list[PPToken], line_delta: int, string: int, diags: list[Diagnostic],
    es3: bool = False, ident_limit: int = MAX_IDENTIFIER_LENGTH,
) -> list[Token]:
    """``classify`` for a run of tokens, using and filling ``TOKEN_CACHE`` (``TOKEN_CACHE_ES3``
    for GLSL ES 3.00)."""
    cache = TOKEN_CACHE_ES3 if es3 else TOKEN_CACHE
    if len(cache) > 200_000:
        cache.clear()
    out: list[Token] = []
    append = out.append
    make = make_token
    for t in toks:
        text = t.text
        hit = cache.get(text)
        if hit is not None:
            append(make(hit[0], text, t.line + line_delta, string, hit[1]))
            continue
        n = len(diags)
        tok = classify(t, t.line + line_delta, string, diags, es3, ident_limit)
        if t.kind == "other":  # reported; not a token the parser should see
            continue
        if len(diags) == n and len(text) <= MAX_IDENTIFIER_LENGTH:  # (limits differ)
            cache[text] = (tok.kind, tok.value)
        append(tok)
    return out


def tokenize(text: str) -> tuple[list[Token], list[Diagnostic]]:
    """Lex text that needs no preprocessing (no comments, no directives); for tests and tools."""
    diags: list[Diagnostic] = []
    toks: list[Token] = []
    for t in scan_pp_tokens(text):
        toks.append(classify(t, t.line, 0, diags))
    toks.append(Token(TokenKind.EOF, "", 1 + text.count("\n"), 0))
    return toks, diags
