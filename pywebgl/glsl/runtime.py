"""NumPy implementations of the GLSL ES 1.00 built-in functions (spec section 8).

Generated kernels call these by the names in ``pywebgl.glsl.builtins``
(``BuiltinSignature.runtime``).

Argument layout (see ``pywebgl.glsl.interface``): every argument carries the lane axis first --
scalar ``(n,)``, vecN ``(n, N)``, matC ``(n, C, C)`` -- and may be a read-only stride-0
``np.broadcast_to`` view (uniforms).  Scalar *constants* may also be 0-dim arrays or
``np.float32`` (vector/matrix constants must keep a lane axis, ``(1, N)`` is fine, because a
1-D ``(N,)`` array would read as a scalar).  So ``ndim <= 1`` means scalar, 2 vector, 3
matrix; a scalar argument of a mixed form (``mix(vec3, vec3, float)``) is broadcast over the
vector's components here.  Arguments are never written to.  Results are fresh float32
arrays (bool for the relational functions), with the broadcast shape of the arguments (a
0-dim result only when every argument was 0-dim).  No function warns or raises for any
value (NaN, inf, zero divisors, overflow): the bodies run under ``np.errstate(all="ignore")``.

Exact signatures (``x``/``y``/``a`` ... are arrays as above)::

    radians(x) degrees(x) sin(x) cos(x) tan(x) asin(x) acos(x) atan(x) atan2(y, x)
    pow_(x, y) exp(x) log(x) exp2(x) log2(x) sqrt(x) inversesqrt(x)
    abs_(x) sign(x) floor(x) ceil(x) fract(x) mod(x, y) min_(x, y) max_(x, y)
    clamp(x, lo, hi) mix(x, y, a) step(edge, x) smoothstep(edge0, edge1, x)
    length(x) distance(p0, p1) dot(x, y) cross(x, y) normalize(x)
    faceforward(n, i, nref) reflect(i, n) refract(i, n, eta)
    matrixCompMult(x, y)
    lessThan(x, y) lessThanEqual(x, y) greaterThan(x, y) greaterThanEqual(x, y)
    equal(x, y) notEqual(x, y) any_(b) all_(b) not_(b)
    dfdx(v) dfdy(v) fwidth(v)
    texture2D(sampler, coord, bias=None, *, quads=False)
    texture2DProj(sampler, coord, bias=None, *, quads=False)     # coord vec3 or vec4
    texture2DLod(sampler, coord, lod)
    texture2DProjLod(sampler, coord, lod)                         # coord vec3 or vec4
    textureCube(sampler, coord, bias=None, *, quads=False)
    textureCubeLod(sampler, coord, lod)
    texture2DGrad(sampler, coord, dpdx, dpdy)                     # EXT_shader_texture_lod
    texture2DProjGrad(sampler, coord, dpdx, dpdy)                 # coord vec3 or vec4
    textureCubeGrad(sampler, coord, dpdx, dpdy)

``quads=True`` (fragment shaders whose lanes come in 2x2 quads) makes the implicit-LOD lookups
pass the screen-space derivatives of the coordinate (``dfdx``/``dfdy``) to the sampler;
otherwise (vertex shaders, or fragment batches for which the pipeline decided the level of
detail cannot matter) they pass ``lod=0``.  ``sampler`` is any object with the ``Sampler``
protocol of ``pywebgl.glsl.interface``.

Undefined cases of section 8, resolved the way desktop GPUs / SwiftShader compute them:

* ``pow(x, y)``: ``exp2(y * log2(|x|))`` with ``log2(0)`` taken as -127 and ``exp2(NaN)`` as
  the largest float, which is what Chromium's WebGL (ANGLE on SwiftShader) returns - the
  browsers are the oracle where section 8.2 leaves a result undefined.  So ``pow(0, 0)`` = 1,
  ``pow(-0.5, 2)`` = 0.25, ``pow(0, -1)`` = 2**127 (finite), ``pow(x, NaN)`` huge, not NaN.
  (Checked against the browser by tests/glsl/test_conformance_render.py ``edge-*`` cases.)
* ``log``/``log2``: ``x < 0`` NaN, ``x == 0`` -inf.  ``sqrt(x < 0)`` NaN.
  ``inversesqrt(0)`` +inf, ``inversesqrt(x < 0)`` NaN.
* ``asin``/``acos`` with ``|x| > 1``: NaN.  ``atan(0, 0)`` = 0 (C ``atan2``; with signed zeros
  as ``atan2`` gives, e.g. ``atan(0, -1)`` = pi).
* ``min(x, y)`` is ``x < y ? x : y`` and ``max(x, y)`` is ``x > y ? x : y``, as SwiftShader
  evaluates them: a NaN ``y`` is returned, a NaN ``x`` is not (``max(NaN, 0.5)`` = 0.5,
  ``max(0.5, NaN)`` = NaN).  ``clamp`` is exactly ``min(max(x, lo), hi)``, so ``lo > hi``
  yields ``hi`` and ``clamp(NaN, 0, 1)`` = 0.
* ``mod(x, y)`` is exactly ``x - y * floor(x / y)`` (so ``mod(x, 0)`` is NaN);
  ``fract(x)`` is ``min(x - floor(x), 1 - 2**-24)`` (SwiftShader keeps it below 1, and
  ``fract(NaN)`` is that bound).
* ``mix`` is exactly ``x * (1 - a) + y * a``.  ``step(edge, x)`` is ``x >= edge ? 1 : 0``
  (NaN -> 0, as in the browser).
* ``smoothstep`` with ``edge0 >= edge1``: the spec formula with IEEE division
  (``t = clamp((x - e0) / (e1 - e0), 0, 1)``), i.e. for ``e0 == e1`` a step at ``e0``
  (0 at ``x <= e0``, 1 above); for ``e0 > e1`` the mirrored ramp.
* ``normalize(0)`` = NaN (0/0), ``normalize(float x)`` = sign of x (NaN for 0).
* ``refract`` uses the spec formula, returning 0 where ``k < 0``.
* ``faceforward(N, I, Nref)`` = ``dot(Nref, I) < 0 ? N : -N``.
* ``length``/``dot``/``distance`` accumulate in float32 (like GPUs): overflow gives inf.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = [
    "abs_", "acos", "all_", "any_", "asin", "atan", "atan2", "ceil", "clamp", "cos", "cross",
    "degrees", "dfdx", "dfdy", "distance", "dot", "equal", "exp", "exp2", "faceforward",
    "floor", "fract", "fwidth", "greaterThan", "greaterThanEqual", "inversesqrt", "length",
    "lessThan", "lessThanEqual", "log", "log2", "matrixCompMult", "max_", "min_", "mix", "mod",
    "normalize", "not_", "notEqual", "pow_", "radians", "reflect", "refract", "sign", "sin",
    "smoothstep", "sqrt", "step", "tan", "texture2D", "texture2DLod", "texture2DProj",
    "texture2DProjLod", "textureCube", "textureCubeLod", "texture2DGrad", "texture2DProjGrad",
    "textureCubeGrad",
]  # fmt: skip

F32 = np.float32
_ZERO = F32(0.0)
_ONE = F32(1.0)
_TWO = F32(2.0)
_HALF = F32(0.5)
_DEG_TO_RAD = F32(np.pi / 180.0)
_RAD_TO_DEG = F32(180.0 / np.pi)


def _quiet() -> np.errstate:
    """A fresh errstate per use (np.errstate objects cannot be entered twice)."""
    return np.errstate(all="ignore")


def _f(x: Any) -> np.ndarray:
    return np.asarray(x, dtype=F32)


def _args(*xs: Any) -> list[np.ndarray]:
    """float32 arrays; scalars (n,) get a trailing axis when some argument is a vector."""
    arrs = [np.asarray(x, dtype=F32) for x in xs]
    if max(a.ndim for a in arrs) >= 2:
        arrs = [a[:, None] if a.ndim == 1 else a for a in arrs]
    return arrs


# --- 8.1 Angle and trigonometry -------------------------------------------------------------


def radians(x: Any) -> np.ndarray:
    with _quiet():
        return np.multiply(_f(x), _DEG_TO_RAD)


def degrees(x: Any) -> np.ndarray:
    with _quiet():
        return np.multiply(_f(x), _RAD_TO_DEG)


def sin(x: Any) -> np.ndarray:
    with _quiet():
        return np.sin(_f(x))


def cos(x: Any) -> np.ndarray:
    with _quiet():
        return np.cos(_f(x))


def tan(x: Any) -> np.ndarray:
    with _quiet():
        return np.tan(_f(x))


def asin(x: Any) -> np.ndarray:
    with _quiet():
        return np.arcsin(_f(x))


def acos(x: Any) -> np.ndarray:
    with _quiet():
        return np.arccos(_f(x))


def atan(y_over_x: Any) -> np.ndarray:
    with _quiet():
        return np.arctan(_f(y_over_x))


def atan2(y: Any, x: Any) -> np.ndarray:
    """GLSL ``atan(y, x)``: in [-pi, pi]; ``atan(0, 0)`` = 0 (undefined in the spec)."""
    y, x = _args(y, x)
    with _quiet():
        return np.arctan2(y, x)


# --- 8.2 Exponential -----------------------------------------------------------------------


_LOG2_OF_ZERO = F32(-127.0)  # SwiftShader's log2(0): finite, so pow(0, 0) = exp2(0) = 1
_FLT_MAX = F32(np.finfo(np.float32).max)  # SwiftShader's exp2(NaN)


def _exp2_sw(v: np.ndarray) -> np.ndarray:
    """exp2 as the browser computes it inside pow: NaN in, the largest float out."""
    r = np.exp2(v)
    nan = np.isnan(r)
    if nan.any():
        r = np.where(nan, _FLT_MAX, r)
    return r


def pow_(x: Any, y: Any) -> np.ndarray:
    """``exp2(y * log2(|x|))``, the way SwiftShader (Chromium's WebGL) evaluates ``pow``.

    Undefined cases (section 8.2) follow the browser: ``log2(0)`` is -127, so ``pow(0, 0)`` = 1
    and ``pow(0, -1)`` = 2**127; a negative base uses ``|x|`` (``pow(-0.5, 2)`` = 0.25); a NaN
    product gives the largest float, not NaN.  Relative error is about ``(1 + |y log2 x|)``
    ulp, like the hardware.
    """
    x, y = _args(x, y)
    with _quiet():
        ax = np.abs(x)
        r = np.log2(ax)
        zero = ax == 0
        if zero.any():
            r = np.where(zero, _LOG2_OF_ZERO, r)
        return _exp2_sw(r * y)


def exp(x: Any) -> np.ndarray:
    with _quiet():
        return np.exp(_f(x))


def log(x: Any) -> np.ndarray:
    with _quiet():
        return np.log(_f(x))


def exp2(x: Any) -> np.ndarray:
    with _quiet():
        return np.exp2(_f(x))


def log2(x: Any) -> np.ndarray:
    with _quiet():
        return np.log2(_f(x))


def sqrt(x: Any) -> np.ndarray:
    with _quiet():
        return np.sqrt(_f(x))


def inversesqrt(x: Any) -> np.ndarray:
    with _quiet():
        r = np.sqrt(_f(x))
        if r.ndim == 0:
            return np.divide(_ONE, r)
        return np.divide(_ONE, r, out=r)


# --- 8.3 Common ----------------------------------------------------------------------------


def abs_(x: Any) -> np.ndarray:
    return np.abs(_f(x))


def sign(x: Any) -> np.ndarray:
    """(x > 0) - (x < 0), so NaN gives 0 as on GPUs (SwiftShader) rather than NumPy's NaN."""
    x = _f(x)
    return (x > 0).astype(x.dtype) - (x < 0).astype(x.dtype)


def floor(x: Any) -> np.ndarray:
    return np.floor(_f(x))


def ceil(x: Any) -> np.ndarray:
    return np.ceil(_f(x))


_BELOW_ONE = F32(1.0 - 2.0**-24)


def fract(x: Any) -> np.ndarray:
    """``min(x - floor(x), 1 - 2**-24)``: spec 8.3's ``x - floor(x)`` kept below 1 as
    SwiftShader does (a tiny negative x would round to 1.0; ``fract(NaN)`` is the bound)."""
    x = _f(x)
    with _quiet():
        return min_(np.subtract(x, np.floor(x)), _BELOW_ONE)


def mod(x: Any, y: Any) -> np.ndarray:
    """Exactly ``x - y * floor(x / y)`` (spec 8.3); ``mod(x, 0)`` is NaN."""
    x, y = _args(x, y)
    with _quiet():
        r = np.divide(x, y)
        if r.ndim == 0:
            return x - y * np.floor(r)
        np.floor(r, out=r)
        np.multiply(r, y, out=r)
        np.subtract(x, r, out=r)
        return r


def _select_nan_y(r: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``fmin``/``fmax`` drop a NaN operand; ``x < y ? x : y`` returns a NaN ``y``."""
    nan = np.isnan(y)
    if nan.any():
        return np.where(nan, y, r)
    return r


def min_(x: Any, y: Any) -> np.ndarray:
    """``x < y ? x : y`` (module docstring: a NaN ``y`` wins, a NaN ``x`` does not)."""
    x, y = _args(x, y)
    return _select_nan_y(np.fmin(x, y), y)


def max_(x: Any, y: Any) -> np.ndarray:
    """``x > y ? x : y`` (module docstring: a NaN ``y`` wins, a NaN ``x`` does not)."""
    x, y = _args(x, y)
    return _select_nan_y(np.fmax(x, y), y)


def clamp(x: Any, lo: Any, hi: Any) -> np.ndarray:
    """Exactly ``min(max(x, lo), hi)`` (so lo > hi gives hi, and NaN x gives lo)."""
    return min_(max_(x, lo), hi)


def mix(x: Any, y: Any, a: Any) -> np.ndarray:
    """Exactly ``x * (1 - a) + y * a`` (spec 8.3)."""
    x, y, a = _args(x, y, a)
    with _quiet():
        r = np.multiply(x, _ONE - a)
        t = np.multiply(y, a)
        if r.ndim and r.shape == np.broadcast_shapes(r.shape, t.shape):
            return np.add(r, t, out=r)
        return np.add(r, t)


def step(edge: Any, x: Any) -> np.ndarray:
    """``x >= edge ? 1.0 : 0.0`` (a NaN operand gives 0, as in the browser)."""
    edge, x = _args(edge, x)
    with _quiet():
        return np.greater_equal(x, edge).astype(F32)


def smoothstep(edge0: Any, edge1: Any, x: Any) -> np.ndarray:
    """``t = clamp((x - e0) / (e1 - e0), 0, 1); t * t * (3 - 2 * t)``.

    For ``e0 == e1`` the IEEE division gives +-inf or NaN; NaN (at ``x == e0``) clamps to 0
    because clamp ignores NaN, so the result is a step at ``e0``.
    """
    edge0, edge1, x = _args(edge0, edge1, x)
    with _quiet():
        t = np.divide(x - edge0, edge1 - edge0)
        if t.ndim == 0:
            t = np.fmin(np.fmax(t, _ZERO), _ONE)
            return t * t * (F32(3.0) - _TWO * t)
        np.fmax(t, _ZERO, out=t)
        np.fmin(t, _ONE, out=t)
        r = np.multiply(t, _TWO)
        np.subtract(F32(3.0), r, out=r)
        np.multiply(r, t, out=r)
        np.multiply(r, t, out=r)
        return r


# --- 8.4 Geometric -------------------------------------------------------------------------


def _dot(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    if x.ndim <= 1 and y.ndim <= 1:
        return np.multiply(x, y)
    if x.ndim == 2 and y.ndim == 2 and x.shape[1] == y.shape[1] and x.shape[1] in (2, 3) \
            and max(x.shape[0], y.shape[0]) >= 64:
        # einsum's float32 sum for N <= 3 is ((0 + x0*y0) + x1*y1) + x2*y2; the same in long
        # per-component passes.  Where a NaN appears, which NaN operand (sign) survives
        # depends on NumPy's loop choice, so those batches keep einsum (bit-identical).
        s = np.multiply(x[:, 0], y[:, 0])
        np.add(s, _ZERO, out=s)
        p = np.empty_like(s)
        for c in range(1, x.shape[1]):
            np.multiply(x[:, c], y[:, c], out=p)
            np.add(s, p, out=s)
        if not np.isnan(s.min()):
            return s
    return np.einsum("...i,...i->...", x, y)


def _sumsq(x: np.ndarray) -> np.ndarray:
    """``einsum("...i,...i->...", x, x)`` for ``x`` of shape (k, N), N <= 3, as a fresh (k,)
    array: the same float32 operations in the same order, ``(x0*x0 + x1*x1) + x2*x2``
    (bit-identical, NaNs included: checked against einsum), in long per-component passes
    instead of einsum's N-element inner loops.  Larger N keep einsum (its SIMD path sums in
    another order)."""
    if x.ndim != 2 or x.shape[1] > 3:
        return np.einsum("...i,...i->...", x, x)
    s = np.multiply(x[:, 0], x[:, 0])
    if x.shape[1] > 1:
        sq = np.empty_like(s)
        for c in range(1, x.shape[1]):
            np.multiply(x[:, c], x[:, c], out=sq)
            np.add(s, sq, out=s)
    return s


def length(x: Any) -> np.ndarray:
    x = _f(x)
    with _quiet():
        if x.ndim <= 1:
            return np.abs(x)
        s = _sumsq(x)
        return np.sqrt(s, out=s) if x.ndim == 2 and x.shape[1] <= 3 else np.sqrt(s)


def distance(p0: Any, p1: Any) -> np.ndarray:
    p0, p1 = _args(p0, p1)
    with _quiet():
        return length(np.subtract(p0, p1))


def dot(x: Any, y: Any) -> np.ndarray:
    x, y = _args(x, y)
    with _quiet():
        return _dot(x, y)


def cross(x: Any, y: Any) -> np.ndarray:
    x, y = _args(x, y)
    with _quiet():
        shape = np.broadcast_shapes(x.shape, y.shape)
        r = np.empty(shape, dtype=F32)
        x0, x1, x2 = x[..., 0], x[..., 1], x[..., 2]
        y0, y1, y2 = y[..., 0], y[..., 1], y[..., 2]
        np.subtract(x1 * y2, x2 * y1, out=r[..., 0])
        np.subtract(x2 * y0, x0 * y2, out=r[..., 1])
        np.subtract(x0 * y1, x1 * y0, out=r[..., 2])
        return r


def normalize(x: Any) -> np.ndarray:
    """``x / length(x)``; the zero vector gives NaN (0/0) as GPUs do."""
    x = _f(x)
    with _quiet():
        if x.ndim <= 1:
            return np.divide(x, np.abs(x))
        if x.ndim == 2 and x.shape[1] in (2, 3):
            # Per-component passes over the lanes (see _sumsq), and x * (1/length) column by
            # column instead of an (n, N) * (n, 1) broadcast with short inner loops.
            inv = _sumsq(x)
            np.sqrt(inv, out=inv)
            np.divide(_ONE, inv, out=inv)
            r = np.empty(x.shape, dtype=F32)
            for c in range(x.shape[1]):
                np.multiply(x[:, c], inv, out=r[:, c])
            return r
        inv = np.sqrt(np.einsum("...i,...i->...", x, x))
        np.divide(_ONE, inv, out=inv)
        return np.multiply(x, inv[..., None])


def faceforward(n: Any, i: Any, nref: Any) -> np.ndarray:
    """``dot(Nref, I) < 0 ? N : -N``."""
    n, i, nref = _args(n, i, nref)
    with _quiet():
        d = _dot(nref, i)
        s = np.where(d < 0, _ONE, F32(-1.0))
        if n.ndim >= 2:
            s = s[..., None]
        return np.multiply(n, s)


def reflect(i: Any, n: Any) -> np.ndarray:
    """``I - 2 * dot(N, I) * N``."""
    i, n = _args(i, n)
    with _quiet():
        d = _dot(n, i)
        d *= _TWO
        if n.ndim >= 2:
            d = d[..., None]
        return i - d * n


def refract(i: Any, n: Any, eta: Any) -> np.ndarray:
    """Spec 8.4: ``k = 1 - eta^2 (1 - dot(N,I)^2)``; 0 if k < 0 else
    ``eta * I - (eta * dot(N, I) + sqrt(k)) * N``."""
    i, n = _args(i, n)
    eta = _f(eta)
    with _quiet():
        d = _dot(n, i)
        k = _ONE - eta * eta * (_ONE - d * d)
        tir = k < 0
        c = eta * d + np.sqrt(np.fmax(k, _ZERO))
        if n.ndim >= 2:
            c = c[..., None]
            e = eta[..., None] if eta.ndim == 1 else eta
            tir = tir[..., None]
        else:
            e = eta
        r = np.asarray(e * i - c * n, dtype=F32)
        if r.ndim == 0:
            return _ZERO if tir else r
        np.copyto(r, _ZERO, where=tir)
        return r


# --- 8.5 Matrix ----------------------------------------------------------------------------


def matrixCompMult(x: Any, y: Any) -> np.ndarray:
    with _quiet():
        return np.multiply(_f(x), _f(y))


# --- 8.6 Vector relational -----------------------------------------------------------------


def _rel_args(x: Any, y: Any) -> tuple[np.ndarray, np.ndarray]:
    x, y = np.asarray(x), np.asarray(y)
    if x.dtype == np.bool_ or y.dtype == np.bool_:
        return x.astype(bool, copy=False), y.astype(bool, copy=False)
    return x, y


def lessThan(x: Any, y: Any) -> np.ndarray:
    with _quiet():
        return np.less(*_rel_args(x, y))


def lessThanEqual(x: Any, y: Any) -> np.ndarray:
    with _quiet():
        return np.less_equal(*_rel_args(x, y))


def greaterThan(x: Any, y: Any) -> np.ndarray:
    with _quiet():
        return np.greater(*_rel_args(x, y))


def greaterThanEqual(x: Any, y: Any) -> np.ndarray:
    with _quiet():
        return np.greater_equal(*_rel_args(x, y))


def equal(x: Any, y: Any) -> np.ndarray:
    """Component-wise ``==`` for vec/ivec/bvec (bvec given as bool or 0/1 int arrays)."""
    with _quiet():
        return np.equal(*_rel_args(x, y))


def notEqual(x: Any, y: Any) -> np.ndarray:
    with _quiet():
        return np.not_equal(*_rel_args(x, y))


def any_(b: Any) -> np.ndarray:
    return np.any(np.asarray(b).astype(bool, copy=False), axis=-1)


def all_(b: Any) -> np.ndarray:
    return np.all(np.asarray(b).astype(bool, copy=False), axis=-1)


def not_(b: Any) -> np.ndarray:
    return np.logical_not(np.asarray(b))


# --- 8.8 Derivatives (lanes in 2x2 quads, see interface.py) --------------------------------


def _is_uniform(v: np.ndarray) -> bool:
    return v.ndim == 0 or v.shape[0] == 0 or v.strides[0] == 0


def _quad_diff(v: Any, axis: int, planes: bool = False) -> np.ndarray:
    """Coarse derivatives, one value per 2x2 quad, as SwiftShader (Chromium's WebGL) computes
    them: axis 2 -> right minus left in the quad's lower row (dFdx), axis 1 -> upper minus
    lower row in its left column (dFdy), stored in all four lanes.  GLSL ES 1.00 (OES_standard_
    derivatives) leaves the choice between this and per-row/column "fine" differences open.

    ``planes``: a vector result may be channel-major (an ``(n, N)`` view of an ``(N, n)``
    array), for callers that only read its columns (texture lookups).  Shader-visible values
    stay C-ordered: NumPy's reduction order (``einsum``) can depend on the layout."""
    v = _f(v)
    n = v.shape[0] if v.ndim else 0
    if _is_uniform(v) or n % 4:
        # Uniform values have zero derivatives; lanes not in quads (n % 4 != 0) only occur
        # when the pipeline says derivatives do not matter.
        return np.zeros(v.shape, dtype=F32)
    # Lanes 4q .. 4q+3 of quad q are (x0,y0) (x1,y0) (x0,y1) (x1,y1): the neighbour is lane
    # 4q+1 for dFdx, 4q+2 for dFdy.  The difference of each component is computed once per
    # quad and copied into the quad's four lanes by four strided passes (cheaper than
    # np.repeat or a broadcast into short (quad, 4) inner loops).
    k = 1 if axis == 2 else 2
    with _quiet():
        if v.ndim == 1:
            out = np.empty(n, dtype=F32)
            _spread4(np.subtract(v[k::4], v[0::4]), out.reshape(-1, 4))
            return out
        if v.ndim == 2 and v.shape[1] <= 4:
            w = v.shape[1]
            if planes:
                res = np.empty((w, n), dtype=F32)
                dst = [res[c].reshape(-1, 4) for c in range(w)]
                res = res.T
            else:
                res = np.empty((n, w), dtype=F32)
                q = res.reshape(-1, 4, w)
                dst = [q[:, :, c] for c in range(w)]
            for c in range(w):
                col = v[:, c]
                _spread4(np.subtract(col[k::4], col[0::4]), dst[c])
            return res
        r = v.reshape(n // 4, 4, *v.shape[1:])
        d = np.subtract(r[:, k], r[:, 0])
        out = np.empty(r.shape, dtype=F32)
        out[:] = d[:, None]
    return out.reshape(v.shape)


def _quad_delta(v: np.ndarray, axis: int) -> np.ndarray:
    """``_quad_diff`` of a lane vector (n, N), n % 4 == 0, one row per quad: (n/4, N)
    (a view of channel-major planes)."""
    k = 1 if axis == 2 else 2
    n, w = v.shape
    planes = np.empty((w, n // 4), dtype=F32)
    with _quiet():
        for c in range(w):
            col = v[:, c]
            np.subtract(col[k::4], col[0::4], out=planes[c])
    return planes.T


def _spread4(d: np.ndarray, o: np.ndarray) -> None:
    """``o[q, j] = d[q]`` for the four columns j of ``o`` (quads x lanes)."""
    for j in range(4):
        o[:, j] = d


def dfdx(v: Any) -> np.ndarray:
    return _quad_diff(v, 2)


def dfdy(v: Any) -> np.ndarray:
    return _quad_diff(v, 1)


def fwidth(v: Any) -> np.ndarray:
    """``abs(dFdx(v)) + abs(dFdy(v))``."""
    r = np.abs(dfdx(v))
    with _quiet():
        r += np.abs(dfdy(v))
    return r


# --- 8.7 Texture lookups -------------------------------------------------------------------


def _lanes(a: np.ndarray, n: int) -> np.ndarray:
    """A scalar (n,) / 0-dim argument as a float32 (n,) array."""
    a = _f(a)
    if a.shape == (n,):
        return a
    return np.ascontiguousarray(np.broadcast_to(a, (n,)))


def _coords(coord: Any) -> np.ndarray:
    c = _f(coord)
    if c.ndim == 2 and 1 < c.shape[1] <= 4 and not c.flags.c_contiguous:
        # A column slice of the packed varyings: copied column by column into channel-major
        # planes (an (n, N) view of an (N, n) array), ~2x faster than one (n, N) copy with an
        # N-element inner loop; samplers and derivatives read the columns contiguously.
        if c.flags.f_contiguous:
            return c
        planes = np.empty((c.shape[1], c.shape[0]), dtype=F32)
        for i in range(c.shape[1]):
            planes[i] = c[:, i]
        return planes.T
    return np.ascontiguousarray(c)


def _implicit(sampler: Any, c: np.ndarray, bias: Any, quads: bool) -> np.ndarray:
    n = c.shape[0]
    b = None if bias is None else _lanes(bias, n)
    if quads:
        per_quad = getattr(sampler, "sample_quads", None)
        if per_quad is not None and c.ndim == 2 and n % 4 == 0 and not _is_uniform(c):
            # derivatives once per quad (the sampler's level of detail is per quad too)
            return per_quad(c, _quad_delta(c, 2), _quad_delta(c, 1), bias=b)
        return sampler.sample(c, ddx=_quad_diff(c, 2, True), ddy=_quad_diff(c, 1, True), bias=b)
    return sampler.sample(c, lod=np.zeros(n, dtype=F32), bias=b)


def _project(coord: Any) -> np.ndarray:
    """(s/q, t/q) with q the last component of a vec3 or vec4 coordinate."""
    c = _f(coord)
    with _quiet():
        return np.ascontiguousarray(c[:, :2] / c[:, -1:])


def texture2D(sampler: Any, coord: Any, bias: Any = None, *, quads: bool = False) -> np.ndarray:
    return _implicit(sampler, _coords(coord), bias, quads)


def texture2DProj(sampler: Any, coord: Any, bias: Any = None, *, quads: bool = False) -> np.ndarray:
    """``coord`` vec3 (s, t, q) or vec4 (s, t, _, q); derivatives of the projected coords."""
    return _implicit(sampler, _project(coord), bias, quads)


def texture2DLod(sampler: Any, coord: Any, lod: Any) -> np.ndarray:
    c = _coords(coord)
    return sampler.sample(c, lod=_lanes(lod, c.shape[0]))


def texture2DProjLod(sampler: Any, coord: Any, lod: Any) -> np.ndarray:
    c = _project(coord)
    return sampler.sample(c, lod=_lanes(lod, c.shape[0]))


def textureCube(sampler: Any, coord: Any, bias: Any = None, *, quads: bool = False) -> np.ndarray:
    return _implicit(sampler, _coords(coord), bias, quads)


def textureCubeLod(sampler: Any, coord: Any, lod: Any) -> np.ndarray:
    c = _coords(coord)
    return sampler.sample(c, lod=_lanes(lod, c.shape[0]))


def _grad(sampler: Any, c: np.ndarray, dpdx: Any, dpdy: Any) -> np.ndarray:
    """A lookup with explicit gradients (EXT_shader_texture_lod): the sampler's level of
    detail comes from ``dpdx`` / ``dpdy`` instead of the screen-space derivatives."""
    dx, dy = _f(dpdx), _f(dpdy)
    n = max(c.shape[0], dx.shape[0], dy.shape[0])
    cols = c.shape[1]
    c, dx, dy = (np.ascontiguousarray(np.broadcast_to(a, (n, cols))) for a in (c, dx, dy))
    return sampler.sample(c, ddx=dx, ddy=dy)


def texture2DGrad(sampler: Any, coord: Any, dpdx: Any, dpdy: Any) -> np.ndarray:
    return _grad(sampler, _coords(coord), dpdx, dpdy)


def texture2DProjGrad(sampler: Any, coord: Any, dpdx: Any, dpdy: Any) -> np.ndarray:
    """The gradients are those of the projected coordinates, as given (GLSL 1.30
    textureProjGrad, which EXT_shader_texture_lod follows)."""
    return _grad(sampler, _project(coord), dpdx, dpdy)


def textureCubeGrad(sampler: Any, coord: Any, dpdx: Any, dpdy: Any) -> np.ndarray:
    return _grad(sampler, _coords(coord), dpdx, dpdy)
