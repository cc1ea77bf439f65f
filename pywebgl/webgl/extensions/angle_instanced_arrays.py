"""ANGLE_instanced_arrays: instanced drawing (WebGL extension registry #19).

The divisor is vertex array state (``state.VertexAttrib.divisor``; a bound
OES_vertex_array_object keeps its own); the draws are ``api_draw``'s, with the instance
count and the extension's extra rules: primcount < 0 is INVALID_VALUE, primcount 0 draws
nothing, an instanced draw needs an active attribute with divisor 0 (INVALID_OPERATION), and
the attribute range check covers instanced arrays (element (primcount - 1) // divisor).  The
extension has no GLSL side.
"""

from __future__ import annotations

from pywebgl.webgl import enums as E
from pywebgl.webgl import validate as V
from pywebgl.webgl.extensions import Extension, ExtensionObject


class ANGLE_instanced_arrays(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE = E.VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE

    def drawArraysInstancedANGLE(
        self, mode: int, first: int, count: int, primcount: int
    ) -> None:
        gl = self._live()
        if gl is None:
            return
        gl._run_plan(gl._plan_arrays(
            "drawArraysInstancedANGLE", mode, first, count, primcount, instanced=True
        ))

    def drawElementsInstancedANGLE(
        self, mode: int, count: int, type: int, offset: int, primcount: int  # noqa: A002
    ) -> None:
        gl = self._live()
        if gl is None:
            return
        gl._run_plan(gl._plan_elements(
            "drawElementsInstancedANGLE", mode, count, type, offset, primcount, instanced=True
        ))

    def vertexAttribDivisorANGLE(self, index: int, divisor: int) -> None:
        gl = self._live()
        if gl is None:
            return
        i = gl._attrib_index(index, "vertexAttribDivisorANGLE")
        if i is None:
            return
        # GLuint: WebIDL wraps modulo 2**32 (V.to_int gives the signed view)
        gl._vertex_array.attribs[i].divisor = V.to_int(divisor) & 0xFFFFFFFF


EXTENSION = Extension("ANGLE_instanced_arrays", ANGLE_instanced_arrays)
