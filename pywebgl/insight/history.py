"""Pixel history: "why is this pixel this colour?"

For pixel (x, y) (window coordinates, y up, as GL) of a render target, walk the recorded frame
log (:class:`pywebgl.insight.recorder.InsightRenderer`) in order, keeping the pixel's colour,
depth and stencil as they were before each event (starting from the copies the recorder took
when the frame first touched each attachment).  Each clear is applied to that state; each draw
is *replayed* (``pywebgl.insight.replay``) restricted to the pixel by a 1x1 scissor box, into
scratch targets holding the pixel's state before the draw:

1. counting (depth, stencil, blend off; additive counter): fragments rasterized at the pixel,
   and how many the fragment shader kept (did not ``discard``);
2. probe (blend and stencil off, depth func ALWAYS): the fragment shader's output colour and the
   window depth of the last kept fragment; a tracer on this replay lists every fragment;
3. counting with the draw's own stencil test (depth off), then with its stencil and depth tests:
   how many fragments passed the stencil test and both tests (ES 2.0.25 sections 4.1.5, 4.1.6;
   with several fragments at the pixel the stencil-only count uses the zpass op for all, so it
   is exact for the first fragment);
4. the draw's own state: the colour, depth and stencil the draw left -- the next "before".

At the end the replayed values are compared with the target's actual pixel (``consistent``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl.insight import names
from pywebgl.insight.recorder import (
    ClearEvent,
    DrawEvent,
    InsightRenderer,
    attachment_ids,
    default_target,
)
from pywebgl.insight.replay import Replayer, clip_rect, restrict, scratch_target
from pywebgl.insight.report import BlendInfo, Color, FColor, FragmentInfo, PixelEvent, PixelHistory
from pywebgl.pipeline.framebuffer import depth_from_keys, quantize_depth, stored_depth_keys
from pywebgl.renderer import ClearRequest, RenderTarget

# the records are defined in ``report``; importable from here as before
__all__ = [
    "BlendInfo",
    "FragmentInfo",
    "PixelEvent",
    "PixelHistory",
    "default_target",
    "pixel_history",
]


def _color(v: Any) -> Color | None:
    """A stored colour as a tuple: ints for 8-bit storage, floats for float attachments."""
    if v is None:
        return None
    a = np.asarray(v).reshape(4)
    kind = float if a.dtype.kind == "f" else int
    return tuple(kind(c) for c in a)  # type: ignore[return-value]


def _f(v: Any) -> float | None:
    return None if v is None else float(v)


def _decode(c: Color, fmt: str) -> FColor:
    if any(isinstance(ch, float) for ch in c):  # a float attachment holds the values
        return tuple(float(ch) for ch in c)  # type: ignore[return-value]
    out = [ch / 255.0 for ch in c]
    if fmt in ("RGB8", "RGB565"):
        out[3] = 1.0
    return tuple(out)  # type: ignore[return-value]


class _PixelState:
    """The pixel's values per attachment array (keyed by the live array's id)."""

    def __init__(self, recorder: InsightRenderer, x: int, y: int) -> None:
        self.recorder = recorder
        self.x, self.y = x, y
        self.values: dict[int, Any] = {}

    def get(self, arr: np.ndarray | None) -> Any:
        if arr is None:
            return None
        key = id(arr)
        if key not in self.values:
            start = self.recorder.initial_of(arr)
            src = arr if start is None else start
            self.values[key] = np.array(src[self.y, self.x], copy=True)
        return self.values[key]

    def set(self, arr: np.ndarray | None, value: Any) -> None:
        if arr is not None:
            self.values[id(arr)] = np.array(value, copy=True)

    def load(self, live: RenderTarget, scratch: RenderTarget) -> None:
        """Put the pixel's current values into ``scratch`` (shaped to reach the pixel)."""
        y, x = self.y, self.x
        if live.color is not None and scratch.color is not None:
            scratch.color[y, x] = self.get(live.color)
        if live.depth is not None and scratch.depth is not None:
            scratch.depth[y, x] = self.get(live.depth)
        if live.stencil is not None and scratch.stencil is not None:
            scratch.stencil[y, x] = self.get(live.stencil)

    def store(self, live: RenderTarget, scratch: RenderTarget) -> None:
        y, x = self.y, self.x
        if live.color is not None:
            self.set(live.color, scratch.color[y, x])
        if live.depth is not None:
            self.set(live.depth, scratch.depth[y, x])
        if live.stencil is not None:
            self.set(live.stencil, scratch.stencil[y, x])

    def snapshot(self, live: RenderTarget) -> tuple[Color | None, float | None, int | None]:
        c, d, s = self.get(live.color), self.get(live.depth), self.get(live.stencil)
        return _color(c), _f(d), None if s is None else int(s)


def pixel_history(
    recorder: InsightRenderer,
    x: int,
    y: int,
    target: RenderTarget | None = None,
    *,
    include_untouched: bool = False,
) -> PixelHistory:
    """The history of pixel (x, y) of ``target`` (default: :func:`default_target`) over the
    recorded frame.  ``include_untouched`` also lists draws with no fragment at the pixel and
    clears whose scissor box excludes it."""
    if target is None:
        target = default_target(recorder)
    if target is None:
        raise ValueError("the frame log is empty: nothing was cleared or drawn")
    x, y = int(x), int(y)
    if not (0 <= x < target.width and 0 <= y < target.height):
        raise ValueError(f"pixel ({x}, {y}) is outside the {target.width}x{target.height} target")
    mine = attachment_ids(target)
    state = _PixelState(recorder, x, y)
    initial = state.snapshot(target)
    replayer = Replayer()
    events: list[PixelEvent] = []
    draws = 0
    for event in recorder.events:
        live = event.target
        if not (attachment_ids(live) & mine) or x >= live.width or y >= live.height:
            continue
        if isinstance(event, ClearEvent):
            pe = _clear_event(event, state, replayer)
            if pe is not None and (pe.outcome != "outside the scissor box" or include_untouched):
                events.append(pe)
        else:
            draws += 1
            pe = _draw_event(event, state, replayer)
            if pe.fragments or include_untouched:
                events.append(pe)
    final = state.snapshot(target)
    actual = (
        _color(target.color[y, x]) if target.color is not None else None,
        _f(target.depth[y, x]) if target.depth is not None else None,
        int(target.stencil[y, x]) if target.stencil is not None else None,
    )
    return PixelHistory(
        x, y, target.width, target.height, *initial, events, *final, actual[0],
        draws_checked=draws, consistent=final == actual,
    )  # fmt: skip


def _clear_event(event: ClearEvent, state: _PixelState, replayer: Replayer) -> PixelEvent | None:
    live, req = event.target, event.request
    x, y = state.x, state.y
    scratch = scratch_target(live, x + 1, y + 1)
    state.load(live, scratch)
    before = state.snapshot(live)
    replayer.clear(scratch, req)
    state.store(live, scratch)
    after = state.snapshot(live)
    cleared = tuple(
        name
        for name, value in (("color", req.color), ("depth", req.depth), ("stencil", req.stencil))
        if value is not None
    )
    values: dict[str, Any] = {}
    if req.color is not None:
        values["color"] = tuple(float(c) for c in req.color)
    if req.depth is not None:
        values["depth"] = float(req.depth)
    if req.stencil is not None:
        values["stencil"] = int(req.stencil)
    inside = _inside_scissor(req, x, y)
    outcome = "cleared" if inside else "outside the scissor box"
    if inside and not _clear_writes(req):
        outcome = "masked (nothing written)"
    return PixelEvent(
        event.index, "clear",
        color_before=before[0], color_after=after[0], depth_before=before[1],
        depth_after=after[1], stencil_before=before[2], stencil_after=after[2],
        cleared=cleared, clear_values=values, color_mask=tuple(req.color_mask),
        outcome=outcome,
    )  # fmt: skip


def _inside_scissor(req: ClearRequest, x: int, y: int) -> bool:
    if not req.scissor.enabled:
        return True
    sx, sy, sw, sh = req.scissor.box
    return sx <= x < sx + sw and sy <= y < sy + sh


def _clear_writes(req: ClearRequest) -> bool:
    return (
        (req.color is not None and any(req.color_mask))
        or (req.depth is not None and req.depth_mask)
        or (req.stencil is not None and (req.stencil_write_mask & 0xFF) != 0)
    )


def _draw_event(event: DrawEvent, state: _PixelState, replayer: Replayer) -> PixelEvent:
    call, live = event.call, event.target
    x, y = state.x, state.y
    fs = call.state
    before = state.snapshot(live)
    pe = PixelEvent(
        event.index, "draw", draw_id=call.draw_id, mode=names.mode(call.mode),
        program=event.program, color_before=before[0], color_after=before[0],
        depth_before=before[1], depth_after=before[1], stencil_before=before[2],
        stencil_after=before[2], color_mask=tuple(fs.color_mask), depth_mask=bool(fs.depth_mask),
    )  # fmt: skip
    has_depth = live.depth is not None and live.depth_bits > 0
    has_stencil = live.stencil is not None and live.stencil_bits > 0
    if fs.depth_test and has_depth:
        pe.depth_test = names.func(fs.depth_func)
    if fs.stencil_test and has_stencil:
        pe.stencil_test = _stencil_text(fs.stencil_front)
    x0, y0, x1, y1 = clip_rect(call, live.width, live.height)
    if not (x0 <= x < x1 and y0 <= y < y1):
        vx, vy, vw, vh = fs.viewport
        inside_vp = vx <= x < vx + vw and vy <= y < vy + vh
        pe.outcome = "outside the scissor box" if inside_vp else "outside the viewport"
        return pe
    scissor = restrict(fs.scissor, (x, y, 1, 1))
    w, h = x + 1, y + 1

    # 1. fragments rasterized / kept by the shader
    counter = scratch_target(live, w, h, depth=False, stencil=False, color_format="RGBA8")
    replayer.count(call, counter, kept_channel=True, scissor=scissor)
    pe.fragments = int(counter.color[y, x, 0])
    pe.kept = int(counter.color[y, x, 1])
    if pe.fragments == 0:
        pe.outcome = "not covered"
        return pe

    # 2. shader output and depth of the last kept fragment; every fragment via a tracer
    probe = scratch_target(live, w, h, depth=True, stencil=False, color_format="RGBA8")
    frags = _FragmentCollector(x, y)
    replayer.draw(
        call, probe, tracer=frags, scissor=scissor, blend=False, stencil_test=False,
        depth_test=True, depth_func=0x0207, depth_mask=True, color_mask=(True, True, True, True),
    )  # fmt: skip
    pe.fragment_list = frags.fragments
    kept = [f for f in frags.fragments if f.kept]
    if fs.stencil_test and has_stencil and kept and not kept[-1].front_facing:
        pe.stencil_test = _stencil_text(fs.stencil_back) + " (back face)"
    if pe.kept:
        pe.fragment_depth = float(probe.depth[y, x])
        # the tracer's float output; without it (batches changed shape) the 8-bit probe
        pe.shader_color = kept[-1].color if kept else _decode(_color(probe.color[y, x]), "RGBA8")

    # 3. fragments passing the stencil test, and stencil + depth
    if pe.kept:
        if has_stencil and fs.stencil_test:
            c = scratch_target(live, w, h, color_format="RGBA8")
            state.load(live, c)
            c.color[y, x] = 0
            replayer.count(
                call, c, honour_discard=True, scissor=scissor, stencil_test=True,
                depth_test=False,
            )  # fmt: skip
            pe.stencil_passed = int(c.color[y, x, 0])
        c = scratch_target(live, w, h, color_format="RGBA8")
        state.load(live, c)
        c.color[y, x] = 0
        replayer.count(
            call, c, honour_discard=True, scissor=scissor, stencil_test=fs.stencil_test,
            depth_test=fs.depth_test,
        )  # fmt: skip
        pe.passed = int(c.color[y, x, 0])
        if has_depth and fs.depth_test:
            pe.depth_passed = pe.passed
        _fragment_tests(pe, fs, live, has_depth, has_stencil)
        winners = [f for f in pe.fragment_list if f.passed]
        if winners:
            pe.shader_color = winners[-1].color
            bits = live.depth_bits if has_depth else 24  # the probe's depth kind
            pe.fragment_depth = _stored_depth(winners[-1].depth, bits)

    # 4. the draw as it was
    result = scratch_target(live, w, h, color=live.color is not None)
    state.load(live, result)
    replayer.draw(call, result, scissor=scissor)
    state.store(live, result)
    after = state.snapshot(live)
    pe.color_after, pe.depth_after, pe.stencil_after = after

    if fs.blend and live.color is not None and pe.passed and pe.shader_color is not None:
        src = tuple(min(max(c, 0.0), 1.0) for c in pe.shader_color)
        sr, dr, sa, da = fs.blend_func
        er, ea = fs.blend_equation
        pe.blend = BlendInfo(
            src, _decode(before[0], live.color_format), names.blend_factor(sr),
            names.blend_factor(dr), names.blend_factor(sa), names.blend_factor(da),
            names.blend_equation(er), names.blend_equation(ea),
            tuple(float(c) for c in fs.blend_color),
        )  # type: ignore[arg-type]  # fmt: skip
    pe.outcome = _outcome(pe)
    return pe


_COMPARE = {
    0x0200: lambda a, b: False, 0x0201: lambda a, b: a < b, 0x0202: lambda a, b: a == b,
    0x0203: lambda a, b: a <= b, 0x0204: lambda a, b: a > b, 0x0205: lambda a, b: a != b,
    0x0206: lambda a, b: a >= b, 0x0207: lambda a, b: True,
}  # fmt: skip


def _fragment_tests(pe: PixelEvent, fs: Any, live: RenderTarget, has_depth: bool,
                    has_stencil: bool) -> None:  # fmt: skip
    """Which of the (few) fragments at the pixel passed.  Trivial when the replayed count
    says all or none; otherwise, without an active stencil test, the depth test of ES 2.0.25
    section 4.1.6 on the pipeline's integer depth keys (framebuffer.py), run in order (kept
    only if it agrees with the replayed pass count); with one, left unknown (None)."""
    frags = pe.fragment_list
    if not frags:
        return
    kept = sum(f.kept for f in frags)
    if pe.passed in (0, kept):  # all or none passed: no need to know which
        for f in frags:
            f.passed = bool(f.kept and pe.passed)
        return
    if fs.stencil_test and has_stencil:  # the stencil ops make it order-dependent: unknown
        return
    if not (fs.depth_test and has_depth):
        for f in frags:
            f.passed = f.kept
    else:
        bits = live.depth_bits
        buf = int(stored_depth_keys(np.float32([pe.depth_before or 0.0]), bits)[0])
        test = _COMPARE.get(int(fs.depth_func), _COMPARE[0x0207])
        for f in frags:
            z = _depth_key(f.depth, bits)
            f.passed = bool(f.kept and test(z, buf))
            if f.passed and fs.depth_mask:
                buf = z
    if sum(bool(f.passed) for f in frags) != pe.passed:
        for f in frags:
            f.passed = None


def _depth_key(z: float, bits: int) -> int:
    """A fragment's window z as the integer key the pipeline compares and stores (clamped to
    [0, 1]; float32 bit pattern for 24-bit targets, unorm for 16-bit ones; see
    pipeline/framebuffer.py quantize_depth)."""
    zc = min(max(float(z), 0.0), 1.0) if z == z else 0.0  # NaN -> 0, never raises
    return int(quantize_depth(np.float32([zc]), bits)[0])


def _stored_depth(z: float, bits: int) -> float:
    """The value a depth buffer of ``bits`` stores for window z (as the pipeline stores it)."""
    return float(depth_from_keys(np.int64([_depth_key(z, bits)]), bits)[0])


def _stencil_text(face: Any) -> str:
    return f"{names.func(face.func)} ref {face.ref} mask 0x{face.value_mask & 0xFF:02X}"


def _outcome(pe: PixelEvent) -> str:
    n = pe.fragments
    many = n > 1
    if pe.kept == 0:
        return "discarded" if not many else f"all {n} discarded"
    if pe.stencil_passed == 0:
        return "stencil test failed"
    if pe.passed == 0:
        return "depth test failed" if pe.depth_passed is not None else "failed"
    text = "passed" if not many else f"{pe.passed} of {n} passed"
    if not any(pe.color_mask) and pe.color_after == pe.color_before:
        text += " (colour masked)"
    elif not pe.changed:
        text += " (no change)"
    return text


class _FragmentCollector:
    """A tracer keeping the fragments at one pixel (inputs and shader outputs)."""

    def __init__(self, x: int, y: int) -> None:
        self.x, self.y = x, y
        self.fragments: list[FragmentInfo] = []
        self._setup: Any = None
        self._pending: tuple[np.ndarray, Any] | None = None

    def __call__(self, stage: str, draw_id: int, batch: Any) -> None:
        try:
            self._collect(stage, batch)
        except (AttributeError, IndexError, TypeError):  # batch layout changed: no details
            self.fragments = []
            self._pending = None

    def _collect(self, stage: str, batch: Any) -> None:
        if stage == "setup":
            self._setup = batch
        elif stage == "fragments":
            sel = np.flatnonzero((batch.px == self.x) & (batch.py == self.y) & batch.covered)
            self._pending = (sel, batch)
        elif stage == "shaded" and self._pending is not None:
            sel, frag = self._pending
            self._pending = None
            prim_of = getattr(self._setup, "prim", None)
            for i in sel.tolist():
                t = int(frag.tri[i])
                self.fragments.append(
                    FragmentInfo(
                        primitive=int(prim_of[t]) if prim_of is not None else t,
                        depth=float(frag.z[i]),
                        color=tuple(float(c) for c in batch.color[i]),  # type: ignore[arg-type]
                        kept=bool(batch.kept[i]),
                        front_facing=bool(frag.front_facing[i]),
                    )
                )
