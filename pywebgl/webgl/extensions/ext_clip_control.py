"""EXT_clip_control: ``clipControlEXT(origin, depth)`` and the CLIP_ORIGIN_EXT /
CLIP_DEPTH_MODE_EXT parameters.  UPPER_LEFT_EXT flips window y (and with it the sign of a
polygon's area, so that facing is unchanged); ZERO_TO_ONE_EXT maps z_d in [0, 1] to the depth
range and moves the near clip plane to z = 0 (``pipeline/clip_control.py``)."""

from __future__ import annotations

from pywebgl.webgl import enums as E
from pywebgl.webgl import fixed_function_extensions as X
from pywebgl.webgl import validate as V
from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_clip_control(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    _parameters = X.parameters_of("EXT_clip_control")
    LOWER_LEFT_EXT = X.LOWER_LEFT_EXT
    UPPER_LEFT_EXT = X.UPPER_LEFT_EXT
    NEGATIVE_ONE_TO_ONE_EXT = X.NEGATIVE_ONE_TO_ONE_EXT
    ZERO_TO_ONE_EXT = X.ZERO_TO_ONE_EXT
    CLIP_ORIGIN_EXT = X.CLIP_ORIGIN_EXT
    CLIP_DEPTH_MODE_EXT = X.CLIP_DEPTH_MODE_EXT

    def clipControlEXT(self, origin: int, depth: int) -> None:
        gl = self._live()
        if gl is None:
            return
        o, d = V.to_int(origin, "origin"), V.to_int(depth, "depth")
        if o not in (X.LOWER_LEFT_EXT, X.UPPER_LEFT_EXT):
            gl._error(E.INVALID_ENUM, "clipControlEXT: origin")
            return
        if d not in (X.NEGATIVE_ONE_TO_ONE_EXT, X.ZERO_TO_ONE_EXT):
            gl._error(E.INVALID_ENUM, "clipControlEXT: depth")
            return
        gl._fixed.clip_origin = o
        gl._fixed.clip_depth_mode = d


EXTENSION = Extension("EXT_clip_control", EXT_clip_control)
