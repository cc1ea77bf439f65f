"""OES_vertex_array_object: vertex array objects (WebGL extension registry #5).

A ``WebGLVertexArrayObjectOES`` owns a ``state.VertexArrayState``: every attribute array's
enable flag, pointer, buffer binding and divisor, and the ELEMENT_ARRAY_BUFFER binding.  The
context's ``_vertex_array`` is the bound object's state, or the default vertex array's (bound
as null).  The current generic attribute values and the ARRAY_BUFFER binding are context
state, not part of a VAO (the extension's "New State" table).  Deleting a buffer removes it
only from the bound vertex array (ES 3.0.6 section 5.1.2 as the extension adopts it); other
vertex arrays keep drawing from it, so its storage is kept while one refers to it
(``buffer_referenced``).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from pywebgl.webgl import enums as E
from pywebgl.webgl.extensions import Extension, ExtensionObject
from pywebgl.webgl.objects import WebGLBuffer, WebGLVertexArrayObjectOES
from pywebgl.webgl.state import VertexArrayState, bind_vertex_array


def vertex_arrays(gl: Any) -> Iterator[VertexArrayState]:
    """The default vertex array and every vertex array object of ``gl`` not deleted."""
    yield gl._default_vertex_array
    for obj in list(gl._objects):
        if isinstance(obj, WebGLVertexArrayObjectOES) and not obj._deleted:
            yield obj._state


def buffer_referenced(gl: Any, buffer: WebGLBuffer) -> bool:
    """Whether a vertex array still points at ``buffer`` (then deleteBuffer keeps its data)."""
    for va in vertex_arrays(gl):
        if va.element_array_buffer is buffer or any(a.buffer is buffer for a in va.attribs):
            return True
    return False


class OES_vertex_array_object(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    VERTEX_ARRAY_BINDING_OES = E.VERTEX_ARRAY_BINDING_OES
    _parameters = {E.VERTEX_ARRAY_BINDING_OES: lambda ctx: ctx._vertex_array_binding}

    def createVertexArrayOES(self) -> WebGLVertexArrayObjectOES:
        gl = self._gl
        if self._live() is None:
            # as the context's create* (WebGL 1.0 section 5.15.2; conformance context-lost):
            # a new object already invalidated, belonging to no live context
            return WebGLVertexArrayObjectOES(None, gl._new_id(), VertexArrayState())
        return WebGLVertexArrayObjectOES(gl, gl._new_id(), VertexArrayState())

    def deleteVertexArrayOES(self, arrayObject: WebGLVertexArrayObjectOES | None) -> None:  # noqa: N803
        gl = self._live()
        if gl is None:
            return
        if not gl._owned_for_delete(arrayObject, WebGLVertexArrayObjectOES, "vertex array"):
            return
        arrayObject._deleted = True
        if gl._vertex_array_binding is arrayObject:  # the default vertex array is bound
            gl._vertex_array_binding = None
            gl._vertex_array = gl._default_vertex_array

    def isVertexArrayOES(self, arrayObject: WebGLVertexArrayObjectOES | None) -> bool:  # noqa: N803
        gl = self._live()
        if gl is None:
            return False
        if arrayObject is not None and not isinstance(arrayObject, WebGLVertexArrayObjectOES):
            raise TypeError("isVertexArrayOES: expected a WebGLVertexArrayObjectOES or None")
        return gl._is(arrayObject, WebGLVertexArrayObjectOES, needs_bind=True)

    def bindVertexArrayOES(self, arrayObject: WebGLVertexArrayObjectOES | None) -> None:  # noqa: N803
        gl = self._live()
        if gl is None:
            return
        bind_vertex_array(gl, arrayObject, WebGLVertexArrayObjectOES)


EXTENSION = Extension("OES_vertex_array_object", OES_vertex_array_object)
