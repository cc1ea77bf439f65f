"""WEBGL_depth_texture: DEPTH_COMPONENT (UNSIGNED_SHORT / UNSIGNED_INT) and DEPTH_STENCIL
(UNSIGNED_INT_24_8_WEBGL) 2D textures, level 0, null data only; texSubImage2D,
copyTexSubImage2D and generateMipmap on them are INVALID_OPERATION.  Stored as float32 (h, w)
depth (+ uint8 stencil), sampled as (d, d, d, 1) with NEAREST or LINEAR filtering
(``texel_formats.py``, ``pipeline/texels.py``)."""

from __future__ import annotations

from pywebgl.webgl import texel_formats as TF
from pywebgl.webgl.extensions import Extension, ExtensionObject


class WEBGL_depth_texture(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    UNSIGNED_INT_24_8_WEBGL = TF.UNSIGNED_INT_24_8_WEBGL


EXTENSION = Extension("WEBGL_depth_texture", WEBGL_depth_texture)
