"""Fixed-function state entry points (ES 2.0.25 chapters 2.12, 3.4-3.5, 4.1-4.2; WebGL 1.0
sections 6.10-6.13).  Values are stored in ``self._fixed`` (the renderer's
``FixedFunctionState``) and the small state groups of ``state.py``."""

from __future__ import annotations

import math
from typing import Any

from pywebgl import limits
from pywebgl.webgl import enums as E
from pywebgl.webgl import fixed_function_extensions as X
from pywebgl.webgl import validate as V

_U32 = 0xFFFFFFFF


class StateAPI:
    # -- capabilities --------------------------------------------------------------------
    def _set_capability(self: Any, cap: Any, value: bool) -> None:
        c = V.to_int(cap, "cap")
        if c not in V.CAPABILITIES:
            attr = X.capability(self, c)  # DEPTH_CLAMP_EXT, POLYGON_OFFSET_LINE_WEBGL
            if attr is None:
                self._error(E.INVALID_ENUM, "enable/disable: cap")
            else:
                setattr(self._fixed, attr, value)
            return
        f = self._fixed
        if c == E.BLEND:
            f.blend = value
        elif c == E.CULL_FACE:
            f.cull_face_enabled = value
        elif c == E.DEPTH_TEST:
            f.depth_test = value
        elif c == E.DITHER:
            f.dither = value
        elif c == E.POLYGON_OFFSET_FILL:
            f.polygon_offset_fill = value
        elif c == E.SAMPLE_ALPHA_TO_COVERAGE:
            f.sample_alpha_to_coverage = value
        elif c == E.SAMPLE_COVERAGE:
            f.sample_coverage = value
        elif c == E.SCISSOR_TEST:
            f.scissor.enabled = value
        elif c == E.STENCIL_TEST:
            f.stencil_test = value

    def enable(self: Any, cap: int) -> None:
        self._set_capability(cap, True)

    def disable(self: Any, cap: int) -> None:
        self._set_capability(cap, False)

    def isEnabled(self: Any, cap: int) -> bool:
        c = V.to_int(cap, "cap")
        if c not in V.CAPABILITIES:
            attr = X.capability(self, c)
            if attr is None:
                self._error(E.INVALID_ENUM, "isEnabled: cap")
                return False
            return bool(getattr(self._fixed, attr))
        f = self._fixed
        return bool(
            {
                E.BLEND: f.blend,
                E.CULL_FACE: f.cull_face_enabled,
                E.DEPTH_TEST: f.depth_test,
                E.DITHER: f.dither,
                E.POLYGON_OFFSET_FILL: f.polygon_offset_fill,
                E.SAMPLE_ALPHA_TO_COVERAGE: f.sample_alpha_to_coverage,
                E.SAMPLE_COVERAGE: f.sample_coverage,
                E.SCISSOR_TEST: f.scissor.enabled,
                E.STENCIL_TEST: f.stencil_test,
            }[c]
        )

    # -- blending (ES 2.0.25 section 4.1.6; WebGL 1.0 section 6.13) ----------------------
    def blendColor(self: Any, red: float, green: float, blue: float, alpha: float) -> None:
        self._fixed.blend_color = tuple(V.clampf(c) for c in (red, green, blue, alpha))

    def blendEquation(self: Any, mode: int) -> None:
        self.blendEquationSeparate(mode, mode)

    def blendEquationSeparate(self: Any, modeRGB: int, modeAlpha: int) -> None:
        rgb, alpha = V.to_int(modeRGB), V.to_int(modeAlpha)
        if not all(  # MIN_EXT / MAX_EXT with EXT_blend_minmax
            m in V.BLEND_EQUATIONS or X.blend_equation_allowed(self, m) for m in (rgb, alpha)
        ):
            self._error(E.INVALID_ENUM, "blendEquation: mode")
            return
        self._fixed.blend_equation = (rgb, alpha)

    def blendFunc(self: Any, sfactor: int, dfactor: int) -> None:
        self.blendFuncSeparate(sfactor, dfactor, sfactor, dfactor)

    def blendFuncSeparate(
        self: Any, srcRGB: int, dstRGB: int, srcAlpha: int, dstAlpha: int
    ) -> None:
        s_rgb, d_rgb, s_a, d_a = (V.to_int(x) for x in (srcRGB, dstRGB, srcAlpha, dstAlpha))
        for f in (s_rgb, d_rgb, s_a, d_a):
            if f not in V.BLEND_FACTORS:
                self._error(E.INVALID_ENUM, "blendFunc: factor")
                return
        if E.SRC_ALPHA_SATURATE in (d_rgb, d_a):
            self._error(E.INVALID_ENUM, "blendFunc: SRC_ALPHA_SATURATE is a source factor only")
            return
        # WebGL 1.0 section 6.13: constant colour and constant alpha cannot be combined.
        if (s_rgb in V.CONSTANT_COLOR_FACTORS and d_rgb in V.CONSTANT_ALPHA_FACTORS) or (
            s_rgb in V.CONSTANT_ALPHA_FACTORS and d_rgb in V.CONSTANT_COLOR_FACTORS
        ):
            self._error(E.INVALID_OPERATION, "blendFunc: constant color with constant alpha")
            return
        self._fixed.blend_func = (s_rgb, d_rgb, s_a, d_a)

    # -- clear values ------------------------------------------------------------------------
    def clearColor(self: Any, red: float, green: float, blue: float, alpha: float) -> None:
        self._clear_values.color = tuple(V.clampf(c) for c in (red, green, blue, alpha))
        self._clear_values.color_unclamped = tuple(
            float(V.to_float(c)) for c in (red, green, blue, alpha)
        )

    def clearDepth(self: Any, depth: float) -> None:
        self._clear_values.depth = V.clampf(depth)

    def clearStencil(self: Any, s: int) -> None:
        self._clear_values.stencil = V.to_int(s)

    # -- masks ------------------------------------------------------------------------------
    def colorMask(self: Any, red: bool, green: bool, blue: bool, alpha: bool) -> None:
        self._fixed.color_mask = tuple(V.to_bool(c) for c in (red, green, blue, alpha))

    def depthMask(self: Any, flag: bool) -> None:
        self._fixed.depth_mask = V.to_bool(flag)

    def stencilMask(self: Any, mask: int) -> None:
        self.stencilMaskSeparate(E.FRONT_AND_BACK, mask)

    def stencilMaskSeparate(self: Any, face: int, mask: int) -> None:
        fc, m = V.to_int(face), V.to_int(mask) & _U32
        if fc not in V.FACES:
            self._error(E.INVALID_ENUM, "stencilMaskSeparate: face")
            return
        for sf in self._stencil_faces(fc):
            sf.write_mask = m

    # -- rasterization ------------------------------------------------------------------------
    def cullFace(self: Any, mode: int) -> None:
        m = V.to_int(mode)
        if m not in V.FACES:
            self._error(E.INVALID_ENUM, "cullFace: mode")
            return
        self._fixed.cull_face = m

    def frontFace(self: Any, mode: int) -> None:
        m = V.to_int(mode)
        if m not in (E.CW, E.CCW):
            self._error(E.INVALID_ENUM, "frontFace: mode")
            return
        self._fixed.front_face = m

    def lineWidth(self: Any, width: float) -> None:
        w = V.to_float(width)
        if not w > 0 or math.isnan(w):
            self._error(E.INVALID_VALUE, "lineWidth: width must be positive")
            return
        self._fixed.line_width = w

    def polygonOffset(self: Any, factor: float, units: float) -> None:
        self._fixed.polygon_offset = (V.to_float(factor), V.to_float(units))
        self._fixed.polygon_offset_clamp = 0.0  # EXT_polygon_offset_clamp: clamp 0

    def sampleCoverage(self: Any, value: float, invert: bool) -> None:
        self._multisample.coverage_value = V.clampf(value)
        self._multisample.coverage_invert = V.to_bool(invert)

    # -- depth ----------------------------------------------------------------------------------
    def depthFunc(self: Any, func: int) -> None:
        f = V.to_int(func)
        if f not in V.COMPARE_FUNCS:
            self._error(E.INVALID_ENUM, "depthFunc: func")
            return
        self._fixed.depth_func = f

    def depthRange(self: Any, zNear: float, zFar: float) -> None:
        # WebGL 1.0 section 6.12: the arguments as given must satisfy zNear <= zFar (before
        # clamping: depthRange(20, 10) is an error although both clamp to 1)
        n, f = V.to_float(zNear, "zNear"), V.to_float(zFar, "zFar")  # TypeError for non-numbers
        if n > f:
            self._error(E.INVALID_OPERATION, "depthRange: zNear > zFar")
            return
        self._fixed.depth_range = (V.clampf(n), V.clampf(f))

    # -- stencil (ES 2.0.25 section 4.1.4) ----------------------------------------------------
    def _stencil_faces(self: Any, face: int) -> list:
        f = self._fixed
        if face == E.FRONT:
            return [f.stencil_front]
        if face == E.BACK:
            return [f.stencil_back]
        return [f.stencil_front, f.stencil_back]

    def stencilFunc(self: Any, func: int, ref: int, mask: int) -> None:
        self.stencilFuncSeparate(E.FRONT_AND_BACK, func, ref, mask)

    def stencilFuncSeparate(self: Any, face: int, func: int, ref: int, mask: int) -> None:
        fc, fn = V.to_int(face), V.to_int(func)
        r, m = V.to_int(ref), V.to_int(mask) & _U32
        if fc not in V.FACES or fn not in V.COMPARE_FUNCS:
            self._error(E.INVALID_ENUM, "stencilFunc: face/func")
            return
        for sf in self._stencil_faces(fc):
            sf.func, sf.ref, sf.value_mask = fn, r, m

    def stencilOp(self: Any, fail: int, zfail: int, zpass: int) -> None:
        self.stencilOpSeparate(E.FRONT_AND_BACK, fail, zfail, zpass)

    def stencilOpSeparate(self: Any, face: int, fail: int, zfail: int, zpass: int) -> None:
        fc = V.to_int(face)
        ops = (V.to_int(fail), V.to_int(zfail), V.to_int(zpass))
        if fc not in V.FACES or any(op not in V.STENCIL_OPS for op in ops):
            self._error(E.INVALID_ENUM, "stencilOp: face/op")
            return
        for sf in self._stencil_faces(fc):
            sf.fail, sf.zfail, sf.zpass = ops

    # -- viewport and scissor ---------------------------------------------------------------
    def viewport(self: Any, x: int, y: int, width: int, height: int) -> None:
        xi, yi, w, h = (V.to_int(v) for v in (x, y, width, height))
        if w < 0 or h < 0:
            self._error(E.INVALID_VALUE, "viewport: negative size")
            return
        max_w, max_h = limits.MAX_VIEWPORT_DIMS  # ES 2.0.25 section 2.12.1: silently clamped
        self._fixed.viewport = (xi, yi, min(w, max_w), min(h, max_h))

    def scissor(self: Any, x: int, y: int, width: int, height: int) -> None:
        xi, yi, w, h = (V.to_int(v) for v in (x, y, width, height))
        if w < 0 or h < 0:
            self._error(E.INVALID_VALUE, "scissor: negative size")
            return
        self._fixed.scissor.box = (xi, yi, w, h)

    # -- hints ------------------------------------------------------------------------------
    def hint(self: Any, target: int, mode: int) -> None:
        t, m = V.to_int(target), V.to_int(mode)
        derivative = (
            t == E.FRAGMENT_SHADER_DERIVATIVE_HINT_OES
            and self._extension_enabled("OES_standard_derivatives")
        )
        if t != E.GENERATE_MIPMAP_HINT and not derivative:
            self._error(E.INVALID_ENUM, "hint: target")
            return
        if m not in (E.DONT_CARE, E.FASTEST, E.NICEST):
            self._error(E.INVALID_ENUM, "hint: mode")
            return
        if derivative:
            self._hints.fragment_shader_derivative = m
        else:
            self._hints.generate_mipmap = m
