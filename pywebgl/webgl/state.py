"""The context's state, grouped by spec area (ES 2.0.25 chapter 6 state tables).

Plain dataclasses held as attributes of ``WebGLRenderingContext`` so that a subclass (the
viewer's recorder) or a test can snapshot them.  Fixed-function state is kept directly as the
renderer seam's ``FixedFunctionState`` (``pywebgl.renderer``); ``snapshot_fixed`` copies it for
a draw call.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.renderer import FixedFunctionState
from pywebgl.webgl import enums as E
from pywebgl.webgl.objects import (
    WebGLBuffer,
    WebGLFramebuffer,
    WebGLProgram,
    WebGLRenderbuffer,
    WebGLTexture,
)


@dataclass
class ContextAttributes:
    """WebGLContextAttributes (WebGL 1.0 section 5.2); antialias is accepted, reported false."""

    alpha: bool = True
    depth: bool = True
    stencil: bool = False
    antialias: bool = True
    premultipliedAlpha: bool = True
    preserveDrawingBuffer: bool = False
    failIfMajorPerformanceCaveat: bool = False
    powerPreference: str = "default"

    @classmethod
    def from_any(cls, attributes: object) -> ContextAttributes:
        """Build from None, a dict, another ContextAttributes or an object with attributes."""
        result = cls()
        if attributes is None:
            return result
        if isinstance(attributes, ContextAttributes):
            return copy.copy(attributes)
        if isinstance(attributes, dict):
            items = attributes.items()
        else:
            items = ((k, getattr(attributes, k)) for k in vars(cls()) if hasattr(attributes, k))
        for key, value in items:
            if key in vars(result):
                if key == "powerPreference":
                    result.powerPreference = str(value)
                else:
                    setattr(result, key, bool(value))
        return result

    def as_dict(self) -> AttributeDict:
        return AttributeDict(vars(self))


class AttributeDict(dict):
    """A dict whose keys also read as attributes (``attrs.alpha`` like JavaScript)."""

    def __getattr__(self, name: str) -> object:
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None


@dataclass
class VertexAttrib:
    """One generic vertex attribute (ES 2.0.25 table 6.2)."""

    enabled: bool = False
    buffer: WebGLBuffer | None = None
    size: int = 4
    type: int = E.FLOAT
    normalized: bool = False
    stride: int = 0  # as specified (0 = tightly packed)
    offset: int = 0
    divisor: int = 0  # ANGLE_instanced_arrays: 0 = per vertex, d = element floor(instance / d)
    integer: bool = False  # WebGL 2 vertexAttribIPointer (VERTEX_ATTRIB_ARRAY_INTEGER)


@dataclass
class VertexArrayState:
    """One vertex array object's state: attribute arrays plus the element buffer.

    The context's default vertex array is one of these; OES_vertex_array_object's objects each
    own another, and ``ctx._vertex_array`` is whichever is bound.  The current generic
    attribute values are not part of it (``GenericAttribs``; OES_vertex_array_object spec,
    "New State")."""

    attribs: list[VertexAttrib] = field(
        default_factory=lambda: [VertexAttrib() for _ in range(limits.MAX_VERTEX_ATTRIBS)]
    )
    element_array_buffer: WebGLBuffer | None = None


def bind_vertex_array(ctx: Any, vao: Any, cls: type) -> None:
    """bindVertexArray / bindVertexArrayOES: ``vao`` (a ``cls`` of this context) becomes the
    current vertex array, None the default one (ES 3.0.6 section 2.10, OES_vertex_array_object);
    a deleted or foreign object is the error of ``_check_object``."""
    if vao is None:
        ctx._vertex_array_binding = None
        ctx._vertex_array = ctx._default_vertex_array
        return
    if not ctx._check_object(vao, cls, "vertex array", bind=True):
        return
    vao._ever_bound = True
    ctx._vertex_array_binding = vao
    ctx._vertex_array = vao._state


@dataclass
class GenericAttribs:
    """The current generic vertex attribute values (ES 2.0.25 table 6.2, CURRENT_VERTEX_ATTRIB):
    context state shared by every vertex array object."""

    values: list[np.ndarray] = field(
        default_factory=lambda: [
            np.array([0.0, 0.0, 0.0, 1.0], dtype=np.float32)
            for _ in range(limits.MAX_VERTEX_ATTRIBS)
        ]
    )


@dataclass
class BufferBindings:
    array_buffer: WebGLBuffer | None = None


@dataclass
class TextureUnits:
    active: int = 0  # index, not enum
    binding_2d: list[WebGLTexture | None] = field(
        default_factory=lambda: [None] * limits.MAX_COMBINED_TEXTURE_IMAGE_UNITS
    )
    binding_cube: list[WebGLTexture | None] = field(
        default_factory=lambda: [None] * limits.MAX_COMBINED_TEXTURE_IMAGE_UNITS
    )


@dataclass
class PixelStore:
    pack_alignment: int = 4
    unpack_alignment: int = 4
    unpack_flip_y: bool = False
    unpack_premultiply_alpha: bool = False
    unpack_colorspace_conversion: int = E.BROWSER_DEFAULT_WEBGL


@dataclass
class FramebufferBindings:
    framebuffer: WebGLFramebuffer | None = None  # None = the default (drawing buffer)
    renderbuffer: WebGLRenderbuffer | None = None
    default_draw_buffer: int = 0x0405  # BACK or NONE (WEBGL_draw_buffers, drawing buffer)


@dataclass
class ClearValues:
    color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    # as given, for float colour attachments (their clear colour is not clamped)
    color_unclamped: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    depth: float = 1.0
    stencil: int = 0


@dataclass
class MultisampleState:
    coverage_value: float = 1.0
    coverage_invert: bool = False


@dataclass
class Hints:
    generate_mipmap: int = E.DONT_CARE
    fragment_shader_derivative: int = E.DONT_CARE


@dataclass
class ProgramState:
    current: WebGLProgram | None = None


def _shallow(obj: Any) -> Any:
    """``copy.copy`` of a plain dataclass instance without the pickle protocol (~10x faster;
    one snapshot per draw call)."""
    dup = object.__new__(type(obj))
    dup.__dict__.update(obj.__dict__)
    return dup


def snapshot_fixed(state: FixedFunctionState) -> FixedFunctionState:
    """An independent copy of the fixed-function state for one draw call (its fields are
    immutable values apart from the three nested records, copied too)."""
    snap = _shallow(state)
    snap.scissor = _shallow(state.scissor)
    snap.stencil_front = _shallow(state.stencil_front)
    snap.stencil_back = _shallow(state.stencil_back)
    return snap
