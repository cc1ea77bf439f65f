"""Buffers on a WebGL 2 context: the ES 3.0 targets (ES 3.0.6 section 2.10, table 2.8), their
binding rule (WebGL 2.0 section 5.1), the offset/length forms of bufferData/bufferSubData,
getBufferSubData (WebGL 2.0 section 3.7.3), copyBufferSubData (ES 3.0.6 section 2.10.5), the
indexed UNIFORM_BUFFER / TRANSFORM_FEEDBACK_BUFFER bindings (bindBufferBase/Range, section
2.10.1.1) and getIndexedParameter."""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import validate as V
from pywebgl.webgl.objects import WebGLBuffer

# target -> the Webgl2Buffers attribute holding its generic binding
_GENERIC = {
    E2.COPY_READ_BUFFER: "copy_read",
    E2.COPY_WRITE_BUFFER: "copy_write",
    E2.PIXEL_PACK_BUFFER: "pixel_pack",
    E2.PIXEL_UNPACK_BUFFER: "pixel_unpack",
    E2.UNIFORM_BUFFER: "uniform",
    E2.TRANSFORM_FEEDBACK_BUFFER: "transform_feedback",
}
TARGETS = frozenset({E.ARRAY_BUFFER, E.ELEMENT_ARRAY_BUFFER, *_GENERIC})
_INDEXED = {  # target -> (binding pname, start pname, size pname)
    E2.UNIFORM_BUFFER: (E2.UNIFORM_BUFFER_BINDING, E2.UNIFORM_BUFFER_START,
                        E2.UNIFORM_BUFFER_SIZE),
    E2.TRANSFORM_FEEDBACK_BUFFER: (E2.TRANSFORM_FEEDBACK_BUFFER_BINDING,
                                   E2.TRANSFORM_FEEDBACK_BUFFER_START,
                                   E2.TRANSFORM_FEEDBACK_BUFFER_SIZE),
}
USAGES = frozenset({
    E.STREAM_DRAW, E.STATIC_DRAW, E.DYNAMIC_DRAW, E2.STREAM_READ, E2.STREAM_COPY,
    E2.STATIC_READ, E2.STATIC_COPY, E2.DYNAMIC_READ, E2.DYNAMIC_COPY,
})


def _element_bytes(view: Any) -> int:
    """Bytes per element of an ArrayBufferView (1 for bytes-like objects and DataView)."""
    if isinstance(view, np.ndarray):
        return view.dtype.itemsize
    return 1


def _elements(view: Any, fn: str) -> np.ndarray:
    """The view's bytes (a copy), or TypeError for something that is no BufferSource."""
    raw = V.buffer_bytes(view)
    if raw is None:
        raise TypeError(f"{fn}: data must be an ArrayBufferView")
    return raw


def _slice(ctx: Any, view: Any, src_offset: Any, length: Any, fn: str) -> np.ndarray | None:
    """``srcData`` from element ``srcOffset``, ``length`` elements (0: to the end): the WebGL
    2.0 section 3.7.3 rule, INVALID_VALUE past the view's end."""
    raw = _elements(view, fn)
    size = _element_bytes(view)
    off, n = V.to_int(src_offset) & 0xFFFFFFFF, V.to_int(length) & 0xFFFFFFFF
    count = raw.size // size
    if off > count or (n and off + n > count):
        ctx._error(E.INVALID_VALUE, f"{fn}: srcOffset/length outside srcData")
        return None
    end = count if n == 0 else off + n
    return raw[off * size:end * size]


class Webgl2BufferAPI:
    _BUFFER_TARGETS = TARGETS
    _BUFFER_USAGES = USAGES

    def _bound_buffer(self: Any, target: int) -> WebGLBuffer | None:
        if target == E.ARRAY_BUFFER:
            return self._buffers.array_buffer
        if target == E.ELEMENT_ARRAY_BUFFER:
            return self._vertex_array.element_array_buffer
        return getattr(self._buffers2, _GENERIC[target])

    def _set_binding(self: Any, target: int, buffer: WebGLBuffer | None) -> None:
        if target == E.ARRAY_BUFFER:
            self._buffers.array_buffer = buffer
        elif target == E.ELEMENT_ARRAY_BUFFER:
            self._vertex_array.element_array_buffer = buffer
        else:
            setattr(self._buffers2, _GENERIC[target], buffer)

    def _bindable(self: Any, target: int, buffer: WebGLBuffer | None, fn: str) -> bool:
        """Object checks, then WebGL 2.0 section 5.1: a buffer that was bound to
        ELEMENT_ARRAY_BUFFER is bound to no other target, and one bound to another target
        never to ELEMENT_ARRAY_BUFFER (INVALID_OPERATION)."""
        if buffer is None:
            return True
        if not self._check_object(buffer, WebGLBuffer, "buffer", bind=True):
            return False
        first = buffer._target
        if first is not None and (first == E.ELEMENT_ARRAY_BUFFER) != (
            target == E.ELEMENT_ARRAY_BUFFER
        ):
            self._error(E.INVALID_OPERATION, f"{fn}: an element array buffer binds only to "
                        "ELEMENT_ARRAY_BUFFER (WebGL 2.0 section 5.1)")
            return False
        if first is None:
            buffer._target = target
        return True

    def bindBuffer(self: Any, target: int, buffer: WebGLBuffer | None) -> None:
        t = V.to_int(target, "target")
        if t not in TARGETS:
            self._error(E.INVALID_ENUM, "bindBuffer: target")
            return
        if self._bindable(t, buffer, "bindBuffer"):
            self._set_binding(t, buffer)

    def bufferData(self: Any, target: int, data_or_size: Any, usage: int,
                   srcOffset: Any = None, length: Any = 0) -> None:  # noqa: N803 - IDL names
        if srcOffset is not None and data_or_size is not None:
            if V.to_int(target) not in TARGETS:
                self._error(E.INVALID_ENUM, "bufferData: target")
                return
            data = _slice(self, data_or_size, srcOffset, length, "bufferData")
            if data is None:
                return
            data_or_size = data
        super().bufferData(target, data_or_size, usage)  # type: ignore[misc]

    def bufferSubData(self: Any, target: int, offset: int, data: Any,
                      srcOffset: Any = None, length: Any = 0) -> None:  # noqa: N803
        if srcOffset is not None and data is not None:
            if V.to_int(target) not in TARGETS:
                self._error(E.INVALID_ENUM, "bufferSubData: target")
                return
            part = _slice(self, data, srcOffset, length, "bufferSubData")
            if part is None:
                return
            data = part
        super().bufferSubData(target, offset, data)  # type: ignore[misc]

    def getBufferSubData(self: Any, target: int, srcByteOffset: int, dstBuffer: Any,
                         dstOffset: int = 0, length: int = 0) -> None:  # noqa: N803
        """Copy buffer bytes into ``dstBuffer`` (a writable NumPy array; WebGL 2.0 section
        3.7.3): element ``dstOffset`` on, ``length`` elements (0: to the end)."""
        fn = "getBufferSubData"
        if not isinstance(dstBuffer, np.ndarray):
            raise TypeError(f"{fn}: dstBuffer must be an ArrayBufferView (NumPy array)")
        t, src = V.to_int(target), V.to_intptr(srcByteOffset)
        d_off, n = V.to_int(dstOffset) & 0xFFFFFFFF, V.to_int(length) & 0xFFFFFFFF
        if t not in TARGETS:
            self._error(E.INVALID_ENUM, f"{fn}: target")
            return
        buf = self._bound_buffer(t)
        if buf is None:
            self._error(E.INVALID_OPERATION, f"{fn}: no buffer bound")
            return
        if self._transform_feedback_uses(buf):
            self._error(E.INVALID_OPERATION, f"{fn}: buffer in use by transform feedback")
            return
        flat = dstBuffer.reshape(-1)
        size = flat.dtype.itemsize
        if src < 0 or d_off > flat.size or (n and d_off + n > flat.size):
            self._error(E.INVALID_VALUE, f"{fn}: offset or length out of range")
            return
        count = (flat.size - d_off) if n == 0 else n
        if src + count * size > buf._data.size:
            self._error(E.INVALID_VALUE, f"{fn}: range past the buffer's end")
            return
        out = flat[d_off:d_off + count]
        out.view(np.uint8)[:] = buf._data[src:src + count * size]
        if not np.shares_memory(flat, dstBuffer):  # a non-contiguous view: write it back
            dstBuffer.reshape(-1)[:] = flat

    def copyBufferSubData(self: Any, readTarget: int, writeTarget: int, readOffset: int,
                          writeOffset: int, size: int) -> None:  # noqa: N803 - IDL names
        fn = "copyBufferSubData"
        rt, wt = V.to_int(readTarget), V.to_int(writeTarget)
        ro, wo, n = V.to_intptr(readOffset), V.to_intptr(writeOffset), V.to_intptr(size)
        if rt not in TARGETS or wt not in TARGETS:
            self._error(E.INVALID_ENUM, f"{fn}: target")
            return
        rb, wb = self._bound_buffer(rt), self._bound_buffer(wt)
        if rb is None or wb is None:
            self._error(E.INVALID_OPERATION, f"{fn}: no buffer bound")
            return
        if (rb._target == E.ELEMENT_ARRAY_BUFFER) != (wb._target == E.ELEMENT_ARRAY_BUFFER):
            self._error(E.INVALID_OPERATION, f"{fn}: element array and other buffer data do "
                        "not mix (WebGL 2.0 section 5.1)")
            return
        if ro < 0 or wo < 0 or n < 0 or ro + n > rb._data.size or wo + n > wb._data.size:
            self._error(E.INVALID_VALUE, f"{fn}: range outside a buffer")
            return
        if rb is wb and abs(ro - wo) < n:
            self._error(E.INVALID_VALUE, f"{fn}: overlapping ranges of one buffer")
            return
        wb._data[wo:wo + n] = rb._data[ro:ro + n]

    # getBufferParameter: BufferAPI's, over the WebGL 2 targets of _BUFFER_TARGETS

    # -- indexed bindings (ES 3.0.6 section 2.10.1.1) ----------------------------------------
    def _indexed(self: Any, target: int) -> list[Any]:
        if target == E2.UNIFORM_BUFFER:
            return self._buffers2.uniform_bindings
        return self._transform_feedback._bindings

    def _bind_indexed(self: Any, fn: str, target: Any, index: Any, buffer: Any,
                      offset: int, size: int, ranged: bool) -> None:
        t, i = V.to_int(target), V.to_int(index) & 0xFFFFFFFF
        if t not in _INDEXED:
            self._error(E.INVALID_ENUM, f"{fn}: target")
            return
        points = self._indexed(t)
        if i >= len(points):
            self._error(E.INVALID_VALUE, f"{fn}: index past the binding points")
            return
        if t == E2.TRANSFORM_FEEDBACK_BUFFER and self._transform_feedback._active:
            self._error(E.INVALID_OPERATION, f"{fn}: transform feedback is active")
            return
        if buffer is not None and ranged:
            align = limits.UNIFORM_BUFFER_OFFSET_ALIGNMENT if t == E2.UNIFORM_BUFFER else 4
            if size <= 0 or offset < 0 or offset % align or (
                t == E2.TRANSFORM_FEEDBACK_BUFFER and size % 4
            ):
                self._error(E.INVALID_VALUE, f"{fn}: offset/size (alignment {align})")
                return
        if not self._bindable(t, buffer, fn):
            return
        point = points[i]
        point.buffer, point.offset, point.size = buffer, offset, size
        self._set_binding(t, buffer)  # the generic binding too (ES 3.0.6 section 2.10.1.1)

    def bindBufferBase(self: Any, target: int, index: int, buffer: WebGLBuffer | None) -> None:
        self._bind_indexed("bindBufferBase", target, index, buffer, 0, 0, False)

    def bindBufferRange(self: Any, target: int, index: int, buffer: WebGLBuffer | None,
                        offset: int, size: int) -> None:
        self._bind_indexed("bindBufferRange", target, index, buffer,
                           V.to_intptr(offset), V.to_intptr(size), True)

    def getIndexedParameter(self: Any, target: int, index: int) -> Any:
        t, i = V.to_int(target), V.to_int(index) & 0xFFFFFFFF
        for buffer_target, (binding, start, size) in _INDEXED.items():
            if t in (binding, start, size):
                points = self._indexed(buffer_target)
                if i >= len(points):
                    self._error(E.INVALID_VALUE, "getIndexedParameter: index out of range")
                    return None
                point = points[i]
                if t == binding:
                    return point.buffer
                return point.offset if t == start else point.size
        self._error(E.INVALID_ENUM, "getIndexedParameter: target")
        return None

    def _transform_feedback_uses(self: Any, buffer: WebGLBuffer) -> bool:
        tf = self._transform_feedback
        return tf._active and any(p.buffer is buffer for p in tf._bindings)

    def deleteBuffer(self: Any, buffer: WebGLBuffer | None) -> None:
        super().deleteBuffer(buffer)  # type: ignore[misc]
        if buffer is None or not buffer._deleted or buffer._context is not self:
            return
        b2 = self._buffers2
        for attr in _GENERIC.values():
            if getattr(b2, attr) is buffer:
                setattr(b2, attr, None)
        for point in [*b2.uniform_bindings, *self._transform_feedback._bindings]:
            if point.buffer is buffer:
                point.buffer, point.offset, point.size = None, 0, 0
