"""EXT_depth_clamp: the DEPTH_CLAMP_EXT capability.  While enabled, primitives are not
clipped against the near and far planes and each fragment's window z is clamped to the
depth range before the depth test (``pipeline/clip.py``, ``pipeline/depth_clamp.py``)."""

from __future__ import annotations

from pywebgl.webgl import fixed_function_extensions as X
from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_depth_clamp(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    _parameters = X.parameters_of("EXT_depth_clamp")
    DEPTH_CLAMP_EXT = X.DEPTH_CLAMP_EXT


EXTENSION = Extension("EXT_depth_clamp", EXT_depth_clamp)
