"""Context loss: WebGL 1.0 section 5.15.2 (lost context handling), the context lost and
restored events (5.15.3-5.15.4, ``WebGLContextEvent``) and the ``WEBGL_lose_context``
extension.  A context is lost by ``WEBGL_lose_context.loseContext()`` or when a draw's shading
runs past the draw time budget (``PYWEBGL_DRAW_TIMEOUT``, ``pywebgl/glsl/watchdog.py``), as
a browser's GPU watchdog loses it.

**While lost** every IDL entry point skips its implementation (the IDL's argument count is
still checked: a wrong number of arguments is a TypeError, as for a live context):
``isContextLost()`` is true; ``getError()`` returns CONTEXT_LOST_WEBGL once, then NO_ERROR
(or an INVALID_OPERATION the extension recorded meanwhile); ``checkFramebufferStatus`` ->
FRAMEBUFFER_UNSUPPORTED, ``getAttribLocation`` -> -1, ``getVertexAttribOffset`` -> 0, ``is*``
-> False; ``create*`` return a new object that is already invalidated (the IDL's create*
are not nullable since KhronosGroup/WebGL#3642, and the conformance test
context/context-lost.html expects objects); everything else does nothing and returns None
(``getExtension``, ``getSupportedExtensions`` and ``getContextAttributes`` included).  The
canvas shows transparent black.

Implementation: the lost state is a class.  Losing swaps ``ctx.__class__`` for a generated
subclass (``lost_class``) whose IDL methods are the lost behaviours above; restoring swaps it
back.  The live path has no check at all, so its per-call cost is unchanged.

**Losing** (``lose_context``): the renderer's deferred work is dropped, every object the
context created is invalidated (its ``_context`` becomes None: after a restore it is an
object of another context, so using it is INVALID_OPERATION and ``is*`` is false), pending
errors are cleared, extensions other than WEBGL_lose_context are disabled, then the canvas
receives ``webglcontextlost`` (cancelable; ``statusMessage`` says why).  pywebgl dispatches
it synchronously, at the end of the call that lost the context (a browser queues a task);
a listener's gl calls already see the lost context.

**Restoring** happens only if a ``webglcontextlost`` listener called ``preventDefault()``.
``restoreContext()`` then schedules it (and a watchdog loss schedules it by itself, as a
browser restores after a GPU reset); a browser would restore asynchronously, so here the
host runs the restore explicitly with ``canvas.process_pending_restore()`` (the task a
browser would queue; ``isContextLost()`` stays true until then).  The restored context is
fresh: default state, a new drawing buffer at the canvas size, no objects, no errors, and
``webglcontextrestored`` is dispatched.  ``restoreContext()`` on a context that is not lost,
or whose loss event was not default-prevented, is INVALID_OPERATION (WEBGL_lose_context:
these errors are allowed while lost and reach ``getError``); so is ``loseContext()`` on a
lost context.
"""

from __future__ import annotations

import inspect
import warnings
import weakref
from collections.abc import Callable
from typing import Any

from pywebgl.webgl import enums as E
from pywebgl.webgl.events import CONTEXT_LOST, CONTEXT_RESTORED, WebGLContextEvent
from pywebgl.webgl.objects import (
    WebGLBuffer,
    WebGLFramebuffer,
    WebGLProgram,
    WebGLRenderbuffer,
    WebGLShader,
    WebGLTexture,
)

EXTENSION_NAME = "WEBGL_lose_context"

# The operations of the WebGLRenderingContextBase IDL interface (WebGL 1.0).
IDL_METHODS = frozenset("""
activeTexture attachShader bindAttribLocation bindBuffer bindFramebuffer bindRenderbuffer
bindTexture blendColor blendEquation blendEquationSeparate blendFunc blendFuncSeparate bufferData
bufferSubData checkFramebufferStatus clear clearColor clearDepth clearStencil colorMask
compileShader compressedTexImage2D compressedTexSubImage2D copyTexImage2D copyTexSubImage2D
createBuffer createFramebuffer createProgram createRenderbuffer createShader createTexture cullFace
deleteBuffer deleteFramebuffer deleteProgram deleteRenderbuffer deleteShader deleteTexture
depthFunc depthMask depthRange detachShader disable disableVertexAttribArray drawArrays
drawElements enable enableVertexAttribArray finish flush framebufferRenderbuffer
framebufferTexture2D frontFace generateMipmap getActiveAttrib getActiveUniform getAttachedShaders
getAttribLocation getBufferParameter getContextAttributes getError getExtension
getFramebufferAttachmentParameter getParameter getProgramInfoLog getProgramParameter
getRenderbufferParameter getShaderInfoLog getShaderParameter getShaderPrecisionFormat
getShaderSource getSupportedExtensions getTexParameter getUniform getUniformLocation
getVertexAttrib getVertexAttribOffset hint isBuffer isContextLost isEnabled isFramebuffer
isProgram isRenderbuffer isShader isTexture lineWidth linkProgram pixelStorei polygonOffset
readPixels renderbufferStorage sampleCoverage scissor shaderSource stencilFunc
stencilFuncSeparate stencilMask stencilMaskSeparate stencilOp stencilOpSeparate texImage2D
texParameterf texParameteri texSubImage2D uniform1f uniform1fv uniform1i uniform1iv uniform2f
uniform2fv uniform2i uniform2iv uniform3f uniform3fv uniform3i uniform3iv uniform4f uniform4fv
uniform4i uniform4iv uniformMatrix2fv uniformMatrix3fv uniformMatrix4fv useProgram
validateProgram vertexAttrib1f vertexAttrib1fv vertexAttrib2f vertexAttrib2fv vertexAttrib3f
vertexAttrib3fv vertexAttrib4f vertexAttrib4fv vertexAttribPointer viewport
""".split())

# Entry points with a lost-context result other than None (WebGL 1.0 section 5.15.2 and the
# methods' own text); getError and create* are below.
LOST_RESULTS: dict[str, Any] = {
    "isContextLost": True,
    "checkFramebufferStatus": E.FRAMEBUFFER_UNSUPPORTED,
    "getAttribLocation": -1,
    "getVertexAttribOffset": 0,
    "isBuffer": False,
    "isEnabled": False,
    "isFramebuffer": False,
    "isProgram": False,
    "isRenderbuffer": False,
    "isShader": False,
    "isTexture": False,
    # WebGL 2.0 section 5.15 as it extends the list
    "isQuery": False,
    "isSampler": False,
    "isSync": False,
    "isTransformFeedback": False,
    "isVertexArray": False,
    "getFragDataLocation": -1,
    "clientWaitSync": 0x911D,  # WAIT_FAILED
    "getUniformBlockIndex": 0xFFFFFFFF,  # INVALID_INDEX
}

COMPLETION_STATUS_KHR = 0x91B1

_CREATES: dict[str, type] = {
    "createBuffer": WebGLBuffer,
    "createFramebuffer": WebGLFramebuffer,
    "createProgram": WebGLProgram,
    "createRenderbuffer": WebGLRenderbuffer,
    "createTexture": WebGLTexture,
}


def _webgl2_creates() -> dict[str, Callable[[int], Any]]:
    from pywebgl.webgl.objects_webgl2 import (
        WebGLQuery,
        WebGLSampler,
        WebGLTransformFeedback,
        WebGLVertexArrayObject,
    )
    from pywebgl.webgl.state import VertexArrayState

    return {
        "createQuery": lambda oid: WebGLQuery(None, oid),
        "createSampler": lambda oid: WebGLSampler(None, oid),
        "createTransformFeedback": lambda oid: WebGLTransformFeedback(None, oid, []),
        "createVertexArray": lambda oid: WebGLVertexArrayObject(None, oid, VertexArrayState()),
    }


_WEBGL2_CREATES = _webgl2_creates()


class ContextLostWarning(RuntimeWarning):
    """Issued when the draw time budget loses a context (one line naming the program)."""


class LossState:
    """Per-context loss bookkeeping (``ctx._loss``)."""

    def __init__(self) -> None:
        self.lost = False
        self.error_pending = False  # CONTEXT_LOST_WEBGL not yet returned by getError
        self.event: WebGLContextEvent | None = None  # the last webglcontextlost event
        self.restore_requested = False
        self.auto_restore = False  # restore once the loss event is default-prevented
        self.live_class: type | None = None


def state_of(ctx: Any) -> LossState:
    st = ctx.__dict__.get("_loss")
    if st is None:
        st = ctx._loss = LossState()
    return st


def is_lost(ctx: Any) -> bool:
    st = ctx.__dict__.get("_loss")
    return st is not None and st.lost


# -- losing and restoring --------------------------------------------------------------------
def lose_context(ctx: Any, status_message: str = "", *, auto_restore: bool = False) -> bool:
    """Lose ``ctx`` (the spec's "lose the context" steps); False if it already was lost.
    ``auto_restore``: schedule the restore when the lost event is default-prevented (what a
    browser does after a real loss; WEBGL_lose_context waits for ``restoreContext()``)."""
    st = state_of(ctx)
    if st.lost:
        return False
    renderer = ctx.__dict__.get("_renderer_impl")
    while renderer is not None:  # a wrapper (insight's InsightRenderer) keeps its .inner
        discard = getattr(renderer, "discard", None)
        if discard is not None:
            discard()  # deferred draws into storage that is going away
        renderer = getattr(renderer, "inner", None)
    for obj in list(ctx.__dict__.get("_objects") or ()):
        obj._context = None  # the object's invalidated flag
    ctx._objects = weakref.WeakSet()
    ctx._errors.clear()
    ctx._enabled_extensions &= {EXTENSION_NAME}
    st.lost = True
    st.error_pending = True
    st.restore_requested = False
    st.auto_restore = auto_restore
    st.live_class = type(ctx)
    ctx.__class__ = lost_class(type(ctx))
    event = WebGLContextEvent(CONTEXT_LOST, status_message, cancelable=True)
    st.event = event
    _dispatch(ctx, event)
    if auto_restore and event.defaultPrevented:
        st.restore_requested = True
    return True


def prevent_loss_default(ctx: Any) -> None:
    """A listener outside Python (a page of the Node package) called ``preventDefault()`` on
    the current loss's ``webglcontextlost`` event: the context may be restored (5.15.3)."""
    st = ctx.__dict__.get("_loss")
    if st is not None and st.lost and st.event is not None:
        st.event.preventDefault()
        if st.auto_restore:
            st.restore_requested = True


def request_restore(ctx: Any) -> bool:
    """Schedule a restore if the spec allows one (lost, and the loss event was
    default-prevented); False otherwise."""
    st = state_of(ctx)
    if not st.lost or st.event is None or not st.event.defaultPrevented:
        return False
    st.restore_requested = True
    return True


def process_pending_restore(ctx: Any) -> bool:
    """Run a scheduled restore (the spec's "restore the context" steps): True if the
    context was restored and ``webglcontextrestored`` dispatched."""
    st = ctx.__dict__.get("_loss")
    if st is None or not st.lost or not st.restore_requested:
        return False
    st.restore_requested = False
    st.lost = False
    st.error_pending = False
    ctx.__class__ = st.live_class
    ctx._init_state()  # default state and a new drawing buffer at the canvas size
    ctx._errors.clear()
    ctx._call_failed = False
    kept = {k: v for k, v in ctx._extension_objects.items() if k == EXTENSION_NAME}
    ctx._extension_objects = kept
    ctx._enabled_extensions = set(kept) | ctx._core_extensions
    _dispatch(ctx, WebGLContextEvent(CONTEXT_RESTORED, ""))
    return True


def timeout_handler(ctx: Any, program_id: int, draw_id: int) -> Callable[[Exception], None]:
    """``DrawCall.on_timeout`` for a draw of program ``program_id``: warn, lose the context."""

    def on_timeout(exc: Exception) -> None:
        if is_lost(ctx):
            return
        budget = getattr(exc, "budget", 0.0)
        message = (f"draw {draw_id} (program #{program_id}) exceeded the draw time budget of "
                   f"{budget:g} s (PYWEBGL_DRAW_TIMEOUT): context lost")
        warnings.warn(f"pywebgl: {message}", ContextLostWarning, stacklevel=2)
        lose_context(ctx, message, auto_restore=True)

    return on_timeout


def _dispatch(ctx: Any, event: WebGLContextEvent) -> None:
    dispatch = getattr(ctx.__dict__.get("_canvas"), "dispatchEvent", None)
    if dispatch is not None:
        dispatch(event)


# -- the lost class --------------------------------------------------------------------------
_LOST_CLASSES: dict[type, type] = {}


def lost_class(cls: type) -> type:
    """The lost-context twin of context class ``cls`` (built once per class)."""
    lost = _LOST_CLASSES.get(cls)
    if lost is None:
        ns: dict[str, Any] = {"__doc__": f"A lost {cls.__name__} (pywebgl.webgl.context_loss).",
                              "__module__": __name__}
        # a WebGL 2 context names its own table (WebGL 1's operations and WebGL 2's)
        for name in sorted(getattr(cls, "_idl_methods", IDL_METHODS)):
            original = getattr(cls, name, None)
            if original is not None:
                ns[name] = _lost_method(name, original)
        lost = _LOST_CLASSES[cls] = type(f"Lost{cls.__name__}", (cls,), ns)
    return lost


def _lost_method(name: str, original: Callable) -> Callable:
    check = _arity_check(original)
    if name == "getError":
        def method(self: Any, *args: Any, **kwargs: Any) -> Any:
            check(self, args, kwargs)
            st = self._loss
            if st.error_pending:
                st.error_pending = False
                return E.CONTEXT_LOST_WEBGL
            return self._errors.pop()  # INVALID_OPERATION from WEBGL_lose_context, or 0
    elif name in _WEBGL2_CREATES:
        def method(self: Any, *args: Any, **kwargs: Any) -> Any:
            check(self, args, kwargs)
            return _WEBGL2_CREATES[name](self._new_id())
    elif name in _CREATES or name == "createShader":
        cls = _CREATES.get(name, WebGLShader)

        def method(self: Any, *args: Any, **kwargs: Any) -> Any:
            check(self, args, kwargs)
            oid = self._new_id()
            if cls is WebGLShader:
                return WebGLShader(None, oid, args[0] if args else kwargs.get("type", 0))
            return cls(None, oid)  # born invalidated: it belongs to no live context
    elif name in ("getShaderParameter", "getProgramParameter"):
        # KHR_parallel_shader_compile: COMPLETION_STATUS_KHR is true on a lost context, so a
        # page polling it never waits forever
        def method(self: Any, *args: Any, **kwargs: Any) -> Any:
            check(self, args, kwargs)
            pname = args[1] if len(args) > 1 else kwargs.get("pname")
            return True if pname == COMPLETION_STATUS_KHR else None
    else:
        result = LOST_RESULTS.get(name)

        def method(self: Any, *args: Any, **kwargs: Any) -> Any:
            check(self, args, kwargs)
            return result
    method.__name__ = method.__qualname__ = name
    method.__doc__ = f"``{name}`` on a lost context (pywebgl.webgl.context_loss)."
    return method


def _arity_check(original: Callable) -> Callable[[Any, tuple, dict], None]:
    """A fast stand-in for ``inspect.signature(original).bind``: the positional argument
    count is compared with the method's range; keyword calls go through ``bind``."""
    sig = inspect.signature(original)
    params = list(sig.parameters.values())[1:]  # after self
    positional = [p for p in params if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    low = sum(1 for p in positional if p.default is p.empty)
    high = None if any(p.kind is p.VAR_POSITIONAL for p in params) else len(positional)

    def check(self: Any, args: tuple, kwargs: dict) -> None:
        if kwargs:
            sig.bind(self, *args, **kwargs)
        elif len(args) < low or (high is not None and len(args) > high):
            want = (f"at least {low}" if high is None else
                    str(low) if high == low else f"{low} to {high}")
            raise TypeError(f"{original.__name__}() takes {want} arguments "
                            f"({len(args)} given)")

    return check
