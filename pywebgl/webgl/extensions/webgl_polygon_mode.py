"""WEBGL_polygon_mode: ``polygonModeWEBGL(face, mode)`` with FILL_WEBGL / LINE_WEBGL for
FRONT_AND_BACK, the POLYGON_MODE_WEBGL parameter and the POLYGON_OFFSET_LINE_WEBGL
capability.  In LINE mode every triangle that survives culling is drawn as its three edges,
rasterised as lines, with the polygon offset when POLYGON_OFFSET_LINE_WEBGL is enabled
(``pipeline/polygon_mode.py``)."""

from __future__ import annotations

from pywebgl.webgl import enums as E
from pywebgl.webgl import fixed_function_extensions as X
from pywebgl.webgl import validate as V
from pywebgl.webgl.extensions import Extension, ExtensionObject


class WEBGL_polygon_mode(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    _parameters = X.parameters_of("WEBGL_polygon_mode")
    POLYGON_MODE_WEBGL = X.POLYGON_MODE_WEBGL
    POLYGON_OFFSET_LINE_WEBGL = X.POLYGON_OFFSET_LINE_WEBGL
    LINE_WEBGL = X.LINE_WEBGL
    FILL_WEBGL = X.FILL_WEBGL

    def polygonModeWEBGL(self, face: int, mode: int) -> None:
        gl = self._live()
        if gl is None:
            return
        f, m = V.to_int(face, "face"), V.to_int(mode, "mode")
        # the extension spec: face must be FRONT_AND_BACK (one mode for both faces)
        if f != E.FRONT_AND_BACK:
            gl._error(E.INVALID_ENUM, "polygonModeWEBGL: face must be FRONT_AND_BACK")
            return
        if m not in (X.LINE_WEBGL, X.FILL_WEBGL):
            gl._error(E.INVALID_ENUM, "polygonModeWEBGL: mode")
            return
        gl._fixed.polygon_mode = m


EXTENSION = Extension("WEBGL_polygon_mode", WEBGL_polygon_mode)
