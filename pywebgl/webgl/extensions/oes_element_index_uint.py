"""OES_element_index_uint: drawElements with UNSIGNED_INT indices (``api_draw``).  The object
has no members."""

from __future__ import annotations

from pywebgl.webgl.extensions import Extension, ExtensionObject


class OES_element_index_uint(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    pass


EXTENSION = Extension("OES_element_index_uint", OES_element_index_uint)
