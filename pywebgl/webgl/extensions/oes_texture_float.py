"""OES_texture_float: type FLOAT for texImage2D / texSubImage2D with every unsized format,
stored as float32 and sampled unclamped (``texel_formats.py``); NEAREST filtering only unless
OES_texture_float_linear is enabled too (``api_draw.texture_snapshot``)."""

from __future__ import annotations

from pywebgl.webgl.extensions import Extension, ExtensionObject


class OES_texture_float(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    pass


EXTENSION = Extension("OES_texture_float", OES_texture_float)
