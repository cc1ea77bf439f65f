"""Tokens: the seam between the preprocessor (``preprocess.py``) and the parser (``parser.py``).

``preprocess(source, stage, extensions)`` returns a ``PreprocessResult``: the token stream after
directives and macro expansion, each token carrying the source-string number and line it came
from (after ``#line``), so that every later diagnostic can say ``ERROR: 0:12: ...``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum


class TokenKind(Enum):
    IDENTIFIER = "identifier"  # includes type names; the parser tells them apart
    KEYWORD = "keyword"  # GLSL ES 1.00 keywords (section 3.6)
    RESERVED = "reserved"  # reserved keywords (section 3.6 list); using one is an error
    INT_CONSTANT = "intconstant"  # decimal, octal or hex; ``value`` holds the int
    UINT_CONSTANT = "uintconstant"  # GLSL ES 3.00 ``12u``; ``value`` holds 0 .. 2**32-1
    FLOAT_CONSTANT = "floatconstant"  # ``value`` holds the float
    BOOL_CONSTANT = "boolconstant"  # true/false; ``value`` holds the bool
    OPERATOR = "operator"  # punctuation and operators: "+=", "(", ";", ...
    EOF = "eof"


@dataclass(frozen=True)
class Token:
    kind: TokenKind
    text: str
    line: int
    string: int = 0  # source string number (``#line L S`` can change it)
    value: object = None


@dataclass
class Diagnostic:
    """One line of an info log; ``format()`` gives the driver style used everywhere."""

    severity: str  # "ERROR" | "WARNING"
    string: int
    line: int
    token: str  # the offending token or name, '' if none
    message: str
    column: int | None = None  # 1-based; given for implementation-limit errors
    # where to find the column in the source when it is not known yet (``diagnostics.locate``):
    # (line, token text, occurrence of that text on the line, line is physical)
    locate: tuple[int, str, int, bool] | None = field(default=None, repr=False, compare=False)

    def format(self) -> str:
        where = f"{self.line}:{self.column}" if self.column is not None else f"{self.line}"
        return f"{self.severity}: {self.string}:{where}: '{self.token}' : {self.message}"


@dataclass
class PreprocessResult:
    tokens: list[Token]  # ends with one EOF token
    diagnostics: list[Diagnostic] = field(default_factory=list)
    version: int = 100
    # extension name -> behaviour ("require" | "enable" | "warn" | "disable") as left by
    # #extension directives; the checker uses it to allow dFdx & co.
    extensions: dict[str, str] = field(default_factory=dict)
    pragmas: list[str] = field(default_factory=list)
