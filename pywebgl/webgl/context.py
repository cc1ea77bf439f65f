"""``WebGLRenderingContext``: every entry point of the WebGL 1.0 IDL.

The context owns every object and all state (``state.py``), validates every call and records
GL errors with exactly one method, ``_error`` (which also sets ``_call_failed``, so a
subclass such as the viewer's recorder can forward only calls that succeeded: reset
``_call_failed = False`` before delegating to the base method).  Work that passed validation
goes to a ``pywebgl.renderer.Renderer`` as plain data (``ClearRequest``, ``DrawCall``,
``RenderTarget``).  The default renderer is the software pipeline
(``pywebgl.pipeline.software_renderer.SoftwareRenderer``), imported lazily; without it the
context falls back to ``ClearOnlyRenderer`` (clear and readPixels work, draws are ignored).

The entry points are grouped by spec area in mixins:

    api_state.py         fixed-function state (enable, blend, depth, stencil, viewport, ...)
    api_buffers.py       buffers and vertex attributes
    api_textures.py      textures and pixel storage
    api_framebuffers.py  framebuffers and renderbuffers
    api_programs.py      shaders, programs and uniforms
    api_draw.py          clear, drawArrays, drawElements, readPixels
    api_parameters.py    getParameter

This module holds the construction, errors, object creation/deletion and the drawing buffer.
"""

from __future__ import annotations

import warnings
import weakref
from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.renderer import FixedFunctionState, Renderer, RenderTarget
from pywebgl.webgl import enums as E
from pywebgl.webgl.api_buffers import BufferAPI
from pywebgl.webgl.api_compressed import CompressedTextureAPI
from pywebgl.webgl.api_draw import DrawAPI
from pywebgl.webgl.api_framebuffers import FramebufferAPI
from pywebgl.webgl.api_parameters import ParameterAPI
from pywebgl.webgl.api_programs import ProgramAPI
from pywebgl.webgl.api_state import StateAPI
from pywebgl.webgl.api_textures import TextureAPI
from pywebgl.webgl.canvas import Canvas
from pywebgl.webgl.context_factory import register_context_factory
from pywebgl.webgl.enums import WebGLConstants
from pywebgl.webgl.errors import ErrorFlags, WebGLDebugError
from pywebgl.webgl.extensions import extension_names, lookup
from pywebgl.webgl.extensions.oes_vertex_array_object import buffer_referenced
from pywebgl.webgl.memory import StorageBudget
from pywebgl.webgl.objects import (
    WebGLBuffer,
    WebGLFramebuffer,
    WebGLObject,
    WebGLProgram,
    WebGLRenderbuffer,
    WebGLShader,
    WebGLTexture,
)
from pywebgl.webgl.state import (
    BufferBindings,
    ClearValues,
    ContextAttributes,
    FramebufferBindings,
    GenericAttribs,
    Hints,
    MultisampleState,
    PixelStore,
    ProgramState,
    TextureUnits,
    VertexArrayState,
)
from pywebgl.webgl.validate import to_int

DEPTH_BITS = 24
STENCIL_BITS = 8


def _default_renderer() -> Renderer:
    try:
        from pywebgl.pipeline.software_renderer import SoftwareRenderer
    except ImportError:
        from pywebgl.webgl.basic_renderer import ClearOnlyRenderer

        return ClearOnlyRenderer()
    try:
        # deferred colour: the context calls flush() before touching storage itself
        return SoftwareRenderer(defer=True)
    except Exception as exc:  # noqa: BLE001 - never leak a broken pipeline out of the API
        from pywebgl.webgl.basic_renderer import ClearOnlyRenderer

        warnings.warn(f"SoftwareRenderer unavailable ({exc}); draws are ignored", stacklevel=3)
        return ClearOnlyRenderer()


class WebGLRenderingContext(
    WebGLConstants,
    StateAPI,
    BufferAPI,
    TextureAPI,
    CompressedTextureAPI,
    FramebufferAPI,
    ProgramAPI,
    DrawAPI,
    ParameterAPI,
):
    """A WebGL 1.0 context.  Usually obtained with ``Canvas.getContext("webgl")``."""

    _context_kind = "webgl"  # the Canvas.getContext kind and extension registry it uses
    # WebGL 1 extensions whose API rules are core on this kind of context (WebGL 2 fills it
    # in): always in ``_enabled_extensions``, never seen by the GLSL compiler
    _core_extensions: frozenset[str] = frozenset()

    def __init__(
        self,
        canvas: Any = None,
        attributes: Any = None,
        *,
        renderer: Renderer | None = None,
        debug: bool = False,
    ) -> None:
        if canvas is None:
            canvas = Canvas()
            canvas._context = self
            canvas._context_kind = self._context_kind
        self._canvas = canvas
        self._attributes = ContextAttributes.from_any(attributes)
        self._renderer_impl: Renderer | None = renderer
        self._debug = debug
        self._errors = ErrorFlags()
        self._call_failed = False
        self._next_id = 1
        self._draw_counter = 0
        self._active_locs_cache: tuple | None = None  # (LinkResult, its attribute locations)
        self._enabled_extensions: set[str] = set(self._core_extensions)
        self._extension_objects: dict[str, object] = {}
        self._objects: weakref.WeakSet = weakref.WeakSet()  # invalidated on loss
        self._init_state()

    def _init_state(self) -> None:
        """Every piece of GL state at its default and a new drawing buffer (construction;
        a restored context starts again from here, context_loss.py)."""
        canvas = self._canvas
        self._storage = StorageBudget()  # limits.MAX_RESOURCE_BYTES (memory.py)
        # -- state grouped by spec area --
        self._buffers = BufferBindings()
        self._default_vertex_array = VertexArrayState()
        self._vertex_array = self._default_vertex_array  # the bound VAO's (default: its own)
        self._vertex_array_binding: Any = None  # WebGLVertexArrayObjectOES or None (default)
        self._generic_attribs = GenericAttribs()
        self._textures = TextureUnits()
        self._pixel_store = PixelStore()
        self._framebuffers = FramebufferBindings()
        self._clear_values = ClearValues()
        self._multisample = MultisampleState()
        self._hints = Hints()
        self._program = ProgramState()
        self._fixed = FixedFunctionState()
        self._fixed.dither = True
        # -- the drawing buffer (default framebuffer) --
        self._width = 0
        self._height = 0
        self._color = np.zeros((0, 0, 4), dtype=np.uint8)
        self._depth: np.ndarray | None = None
        self._stencil: np.ndarray | None = None
        self._resize_drawing_buffer(canvas.width, canvas.height)
        w, h = self._width, self._height
        self._fixed.viewport = (0, 0, w, h)
        self._fixed.scissor.box = (0, 0, w, h)

    # -- errors ------------------------------------------------------------------------------
    def _error(self, code: int, message: str = "") -> None:
        """Record GL error ``code`` (the single place errors are raised; see module doc)."""
        self._call_failed = True
        self._errors.record(code)
        if self._debug:
            raise WebGLDebugError(code, message)

    def getError(self) -> int:
        return self._errors.pop()

    # -- renderer ----------------------------------------------------------------------------
    @property
    def renderer(self) -> Renderer:
        """The renderer executing validated work (created on first use)."""
        if self._renderer_impl is None:
            self._renderer_impl = _default_renderer()
        return self._renderer_impl

    def _flush_renderer(self) -> None:
        """Let the renderer finish deferred work (``Renderer.flush``, optional) before the API
        layer reads or changes storage itself: the drawing buffer for compositing, texture
        images, renderbuffer storage."""
        impl = self._renderer_impl
        flush = getattr(impl, "flush", None) if impl is not None else None
        if flush is not None:
            flush()

    # -- canvas and drawing buffer -----------------------------------------------------------
    @property
    def canvas(self) -> Any:
        return self._canvas

    @property
    def drawingBufferWidth(self) -> int:
        return self._width

    @property
    def drawingBufferHeight(self) -> int:
        return self._height

    def _resize_drawing_buffer(self, width: int, height: int) -> None:
        """Reallocate the drawing buffer (canvas resize); contents reset to initial values."""
        self._flush_renderer()
        max_w, max_h = limits.MAX_VIEWPORT_DIMS
        self._width = max(0, min(int(width), max_w))
        self._height = max(0, min(int(height), max_h))
        h, w = self._height, self._width
        self._color = np.zeros((h, w, 4), dtype=np.uint8)
        if not self._attributes.alpha:
            self._color[..., 3] = 255
        self._depth = np.ones((h, w), dtype=np.float32) if self._attributes.depth else None
        self._stencil = np.zeros((h, w), dtype=np.uint8) if self._attributes.stencil else None

    def _reset_drawing_buffer(self) -> None:
        """Clear the drawing buffer to its initial values ignoring all masks (WebGL 1.0 2.2)."""
        self._flush_renderer()
        self._color[...] = 0
        if not self._attributes.alpha:
            self._color[..., 3] = 255
        if self._depth is not None:
            self._depth[...] = 1.0
        if self._stencil is not None:
            self._stencil[...] = 0

    def _drawing_buffer_color(self) -> np.ndarray:
        self._flush_renderer()
        return self._color

    def _default_target(self) -> RenderTarget:
        return RenderTarget(
            width=self._width,
            height=self._height,
            color=self._color,
            depth=self._depth,
            stencil=self._stencil,
            depth_bits=DEPTH_BITS if self._depth is not None else 0,
            stencil_bits=STENCIL_BITS if self._stencil is not None else 0,
            color_format="RGBA8" if self._attributes.alpha else "RGB8",
            is_default=True,
            # WEBGL_draw_buffers: drawBuffersWEBGL([NONE]) on the drawing buffer
            draw_buffers=[] if self._framebuffers.default_draw_buffer else [None],
        )

    def _mark_default_dirty(self, target: RenderTarget) -> None:
        if target.is_default and hasattr(self._canvas, "_mark_dirty"):
            self._canvas._mark_dirty()

    # -- context ----------------------------------------------------------------------------
    def getContextAttributes(self) -> dict[str, Any] | None:
        attrs = self._attributes.as_dict()
        attrs["antialias"] = False  # no multisampling in pywebgl
        return attrs

    def isContextLost(self) -> bool:
        return False  # a lost context has another class (context_loss.py)

    def getSupportedExtensions(self) -> list[str]:
        return extension_names(self._context_kind)

    def getExtension(self, name: str) -> object | None:
        """Enable and return an extension object (names are ASCII case-insensitive; the same
        object on every call, WebGL 1.0 section 5.14.14); None for a name not offered."""
        if not isinstance(name, str):
            raise TypeError("extension name must be a string")
        ext = lookup(name, self._context_kind)
        if ext is None:
            return None
        obj = self._extension_objects.get(ext.name)
        if obj is None:
            obj = self._extension_objects[ext.name] = ext.factory(self)
            self._enabled_extensions.add(ext.name)
        return obj

    def _extension_enabled(self, name: str) -> bool:
        """True once ``getExtension(name)`` was called on this context (and not forgotten by
        a restore): the check every API rule an extension adds goes through."""
        return name in self._enabled_extensions

    def _shader_extensions(self) -> frozenset[str]:
        """The extensions a shader compiled now may use (``#extension``, ``GL_*`` macros):
        the enabled ones, without those this kind of context has in core."""
        return frozenset(self._enabled_extensions - self._core_extensions)

    def finish(self) -> None:
        """Complete all deferred rendering (ES 2.0.25 section 5.1)."""
        self._flush_renderer()

    def flush(self) -> None:
        """Complete deferred rendering (pywebgl runs it at once; ES 2.0.25 section 5.1)."""
        self._flush_renderer()

    # -- object helpers ------------------------------------------------------------------------
    def _new_id(self) -> int:
        oid = self._next_id
        self._next_id += 1
        return oid

    def _check_object(
        self, obj: Any, cls: type, what: str, *, bind: bool = False, alive_ok: bool = False
    ) -> bool:
        """Generic object validation (WebGL 1.0 section 5.14): foreign objects ->
        INVALID_OPERATION; objects marked deleted -> INVALID_OPERATION when binding, else
        INVALID_VALUE.  ``alive_ok`` lets deleted shaders/programs that still exist through
        (attachment / current use) pass, as queries on them do."""
        if not isinstance(obj, cls):
            raise TypeError(f"{what} must be a {cls.__name__}, got {type(obj).__name__}")
        if obj._context is not self:
            self._error(E.INVALID_OPERATION, f"{what} belongs to another context")
            return False
        if obj._deleted and not (alive_ok and getattr(obj, "_alive", False)):
            self._error(
                E.INVALID_OPERATION if bind else E.INVALID_VALUE, f"{what} has been deleted"
            )
            return False
        return True

    def _owned_for_delete(self, obj: Any, cls: type, what: str) -> bool:
        """delete*: null and already-deleted objects are silently ignored."""
        if obj is None:
            return False
        if not isinstance(obj, cls):
            raise TypeError(f"{what} must be a {cls.__name__} or None")
        if obj._context is not self:
            self._error(E.INVALID_OPERATION, f"{what} belongs to another context")
            return False
        return not obj._deleted

    def _is(self, obj: Any, cls: type, *, needs_bind: bool) -> bool:
        if obj is None:
            return False
        if not isinstance(obj, cls):
            raise TypeError(f"expected a {cls.__name__} or None")
        if obj._context is not self:
            return False
        if obj._deleted:
            # A shader still attached / a program still current is only *flagged* for
            # deletion and still exists (ES 2.0.25 section 2.10.3; conformance
            # object-deletion-behaviour expects isShader/isProgram true until released).
            return bool(getattr(obj, "_alive", False))
        if needs_bind:
            if isinstance(obj, (WebGLBuffer, WebGLTexture)):
                return obj._target is not None
            return bool(getattr(obj, "_ever_bound", True))
        return True

    # -- create / is / delete -------------------------------------------------------------
    def createBuffer(self) -> WebGLBuffer:
        return self._storage.track(WebGLBuffer(self, self._new_id()))

    def createTexture(self) -> WebGLTexture:
        return self._storage.track(WebGLTexture(self, self._new_id()))

    def createFramebuffer(self) -> WebGLFramebuffer:
        return self._storage.track(WebGLFramebuffer(self, self._new_id()))

    def createRenderbuffer(self) -> WebGLRenderbuffer:
        return self._storage.track(WebGLRenderbuffer(self, self._new_id()))

    def createProgram(self) -> WebGLProgram:
        return WebGLProgram(self, self._new_id())

    def createShader(self, type: int) -> WebGLShader | None:  # noqa: A002 - IDL name
        t = to_int(type, "type")
        if t not in (E.VERTEX_SHADER, E.FRAGMENT_SHADER):
            self._error(E.INVALID_ENUM, "createShader: type")
            return None
        return WebGLShader(self, self._new_id(), t)

    def isBuffer(self, buffer: Any) -> bool:
        return self._is(buffer, WebGLBuffer, needs_bind=True)

    def isTexture(self, texture: Any) -> bool:
        return self._is(texture, WebGLTexture, needs_bind=True)

    def isFramebuffer(self, framebuffer: Any) -> bool:
        return self._is(framebuffer, WebGLFramebuffer, needs_bind=True)

    def isRenderbuffer(self, renderbuffer: Any) -> bool:
        return self._is(renderbuffer, WebGLRenderbuffer, needs_bind=True)

    def isShader(self, shader: Any) -> bool:
        return self._is(shader, WebGLShader, needs_bind=False)

    def isProgram(self, program: Any) -> bool:
        return self._is(program, WebGLProgram, needs_bind=False)

    def deleteBuffer(self, buffer: WebGLBuffer | None) -> None:
        if not self._owned_for_delete(buffer, WebGLBuffer, "buffer"):
            return
        assert buffer is not None
        buffer._deleted = True
        # ES 2.0.25 section 2.9: bindings to it in the current context revert to zero.
        if self._buffers.array_buffer is buffer:
            self._buffers.array_buffer = None
        va = self._vertex_array
        if va.element_array_buffer is buffer:
            va.element_array_buffer = None
        for attrib in va.attribs:
            if attrib.buffer is buffer:
                attrib.buffer = None
        # only the bound vertex array lets go of it: other vertex arrays
        # (OES_vertex_array_object) keep drawing from it, so its data stays while one refers to it
        if not self._extension_enabled("OES_vertex_array_object") or not buffer_referenced(
            self, buffer
        ):
            self._storage.release_deleted(buffer)

    def deleteTexture(self, texture: WebGLTexture | None) -> None:
        if not self._owned_for_delete(texture, WebGLTexture, "texture"):
            return
        assert texture is not None
        texture._deleted = True
        units = self._textures
        for i, t in enumerate(units.binding_2d):
            if t is texture:
                units.binding_2d[i] = None
        for i, t in enumerate(units.binding_cube):
            if t is texture:
                units.binding_cube[i] = None
        self._detach_from_bound_framebuffer(texture)  # ES 2.0.25 section 4.4.3
        self._storage.release_deleted(texture)

    def deleteFramebuffer(self, framebuffer: WebGLFramebuffer | None) -> None:
        if not self._owned_for_delete(framebuffer, WebGLFramebuffer, "framebuffer"):
            return
        assert framebuffer is not None
        framebuffer._deleted = True
        if self._framebuffers.framebuffer is framebuffer:
            self._framebuffers.framebuffer = None

    def deleteRenderbuffer(self, renderbuffer: WebGLRenderbuffer | None) -> None:
        if not self._owned_for_delete(renderbuffer, WebGLRenderbuffer, "renderbuffer"):
            return
        assert renderbuffer is not None
        renderbuffer._deleted = True
        if self._framebuffers.renderbuffer is renderbuffer:
            self._framebuffers.renderbuffer = None
        self._detach_from_bound_framebuffer(renderbuffer)
        self._storage.release_deleted(renderbuffer)

    def deleteShader(self, shader: WebGLShader | None) -> None:
        if not self._owned_for_delete(shader, WebGLShader, "shader"):
            return
        assert shader is not None
        shader._deleted = True  # stays alive while attached (ES 2.0.25 section 2.10.3)

    def deleteProgram(self, program: WebGLProgram | None) -> None:
        if not self._owned_for_delete(program, WebGLProgram, "program"):
            return
        assert program is not None
        program._deleted = True
        if not program._in_use:
            self._free_program(program)

    def _free_program(self, program: WebGLProgram) -> None:
        """A deleted program that is no longer current goes away, releasing its shaders."""
        for shader in program._shaders:
            shader._attach_count -= 1
        program._shaders = []

    def _detach_from_bound_framebuffer(self, obj: WebGLObject) -> None:
        fb = self._framebuffers.framebuffer
        if fb is None:
            return
        for point in [p for p, att in fb._attachments.items() if att.obj is obj]:
            del fb._attachments[point]

    def __repr__(self) -> str:
        return f"<WebGLRenderingContext {self._width}x{self._height}>"


register_context_factory(WebGLRenderingContext)  # what Canvas.getContext("webgl") creates
