"""What ``Canvas.getContext("webgl" | "webgl2")`` creates, registered by ``context.py`` and
``context_webgl2.py`` when they load.

The canvas owns its context and the context reads its canvas (size, compositing), so the two
classes meet here instead of importing each other: ``context`` imports ``canvas`` (a context
made without one gets a fresh ``Canvas``) and registers ``WebGLRenderingContext``; ``canvas``
only asks this module.  Importing any module of ``pywebgl.webgl`` loads the package's
``__init__``, which imports both context modules, so the factories are registered before use.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

__all__ = ["create_context", "register_context_factory"]

_factories: dict[str, Callable[..., Any]] = {}


def register_context_factory(factory: Callable[..., Any], kind: str = "webgl") -> None:
    """``factory(canvas, attributes, renderer=...)`` makes a context of ``kind`` ("webgl" or
    "webgl2") for ``canvas``."""
    _factories[kind] = factory


def create_context(canvas: Any, attributes: Any, renderer: Any = None,
                   kind: str = "webgl") -> Any:
    factory = _factories.get(kind)
    if factory is None:  # pragma: no cover - pywebgl.webgl's __init__ registers them
        raise RuntimeError(f"no {kind} context class registered (import pywebgl.webgl)")
    return factory(canvas, attributes, renderer=renderer)
