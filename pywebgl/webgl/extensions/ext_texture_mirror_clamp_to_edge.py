"""EXT_texture_mirror_clamp_to_edge: the MIRROR_CLAMP_TO_EDGE_EXT wrap mode for
TEXTURE_WRAP_S / TEXTURE_WRAP_T (INVALID_ENUM before the extension is enabled): the
coordinate is mirrored once about 0, then clamped to the edge texels
(``pywebgl/pipeline/sampler._wrap_coord``).  As for every wrap mode but CLAMP_TO_EDGE, an
NPOT texture using it is incomplete in WebGL 1."""

from __future__ import annotations

from pywebgl.webgl import texel_formats as TF
from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_texture_mirror_clamp_to_edge(ExtensionObject):  # noqa: N801 - the extension's name
    MIRROR_CLAMP_TO_EDGE_EXT = TF.MIRROR_CLAMP_TO_EDGE_EXT


EXTENSION = Extension("EXT_texture_mirror_clamp_to_edge", EXT_texture_mirror_clamp_to_edge)
