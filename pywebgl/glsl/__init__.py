"""GLSL ES 1.00 -> NumPy compiler (see README.md in this folder for the pipeline steps).

Public entry points (the contract is ``interface.py``)::

    compile_shader(source, stage, extensions=frozenset()) -> CompiledShader
    link_program(vertex, fragment, attrib_bindings) -> LinkResult

Neither raises for any input: every problem, including internal failures, becomes a line of
the info log: ``ERROR: 0:<line>: '<token>' : <message>`` for a shader (``diagnostics.py``),
``ERROR: Linking failed: <message>`` for a program.  A stage name other than "vertex" or
"fragment" compiles as a vertex shader; compiled shaders are cached by (source, stage,
extensions), and ``clear_caches`` forgets them.
"""

from __future__ import annotations

import dataclasses
import gc
import sys

from pywebgl import limits

from .diagnostics import Sink, compile_log, internal_error, locate
from .interface import CompiledShader, LinkResult
from .link import link_program
from .tokens import Diagnostic

__all__ = [
    "compile_shader",
    "link_program",
    "clear_caches",
    "translated_source",
    "CompiledShader",
    "LinkResult",
]

_CACHE: dict[tuple, CompiledShader] = {}
_RECURSION_LIMIT = 20000


def clear_caches() -> None:
    """Forget compiled shaders and generated kernels (benchmarks measure cold compiles)."""
    from . import codegen_numpy

    _CACHE.clear()
    codegen_numpy._CACHE.clear()


def translated_source(compiled: CompiledShader | None) -> str:
    """The NumPy source the compiler generated for a compiled shader (WEBGL_debug_shaders'
    "translated source"), or "" when it did not compile."""
    code = getattr(getattr(compiled, "unit", None), "code", None)
    if compiled is None or not compiled.ok or code is None:
        return ""
    dialect = "3.00" if getattr(compiled, "version", 100) == 300 else "1.00"
    return (f"# pywebgl: GLSL ES {dialect} {compiled.stage} shader as Python over NumPy "
            f"(pywebgl/glsl/codegen_numpy.py)\n{code.source}")  # fmt: skip


def compile_shader(source: str, stage: str, extensions: frozenset[str] = frozenset(),
                   max_version: int = 100) -> CompiledShader:
    """Compile one shader (COMPILE_STATUS is ``.ok``, the info log ``.info_log``).

    ``max_version`` is the newest GLSL ES the context takes: 100 (WebGL 1) or 300 (WebGL 2,
    where ``#version 300 es`` on the first line selects GLSL ES 3.00; ``.version`` says
    which dialect compiled)."""
    if stage not in ("vertex", "fragment"):
        stage = "vertex"
    max_version = 300 if max_version == 300 else 100
    key = (source, stage, frozenset(extensions or ()), max_version)
    try:
        hit = _CACHE.get(key)
    except TypeError:
        hit = None
    if hit is not None:
        return dataclasses.replace(hit, attributes=list(hit.attributes),
                                   uniforms=list(hit.uniforms), varyings=list(hit.varyings))
    old = sys.getrecursionlimit()
    gc_was_enabled = gc.isenabled()
    gc.disable()  # the trees are acyclic-ish and big; collection passes only cost time here
    try:
        if old < _RECURSION_LIMIT:
            sys.setrecursionlimit(_RECURSION_LIMIT)
        result = _compile(source, stage, frozenset(extensions or ()), key, max_version)
    except RecursionError:
        result = CompiledShader(stage, False, compile_log([internal_error(
            1, f"shader too deeply nested (limit {limits.MAX_NESTING_DEPTH})")]))
    except MemoryError:
        result = CompiledShader(stage, False, compile_log([internal_error(1, "out of memory")]))
    except Exception as e:  # noqa: BLE001 - never leak a traceback
        result = CompiledShader(stage, False, compile_log([internal_error(
            1, f"{type(e).__name__}: {e}"[:200])]))
    finally:
        sys.setrecursionlimit(old)
        if gc_was_enabled:
            gc.enable()
    if len(_CACHE) > 1024:
        _CACHE.clear()
    if isinstance(source, str):
        _CACHE[key] = result
    return dataclasses.replace(result, attributes=list(result.attributes),
                               uniforms=list(result.uniforms), varyings=list(result.varyings))


def _compile(source: str, stage: str, extensions: frozenset[str], key: tuple,
             max_version: int = 100) -> CompiledShader:
    from .check import check
    from .codegen_numpy import generate
    from .parser import parse_tokens, preprocess

    if not isinstance(source, str):
        return CompiledShader(stage, False, compile_log([Diagnostic(
            "ERROR", 0, 0, "", "shader source is not a string")]))
    sink = Sink()
    # limits.MAX_SOURCE_BYTES, MAX_TOKENS, macros
    pp = preprocess(source, stage, extensions, max_version)
    sink.extend(pp.diagnostics)
    if sink.errors:
        locate(source, sink.diags)
        return CompiledShader(stage, False, compile_log(sink.diags), version=pp.version)
    es3 = pp.version == 300
    if es3:  # GLSL ES 3.00: the dialect's parser, checker and code generator
        from .check_es3 import CheckerES3
        from .codegen_es3 import generate_es3
        from .parser_es3 import ParserES3
    tree, diags = parse_tokens(pp.tokens, ParserES3 if es3 else None)
    sink.extend(diags)
    if tree is None or sink.errors:
        locate(source, sink.diags)
        return CompiledShader(stage, False, compile_log(sink.diags))
    sink.line_strings = tree.line_strings
    unit, checker = check(tree, stage, dict(pp.extensions), sink, extensions,
                          CheckerES3 if es3 else None)
    attrs, unis, vars_ = checker.interface_info()
    if unit is None or sink.errors:
        return CompiledShader(stage, False, compile_log(sink.diags), attrs, unis, vars_,
                              version=pp.version)
    unit.source_key = key
    # Section 4.6.1: "#pragma STDGL invariant(all)" makes every output invariant; ANGLE
    # applies it to the vertex shader's varyings (the linker compares invariance)
    invariant_all = any("".join(p.split()) == "STDGLinvariant(all)" for p in pp.pragmas)
    unit.invariant_all = stage == "vertex" and invariant_all
    if invariant_all and stage == "fragment" and pp.version == 300:
        # GLSL ES 3.00 section 4.6.1: the pragma is an error in a fragment shader
        sink.error(1, "invariant", "#pragma STDGL invariant(all) can not be used in a "
                   "fragment shader")
        return CompiledShader(stage, False, compile_log(sink.diags), attrs, unis, vars_,
                              version=pp.version)
    try:
        unit.code = generate_es3(unit) if es3 else generate(unit)
    except (SyntaxError, RecursionError, MemoryError):
        # Python's own limits (about 100 indentation levels, 20 nested loops) for the
        # generated source: report them as a resource limit of this implementation
        sink.error(unit.main.line, "", "shader too complex: control flow is nested too deeply "
                   "for this implementation")
        return CompiledShader(stage, False, compile_log(sink.diags), attrs, unis, vars_)
    return CompiledShader(stage, True, compile_log(sink.diags), attrs, unis, vars_, unit,
                          version=pp.version)
