"""OES_texture_float_linear: FLOAT textures may use LINEAR and the mipmap-linear filters
(without it such a texture is incomplete and samples (0, 0, 0, 1)), and generateMipmap."""

from __future__ import annotations

from pywebgl.webgl.extensions import Extension, ExtensionObject


class OES_texture_float_linear(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    pass


EXTENSION = Extension("OES_texture_float_linear", OES_texture_float_linear)
