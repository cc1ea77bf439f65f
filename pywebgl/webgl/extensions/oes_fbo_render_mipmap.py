"""OES_fbo_render_mipmap: framebufferTexture2D may attach any mip level (without it a
level other than 0 is INVALID_VALUE, ES 2.0.25 section 4.4.3).  No constants, no methods."""

from __future__ import annotations

from pywebgl.webgl.extensions import Extension, ExtensionObject


class OES_fbo_render_mipmap(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    pass


EXTENSION = Extension("OES_fbo_render_mipmap", OES_fbo_render_mipmap)
