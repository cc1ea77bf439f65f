"""OES_texture_half_float_linear: HALF_FLOAT_OES textures may use LINEAR and the
mipmap-linear filters (without it such a texture is incomplete), and generateMipmap."""

from __future__ import annotations

from pywebgl.webgl.extensions import Extension, ExtensionObject


class OES_texture_half_float_linear(ExtensionObject):  # noqa: N801 - the extension's name
    pass


EXTENSION = Extension("OES_texture_half_float_linear", OES_texture_half_float_linear)
