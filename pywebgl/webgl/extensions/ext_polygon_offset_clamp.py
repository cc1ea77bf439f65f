"""EXT_polygon_offset_clamp: ``polygonOffsetClampEXT(factor, units, clamp)`` and the
POLYGON_OFFSET_CLAMP_EXT parameter.  The offset o = m * factor + r * units is limited to
min(o, clamp) for clamp > 0 and max(o, clamp) for clamp < 0 (``pipeline/setup.py``);
``polygonOffset`` is ``polygonOffsetClampEXT`` with clamp 0 (no clamp)."""

from __future__ import annotations

from pywebgl.webgl import fixed_function_extensions as X
from pywebgl.webgl import validate as V
from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_polygon_offset_clamp(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    _parameters = X.parameters_of("EXT_polygon_offset_clamp")
    POLYGON_OFFSET_CLAMP_EXT = X.POLYGON_OFFSET_CLAMP_EXT

    def polygonOffsetClampEXT(self, factor: float, units: float, clamp: float) -> None:
        gl = self._live()
        if gl is None:
            return
        values = (V.to_float(factor), V.to_float(units), V.to_float(clamp))
        gl._fixed.polygon_offset = values[:2]
        gl._fixed.polygon_offset_clamp = values[2]


EXTENSION = Extension("EXT_polygon_offset_clamp", EXT_polygon_offset_clamp)
