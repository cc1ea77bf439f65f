"""The fixed-function state five extensions add, in one table the API mixins consult.

* EXT_blend_minmax: blend equations MIN_EXT / MAX_EXT (``blendEquation[Separate]``).
* EXT_depth_clamp: the DEPTH_CLAMP_EXT capability.
* WEBGL_polygon_mode: the POLYGON_OFFSET_LINE_WEBGL capability, POLYGON_MODE_WEBGL.
* EXT_polygon_offset_clamp: POLYGON_OFFSET_CLAMP_EXT.
* EXT_clip_control: CLIP_ORIGIN_EXT, CLIP_DEPTH_MODE_EXT.

Each capability and parameter exists only once its extension is enabled on the context
(before that enable/disable/isEnabled/getParameter answer INVALID_ENUM, as for any unknown
enum: WebGL 1.0 section 5.14.14).  The values live in ``FixedFunctionState``
(``pywebgl/renderer.py``) under the attribute names below.
"""

from __future__ import annotations

from typing import Any

MIN_EXT = 0x8007
MAX_EXT = 0x8008
DEPTH_CLAMP_EXT = 0x864F
POLYGON_OFFSET_LINE_WEBGL = 0x2A02
POLYGON_MODE_WEBGL = 0x0B40
LINE_WEBGL = 0x1B01
FILL_WEBGL = 0x1B02
POLYGON_OFFSET_CLAMP_EXT = 0x8E1B
CLIP_ORIGIN_EXT = 0x935C
CLIP_DEPTH_MODE_EXT = 0x935D
LOWER_LEFT_EXT = 0x8CA1
UPPER_LEFT_EXT = 0x8CA2
NEGATIVE_ONE_TO_ONE_EXT = 0x935E
ZERO_TO_ONE_EXT = 0x935F

# cap -> (extension, FixedFunctionState attribute)
CAPABILITIES: dict[int, tuple[str, str]] = {
    DEPTH_CLAMP_EXT: ("EXT_depth_clamp", "depth_clamp"),
    POLYGON_OFFSET_LINE_WEBGL: ("WEBGL_polygon_mode", "polygon_offset_line"),
}

# pname -> (extension, FixedFunctionState attribute, Python type of the answer)
PARAMETERS: dict[int, tuple[str, str, type]] = {
    DEPTH_CLAMP_EXT: ("EXT_depth_clamp", "depth_clamp", bool),
    POLYGON_OFFSET_LINE_WEBGL: ("WEBGL_polygon_mode", "polygon_offset_line", bool),
    POLYGON_MODE_WEBGL: ("WEBGL_polygon_mode", "polygon_mode", int),
    POLYGON_OFFSET_CLAMP_EXT: ("EXT_polygon_offset_clamp", "polygon_offset_clamp", float),
    CLIP_ORIGIN_EXT: ("EXT_clip_control", "clip_origin", int),
    CLIP_DEPTH_MODE_EXT: ("EXT_clip_control", "clip_depth_mode", int),
}

MINMAX_EQUATIONS = frozenset({MIN_EXT, MAX_EXT})


def capability(ctx: Any, cap: int) -> str | None:
    """The FixedFunctionState attribute of an extension capability enabled on ``ctx``."""
    entry = CAPABILITIES.get(cap)
    if entry is None or not ctx._extension_enabled(entry[0]):
        return None
    return entry[1]


def parameters_of(extension: str) -> dict[int, Any]:
    """The getParameter pnames ``extension`` adds, as its object's ``_parameters``."""

    def reader(attr: str, kind: type) -> Any:
        return lambda ctx: kind(getattr(ctx._fixed, attr))

    return {pname: reader(attr, kind)
            for pname, (ext, attr, kind) in PARAMETERS.items() if ext == extension}


def blend_equation_allowed(ctx: Any, mode: int) -> bool:
    """MIN_EXT / MAX_EXT are blend equations once EXT_blend_minmax is enabled."""
    return mode in MINMAX_EQUATIONS and ctx._extension_enabled("EXT_blend_minmax")
