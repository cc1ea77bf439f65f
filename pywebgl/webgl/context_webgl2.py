"""``WebGL2RenderingContext``: the WebGL 2.0 context, a subclass of the WebGL 1 context.

``Canvas.getContext("webgl2")`` makes one.  Its methods and constants are those of the
generated table ``idl_webgl2.json`` (``tools/gen_webgl_idl.py`` from webgl.idl + webgl2.idl);
the constants WebGL 2 adds live in ``enums_webgl2.py`` (``WebGL2Constants``), so a WebGL 1
context never shows them.  The entry points WebGL 2 adds are mixins, one per spec area:

    api_webgl2_buffers.py    the ES 3.0 buffer targets, indexed bindings, copy / read back
    api_webgl2_draw.py       vertex arrays, instancing, draw buffers, integer attributes,
                             drawRangeElements, clearBuffer*
    api_webgl2_framebuffers.py  read/draw framebuffers, readBuffer, ES 3.0 renderbuffers,
                             invalidation, getInternalformatParameter
    api_webgl2_textures.py   sized formats, texStorage2D, ES 3.0 texture parameters, pixel
                             store, PIXEL_UNPACK_BUFFER uploads
    api_textures3d.py        TEXTURE_3D / TEXTURE_2D_ARRAY images
    read_pixels_webgl2.py    readPixels: read buffer, PIXEL_PACK_BUFFER, PACK_* parameters
    blit.py                  blitFramebuffer
    api_webgl2_programs.py   uniform*ui, non-square / transposed matrices, srcOffset forms,
                             getFragDataLocation, uniform-block queries
    parameters_webgl2.py     getParameter for every ES 3.0 pname
    samplers.py              sampler objects
    queries.py               occlusion and transform-feedback queries
    sync.py                  fence syncs
    transform_feedback.py    transform feedback objects, varyings, capture

WebGL 1 extensions that ES 3.0 made core and whose API rules are the same (vertex arrays,
instancing, draw buffers' attachment points, 32-bit indices, MIN/MAX blending, mipmap levels
as attachments, the derivative hint) are in ``_core_extensions``: always enabled for the API
code, never offered by ``getExtension``, never seen by the GLSL compiler (ESSL 1.00 shaders in
a WebGL 2 context may not enable them, as in Chromium).
"""

from __future__ import annotations

from typing import Any

from pywebgl import limits
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import idl
from pywebgl.webgl.api_textures3d import Texture3DAPI
from pywebgl.webgl.api_webgl2_buffers import Webgl2BufferAPI
from pywebgl.webgl.api_webgl2_draw import Webgl2DrawAPI
from pywebgl.webgl.api_webgl2_framebuffers import Webgl2FramebufferAPI
from pywebgl.webgl.api_webgl2_programs import Webgl2ProgramAPI
from pywebgl.webgl.api_webgl2_textures import Webgl2TextureAPI
from pywebgl.webgl.blit import BlitAPI
from pywebgl.webgl.context import WebGLRenderingContext
from pywebgl.webgl.context_factory import register_context_factory
from pywebgl.webgl.enums_webgl2 import WebGL2Constants
from pywebgl.webgl.formats_webgl2 import WEBGL2
from pywebgl.webgl.fragment_output_types import FragmentOutputTypeDrawAPI
from pywebgl.webgl.objects_webgl2 import WebGLTransformFeedback
from pywebgl.webgl.parameters_webgl2 import Webgl2ParameterAPI
from pywebgl.webgl.queries import OcclusionRenderer, QueryAPI
from pywebgl.webgl.read_pixels_webgl2 import Webgl2ReadPixelsAPI
from pywebgl.webgl.samplers import SamplerAPI
from pywebgl.webgl.state_webgl2 import (
    IndexedBinding,
    Webgl2Buffers,
    Webgl2Misc,
    Webgl2PixelStore,
    Webgl2Units,
)
from pywebgl.webgl.sync import SyncAPI
from pywebgl.webgl.transform_feedback import TransformFeedbackAPI
from pywebgl.webgl.uniform_buffers import UniformBufferDrawAPI

TF_BINDINGS = limits.MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS
CORE_EXTENSIONS = frozenset({
    WEBGL2,  # the WebGL 2 rules of formats_webgl2 (framebuffer completeness, formats)
    "ANGLE_instanced_arrays",
    "EXT_blend_minmax",
    "OES_element_index_uint",
    "OES_fbo_render_mipmap",
    "OES_standard_derivatives",
    "OES_vertex_array_object",
    "WEBGL_draw_buffers",
})


class WebGL2RenderingContext(
    WebGL2Constants,
    TransformFeedbackAPI,
    Webgl2BufferAPI,
    Webgl2DrawAPI,
    Webgl2ReadPixelsAPI,
    Webgl2FramebufferAPI,
    Webgl2TextureAPI,
    Texture3DAPI,
    BlitAPI,
    Webgl2ProgramAPI,
    UniformBufferDrawAPI,
    FragmentOutputTypeDrawAPI,
    Webgl2ParameterAPI,
    SamplerAPI,
    QueryAPI,
    SyncAPI,
    WebGLRenderingContext,
):
    """A WebGL 2.0 context.  Usually obtained with ``Canvas.getContext("webgl2")``."""

    _context_kind = "webgl2"
    _core_extensions = CORE_EXTENSIONS
    _idl_methods = frozenset(idl.load("webgl2").method_names)  # context_loss.lost_class

    def _init_state(self) -> None:
        super()._init_state()
        impl = self.__dict__.get("_renderer_impl")
        while isinstance(impl, OcclusionRenderer):  # a query active when the context was lost
            impl = self._renderer_impl = impl.inner
        self._buffers2 = Webgl2Buffers()
        self._pixel_store2 = Webgl2PixelStore()
        self._units2 = Webgl2Units()
        self._misc2 = Webgl2Misc()
        self._task = 0  # task boundaries passed (queries.py, sync.py)
        self._pending_queries: list[Any] = []
        self._pending_syncs: list[Any] = []
        # the default transform feedback object (TRANSFORM_FEEDBACK_BINDING null)
        self._transform_feedback_binding: Any = None
        self._default_transform_feedback = WebGLTransformFeedback(
            None, 0, [IndexedBinding() for _ in range(TF_BINDINGS)])
        self._transform_feedback = self._default_transform_feedback

    # -- the drawing buffer's format (WebGL 2.0 section 3.7.x, drawingBufferStorage) --------
    _drawing_buffer_format = 0x8058  # RGBA8; kept across canvas resizes and restores

    @property
    def drawingBufferFormat(self) -> int:  # noqa: N802 - IDL name
        return self._drawing_buffer_format

    def drawingBufferStorage(self, sizedFormat: int, width: int, height: int) -> None:  # noqa: N803
        """Reallocate the drawing buffer with a size and format: RGBA8 or SRGB8_ALPHA8 (its
        bytes sRGB-encoded, shown as they are); RGBA16F needs a float drawing buffer pywebgl
        does not have yet (INVALID_ENUM, as for any other format)."""
        from pywebgl.webgl import enums as E
        from pywebgl.webgl import validate as V

        f, w, h = V.to_int(sizedFormat), V.to_int(width), V.to_int(height)
        if f not in (E2.RGBA8, E2.SRGB8_ALPHA8):
            self._error(E.INVALID_ENUM, "drawingBufferStorage: sizedFormat")
            return
        max_w, max_h = limits.MAX_VIEWPORT_DIMS
        if w < 0 or h < 0 or w > max_w or h > max_h:
            self._error(E.INVALID_VALUE, "drawingBufferStorage: width/height")
            return
        self._drawing_buffer_format = f
        self._resize_drawing_buffer(w, h)

    # PredefinedColorSpace attributes (WebGL 2.0 IDL): stored and reported; pywebgl applies
    # no colour management, so both spaces give the same bytes
    _color_spaces = ("srgb", "display-p3")
    _drawing_buffer_color_space = "srgb"
    _unpack_color_space = "srgb"

    @property
    def drawingBufferColorSpace(self) -> str:  # noqa: N802 - IDL name
        return self._drawing_buffer_color_space

    @drawingBufferColorSpace.setter
    def drawingBufferColorSpace(self, value: str) -> None:  # noqa: N802
        if value not in self._color_spaces:
            raise TypeError(f"drawingBufferColorSpace: {value!r} is not a PredefinedColorSpace")
        self._drawing_buffer_color_space = value

    @property
    def unpackColorSpace(self) -> str:  # noqa: N802 - IDL name
        return self._unpack_color_space

    @unpackColorSpace.setter
    def unpackColorSpace(self, value: str) -> None:  # noqa: N802
        if value not in self._color_spaces:
            raise TypeError(f"unpackColorSpace: {value!r} is not a PredefinedColorSpace")
        self._unpack_color_space = value

    def _default_target(self) -> Any:
        target = super()._default_target()
        if self._drawing_buffer_format == E2.SRGB8_ALPHA8:
            target.color_format = "SRGB8_ALPHA8"
        return target

    def _compile_options(self, compile_shader: Any) -> dict[str, Any]:
        """GLSL ES 3.00 (``#version 300 es``) for the shaders of a WebGL 2 context, once the
        compiler takes ``max_version`` (the GLSL ES 3.00 compiler does; until it lands the
        shaders are GLSL ES 1.00 and nothing is passed)."""
        import inspect

        try:
            takes = "max_version" in inspect.signature(compile_shader).parameters
        except (TypeError, ValueError):
            takes = False
        return {"max_version": 300} if takes else {}

    def _on_task_boundary(self) -> None:
        """Called by ``timer_queries.task_boundary`` (Canvas.present, the Node event loop)."""
        self._task += 1
        for query in self._pending_queries:
            query._available = True
        self._pending_queries.clear()
        for sync in self._pending_syncs:
            sync._signaled = True
        self._pending_syncs.clear()

    def __repr__(self) -> str:
        return f"<WebGL2RenderingContext {self._width}x{self._height}>"


register_context_factory(WebGL2RenderingContext, "webgl2")  # Canvas.getContext("webgl2")
