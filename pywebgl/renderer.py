"""The seam between the API layer and whatever executes validated work.

``WebGLRenderingContext`` (``pywebgl.webgl.context``) owns every object and all state, answers
every query itself and does all validation; a ``Renderer`` never validates and never sets GL
errors.  After a call has passed validation the context hands the renderer plain data:

* ``clear(target, ClearRequest)``
* ``draw(DrawCall)``
* ``read_pixels(target, x, y, width, height) -> uint8 (height, width, 4)`` rows bottom-up
  (the context converts to the requested format/type and packs into the caller's array)
* ``read_pixels_into(target, x, y, width, height, out)`` (optional): the same pixels, for a
  rectangle wholly inside the colour attachment, written into ``out`` (a view of the caller's
  array) instead of a new array.  ``read_pixels`` must return a new array the caller may keep.
* ``flush()`` (optional): finish deferred work.  A renderer may defer the effects of draws
  (the software renderer defers colour) as long as its own ``clear``/``read_pixels``/``draw``
  see them; the context calls ``flush()`` before it reads or changes storage itself
  (compositing the drawing buffer, texture image uploads/copies/mipmaps, renderbuffer
  storage, ``finish``/``flush``).  Depth and stencil are never deferred.

The default renderer is ``pywebgl.pipeline.software_renderer.SoftwareRenderer``.  A second
renderer (the viewer's browser WebGL) plugs in behind the same context.

Storage conventions (owned by the API layer, written in place by the renderer):

* colour images: ``uint8 (h, w, 4)`` RGBA, row 0 = bottom row (GL window coordinates), so
  ``readPixels`` is a slice.  Texture levels use the same layout (row 0 = t near 0, i.e. the
  first row uploaded), with every format expanded to RGBA at upload (LUMINANCE -> (L, L, L, 1),
  ALPHA -> (0, 0, 0, A), packed 565/4444/5551 widened to 8 bits).  Extension formats have
  their own storage (``TEXTURE_STORAGE``): float32 RGBA for FLOAT / HALF_FLOAT_OES, sRGB bytes
  for SRGB_EXT / SRGB_ALPHA_EXT, float32 (h, w) depth (+ uint8 stencil) for depth textures.
* depth: ``float32 (h, w)`` window z in [0, 1]; the renderer quantises written values per
  target kind, as Chromium (ANGLE on SwiftShader) behaves: ``depth_bits == 16``
  (DEPTH_COMPONENT16) is a unorm16 buffer, rint(float32(z) * 65535) half to even, polygon
  offset unit r = 1/65535; ``depth_bits == 24`` (the drawing buffer, DEPTH_STENCIL) behaves as
  a float32 depth buffer (the value stored is float32(z), r = 2**-24).  See
  ``pywebgl.pipeline.framebuffer.quantize_depth``.
* stencil: ``uint8 (h, w)``.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from pywebgl.glsl.interface import Executable


@dataclass
class ColorAttachment:
    """One colour attachment a draw buffer writes: its storage and stored format.

    ``data`` is uint8 (h, w, 4) for the 8-bit and packed formats and "SRGB8_ALPHA8" (the
    sRGB-encoded bytes), float32 (h, w, 4) for "RGBA32F", "RGBA16F" and "RGB16F" (half float
    values rounded to binary16 when stored)."""

    data: np.ndarray
    format: str


@dataclass
class RenderTarget:
    """The attachments a draw/clear/read touches (default framebuffer or an FBO).

    ``color``/``color_format`` are COLOR_ATTACHMENT0 (what readPixels and copies read).
    ``draw_buffers``, when not empty, is what draws and clears write instead: fragment output
    i goes to ``draw_buffers[i]`` (None for a draw buffer set to NONE, WEBGL_draw_buffers).
    Empty: the one draw buffer ``color``.
    """

    width: int
    height: int
    color: np.ndarray | None  # uint8 (h, w, 4) or None (no colour attachment)
    depth: np.ndarray | None  # float32 (h, w) or None
    stencil: np.ndarray | None  # uint8 (h, w) or None
    depth_bits: int = 0  # 24 or 16 (0 without a depth buffer)
    stencil_bits: int = 0  # 8 or 0
    # Colour attachment format as stored: "RGBA8", "RGB8" (alpha reads 1), "RGBA4", "RGB565",
    # "RGB5_A1"; the renderer quantises written colours to these bit depths.
    color_format: str = "RGBA8"
    is_default: bool = True
    draw_buffers: list[ColorAttachment | None] = field(default_factory=list)

    def outputs(self) -> list[ColorAttachment | None]:
        """Fragment output i -> the attachment it writes (draw buffer 0 first)."""
        if self.draw_buffers:
            return self.draw_buffers
        if self.color is None:
            return []
        return [ColorAttachment(self.color, self.color_format)]

    def multi(self) -> bool:
        """Whether the target needs the general colour path (pipeline/color_targets.py):
        an explicit draw-buffer list, or a format the 8-bit paths do not store (float,
        sRGB)."""
        if self.draw_buffers:
            return True
        return self.color is not None and (
            self.color.dtype != np.uint8 or self.color_format == "SRGB8_ALPHA8"
        )


@dataclass
class ScissorState:
    enabled: bool = False
    box: tuple[int, int, int, int] = (0, 0, 0, 0)  # x, y, width, height


@dataclass
class StencilFace:
    func: int = 0x0207  # ALWAYS
    ref: int = 0
    value_mask: int = 0xFFFFFFFF
    write_mask: int = 0xFFFFFFFF
    fail: int = 0x1E00  # KEEP
    zfail: int = 0x1E00
    zpass: int = 0x1E00


@dataclass
class FixedFunctionState:
    """Everything the per-primitive and per-fragment stages read (GL enum values)."""

    viewport: tuple[int, int, int, int] = (0, 0, 0, 0)
    depth_range: tuple[float, float] = (0.0, 1.0)
    scissor: ScissorState = field(default_factory=ScissorState)
    cull_face_enabled: bool = False
    cull_face: int = 0x0405  # BACK
    front_face: int = 0x0901  # CCW
    polygon_offset_fill: bool = False
    polygon_offset: tuple[float, float] = (0.0, 0.0)  # factor, units
    line_width: float = 1.0
    depth_test: bool = False
    depth_func: int = 0x0201  # LESS
    depth_mask: bool = True
    stencil_test: bool = False
    stencil_front: StencilFace = field(default_factory=StencilFace)
    stencil_back: StencilFace = field(default_factory=StencilFace)
    blend: bool = False
    blend_equation: tuple[int, int] = (0x8006, 0x8006)  # FUNC_ADD rgb, alpha
    blend_func: tuple[int, int, int, int] = (1, 0, 1, 0)  # src rgb, dst rgb, src a, dst a
    blend_color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    color_mask: tuple[bool, bool, bool, bool] = (True, True, True, True)
    dither: bool = True
    sample_coverage: bool = False
    sample_alpha_to_coverage: bool = False
    # extensions (pywebgl/webgl/fixed_function_extensions.py); the defaults are GL's
    polygon_offset_clamp: float = 0.0  # EXT_polygon_offset_clamp (0: no clamp)
    polygon_offset_line: bool = False  # WEBGL_polygon_mode: offset for LINE-mode polygons
    polygon_mode: int = 0x1B02  # WEBGL_polygon_mode: FILL_WEBGL or LINE_WEBGL (0x1B01)
    depth_clamp: bool = False  # EXT_depth_clamp: no near/far clipping, window z clamped
    clip_origin: int = 0x8CA1  # EXT_clip_control: LOWER_LEFT_EXT or UPPER_LEFT_EXT (0x8CA2)
    clip_depth_mode: int = 0x935E  # NEGATIVE_ONE_TO_ONE_EXT or ZERO_TO_ONE_EXT (0x935F)


@dataclass
class TextureSnapshot:
    """One texture unit binding as the sampler needs it (ES 2.0.25 section 3.7).

    ``levels[face][level]`` is one image stored as ``storage`` says (``TEXTURE_STORAGE``);
    2D textures have one face, cube maps six in the order +X, -X, +Y, -Y, +Z, -Z.
    ``complete`` already folds in the WebGL rules (NPOT needs CLAMP_TO_EDGE and a non-mipmap
    min filter; cube faces square and matching; float filtering needs its _linear extension);
    an incomplete texture samples as (0, 0, 0, 1).
    """

    target: int  # TEXTURE_2D 0x0DE1 or TEXTURE_CUBE_MAP 0x8513
    levels: list[list[np.ndarray]]
    min_filter: int
    mag_filter: int
    wrap_s: int
    wrap_t: int
    complete: bool
    # Hashable identity of the texture's current images and parameters, or None.  With one
    # the software renderer reuses its sampler across draws; the API layer must change it
    # whenever the texture changes.
    cache_key: Hashable | None = None
    # How the level images are stored (TEXTURE_STORAGE); the sampler converts on fetch.
    storage: str = "rgba8"
    # EXT_texture_filter_anisotropic: TEXTURE_MAX_ANISOTROPY_EXT (1.0 = isotropic filtering)
    max_anisotropy: float = 1.0


#: TextureSnapshot.storage -> what each level image of that storage is:
#: "rgba8": uint8 (h, w, 4) unorm RGBA (UNSIGNED_BYTE and the packed types, expanded);
#: "srgb8": uint8 (h, w, 4) sRGB-encoded RGB + linear alpha (EXT_sRGB), decoded to linear
#: before filtering (EXT_sRGB spec, 3.7.14); "float": float32 (h, w, 4) (OES_texture_float,
#: OES_texture_half_float already rounded to binary16), sampled unclamped; "depth": float32
#: (h, w) depth in [0, 1] (WEBGL_depth_texture), sampled as (d, d, d, 1).
TEXTURE_STORAGE = ("rgba8", "srgb8", "float", "depth")


@dataclass
class AttributeSource:
    """What vertex fetch reads for one attribute location (ES 2.0.25 section 2.8)."""

    enabled: bool
    constant: np.ndarray  # float32 (4,) current generic value, used when not enabled
    data: np.ndarray | None = None  # uint8 view of the whole bound buffer
    size: int = 4
    type: int = 0x1406  # FLOAT
    normalized: bool = False
    stride: int = 0  # 0 means tightly packed
    offset: int = 0
    # ANGLE_instanced_arrays: 0 reads element = vertex; d > 0 reads element floor(instance / d)
    divisor: int = 0


@dataclass
class DrawCall:
    executable: Executable
    mode: int  # POINTS .. TRIANGLE_FAN
    count: int
    first: int = 0  # drawArrays
    indices: np.ndarray | None = None  # drawElements: decoded int64 (count,) vertex indices
    attributes: dict[int, AttributeSource] = field(default_factory=dict)  # location -> source
    uniforms: dict[str, np.ndarray] = field(default_factory=dict)
    textures: dict[str, list[TextureSnapshot]] = field(default_factory=dict)  # sampler slot
    state: FixedFunctionState = field(default_factory=FixedFunctionState)
    target: RenderTarget | None = None
    draw_id: int = 0  # increases per draw in a context; tracers use it
    # ANGLE_instanced_arrays: the draw repeated for instances 0 .. instance_count-1, instance
    # major (every primitive of instance 0, then of instance 1, ...); 1 for plain draws
    instance_count: int = 1
    # called with the ShaderTimeout when this draw's shading ran past the draw time budget
    # (pywebgl/glsl/watchdog.py); the WebGL context loses itself.  None: the renderer raises.
    on_timeout: Callable[[Exception], None] | None = None


@dataclass
class ClearRequest:
    color: tuple[float, float, float, float] | None  # None: colour not cleared
    depth: float | None
    stencil: int | None
    scissor: ScissorState = field(default_factory=ScissorState)
    color_mask: tuple[bool, bool, bool, bool] = (True, True, True, True)
    depth_mask: bool = True
    stencil_write_mask: int = 0xFFFFFFFF  # front-face write mask (ES 2.0.25 section 4.2.3)
    dither: bool = True
    # the clear colour as given, for float attachments (not clamped to [0, 1] there:
    # WEBGL_color_buffer_float, EXT_color_buffer_half_float); None: ``color``
    color_unclamped: tuple[float, float, float, float] | None = None


class Renderer(Protocol):
    def clear(self, target: RenderTarget, request: ClearRequest) -> None: ...

    def draw(self, call: DrawCall) -> None: ...

    def read_pixels(
        self, target: RenderTarget, x: int, y: int, width: int, height: int
    ) -> np.ndarray: ...


class NullRenderer:
    """Executes nothing: the context still validates and keeps all state, only pixels are
    skipped.  Used where nothing needs drawing in Python (the viewer's browser-only mode,
    frames a replay never captures).  ``read_pixels`` returns what the target holds."""

    def clear(self, target: RenderTarget, request: ClearRequest) -> None:
        return None

    def draw(self, call: DrawCall) -> None:
        return None

    def flush(self) -> None:
        return None

    def read_pixels(
        self, target: RenderTarget, x: int, y: int, width: int, height: int
    ) -> np.ndarray:
        if target.color is None:
            return np.zeros((height, width, 4), dtype=np.uint8)
        return target.color[y : y + height, x : x + width].copy()
