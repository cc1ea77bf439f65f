"""EXT_shader_texture_lod: explicit level of detail (texture2DLodEXT, texture2DProjLodEXT,
textureCubeLodEXT) and explicit gradients (texture2DGradEXT, texture2DProjGradEXT,
textureCubeGradEXT) in fragment shaders, behind ``#extension GL_EXT_shader_texture_lod``
(``pywebgl/glsl/builtins.py``).  No API constants or methods."""

from __future__ import annotations

from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_shader_texture_lod(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    pass


EXTENSION = Extension("EXT_shader_texture_lod", EXT_shader_texture_lod)
