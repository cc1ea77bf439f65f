"""Constant folding (GLSL ES 1.00 section 5.10 constant expressions; 4.3.3 const variables).

A constant's value is stored exactly as the kernels store values (lane axis of length 1:
``float`` -> float32 ``(1,)``, ``vec3`` -> ``(1, 3)``, ``mat2`` -> ``(1, 2, 2)``, structs as
dicts), so a folded expression drops into generated code unchanged.  Folding evaluates the
code generator's own translation of the expression (operators, constructors, swizzles,
indexing and the built-in functions of ``runtime``), so folded and run-time results agree
bit for bit.  Any failure simply leaves the expression non-constant.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import ast

_NS: dict[str, Any] | None = None


def _namespace() -> dict[str, Any]:
    global _NS
    if _NS is None:
        from .codegen_es3 import helpers_es3
        from .codegen_numpy import _helpers

        _NS = {**_helpers(), **helpers_es3()}
    return _NS


def fold(e: ast.Expr) -> Any:
    """The value of ``e`` (whose operands are already folded), or None."""
    from .codegen_es3 import EmitterES3
    from .codegen_numpy import ConstPool

    try:
        pool = ConstPool()
        em = EmitterES3(pool)  # (a superset of the 1.00 Emitter: same code for 1.00 trees)
        em.ind = 0
        src = em.ex(e)
        ns = dict(_namespace())
        ns.update(pool.values)
        with np.errstate(all="ignore"):
            if em.lines:
                exec("\n".join(em.lines), ns)  # noqa: S102 - our own generated source
            v = eval(src, ns)  # noqa: S307 - our own generated source
    except Exception:  # noqa: BLE001 - not foldable means not constant
        return None
    return _normalise(v, e.type)


def _normalise(v: Any, t: Any) -> Any:
    if isinstance(v, dict):
        return v
    if not isinstance(v, np.ndarray):
        v = np.asarray(v)
    if t is None or t.struct is not None or t.is_sampler:
        return None
    kind = t.kind
    dt = {"float": np.float32, "int": np.int32, "uint": np.uint32, "bool": np.bool_}[kind]
    if v.dtype != dt:
        v = v.astype(dt)
    if v.ndim == 0:
        v = v.reshape(1)
    if v.shape[0] != 1:
        return None
    return v
