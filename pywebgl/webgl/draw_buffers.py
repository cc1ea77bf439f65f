"""WEBGL_draw_buffers on the API side: colour attachment points 1..7, ``drawBuffersWEBGL``,
the DRAW_BUFFERi / MAX_* queries and the draw-time rule on missing fragment outputs.

Rules from the EXT_draw_buffers (ES 2.0) specification as WebGL 1.0 adopts it, checked in
ANGLE's order (ValidateDrawBuffersBase): a count above MAX_DRAW_BUFFERS is INVALID_VALUE; a
value other than NONE, BACK or COLOR_ATTACHMENTi is INVALID_ENUM; COLOR_ATTACHMENTi with
i >= MAX_COLOR_ATTACHMENTS, BACK on a framebuffer object, COLOR_ATTACHMENTj in slot i != j,
or on the default framebuffer anything but one BACK or NONE, is INVALID_OPERATION.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from pywebgl import limits
from pywebgl.webgl import enums as E
from pywebgl.webgl import validate as V

NAME = "WEBGL_draw_buffers"
COLOR_ATTACHMENT15 = E.COLOR_ATTACHMENT0 + 15
DRAW_BUFFER0 = 0x8825
MAX_COLOR_ATTACHMENTS = 0x8CDF
MAX_DRAW_BUFFERS = 0x8824


def enabled(ctx: Any) -> bool:
    return ctx._extension_enabled(NAME)


def color_point_index(point: int) -> int | None:
    """i for COLOR_ATTACHMENTi (0..15), else None."""
    i = point - E.COLOR_ATTACHMENT0
    return i if 0 <= i <= 15 else None


def attachment_point_ok(ctx: Any, point: int) -> bool:
    """Whether ``point`` is an attachment point of this context (COLOR_ATTACHMENT1..7 only
    with the extension enabled; WebGL's four points always)."""
    if point in V.ATTACHMENT_POINTS:
        return True
    i = color_point_index(point)
    return i is not None and i < limits.MAX_COLOR_ATTACHMENTS and enabled(ctx)


def draw_buffer(ctx: Any, i: int) -> int:
    """The value of DRAW_BUFFERi_WEBGL for the bound framebuffer."""
    fb = ctx._framebuffers.framebuffer
    if fb is None:
        return ctx._framebuffers.default_draw_buffer if i == 0 else E.NONE
    bufs = fb._draw_buffers
    return bufs[i] if i < len(bufs) else E.NONE


def _draw_buffer_reader(i: int) -> Any:
    return lambda ctx: draw_buffer(ctx, i)


# The getParameter pnames the extension adds (its object's ``_parameters``).
PARAMETERS: dict[int, Any] = {
    MAX_DRAW_BUFFERS: lambda ctx: limits.MAX_DRAW_BUFFERS,
    MAX_COLOR_ATTACHMENTS: lambda ctx: limits.MAX_COLOR_ATTACHMENTS,
    **{DRAW_BUFFER0 + i: _draw_buffer_reader(i) for i in range(limits.MAX_DRAW_BUFFERS)},
}


def draw_buffers_webgl(ctx: Any, buffers: Sequence[int], fn: str = "drawBuffersWEBGL") -> None:
    """``drawBuffersWEBGL(sequence<GLenum> buffers)``, and WebGL 2's ``drawBuffers`` (ES 3.0.6
    section 4.2.1 has the same rules)."""
    if isinstance(buffers, (str, bytes)) or not hasattr(buffers, "__len__"):
        raise TypeError(f"{fn}: buffers must be a sequence of GLenum")
    bufs = [V.to_int(b, "buffers") for b in buffers]
    if len(bufs) > limits.MAX_DRAW_BUFFERS:
        ctx._error(E.INVALID_VALUE, f"{fn}: more than MAX_DRAW_BUFFERS_WEBGL buffers")
        return
    fb = ctx._framebuffers.framebuffer
    for i, b in enumerate(bufs):
        index = color_point_index(b)
        if b not in (E.NONE, E.BACK) and index is None:
            ctx._error(E.INVALID_ENUM, f"{fn}: buffers[{i}] is not NONE, BACK or a colour "
                       "attachment")
            return
        if index is not None and index >= limits.MAX_COLOR_ATTACHMENTS:
            ctx._error(E.INVALID_OPERATION, f"{fn}: buffers[{i}] past MAX_COLOR_ATTACHMENTS")
            return
        if fb is None and index is not None:
            ctx._error(E.INVALID_OPERATION, f"{fn}: the default framebuffer takes only BACK "
                       "or NONE")
            return
        if fb is not None and (b == E.BACK or (index is not None and index != i)):
            ctx._error(E.INVALID_OPERATION, f"{fn}: buffers[{i}] must be NONE or "
                       f"COLOR_ATTACHMENT{i}_WEBGL")
            return
    if fb is None:
        if len(bufs) != 1:
            ctx._error(E.INVALID_OPERATION, f"{fn}: the default framebuffer takes one buffer")
            return
        ctx._framebuffers.default_draw_buffer = bufs[0]
        return
    fb._draw_buffers = bufs or [E.NONE]


def missing_outputs(ctx: Any, outputs: int) -> bool:
    """Whether a draw writes an active draw buffer the fragment shader has no output for
    (INVALID_OPERATION at draw, conformance webgl-draw-buffers: "Active draw buffers with
    missing frag outputs").  ``outputs``: how many of gl_FragData[0..] the shader defines.
    A colour mask with every channel off writes nothing and passes."""
    if ctx._context_kind != "webgl" or not enabled(ctx) or not any(ctx._fixed.color_mask):
        return False  # a WebGL 1 rule: in ES 3.0 such a draw buffer's values are undefined
    fb = ctx._framebuffers.framebuffer
    if fb is None:  # the drawing buffer: BACK needs output 0
        return outputs < 1 and ctx._framebuffers.default_draw_buffer != E.NONE
    for i, b in enumerate(fb._draw_buffers):
        if b != E.NONE and i >= outputs and b in fb._attachments:
            return True
    return False
