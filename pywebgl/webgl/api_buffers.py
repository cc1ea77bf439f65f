"""Buffers and vertex attributes (ES 2.0.25 sections 2.7-2.9; WebGL 1.0 sections 5.14.5,
5.14.10, 6.1-6.6)."""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.webgl import enums as E
from pywebgl.webgl import validate as V
from pywebgl.webgl.objects import WebGLBuffer


class BufferAPI:
    _BUFFER_TARGETS = V.BUFFER_TARGETS  # a WebGL 2 context has more (api_webgl2_buffers.py)
    _BUFFER_USAGES = V.BUFFER_USAGES

    # -- buffers ------------------------------------------------------------------------------
    def _bound_buffer(self: Any, target: int) -> WebGLBuffer | None:
        if target == E.ARRAY_BUFFER:
            return self._buffers.array_buffer
        return self._vertex_array.element_array_buffer

    def bindBuffer(self: Any, target: int, buffer: WebGLBuffer | None) -> None:
        t = V.to_int(target, "target")
        if t not in self._BUFFER_TARGETS:
            self._error(E.INVALID_ENUM, "bindBuffer: target")
            return
        if buffer is not None:
            if not self._check_object(buffer, WebGLBuffer, "buffer", bind=True):
                return
            # WebGL 1.0 section 6.1: a buffer's target is fixed by its first binding.
            if buffer._target is not None and buffer._target != t:
                self._error(E.INVALID_OPERATION, "bindBuffer: buffer bound to another target")
                return
            buffer._target = t
        if t == E.ARRAY_BUFFER:
            self._buffers.array_buffer = buffer
        else:
            self._vertex_array.element_array_buffer = buffer

    def bufferData(self: Any, target: int, data_or_size: Any, usage: int) -> None:
        t, u = V.to_int(target, "target"), V.to_int(usage, "usage")
        if data_or_size is None:
            self._error(E.INVALID_VALUE, "bufferData: null data")
            return
        if isinstance(data_or_size, (int, float, np.integer, np.floating)) and not isinstance(
            data_or_size, bool
        ):
            size = V.to_intptr(data_or_size)
            data = None
        else:
            data = V.buffer_bytes(data_or_size)
            if data is None:
                raise TypeError("bufferData: data must be a size or a BufferSource")
            size = int(data.size)
        if t not in self._BUFFER_TARGETS:
            self._error(E.INVALID_ENUM, "bufferData: target")
            return
        if u not in self._BUFFER_USAGES:
            self._error(E.INVALID_ENUM, "bufferData: usage")
            return
        if size < 0:
            self._error(E.INVALID_VALUE, "bufferData: negative size")
            return
        buf = self._bound_buffer(t)
        if buf is None:
            self._error(E.INVALID_OPERATION, "bufferData: no buffer bound")
            return
        if not self._storage.allows(size, buf._data.nbytes):  # memory.py
            self._error(E.OUT_OF_MEMORY, "bufferData: size too large")
            return
        if data is None:
            try:
                data = np.zeros(size, dtype=np.uint8)
            except MemoryError:
                self._error(E.OUT_OF_MEMORY, "bufferData: size too large")
                return
        buf._data = data
        buf._usage = u

    def bufferSubData(self: Any, target: int, offset: int, data: Any) -> None:
        t, off = V.to_int(target, "target"), V.to_intptr(offset, "offset")
        if data is None:
            # WebGL 1.0 section 5.14.5: "If data is null then an INVALID_VALUE error is
            # generated" (conformance buffer-data-and-buffer-sub-data)
            self._error(E.INVALID_VALUE, "bufferSubData: null data")
            return
        raw = V.buffer_bytes(data)
        if raw is None:
            raise TypeError("bufferSubData: data must be a BufferSource")
        if t not in self._BUFFER_TARGETS:
            self._error(E.INVALID_ENUM, "bufferSubData: target")
            return
        buf = self._bound_buffer(t)
        if buf is None:
            self._error(E.INVALID_OPERATION, "bufferSubData: no buffer bound")
            return
        if off < 0 or off + raw.size > buf._data.size:
            self._error(E.INVALID_VALUE, "bufferSubData: range outside the buffer")
            return
        buf._data[off : off + raw.size] = raw

    def getBufferParameter(self: Any, target: int, pname: int) -> Any:
        t, p = V.to_int(target), V.to_int(pname)
        if t not in self._BUFFER_TARGETS or p not in (E.BUFFER_SIZE, E.BUFFER_USAGE):
            self._error(E.INVALID_ENUM, "getBufferParameter: target/pname")
            return None
        buf = self._bound_buffer(t)
        if buf is None:
            self._error(E.INVALID_OPERATION, "getBufferParameter: no buffer bound")
            return None
        return int(buf._data.size) if p == E.BUFFER_SIZE else buf._usage

    # -- vertex attributes -------------------------------------------------------------------
    def _attrib_index(self: Any, index: Any, fn: str) -> int | None:
        i = V.to_int(index, "index")
        if i < 0 or i >= limits.MAX_VERTEX_ATTRIBS:
            self._error(E.INVALID_VALUE, f"{fn}: index out of range")
            return None
        return i

    def enableVertexAttribArray(self: Any, index: int) -> None:
        i = self._attrib_index(index, "enableVertexAttribArray")
        if i is not None:
            self._vertex_array.attribs[i].enabled = True

    def disableVertexAttribArray(self: Any, index: int) -> None:
        i = self._attrib_index(index, "disableVertexAttribArray")
        if i is not None:
            self._vertex_array.attribs[i].enabled = False

    def vertexAttribPointer(
        self: Any,
        index: int,
        size: int,
        type: int,  # noqa: A002 - IDL name
        normalized: bool,
        stride: int,
        offset: int,
    ) -> None:
        i = self._attrib_index(index, "vertexAttribPointer")
        if i is None:
            return
        sz, ty = V.to_int(size), V.to_int(type)
        st, off = V.to_int(stride), V.to_intptr(offset)
        if sz < 1 or sz > 4:
            self._error(E.INVALID_VALUE, "vertexAttribPointer: size")
            return
        if ty not in V.ATTRIB_TYPES:
            self._error(E.INVALID_ENUM, "vertexAttribPointer: type")
            return
        if st < 0 or st > 255:  # WebGL 1.0 section 6.9
            self._error(E.INVALID_VALUE, "vertexAttribPointer: stride")
            return
        if off < 0:
            self._error(E.INVALID_VALUE, "vertexAttribPointer: offset")
            return
        tsize = V.ATTRIB_TYPES[ty]
        if off % tsize or st % tsize:  # WebGL 1.0 section 6.4
            self._error(E.INVALID_OPERATION, "vertexAttribPointer: unaligned offset/stride")
            return
        buf = self._buffers.array_buffer
        if buf is None and off != 0:  # WebGL 1.0 section 6.5 (no client-side arrays)
            self._error(E.INVALID_OPERATION, "vertexAttribPointer: no ARRAY_BUFFER bound")
            return
        a = self._vertex_array.attribs[i]
        a.buffer, a.size, a.type, a.normalized, a.stride, a.offset = (
            buf, sz, ty, V.to_bool(normalized), st, off
        )

    def _set_current_attrib(self: Any, index: Any, values: list[float], fn: str) -> None:
        i = self._attrib_index(index, fn)
        if i is None:
            return
        cur = np.array([0.0, 0.0, 0.0, 1.0], dtype=np.float32)
        with np.errstate(over="ignore"):  # doubles beyond float32 become +-inf, as in JS
            cur[: len(values)] = values
        self._generic_attribs.values[i] = cur

    def _attrib_vector(self: Any, index: Any, values: Any, n: int, fn: str) -> None:
        arr = V.float_sequence(values, fn)
        if arr.size < n:
            self._error(E.INVALID_VALUE, f"{fn}: array too short")
            return
        self._set_current_attrib(index, [float(v) for v in arr[:n]], fn)

    def vertexAttrib1f(self: Any, index: int, x: float) -> None:
        self._set_current_attrib(index, [V.to_float(x)], "vertexAttrib1f")

    def vertexAttrib2f(self: Any, index: int, x: float, y: float) -> None:
        self._set_current_attrib(index, [V.to_float(x), V.to_float(y)], "vertexAttrib2f")

    def vertexAttrib3f(self: Any, index: int, x: float, y: float, z: float) -> None:
        vals = [V.to_float(x), V.to_float(y), V.to_float(z)]
        self._set_current_attrib(index, vals, "vertexAttrib3f")

    def vertexAttrib4f(self: Any, index: int, x: float, y: float, z: float, w: float) -> None:
        vals = [V.to_float(x), V.to_float(y), V.to_float(z), V.to_float(w)]
        self._set_current_attrib(index, vals, "vertexAttrib4f")

    def vertexAttrib1fv(self: Any, index: int, values: Any) -> None:
        self._attrib_vector(index, values, 1, "vertexAttrib1fv")

    def vertexAttrib2fv(self: Any, index: int, values: Any) -> None:
        self._attrib_vector(index, values, 2, "vertexAttrib2fv")

    def vertexAttrib3fv(self: Any, index: int, values: Any) -> None:
        self._attrib_vector(index, values, 3, "vertexAttrib3fv")

    def vertexAttrib4fv(self: Any, index: int, values: Any) -> None:
        self._attrib_vector(index, values, 4, "vertexAttrib4fv")

    def getVertexAttrib(self: Any, index: int, pname: int) -> Any:
        i = self._attrib_index(index, "getVertexAttrib")
        if i is None:
            return None
        a = self._vertex_array.attribs[i]
        p = V.to_int(pname)
        if p == E.VERTEX_ATTRIB_ARRAY_BUFFER_BINDING:
            return a.buffer
        if p == E.VERTEX_ATTRIB_ARRAY_ENABLED:
            return a.enabled
        if p == E.VERTEX_ATTRIB_ARRAY_SIZE:
            return a.size
        if p == E.VERTEX_ATTRIB_ARRAY_STRIDE:
            return a.stride
        if p == E.VERTEX_ATTRIB_ARRAY_TYPE:
            return a.type
        if p == E.VERTEX_ATTRIB_ARRAY_NORMALIZED:
            return a.normalized
        if p == E.CURRENT_VERTEX_ATTRIB:
            return self._generic_attribs.values[i].copy()
        if p == E.VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE and self._extension_enabled(
            "ANGLE_instanced_arrays"
        ):
            return a.divisor
        self._error(E.INVALID_ENUM, "getVertexAttrib: pname")
        return None

    def getVertexAttribOffset(self: Any, index: int, pname: int) -> int:
        i = self._attrib_index(index, "getVertexAttribOffset")
        if i is None:
            return 0
        if V.to_int(pname) != E.VERTEX_ATTRIB_ARRAY_POINTER:
            self._error(E.INVALID_ENUM, "getVertexAttribOffset: pname")
            return 0
        return self._vertex_array.attribs[i].offset
