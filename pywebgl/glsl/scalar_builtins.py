"""GLSL ES 1.00 built-ins (spec section 8) as scalar code for ``codegen_numba``.

Each function here receives the generator (for temporaries and float32 constants) and the
argument values as lists of component expressions, and returns the result's components.  The
code it writes evaluates exactly the float32 operations of ``runtime.py``, in the same order,
so that a compiled lane equals the NumPy lane bit for bit:

* ``min(x, y)`` is ``np.fmin`` plus the NaN-``y`` select of ``runtime.min_``; both together are
  ``x < y ? x : y`` (``fmin`` returns its second operand for equal zeros and NaN ``x``);
  ``max`` likewise with ``>``; ``clamp`` is ``min(max(x, lo), hi)``.
* ``dot``/``length``/``normalize`` of 2 or 3 components sum ``((0 + x0 y0) + x1 y1) + x2 y2``
  (``runtime._dot``; the squares of ``_sumsq`` start without the zero, which only changes a
  ``-0`` that a square cannot be), whatever the operands' memory layout.  With 4 components
  NumPy's ``einsum`` sums ``(p0 + p1) + (p2 + p3)`` when the operand's rows are contiguous
  and in another order when they are not (a swizzled copy is column-major), so the result
  depends on how the NumPy kernel happened to lay the value out: those reductions (and
  ``faceforward``/``reflect``/``refract``, which use them) have no scalar form here.
* Functions without an exact scalar equivalent here (the transcendental ones, whose NumPy
  loops are SIMD approximations; derivatives; texture lookups) are not in this module: the
  generator evaluates them with ``runtime.py`` itself between compiled segments.
"""

from __future__ import annotations

from typing import Any

import numpy as np

F32 = np.float32
_DEG_TO_RAD = F32(np.pi / 180.0)  # runtime._DEG_TO_RAD
_RAD_TO_DEG = F32(180.0 / np.pi)
_BELOW_ONE = F32(1.0 - 2.0**-24)  # runtime._BELOW_ONE

Comps = list[str]
_REDUCTIONS = {"length", "distance", "dot", "normalize", "faceforward", "reflect", "refract"}


def _bc(args: list[Comps]) -> list[Comps]:
    """Scalars broadcast over the widest argument (``runtime._args``)."""
    w = max(len(a) for a in args)
    return [a * w if len(a) == 1 else a for a in args]


def fmin_sel(g: Any, x: str, y: str) -> str:
    return g.tmp(f"{x} if {x} < {y} else {y}")


def fmax_sel(g: Any, x: str, y: str) -> str:
    return g.tmp(f"{x} if {x} > {y} else {y}")


def dot(g: Any, x: Comps, y: Comps) -> str:
    if len(x) == 1 and len(y) == 1:
        return g.tmp(f"{x[0]} * {y[0]}")
    x, y = _bc([x, y])
    p = [g.tmp(f"{a} * {b}") for a, b in zip(x, y, strict=True)]
    s = g.tmp(f"{g.cf(0.0)} + {p[0]}")
    for q in p[1:]:
        s = g.tmp(f"{s} + {q}")
    return s


def sumsq(g: Any, x: Comps) -> str:
    p = [g.tmp(f"{a} * {a}") for a in x]
    s = p[0]
    for q in p[1:]:
        s = g.tmp(f"{s} + {q}")
    return s


def length(g: Any, x: Comps) -> str:
    if len(x) == 1:
        return g.tmp(f"abs({x[0]})")
    return g.tmp(f"np.sqrt({sumsq(g, x)})")


def normalize(g: Any, x: Comps) -> Comps:
    if len(x) == 1:
        return [g.tmp(f"{x[0]} / abs({x[0]})")]
    inv = g.tmp(f"{g.cf(1.0)} / np.sqrt({sumsq(g, x)})")
    return [g.tmp(f"{a} * {inv}") for a in x]


def _each(g: Any, args: list[Comps], fmt: str) -> Comps:
    cols = _bc(args)
    return [g.tmp(fmt.format(*parts)) for parts in zip(*cols, strict=True)]


def emit(g: Any, name: str, args: list[Comps]) -> Comps | None:
    """The components of built-in ``name`` (``BuiltinSignature.runtime``), or None when this
    module has no exact scalar form for it."""
    if name in _REDUCTIONS and max(len(a) for a in args) > 3:
        return None  # einsum's order depends on the operand layout (module docstring)
    one, zero = g.cf(1.0), g.cf(0.0)
    if name == "radians":
        return _each(g, args, "{0} * " + g.cf(_DEG_TO_RAD))
    if name == "degrees":
        return _each(g, args, "{0} * " + g.cf(_RAD_TO_DEG))
    if name == "sqrt":
        return _each(g, args, "np.sqrt({0})")
    if name == "inversesqrt":
        return _each(g, args, one + " / np.sqrt({0})")
    if name == "abs_":
        return _each(g, args, "abs({0})")
    if name == "sign":
        return _each(g, args, f"{one} if {{0}} > {zero} else ({g.cf(-1.0)} if {{0}} < {zero} "
                     f"else {zero})")
    if name == "floor":
        return _each(g, args, "np.floor({0})")
    if name == "ceil":
        return _each(g, args, "np.ceil({0})")
    if name == "fract":
        r = _each(g, args, "{0} - np.floor({0})")
        b = g.cf(_BELOW_ONE)
        return [fmin_sel(g, c, b) for c in r]
    if name == "mod":
        return _each(g, args, "{0} - {1} * np.floor({0} / {1})")
    if name == "min_":
        return [fmin_sel(g, a, b) for a, b in zip(*_bc(args), strict=True)]
    if name == "max_":
        return [fmax_sel(g, a, b) for a, b in zip(*_bc(args), strict=True)]
    if name == "clamp":
        x, lo, hi = _bc(args)
        return [fmin_sel(g, fmax_sel(g, a, b), c) for a, b, c in zip(x, lo, hi, strict=True)]
    if name == "mix":
        return _each(g, args, "{0} * (" + one + " - {2}) + {1} * {2}")
    if name == "step":
        return _each(g, args, f"{one} if {{1}} >= {{0}} else {zero}")
    if name == "smoothstep":
        out = []
        for e0, e1, x in zip(*_bc(args), strict=True):
            t = g.tmp(f"({x} - {e0}) / ({e1} - {e0})")
            t = g.tmp(f"{t} if {t} > {zero} else {zero}")  # np.fmax(t, 0)
            t = g.tmp(f"{t} if {t} < {one} else {one}")  # np.fmin(t, 1)
            out.append(g.tmp(f"(({g.cf(3.0)} - {t} * {g.cf(2.0)}) * {t}) * {t}"))
        return out
    if name == "length":
        return [length(g, args[0])]
    if name == "distance":
        d = _each(g, args, "{0} - {1}")
        return [length(g, d)]
    if name == "dot":
        return [dot(g, args[0], args[1])]
    if name == "cross":
        (x0, x1, x2), (y0, y1, y2) = args
        return [g.tmp(f"{x1} * {y2} - {x2} * {y1}"), g.tmp(f"{x2} * {y0} - {x0} * {y2}"),
                g.tmp(f"{x0} * {y1} - {x1} * {y0}")]
    if name == "normalize":
        return normalize(g, args[0])
    if name == "faceforward":
        n, i, nref = args
        d = dot(g, nref, i)
        s = g.tmp(f"{one} if {d} < {zero} else {g.cf(-1.0)}")
        return [g.tmp(f"{c} * {s}") for c in n]
    if name == "reflect":
        i, n = _bc(args)
        d = g.tmp(f"{dot(g, n, i)} * {g.cf(2.0)}")
        return [g.tmp(f"{a} - {d} * {b}") for a, b in zip(i, n, strict=True)]
    if name == "refract":
        i, n = _bc(args[:2])
        eta = args[2][0]
        d = dot(g, n, i)
        k = g.tmp(f"{one} - {eta} * {eta} * ({one} - {d} * {d})")
        kk = g.tmp(f"{k} if {k} > {zero} else {zero}")  # np.fmax(k, 0)
        c = g.tmp(f"{eta} * {d} + np.sqrt({kk})")
        return [g.tmp(f"{zero} if {k} < {zero} else {eta} * {a} - {c} * {b}")
                for a, b in zip(i, n, strict=True)]
    if name == "matrixCompMult":
        return _each(g, args, "{0} * {1}")
    rel = {"lessThan": "<", "lessThanEqual": "<=", "greaterThan": ">",
           "greaterThanEqual": ">=", "equal": "==", "notEqual": "!="}
    if name in rel:
        return _each(g, args, "{0} " + rel[name] + " {1}")
    if name == "any_":
        return [g.tmp(" or ".join(args[0]))]
    if name == "all_":
        return [g.tmp(" and ".join(args[0]))]
    if name == "not_":
        return _each(g, args, "not {0}")
    return None
