"""The WebGL object types (WebGL 1.0 section 5.2-5.12).

Every object belongs to the context that created it (``_context``) and carries an integer
``_id`` unique within that context (a stable handle for tracers and the viewer).  ``_deleted``
is WebGL's "marked for deletion": ``is*`` answers false and binding it fails, yet an object
that is still bound or attached keeps working until it is released (deferred deletion, WebGL
1.0 section 5.14 / ES 2.0.25 section D.1).  The payload (buffer bytes, texture levels,
renderbuffer storage, compile and link results) lives here; the context does all validation.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from pywebgl.webgl import enums as E

if TYPE_CHECKING:  # pragma: no cover
    from pywebgl.glsl.interface import CompiledShader, LinkResult, UniformSlot


class WebGLObject:
    """Base of every object a context hands out."""

    _kind = "WebGLObject"

    def __init__(self, context: Any, object_id: int) -> None:
        self._context = context  # None once invalidated by a context loss (context_loss.py)
        self._id = object_id
        self._deleted = False
        live = getattr(context, "_objects", None)
        if live is not None:
            live.add(self)  # so losing the context can invalidate it

    def __repr__(self) -> str:
        state = " deleted" if self._deleted else ""
        return f"<{self._kind} #{self._id}{state}>"


class WebGLBuffer(WebGLObject):
    _kind = "WebGLBuffer"

    def __init__(self, context: Any, object_id: int) -> None:
        super().__init__(context, object_id)
        self._target: int | None = None  # fixed at first bind (WebGL 1.0 section 6.1)
        self._data = np.zeros(0, dtype=np.uint8)
        self._usage = E.STATIC_DRAW


@dataclass
class TextureLevel:
    """One mip level of one face, expanded to RGBA at upload (see pywebgl.renderer).

    ``data`` by format/type (``storage_kind``): uint8 (h, w, 4) for UNSIGNED_BYTE, the packed
    types and SRGB_EXT / SRGB_ALPHA_EXT (sRGB-encoded bytes); float32 (h, w, 4) for FLOAT and
    HALF_FLOAT_OES (half values rounded to binary16); float32 (h, w) depth in [0, 1] for
    DEPTH_COMPONENT / DEPTH_STENCIL, whose stencil is ``stencil`` uint8 (h, w)."""

    width: int
    height: int
    internal_format: int  # ALPHA, LUMINANCE, LUMINANCE_ALPHA, RGB, RGBA, or an extension's
    type: int  # UNSIGNED_BYTE, a packed 565/4444/5551 type, or an extension's
    data: np.ndarray  # row 0 = first row uploaded
    stencil: np.ndarray | None = None  # uint8 (h, w) for DEPTH_STENCIL, else None
    depth: int = 1  # WebGL 2 TEXTURE_3D / TEXTURE_2D_ARRAY: layers (data is (d, h, w, ...))


CUBE_FACES = (
    E.TEXTURE_CUBE_MAP_POSITIVE_X,
    E.TEXTURE_CUBE_MAP_NEGATIVE_X,
    E.TEXTURE_CUBE_MAP_POSITIVE_Y,
    E.TEXTURE_CUBE_MAP_NEGATIVE_Y,
    E.TEXTURE_CUBE_MAP_POSITIVE_Z,
    E.TEXTURE_CUBE_MAP_NEGATIVE_Z,
)


class WebGLTexture(WebGLObject):
    _kind = "WebGLTexture"

    def __init__(self, context: Any, object_id: int) -> None:
        super().__init__(context, object_id)
        self._target: int | None = None  # TEXTURE_2D or TEXTURE_CUBE_MAP, fixed at first bind
        # faces[face][level] (one face for 2D, six for cube maps in CUBE_FACES order)
        self._faces: list[dict[int, TextureLevel]] = []
        self._min_filter = E.NEAREST_MIPMAP_LINEAR
        self._mag_filter = E.LINEAR
        self._wrap_s = E.REPEAT
        self._wrap_t = E.REPEAT
        self._max_anisotropy = 1.0  # EXT_texture_filter_anisotropic
        # WebGL 2 (ES 3.0.6 table 6.10): level range, LOD range, WRAP_R, compare, immutability
        self._base_level = 0
        self._max_level = 1000
        self._min_lod = -1000.0
        self._max_lod = 1000.0
        self._wrap_r = E.REPEAT
        self._compare_mode = E.NONE
        self._compare_func = E.LEQUAL
        self._immutable_levels = 0  # texStorage*: the level count, 0 = mutable

    def _set_target(self, target: int) -> None:
        self._target = target
        self._faces = [{} for _ in range(6 if target == E.TEXTURE_CUBE_MAP else 1)]

    def _face_index(self, image_target: int) -> int:
        if image_target in (E.TEXTURE_2D, 0x806F, 0x8C1A):  # TEXTURE_2D, WebGL 2's _3D, _2D_ARRAY
            return 0
        return image_target - E.TEXTURE_CUBE_MAP_POSITIVE_X

    def _level(self, image_target: int, level: int) -> TextureLevel | None:
        if not self._faces:
            return None
        return self._faces[self._face_index(image_target)].get(level)


class WebGLRenderbuffer(WebGLObject):
    _kind = "WebGLRenderbuffer"

    def __init__(self, context: Any, object_id: int) -> None:
        super().__init__(context, object_id)
        self._ever_bound = False
        self._internal_format = E.RGBA4
        self._width = 0
        self._height = 0
        self._color: np.ndarray | None = None  # uint8 (h, w, 4)
        self._depth: np.ndarray | None = None  # float32 (h, w)
        self._stencil: np.ndarray | None = None  # uint8 (h, w)
        self._samples = 0  # WebGL 2 renderbufferStorageMultisample (stored single-sample)


class WebGLVertexArrayObjectOES(WebGLObject):
    """OES_vertex_array_object's object: it owns one ``state.VertexArrayState`` (attribute
    arrays, divisors and the ELEMENT_ARRAY_BUFFER binding), swapped in while it is bound."""

    _kind = "WebGLVertexArrayObjectOES"

    def __init__(self, context: Any, object_id: int, state: Any) -> None:
        super().__init__(context, object_id)
        self._state = state  # a state.VertexArrayState
        self._ever_bound = False  # isVertexArrayOES is false until the first bind


@dataclass
class Attachment:
    """What one framebuffer attachment point refers to."""

    obj: WebGLTexture | WebGLRenderbuffer
    tex_target: int = 0  # TEXTURE_2D or a cube face (textures only)
    level: int = 0
    layer: int | None = None  # WebGL 2 framebufferTextureLayer: the layer of a 3D / array level


class WebGLFramebuffer(WebGLObject):
    _kind = "WebGLFramebuffer"

    def __init__(self, context: Any, object_id: int) -> None:
        super().__init__(context, object_id)
        self._ever_bound = False
        # attachment point enum -> Attachment (COLOR_ATTACHMENT0, DEPTH_ATTACHMENT,
        # STENCIL_ATTACHMENT, DEPTH_STENCIL_ATTACHMENT: four distinct points in WebGL 1.0, 6.6)
        self._attachments: dict[int, Attachment] = {}
        # WEBGL_draw_buffers: draw buffer i -> COLOR_ATTACHMENTi or NONE (EXT_draw_buffers:
        # initially COLOR_ATTACHMENT0 for buffer 0, NONE for the others)
        self._draw_buffers: list[int] = [E.COLOR_ATTACHMENT0]
        self._read_buffer = E.COLOR_ATTACHMENT0  # WebGL 2 readBuffer (ES 3.0.6 4.3.1)


class WebGLShader(WebGLObject):
    _kind = "WebGLShader"

    def __init__(self, context: Any, object_id: int, shader_type: int) -> None:
        super().__init__(context, object_id)
        self._type = shader_type
        self._source = ""
        self._compiled: CompiledShader | None = None
        self._attach_count = 0  # programs this shader is attached to

    @property
    def _alive(self) -> bool:
        """Still exists (not deleted, or deleted but attached to a program)."""
        return not self._deleted or self._attach_count > 0


class WebGLProgram(WebGLObject):
    _kind = "WebGLProgram"

    def __init__(self, context: Any, object_id: int) -> None:
        super().__init__(context, object_id)
        self._shaders: list[WebGLShader] = []
        self._attrib_bindings: dict[str, int] = {}  # bindAttribLocation, applied at next link
        self._link: LinkResult | None = None  # last link's result (empty lists when it failed)
        self._link_status = False
        self._info_log = ""
        self._validate_status = False
        self._link_generation = 0  # bumped by every linkProgram; invalidates old locations
        self._uniform_values: dict[str, np.ndarray] = {}  # UniformSlot.base_name -> values
        self._in_use = False  # is the context's current program
        # ES 2.0.25 section 2.10.3: when the current program is re-linked unsuccessfully its
        # previous executable (and uniform values) stays in the rendering state until the
        # next useProgram.  (link result, uniform values) of that executable, else None.
        self._kept_executable: tuple[LinkResult, dict[str, np.ndarray]] | None = None

    @property
    def _alive(self) -> bool:
        return not self._deleted or self._in_use


class WebGLUniformLocation:
    """A uniform location: (program, slot, array element, link generation)."""

    def __init__(self, program: WebGLProgram, slot: UniformSlot, index: int, generation: int):
        self._program = program
        self._slot = slot
        self._index = index
        self._generation = generation

    @property
    def _context(self) -> Any:
        return self._program._context

    def __repr__(self) -> str:
        return f"<WebGLUniformLocation {self._slot.base_name}[{self._index}]>"


class WebGLActiveInfo:
    """getActiveAttrib / getActiveUniform result (WebGL 1.0 section 5.11).  The members are
    IDL ``readonly`` attributes: assigning to them raises AttributeError."""

    def __init__(self, name: str, size: int, gl_type: int) -> None:
        self._name = name
        self._size = size
        self._type = gl_type

    @property
    def name(self) -> str:
        return self._name

    @property
    def size(self) -> int:
        return self._size

    @property
    def type(self) -> int:
        return self._type

    def __repr__(self) -> str:
        kind = E.enum_name(self.type)
        return f"WebGLActiveInfo(name={self.name!r}, size={self.size}, type={kind})"


class WebGLShaderPrecisionFormat:
    """getShaderPrecisionFormat result (WebGL 1.0 section 5.12); read-only members."""

    def __init__(self, range_min: int, range_max: int, precision: int) -> None:
        self._range_min = range_min
        self._range_max = range_max
        self._precision = precision

    @property
    def rangeMin(self) -> int:  # noqa: N802 - IDL name
        return self._range_min

    @property
    def rangeMax(self) -> int:  # noqa: N802 - IDL name
        return self._range_max

    @property
    def precision(self) -> int:
        return self._precision

    def __repr__(self) -> str:
        return (
            f"WebGLShaderPrecisionFormat(rangeMin={self.rangeMin}, rangeMax={self.rangeMax}, "
            f"precision={self.precision})"
        )
