"""The extensions' IDL as data: ``idl_extensions.json``, generated from ``extensions.idl`` (each
extension interface as the WebGL extension registry writes it) by
``tools/gen_extension_idl.py``.

The Node package builds its extension objects from it (``node/lib/extensions.js``) and the
bridge decodes extension calls with it (``pywebgl/bridge/ext_calls.py``): an operation's
``index`` is its method index on the wire.  ``tests/extensions/test_extension_idl.py`` checks
the Python extension classes against it.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

_PATH = Path(__file__).resolve().parent / "idl_extensions.json"


@dataclass(frozen=True)
class ExtensionOperation:
    """One operation of an extension interface (``index``: its position on the wire)."""

    index: int
    extension: str
    name: str
    returns: dict[str, Any]
    args: tuple[dict[str, Any], ...]

    @property
    def creates(self) -> str | None:
        """The object class a ``create*`` operation returns (its id comes from JavaScript)."""
        cls = self.returns.get("name", "")
        return cls if self.name.startswith("create") and not self.args else None


@dataclass(frozen=True)
class ExtensionTable:
    sha256: str
    constants: dict[str, dict[str, int]]  # extension -> {constant: value}
    operations: tuple[ExtensionOperation, ...]
    objects: dict[str, Any]  # the object interfaces extensions add (WebGLTimerQueryEXT, ...)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self.constants)

    def operations_of(self, extension: str) -> tuple[ExtensionOperation, ...]:
        return tuple(op for op in self.operations if op.extension == extension)


@cache
def load() -> ExtensionTable:
    raw = json.loads(_PATH.read_text())
    ops = [
        ExtensionOperation(m["index"], name, m["name"], m["returns"], tuple(m["args"]))
        for name, ext in raw["extensions"].items()
        for m in ext["methods"]
    ]
    ops.sort(key=lambda op: op.index)
    return ExtensionTable(
        sha256=raw["sha256"],
        constants={name: dict(ext["constants"]) for name, ext in raw["extensions"].items()},
        operations=tuple(ops),
        objects=raw["objects"],
    )
