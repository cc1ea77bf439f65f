"""WEBGL_compressed_texture_astc: the 28 ASTC formats (14 footprints, linear RGBA and
SRGB8_ALPHA8) for compressedTexImage2D / compressedTexSubImage2D (``api_compressed.py``: any
size; sub-images start on and cover whole blocks unless they reach the level's edge), and
``getSupportedProfiles()``.  pywebgl decodes the LDR profile (``pywebgl.webgl.compressed.astc``;
HDR content decodes to the error colour), so the only profile is "ldr"."""

from __future__ import annotations

from pywebgl.webgl.compressed import astc
from pywebgl.webgl.extensions import Extension, ExtensionObject


class WEBGL_compressed_texture_astc(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    def getSupportedProfiles(self) -> list[str] | None:  # noqa: N802 - WebGL method name
        """The ASTC profiles decoded: ["ldr"]; None for a lost context."""
        if self._live() is None:
            return None
        return ["ldr"]


for _enum, _name, *_ in astc.ROWS:
    setattr(WEBGL_compressed_texture_astc, _name, _enum)

EXTENSION = Extension("WEBGL_compressed_texture_astc", WEBGL_compressed_texture_astc)
