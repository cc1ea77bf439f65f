"""Replaying recorded events with modified state (the technique frame debuggers use).

A replay re-runs one recorded ``DrawCall`` on a private ``SoftwareRenderer`` into *scratch*
render targets, with some of its state changed: a scissor box restricted to the pixels of
interest, blending/depth/stencil switched off or on, or the fragment shader's colour replaced
by a counter (:class:`CountingExecutable`: every fragment adds 1/255 to red, and with additive
blending the red channel of an initially black target counts fragments per pixel).

Scratch targets only need to reach the pixel: a target of ``x + 1`` by ``y + 1`` pixels with
the draw's own viewport renders pixel (x, y) exactly as the full target would (the viewport
transform, guard band and ``gl_FragCoord`` do not depend on the target's size; the target only
bounds the pixels written, ES 2.0.25 section 4.1.2).
"""

from __future__ import annotations

import copy
from typing import Any

import numpy as np

from pywebgl.glsl.interface import FragmentOutput
from pywebgl.renderer import DrawCall, RenderTarget, ScissorState

__all__ = ["CountingExecutable", "Replayer", "clip_rect", "restrict"]

GL_ONE = 1
GL_FUNC_ADD = 0x8006
GL_ALWAYS = 0x0207
_UNIT = np.float32(1.0 / 255.0)


class CountingExecutable:
    """Wraps an Executable: vertices as before; every fragment outputs red = 1/255.

    ``channel_kept``: also run the real fragment shader and put 1/255 in green for fragments
    it did not discard (then every fragment is kept, so red counts all rasterized fragments).
    ``honour_discard``: run the real shader and keep its ``discard`` decisions (red then
    counts the fragments that survive discard and the enabled tests).
    """

    def __init__(self, inner: Any, *, channel_kept: bool = False, honour_discard: bool = False):
        self._inner = inner
        self._channel_kept = channel_kept
        self._honour = honour_discard
        self.may_discard = bool(honour_discard and getattr(inner, "may_discard", False))

    def __getattr__(self, name: str) -> Any:  # varyings, uses_* flags, run_vertex ...
        return getattr(self._inner, name)

    def run_fragment(self, varyings, frag_coord, front_facing, point_coord, uniforms,
                     samplers, quads) -> FragmentOutput:  # fmt: skip
        m = varyings.shape[0]
        color = np.zeros((m, 4), np.float32)
        color[:, 0] = _UNIT
        kept = np.ones(m, bool)
        if self._channel_kept or self._honour:
            out = self._inner.run_fragment(
                varyings, frag_coord, front_facing, point_coord, uniforms, samplers, quads
            )
            if self._channel_kept:
                color[:, 1] = np.where(out.kept, _UNIT, 0.0)
            if self._honour:
                kept = np.asarray(out.kept, bool).copy()
        return FragmentOutput(color, kept)


def clip_rect(call: DrawCall, width: int, height: int) -> tuple[int, int, int, int]:
    """viewport ∩ target ∩ scissor (x0, y0, x1, y1 exclusive) -- the pixels a draw may
    touch (ES 2.0.25 sections 2.12, 4.1.2)."""
    s = call.state
    vx, vy, vw, vh = (int(v) for v in s.viewport)
    x0, y0, x1, y1 = max(vx, 0), max(vy, 0), min(vx + vw, width), min(vy + vh, height)
    if s.scissor.enabled:
        sx, sy, sw, sh = (int(v) for v in s.scissor.box)
        x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
    return x0, y0, x1, y1


def restrict(scissor: ScissorState, box: tuple[int, int, int, int]) -> ScissorState:
    """The scissor state that passes only pixels inside both ``scissor`` and ``box``."""
    bx, by, bw, bh = box
    if scissor.enabled:
        sx, sy, sw, sh = scissor.box
        x0, y0 = max(bx, sx), max(by, sy)
        x1, y1 = min(bx + bw, sx + sw), min(by + bh, sy + sh)
        bx, by, bw, bh = x0, y0, max(x1 - x0, 0), max(y1 - y0, 0)
    return ScissorState(True, (bx, by, bw, bh))


def _color_dtype(like: RenderTarget, color_format: str | None) -> type:
    if color_format is None and like.color is not None:
        return like.color.dtype.type
    return np.uint8


def scratch_target(
    like: RenderTarget,
    width: int,
    height: int,
    *,
    color: bool = True,
    depth: bool | None = None,
    stencil: bool | None = None,
    color_format: str | None = None,
    depth_bits: int | None = None,
) -> RenderTarget:
    """A zeroed target shaped like ``like`` (attachments present as in ``like`` unless
    ``depth``/``stencil`` say otherwise; depth initialised to 1)."""
    has_depth = like.depth is not None if depth is None else depth
    has_stencil = like.stencil is not None if stencil is None else stencil
    bits = depth_bits if depth_bits is not None else (like.depth_bits or 24)
    return RenderTarget(
        width=width,
        height=height,
        # float attachments (WEBGL_color_buffer_float...) keep their float storage
        color=np.zeros((height, width, 4), _color_dtype(like, color_format)) if color else None,
        depth=np.ones((height, width), np.float32) if has_depth else None,
        stencil=np.zeros((height, width), np.uint8) if has_stencil else None,
        depth_bits=bits if has_depth else 0,
        stencil_bits=(like.stencil_bits or 8) if has_stencil else 0,
        color_format=color_format or like.color_format,
        is_default=like.is_default,
    )


class Replayer:
    """Re-runs recorded draws with changed state on a private renderer.

    The renderer is a ``SoftwareRenderer`` forced onto its layered path, so that every
    fragment is shaded (not only the early-depth winners) and a tracer sees all of them.
    """

    def __init__(self) -> None:
        from pywebgl.pipeline.software_renderer import SoftwareRenderer

        try:
            self.renderer = SoftwareRenderer(early_depth=False)
        except TypeError:  # pragma: no cover - an optimised renderer without the switch
            self.renderer = SoftwareRenderer()

    def draw(self, call: DrawCall, target: RenderTarget, *, tracer: Any = None, **state) -> None:
        """Draw ``call`` into ``target`` with ``state`` fields (FixedFunctionState attribute
        names, plus ``executable``) replaced."""
        exe = state.pop("executable", call.executable)
        fixed = copy.copy(call.state)
        for name, value in state.items():
            if not hasattr(fixed, name):
                raise AttributeError(f"FixedFunctionState has no field {name!r}")
            setattr(fixed, name, value)
        replay = copy.copy(call)
        replay.state = fixed
        replay.executable = exe
        replay.target = target
        self.renderer.tracer = tracer
        try:
            self.renderer.draw(replay)
        finally:
            self.renderer.tracer = None

    def clear(self, target: RenderTarget, request: Any) -> None:
        self.renderer.clear(target, request)

    def count(
        self,
        call: DrawCall,
        target: RenderTarget,
        *,
        kept_channel: bool = False,
        honour_discard: bool = False,
        **state,
    ) -> None:
        """Additive counting replay into ``target`` (RGBA8 colour, zeroed by the caller):
        red += 1 per fragment reaching blending (green += 1 per fragment the shader keeps,
        with ``kept_channel``)."""
        exe = CountingExecutable(
            call.executable, channel_kept=kept_channel, honour_discard=honour_discard
        )
        defaults = dict(
            blend=True,
            blend_equation=(GL_FUNC_ADD, GL_FUNC_ADD),
            blend_func=(GL_ONE, GL_ONE, GL_ONE, GL_ONE),
            color_mask=(True, True, True, True),
            depth_test=False,
            stencil_test=False,
            dither=False,
        )
        defaults.update(state)
        self.draw(call, target, executable=exe, **defaults)
