"""GL enum names for reports (WebGL 1.0 IDL values)."""

from __future__ import annotations

__all__ = ["blend_equation", "blend_factor", "func", "mode", "stencil_op"]

_MODES = {
    0: "POINTS", 1: "LINES", 2: "LINE_LOOP", 3: "LINE_STRIP", 4: "TRIANGLES",
    5: "TRIANGLE_STRIP", 6: "TRIANGLE_FAN",
}  # fmt: skip
_FUNCS = {
    0x0200: "NEVER", 0x0201: "LESS", 0x0202: "EQUAL", 0x0203: "LEQUAL", 0x0204: "GREATER",
    0x0205: "NOTEQUAL", 0x0206: "GEQUAL", 0x0207: "ALWAYS",
}  # fmt: skip
_FACTORS = {
    0: "ZERO", 1: "ONE", 0x0300: "SRC_COLOR", 0x0301: "ONE_MINUS_SRC_COLOR",
    0x0302: "SRC_ALPHA", 0x0303: "ONE_MINUS_SRC_ALPHA", 0x0304: "DST_ALPHA",
    0x0305: "ONE_MINUS_DST_ALPHA", 0x0306: "DST_COLOR", 0x0307: "ONE_MINUS_DST_COLOR",
    0x0308: "SRC_ALPHA_SATURATE", 0x8001: "CONSTANT_COLOR", 0x8002: "ONE_MINUS_CONSTANT_COLOR",
    0x8003: "CONSTANT_ALPHA", 0x8004: "ONE_MINUS_CONSTANT_ALPHA",
}  # fmt: skip
_EQUATIONS = {
    0x8006: "FUNC_ADD", 0x800A: "FUNC_SUBTRACT", 0x800B: "FUNC_REVERSE_SUBTRACT",
    0x8007: "MIN_EXT", 0x8008: "MAX_EXT",  # EXT_blend_minmax
}  # fmt: skip
_STENCIL_OPS = {
    0: "ZERO", 0x1E00: "KEEP", 0x1E01: "REPLACE", 0x1E02: "INCR", 0x1E03: "DECR",
    0x150A: "INVERT", 0x8507: "INCR_WRAP", 0x8508: "DECR_WRAP",
}  # fmt: skip


def _name(table: dict[int, str], value: int) -> str:
    return table.get(int(value), f"0x{int(value):04X}")


def mode(value: int) -> str:
    return _name(_MODES, value)


def func(value: int) -> str:
    return _name(_FUNCS, value)


def blend_factor(value: int) -> str:
    return _name(_FACTORS, value)


def blend_equation(value: int) -> str:
    return _name(_EQUATIONS, value)


def stencil_op(value: int) -> str:
    return _name(_STENCIL_OPS, value)
