"""Generate pywebgl's table of the WebGL API from the Khronos WebIDL.

    python3 tools/gen_webgl_idl.py                      # webgl.idl -> pywebgl/webgl/idl_webgl1.json
    python3 tools/gen_webgl_idl.py --check              # exit 1 if the checked-in table is stale
    python3 tools/gen_webgl_idl.py --idl A.idl --idl B.idl --interface WebGL2RenderingContext \
        -o pywebgl/webgl/idl_webgl2.json                # WebGL 2: both files, another output

The parser covers the WebIDL the WebGL specs use (WebIDL section 2): typedefs, enums,
dictionaries (with inheritance and defaults), interfaces and interface mixins (``partial``,
``includes``, inheritance), ``const``, attributes, operations with overloads, ``optional``
arguments, nullable ``?``, ``sequence<>``, unions and extended attributes such as
``[AllowShared]``.  Typedefs are resolved to their base types in the output, and the context
interface is flattened: every constant, attribute and operation that reaches it through
``includes`` appears in one list, one entry per overload, in IDL order.  An operation's
position in ``methods`` is its method index on the bridge's wire.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_IDL = ROOT.parent / "shared" / "khronos-webgl" / "specs" / "webgl.idl"
DEFAULT_OUT = ROOT / "pywebgl" / "webgl" / "idl_webgl1.json"

_TOKEN = re.compile(
    r"""\s+|//[^\n]*|/\*.*?\*/
    |(?P<num>-?(?:0[xX][0-9A-Fa-f]+|\d+\.\d*(?:[eE][+-]?\d+)?|\d+(?:[eE][+-]?\d+)?))
    |(?P<str>"[^"]*")
    |(?P<id>[A-Za-z_][A-Za-z0-9_\-]*)
    |(?P<punct>\.\.\.|[{}()\[\]<>;:,=?])""",
    re.S | re.X,
)

# two-word and prefixed primitive types (WebIDL section 2.13)
_PREFIXES = ("unsigned", "unrestricted")


class IdlError(ValueError):
    """A construct the parser does not understand, with its token position."""


def tokenize(text: str) -> list[str]:
    tokens: list[str] = []
    pos = 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:
            line = text.count("\n", 0, pos) + 1
            raise IdlError(f"line {line}: unexpected character {text[pos]!r}")
        pos = m.end()
        if m.lastgroup:
            tokens.append(m.group(m.lastgroup))
    return tokens


class Parser:
    """A recursive-descent parser producing plain dicts (one per definition)."""

    def __init__(self, tokens: list[str]) -> None:
        self.t = tokens
        self.i = 0

    # -- token helpers -----------------------------------------------------------------------
    def peek(self, k: int = 0) -> str:
        return self.t[self.i + k] if self.i + k < len(self.t) else ""

    def take(self, expected: str | None = None) -> str:
        tok = self.peek()
        if not tok:
            raise IdlError(f"unexpected end of the IDL (expected {expected or 'more'!r})")
        if expected is not None and tok != expected:
            raise IdlError(f"expected {expected!r}, found {tok!r} (token {self.i})")
        self.i += 1
        return tok

    def accept(self, tok: str) -> bool:
        if self.peek() == tok:
            self.i += 1
            return True
        return False

    # -- grammar -----------------------------------------------------------------------------
    def ext_attrs(self) -> list[str]:
        attrs: list[str] = []
        if not self.accept("["):
            return attrs
        depth, current = 1, []
        while depth:
            tok = self.take()
            if tok in "[(":
                depth += 1
            elif tok in "])":
                depth -= 1
            if depth == 1 and tok == ",":
                attrs.append(current[0])
                current = []
            elif depth:
                current.append(tok)
        if current:
            attrs.append(current[0])
        return attrs

    def type_(self) -> dict[str, Any]:
        attrs = self.ext_attrs()
        if self.accept("("):
            members = [self.type_()]
            while self.accept("or"):
                members.append(self.type_())
            self.take(")")
            ty: dict[str, Any] = {"union": members}
        else:
            name = self.take()
            if name in _PREFIXES or name == "long" and self.peek() == "long":
                name += " " + self.take()
                if name == "unsigned long" and self.peek() == "long":
                    name += " " + self.take()
            ty = {"name": name}
            if self.accept("<"):
                ty["of"] = [self.type_()]
                while self.accept(","):
                    ty["of"].append(self.type_())
                self.take(">")
        if self.accept("?"):
            ty["nullable"] = True
        if "AllowShared" in attrs:
            ty["allowShared"] = True
        return ty

    def value(self) -> Any:
        tok = self.take()
        if tok == "[":
            self.take("]")
            return []
        if tok == "{":
            self.take("}")
            return {}
        if tok.startswith('"'):
            return tok[1:-1]
        if tok in ("true", "false"):
            return tok == "true"
        if tok == "null":
            return None
        if re.fullmatch(r"-?0[xX][0-9A-Fa-f]+", tok):
            return int(tok, 16)
        if re.fullmatch(r"-?\d+", tok):
            return int(tok)
        return float(tok)

    def argument(self) -> dict[str, Any]:
        attrs = self.ext_attrs()  # before the type they annotate it (WebIDL 2.13.2)
        arg: dict[str, Any] = {}
        if self.accept("optional"):
            arg["optional"] = True
        arg["type"] = self.type_()
        if "AllowShared" in attrs:
            arg["type"]["allowShared"] = True
        if self.accept("..."):
            arg["variadic"] = True
        arg["name"] = self.take()
        if self.accept("="):
            arg["default"] = self.value()
        return arg

    def member(self) -> dict[str, Any]:
        ext = self.ext_attrs()
        if self.accept("const"):
            ty = self.type_()
            name = self.take()
            self.take("=")
            member = {"kind": "const", "name": name, "type": ty, "value": self.value()}
        elif self.peek() in ("readonly", "attribute") or self.peek(1) == "attribute":
            readonly = self.accept("readonly")
            self.take("attribute")
            member = {"kind": "attribute", "type": self.type_(), "name": self.take()}
            if readonly:
                member["readonly"] = True
        else:
            for qualifier in ("static", "stringifier", "getter", "setter", "deleter"):
                if self.accept(qualifier):
                    raise IdlError(f"unsupported operation qualifier {qualifier!r}")
            if self.peek() == "constructor":
                ty, name = {"name": "undefined"}, self.take()
            else:
                ty = self.type_()
                name = self.take()
            self.take("(")
            args = []
            while not self.accept(")"):
                args.append(self.argument())
                self.accept(",")
            member = {"kind": "operation", "name": name, "returns": ty, "args": args}
        if ext:
            member["extAttrs"] = ext
        self.take(";")
        return member

    def dictionary_member(self) -> dict[str, Any]:
        self.ext_attrs()
        required = self.accept("required")
        member: dict[str, Any] = {"type": self.type_(), "name": self.take()}
        if required:
            member["required"] = True
        if self.accept("="):
            member["default"] = self.value()
        self.take(";")
        return member

    def definitions(self) -> list[dict[str, Any]]:
        defs: list[dict[str, Any]] = []
        while self.peek():
            ext = self.ext_attrs()
            partial = self.accept("partial")
            tok = self.take()
            if tok == "typedef":
                ty = self.type_()
                defs.append({"kind": "typedef", "name": self.take(), "type": ty})
                self.take(";")
            elif tok == "enum":
                name = self.take()
                self.take("{")
                values = []
                while not self.accept("}"):
                    values.append(self.value())
                    self.accept(",")
                self.take(";")
                defs.append({"kind": "enum", "name": name, "values": values})
            elif tok in ("dictionary", "interface", "namespace"):
                mixin = tok == "interface" and self.accept("mixin")
                name = self.take()
                parent = self.take() if self.accept(":") else None
                self.take("{")
                members = []
                while not self.accept("}"):
                    members.append(
                        self.dictionary_member() if tok == "dictionary" else self.member()
                    )
                self.take(";")
                kind = "mixin" if mixin else tok
                d = {"kind": kind, "name": name, "inherits": parent, "members": members}
                if partial:
                    d["partial"] = True
                if ext:
                    d["extAttrs"] = ext
                defs.append(d)
            elif self.peek() == "includes":
                self.take("includes")
                defs.append({"kind": "includes", "target": tok, "mixin": self.take()})
                self.take(";")
            else:
                raise IdlError(f"unexpected {tok!r} at token {self.i}")
        return defs


# -- resolution ------------------------------------------------------------------------------
def resolve_type(ty: dict[str, Any], typedefs: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """Replace typedef names by their base types; keep the IDL name as ``idl``."""
    if "union" in ty:
        out: dict[str, Any] = {"union": [resolve_type(m, typedefs) for m in ty["union"]]}
    elif ty["name"] in typedefs:
        out = dict(resolve_type(typedefs[ty["name"]], typedefs))
        out.setdefault("idl", ty["name"])
    else:
        out = {"name": ty["name"]}
        if "of" in ty:
            out["of"] = [resolve_type(m, typedefs) for m in ty["of"]]
    for key in ("nullable", "allowShared"):
        if ty.get(key):
            out[key] = True
    return out


def build_table(sources: list[tuple[str, str]], interface: str) -> dict[str, Any]:
    """The table for ``interface`` from the IDL texts ``[(file name, text), ...]``."""
    defs: list[dict[str, Any]] = []
    for _, text in sources:
        defs.extend(Parser(tokenize(text)).definitions())
    typedefs = {d["name"]: d["type"] for d in defs if d["kind"] == "typedef"}
    ifaces: dict[str, dict[str, Any]] = {}
    for d in defs:
        if d["kind"] in ("interface", "mixin", "dictionary"):
            entry = ifaces.setdefault(
                d["name"], {"kind": d["kind"], "inherits": None, "members": []}
            )
            entry["members"].extend(d["members"])
            if d.get("inherits"):
                entry["inherits"] = d["inherits"]
    includes: dict[str, list[str]] = {}
    for d in defs:
        if d["kind"] == "includes":
            includes.setdefault(d["target"], []).append(d["mixin"])

    def flat_members(name: str) -> list[dict[str, Any]]:
        entry = ifaces[name]
        out = flat_members(entry["inherits"]) if entry["inherits"] else []
        out = out + entry["members"]
        for mixin in includes.get(name, []):
            out = out + flat_members(mixin)
        return out

    def resolved(member: dict[str, Any]) -> dict[str, Any]:
        m = dict(member)
        for key in ("type", "returns"):
            if key in m:
                m[key] = resolve_type(m[key], typedefs)
        if "args" in m:
            m["args"] = [dict(a, type=resolve_type(a["type"], typedefs)) for a in m["args"]]
        m.pop("kind", None)
        return m

    if interface not in ifaces:
        raise IdlError(f"interface {interface!r} is not defined")
    members = flat_members(interface)
    constants = {m["name"]: m["value"] for m in members if m["kind"] == "const"}
    methods, seen = [], {}
    for m in members:
        if m["kind"] == "operation" and m["name"] != "constructor":
            seen[m["name"]] = seen.get(m["name"], -1) + 1
            methods.append(dict(resolved(m), overload=seen[m["name"]]))
    for m in methods:
        m["overloads"] = seen[m["name"]] + 1
    objects = {}
    for name, entry in ifaces.items():
        if entry["kind"] == "interface" and name != interface and not name.endswith("Event"):
            if name.endswith("RenderingContext"):
                continue
            objects[name] = {
                "inherits": entry["inherits"],
                "attributes": [resolved(m) for m in flat_members(name) if m["kind"] == "attribute"],
            }
    dictionaries = {
        name: [resolved(m) for m in flat_members(name)]
        for name, entry in ifaces.items()
        if entry["kind"] == "dictionary" and not name.endswith("EventInit")
    }
    digest = hashlib.sha256("".join(text for _, text in sources).encode()).hexdigest()
    return {
        "generator": "tools/gen_webgl_idl.py",
        "sources": [name for name, _ in sources],
        "sha256": digest,
        "interface": interface,
        "typedefs": {k: resolve_type(v, typedefs) for k, v in typedefs.items()},
        "enums": {d["name"]: d["values"] for d in defs if d["kind"] == "enum"},
        "dictionaries": dictionaries,
        "objects": objects,
        "constants": constants,
        "attributes": [resolved(m) for m in members if m["kind"] == "attribute"],
        "methods": methods,
    }


def render(table: dict[str, Any]) -> str:
    """The table as JSON text: one method or type per line, so diffs stay readable."""
    return json.dumps(table, indent=1, sort_keys=False) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--idl", action="append", type=Path, help="IDL file (repeatable)")
    ap.add_argument("--interface", default="WebGLRenderingContext")
    ap.add_argument("-o", "--output", type=Path, default=DEFAULT_OUT)
    ap.add_argument("--check", action="store_true", help="compare instead of writing")
    args = ap.parse_args(argv)
    paths = args.idl or [DEFAULT_IDL]
    for p in paths:
        if not p.is_file():
            print(f"gen_webgl_idl: error: {p} not found", file=sys.stderr)
            return 2
    text = render(build_table([(p.name, p.read_text()) for p in paths], args.interface))
    return write_or_check(args.output, text, args.check, "gen_webgl_idl")


def write_or_check(output: Path, text: str, check: bool, tool: str) -> int:
    """Write the generated ``text`` to ``output``; with ``check``, only compare (exit 1 and a
    one-line message when the checked-in file is out of date)."""
    if check:
        current = output.read_text() if output.is_file() else ""
        if current != text:
            print(f"{tool}: {output} is out of date; regenerate it", file=sys.stderr)
            return 1
        return 0
    output.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
