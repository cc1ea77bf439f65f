"""Extension objects of a ``RecordingContext`` (``remote.py``): their calls reach the browser.

``RecordingContext.getExtension`` hands out a ``RecordedExtension`` wrapping pywebgl's own
extension object (the same wrapper on every call while that object lives; a restore makes a
new one).  Constants and queries go to the wrapped object; a method that changes state (the
extension table's operations returning ``undefined``, ``pywebgl/webgl/extensions/table.py``)
or creates an object (``createVertexArrayOES``, ``createQueryEXT``) runs on pywebgl first and,
when it recorded no GL error, is written to the command list as
``["EXTENSION.method", [args...]]`` (``[..., handle]`` for a created object: its ``_id``, as
for the context's ``create*``).  The page's ``webgl-replay.js`` calls the same method on the
browser's extension object (``getExtension`` was forwarded when the page enabled it).

Not forwarded: WEBGL_lose_context (the page manages its own context's life), members outside
the table (headless-gl's STACKGL pair, which a browser does not have).
"""

from __future__ import annotations

from typing import Any

from pywebgl.webgl.extensions import table as ext_table

_NOT_FORWARDED_EXTENSIONS = frozenset({"WEBGL_lose_context"})


def _forwarded() -> dict[str, frozenset[str]]:
    out: dict[str, set[str]] = {}
    for op in ext_table.load().operations:
        if op.extension in _NOT_FORWARDED_EXTENSIONS:
            continue
        if op.returns.get("name") == "undefined" or op.creates:
            out.setdefault(op.extension, set()).add(op.name)
    return {name: frozenset(methods) for name, methods in out.items()}


FORWARDED_EXTENSION_METHODS: dict[str, frozenset[str]] = _forwarded()


class RecordedExtension:
    """An extension object whose state-changing calls are recorded (see the module doc)."""

    def __init__(self, context: Any, inner: Any) -> None:
        object.__setattr__(self, "_rec_context", context)
        object.__setattr__(self, "_rec_inner", inner)
        object.__setattr__(self, "_rec_name", type(inner).__name__)

    def __getattr__(self, attr: str) -> Any:
        member = getattr(self._rec_inner, attr)
        if attr in FORWARDED_EXTENSION_METHODS.get(self._rec_name, ()) and callable(member):
            name = f"{self._rec_name}.{attr}"
            ctx = self._rec_context

            def forwarded(*args: Any) -> Any:
                return ctx._rec_invoke(name, lambda _self, *a: member(*a), args, {})

            forwarded.__name__ = attr
            return forwarded
        return member

    def __setattr__(self, attr: str, value: Any) -> None:
        setattr(self._rec_inner, attr, value)

    def __dir__(self) -> list[str]:
        return dir(self._rec_inner)

    def __repr__(self) -> str:
        return f"<recorded {self._rec_name}>"


def wrap(context: Any, inner: Any) -> Any:
    """The recorded wrapper of extension object ``inner`` (one per object, kept on it)."""
    if inner is None:
        return None
    cache: dict[int, RecordedExtension] = context.__dict__.setdefault("_rec_extensions", {})
    wrapper = cache.get(id(inner))
    if wrapper is None or wrapper._rec_inner is not inner:
        wrapper = cache[id(inner)] = RecordedExtension(context, inner)
    return wrapper
