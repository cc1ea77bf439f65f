"""Helpers for the GLSL ES 3.00 tests: compile in a WebGL 2 context, run kernels."""

from __future__ import annotations

import numpy as np

from pywebgl.glsl import compile_shader, link_program

F32 = np.float32
HEAD = "#version 300 es\n"
FS_HEAD = HEAD + "precision highp float;\n"


def compile3(src: str, stage: str = "vertex"):
    return compile_shader(src, stage, max_version=300)


def ok3(src: str, stage: str = "vertex"):
    cs = compile3(src, stage)
    assert cs.ok, cs.info_log
    assert cs.version == 300
    return cs


def errors3(src: str, stage: str = "vertex") -> str:
    cs = compile3(src, stage)
    assert not cs.ok, "expected a compile error"
    assert cs.info_log.strip().endswith("No code generated."), cs.info_log
    return cs.info_log


def vs3(decls: str, body: str, rtype: str, n: int = 1, attrs: dict | None = None,
        uniforms: dict | None = None, builtins: dict | None = None) -> np.ndarray:
    """Run a 3.00 vertex shader whose ``body`` assigns ``r`` (a flat ``out`` for integer
    types) and return r's lane values (integers with their own dtype)."""
    flat = "flat " if rtype.lstrip("u").startswith(("int", "ivec", "uint", "uvec")) or \
        rtype.startswith(("uint", "uvec")) else ""
    src = (f"{HEAD}{decls}\n{flat}out {rtype} r;\nvoid main() {{\n{body}\n"
           "gl_Position = vec4(0.0);\n}\n")
    cs = ok3(src)
    with np.errstate(all="ignore"):
        out = cs.unit.code.fn(n, attrs or {}, uniforms or {}, {}, {}, builtins or {}, False)
    r = out["varyings"]["r"]
    sym = next(s for s, _ in cs.unit.globals if s.name == "r")
    if sym.type.kind != "float":  # integer varyings travel as their bits
        r = np.ascontiguousarray(r).view({"int": np.int32, "uint": np.uint32,
                                          "bool": np.int32}[sym.type.kind])
    return np.broadcast_to(r, (n,) + r.shape[1:])


def fs3(src: str, m: int = 1, varyings: dict | None = None, uniforms: dict | None = None,
        samplers: dict | None = None):
    """Run a 3.00 fragment shader's kernel; returns the kernel's result dict."""
    cs = ok3(src, "fragment")
    B = {"gl_FragCoord": np.zeros((m, 4), F32), "gl_FrontFacing": np.ones(m, bool),
         "gl_PointCoord": np.zeros((1, 2), F32)}
    with np.errstate(all="ignore"):
        return cs.unit.code.fn(m, {}, uniforms or {}, samplers or {}, varyings or {}, B, False)


def link3(vs: str, fs: str, bindings: dict | None = None):
    return link_program(compile3(vs), compile3(fs, "fragment"), bindings or {})
