"""EXT_frag_depth: fragment shaders may write ``gl_FragDepthEXT`` (``#extension
GL_EXT_frag_depth``), which replaces the interpolated window depth of the fragment, clamped
to [0, 1], in the depth test and the depth write (the pipeline draws such programs on its
layered path: the depth is known only after shading).  No constants, no methods."""

from __future__ import annotations

from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_frag_depth(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    pass


EXTENSION = Extension("EXT_frag_depth", EXT_frag_depth)
