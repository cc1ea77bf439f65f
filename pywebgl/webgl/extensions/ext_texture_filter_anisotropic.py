"""EXT_texture_filter_anisotropic: the TEXTURE_MAX_ANISOTROPY_EXT texture parameter (a float
>= 1.0, else INVALID_VALUE; ``texel_formats.tex_parameter_extension``), the
MAX_TEXTURE_MAX_ANISOTROPY_EXT limit (16.0) and anisotropic filtering with up to that many
taps along the footprint's major axis (``pywebgl/pipeline/anisotropic.py``)."""

from __future__ import annotations

from pywebgl.webgl import texel_formats as TF
from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_texture_filter_anisotropic(ExtensionObject):  # noqa: N801 - the extension's name
    TEXTURE_MAX_ANISOTROPY_EXT = TF.TEXTURE_MAX_ANISOTROPY_EXT
    MAX_TEXTURE_MAX_ANISOTROPY_EXT = TF.MAX_TEXTURE_MAX_ANISOTROPY_EXT
    _parameters = {TF.MAX_TEXTURE_MAX_ANISOTROPY_EXT: lambda ctx: TF.MAX_ANISOTROPY}


EXTENSION = Extension("EXT_texture_filter_anisotropic", EXT_texture_filter_anisotropic)
