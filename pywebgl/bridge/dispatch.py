"""Run a batch of JavaScript WebGL calls on pywebgl contexts and encode the result.

A ``Session`` is one Node process's view of Python: its contexts (each on its own
``Canvas``), one id table for every WebGL object (ids are allocated by JavaScript for the
objects it creates, negative ids by Python for objects it hands out first: uniform locations,
extension objects), and one handler per IDL overload, built once from the IDL table.  A call
reaches the public ``WebGLRenderingContext`` method with plain Python values and NumPy arrays.

Error rule: a Python exception inside a call never stops the batch.  A ``TypeError`` from the
batch's last call (the one whose result JavaScript is waiting for) is thrown in JavaScript; any
other exception, or a ``TypeError`` from a queued call (JavaScript's own IDL conversions make
that rare, and the call has already returned there), is logged as one line on stderr.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Callable
from typing import Any, TextIO

import numpy as np

from pywebgl.bridge import wire
from pywebgl.bridge.ext_calls import OP_EXT_METHOD, ExtensionCalls
from pywebgl.bridge.videos import Videos
from pywebgl.webgl import idl
from pywebgl.webgl.canvas import Canvas
from pywebgl.webgl.color_spaces import convert_from_srgb
from pywebgl.webgl.context_loss import prevent_loss_default
from pywebgl.webgl.image_bitmap import ImageBitmap
from pywebgl.webgl.objects import WebGLActiveInfo, WebGLShaderPrecisionFormat
from pywebgl.webgl.timer_queries import task_boundary

# bridge operations (negative codes) and their argument counts
OP_SELECT, OP_CREATE, OP_RESIZE, OP_DESTROY = -1, -2, -3, -4
OP_EXT_CALL, OP_DECODE_IMAGE, OP_READ_CANVAS, OP_RELEASE = -5, -6, -7, -8
OP_TASK_BOUNDARY = -10  # the Node event loop turned (timer query results, requested restores)
OP_PRESENT = -11  # the window composited the canvas (Canvas.present, WebGL 1.0 section 2.2)
OP_RASTERIZE_TEXT = -12  # [request JSON]: a 2D canvas's text mask (pywebgl.pages.text)
OP_TRANSFER = -13  # read the canvas, then clear it (OffscreenCanvas transferToImageBitmap)
OP_LOSS_PREVENTED = -14  # a page's webglcontextlost listener called preventDefault()
OP_VIDEO = -15  # <video> files: support, open, frame, close (pywebgl/bridge/videos.py)
OP_ARITY = {
    OP_SELECT: 1, OP_CREATE: 4, OP_RESIZE: 2, OP_DESTROY: 0,
    OP_EXT_CALL: 3, OP_DECODE_IMAGE: 3, OP_READ_CANVAS: 0, OP_RELEASE: 1,
    OP_TASK_BOUNDARY: 0, OP_PRESENT: 0, OP_RASTERIZE_TEXT: 1, OP_TRANSFER: 0,
    OP_LOSS_PREVENTED: 0, OP_VIDEO: 2,
}  # fmt: skip

_BUFFER_TYPES = {"AllowSharedBufferSource", "BufferSource", "ArrayBufferView"}
_LIST_DTYPES = {"Float32List": np.float32, "Int32List": np.int32}


_UNKNOWN = object()


class BridgeTypeError(TypeError):
    """A TypeError to rethrow in JavaScript from the call that raised it."""


class Session:
    """The Python side of one Node process (see the module doc)."""

    def __init__(self, log: TextIO | None = None) -> None:
        self.table = idl.load()
        self.log = log or sys.stderr
        self.contexts: dict[int, Any] = {}
        self.extensions: dict[tuple[int, str], Any] = {}  # (context id, name) -> extension
        self.bound_class: dict[int, type] = {}  # the class self.bound[id] was taken from
        self.canvases: dict[int, Canvas] = {}
        self.bound: dict[int, list[Callable[..., Any]]] = {}
        self.objects: dict[int, Any] = {}
        self.ids: dict[int, int] = {}  # id(python object) -> bridge id
        self._next_local = -1
        self.current_id = 0
        self.reported_lost: set[int] = set()
        self._foreign_context: Any = None
        self._foreigners: dict[str, Any] = {}
        ops = self.table.operations
        self.arity = [len(op.args) + (1 if _creates(op) else 0) for op in ops]
        self.convert = [self._converter(op) for op in ops]
        self.names = [op.name for op in ops]
        self._noops: list[Callable[..., Any]] = [_noop] * len(ops)
        self.ext_calls = ExtensionCalls(self)
        self.ext_objects = set(self.ext_calls.table.objects)
        self.videos = Videos()

    # -- handlers built from the IDL -----------------------------------------------------------
    def _converter(self, op: idl.Operation) -> Callable[..., Any] | None:
        """``None`` when the arguments pass through; else ``f(method, args, blobs)``."""
        objects = self.objects
        steps: list[tuple[int, Callable[[Any, list[Any]], Any]]] = []
        for k, arg in enumerate(op.args):
            ty = arg["type"]
            name = ty.get("name")
            if name in self.table.objects:
                def lookup(v: Any, b: Any, cls: str = name, foreign: Any = self._foreign) -> Any:
                    if v is None:
                        return None
                    obj = objects.get(v, _UNKNOWN)
                    return foreign(cls) if obj is _UNKNOWN else obj

                steps.append((k, lookup))
            elif name in _BUFFER_TYPES:
                steps.append((k, lambda v, b: None if v is None else wire.blob_array(*b[v])))
            elif ty.get("idl") in _LIST_DTYPES:
                steps.append((k, lambda v, b: wire.blob_array(*b[v])))
            elif ty.get("idl") == "TexImageSource":
                steps.append((k, _image_source))
        if op.name == "readPixels":
            return _read_pixels
        if _creates(op):
            register = self._register

            def create(method: Callable[..., Any], args: list[Any], blobs: list[Any]) -> Any:
                return register(args[-1], method(*_apply(steps, args[:-1], blobs)))

            return create
        if not steps:
            return None
        return lambda method, args, blobs: method(*_apply(steps, args, blobs))

    def _foreign(self, cls: str) -> Any:
        """Stand-in for an id this session never saw (an object of an earlier bridge): an
        object of that class from a context of its own, so the call sees another context's
        object (INVALID_OPERATION, WebGL 1.0 section 5.14) rather than null."""
        if cls not in self._foreigners:
            if self._foreign_context is None:
                self._foreign_context = Canvas(1, 1).getContext("webgl")
            make = getattr(self._foreign_context, "create" + cls.removeprefix("WebGL"), None)
            if cls == "WebGLShader":
                self._foreigners[cls] = self._foreign_context.createShader(0x8B31)
            else:
                self._foreigners[cls] = make() if make is not None else None
        return self._foreigners[cls]

    def _register(self, object_id: int, obj: Any) -> Any:
        self.objects[object_id] = obj
        if obj is not None:
            self.ids[id(obj)] = object_id
        return obj

    def _object_id(self, obj: Any) -> int:
        known = self.ids.get(id(obj))
        if known is not None and self.objects.get(known) is obj:
            return known
        oid = self._next_local
        self._next_local -= 1
        self._register(oid, obj)
        return oid

    # -- contexts ------------------------------------------------------------------------------
    def _select(self, ctx_id: int) -> list[Callable[..., Any]]:
        self.current_id = ctx_id
        return self._bound(ctx_id)

    def _bind(self, ctx_id: int, ctx: Any) -> list[Callable[..., Any]]:
        """The context's methods by IDL index, as its class has them now (a lost context is
        an instance of another class: webgl/context_loss.py)."""
        bound = [getattr(ctx, op.name, None) or _missing(op.name) for op in self.table.operations]
        self.bound[ctx_id] = bound
        self.bound_class[ctx_id] = type(ctx)
        return bound

    def _bound(self, ctx_id: int) -> list[Callable[..., Any]]:
        """The context's methods by IDL index; no-ops for a destroyed (or unknown) context."""
        return self.bound.get(ctx_id) or self._noops

    def _create(self, ctx_id: int, width: int, height: int, attrs: Any) -> dict[str, Any]:
        canvas = Canvas(int(width), int(height))
        # The page's own webglcontextlost listeners run later, in JavaScript: one that calls
        # preventDefault() sends OP_LOSS_PREVENTED, which makes the context restorable (and
        # restores one lost by the draw watchdog); the bridge restores a requested context at
        # the next OP_TASK_BOUNDARY, as a browser's event loop would, in a later task.
        ctx = canvas.getContext("webgl", attrs if isinstance(attrs, dict) else None)
        self.canvases[ctx_id] = canvas
        self.contexts[ctx_id] = ctx
        self._bind(ctx_id, ctx)
        return {
            "w": ctx.drawingBufferWidth,
            "h": ctx.drawingBufferHeight,
            "attrs": ctx.getContextAttributes(),
            "ext": ctx.getSupportedExtensions(),
        }

    def _destroy(self, ctx_id: int) -> None:
        ctx = self.contexts.pop(ctx_id, None)
        self.canvases.pop(ctx_id, None)
        self.bound.pop(ctx_id, None)
        self.bound_class.pop(ctx_id, None)
        for key in [k for k in self.extensions if k[0] == ctx_id]:
            del self.extensions[key]
        if ctx is not None:
            dead = [k for k, o in self.objects.items() if getattr(o, "_context", None) is ctx]
            for k in dead:
                self.ids.pop(id(self.objects.pop(k)), None)

    def _bridge_op(self, code: int, args: list[Any], blobs: list[Any]) -> Any:
        ctx_id = self.current_id
        if code == OP_CREATE:
            return self._create(*args)
        if code == OP_RESIZE:
            canvas = self.canvases.get(ctx_id)
            if canvas is not None:
                canvas.width, canvas.height = int(args[0]), int(args[1])
                ctx = self.contexts[ctx_id]
                return {"w": ctx.drawingBufferWidth, "h": ctx.drawingBufferHeight}
            return None
        if code == OP_DESTROY:
            self._destroy(ctx_id)
            return None
        if code == OP_EXT_CALL:
            return self._ext_call(*args)
        if code == OP_DECODE_IMAGE:
            from pywebgl.bridge.images import decode_image

            # [blob, width, height]: an SVG rasterized at that size, 0 x 0 = its natural size
            width, height = int(args[1]) or None, int(args[2]) or None
            return decode_image(bytes(blobs[args[0]][1]), width, height)
        if code == OP_VIDEO:
            return self.videos.handle(*args)
        if code == OP_READ_CANVAS:
            canvas = self.canvases.get(ctx_id)
            if canvas is None:
                return None
            rgba = canvas.source_array()
            return wire.Pixels(rgba, {"w": rgba.shape[1], "h": rgba.shape[0]})
        if code == OP_TRANSFER:
            canvas = self.canvases.get(ctx_id)
            if canvas is None:
                return None
            rgba = canvas.transfer_array()
            return wire.Pixels(rgba, {"w": rgba.shape[1], "h": rgba.shape[0]})
        if code == OP_RASTERIZE_TEXT:
            from pywebgl.bridge.images import rasterize_text

            return rasterize_text(args[0])
        if code == OP_LOSS_PREVENTED:
            ctx = self.contexts.get(ctx_id)
            if ctx is not None:
                prevent_loss_default(ctx)
            return None
        if code == OP_TASK_BOUNDARY:
            # timer query results become available; a restore WEBGL_lose_context.
            # restoreContext() requested happens now, as a browser's event loop runs it in a
            # later task (the context stays lost until then: context-lost-restored.html)
            ctx = self.contexts.get(ctx_id)
            if ctx is not None:
                task_boundary(ctx)
            canvas = self.canvases.get(ctx_id)
            if canvas is not None:
                canvas.process_pending_restore()
            return None
        if code == OP_PRESENT:
            canvas = self.canvases.get(ctx_id)
            if canvas is not None:
                canvas.present()
            return None
        if code == OP_RELEASE:
            for oid in args[0]:
                obj = self.objects.pop(oid, None)
                if obj is not None and self.ids.get(id(obj)) == oid:
                    del self.ids[id(obj)]
            return None
        raise wire.WireError(f"unknown bridge operation {code}")

    def _ext_call(self, ext_name: str, method: str, args: list[Any]) -> Any:
        # the object getExtension handed out: a lost context answers getExtension with null,
        # but WEBGL_lose_context.restoreContext must still reach it (WebGL 1.0 section 5.15.2)
        ext = self.extensions.get((self.current_id, ext_name))
        if ext is None:
            ctx = self.contexts.get(self.current_id)
            ext = ctx.getExtension(ext_name) if ctx is not None else None
        fn = getattr(ext, method, None) if not method.startswith("_") else None
        if not callable(fn):
            raise BridgeTypeError(f"{ext_name}.{method} is not a function")
        plain = [self.objects.get(a["o"]) if isinstance(a, dict) and "o" in a else a for a in args]
        return fn(*plain)

    # -- a batch -------------------------------------------------------------------------------
    def run(self, calls: list[Any], blobs: list[Any], want_reply: bool) -> tuple[str, list[bytes]]:
        """Run every call in order; encode the last call's result when ``want_reply``."""
        result: Any = None
        thrown: list[str] | None = None
        bound, ctx, ctx_class = self._rebind()
        arity, convert, n, i, nops = self.arity, self.convert, len(calls), 0, len(self.arity)
        while i < n:
            code = calls[i]
            start = i
            try:
                while i < n:
                    code = calls[i]
                    start = i
                    if code >= 0:
                        if code >= nops:
                            raise wire.WireError(f"unknown method index {code}")
                        k = arity[code]
                        args = calls[i + 1 : i + 1 + k]
                        i += 1 + k
                        method = bound[code]
                        conv = convert[code]
                        result = method(*args) if conv is None else conv(method, args, blobs)
                        if ctx.__class__ is not ctx_class:  # lost or restored by that call
                            bound, ctx, ctx_class = self._rebind()
                    elif code == OP_SELECT:
                        self._select(calls[i + 1])
                        bound, ctx, ctx_class = self._rebind()
                        i += 2
                    elif code == OP_EXT_METHOD:  # [object id, method index, args...]
                        k = 2 + self.ext_calls.arity[calls[i + 2]]
                        args = calls[i + 1 : i + 1 + k]
                        i += 1 + k
                        result = self.ext_calls.call(args, blobs)
                        if ctx.__class__ is not ctx_class:  # lost or restored by that call
                            bound, ctx, ctx_class = self._rebind()
                    else:
                        k = OP_ARITY[code]
                        args = calls[i + 1 : i + 1 + k]
                        i += 1 + k
                        result = self._bridge_op(code, args, blobs)
                        bound, ctx, ctx_class = self._rebind()
            except wire.WireError:
                raise
            except Exception as exc:  # noqa: BLE001 - the bridge outlives any call
                if i == start:  # the call itself could not be decoded
                    raise wire.WireError(f"bad call code {code!r} at {start}") from exc
                name = self.ext_calls.name(calls[start + 2]) if code == OP_EXT_METHOD else None
                result, thrown = self._failed(code, exc, i >= n, name)
        return self._reply(result if want_reply else None, thrown if want_reply else None)

    def _rebind(self) -> tuple[list[Callable[..., Any]], Any, type | None]:
        """The current context's method table (rebuilt when its class changed), the context
        and its class."""
        ctx = self.contexts.get(self.current_id)
        if ctx is None:
            return self._bound(self.current_id), None, None.__class__
        if self.bound_class.get(self.current_id) is not type(ctx):
            return self._bind(self.current_id, ctx), ctx, type(ctx)
        return self._bound(self.current_id), ctx, type(ctx)

    def _failed(
        self, code: int, exc: Exception, last: bool, name: str | None = None
    ) -> tuple[None, list[str] | None]:
        if name is None:
            name = self.names[code] if 0 <= code < len(self.names) else f"bridge op {code}"
        if last and isinstance(exc, TypeError):
            return None, ["TypeError", f"{name}: {exc}"]
        print(f"pywebgl.bridge: {name}: {type(exc).__name__}: {exc}", file=self.log, flush=True)
        return None, None

    def _reply(self, result: Any, thrown: list[str] | None) -> tuple[str, list[bytes]]:
        blobs: list[bytes] = []
        reply: dict[str, Any] = {"r": self.encode(result, blobs)}
        # "l": contexts pywebgl reports lost since the last reply, "rs": restored ones
        lost = [
            cid
            for cid, ctx in self.contexts.items()
            if cid not in self.reported_lost and _is_lost(ctx)
        ]
        if lost:
            self.reported_lost.update(lost)
            reply["l"] = lost
        if self.reported_lost:  # WEBGL_lose_context.restoreContext()
            restored = [
                cid
                for cid in self.reported_lost
                if cid in self.contexts and cid not in lost and not _is_lost(self.contexts[cid])
            ]
            if restored:
                self.reported_lost.difference_update(restored)
                reply["rs"] = restored
        if thrown:
            reply["t"] = thrown
        return json.dumps(reply, separators=(",", ":")), blobs

    # -- results -------------------------------------------------------------------------------
    def encode(self, value: Any, blobs: list[bytes]) -> Any:
        """A JSON-able form of a context result (see ``node/lib/results.js``)."""
        if value is None or isinstance(value, (bool, int, str)):
            return value
        if isinstance(value, float):
            return wire.finite(value)
        if isinstance(value, np.ndarray):
            cls = idl.TYPED_ARRAY_CLASSES.get(value.dtype)
            if value.dtype == np.bool_:
                return [bool(v) for v in value.reshape(-1)]
            if cls is None:
                return [self.encode(v.item(), blobs) for v in value.reshape(-1)]
            blobs.append(np.ascontiguousarray(value).tobytes())
            return {"ta": cls, "b": len(blobs) - 1}
        if isinstance(value, wire.Pixels):
            blobs.append(np.ascontiguousarray(value.data).tobytes())
            return dict(value.meta, px=len(blobs) - 1)
        if isinstance(value, (np.bool_, np.integer, np.floating)):
            return self.encode(value.item(), blobs)
        if isinstance(value, (list, tuple)):
            return [self.encode(v, blobs) for v in value]
        if isinstance(value, dict):
            return {str(k): self.encode(v, blobs) for k, v in value.items()}
        if isinstance(value, WebGLActiveInfo):
            return {"ai": [value.size, value.type, value.name]}
        if isinstance(value, WebGLShaderPrecisionFormat):
            return {"spf": [value.rangeMin, value.rangeMax, value.precision]}
        cls_name = type(value).__name__
        if cls_name in self.table.objects or cls_name in self.ext_objects:
            return {"o": self._object_id(value), "c": cls_name}
        return self._encode_extension(value, blobs)

    def _encode_extension(self, ext: Any, blobs: list[bytes]) -> Any:
        """An extension object (or an object one returns): its constants and method names."""
        self.extensions[(self.current_id, type(ext).__name__)] = ext
        consts, methods = {}, []
        for attr in dir(ext):
            if attr.startswith("_"):
                continue
            member = getattr(ext, attr, None)
            # constants are upper case but for footprints such as ASTC's "4x4"
            if isinstance(member, int) and not isinstance(member, bool) and attr[:1].isupper():
                consts[attr] = member
            elif callable(member):
                methods.append(attr)
        return {"o": self._object_id(ext), "c": type(ext).__name__, "k": consts, "m": methods}


def _noop(*args: Any) -> None:
    return None


def _missing(name: str) -> Callable[..., Any]:
    def missing(*args: Any) -> None:
        raise NotImplementedError(f"pywebgl has no {name}")

    return missing


def _creates(op: idl.Operation) -> bool:
    return op.name.startswith("create") and not op.args or op.name == "createShader"


def _apply(steps: list[tuple[int, Callable[..., Any]]], args: list[Any], blobs: list[Any]) -> list:
    out = list(args)
    for k, step in steps:
        if k < len(out):
            out[k] = step(out[k], blobs)
    return out


def _image_source(value: Any, blobs: list[Any]) -> Any:
    """A TexImageSource: ``[blob, width, height]``, straight RGBA rows top-down, or
    ``[blob, width, height, 1]`` for an ImageBitmap (uploaded as given, no unpack flip or
    premultiply: WebGL 1.0 section 5.14.8); a fifth item names the context's
    ``unpackColorSpace`` when it is not sRGB (the pixels are converted to it)."""
    if value is None:
        return None
    blob, width, height, *rest = value
    rgba = wire.blob_array(*blobs[blob]).reshape(int(height), int(width), 4)
    if rest and rest[0]:
        return ImageBitmap(rgba)
    if len(rest) > 1:
        rgba = convert_from_srgb(rgba, str(rest[1]))
    return rgba


def _read_pixels(method: Callable[..., Any], args: list[Any], blobs: list[Any]) -> Any:
    """readPixels into a copy of the caller's view; the filled bytes travel back."""
    x, y, w, h, fmt, ty, pixels = args
    if pixels is None:
        # WebGL 1.0 section 5.14.12: a null destination is INVALID_VALUE before any other
        # check; the public API records exactly that for a negative size.
        method(0, 0, -1, -1, 0x1908, 0x1401)
        return None
    target = np.array(wire.blob_array(*blobs[pixels]))
    out = method(x, y, w, h, fmt, ty, target)
    return None if out is None else wire.Pixels(target)


def _is_lost(ctx: Any) -> bool:
    try:
        return bool(ctx.isContextLost())
    except Exception:  # noqa: BLE001 - a broken context counts as lost
        return True
