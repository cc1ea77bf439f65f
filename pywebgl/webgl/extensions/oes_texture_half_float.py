"""OES_texture_half_float: type HALF_FLOAT_OES (texel data a Uint16Array of binary16 values)
for texImage2D / texSubImage2D with every unsized format; stored as float32 rounded to
binary16 (``texel_formats.py``); NEAREST filtering only unless OES_texture_half_float_linear
is enabled too."""

from __future__ import annotations

from pywebgl.webgl import texel_formats as TF
from pywebgl.webgl.extensions import Extension, ExtensionObject


class OES_texture_half_float(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    HALF_FLOAT_OES = TF.HALF_FLOAT_OES


EXTENSION = Extension("OES_texture_half_float", OES_texture_half_float)
