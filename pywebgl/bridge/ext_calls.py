"""Calls on extension objects from JavaScript (``node/lib/extensions.js``).

On the wire an extension call is ``-9, extension object id, method index, args...``: the
method index is the operation's ``index`` in the extension table
(``pywebgl/webgl/extensions/table.py``), which fixes the argument count (``create*`` take one
more: the id JavaScript allocated for the new object, as for the context's own ``create*``).
The extension object is the very one ``getExtension`` handed out (its id came with it), so an
object kept across a restore (WEBGL_lose_context) keeps working on the restored context.

Arguments arrive converted by JavaScript (WebIDL); here they become what the Python method
takes: object ids -> objects, ``Int32List`` blobs -> int32 arrays, ``sequence<GLenum>`` blobs
-> lists of ints.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from pywebgl.bridge import wire
from pywebgl.webgl.extensions import table as ext_table

OP_EXT_METHOD = -9

_UNKNOWN = object()
Step = Callable[[Any, list[Any]], Any]


class ExtensionCalls:
    """Decoders for every operation of the extension table, for one bridge session."""

    def __init__(self, session: Any) -> None:
        self.session = session
        self.table = ext_table.load()
        self.operations = self.table.operations
        self.creates = [op.creates for op in self.operations]
        self.arity = [len(op.args) + (1 if op.creates else 0) for op in self.operations]
        self.steps = [self._steps(op) for op in self.operations]
        self._foreigners: dict[str, Any] = {}

    def _steps(self, op: ext_table.ExtensionOperation) -> list[tuple[int, Step]]:
        steps: list[tuple[int, Step]] = []
        objects = self.session.objects
        known = set(self.session.table.objects) | set(self.table.objects)
        for k, arg in enumerate(op.args):
            ty = arg["type"]
            name = ty.get("name")
            if name in known:

                def lookup(v: Any, b: Any, cls: str = name) -> Any:
                    if v is None:
                        return None
                    obj = objects.get(v, _UNKNOWN)
                    return self._foreign(cls) if obj is _UNKNOWN else obj

                steps.append((k, lookup))
            elif ty.get("idl") == "Int32List":
                steps.append((k, lambda v, b: wire.blob_array(*b[v])))
            elif name == "sequence":
                steps.append((k, lambda v, b: [int(x) for x in wire.blob_array(*b[v])]))
        return steps

    def _foreign(self, cls: str) -> Any:
        """An object of class ``cls`` from another context, for an id this session never saw
        (an object of an earlier bridge): the call then sees a foreign object (as
        ``Session._foreign`` does for the core classes)."""
        if cls in self._foreigners:
            return self._foreigners[cls]
        obj = self.session._foreign(cls) if cls in self.session.table.objects else None
        if obj is None:
            for op in self.operations:
                if op.creates == cls:
                    if self.session._foreign_context is None:
                        self.session._foreign("WebGLBuffer")  # makes the foreign context
                    ext = self.session._foreign_context.getExtension(op.extension)
                    make = getattr(ext, op.name, None)
                    obj = make() if make is not None else None
                    break
        self._foreigners[cls] = obj
        return obj

    def call(self, args: list[Any], blobs: list[Any]) -> Any:
        """Run one extension call: ``args`` is ``[object id, method index, args...]``."""
        ext = self.session.objects.get(args[0])
        index = args[1]
        op = self.operations[index]
        fn = getattr(ext, op.name, None)
        if fn is None:
            raise NotImplementedError(f"pywebgl has no {op.extension}.{op.name}")
        steps = self.steps[index]
        if self.creates[index]:
            result = fn(*args[2:-1])
            self.session._register(args[-1], result)
            return result
        if not steps:
            return fn(*args[2:])
        out = args[2:]
        for k, step in steps:
            out[k] = step(out[k], blobs)
        return fn(*out)

    def name(self, index: Any) -> str:
        if isinstance(index, int) and 0 <= index < len(self.operations):
            op = self.operations[index]
            return f"{op.extension}.{op.name}"
        return "extension call"
