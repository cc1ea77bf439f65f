"""Drawing entry points WebGL 2 makes core (ES 3.0.6 sections 2.8-2.10, 4.2.3, 4.2.4): vertex
array objects, instanced draws and vertexAttribDivisor, drawBuffers, drawRangeElements, the
integer attribute entry points (vertexAttribI4*, vertexAttribIPointer), clearBuffer*, the
RASTERIZER_DISCARD capability and primitive restart (always on in WebGL 2: the type's
largest index cuts the primitives, and is exempt from the range check).

They run on the WebGL 1 machinery the extensions built (``api_draw``'s draw plans, the
``WEBGL_draw_buffers`` rules of ``draw_buffers.py``, the vertex array state of
OES_vertex_array_object), with the ES 3.0 differences: an instanced draw needs no attribute
of divisor 0 (that was ANGLE_instanced_arrays' restriction), and a draw buffer without a
fragment output is not an error (its values are undefined, ES 3.0.6 section 4.2.1).
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.renderer import ClearRequest
from pywebgl.webgl import draw_buffers as DB
from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import validate as V
from pywebgl.webgl.objects_webgl2 import WebGLVertexArrayObject
from pywebgl.webgl.state import VertexArrayState, bind_vertex_array

INTEGER_ATTRIB_TYPES = {  # vertexAttribIPointer (ES 3.0.6 table 2.5, integer types)
    E.BYTE: 1, E.UNSIGNED_BYTE: 1, E.SHORT: 2, E.UNSIGNED_SHORT: 2, E.INT: 4,
    E.UNSIGNED_INT: 4,
}
_CLEAR_LENGTHS = {E2.COLOR: 4, E2.DEPTH: 1, E2.STENCIL: 1}


class Webgl2DrawAPI:
    # -- vertex array objects (ES 3.0.6 section 2.10) ---------------------------------------
    def createVertexArray(self: Any) -> WebGLVertexArrayObject:
        return WebGLVertexArrayObject(self, self._new_id(), VertexArrayState())

    def deleteVertexArray(self: Any, vertexArray: WebGLVertexArrayObject | None) -> None:  # noqa: N803
        if not self._owned_for_delete(vertexArray, WebGLVertexArrayObject, "vertex array"):
            return
        vertexArray._deleted = True
        if self._vertex_array_binding is vertexArray:  # the default vertex array is bound
            self._vertex_array_binding = None
            self._vertex_array = self._default_vertex_array

    def isVertexArray(self: Any, vertexArray: WebGLVertexArrayObject | None) -> bool:  # noqa: N803
        return self._is(vertexArray, WebGLVertexArrayObject, needs_bind=True)

    def bindVertexArray(self: Any, vertexArray: WebGLVertexArrayObject | None) -> None:  # noqa: N803
        bind_vertex_array(self, vertexArray, WebGLVertexArrayObject)

    # -- instancing (ES 3.0.6 section 2.9.3) -------------------------------------------------
    def drawArraysInstanced(self: Any, mode: int, first: int, count: int,
                            instanceCount: int) -> None:  # noqa: N803 - IDL name
        self._run_plan(self._plan_arrays("drawArraysInstanced", mode, first, count,
                                         instanceCount, instanced=True))

    def drawElementsInstanced(self: Any, mode: int, count: int, type: int,  # noqa: A002
                              offset: int, instanceCount: int) -> None:  # noqa: N803
        self._run_plan(self._plan_elements("drawElementsInstanced", mode, count, type, offset,
                                           instanceCount, instanced=True))

    def _zero_divisor_active(self: Any, prepared: tuple, fn: str) -> bool:
        return True  # ES 3.0 lets every attribute be instanced

    def _restart_index(self: Any, dtype: np.dtype) -> int | None:
        # WebGL 2.0 section 5.18: PRIMITIVE_RESTART_FIXED_INDEX is always enabled
        return (1 << (8 * dtype.itemsize)) - 1

    def vertexAttribDivisor(self: Any, index: int, divisor: int) -> None:
        i = self._attrib_index(index, "vertexAttribDivisor")
        if i is not None:
            self._vertex_array.attribs[i].divisor = V.to_int(divisor) & 0xFFFFFFFF

    def drawRangeElements(self: Any, mode: int, start: int, end: int, count: int,
                          type: int, offset: int) -> None:  # noqa: A002
        """drawElements with the promise that indices lie in [start, end] (ES 3.0.6 section
        2.9.3): end < start is INVALID_VALUE; indices outside the range are allowed (the
        spec leaves the result undefined; pywebgl draws them as drawElements would)."""
        if V.to_int(end) < V.to_int(start):
            self._error(E.INVALID_VALUE, "drawRangeElements: end < start")
            return
        self._run_plan(self._plan_elements("drawRangeElements", mode, count, type, offset, 1))

    # -- draw buffers (ES 3.0.6 section 4.2.1) -----------------------------------------------
    def drawBuffers(self: Any, buffers: Any) -> None:
        DB.draw_buffers_webgl(self, buffers, "drawBuffers")

    # -- integer attributes (ES 3.0.6 sections 2.7, 2.8) -------------------------------------
    def vertexAttribIPointer(self: Any, index: int, size: int, type: int,  # noqa: A002
                             stride: int, offset: int) -> None:
        fn = "vertexAttribIPointer"
        i = self._attrib_index(index, fn)
        if i is None:
            return
        sz, ty, st, off = V.to_int(size), V.to_int(type), V.to_int(stride), V.to_intptr(offset)
        if sz < 1 or sz > 4:
            self._error(E.INVALID_VALUE, f"{fn}: size")
            return
        if ty not in INTEGER_ATTRIB_TYPES:
            self._error(E.INVALID_ENUM, f"{fn}: type")
            return
        if st < 0 or st > 255 or off < 0:  # WebGL 1.0 section 6.9 / 2.0 section 5.x
            self._error(E.INVALID_VALUE, f"{fn}: stride/offset")
            return
        tsize = INTEGER_ATTRIB_TYPES[ty]
        if off % tsize or st % tsize:
            self._error(E.INVALID_OPERATION, f"{fn}: unaligned offset/stride")
            return
        buf = self._buffers.array_buffer
        if buf is None and off != 0:
            self._error(E.INVALID_OPERATION, f"{fn}: no ARRAY_BUFFER bound")
            return
        a = self._vertex_array.attribs[i]
        a.buffer, a.size, a.type, a.normalized, a.stride, a.offset = buf, sz, ty, False, st, off
        a.integer = True

    def vertexAttribPointer(self: Any, index: int, size: int, type: int,  # noqa: A002
                            normalized: bool, stride: int, offset: int) -> None:
        self._call_failed = False
        super().vertexAttribPointer(index, size, type, normalized, stride, offset)  # type: ignore[misc]
        if not self._call_failed:
            self._vertex_array.attribs[V.to_int(index)].integer = False

    def _set_integer_attrib(self: Any, index: Any, values: Any, dtype: Any, fn: str) -> None:
        i = self._attrib_index(index, fn)
        if i is not None:
            self._generic_attribs.values[i] = np.array(values, dtype=np.int64).astype(dtype)

    def _integer_vector(self: Any, index: Any, values: Any, dtype: Any, fn: str) -> None:
        arr = V.int_sequence(values, fn) if dtype == np.int32 else np.asarray(
            V.int_sequence(values, fn), dtype=np.int64) & 0xFFFFFFFF
        if arr.size < 4:
            self._error(E.INVALID_VALUE, f"{fn}: array too short")
            return
        self._set_integer_attrib(index, arr[:4], dtype, fn)

    def vertexAttribI4i(self: Any, index: int, x: int, y: int, z: int, w: int) -> None:
        vals = [V.to_int(v) for v in (x, y, z, w)]
        self._set_integer_attrib(index, vals, np.int32, "vertexAttribI4i")

    def vertexAttribI4ui(self: Any, index: int, x: int, y: int, z: int, w: int) -> None:
        vals = [V.to_int(v) & 0xFFFFFFFF for v in (x, y, z, w)]
        self._set_integer_attrib(index, vals, np.uint32, "vertexAttribI4ui")

    def vertexAttribI4iv(self: Any, index: int, values: Any) -> None:
        self._integer_vector(index, values, np.int32, "vertexAttribI4iv")

    def vertexAttribI4uiv(self: Any, index: int, values: Any) -> None:
        self._integer_vector(index, values, np.uint32, "vertexAttribI4uiv")

    def getVertexAttrib(self: Any, index: int, pname: int) -> Any:
        if V.to_int(pname) == E2.VERTEX_ATTRIB_ARRAY_INTEGER:
            i = self._attrib_index(index, "getVertexAttrib")
            return None if i is None else bool(self._vertex_array.attribs[i].integer)
        return super().getVertexAttrib(index, pname)  # type: ignore[misc]

    # -- RASTERIZER_DISCARD (ES 3.0.6 section 3.1) -----------------------------------------
    def _set_capability(self: Any, cap: Any, value: bool) -> None:
        if V.to_int(cap, "cap") == E2.RASTERIZER_DISCARD:
            self._misc2.rasterizer_discard = bool(value)
            return
        super()._set_capability(cap, value)  # type: ignore[misc]

    def isEnabled(self: Any, cap: int) -> bool:
        if V.to_int(cap, "cap") == E2.RASTERIZER_DISCARD:
            return self._misc2.rasterizer_discard
        return super().isEnabled(cap)  # type: ignore[misc]

    def clear(self: Any, mask: int) -> None:
        if self._misc2.rasterizer_discard:  # ES 3.0.6 section 4.2.3: clears are discarded
            m = V.to_int(mask, "mask")
            if m & ~(E.COLOR_BUFFER_BIT | E.DEPTH_BUFFER_BIT | E.STENCIL_BUFFER_BIT):
                self._error(E.INVALID_VALUE, "clear: mask has unknown bits")
            return
        super().clear(mask)  # type: ignore[misc]

    # -- clearBuffer* (ES 3.0.6 section 4.2.3) -----------------------------------------------
    def _clear_buffer(self: Any, fn: str, buffer: Any, drawbuffer: Any, values: Any,
                      src_offset: Any, kind: str, allowed: tuple[int, ...]) -> None:
        b, db = V.to_int(buffer), V.to_int(drawbuffer)
        if b not in allowed:
            self._error(E.INVALID_ENUM, f"{fn}: buffer")
            return
        if values is not None:  # clearBufferfi passes scalars
            arr = (V.float_sequence(values, fn) if kind == "f" else V.int_sequence(values, fn))
            off = V.to_int(src_offset) & 0xFFFFFFFF
            if arr.size < off + _CLEAR_LENGTHS[b]:
                self._error(E.INVALID_VALUE, f"{fn}: values too short")
                return
            arr = arr[off:off + _CLEAR_LENGTHS[b]]
        limit = limits.MAX_DRAW_BUFFERS if b == E2.COLOR else 1
        if db < 0 or db >= limit:
            self._error(E.INVALID_VALUE, f"{fn}: drawbuffer")
            return
        target = self._framebuffer_target(fn)
        if target is None or self._misc2.rasterizer_discard:
            return
        f = self._fixed
        req = dict(color=None, depth=None, stencil=None, scissor=dataclasses.replace(f.scissor),
                   color_mask=f.color_mask, depth_mask=f.depth_mask,
                   stencil_write_mask=f.stencil_front.write_mask, dither=f.dither)
        if b == E2.COLOR:
            outputs = target.outputs()
            att = outputs[db] if db < len(outputs) else None
            if db > 0 and not target.draw_buffers:
                att = None
            if att is None:
                return  # a draw buffer set to NONE (or no attachment): nothing to clear
            if kind != "f":  # no integer colour attachments yet: every one is float/fixed
                self._error(E.INVALID_OPERATION, f"{fn}: the draw buffer is not an "
                            f"{'unsigned ' if kind == 'ui' else ''}integer buffer")
                return
            rgba = tuple(float(v) for v in arr)
            target = dataclasses.replace(target, draw_buffers=[att])
            req.update(color=tuple(min(max(v, 0.0), 1.0) for v in rgba),
                       color_unclamped=rgba)
        elif b == E2.DEPTH:
            if target.depth is None:
                return
            req["depth"] = min(max(float(arr[0]), 0.0), 1.0)
        elif b == E2.STENCIL:
            if target.stencil is None:
                return
            req["stencil"] = int(arr[0])
        else:  # DEPTH_STENCIL via clearBufferfi
            depth, stencil = src_offset
            if target.depth is not None:
                req["depth"] = min(max(V.to_float(depth), 0.0), 1.0)
            if target.stencil is not None:
                req["stencil"] = V.to_int(stencil)
            if req["depth"] is None and req["stencil"] is None:
                return
        self.renderer.clear(target, ClearRequest(**req))
        self._mark_default_dirty(target)

    def clearBufferfv(self: Any, buffer: int, drawbuffer: int, values: Any,
                      srcOffset: int = 0) -> None:  # noqa: N803
        self._clear_buffer("clearBufferfv", buffer, drawbuffer, values, srcOffset, "f",
                           (E2.COLOR, E2.DEPTH))

    def clearBufferiv(self: Any, buffer: int, drawbuffer: int, values: Any,
                      srcOffset: int = 0) -> None:  # noqa: N803
        self._clear_buffer("clearBufferiv", buffer, drawbuffer, values, srcOffset, "i",
                           (E2.COLOR, E2.STENCIL))

    def clearBufferuiv(self: Any, buffer: int, drawbuffer: int, values: Any,
                       srcOffset: int = 0) -> None:  # noqa: N803
        self._clear_buffer("clearBufferuiv", buffer, drawbuffer, values, srcOffset, "ui",
                           (E2.COLOR,))

    def clearBufferfi(self: Any, buffer: int, drawbuffer: int, depth: float,
                      stencil: int) -> None:
        self._clear_buffer("clearBufferfi", buffer, drawbuffer, None, (depth, stencil), "fi",
                           (E.DEPTH_STENCIL,))
