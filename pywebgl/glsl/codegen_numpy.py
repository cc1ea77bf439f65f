"""Back end: checked tree -> Python source over NumPy, exec'd once per source text (cached).

Value layout inside a kernel (``interface.py``): lanes first.  A value that is the same for
every lane (uniforms, constants, anything computed only from them) keeps a lane axis of length
**1** -- ``(1,)``, ``(1, N)``, ``(1, C, C)`` -- so ``ndim`` still tells scalar/vector/matrix, the
work is done once, and NumPy broadcasting mixes it with ``(n, ...)`` lane values for free.
GLSL arrays add an axis after the lanes: ``vec3 a[4]`` is ``(k, 4, 3)``; structs are ``dict``s of
field values, arrays of structs are dicts whose field values carry the array axis (structure of
arrays); samplers are ``Sampler`` objects (lists for sampler arrays).  Values are never mutated
in place once bound to a name: partial writes (``v.x = ...``, ``a[i] = ...``) build a new array,
so assignment is just rebinding and no copy is ever needed for value semantics.

Control flow (spec 6.x executed SIMT-style): the live-lane mask ``M`` is ``None`` (all lanes),
``False`` (none) or a bool ``(n,)`` array.  ``if`` runs each arm under ``M & c`` / ``M & ~c``
(an arm with no live lanes is skipped; a uniform ``c`` picks one arm without masks); assignments
under a partial mask merge with ``np.where``.  Appendix A loops have compile-time index
sequences, so a loop is a Python ``for`` over the index values with a live mask; ``break`` /
``continue`` / ``return`` / ``discard`` clear bits (``_B``, ``_C``, ``_R``, ``_D`` accumulate the
lanes that took them) and the mask is recomputed after any statement that may contain one; the
loop stops when no lane is live.  User functions become nested Python functions taking the
caller's mask; ``out``/``inout`` values come back in a tuple and are stored under the caller's
mask.  Globals are locals of the kernel, written from functions via ``nonlocal``.

Built-in functions call ``pywebgl.glsl.runtime`` (``BuiltinSignature.runtime``); texture
lookups get the ``Sampler`` objects and, in fragment shaders, ``quads=`` the batch's flag.
"""

from __future__ import annotations

import operator
from typing import Any

import numpy as np

from . import ast
from .types import DTYPE, Type
from .watchdog import CHECK_EVERY
from .watchdog import check as _check

F32 = np.float32
I32 = np.int32
FLAT_IF_INDENT = 60  # see Emitter.guarded_arm

# ---------------------------------------------------------------------- runtime helpers --


def _any(m: Any) -> bool:
    if m is None:
        return True
    if m is False:
        return False
    return bool(m.any())


def _mand(m: Any, c: np.ndarray) -> Any:
    if c.shape[0] == 1:
        return m if c[0] else False
    if m is None:
        return c
    if m is False:
        return False
    return m & c


def _mandnot(m: Any, c: np.ndarray) -> Any:
    if c.shape[0] == 1:
        return False if c[0] else m
    if m is None:
        return ~c
    if m is False:
        return False
    return m & ~c


def _andnot(m: Any, x: Any) -> Any:
    if x is False or m is False:
        return m
    if x is None:
        return False
    if m is None:
        return ~x
    return m & ~x


def _or(a: Any, b: Any) -> Any:
    if a is None or b is None:
        return None
    if a is False:
        return b
    if b is False:
        return a
    return a | b


def _w(m: Any, new: Any, old: Any) -> Any:
    """``new`` where the mask is set, else ``old`` (masked assignment)."""
    if m is None:
        return new
    if m is False:
        return old
    if isinstance(new, dict):
        return {k: _w(m, new[k], old[k]) for k in new}
    if isinstance(new, list) or not isinstance(new, np.ndarray):
        return new
    nd = max(new.ndim, old.ndim)
    if nd > 1:
        m = m.reshape(m.shape + (1,) * (nd - 1))
    return np.where(m, new, old)


def _sel(c: np.ndarray, a: Any, b: Any) -> Any:
    """``c ? a : b`` for pure operands."""
    if c.shape[0] == 1:
        return a if c[0] else b
    if isinstance(a, dict):
        return {k: _sel(c, a[k], b[k]) for k in a}
    nd = max(a.ndim, b.ndim)
    m = c.reshape(c.shape + (1,) * (nd - 1)) if nd > 1 else c
    return np.where(m, a, b)


def _own(a: np.ndarray, k: int) -> np.ndarray:
    """A writable copy of ``a`` with ``k`` lanes."""
    if a.shape[0] == k:
        return a.copy()
    return np.array(np.broadcast_to(a, (k,) + a.shape[1:]))


def _lanes(*xs: Any) -> int:
    k = 1
    for x in xs:
        if isinstance(x, np.ndarray) and x.ndim and x.shape[0] > k:
            k = x.shape[0]
        elif isinstance(x, dict):
            k = max(k, _lanes(*x.values()))
    return k


def _ixc(a: Any, k: int) -> Any:
    if isinstance(a, dict):
        return {f: _ixc(v, k) for f, v in a.items()}
    if isinstance(a, list):
        return a[k]
    return a[:, k]


def _ix(a: Any, i: np.ndarray) -> Any:
    """Dynamic index (out-of-range lanes are clamped; GLSL leaves them undefined)."""
    if isinstance(a, dict):
        return {f: _ix(v, i) for f, v in a.items()}
    if isinstance(a, list):  # a sampler array
        if i.shape[0] == 1 or (i == i[0]).all():
            return a[min(max(int(i[0]), 0), len(a) - 1)]
        return _LaneSampler(a, np.clip(i, 0, len(a) - 1))
    s = a.shape[1]
    if i.shape[0] == 1:
        return a[:, min(max(int(i[0]), 0), s - 1)]
    ic = np.clip(i, 0, s - 1)
    if a.shape[0] == 1:
        return a[0][ic]
    return a[np.arange(ic.shape[0]), ic]


def _ixset(a: Any, i: Any, v: Any) -> Any:
    if isinstance(a, dict):
        return {f: _ixset(a[f], i, v[f]) for f in a}
    if isinstance(i, np.ndarray) and i.shape[0] != 1:
        k = max(a.shape[0], i.shape[0])
        out = _own(a, k)
        ic = np.clip(i, 0, a.shape[1] - 1)
        out[np.arange(k), np.broadcast_to(ic, (k,))] = np.broadcast_to(v, (k,) + out.shape[2:])
        return out
    c = int(i[0]) if isinstance(i, np.ndarray) else int(i)
    c = min(max(c, 0), a.shape[1] - 1)
    out = _own(a, max(a.shape[0], _lanes(v)))
    out[:, c] = v
    return out


def _swset(a: np.ndarray, comps: list[int], v: np.ndarray) -> np.ndarray:
    out = _own(a, max(a.shape[0], v.shape[0]))
    if len(comps) == 1:
        out[:, comps[0]] = v
    else:
        out[:, comps] = v
    return out


def _fset(d: dict, f: str, v: Any) -> dict:
    d2 = dict(d)
    d2[f] = v
    return d2


def _idiv(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """int division truncating toward zero (like C and GPUs); x/0 gives 0 here."""
    q = np.floor_divide(a, b)
    r = a - q * b
    fix = (r != 0) & ((a < 0) != (b < 0))
    q = q + fix.astype(I32)
    return np.where(b == 0, I32(0), q).astype(I32)


def _vop(f: np.ufunc, a: Any, b: Any) -> Any:
    """``f(a, b)`` for a float vector result: with many lanes, computed one component at a
    time (long passes over the lanes, one ufunc call in C order over the transposed views)
    into a fresh (k, N) array instead of NumPy's broadcasting (k, N) loop with an N-element
    inner loop.  The same float32 ufunc on the same operands in the same order, so the
    values are identical (bit for bit; see below for NaNs)."""
    if (isinstance(a, (np.ndarray, F32)) and isinstance(b, (np.ndarray, F32))
            and a.dtype == F32 and b.dtype == F32 and a.ndim in (0, 2) and b.ndim in (0, 2)
            and (a.ndim or b.ndim)):
        sa = a.shape if a.ndim else (1, 1)
        sb = b.shape if b.ndim else (1, 1)
        k = max(sa[0], sb[0])
        w = max(sa[1], sb[1])
        if (k >= _VOP_MIN_LANES and 1 < w <= 4 and sa[0] in (1, k) and sb[0] in (1, k)
                and sa[1] in (1, w) and sb[1] in (1, w)):
            out = np.empty((k, w), dtype=F32)
            # one call over the transposed (N, k) views in C order: the inner loop runs
            # along the lanes (strided), component after component
            f(a.T, b.T, out=out.T, order="C")
            if not np.isnan(out.min()):
                return out
            # NaN results: NumPy's loops may pick either NaN operand (sign/payload) depending
            # on the loop it chooses, so NaN-producing cases take the original broadcast
            # path to stay bit-identical; non-NaN IEEE results do not depend on the loop.
    return f(a, b)


_VOP_MIN_LANES = 64


def _mv(m: np.ndarray, v: np.ndarray) -> np.ndarray:
    """mat * vec (column vector): r[l, row] = sum_c m[l, c, row] * v[l, c]."""
    if m.shape[0] == 1:
        return v @ m[0]
    return np.matmul(v[:, None, :], m)[:, 0]


def _vm(v: np.ndarray, m: np.ndarray) -> np.ndarray:
    """vec * mat (row vector): r[l, c] = sum_row v[l, row] * m[l, c, row]."""
    if m.shape[0] == 1:
        return v @ m[0].T
    return np.matmul(m, v[:, :, None])[:, :, 0]


def _mm(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """mat * mat; with m[:, col, row] storage the product a*b is b @ a."""
    return np.matmul(b, a)


def _cv(a: np.ndarray, kind: str) -> np.ndarray:
    if kind == "float":
        return a if a.dtype == F32 else a.astype(F32)
    if kind == "int":
        return a if a.dtype == I32 else a.astype(I32)
    if kind == "uint":  # GLSL ES 3.00: int <-> uint keep the bit pattern
        if a.dtype == np.uint32:
            return a
        return (a.astype(np.int64) if a.dtype.kind == "f" else a).astype(np.uint32)
    return a if a.dtype == np.bool_ else (a != 0)


def _flat(a: np.ndarray) -> np.ndarray:
    if a.ndim == 1:
        return a[:, None]
    if a.ndim == 3:
        return a.reshape(a.shape[0], -1)
    return a


def _scal(kind: str, a: np.ndarray) -> np.ndarray:
    return _cv(_flat(a)[:, 0], kind)


class _VopArg:
    """``_vop(f, a, b)`` as a float vector constructor argument, left for ``_vec`` to
    write column by column straight into the constructed vector (one copy fewer)."""

    __slots__ = ("a", "b", "f")

    def __init__(self, f: np.ufunc, a: Any, b: Any) -> None:
        self.f, self.a, self.b = f, a, b


def _vop_into(p: _VopArg, out: np.ndarray, c: int, w: int) -> bool:
    """Write the first ``w`` columns of ``_vop(p.f, p.a, p.b)`` into ``out[:, c:c + w]`` when
    ``_vop`` would take its column-by-column path with ``out``'s lane count (the same ufunc
    calls on the same operands, so the same values); False when it would not."""
    a, b = p.a, p.b
    if not (isinstance(a, (np.ndarray, F32)) and isinstance(b, (np.ndarray, F32))
            and a.dtype == F32 and b.dtype == F32 and a.ndim in (0, 2) and b.ndim in (0, 2)
            and (a.ndim or b.ndim)):
        return False
    sa = a.shape if a.ndim else (1, 1)
    sb = b.shape if b.ndim else (1, 1)
    k = max(sa[0], sb[0])
    vw = max(sa[1], sb[1])
    if not (k == out.shape[0] and k >= _VOP_MIN_LANES and 1 < vw <= 4 and sa[0] in (1, k)
            and sb[0] in (1, k) and sa[1] in (1, vw) and sb[1] in (1, vw) and w <= vw):
        return False
    if w < vw:  # the constructor keeps the first w components
        a = a[:, :w] if a.ndim and sa[1] > 1 else a
        b = b[:, :w] if b.ndim and sb[1] > 1 else b
    p.f(a.T, b.T, out=out[:, c:c + w].T, order="C")  # as in _vop
    return True


def _vec(kind: str, n: int, *args: np.ndarray) -> np.ndarray:
    if len(args) == 1 and args[0].ndim == 1:
        a = _cv(args[0], kind)
        return np.repeat(a[:, None], n, axis=1)
    parts = [_flat(_cv(a, kind)) for a in args]
    k = max(p.shape[0] for p in parts)
    out = np.empty((k, n), dtype=parts[0].dtype)
    c = 0
    for p in parts:  # slice assignment broadcasts lane-1 parts for free
        w = min(p.shape[1], n - c)
        if w <= 0:
            break
        if k < _VOP_MIN_LANES:  # few lanes (uniform values): one copy per part
            out[:, c:c + w] = p[:, :w]
        else:
            # column by column: long strided copies beat one (k, w) copy with a w-element
            # inner loop (same values)
            for j in range(w):
                out[:, c + j] = p[:, j]
        c += w
    return out


def _vecv(kind: str, n: int, *args: Any) -> np.ndarray:
    """``_vec`` with ``_VopArg`` arguments (float vectors only): those written in place by
    ``_vop_into``.  A NaN anywhere in the result sends the whole constructor down the
    ordinary path (``_vop`` then picks its NaN-exact loop), so the values are ``_vec``'s."""
    parts = [a if type(a) is _VopArg else _flat(_cv(a, kind)) for a in args]
    widths = [max(_vwidth(p.a), _vwidth(p.b)) if type(p) is _VopArg else p.shape[1]
              for p in parts]
    lanes = [max(_vlanes(p.a), _vlanes(p.b)) if type(p) is _VopArg else p.shape[0]
             for p in parts]
    k = max(lanes)
    if kind == "float" and k >= _VOP_MIN_LANES:
        out = np.empty((k, n), dtype=F32)
        c = 0
        ok = True
        for p, pw in zip(parts, widths, strict=True):
            w = min(pw, n - c)
            if w <= 0:
                break
            if type(p) is _VopArg:
                if not _vop_into(p, out, c, w):
                    ok = False
                    break
            elif p.dtype != F32:
                ok = False
                break
            else:
                for j in range(w):
                    out[:, c + j] = p[:, j]
            c += w
        if ok and not np.isnan(out.min()):
            return out
    return _vec(kind, n, *(_vop(a.f, a.a, a.b) if type(a) is _VopArg else a for a in args))


def _vwidth(a: Any) -> int:
    return a.shape[1] if isinstance(a, np.ndarray) and a.ndim == 2 else 1


def _vlanes(a: Any) -> int:
    return a.shape[0] if isinstance(a, np.ndarray) and a.ndim >= 1 else 1


def _mat(c: int, *args: np.ndarray) -> np.ndarray:
    if len(args) == 1:
        a = args[0]
        k = a.shape[0]
        if a.ndim == 1:
            out = np.zeros((k, c, c), dtype=F32)
            d = np.arange(c)
            out[:, d, d] = _cv(a, "float")[:, None]
            return out
        if a.ndim == 3:
            out = np.array(np.broadcast_to(np.eye(c, dtype=F32), (k, c, c)))
            m = min(c, a.shape[1])
            out[:, :m, :m] = a[:, :m, :m]
            return out
    flat = _vec("float", c * c, *args)
    return flat.reshape(flat.shape[0], c, c)


def _eq(a: Any, b: Any) -> np.ndarray:
    if isinstance(a, dict):
        r = None
        for f in a:
            e = _eq(a[f], b[f])
            r = e if r is None else (r & e)
        return r
    if a.ndim == 1:
        return a == b
    return np.all(a == b, axis=tuple(range(1, max(a.ndim, b.ndim))))


def _loop(start: Any, relop: str, limit: Any, step: Any, is_float: bool):  # noqa: ANN202
    """The index values of an Appendix A loop, all of them: int loops step with int32
    wrapping (as a GPU's adder), float loops in float32.  Every ``watchdog.CHECK_EVERY``
    iterations the draw's time budget is checked (``watchdog.check`` raises ShaderTimeout),
    which is what stops a loop that would run for hours -- or forever, like a float index
    stuck at 2**24 -- the way a browser's GPU watchdog does."""
    every = CHECK_EVERY
    n = every
    if is_float:
        i, lim, st = F32(start), F32(limit), F32(step)
        with np.errstate(all="ignore"):
            while _RELOPS[relop](i, lim):
                yield i
                n -= 1
                if not n:
                    n = every
                    _check()
                i = F32(i + st)
        return
    # int32 arithmetic on Python ints (cheaper than NumPy scalars), wrapped like int32
    i, lim, st = _wrap32(int(start)), _wrap32(int(limit)), _wrap32(int(step))
    test = _RELOPS[relop]
    while test(i, lim):
        yield i
        n -= 1
        if not n:
            n = every
            _check()
        i = ((i + st + 0x80000000) & 0xFFFFFFFF) - 0x80000000


def _wrap32(v: int) -> int:
    return ((v + 0x80000000) & 0xFFFFFFFF) - 0x80000000


_RELOPS = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge,
           "==": operator.eq, "!=": operator.ne}


def _tex(fn: Any, sampler: Any, coord: np.ndarray, extra: np.ndarray, **kw: Any) -> np.ndarray:
    """A texture lookup whose coordinate and bias/lod have different lane counts."""
    k = max(coord.shape[0], extra.shape[0] if extra.ndim else 1)
    if coord.shape[0] != k:
        coord = np.broadcast_to(coord, (k,) + coord.shape[1:])
    if extra.ndim and extra.shape[0] != k:
        extra = np.broadcast_to(extra, (k,))
    return fn(sampler, coord, extra, **kw)


class _LaneSampler:
    """A sampler array indexed per lane (vertex shaders may index uniform arrays, samplers
    included, with any expression: ANGLE's ValidateLimitations exempts them): each distinct
    index samples its own lanes, one call per sampler used."""

    def __init__(self, samplers: list, index: np.ndarray) -> None:
        self.samplers = samplers
        self.index = index

    def sample(self, coords: np.ndarray, **kw: Any) -> np.ndarray:
        n = coords.shape[0]
        idx = np.broadcast_to(self.index, (n,))
        out = np.zeros((n, 4), dtype=F32)
        for k in np.unique(idx):
            m = idx == k
            sub = {name: (v[m] if isinstance(v, np.ndarray) and v.ndim and v.shape[0] == n
                          else v) for name, v in kw.items()}
            out[m] = self.samplers[int(k)].sample(coords[m], **sub)
        return out


class _NullSampler:
    """Stands in for a sampler the caller did not provide: an incomplete texture."""

    def sample(self, coords: np.ndarray, **_: Any) -> np.ndarray:
        out = np.zeros((coords.shape[0], 4), dtype=F32)
        out[:, 3] = 1.0
        return out


NULL_SAMPLER = _NullSampler()


_UDTYPES = {name: np.dtype(name) for name in ("float32", "int32", "bool")}


def _uload(u: dict, key: str, dtype: str, shape: tuple, array: int | None) -> np.ndarray:
    want = (array or 1,) + shape
    v = u.get(key)
    if type(v) is np.ndarray and v.dtype is _UDTYPES.get(dtype) and v.shape == want:
        return v[None] if array is not None else v[0:1]  # the common case, as below
    if v is None:
        v = np.zeros(want, dtype=np.bool_ if dtype == "bool" else dtype)
    else:
        v = np.asarray(v)
        if v.shape != want:
            try:
                v = v.reshape(want) if v.size == int(np.prod(want)) else None
            except ValueError:
                v = None
            if v is None:
                v = np.zeros(want, dtype=dtype if dtype != "bool" else np.bool_)
        if dtype == "bool":
            v = v != 0
        elif v.dtype != dtype:
            v = v.astype(dtype)
    return v[None] if array is not None else v[0:1]


def _sload(t: dict, key: str, array: int | None) -> Any:
    lst = list(t.get(key) or [])
    n = array or 1
    lst = (lst + [NULL_SAMPLER] * n)[:n]
    lst = [s if s is not None else NULL_SAMPLER for s in lst]
    return lst if array is not None else lst[0]


def _ustack(items: list) -> Any:
    if isinstance(items[0], dict):
        return {f: _ustack([it[f] for it in items]) for f in items[0]}
    if isinstance(items[0], (list, _NullSampler)) or not isinstance(items[0], np.ndarray):
        return list(items)
    return np.stack(items, axis=1)


def _depth_range(u: dict) -> dict:
    v = u.get("gl_DepthRange")
    v = np.asarray(v if v is not None else (0.0, 1.0, 1.0), dtype=F32).reshape(-1)
    if v.shape[0] < 3:
        v = np.array([0.0, 1.0, 1.0], dtype=F32)
    return {"near": v[0:1], "far": v[1:2], "diff": v[2:3]}


def _helpers() -> dict[str, Any]:
    from . import runtime

    ns: dict[str, Any] = {"np": np, "_rt": runtime, "F32": F32, "I32": I32}
    for name, obj in globals().items():
        if name.startswith("_") and callable(obj) and not name.startswith("__"):
            ns[name] = obj
    ns["NULL_SAMPLER"] = NULL_SAMPLER
    return ns


_VOP_UFUNC = {"+": "np.add", "-": "np.subtract", "*": "np.multiply", "/": "np.divide"}


def _pure(e: ast.Expr) -> bool:
    """No side effects and no call: literals, names, fields/swizzles, indexing, arithmetic."""
    if e.const is not None or isinstance(e, (ast.IntLit, ast.FloatLit, ast.BoolLit, ast.Ident)):
        return True
    if isinstance(e, ast.Field):
        return _pure(e.base)
    if isinstance(e, ast.Index):
        return _pure(e.base) and _pure(e.index)
    if isinstance(e, ast.Binary):
        return _pure(e.left) and _pure(e.right)
    return False


def _one_call(code: str, head: str) -> bool:
    """``code`` is one call ``head...)`` as a whole (its first parenthesis closes at the end)."""
    if not (code.startswith(head) and code.endswith(")")):
        return False
    depth = 0
    for i, ch in enumerate(code):
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
            if depth == 0:
                return i == len(code) - 1
    return False

# ------------------------------------------------------------------------- value helpers --


def zero_value(t: Type, lead: tuple[int, ...] = ()) -> Any:
    """The lane-1 zero value of a type (uninitialised variables, out parameters)."""
    dims = lead + ((t.array,) if t.array is not None else ())
    if t.struct is not None:
        return {f: zero_value(ft, dims) for f, ft in t.struct.fields}
    kind, size, mat = t.kind, t.size, t.is_matrix or (t.element().is_matrix)
    rows = t.element().rows
    shape: tuple[int, ...] = (size, rows) if mat else ((size,) if size > 1 else ())
    return np.zeros((1,) + dims + shape, dtype=np.bool_ if kind == "bool" else DTYPE[kind])


def elem_shape(t: Type) -> tuple[int, ...]:
    e = t.element()
    if e.is_matrix:
        return (e.size, e.rows)
    return (e.size,) if e.size > 1 else ()


# ---------------------------------------------------------------------------- generator --


def has_side_effects(e: ast.Expr | None) -> bool:
    if e is None:
        return False
    if isinstance(e, (ast.Assign, ast.Postfix)):
        return True
    if isinstance(e, ast.Unary):
        return e.op in ("++", "--") or has_side_effects(e.operand)
    if isinstance(e, ast.Call):
        return e.kind == "user" or any(has_side_effects(a) for a in e.args)
    for attr in ("left", "right", "cond", "then", "other", "base", "index", "operand"):
        sub = getattr(e, attr, None)
        if isinstance(sub, ast.Expr) and has_side_effects(sub):
            return True
    return False


def lvalue_target(e: ast.Expr) -> ast.Expr:
    """What an assignment to ``e`` writes: ANGLE folds ``c ? a : b`` with a constant ``c`` to
    the chosen operand, and ``(x, a)`` with a side-effect-free ``x`` to ``a``, before its
    l-value check, so both are l-values in WebGL (GLSL ES 1.00 section 5.8 says neither is)."""
    while True:
        if isinstance(e, ast.Ternary) and e.cond.const is not None:
            e = e.then if bool(e.cond.const.reshape(-1)[0]) else e.other
        elif isinstance(e, ast.Comma) and not has_side_effects(e.left):
            e = e.right
        else:
            return e


class ConstPool:
    def __init__(self) -> None:
        self.values: dict[str, Any] = {}
        self.keys: dict[Any, str] = {}

    def ref(self, v: Any) -> str:
        if isinstance(v, np.ndarray):
            key = ("a", v.dtype.str, v.shape, v.tobytes())
        elif isinstance(v, np.generic):
            key = ("s", v.dtype.str, v.tobytes())
        else:
            key = ("o", id(v))
        name = self.keys.get(key)
        if name is None:
            name = f"_K{len(self.values)}"
            self.keys[key] = name
            self.values[name] = v
        return name


class Emitter:
    """Expressions -> Python expression strings; statements -> lines."""

    def __init__(self, pool: ConstPool, stage: str = "vertex") -> None:
        self.pool = pool
        self.lines: list[str] = []
        self.ind = 1
        self.tmp = 0
        self.stage = stage
        self.mask = "None"
        self.full = True

    # -- low level -----------------------------------------------------------------------
    def emit(self, line: str) -> None:
        self.lines.append("    " * self.ind + line)

    def t(self, prefix: str = "_t") -> str:
        self.tmp += 1
        return f"{prefix}{self.tmp}"

    def const(self, v: Any) -> str:
        return self.pool.ref(v)

    def merge(self, new: str, old: str) -> str:
        if self.full:
            return new
        return f"_w({self.mask}, {new}, {old})"

    # -- expressions ------------------------------------------------------------------------
    def ex(self, e: ast.Expr) -> str:
        if e.const is not None:
            return self.const(e.const)
        s = getattr(self, "ex_" + type(e).__name__)(e)
        if len(s) > 400 and s.count("(") > 30:
            # Python's parser limits nesting (~200 parentheses): hoist big subexpressions
            tmp = self.t()
            self.emit(f"{tmp} = {s}")
            return tmp
        return s

    def scalar_operand(self, e: ast.Expr, other: Type) -> str:
        """A scalar operand combined with a vector/matrix ``other``."""
        if e.const is not None:
            v = e.const.reshape(-1)[0]
            return self.const(v)
        s = self.ex(e)
        if other.is_matrix:
            return f"({s})[:, None, None]"
        if other.is_vector:
            return f"({s})[:, None]"
        return s

    def operand(self, e: ast.Expr) -> str:
        if e.const is not None and e.type is not None and e.type.is_scalar:
            return self.const(e.const.reshape(-1)[0])
        return self.ex(e)

    def ex_Ident(self, e: ast.Ident) -> str:
        return e.sym.uid

    def arith(self, op: str, ta: Type, tb: Type, a_e: ast.Expr | None, b_e: ast.Expr | None,
              a: str | None = None, b: str | None = None) -> str:
        """Code for ``a op b`` (op in + - * /) given types; a/b strings override exprs."""
        if ta.is_scalar and not tb.is_scalar:
            a = a if a is not None else self.scalar_operand(a_e, tb)
            if a_e is None and tb.is_matrix:
                a = f"({a})[:, None, None]"
            elif a_e is None and tb.is_vector:
                a = f"({a})[:, None]"
            b = b if b is not None else self.ex(b_e)
        elif tb.is_scalar and not ta.is_scalar:
            b = b if b is not None else self.scalar_operand(b_e, ta)
            if b_e is None and ta.is_matrix:
                b = f"({b})[:, None, None]"
            elif b_e is None and ta.is_vector:
                b = f"({b})[:, None]"
            a = a if a is not None else self.ex(a_e)
        else:
            a = a if a is not None else self.operand(a_e)
            b = b if b is not None else self.operand(b_e)
        if op == "*":
            if ta.is_matrix and tb.is_matrix:
                return f"_mm({a}, {b})"
            if ta.is_matrix and tb.is_vector:
                return f"_mv({a}, {b})"
            if ta.is_vector and tb.is_matrix:
                return f"_vm({a}, {b})"
        if op == "/" and ta.kind == "int":
            return f"_idiv({a}, {b})"
        if ta.kind == "float" and (ta.is_vector or tb.is_vector) and not (
                ta.is_matrix or tb.is_matrix):
            return f"_vop({_VOP_UFUNC[op]}, {a}, {b})"
        return f"({a} {op} {b})"

    def ex_Binary(self, e: ast.Binary) -> str:
        op = e.op
        ta, tb = e.left.type, e.right.type
        if op in ("+", "-", "*", "/"):
            return self.arith(op, ta, tb, e.left, e.right)
        if op in ("<", ">", "<=", ">="):
            return f"({self.operand(e.left)} {op} {self.operand(e.right)})"
        if op in ("==", "!="):
            a, b = self.ex(e.left), self.ex(e.right)
            if ta.is_scalar:
                return f"({a} {op} {b})"
            r = f"_eq({a}, {b})"
            return r if op == "==" else f"(~{r})"
        # logical operators (section 5.9: && and || short-circuit)
        if op in ("&&", "||") and has_side_effects(e.right):
            a = self.t()
            self.emit(f"{a} = {self.ex(e.left)}")
            saved = self.mask, self.full
            m = self.t("_m")
            self.emit(f"{m} = {'_mand' if op == '&&' else '_mandnot'}({self.mask}, {a})")
            self.mask, self.full = m, False
            self.emit(f"if _any({m}):")
            self.ind += 1
            b = self.ex(e.right)
            self.emit(f"{a} = _w({m}, {b}, {a})")
            self.ind -= 1
            self.mask, self.full = saved
            return a
        a, b = self.ex(e.left), self.ex(e.right)
        if op == "&&":
            return f"({a} & {b})"
        if op == "||":
            return f"({a} | {b})"
        return f"({a} != {b})"  # ^^

    def ex_Unary(self, e: ast.Unary) -> str:
        if e.op in ("++", "--"):
            return self.incdec(e.operand, e.op, prefix=True)
        s = self.ex(e.operand)
        if e.op == "-":
            return f"(-{s})"
        if e.op == "+":
            return s
        return f"(~{s})"  # '!'

    def ex_Postfix(self, e: ast.Postfix) -> str:
        return self.incdec(e.operand, e.op, prefix=False)

    def incdec(self, target: ast.Expr, op: str, prefix: bool) -> str:
        t = target.type
        one = self.const(F32(1.0) if t.kind == "float" else I32(1))
        root, steps = self.lvalue(target)
        old = self.t()
        self.emit(f"{old} = {self.lread(root, steps)}")
        new = self.t()
        self.emit(f"{new} = ({old} {'+' if op == '++' else '-'} {one})")
        self.store(root, steps, new)
        return new if prefix else old

    def ex_Assign(self, e: ast.Assign, as_statement: bool = False) -> str:
        root, steps = self.lvalue(e.target)
        if e.op == "=":
            val = self.ex(e.value)
        else:
            cur = self.t()
            self.emit(f"{cur} = {self.lread(root, steps)}")
            val = self.arith(e.op[0], e.target.type, e.value.type, None, e.value, a=cur)
        if as_statement and not steps:
            self.store(root, steps, val)
            return root
        v = self.t()
        self.emit(f"{v} = {val}")
        self.store(root, steps, v)
        return v

    def ex_Ternary(self, e: ast.Ternary) -> str:
        if has_side_effects(e.then) or has_side_effects(e.other):
            c = self.t()
            self.emit(f"{c} = {self.ex(e.cond)}")
            r = self.t()
            self.emit(f"{r} = {self.const(zero_value(e.type))}")
            saved = self.mask, self.full
            for fn, sub in (("_mand", e.then), ("_mandnot", e.other)):
                m = self.t("_m")
                self.emit(f"{m} = {fn}({saved[0]}, {c})")
                self.mask, self.full = m, False
                self.emit(f"if _any({m}):")
                self.ind += 1
                self.emit(f"{r} = _w({m}, {self.ex(sub)}, {r})")
                self.ind -= 1
            self.mask, self.full = saved
            return r
        if e.cond.const is not None:
            return self.ex(e.then) if bool(e.cond.const.reshape(-1)[0]) else self.ex(e.other)
        return f"_sel({self.ex(e.cond)}, {self.ex(e.then)}, {self.ex(e.other)})"

    def ex_Comma(self, e: ast.Comma) -> str:
        left = self.ex(e.left)
        if has_side_effects(e.left):
            self.emit(f"_ = {left}")
        return self.ex(e.right)

    def ex_Index(self, e: ast.Index) -> str:
        base = self.ex(e.base)
        if e.index.const is not None:
            k = int(e.index.const.reshape(-1)[0])
            bt = e.base.type
            if bt.is_array and (bt.struct is not None or bt.is_sampler):
                return f"_ixc({base}, {k})"
            return f"({base})[:, {k}]"
        return f"_ix({base}, {self.ex(e.index)})"

    def ex_Field(self, e: ast.Field) -> str:
        base = self.ex(e.base)
        if e.swizzle is None:
            return f"({base})[{e.name!r}]"
        return swizzle_read(base, e.swizzle)

    def ex_Call(self, e: ast.Call) -> str:
        if e.kind == "ctor":
            return self.ctor(e)
        if e.kind == "builtin":
            sig = e.target
            args = [self.ex(a) for a in e.args]
            if sig.name.startswith("texture"):
                q = "_Q" if self.stage == "fragment" else "False"
                kw = f", quads={q}" if sig.needs_quads else ""
                if len(args) == 3:  # coordinate and bias/lod may differ in lane count
                    return f"_tex(_rt.{sig.runtime}, {', '.join(args)}{kw})"
                return f"_rt.{sig.runtime}({', '.join(args)}{kw})"
            return f"_rt.{sig.runtime}({', '.join(args)})"
        return self.user_call(e)

    def ctor(self, e: ast.Call) -> str:
        t: Type = e.type
        if t.is_vector and len(e.args) > 1:
            # vec2(v.s, v.t) and the like: one swizzle of the same variable, no concatenation
            comps: list[int] = []
            base = None
            for a in e.args:
                if isinstance(a, ast.Field) and a.swizzle is not None and \
                        isinstance(a.base, ast.Ident) and a.base.const is None and \
                        a.base.type.kind == t.kind and (base is None or a.base.sym is base.sym):
                    base = a.base
                    comps += list(a.swizzle)
                else:
                    base = None
                    break
            if base is not None and len(comps) == t.size:
                return swizzle_read(self.ex(base), tuple(comps))
        args = [self.ex(a) for a in e.args]
        if t.is_struct:
            items = ", ".join(f"{f!r}: {a}" for (f, _), a in zip(t.struct.fields, args,
                                                                  strict=True))
            return "{" + items + "}"
        if t.is_matrix:
            return f"_mat({t.size}, {', '.join(args)})"
        if t.is_vector:
            if t.kind == "float" and all(_pure(a) for a in e.args):
                # float vector arithmetic written straight into the result (``_vecv``);
                # side-effect-free arguments only, as the ufunc then runs after all of them
                fused = [f"_VopArg({s[5:]}" if isinstance(a, ast.Binary) and _one_call(s, "_vop(")
                         else s for a, s in zip(e.args, args, strict=True)]
                if fused != args:
                    return f"_vecv({t.kind!r}, {t.size}, {', '.join(fused)})"
            return f"_vec({t.kind!r}, {t.size}, {', '.join(args)})"
        a0 = e.args[0].type
        if a0 == t:
            return args[0]
        return f"_scal({t.kind!r}, {args[0]})"

    def user_call(self, e: ast.Call) -> str:
        f = e.target
        args = [self.mask]
        outs = []
        for (q, pt, _), a in zip(f.params, e.args, strict=True):
            if q == "out":
                args.append(self.const(zero_value(pt)))
                outs.append(a)
            elif q == "inout":
                args.append(self.ex(a))
                outs.append(a)
            else:
                args.append(self.ex(a))
        # hoist the lvalue roots of out arguments before the call (evaluation order 6.1)
        return self.emit_user_call(f.uid, args, [self.lvalue(a) for a in outs])

    def emit_user_call(self, uid: str, args: list[str],
                       lvs: list[tuple[str, list[tuple[str, Any]]]]) -> str:
        """Call a generated function; with out/inout arguments it returns (value, *outs),
        stored back into their l-values ``lvs`` in order (section 6.1.1: copy out)."""
        r = self.t("_r")
        self.emit(f"{r} = {uid}({', '.join(args)})")
        if not lvs:
            return r
        for j, (root, steps) in enumerate(lvs):
            self.store(root, steps, f"{r}[{j + 1}]")
        return f"{r}[0]"

    # -- l-values ---------------------------------------------------------------------------
    def lvalue(self, e: ast.Expr) -> tuple[str, list[tuple[str, Any]]]:
        """Root variable name and access path; dynamic indices are evaluated to temps."""
        steps: list[tuple[str, Any]] = []
        e = lvalue_target(e)
        while not isinstance(e, ast.Ident):
            if isinstance(e, (ast.Ternary, ast.Comma)):
                e = lvalue_target(e)
                continue
            if isinstance(e, ast.Index):
                if e.index.const is not None:
                    steps.append(("c", int(e.index.const.reshape(-1)[0])))
                else:
                    tmp = self.t()
                    self.emit(f"{tmp} = {self.ex(e.index)}")
                    steps.append(("i", tmp))
                e = e.base
            elif isinstance(e, ast.Field):
                if e.swizzle is not None:
                    steps.append(("s", list(e.swizzle)))
                else:
                    steps.append(("f", e.name))
                e = e.base
            else:  # pragma: no cover - the checker guarantees l-values
                raise ValueError("not an l-value")
        steps.reverse()
        return e.sym.uid, steps

    def lread(self, root: str, steps: list[tuple[str, Any]]) -> str:
        cur = root
        for kind, arg in steps:
            cur = self.step_read(cur, kind, arg)
        return cur

    @staticmethod
    def step_read(cur: str, kind: str, arg: Any) -> str:
        if kind == "c":
            return f"_ixc({cur}, {arg})"
        if kind == "i":
            return f"_ix({cur}, {arg})"
        if kind == "f":
            return f"({cur})[{arg!r}]"
        return swizzle_read(cur, tuple(arg))

    def build_update(self, cur: str, steps: list[tuple[str, Any]], val: str) -> str:
        if not steps:
            return val
        kind, arg = steps[0]
        inner = self.build_update(self.step_read(cur, kind, arg), steps[1:], val)
        if kind in ("c", "i"):
            return f"_ixset({cur}, {arg}, {inner})"
        if kind == "f":
            return f"_fset({cur}, {arg!r}, {inner})"
        return f"_swset({cur}, {arg!r}, {inner})"

    def store(self, root: str, steps: list[tuple[str, Any]], val: str) -> None:
        new = self.build_update(root, steps, val)
        self.emit(f"{root} = {self.merge(new, root)}")


def swizzle_read(base: str, comps: tuple[int, ...]) -> str:
    if len(comps) == 1:
        return f"({base})[:, {comps[0]}]"
    if list(comps) == list(range(comps[0], comps[0] + len(comps))):
        return f"({base})[:, {comps[0]}:{comps[0] + len(comps)}]"
    return f"({base})[:, {list(comps)!r}]"


# ------------------------------------------------------------------------ statements --

JUMPS = ("return", "break", "continue", "discard")


def jumps_in(s: ast.Stmt | None, memo: dict) -> frozenset[str]:
    """Which jumps may execute inside ``s`` (break/continue not counted inside nested loops;
    calls to user functions that may discard count as 'discard')."""
    if s is None:
        return frozenset()
    key = id(s)
    if key in memo:
        return memo[key]
    r: set[str] = set()
    if isinstance(s, ast.Jump):
        r.add(s.kind)
    elif isinstance(s, ast.Block):
        for x in s.stmts:
            r |= jumps_in(x, memo)
    elif isinstance(s, ast.If):
        r |= jumps_in(s.then, memo) | jumps_in(s.other, memo)
    elif isinstance(s, (ast.For, ast.While, ast.DoWhile)):
        r |= jumps_in(s.body, memo) - {"break", "continue"}
    elif isinstance(s, ast.Switch):  # GLSL ES 3.00: break leaves the switch
        r |= jumps_in(s.body, memo) - {"break"}
    if memo.get("_discarding", True) and _calls_discarding(s):
        r.add("discard")
    memo[key] = frozenset(r)
    return memo[key]


def _calls_discarding(s: Any) -> bool:
    """Does a statement's own expressions call a (transitively) discarding function?"""
    exprs: list[Any] = []
    if isinstance(s, ast.ExprStmt):
        exprs = [s.expr]
    elif isinstance(s, ast.VarDecl):
        exprs = [d.init for d in s.declarators if d.init is not None]
    elif isinstance(s, ast.If):
        exprs = [s.cond]
    elif isinstance(s, ast.Jump) and s.value is not None:
        exprs = [s.value]
    elif isinstance(s, ast.For):
        exprs = [s.cond, s.step]
        if s.init is not None and _calls_discarding(s.init):
            return True
    elif isinstance(s, (ast.While, ast.DoWhile)):
        exprs = [s.cond]
    elif isinstance(s, ast.Switch):
        exprs = [s.selector]
    stack = [e for e in exprs if e is not None]
    while stack:
        e = stack.pop()
        if isinstance(e, ast.Call):
            if e.kind == "user" and e.target.discards:
                return True
            stack.extend(e.args)
            continue
        for attr in ("left", "right", "cond", "then", "other", "base", "index", "operand",
                     "target", "value"):
            sub = getattr(e, attr, None)
            if isinstance(sub, ast.Expr):
                stack.append(sub)
    return False


class FunctionGen(Emitter):
    def __init__(self, pool: ConstPool, stage: str, func: Any, is_main: bool,
                 global_names: list[str], discarding: bool = True) -> None:
        super().__init__(pool, stage)
        self.func = func
        self.is_main = is_main
        self.memo: dict = {"_discarding": bool(discarding)}
        self.loops: list[dict[str, str]] = []
        self.global_names = global_names
        self.out_params = [p for p in func.param_syms if p.param_qual in ("out", "inout")]

    def ret_tuple(self) -> str:
        rv = "_rv" if not self.func.ret.is_void else "None"
        if not self.out_params:
            return rv
        return "(" + ", ".join([rv] + [p.uid for p in self.out_params]) + ")"

    def generate(self) -> list[str]:
        f = self.func
        params = ", ".join(["M"] + [p.uid for p in f.param_syms])
        self.ind = 1
        self.emit(f"def {f.uid}({params}):")
        self.ind += 1
        if self.global_names:
            self.emit("nonlocal " + ", ".join(self.global_names))
        if not f.ret.is_void:
            self.emit(f"_rv = {self.const(zero_value(f.ret))}")
        self.emit("_R = False")
        self.mask = "M"
        self.full = self.is_main
        body = f.decl.body
        self.block(body.stmts, "fn")
        self.emit(f"return {self.ret_tuple()}")
        return self.lines

    # the mask may become empty: leave the innermost construct that allows it.  Only at the
    # top level of a loop body ('loop') or of the function ('fn'): inside an if-arm other
    # lanes may still need the statements after the if.
    def early_exit(self, level: str | None) -> None:
        if level == "loop":
            self.emit(f"if not _any({self.mask}):")
            self.emit("    continue")
        elif level == "fn":
            self.emit(f"if not _any({self.mask}):")
            self.emit(f"    return {self.ret_tuple()}")

    def block(self, stmts: list[ast.Stmt], level: str | None = None) -> None:
        start = len(self.lines)
        for s in stmts:
            self.stmt(s, level)
            if isinstance(s, ast.Jump):
                break  # the rest of the block is unreachable
            j = jumps_in(s, self.memo)
            if j:
                parts = self.mask
                if "return" in j:
                    parts = f"_andnot({parts}, _R)"
                if "discard" in j:
                    parts = f"_andnot({parts}, _D)"
                if "break" in j and self.loops:
                    parts = f"_andnot({parts}, {self.loops[-1]['B']})"
                if "continue" in j and self.loops:
                    parts = f"_andnot({parts}, {self.loops[-1]['C']})"
                if self.full:
                    # the mask was statically full; from here on it is dynamic
                    name = self.t("_M")
                    self.emit(f"{name} = {parts}")
                    self.mask = name
                    self.full = False
                else:
                    self.emit(f"{self.mask} = {parts}")
                self.early_exit(level)
        if len(self.lines) == start:
            self.emit("pass")

    def stmt(self, s: ast.Stmt, level: str | None = None) -> None:
        if isinstance(s, ast.Block):
            self.block(s.stmts, level)
        elif isinstance(s, ast.VarDecl):
            for d in s.declarators:
                if d.sym is None:
                    continue
                if d.init is not None:
                    self.emit(f"{d.sym.uid} = {self.ex(d.init)}")
                else:
                    self.emit(f"{d.sym.uid} = {self.const(zero_value(d.sym.type))}")
        elif isinstance(s, ast.ExprStmt):
            if isinstance(s.expr, ast.Assign):
                self.ex_Assign(s.expr, as_statement=True)
                return
            v = self.ex(s.expr)
            if has_side_effects(s.expr) and not isinstance(s.expr, (ast.Assign, ast.Postfix,
                                                                      ast.Unary, ast.Call)):
                self.emit(f"_ = {v}")
        elif isinstance(s, (ast.EmptyStmt, ast.PrecisionDecl, ast.StructDecl,
                            ast.InvariantDecl)):
            pass
        elif isinstance(s, ast.If):
            self.if_stmt(s)
        elif isinstance(s, ast.For):
            self.for_stmt(s)
        elif isinstance(s, ast.Jump):
            self.jump(s, level)
        else:  # pragma: no cover - rejected by the checker
            raise ValueError(f"cannot generate {type(s).__name__}")

    def arm(self, s: ast.Stmt, mask: str) -> None:
        saved = self.mask, self.full
        self.mask, self.full = mask, False
        self.ind += 1
        body = s.stmts if isinstance(s, ast.Block) else [s]
        self.block(body)
        self.ind -= 1
        self.mask, self.full = saved

    def guarded_arm(self, s: ast.Stmt, mask: str) -> None:
        """``if _any(mask):`` + the arm; beyond FLAT_IF_INDENT Python indentation levels the
        guard (an optimisation: an all-false mask changes nothing) is dropped and the arm is
        emitted flat, so that ifs nest as deeply as ANGLE allows (Python stops at 100)."""
        if self.ind < FLAT_IF_INDENT:
            self.emit(f"if _any({mask}):")
            self.arm(s, mask)
            return
        saved = self.mask, self.full
        self.mask, self.full = mask, False
        self.block(s.stmts if isinstance(s, ast.Block) else [s])
        self.mask, self.full = saved

    def if_stmt(self, s: ast.If) -> None:
        if s.cond.const is not None:
            taken = s.then if bool(s.cond.const.reshape(-1)[0]) else s.other
            if taken is not None:
                self.emit("if True:")
                self.arm_same(taken)
            return
        saved = self.mask, self.full
        # an else-if chain is emitted flat (no deeper Python indentation per link): each
        # condition is evaluated under the mask of the lanes that reached it
        while True:
            c = self.t("_c")
            self.emit(f"{c} = {self.ex(s.cond)}")
            m1 = self.t("_m")
            self.emit(f"{m1} = _mand({self.mask}, {c})")
            self.guarded_arm(s.then, m1)
            if s.other is None:
                break
            m2 = self.t("_m")
            self.emit(f"{m2} = _mandnot({self.mask}, {c})")
            if isinstance(s.other, ast.If) and s.other.cond.const is None:
                self.mask, self.full = m2, False
                s = s.other
                continue
            self.guarded_arm(s.other, m2)
            break
        self.mask, self.full = saved

    def arm_same(self, s: ast.Stmt) -> None:
        self.ind += 1
        self.block(s.stmts if isinstance(s, ast.Block) else [s])
        self.ind -= 1

    def for_stmt(self, s: ast.For) -> None:
        plan = s.plan
        j = jumps_in(s.body, self.memo)
        loop_j = set(j)
        if isinstance(s.body, ast.Jump):
            loop_j.add(s.body.kind)
        k = self.t("")
        names = {"B": f"_B{k}", "C": f"_C{k}"}
        if "break" in loop_j:
            self.emit(f"{names['B']} = False")
        idx = plan.index
        is_float = idx.type.kind == "float"
        iv = f"_iv{k}"
        self.emit(f"for {iv} in _loop({plan.start!r}, {plan.relop!r}, {plan.limit!r}, "
                  f"{plan.step!r}, {is_float}):")
        self.ind += 1
        dt = "F32" if is_float else "I32"
        self.emit(f"{idx.uid} = np.array([{iv}], dtype={dt})")
        saved = self.mask, self.full
        dynamic = bool(loop_j & {"break", "continue", "return", "discard"})
        if dynamic or not self.full:
            mi = f"_M{k}"
            expr = self.mask
            if "break" in loop_j:
                expr = f"_andnot({expr}, {names['B']})"
            if "return" in loop_j:
                expr = f"_andnot({expr}, _R)"
            if "discard" in loop_j:
                expr = f"_andnot({expr}, _D)"
            self.emit(f"{mi} = {expr}")
            if dynamic:
                self.emit(f"if not _any({mi}):")
                self.emit("    break")
            self.mask, self.full = mi, False
        if "continue" in loop_j:
            self.emit(f"{names['C']} = False")
        self.loops.append(names)
        body = s.body.stmts if isinstance(s.body, ast.Block) else [s.body]
        self.block(body, "loop")
        self.loops.pop()
        self.ind -= 1
        self.mask, self.full = saved

    def jump(self, s: ast.Jump, level: str | None) -> None:
        kind = s.kind
        if kind == "discard":
            self.emit(f"_D = _or(_D, {self.mask})")
            return
        if kind == "break":
            self.emit(f"{self.loops[-1]['B']} = _or({self.loops[-1]['B']}, {self.mask})")
            return
        if kind == "continue":
            self.emit(f"{self.loops[-1]['C']} = _or({self.loops[-1]['C']}, {self.mask})")
            return
        # return
        if s.value is not None:
            v = self.ex(s.value)
            self.emit(f"_rv = {self.merge(v, '_rv')}")
        if level == "fn":
            self.emit(f"return {self.ret_tuple()}")
            return
        self.emit(f"_R = _or(_R, {self.mask})")


# ------------------------------------------------------------------------- the kernel --

_CACHE: dict[tuple, Any] = {}


class Kernel:
    """A compiled shader: ``fn(n, A, U, T, V, B, _Q) -> dict`` plus its source."""

    def __init__(self, fn: Any, source: str) -> None:
        self.fn = fn
        self.source = source


def uniform_loader(sym_type: Type, key: str) -> str:
    """Source of an expression loading a uniform (struct uniforms are built from leaves)."""
    t = sym_type
    if t.struct is not None:
        if t.array is not None:
            items = [uniform_loader(t.element(), f"{key}[{i}]") for i in range(t.array)]
            return f"_ustack([{', '.join(items)}])"
        fields = ", ".join(f"{f!r}: {uniform_loader(ft, f'{key}.{f}')}"
                           for f, ft in t.struct.fields)
        return "{" + fields + "}"
    if t.is_sampler:
        return f"_sload(T, {key!r}, {t.array!r})"
    kind = t.kind
    dt = "bool" if kind == "bool" else DTYPE[kind]
    return f"_uload(U, {key!r}, {dt!r}, {elem_shape(t)!r}, {t.array!r})"


def generate(unit: Any, dialect: Any = None) -> Kernel:
    """The kernel of a checked unit.  ``dialect`` (``codegen_es3.ES3`` for GLSL ES 3.00)
    supplies ``emitter_cls``, ``gen_cls``, ``helpers()`` and ``frag_outputs_source(unit)``."""
    key = unit.source_key
    if key and key in _CACHE:
        return _CACHE[key]
    es3 = dialect is not None
    emitter_cls = dialect.emitter_cls if es3 else Emitter
    gen_cls = dialect.gen_cls if es3 else FunctionGen
    pool = ConstPool()
    head = emitter_cls(pool, unit.stage)
    head.ind = 1
    em = head.emit
    writable: list[str] = ["_D"]
    outputs: dict[str, str] = {}
    for sym, init in unit.globals:
        st = sym.storage
        if st == "uniform":
            if sym.used:
                em(f"{sym.uid} = {uniform_loader(sym.type, sym.uniform_key or sym.name)}")
        elif st == "attribute":
            if sym.used:
                kind = sym.type.kind  # 3.00 int/uint inputs arrive as float32 values
                em(f"{sym.uid} = A[{sym.name!r}]" if kind == "float" else
                   f"{sym.uid} = _cv(A[{sym.name!r}], {kind!r})")
        elif st == "fragout":  # GLSL ES 3.00 fragment outputs
            em(f"{sym.uid} = {head.const(zero_value(sym.type))}")
            writable.append(sym.uid)
        elif st == "varying":
            if unit.stage == "fragment":
                if sym.used and sym.type.struct is not None:  # GLSL ES 3.00 struct varyings
                    em(f"{sym.uid} = _unpackv(V[{sym.name!r}], {dialect.varying_spec(sym.type)!r})")
                elif sym.used:
                    em(f"{sym.uid} = V[{sym.name!r}]" if sym.type.kind == "float" else
                       f"{sym.uid} = V[{sym.name!r}].view(np.{DTYPE[sym.type.kind]})")
            else:
                em(f"{sym.uid} = {head.const(zero_value(sym.type))}")
                writable.append(sym.uid)
                outputs[sym.name] = sym.uid
                if sym.type.struct is not None:  # 3.00 struct varyings: packed columns
                    outputs[sym.name] = f"_packv({sym.uid})"
                elif sym.type.kind != "float":  # flat integer varyings travel as their bits
                    outputs[sym.name] = f"_bits({sym.uid})"
        else:  # plain globals and consts
            if init is not None:
                em(f"{sym.uid} = {head.ex(init)}")
            else:
                em(f"{sym.uid} = {head.const(zero_value(sym.type))}")
            if st != "const":
                writable.append(sym.uid)
    used = unit.builtins_used
    if "gl_DepthRange" in used:
        em("b_gl_DepthRange = _depth_range(U)")
    if "gl_DrawID" in used:  # WEBGL_multi_draw: U["gl_DrawID"], 0 when the draw gives none
        em(f"b_gl_DrawID = {uniform_loader(Type('int'), 'gl_DrawID')}")
    if unit.stage == "vertex":
        for name in ("gl_VertexID", "gl_InstanceID"):  # GLSL ES 3.00: B supplies them
            if name in used:
                em(f"b_{name} = _cv(np.asarray(B.get({name!r}, np.zeros(1, I32))), 'int')")
        em(f"b_gl_Position = {head.const(zero_value(Type('vec4')))}")
        em(f"b_gl_PointSize = {head.const(np.ones(1, dtype=F32))}")
        writable += ["b_gl_Position", "b_gl_PointSize"]
    else:
        for name in ("gl_FragCoord", "gl_FrontFacing", "gl_PointCoord"):
            if name in used:
                em(f"b_{name} = B[{name!r}]")
        em(f"b_gl_FragColor = {head.const(zero_value(Type('vec4')))}")
        size = unit.frag_data_size
        em(f"b_gl_FragData = {head.const(zero_value(Type('vec4', None, size)))}")
        writable += ["b_gl_FragColor", "b_gl_FragData"]
        depth_name = "b_gl_FragDepth" if es3 else "b_gl_FragDepthEXT"
        if unit.writes_frag_depth:  # EXT_frag_depth; GLSL ES 3.00 gl_FragDepth
            # (the default is the fragment's window z, gl_FragCoord.z)
            em(f"{depth_name} = B['gl_FragCoord'][:, 2].copy()" if es3 else
               f"{depth_name} = {head.const(zero_value(Type('float')))}")
            writable.append(depth_name)
    em("_D = False")
    body_lines: list[str] = []
    tmp = head.tmp
    for f in unit.functions:
        g = gen_cls(pool, unit.stage, f, f is unit.main, writable,
                        any(h.discards for h in unit.functions))
        g.tmp = tmp
        body_lines += g.generate()
        tmp = g.tmp
    lines = ["def kernel(n, A, U, T, V, B, _Q):"] + head.lines + body_lines
    lines.append(f"    {unit.main.uid}(None)")
    out_items = [f"{k!r}: {v}" for k, v in outputs.items()]
    if unit.stage == "vertex":
        lines.append("    return {'position': b_gl_Position, 'point_size': b_gl_PointSize, "
                     "'varyings': {" + ", ".join(out_items) + "}, 'discard': _D}")
    else:
        color = "b_gl_FragData[:, 0]" if unit.writes_frag_data else "b_gl_FragColor"
        extra = ""
        if es3:
            color, extra = dialect.frag_outputs_source(unit)
        if unit.writes_frag_data and unit.frag_data_size > 1:  # WEBGL_draw_buffers
            extra += ", 'data': b_gl_FragData"
        if unit.writes_frag_depth:
            extra += f", 'depth': {depth_name}"
        lines.append(f"    return {{'color': {color}, 'discard': _D{extra}}}")
    source = "\n".join(lines) + "\n"
    ns = _helpers()
    if es3:
        ns.update(dialect.helpers())
    ns.update(pool.values)
    code = compile(source, "<glsl-kernel>", "exec")
    exec(code, ns)  # noqa: S102 - our own generated source
    k = Kernel(ns["kernel"], source)
    if key:
        if len(_CACHE) > 512:
            _CACHE.clear()
        _CACHE[key] = k
    return k
