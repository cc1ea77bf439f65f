"""Generate the extension table from pywebgl/webgl/extensions/extensions.idl.

    python3 tools/gen_extension_idl.py            # -> pywebgl/webgl/extensions/idl_extensions.json
    python3 tools/gen_extension_idl.py --check    # exit 1 if the checked-in table is stale

The IDL file holds each extension interface as the WebGL extension registry gives it; the
table lists, per extension, its constants and its operations (typedefs resolved as in
``idl_webgl1.json``: ``GLenum`` -> ``unsigned long`` with ``"idl": "GLenum"``), and the object
interfaces the extensions add (``WebGLVertexArrayObjectOES``, ``WebGLTimerQueryEXT``).  Every
operation carries ``index``, its position in the flat ``methods`` list: its method index on the
bridge's wire (``node/lib/extensions.js``, ``pywebgl/bridge/dispatch.py``).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from gen_webgl_idl import Parser, resolve_type, tokenize, write_or_check  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_IDL = ROOT / "pywebgl" / "webgl" / "extensions" / "extensions.idl"
DEFAULT_OUT = ROOT / "pywebgl" / "webgl" / "extensions" / "idl_extensions.json"


def build_table(text: str) -> dict[str, Any]:
    defs = Parser(tokenize(text)).definitions()
    typedefs = {d["name"]: d["type"] for d in defs if d["kind"] == "typedef"}

    def resolved(m: dict[str, Any]) -> dict[str, Any]:
        out = {"name": m["name"], "returns": resolve_type(m["returns"], typedefs)}
        out["args"] = [dict(a, type=resolve_type(a["type"], typedefs)) for a in m["args"]]
        if m.get("extAttrs"):
            out["extAttrs"] = m["extAttrs"]
        return out

    extensions: dict[str, Any] = {}
    objects: dict[str, Any] = {}
    methods: list[dict[str, Any]] = []
    for d in defs:
        if d["kind"] != "interface":
            continue
        if d.get("inherits") == "WebGLObject":
            objects[d["name"]] = {"inherits": "WebGLObject", "attributes": []}
            continue
        entry: dict[str, Any] = {"constants": {}, "methods": []}
        for m in d["members"]:
            if m["kind"] == "const":
                entry["constants"][m["name"]] = m["value"]
            elif m["kind"] == "operation":
                op = dict(resolved(m), extension=d["name"], index=len(methods))
                methods.append(op)
                entry["methods"].append(op)
        extensions[d["name"]] = entry
    return {
        "generator": "tools/gen_extension_idl.py",
        "source": "pywebgl/webgl/extensions/extensions.idl",
        "sha256": hashlib.sha256(text.encode()).hexdigest(),
        "objects": objects,
        "extensions": dict(sorted(extensions.items())),
        "methods": [op["extension"] + "." + op["name"] for op in methods],
    }


def render(table: dict[str, Any]) -> str:
    return json.dumps(table, indent=1) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--idl", type=Path, default=DEFAULT_IDL)
    ap.add_argument("-o", "--output", type=Path, default=DEFAULT_OUT)
    ap.add_argument("--check", action="store_true", help="compare instead of writing")
    args = ap.parse_args(argv)
    text = render(build_table(args.idl.read_text()))
    return write_or_check(args.output, text, args.check, "gen_extension_idl")


if __name__ == "__main__":
    sys.exit(main())
