"""OES_standard_derivatives: dFdx, dFdy and fwidth in fragment shaders (GLSL side:
``GL_OES_standard_derivatives``), and the FRAGMENT_SHADER_DERIVATIVE_HINT_OES hint
(``api_state.hint``, ``getParameter``)."""

from __future__ import annotations

from pywebgl.webgl import enums as E
from pywebgl.webgl.extensions import Extension, ExtensionObject


class OES_standard_derivatives(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    FRAGMENT_SHADER_DERIVATIVE_HINT_OES = E.FRAGMENT_SHADER_DERIVATIVE_HINT_OES


EXTENSION = Extension("OES_standard_derivatives", OES_standard_derivatives)
