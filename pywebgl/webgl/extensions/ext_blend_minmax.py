"""EXT_blend_minmax: the MIN_EXT and MAX_EXT blend equations (the blend factors are ignored:
each channel becomes min(s, d) or max(s, d)).  ``blendEquation[Separate]`` accepts them once
the extension is enabled (``api_state``); blending is ``pipeline/fragment_ops.py``'s."""

from __future__ import annotations

from pywebgl.webgl import fixed_function_extensions as X
from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_blend_minmax(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    MIN_EXT = X.MIN_EXT
    MAX_EXT = X.MAX_EXT


EXTENSION = Extension("EXT_blend_minmax", EXT_blend_minmax)
