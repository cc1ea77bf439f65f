"""EXT_float_blend: blending into 32-bit float colour attachments.  Without it a draw with
BLEND enabled and an RGBA32F draw buffer is INVALID_OPERATION (``api_draw``).  No constants,
no methods."""

from __future__ import annotations

from pywebgl.webgl.extensions import Extension, ExtensionObject


class EXT_float_blend(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    pass


EXTENSION = Extension("EXT_float_blend", EXT_float_blend)
