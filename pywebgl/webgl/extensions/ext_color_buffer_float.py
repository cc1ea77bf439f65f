"""EXT_color_buffer_float (WebGL 2 only, WebGL extension registry #31): R16F, RG16F, RGBA16F,
R32F, RG32F, RGBA32F and R11F_G11F_B10F become colour-renderable, for textures and
renderbuffers (``formats_webgl2.py`` reads the enabled flag).  The extension has no constants
and no methods of its own."""

from __future__ import annotations

from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_color_buffer_float(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    pass


EXTENSION = Extension("EXT_color_buffer_float", EXT_color_buffer_float)
