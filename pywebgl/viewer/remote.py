"""The remote context: pywebgl validates, the browser's WebGL draws.

``RecordingContext`` is a ``WebGLRenderingContext`` (same API, same state, same validation,
same ``getError``, same shader compiler) that also writes every call which *succeeded* into a
command list.  "Succeeded" is the context's own verdict: the base class sets ``_call_failed``
whenever a call records a GL error (``WebGLRenderingContext._error``), so a call is forwarded
exactly when ``_call_failed`` is still false after it.  Calls that raise (the IDL's TypeError)
are not forwarded either.  Queries (``get*``, ``is*``, ``checkFramebufferStatus``,
``readPixels``, ``getError``) are answered by pywebgl and never leave Python.

The page's ``webgl-replay.js`` replays one frame's list on a real WebGL context.  Encoding of
one command: ``[name, [args...]]``, or ``[name, [args...], handle]`` for calls whose result the
replayer must remember (``create*``, ``getUniformLocation``).  Arguments:

* numbers, booleans, strings, null as JSON; non-finite floats as ``{"n": "NaN"}`` etc.;
* WebGL objects as ``{"o": _id}`` (the object's ``_id``, unique in its context);
* uniform locations as ``{"u": handle}`` (handles numbered by the recorder; when Python drops
  a location the next frame carries ``["_free", [handle]]``);
* typed data as ``{"b": blob_index, "k": "Float32Array"}``, the bytes in the frame's binary
  payload (``protocol.encode_binary``);
* an image source of the 6-argument ``texImage2D``/7-argument ``texSubImage2D`` as
  ``{"img": blob_index, "w": width, "h": height}``: straight RGBA rows, top row first, which
  the page wraps in an ``ImageData`` and passes to the same overload, so the browser applies
  ``UNPACK_FLIP_Y_WEBGL``/``UNPACK_PREMULTIPLY_ALPHA_WEBGL`` and the format conversion itself.

Attribute locations: a browser may number a program's attributes differently from pywebgl, so
before each forwarded ``linkProgram`` the recorder emits ``bindAttribLocation`` for every active
attribute with pywebgl's location (bindings take effect at link, ES 2.0.25 section 2.10.4); the
lesson's ``getAttribLocation`` answers then hold on both sides.

With ``NullRenderer`` the Python side draws nothing (browser-only mode); with the software
renderer it draws too (side-by-side mode), from the very same calls.
"""

from __future__ import annotations

import inspect
import math
import threading
import weakref
from collections.abc import Callable
from typing import Any

import numpy as np

from pywebgl.viewer import remote_extensions
from pywebgl.webgl import enums as E
from pywebgl.webgl import idl
from pywebgl.webgl.canvas import Canvas
from pywebgl.webgl.context import WebGLRenderingContext
from pywebgl.webgl.objects import WebGLObject, WebGLUniformLocation

# The calls forwarded to the browser, derived from the IDL table (pywebgl/webgl/idl.py): every
# method returning ``undefined`` (they change state, WebGL 1.0 section 5.14) except those with
# nothing to replay, plus the ``create*`` methods and the two queries whose answer the
# browser needs for itself.  Everything else is a query answered by pywebgl.
_NOT_REPLAYED = ("finish", "flush", "readPixels", "drawingBufferStorage")
_BROWSER_QUERIES = ("getUniformLocation", "getExtension")
_IDL = idl.load()
FORWARDED_METHODS: tuple[str, ...] = tuple(
    name
    for name in _IDL.method_names
    if (name in _IDL.undefined_returning and name not in _NOT_REPLAYED)
    or name.startswith("create")
    or name in _BROWSER_QUERIES
)



class RecordingError(RuntimeError):
    """An argument the recorder cannot express for the browser."""


class RecordingContext(WebGLRenderingContext):
    """A ``WebGLRenderingContext`` that records every successful state-changing call."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        self._rec_depth = 0  # > 0 while inside a recorded entry point (nested calls ignored)
        self._rec_commands: list[list[Any]] = []
        self._rec_blobs: list[bytes] = []
        self._rec_lock = threading.Lock()
        self._rec_locations: dict[int, int] = {}  # id(location) -> handle, while it lives
        self._rec_next_location = 1
        self._rec_freed: list[int] = []
        self._rec_dropped = 0  # failed calls not forwarded
        super().__init__(*args, **kwargs)

    # -- the frame's command list --------------------------------------------------------------
    def take_commands(self) -> tuple[list[list[Any]], list[bytes]]:
        """Return and reset the commands (and their blobs) recorded since the last call."""
        with self._rec_lock:
            commands, blobs = self._rec_commands, self._rec_blobs
            if self._rec_freed:
                freed = self._rec_freed[:]
                del self._rec_freed[: len(freed)]
                commands.append(["_free", freed])
            self._rec_commands, self._rec_blobs = [], []
        return commands, blobs

    # -- invocation ----------------------------------------------------------------------------
    def _rec_invoke(
        self, name: str, base: Callable[..., Any], args: tuple[Any, ...], kwargs: dict[str, Any]
    ) -> Any:
        if self._rec_depth:
            return base(self, *args, **kwargs)
        self._rec_depth += 1
        self._call_failed = False
        try:
            result = base(self, *args, **kwargs)
        finally:
            self._rec_depth -= 1
        if self._call_failed:
            self._rec_dropped += 1
            return result
        if kwargs:
            bound = inspect.signature(base).bind(self, *args, **kwargs)
            args = tuple(bound.args[1:])
        self._rec_record(name, args, result)
        return result

    def _rec_record(self, name: str, args: tuple[Any, ...], result: Any) -> None:
        if name in ("getUniformLocation", "getExtension") and result is None:
            return  # nothing for the browser to remember
        blobs: list[bytes] = []
        encoded = [self._rec_encode(name, i, arg, blobs) for i, arg in enumerate(args)]
        prefix: list[list[Any]] = []
        if name == "linkProgram":
            prefix = self._rec_attribute_bindings(args[0])
        command: list[Any] = [name, encoded]
        if isinstance(result, WebGLObject) or _extension_create(name, result):
            command.append(result._id)
        elif isinstance(result, WebGLUniformLocation):
            command.append(self._rec_location_handle(result))
        with self._rec_lock:
            base_index = len(self._rec_blobs)
            if blobs:
                _rebase_blobs(command, base_index)
                self._rec_blobs.extend(blobs)
            self._rec_commands.extend(prefix)
            self._rec_commands.append(command)

    def _rec_attribute_bindings(self, program: Any) -> list[list[Any]]:
        """bindAttribLocation commands pinning pywebgl's attribute locations (see module doc)."""
        if not WebGLRenderingContext.getProgramParameter(self, program, E.LINK_STATUS):
            return []
        count = WebGLRenderingContext.getProgramParameter(self, program, E.ACTIVE_ATTRIBUTES)
        bindings = []
        for index in range(int(count or 0)):
            info = WebGLRenderingContext.getActiveAttrib(self, program, index)
            if info is None:
                continue
            location = WebGLRenderingContext.getAttribLocation(self, program, info.name)
            if location is not None and location >= 0:
                bindings.append(
                    ["bindAttribLocation", [{"o": program._id}, int(location), info.name]]
                )
        return bindings

    def _rec_location_handle(self, location: WebGLUniformLocation) -> int:
        key = id(location)
        handle = self._rec_locations.get(key)
        if handle is None:
            handle = self._rec_next_location
            self._rec_next_location += 1
            self._rec_locations[key] = handle
            # runs when Python drops the location, before its id() can be reused
            weakref.finalize(location, _forget, self._rec_locations, self._rec_freed, key, handle)
        return handle

    # -- argument encoding ---------------------------------------------------------------------
    def _rec_encode(self, name: str, index: int, value: Any, blobs: list[bytes]) -> Any:
        if value is None or isinstance(value, (bool, str)):
            return value
        if isinstance(value, (int, np.integer)) and not isinstance(value, np.bool_):
            return int(value)
        if isinstance(value, (float, np.floating)):
            f = float(value)
            if math.isfinite(f):
                return f
            return {"n": "NaN" if math.isnan(f) else ("Infinity" if f > 0 else "-Infinity")}
        if isinstance(value, np.bool_):
            return bool(value)
        if isinstance(value, WebGLObject) or (
            "." in name and getattr(value, "_id", None) is not None and hasattr(value, "_context")
        ):  # WebGL objects, also those an extension defines
            return {"o": value._id}
        if isinstance(value, WebGLUniformLocation):
            return {"u": self._rec_location_handle(value)}
        if _is_image_argument(name, index):
            width, height, rgba = image_rgba(value)
            blobs.append(rgba)
            return {"img": len(blobs) - 1, "w": width, "h": height}
        if isinstance(value, (bytes, bytearray, memoryview)):
            blobs.append(bytes(value))
            return {"b": len(blobs) - 1, "k": "Uint8Array"}
        if isinstance(value, np.ndarray) or hasattr(value, "__array_interface__"):
            array = np.asarray(value)
            array = _vector_dtype(name, array)
            kind = idl.TYPED_ARRAY_CLASSES.get(array.dtype)
            if kind is None:
                raise RecordingError(f"{name}: cannot send {array.dtype} data to WebGL")
            blobs.append(np.ascontiguousarray(array).tobytes())
            return {"b": len(blobs) - 1, "k": kind}
        if isinstance(value, (list, tuple)):
            if name.endswith(("fv", "iv")):  # sequence<GLfloat>/<GLint>: send typed
                dtype = np.int32 if name.endswith("iv") else np.float32
                blobs.append(np.asarray(value, dtype=dtype).tobytes())
                return {"b": len(blobs) - 1, "k": idl.TYPED_ARRAY_CLASSES[np.dtype(dtype)]}
            return [self._rec_encode(name, index, v, blobs) for v in value]
        raise RecordingError(f"{name}: cannot send a {type(value).__name__} to WebGL")


def _extension_create(name: str, result: Any) -> bool:
    """Made by an extension's create* (``OES_vertex_array_object.createVertexArrayOES``)
    (its handle is its ``_id``, as for the context's own objects)."""
    _, _, method = name.partition(".")
    return method.startswith("create") and getattr(result, "_id", None) is not None


def _forget(table: dict[int, int], freed: list[int], key: int, handle: int) -> None:
    table.pop(key, None)
    freed.append(handle)


def _is_image_argument(name: str, index: int) -> bool:
    # texImage2D(target, level, internalformat, format, type, source)       -> index 5
    # texSubImage2D(target, level, xoffset, yoffset, format, type, source)  -> index 6
    # (the ArrayBufferView overloads put typed data at index 8; handled as typed data)
    return (name == "texImage2D" and index == 5) or (name == "texSubImage2D" and index == 6)


def _vector_dtype(name: str, array: np.ndarray) -> np.ndarray:
    """uniform*fv / vertexAttrib*fv take Float32Array, uniform*iv Int32Array in the browser."""
    if name.endswith("fv") and array.dtype != np.float32:
        return array.astype(np.float32)
    if name.endswith("iv") and array.dtype != np.int32:
        return array.astype(np.int32)
    if array.dtype == np.bool_:
        return array.astype(np.uint8)
    return array


def image_rgba(source: Any) -> tuple[int, int, bytes]:
    """Straight RGBA bytes (top row first) of a texImage2D image source, decoded exactly as
    pywebgl's own texImage2D decodes it (``api_textures.source_to_rgba``)."""
    from pywebgl.webgl.api_textures import source_to_rgba

    rgba = np.ascontiguousarray(source_to_rgba(source), dtype=np.uint8)
    return int(rgba.shape[1]), int(rgba.shape[0]), rgba.tobytes()


def _rebase_blobs(node: Any, base: int) -> None:
    """Shift blob indices of one command by ``base`` (blobs are numbered per frame)."""
    if isinstance(node, list):
        for item in node:
            _rebase_blobs(item, base)
    elif isinstance(node, dict):
        if "b" in node:
            node["b"] += base
        if "img" in node:
            node["img"] += base


def _make_forwarder(name: str, base: Callable[..., Any]) -> Callable[..., Any]:
    def forwarder(self: RecordingContext, *args: Any, **kwargs: Any) -> Any:
        return self._rec_invoke(name, base, args, kwargs)

    forwarder.__name__ = name
    forwarder.__qualname__ = f"RecordingContext.{name}"
    forwarder.__doc__ = base.__doc__
    return forwarder


for _name in FORWARDED_METHODS:
    _base = getattr(WebGLRenderingContext, _name, None)
    if callable(_base):
        setattr(RecordingContext, _name, _make_forwarder(_name, _base))
del _name, _base


def _get_extension(self: RecordingContext, *args: Any, **kwargs: Any) -> Any:
    """getExtension, forwarded (the browser enables it too), handing out the extension object
    wrapped so its own calls are forwarded as well (``remote_extensions.py``)."""
    ext = self._rec_invoke("getExtension", WebGLRenderingContext.getExtension, args, kwargs)
    return remote_extensions.wrap(self, ext)


RecordingContext.getExtension = _get_extension  # type: ignore[method-assign]


class RemoteCanvas(Canvas):
    """A ``Canvas`` whose WebGL context is a ``RecordingContext`` with the given renderer
    (``NullRenderer`` for browser-only, a software renderer for side by side; ``None`` = the
    context's default, the software pipeline)."""

    def __init__(self, width: int = 300, height: int = 150, *, renderer: Any = None) -> None:
        super().__init__(width, height)
        self._remote_renderer = renderer

    def getContext(
        self, context_id: str, attributes: Any = None, *, renderer: Any = None
    ) -> RecordingContext | None:
        if context_id not in ("webgl", "experimental-webgl"):
            return None
        if self._context is None:
            chosen = renderer if renderer is not None else self._remote_renderer
            self._context = RecordingContext(self, attributes, renderer=chosen)
        return self._context  # type: ignore[return-value]

    @property
    def recorder(self) -> RecordingContext | None:
        return self._context  # type: ignore[return-value]
