"""GLSL ES 3.00 built-in functions (The OpenGL ES Shading Language 3.00.6, section 8) that
1.00's ``runtime.py`` does not have.  Same conventions: arguments are lane-first NumPy
arrays, float32 for float types, int32/uint32 for int/uint, bool for bool.

Texture lookups (8.8) speak the ``interface.Sampler`` protocol and its optional 3.00 parts
(see ``interface.Sampler``): ``size(level)``, ``fetch(texels, level)``, and the keyword
arguments ``offset=`` / ``compare=`` of ``sample`` when the sampler says it takes them
(``supports_offset`` / ``supports_compare``).  Without them: sizes are 0 (an incomplete
texture), texelFetch samples the texel's centre at the level (exact for NEAREST and LINEAR
filters), offsets shift the coordinate by ``offset / size(0)``, and depth comparison is
``ref <= texel.r`` (COMPARE_REF_TO_TEXTURE with LEQUAL, the ES 3.0 default function).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .runtime import _coords, _f, _implicit, _lanes, _quiet

F32 = np.float32
I32 = np.int32
U32 = np.uint32

# --- 8.3 common functions ------------------------------------------------------------------


def _iargs(*xs: Any) -> list[np.ndarray]:
    arrs = [np.asarray(x) for x in xs]
    if max(a.ndim for a in arrs) >= 2:
        arrs = [a[:, None] if a.ndim == 1 else a for a in arrs]
    return arrs


def iabs(x: Any) -> np.ndarray:
    return np.abs(np.asarray(x, dtype=I32))  # abs(INT_MIN) wraps to INT_MIN, as on GPUs


def isign(x: Any) -> np.ndarray:
    return np.sign(np.asarray(x, dtype=I32)).astype(I32)


def imin(x: Any, y: Any) -> np.ndarray:
    x, y = _iargs(x, y)
    return np.minimum(x, y).astype(x.dtype)


def imax(x: Any, y: Any) -> np.ndarray:
    x, y = _iargs(x, y)
    return np.maximum(x, y).astype(x.dtype)


def iclamp(x: Any, lo: Any, hi: Any) -> np.ndarray:
    """min(max(x, lo), hi) for int and uint."""
    return imin(imax(x, lo), hi)


def bmix(x: Any, y: Any, a: Any) -> np.ndarray:
    """mix(x, y, bvec a): y where a, else x (section 8.3: no arithmetic, so NaN/inf pass)."""
    x, y, a = _iargs(x, y, a)
    return np.where(a.astype(bool), y, x).astype(F32)


def trunc(x: Any) -> np.ndarray:
    return np.trunc(_f(x))


def round(x: Any) -> np.ndarray:  # noqa: A001 - the GLSL name
    """Section 8.3 leaves halves to the implementation; like roundEven (SwiftShader)."""
    return np.rint(_f(x))


def roundEven(x: Any) -> np.ndarray:
    return np.rint(_f(x))


def modf(x: Any) -> tuple[np.ndarray, np.ndarray]:
    """(fraction, whole part), both with x's sign (``modf(-1.5)`` is (-0.5, -1.0))."""
    x = _f(x)
    whole = np.trunc(x)
    with _quiet():
        frac = np.where(np.isinf(x), F32(0.0) * x, x - whole).astype(F32)
    return frac, whole


def isnan(x: Any) -> np.ndarray:
    return np.isnan(_f(x))


def isinf(x: Any) -> np.ndarray:
    return np.isinf(_f(x))


def floatBitsToInt(x: Any) -> np.ndarray:
    return np.ascontiguousarray(_f(x)).view(I32)


def floatBitsToUint(x: Any) -> np.ndarray:
    return np.ascontiguousarray(_f(x)).view(U32)


def intBitsToFloat(x: Any) -> np.ndarray:
    return np.ascontiguousarray(np.asarray(x, dtype=I32)).view(F32)


def uintBitsToFloat(x: Any) -> np.ndarray:
    return np.ascontiguousarray(np.asarray(x, dtype=U32)).view(F32)


# --- 8.1 hyperbolic functions ----------------------------------------------------------------


def _unary(fn: Any) -> Any:
    def f(x: Any) -> np.ndarray:
        with _quiet():
            return fn(_f(x)).astype(F32)

    f.__name__ = fn.__name__
    return f


sinh = _unary(np.sinh)
cosh = _unary(np.cosh)
tanh = _unary(np.tanh)
asinh = _unary(np.arcsinh)
acosh = _unary(np.arccosh)
atanh = _unary(np.arctanh)

# --- 8.4 floating-point pack and unpack ------------------------------------------------------


def _pack16(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    return (lo.astype(U32) & U32(0xFFFF)) | ((hi.astype(U32) & U32(0xFFFF)) << U32(16))


def packSnorm2x16(v: Any) -> np.ndarray:
    """round(clamp(c, -1, 1) * 32767) as int16, x in the low 16 bits."""
    v = _f(v)
    with _quiet():
        q = np.rint(np.clip(v, -1.0, 1.0) * F32(32767.0)).astype(np.int16).view(np.uint16)
    return _pack16(q[:, 0], q[:, 1])


def unpackSnorm2x16(p: Any) -> np.ndarray:
    p = np.asarray(p, dtype=U32)
    halves = np.stack([p & U32(0xFFFF), p >> U32(16)], axis=1).astype(np.uint16).view(np.int16)
    return np.clip(halves.astype(F32) / F32(32767.0), -1.0, 1.0).astype(F32)


def packUnorm2x16(v: Any) -> np.ndarray:
    v = _f(v)
    with _quiet():
        q = np.rint(np.clip(v, 0.0, 1.0) * F32(65535.0)).astype(U32)
    return _pack16(q[:, 0], q[:, 1])


def unpackUnorm2x16(p: Any) -> np.ndarray:
    p = np.asarray(p, dtype=U32)
    halves = np.stack([p & U32(0xFFFF), p >> U32(16)], axis=1)
    return (halves.astype(F32) / F32(65535.0)).astype(F32)


def packHalf2x16(v: Any) -> np.ndarray:
    h = _f(v).astype(np.float16).view(np.uint16)
    return _pack16(h[:, 0], h[:, 1])


def unpackHalf2x16(p: Any) -> np.ndarray:
    p = np.asarray(p, dtype=U32)
    halves = np.stack([p & U32(0xFFFF), p >> U32(16)], axis=1).astype(np.uint16)
    return halves.view(np.float16).astype(F32)


# --- 8.6 matrix functions (m[:, col, row]) -----------------------------------------------------


def outerProduct(c: Any, r: Any) -> np.ndarray:
    """Column j of the result is c * r[j]: m[:, j, i] = c[i] * r[j]."""
    c, r = _f(c), _f(r)
    return (r[:, :, None] * c[:, None, :]).astype(F32)


def transpose(m: Any) -> np.ndarray:
    return np.ascontiguousarray(np.swapaxes(_f(m), 1, 2))


def determinant(m: Any) -> np.ndarray:
    with _quiet():
        return np.linalg.det(_f(m).astype(np.float64)).astype(F32)


def inverse(m: Any) -> np.ndarray:
    """Undefined for singular matrices (section 8.6); those lanes give NaN here."""
    m = _f(m).astype(np.float64)
    with _quiet():
        det = np.linalg.det(m)
        ok = np.abs(det) > 0
        safe = np.where(ok[:, None, None], m, np.eye(m.shape[1])[None])
        inv = np.linalg.inv(safe)
        inv[~ok] = np.nan
    return inv.astype(F32)


# --- 8.8 texture lookup functions ------------------------------------------------------------


def _split(coord: Any, shadow: bool) -> tuple[np.ndarray, np.ndarray | None]:
    c = _coords(coord)
    if not shadow:
        return c, None
    return np.ascontiguousarray(c[:, :-1]), np.ascontiguousarray(c[:, -1])


def _finish(sampler: Any, rgba: np.ndarray, ref: np.ndarray | None, took_compare: bool
            ) -> np.ndarray:
    if ref is None:
        return rgba
    if took_compare:
        return np.ascontiguousarray(rgba[:, 0])
    with _quiet():
        return (ref <= rgba[:, 0]).astype(F32)


def _kw(sampler: Any, ref: np.ndarray | None, offset: Any, c: np.ndarray) -> dict:
    kw: dict[str, Any] = {}
    if ref is not None and getattr(sampler, "supports_compare", False):
        kw["compare"] = ref
    if offset is not None and getattr(sampler, "supports_offset", False):
        kw["offset"] = np.asarray(offset, dtype=I32).reshape(-1, c.shape[1])
    return kw


def _shift(sampler: Any, c: np.ndarray, offset: Any, dim: str) -> np.ndarray:
    """The fallback for samplers without ``supports_offset``: offset / size(0)."""
    if offset is None or getattr(sampler, "supports_offset", False):
        return c
    size = np.asarray(textureSize(sampler, 0), dtype=F32).reshape(-1)
    o = np.asarray(offset, dtype=F32).reshape(-1, len(size) if dim == "3D" else 2)
    c = c.copy()
    w = o.shape[1]
    with _quiet():
        c[:, :w] += o / np.maximum(size[:w], 1)
    return c


def texture(sampler: Any, coord: Any, bias: Any = None, *, quads: bool = False,
            dim: str = "2D", shadow: bool = False, offset: Any = None) -> np.ndarray:
    c, ref = _split(coord, shadow)
    c = _shift(sampler, c, offset, dim)
    kw = _kw(sampler, ref, offset, c)
    if kw:
        s = _KwSampler(sampler, kw)
        return _finish(sampler, _implicit(s, c, bias, quads), ref, "compare" in kw)
    return _finish(sampler, _implicit(sampler, c, bias, quads), ref, False)


def textureLod(sampler: Any, coord: Any, lod: Any, *, dim: str = "2D", shadow: bool = False,
               offset: Any = None) -> np.ndarray:
    c, ref = _split(coord, shadow)
    c = _shift(sampler, c, offset, dim)
    kw = _kw(sampler, ref, offset, c)
    return _finish(sampler, sampler.sample(c, lod=_lanes(lod, c.shape[0]), **kw), ref,
                   "compare" in kw)


def _project(coord: Any, dim: str, shadow: bool) -> np.ndarray:
    """Divide by the last component: (s, t[, r]) / q; a 2D shadow lookup keeps its ref (also
    divided); a vec4 coordinate of a 2D sampler ignores its third component."""
    c = _f(coord)
    width = 3 if dim == "3D" or shadow else 2
    with _quiet():
        if shadow:
            p = np.concatenate([c[:, :2], c[:, 2:3]], axis=1) / c[:, -1:]
        else:
            p = c[:, :width] / c[:, -1:]
    return np.ascontiguousarray(p.astype(F32))


def textureProj(sampler: Any, coord: Any, bias: Any = None, *, quads: bool = False,
                dim: str = "2D", shadow: bool = False, offset: Any = None) -> np.ndarray:
    return texture(sampler, _project(coord, dim, shadow), bias, quads=quads, dim=dim,
                   shadow=shadow, offset=offset)


def textureProjLod(sampler: Any, coord: Any, lod: Any, *, dim: str = "2D",
                   shadow: bool = False, offset: Any = None) -> np.ndarray:
    return textureLod(sampler, _project(coord, dim, shadow), lod, dim=dim, shadow=shadow,
                      offset=offset)


def textureGrad(sampler: Any, coord: Any, dpdx: Any, dpdy: Any, *, dim: str = "2D",
                shadow: bool = False, offset: Any = None) -> np.ndarray:
    c, ref = _split(coord, shadow)
    c = _shift(sampler, c, offset, dim)
    n, w = c.shape
    dx = np.ascontiguousarray(np.broadcast_to(_f(dpdx).reshape(-1, w), (n, w)))
    dy = np.ascontiguousarray(np.broadcast_to(_f(dpdy).reshape(-1, w), (n, w)))
    kw = _kw(sampler, ref, offset, c)
    return _finish(sampler, sampler.sample(c, ddx=dx, ddy=dy, **kw), ref, "compare" in kw)


def textureOffset(sampler: Any, coord: Any, offset: Any, bias: Any = None, *,
                  quads: bool = False, dim: str = "2D", shadow: bool = False) -> np.ndarray:
    return texture(sampler, coord, bias, quads=quads, dim=dim, shadow=shadow, offset=offset)


def textureLodOffset(sampler: Any, coord: Any, lod: Any, offset: Any, *, dim: str = "2D",
                     shadow: bool = False) -> np.ndarray:
    return textureLod(sampler, coord, lod, dim=dim, shadow=shadow, offset=offset)


def textureProjOffset(sampler: Any, coord: Any, offset: Any, bias: Any = None, *,
                      quads: bool = False, dim: str = "2D", shadow: bool = False
                      ) -> np.ndarray:
    return textureProj(sampler, coord, bias, quads=quads, dim=dim, shadow=shadow,
                       offset=offset)


def textureProjLodOffset(sampler: Any, coord: Any, lod: Any, offset: Any, *,
                         dim: str = "2D", shadow: bool = False) -> np.ndarray:
    return textureProjLod(sampler, coord, lod, dim=dim, shadow=shadow, offset=offset)


def textureGradOffset(sampler: Any, coord: Any, dpdx: Any, dpdy: Any, offset: Any, *,
                      dim: str = "2D", shadow: bool = False) -> np.ndarray:
    return textureGrad(sampler, coord, dpdx, dpdy, dim=dim, shadow=shadow, offset=offset)


def textureSize(sampler: Any, lod: Any, *, dim: str = "2D", shadow: bool = False
                ) -> np.ndarray:
    """(1, 2) or (1, 3) int32: the level's width, height (and depth / layers)."""
    width = 2 if dim in ("2D", "Cube") else 3
    level = int(np.asarray(lod).reshape(-1)[0])
    size = getattr(sampler, "size", None)
    dims = tuple(size(level)) if size is not None else ()
    out = np.zeros((1, width), dtype=I32)
    out[0, : len(dims[:width])] = dims[:width]
    return out


def texelFetch(sampler: Any, texel: Any, lod: Any, *, dim: str = "2D", shadow: bool = False,
               offset: Any = None) -> np.ndarray:
    """The texel at integer coordinates of a level, no filtering; outside the level: 0."""
    t = np.asarray(texel, dtype=I32)
    if offset is not None:
        t = t + np.asarray(offset, dtype=I32).reshape(1, -1)
    n = t.shape[0]
    level = np.broadcast_to(np.asarray(lod, dtype=I32).reshape(-1), (n,))
    fetch = getattr(sampler, "fetch", None)
    if fetch is not None:
        return fetch(np.ascontiguousarray(t), np.ascontiguousarray(level))
    out = np.zeros((n, 4), dtype=F32)
    for lv in np.unique(level):
        rows = level == lv
        size = np.asarray(textureSize(sampler, lv, dim=dim), dtype=F32).reshape(-1)
        inside = rows & np.all((t >= 0) & (t < size[None, : t.shape[1]]), axis=1)
        if not inside.any() or not (size > 0).all():
            continue
        c = (t[inside].astype(F32) + F32(0.5)) / size[None, : t.shape[1]]
        if dim == "2DArray":
            c[:, 2] = t[inside, 2]
        out[inside] = sampler.sample(c, lod=np.full(int(inside.sum()), lv, dtype=F32))
    return out


def texelFetchOffset(sampler: Any, texel: Any, lod: Any, offset: Any, *, dim: str = "2D",
                     shadow: bool = False) -> np.ndarray:
    return texelFetch(sampler, texel, lod, dim=dim, offset=offset)


class _KwSampler:
    """A sampler with extra keyword arguments bound (``offset``/``compare``), so the
    implicit-LOD path of ``runtime._implicit`` can pass them through."""

    def __init__(self, sampler: Any, kw: dict) -> None:
        self.sampler, self.kw = sampler, kw

    def sample(self, coords: np.ndarray, **kw: Any) -> np.ndarray:
        return self.sampler.sample(coords, **kw, **self.kw)
