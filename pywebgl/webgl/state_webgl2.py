"""The state a WebGL 2 context adds to WebGL 1's (ES 3.0.6 chapter 6 state tables 6.2-6.39),
in plain dataclasses held by ``WebGL2RenderingContext`` beside ``state.py``'s groups.

The WebGL 1 groups keep the state both versions share: ``FramebufferBindings.framebuffer`` is
the DRAW_FRAMEBUFFER binding (FRAMEBUFFER_BINDING is its alias in ES 3.0), the vertex array
state (``state.VertexArrayState``) holds the divisors and the ELEMENT_ARRAY_BUFFER binding.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from pywebgl import limits
from pywebgl.webgl import enums as E


@dataclass
class IndexedBinding:
    """One indexed binding point of UNIFORM_BUFFER or TRANSFORM_FEEDBACK_BUFFER (ES 3.0.6
    section 2.10.1.1): the buffer and, for bindBufferRange, its range (size 0 = whole)."""

    buffer: Any = None
    offset: int = 0
    size: int = 0


@dataclass
class Webgl2Buffers:
    """The generic binding points ES 3.0 adds (ES 3.0.6 section 2.10; table 6.3)."""

    copy_read: Any = None
    copy_write: Any = None
    pixel_pack: Any = None
    pixel_unpack: Any = None
    uniform: Any = None
    transform_feedback: Any = None
    uniform_bindings: list[IndexedBinding] = field(
        default_factory=lambda: [
            IndexedBinding() for _ in range(limits.MAX_UNIFORM_BUFFER_BINDINGS)
        ]
    )


@dataclass
class Webgl2PixelStore:
    """The pixel-store parameters ES 3.0 adds (ES 3.0.6 table 3.1 and 4.5)."""

    unpack_row_length: int = 0
    unpack_image_height: int = 0
    unpack_skip_pixels: int = 0
    unpack_skip_rows: int = 0
    unpack_skip_images: int = 0
    pack_row_length: int = 0
    pack_skip_pixels: int = 0
    pack_skip_rows: int = 0


@dataclass
class Webgl2Units:
    """Per texture unit: the 3D and 2D-array bindings and the bound sampler object."""

    binding_3d: list[Any] = field(
        default_factory=lambda: [None] * limits.MAX_COMBINED_TEXTURE_IMAGE_UNITS
    )
    binding_2d_array: list[Any] = field(
        default_factory=lambda: [None] * limits.MAX_COMBINED_TEXTURE_IMAGE_UNITS
    )
    samplers: list[Any] = field(
        default_factory=lambda: [None] * limits.MAX_COMBINED_TEXTURE_IMAGE_UNITS
    )


@dataclass
class Webgl2Misc:
    """Single values: the read framebuffer binding and the drawing buffer's READ_BUFFER,
    RASTERIZER_DISCARD, the active query of each target."""

    read_framebuffer: Any = None  # None = the drawing buffer
    default_read_buffer: int = E.BACK  # BACK or NONE
    rasterizer_discard: bool = False
    active_queries: dict[int, Any] = field(default_factory=dict)  # target -> WebGLQuery
