"""Stage 8: per-fragment operations, in the order of OpenGL ES 2.0.25 chapter 4.

Pixel ownership and the scissor test are applied at rasterization (a rectangle); here come
the stencil test (4.1.4), the depth test (4.1.5), blending (4.1.6), dithering (a no-op,
4.1.8) and the colour mask (4.2.2), each a vectorised read-modify-write.

``apply_fragment_ops`` takes fragments that land on *distinct* pixels, so one call equals
processing them one at a time; callers keep primitive order by calling it once per layer
(see ``software_renderer``).  Depth compares integer keys: the fragment's z and the stored
value quantised per target kind (``framebuffer.quantize_depth``).  Without a depth (stencil)
buffer the depth (stencil) test passes and nothing is written, as the spec says.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pywebgl.pipeline import gl
from pywebgl.pipeline.framebuffer import (
    clamp01,
    clip_ufunc,
    decode_color,
    decode_planes,
    depth_from_keys,
    encode_color,
    encode_planes,
    flat_view,
    stored_depth_keys,
)
from pywebgl.renderer import FixedFunctionState, RenderTarget, StencilFace


@dataclass
class OpsResult:
    """Per-fragment outcome, kept for tracers (pixel history)."""

    stencil_pass: np.ndarray  # (k,) bool
    depth_pass: np.ndarray  # (k,) bool (stencil passed and depth passed)


class TargetViews:
    """Flat (pixel-indexed) views of a RenderTarget's attachments, made once per draw."""

    def __init__(self, target: RenderTarget) -> None:
        self.target = target
        self.width = target.width
        self.color = None
        if (target.color is not None and target.color.flags.c_contiguous
                and target.color.dtype == np.uint8):
            self.color = target.color.reshape(-1).view(np.uint32)  # one 32-bit word per pixel
        self.depth = None
        self.stencil = None
        if target.depth is not None and target.depth_bits > 0:
            self.depth = flat_view(target.depth)
        if target.stencil is not None and target.stencil_bits > 0:
            self.stencil = flat_view(target.stencil)
        self.smax = (1 << target.stencil_bits) - 1 if target.stencil_bits else 0
        self.multi = target.multi()  # colour writes by pipeline/color_targets.py

    def _get(self, flat, full, pix):
        if flat is not None:
            return flat.take(pix, axis=0)
        return full[pix // self.width, pix % self.width]

    def _set(self, flat, full, pix, values) -> None:
        if flat is not None:
            flat[pix] = values
        else:
            full[pix // self.width, pix % self.width] = values

    def get_color(self, pix):
        """uint8 (k, 4) colours at flat pixel indices."""
        if self.color is not None:
            return self.color.take(pix).view(np.uint8).reshape(-1, 4)
        return self.target.color[pix // self.width, pix % self.width]

    def set_color(self, pix, v) -> None:
        if self.color is not None:
            self.color[pix] = np.ascontiguousarray(v, dtype=np.uint8).view(np.uint32).reshape(-1)
        else:
            self.target.color[pix // self.width, pix % self.width] = v

    def get_depth(self, pix):
        return self._get(self.depth, self.target.depth, pix)

    def set_depth(self, pix, v) -> None:
        self._set(self.depth, self.target.depth, pix, v)

    def get_stencil(self, pix):
        return self._get(self.stencil, self.target.stencil, pix)

    def set_stencil(self, pix, v) -> None:
        self._set(self.stencil, self.target.stencil, pix, v)

    @property
    def has_depth(self) -> bool:
        return self.target.depth is not None and self.target.depth_bits > 0

    @property
    def has_stencil(self) -> bool:
        return self.target.stencil is not None and self.target.stencil_bits > 0


def compare(func: int, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a FUNC b`` for the eight GL comparison functions (a: incoming/reference)."""
    if func == gl.LESS:
        return a < b
    if func == gl.LEQUAL:
        return a <= b
    if func == gl.GREATER:
        return a > b
    if func == gl.GEQUAL:
        return a >= b
    if func == gl.EQUAL:
        return a == b
    if func == gl.NOTEQUAL:
        return a != b
    if func == gl.ALWAYS:
        return np.ones(np.broadcast(a, b).shape, bool)
    return np.zeros(np.broadcast(a, b).shape, bool)  # NEVER


def stencil_op(op: int, s: np.ndarray, ref: int, smax: int) -> np.ndarray:
    """New stencil values for one op (ES 2.0.25 section 4.1.4); s is int64."""
    if op == gl.KEEP:
        return s
    if op == gl.ZERO:
        return np.zeros_like(s)
    if op == gl.REPLACE:
        return np.full_like(s, ref)
    if op == gl.INCR:
        return np.minimum(s + 1, smax)
    if op == gl.DECR:
        return np.maximum(s - 1, 0)
    if op == gl.INVERT:
        return ~s & smax
    if op == gl.INCR_WRAP:
        return (s + 1) & smax
    if op == gl.DECR_WRAP:
        return (s - 1) & smax
    return s


def _stencil_face_test(face: StencilFace, s: np.ndarray, smax: int) -> np.ndarray:
    ref = min(max(int(face.ref), 0), smax)
    mask = int(face.value_mask) & smax
    return compare(face.func, np.int64(ref & mask), s & mask)


def _blend_factor(f: int, src, dst, const, alpha: bool):
    """One blend factor (ES 2.0.25 table 4.1), channel-major: (3, k) / (1, k) / scalar."""
    sl = slice(3, 4) if alpha else slice(0, 3)
    if f == gl.ZERO:
        return 0.0
    if f == gl.ONE:
        return 1.0
    if f == gl.SRC_COLOR:
        return src[sl]
    if f == gl.ONE_MINUS_SRC_COLOR:
        return 1.0 - src[sl]
    if f == gl.DST_COLOR:
        return dst[sl]
    if f == gl.ONE_MINUS_DST_COLOR:
        return 1.0 - dst[sl]
    if f == gl.SRC_ALPHA:
        return src[3:4]
    if f == gl.ONE_MINUS_SRC_ALPHA:
        return 1.0 - src[3:4]
    if f == gl.DST_ALPHA:
        return dst[3:4]
    if f == gl.ONE_MINUS_DST_ALPHA:
        return 1.0 - dst[3:4]
    if f == gl.CONSTANT_COLOR:
        return const[sl]
    if f == gl.ONE_MINUS_CONSTANT_COLOR:
        return 1.0 - const[sl]
    if f == gl.CONSTANT_ALPHA:
        return const[3:4]
    if f == gl.ONE_MINUS_CONSTANT_ALPHA:
        return 1.0 - const[3:4]
    if f == gl.SRC_ALPHA_SATURATE:
        if alpha:
            return 1.0
        return np.minimum(src[3:4], 1.0 - dst[3:4])
    return 1.0


def _term(x, factor):
    if isinstance(factor, float):
        return None if factor == 0.0 else (x if factor == 1.0 else x * factor)
    return x * factor


def _equation(eq: int, s, d, out: np.ndarray) -> None:
    """out = s (+|-) d for the blend equation, written in place (None terms are zero)."""
    if s is None and d is None:
        out[...] = 0.0
    elif eq == gl.FUNC_SUBTRACT:
        if s is None:
            np.negative(d, out=out)
        elif d is None:
            out[...] = s
        else:
            np.subtract(s, d, out=out)
    elif eq == gl.FUNC_REVERSE_SUBTRACT:
        if d is None:
            np.negative(s, out=out)
        elif s is None:
            out[...] = d
        else:
            np.subtract(d, s, out=out)
    elif s is None:
        out[...] = d
    elif d is None:
        out[...] = s
    else:
        np.add(s, d, out=out)


def _minmax(eq: int, s: np.ndarray, d: np.ndarray, out: np.ndarray) -> bool:
    """out = min(s, d) or max(s, d) for EXT_blend_minmax's MIN_EXT / MAX_EXT equations (the
    blend factors are not used); False for the other equations."""
    if eq == gl.MIN_EXT:
        np.minimum(s, d, out=out)
    elif eq == gl.MAX_EXT:
        np.maximum(s, d, out=out)
    else:
        return False
    return True


_CONSTANT_FACTORS = (
    gl.CONSTANT_COLOR,
    gl.ONE_MINUS_CONSTANT_COLOR,
    gl.CONSTANT_ALPHA,
    gl.ONE_MINUS_CONSTANT_ALPHA,
)


def blend(state: FixedFunctionState, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Blend channel-major float colours in [0, 1]: src, dst (4, k) -> (4, k) unclamped.

    Computed in the arrays' dtype; the caller passes float32, which with the rounding of
    ``framebuffer.encode_planes`` gives Chromium's rint(float32(s * fs) + float32(d * fd)).

    Channel-major keeps every NumPy loop over the long fragment axis (a (k, 3) * (k, 1)
    broadcast would run an inner loop of length 3 per fragment).
    """
    srgb, drgb, sa, da = state.blend_func
    const = None
    if any(f in _CONSTANT_FACTORS for f in state.blend_func):
        const = np.clip(np.asarray(state.blend_color, src.dtype), 0.0, 1.0)[:, None]
    eq_rgb, eq_a = state.blend_equation
    out = np.empty_like(src)
    if not _minmax(eq_rgb, src[:3], dst[:3], out[:3]):
        _equation(
            eq_rgb,
            _term(src[:3], _blend_factor(srgb, src, dst, const, False)),
            _term(dst[:3], _blend_factor(drgb, src, dst, const, False)),
            out[:3],
        )
    if not _minmax(eq_a, src[3:4], dst[3:4], out[3:4]):
        _equation(
            eq_a,
            _term(src[3:4], _blend_factor(sa, src, dst, const, True)),
            _term(dst[3:4], _blend_factor(da, src, dst, const, True)),
            out[3:4],
        )
    return out


# Factors that are the same function for the RGB and the alpha channels when used as both
# the RGB and the alpha factor (table 4.1: the alpha column of X_COLOR is the source's /
# destination's / constant's alpha, which is channel 3 of the lane itself).  With such
# factors and one equation for both, blending is one formula over all four channels.
_LANE_FACTORS = frozenset({
    gl.ZERO, gl.ONE, gl.SRC_COLOR, gl.ONE_MINUS_SRC_COLOR, gl.DST_COLOR, gl.ONE_MINUS_DST_COLOR,
    gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.DST_ALPHA, gl.ONE_MINUS_DST_ALPHA,
    gl.CONSTANT_COLOR, gl.ONE_MINUS_CONSTANT_COLOR, gl.CONSTANT_ALPHA, gl.ONE_MINUS_CONSTANT_ALPHA,
})  # fmt: skip


def blend_lane_major(state: FixedFunctionState) -> bool:
    """Whether ``blend_lanes`` applies: glBlendFunc-style factors (RGB factor == alpha factor,
    none of them SRC_ALPHA_SATURATE) and one equation for RGB and alpha."""
    srgb, drgb, sa, da = state.blend_func
    eq_rgb, eq_a = state.blend_equation
    return (
        srgb == sa
        and drgb == da
        and eq_rgb == eq_a
        and srgb in _LANE_FACTORS
        and drgb in _LANE_FACTORS
    )


class _LaneAlpha:
    """A per-lane factor (k,) used for all four channels of the lane (an alpha factor)."""

    __slots__ = ("a",)

    def __init__(self, a: np.ndarray) -> None:
        self.a = a


def _lane_term(x: np.ndarray, f: _LaneAlpha) -> np.ndarray:
    """``x * _spread(f.a)`` for flat lane-major ``x`` (4k,): one ufunc call over the (4, k)
    transposed view in C order (inner loop along the lanes), no spread copy; the same
    float32 products."""
    out = np.empty_like(x)
    np.multiply(x.reshape(-1, 4).T, f.a, out=out.reshape(-1, 4).T, order="C")
    return out


def _lane_factor(f: int, src: np.ndarray, dst: np.ndarray, const):
    """Factor ``f`` of table 4.1 for lane-major flat colours (4k,): scalar, (4k,) array or
    ``_LaneAlpha``."""
    if f == gl.ZERO:
        return 0.0
    if f == gl.ONE:
        return 1.0
    if f == gl.SRC_COLOR:
        return src
    if f == gl.ONE_MINUS_SRC_COLOR:
        return 1.0 - src
    if f == gl.DST_COLOR:
        return dst
    if f == gl.ONE_MINUS_DST_COLOR:
        return 1.0 - dst
    if f == gl.SRC_ALPHA:
        return _LaneAlpha(src[3::4])
    if f == gl.ONE_MINUS_SRC_ALPHA:
        return _LaneAlpha(1.0 - src[3::4])
    if f == gl.DST_ALPHA:
        return _LaneAlpha(dst[3::4])
    if f == gl.ONE_MINUS_DST_ALPHA:
        return _LaneAlpha(1.0 - dst[3::4])
    k = src.shape[0] // 4
    if f == gl.CONSTANT_COLOR:
        return np.tile(const, k)
    if f == gl.ONE_MINUS_CONSTANT_COLOR:
        return np.tile(1.0 - const, k)
    if f == gl.CONSTANT_ALPHA:
        return const[3:4]
    return 1.0 - const[3:4]  # ONE_MINUS_CONSTANT_ALPHA


def blend_lanes(state: FixedFunctionState, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """``blend`` for lane-major colours, src, dst (k, 4) C-contiguous -> (k, 4), when
    ``blend_lane_major(state)``: every channel is ``s * fs (+|-) d * fd`` with its own
    channel's factor value, the same float32 operations as ``blend`` performs per channel,
    so the results are identical; but every NumPy loop is a flat pass over 4k values, with
    no transposition on the way in or out."""
    f_s, f_d = state.blend_func[0], state.blend_func[1]
    const = None
    if f_s in _CONSTANT_FACTORS or f_d in _CONSTANT_FACTORS:
        const = np.clip(np.asarray(state.blend_color, src.dtype), 0.0, 1.0)
    s, d = src.reshape(-1), dst.reshape(-1)
    out = np.empty_like(s)
    if _minmax(state.blend_equation[0], s, d, out):
        return out.reshape(src.shape)
    fs, fd = _lane_factor(f_s, s, d, const), _lane_factor(f_d, s, d, const)
    _equation(
        state.blend_equation[0],
        _lane_term(s, fs) if type(fs) is _LaneAlpha else _term(s, fs),
        _lane_term(d, fd) if type(fd) is _LaneAlpha else _term(d, fd),
        out,
    )
    return out.reshape(src.shape)


_TRUE = np.ones(0, bool)


def _all_true(k: int) -> np.ndarray:
    """A read-only all-True (k,) view of one shared buffer."""
    global _TRUE
    if _TRUE.shape[0] < k:
        _TRUE = np.ones(max(k, 2 * _TRUE.shape[0], 1024), bool)
        _TRUE.flags.writeable = False
    return _TRUE[:k]


def apply_fragment_ops(
    views: TargetViews,
    state: FixedFunctionState,
    pix: np.ndarray,
    zq: np.ndarray,
    front: np.ndarray,
    color: np.ndarray,
    write=None,
) -> OpsResult:
    """Stencil, depth, blend and colour mask for fragments on distinct pixels ``pix``.

    ``zq`` is the fragment depth quantised to the depth buffer's bits; ``color`` float32
    (k, 4) straight from the shader (clamped here, ES 2.0.25 section 3.8.2).  ``write``
    replaces ``write_fragments`` for the fragments that pass (same arguments): the writes
    to several draw buffers or float/sRGB attachments (``pipeline/color_targets.py``), with
    ``color`` then (k, n, 4), one colour per draw buffer.
    """
    if write is None:
        write = write_fragments
    k = pix.shape[0]
    stencil_on = state.stencil_test and views.has_stencil
    depth_on = state.depth_test and views.has_depth
    if not (stencil_on or depth_on):  # every fragment passes: only the writes
        if k:
            write(views, state, pix, zq, color)
        passed = _all_true(k)
        return OpsResult(passed, passed)
    passed = np.ones(k, bool)
    if stencil_on:
        smax = views.smax
        s = views.get_stencil(pix).astype(np.int64)
        ff, bf = state.stencil_front, state.stencil_back
        all_front = bool(front.all())
        all_back = not front.any()
        if all_front:
            stencil_pass = _stencil_face_test(ff, s, smax)
        elif all_back:
            stencil_pass = _stencil_face_test(bf, s, smax)
        else:
            stencil_pass = np.where(
                front, _stencil_face_test(ff, s, smax), _stencil_face_test(bf, s, smax)
            )
        passed = stencil_pass
    else:
        stencil_pass = passed
    if depth_on:
        db = stored_depth_keys(views.get_depth(pix), views.target.depth_bits)
        depth_ok = compare(state.depth_func, zq, db)
        passed = passed & depth_ok
    else:
        depth_ok = np.ones(k, bool)
    if stencil_on:

        def new_value(face: StencilFace) -> np.ndarray:
            ref = min(max(int(face.ref), 0), smax)
            v = np.where(
                ~stencil_pass,
                stencil_op(face.fail, s, ref, smax),
                np.where(
                    depth_ok,
                    stencil_op(face.zpass, s, ref, smax),
                    stencil_op(face.zfail, s, ref, smax),
                ),
            )
            wm = int(face.write_mask) & smax
            return (s & ~wm) | (v & wm)

        if all_front:
            ns = new_value(ff)
        elif all_back:
            ns = new_value(bf)
        else:
            ns = np.where(front, new_value(ff), new_value(bf))
        changed = ns != s
        if changed.any():
            views.set_stencil(pix[changed], ns[changed].astype(np.uint8))
    if not passed.all():
        sel = np.flatnonzero(passed)
        pix, zq, color = pix[sel], zq[sel], color[sel]
    if pix.shape[0]:
        write(views, state, pix, zq, color)
    return OpsResult(stencil_pass, passed)


def write_fragments(
    views: TargetViews,
    state: FixedFunctionState,
    pix: np.ndarray,
    zq: np.ndarray,
    color: np.ndarray,
    sel: np.ndarray | None = None,
    compiled: bool = False,
) -> None:
    """The writes of fragments on distinct pixels that passed every test: depth (depthMask),
    blending, colour mask.  With ``sel`` only those lanes are written (per-lane conversions
    run over all lanes first, then 1-D selections: cheaper than selecting (k, 4) rows).
    ``compiled``: plain RGBA8 writes go through the Numba kernel of pipeline/compiled.py
    (the same conversion; the caller checked it is available)."""
    if sel is not None:
        pix = pix[sel]
    if state.depth_test and views.has_depth and state.depth_mask:
        d = depth_from_keys(zq, views.target.depth_bits)
        views.set_depth(pix, d if sel is None else d[sel])
    if views.color is None and views.target.color is None:
        return
    mask = state.color_mask
    if not any(mask):
        return
    fmt = views.target.color_format
    need_old = state.blend or not all(mask)
    if state.blend and sel is not None:
        color = color[sel]
    old = views.get_color(pix) if need_old else None
    if state.blend and blend_lane_major(state):  # float32 (Chromium), lane-major
        if color.dtype != np.float32:
            color = color.astype(np.float32)
        src = clamp01(color, np.empty((color.shape[0], 4), np.float32))
        out = blend_lanes(state, src, decode_color(old, fmt, np.float32))
        if all(math.isfinite(v) for v in state.blend_color):  # no NaN can arise: one clip
            clip_ufunc(out, np.float32(0.0), np.float32(1.0), out=out)
            new = encode_color(out, fmt, clamped=True)
        else:
            new = encode_color(out, fmt)
    elif state.blend:  # float32 (as Chromium: scene blend_factors_exact), channel-major
        if color.dtype != np.float32:
            color = color.astype(np.float32)
        src = clamp01(color.T, np.empty((4, color.shape[0]), np.float32))  # (and transpose)
        out = blend(state, src, decode_planes(old, fmt, np.float32))
        new = encode_planes(out, fmt, inplace=True)
    elif color.ndim == 2 and color.shape[0] > 1 and color.strides[0] == 0:
        # one colour for every lane (a broadcast view): encode it once, store one word
        word = encode_color(color[:1], fmt).view(np.uint32)[0, 0]
        if not all(mask):
            bm = np.array([255 if m else 0 for m in mask], np.uint8).view(np.uint32)[0]
            word = (old.view(np.uint32).reshape(-1) & ~bm) | (word & bm)
        if views.color is not None:
            views.color[pix] = word
        else:
            views.set_color(
                pix,
                np.broadcast_to(np.uint32(word), pix.shape)
                .astype(np.uint32)
                .view(np.uint8)
                .reshape(-1, 4),
            )
        return
    elif (compiled and fmt == "RGBA8" and views.color is not None and np.little_endian
          and all(mask) and color.dtype == np.float32 and color.ndim == 2
          and color.shape[1] == 4):  # fmt: skip
        from pywebgl.pipeline import compiled as kernels

        kernels.write_rgba8(views.color, pix, color, sel)
        return
    else:
        new = encode_color(color, fmt)
        if sel is not None:
            new = new.view(np.uint32).reshape(-1)[sel].view(np.uint8).reshape(-1, 4)
    if not all(mask):  # colour mask as a byte mask over the packed 32-bit pixel
        bm = np.array([255 if m else 0 for m in mask], np.uint8).view(np.uint32)[0]
        n32 = (new.view(np.uint32).reshape(-1) & bm) | (old.view(np.uint32).reshape(-1) & ~bm)
        new = n32.view(np.uint8).reshape(-1, 4)
    views.set_color(pix, new)
