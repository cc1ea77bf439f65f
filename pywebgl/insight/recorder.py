"""``InsightRenderer``: a ``pywebgl.renderer.Renderer`` that records a frame log and delegates.

It sits between a ``WebGLRenderingContext`` and the renderer that really draws (by default a
``SoftwareRenderer``).  Every ``clear`` and ``draw`` is appended to :attr:`InsightRenderer.events`
in submission order, then passed on unchanged.  What is kept is enough to *replay* any event
later, which is how the insight tools answer questions at the end of a frame:

* the ``DrawCall`` with its inputs copied (uniform values, the bytes of every bound vertex
  buffer, texture levels): the API layer hands the renderer live arrays (``AttributeSource.data``
  is the buffer's storage, texture levels are the texture's images), which later
  ``bufferSubData``/``texSubImage2D`` calls may change in place;
* the first time an attachment array (colour, depth or stencil of a render target) is touched
  in the frame, a copy of its contents (:attr:`InsightRenderer.initial`), so the state of any
  pixel before any event can be rebuilt by replaying the events before it, restricted to
  that pixel (``pywebgl.insight.history``).

Copies are shared between draws while the source array is unchanged (checked with
``np.array_equal``, far cheaper than a copy per draw of a lesson's 256x256 textures).
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from pywebgl.renderer import (
    AttributeSource,
    ClearRequest,
    DrawCall,
    Renderer,
    RenderTarget,
    TextureSnapshot,
)

__all__ = [
    "ClearEvent",
    "DrawEvent",
    "InsightRenderer",
    "attachment_ids",
    "default_target",
    "install",
    "uninstall",
    "RENDERER_ATTRIBUTE",
]

#: The context attribute holding its Renderer (``WebGLRenderingContext._renderer_impl``; the
#: lesson host swaps renderers through the same slot).
RENDERER_ATTRIBUTE = "_renderer_impl"


@dataclass
class ClearEvent:
    """One ``clear`` of the frame, as the renderer received it."""

    index: int  # position in the frame log
    target: RenderTarget
    request: ClearRequest


@dataclass
class DrawEvent:
    """One draw of the frame: the DrawCall with its inputs copied (replayable)."""

    index: int
    call: DrawCall
    program: str  # label of the program that was current ("program #3")
    stages: dict[str, Any] = field(default_factory=dict)  # per-stage captures (dumps)

    @property
    def draw_id(self) -> int:
        return self.call.draw_id

    @property
    def target(self) -> RenderTarget:
        assert self.call.target is not None
        return self.call.target


Event = ClearEvent | DrawEvent


def _default_inner() -> Renderer:
    from pywebgl.pipeline.software_renderer import SoftwareRenderer

    return SoftwareRenderer()


class _CopyCache:
    """Copies of live arrays, reused while the live array still holds the same values."""

    def __init__(self) -> None:
        self._items: dict[int, tuple[np.ndarray, np.ndarray]] = {}  # id -> (live, copy)

    def get(self, live: np.ndarray) -> np.ndarray:
        hit = self._items.get(id(live))
        if hit is not None and hit[0] is live:
            kept = hit[1]
            if kept.shape == live.shape and np.array_equal(kept, live):
                return kept
        kept = live.copy()
        self._items[id(live)] = (live, kept)  # holding ``live`` keeps its id unique
        return kept

    def clear(self) -> None:
        self._items.clear()


class InsightRenderer:
    """Records every clear and draw (a frame log) and delegates to ``inner``.

    ``context``: the WebGL context, used only to label draws with the program object that was
    current.  ``capture_stages``: when the inner renderer is a ``SoftwareRenderer``, keep its
    per-stage outputs (``SoftwareRenderer.tracer``) on each ``DrawEvent.stages`` for dumps.
    ``recording`` can be switched off to pass work through without keeping anything.
    """

    def __init__(
        self,
        inner: Renderer | None = None,
        *,
        context: Any = None,
        capture_stages: bool = False,
    ) -> None:
        self.inner: Renderer = inner if inner is not None else _default_inner()
        self.context = context
        self.capture_stages = capture_stages
        self.recording = True
        self.events: list[Event] = []
        self.initial: dict[int, np.ndarray] = {}  # id(attachment array) -> copy at first touch
        self._live: dict[int, np.ndarray] = {}  # id -> the live array (keeps ids unique)
        self._copies = _CopyCache()
        self._program_labels: dict[int, str] = {}
        self._pending_reset = False

    # -- frame log ---------------------------------------------------------------------------
    def reset(self) -> None:
        """Start a new frame log (forget all events and initial copies)."""
        self.events = []
        self.initial = {}
        self._live = {}
        self._copies.clear()

    def begin_frame(self) -> None:
        """Mark a frame boundary: the next clear or draw starts a new log.  Until then the log
        keeps the last frame that cleared or drew anything (a lesson that draws only in its
        onload handler keeps that frame)."""
        self._pending_reset = True

    def _maybe_reset(self) -> None:
        if self._pending_reset:
            self._pending_reset = False
            self.reset()

    @property
    def draws(self) -> list[DrawEvent]:
        return [e for e in self.events if isinstance(e, DrawEvent)]

    def initial_of(self, array: np.ndarray | None) -> np.ndarray | None:
        """The contents ``array`` (a live attachment) had before the frame's first event on it;
        None if nothing in the log touched it (then its contents are unchanged now)."""
        if array is None:
            return None
        if self._live.get(id(array)) is array:
            return self.initial[id(array)]
        return None

    def _note_target(self, target: RenderTarget) -> None:
        for arr in (target.color, target.depth, target.stencil):
            if arr is not None and self._live.get(id(arr)) is not arr:
                self._live[id(arr)] = arr
                self.initial[id(arr)] = arr.copy()

    # -- Renderer protocol -------------------------------------------------------------------
    def clear(self, target: RenderTarget, request: ClearRequest) -> None:
        if self.recording:
            self._maybe_reset()
            self._note_target(target)
            self.events.append(ClearEvent(len(self.events), target, copy.deepcopy(request)))
        self.inner.clear(target, request)

    def draw(self, call: DrawCall) -> None:
        try:
            self._draw(call)
        finally:
            # inspection reads the targets after every draw: no deferred work in between
            self.flush()

    def _draw(self, call: DrawCall) -> None:
        if not self.recording or call.target is None:
            self.inner.draw(call)
            return
        self._maybe_reset()
        self._note_target(call.target)
        event = DrawEvent(len(self.events), self._copy_call(call), self._program_label(call))
        self.events.append(event)
        tracer_owner = self.inner if self.capture_stages and hasattr(self.inner, "tracer") else None
        if tracer_owner is None:
            self.inner.draw(call)
            return
        previous = tracer_owner.tracer
        tracer_owner.tracer = _chain(_stage_recorder(event), previous)
        try:
            self.inner.draw(call)
        finally:
            tracer_owner.tracer = previous

    def flush(self) -> None:
        """Forward ``Renderer.flush`` (deferred work of the inner renderer)."""
        flush = getattr(self.inner, "flush", None)
        if flush is not None:
            flush()

    def read_pixels(
        self, target: RenderTarget, x: int, y: int, width: int, height: int
    ) -> np.ndarray:
        return self.inner.read_pixels(target, x, y, width, height)

    # -- copies --------------------------------------------------------------------------------
    def _copy_call(self, call: DrawCall) -> DrawCall:
        attrs: dict[int, AttributeSource] = {}
        for loc, a in call.attributes.items():
            data = None if a.data is None else self._copies.get(a.data)
            attrs[loc] = AttributeSource(
                a.enabled, np.array(a.constant, copy=True), data, a.size, a.type, a.normalized,
                a.stride, a.offset, a.divisor,
            )  # fmt: skip
        textures: dict[str, list[TextureSnapshot]] = {}
        for name, snaps in call.textures.items():
            textures[name] = [None if s is None else self._copy_texture(s) for s in snaps]
        return DrawCall(
            executable=call.executable,
            mode=call.mode,
            count=call.count,
            first=call.first,
            indices=None if call.indices is None else np.array(call.indices, copy=True),
            attributes=attrs,
            uniforms={k: np.array(v, copy=True) for k, v in call.uniforms.items()},
            textures=textures,
            state=copy.deepcopy(call.state),
            target=call.target,
            draw_id=call.draw_id,
            instance_count=call.instance_count,
        )

    def _copy_texture(self, snap: TextureSnapshot) -> TextureSnapshot:
        levels = [[self._copies.get(level) for level in face] for face in snap.levels]
        return replace(snap, levels=levels)

    def _program_label(self, call: DrawCall) -> str:
        program = None
        state = getattr(self.context, "_program", None)
        if state is not None:
            program = getattr(state, "current", None)
        if program is not None and hasattr(program, "_id"):
            return f"program #{program._id}"
        key = id(call.executable)
        label = self._program_labels.get(key)
        if label is None:
            label = self._program_labels[key] = f"executable {len(self._program_labels) + 1}"
        return label


def _chain(first: Callable, second: Callable | None) -> Callable:
    if second is None:
        return first

    def both(stage: str, draw_id: int, batch: Any) -> None:
        first(stage, draw_id, batch)
        second(stage, draw_id, batch)

    return both


def _stage_recorder(event: DrawEvent) -> Callable[[str, int, Any], None]:
    """A tracer keeping the small per-stage outputs of one draw on ``event.stages``:
    "vertices" / "primitives" / "clipped" / "setup" batches as given, and per-fragment-batch
    counts (the fragment batches themselves can be large)."""
    stages = event.stages

    def tracer(stage: str, draw_id: int, batch: Any) -> None:
        if stage in ("fragments", "shaded"):
            if stage == "fragments":
                covered = getattr(batch, "covered", None)
                n = int(np.count_nonzero(covered)) if covered is not None else 0
                stages["fragments_shaded"] = stages.get("fragments_shaded", 0) + n
                stages["fragment_lanes"] = stages.get("fragment_lanes", 0) + int(batch.count)
            else:
                kept = getattr(batch, "kept", None)
                n = int(np.count_nonzero(kept)) if kept is not None else 0
                stages["lanes_kept"] = stages.get("lanes_kept", 0) + n
            return
        stages.setdefault(stage, batch)  # clipping etc. are traced once per draw

    return tracer


def default_target(recorder: InsightRenderer) -> RenderTarget | None:
    """The default framebuffer if the log drew into it, else the last event's target."""
    last = None
    for event in reversed(recorder.events):
        target = event.target
        if last is None:
            last = target
        if target.is_default:
            return target
    return last


def attachment_ids(target: RenderTarget) -> set[int]:
    """Identities of the attachment arrays of ``target`` (two targets sharing one are the same
    buffer)."""
    return {id(a) for a in (target.color, target.depth, target.stencil) if a is not None}


def install(gl: Any, inner: Renderer | None = None, **kwargs: Any) -> InsightRenderer:
    """Put an :class:`InsightRenderer` in ``gl``'s renderer slot, wrapping the renderer it had
    (created if it had none yet) unless ``inner`` is given.  Returns the recorder."""
    if inner is None:
        current = getattr(gl, "renderer", None)
        inner = current if current is not None else getattr(gl, RENDERER_ATTRIBUTE, None)
        if isinstance(inner, InsightRenderer):
            inner = inner.inner
    recorder = InsightRenderer(inner, context=gl, **kwargs)
    setattr(gl, RENDERER_ATTRIBUTE, recorder)
    return recorder


def uninstall(gl: Any) -> Renderer | None:
    """Restore the renderer an installed :class:`InsightRenderer` wraps; returns it."""
    current = getattr(gl, RENDERER_ATTRIBUTE, None)
    if isinstance(current, InsightRenderer):
        setattr(gl, RENDERER_ATTRIBUTE, current.inner)
        return current.inner
    return current
