"""``pywebgl info``: what a real context reports (strings, limits, extensions)."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.webgl import enums as E

_STRINGS = ("VENDOR", "RENDERER", "VERSION", "SHADING_LANGUAGE_VERSION")
_LIMITS = (
    "MAX_VERTEX_ATTRIBS",
    "MAX_VERTEX_UNIFORM_VECTORS",
    "MAX_FRAGMENT_UNIFORM_VECTORS",
    "MAX_VARYING_VECTORS",
    "MAX_VERTEX_TEXTURE_IMAGE_UNITS",
    "MAX_TEXTURE_IMAGE_UNITS",
    "MAX_COMBINED_TEXTURE_IMAGE_UNITS",
    "MAX_TEXTURE_SIZE",
    "MAX_CUBE_MAP_TEXTURE_SIZE",
    "MAX_RENDERBUFFER_SIZE",
    "MAX_VIEWPORT_DIMS",
    "ALIASED_POINT_SIZE_RANGE",
    "ALIASED_LINE_WIDTH_RANGE",
    "SUBPIXEL_BITS",
    "RED_BITS",
    "GREEN_BITS",
    "BLUE_BITS",
    "ALPHA_BITS",
    "DEPTH_BITS",
    "STENCIL_BITS",
)


def implementation_limits() -> list[tuple[str, float]]:
    """pywebgl's own safety limits (README "Limits and bad input"): what bad input hits."""
    from pywebgl.glsl import check, parser, preprocess, watchdog

    return [
        ("MAX_DRAW_COUNT (vertices per draw)", limits.MAX_DRAW_COUNT),
        ("MAX_RESOURCE_BYTES (storage per context)", limits.MAX_RESOURCE_BYTES),
        ("MAX_SOURCE_BYTES (shader source)", limits.MAX_SOURCE_BYTES),
        ("MAX_TOKENS (per shader)", limits.MAX_TOKENS),
        ("nesting depth (parentheses, blocks, calls)", parser.PARSER_NESTING_LIMIT),
        ("operator chain length", parser.MAX_TREE_DEPTH),
        ("#if expression nesting", preprocess.MAX_EXPR_DEPTH),
        ("MAX_MACRO_EXPANSION_TOKENS", limits.MAX_MACRO_EXPANSION_TOKENS),
        ("MAX_MACRO_DEPTH (nested macro arguments)", limits.MAX_MACRO_DEPTH),
        ("MAX_IDENTIFIER_LENGTH", limits.MAX_IDENTIFIER_LENGTH),
        ("static call depth", check.MAX_CALL_STACK_DEPTH),
        ("private variable bytes (must stay below)", check.MAX_PRIVATE_VARIABLE_BYTES),
        ("shading seconds per draw (PYWEBGL_DRAW_TIMEOUT)", watchdog.draw_timeout()),
    ]


def _fmt(value: Any) -> str:
    if isinstance(value, np.ndarray):
        return ", ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in value.tolist())
    return str(value)


# the limits a WebGL 2 context adds (``pywebgl info --webgl2``)
_WEBGL2_LIMITS = (
    "MAX_3D_TEXTURE_SIZE",
    "MAX_ARRAY_TEXTURE_LAYERS",
    "MAX_DRAW_BUFFERS",
    "MAX_COLOR_ATTACHMENTS",
    "MAX_SAMPLES",
    "MAX_ELEMENT_INDEX",
    "MAX_ELEMENTS_VERTICES",
    "MAX_ELEMENTS_INDICES",
    "MAX_TEXTURE_LOD_BIAS",
    "MIN_PROGRAM_TEXEL_OFFSET",
    "MAX_PROGRAM_TEXEL_OFFSET",
    "MAX_VERTEX_UNIFORM_COMPONENTS",
    "MAX_FRAGMENT_UNIFORM_COMPONENTS",
    "MAX_VARYING_COMPONENTS",
    "MAX_VERTEX_OUTPUT_COMPONENTS",
    "MAX_FRAGMENT_INPUT_COMPONENTS",
    "MAX_VERTEX_UNIFORM_BLOCKS",
    "MAX_FRAGMENT_UNIFORM_BLOCKS",
    "MAX_COMBINED_UNIFORM_BLOCKS",
    "MAX_UNIFORM_BUFFER_BINDINGS",
    "MAX_UNIFORM_BLOCK_SIZE",
    "UNIFORM_BUFFER_OFFSET_ALIGNMENT",
    "MAX_COMBINED_VERTEX_UNIFORM_COMPONENTS",
    "MAX_COMBINED_FRAGMENT_UNIFORM_COMPONENTS",
    "MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS",
    "MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS",
    "MAX_TRANSFORM_FEEDBACK_SEPARATE_COMPONENTS",
    "MAX_SERVER_WAIT_TIMEOUT",
    "MAX_CLIENT_WAIT_TIMEOUT_WEBGL",
)


def report(webgl2: bool = False) -> str:
    """The text ``pywebgl info`` prints, queried from a freshly created context (a WebGL 2
    one with ``webgl2``: its strings, the limits it adds and its extension list)."""
    from pywebgl.webgl.canvas import Canvas

    gl = Canvas(1, 1).getContext("webgl2" if webgl2 else "webgl")
    assert gl is not None
    lines = [f"{name}: {gl.getParameter(getattr(E, name))}" for name in _STRINGS]
    lines.append(f"renderer backend: {type(gl.renderer).__name__}")
    lines.append(f"rasterizer path: {rasterizer_path()}")
    from pywebgl.glsl.backend import describe as shader_backend

    lines.append(f"shader back end: {shader_backend()}")
    lines.append("limits:")
    width = max(len(n) for n in _LIMITS)
    lines.extend(f"  {n:<{width}}  {_fmt(gl.getParameter(getattr(E, n)))}" for n in _LIMITS)
    if webgl2:
        lines.append("limits WebGL 2 adds:")
        width = max(len(n) for n in _WEBGL2_LIMITS)
        lines.extend(f"  {n:<{width}}  {_fmt(gl.getParameter(getattr(gl, n)))}"
                     for n in _WEBGL2_LIMITS)
    lines.append("implementation limits (pywebgl):")
    own = implementation_limits()
    width = max(len(n) for n, _ in own)
    lines.extend(f"  {n:<{width}}  {v}" for n, v in own)
    names = gl.getSupportedExtensions()
    lines.append(f"extensions ({len(names)}):")
    lines.extend(f"  {ext}" for ext in names)
    added = extension_parameters(gl)
    if added:
        lines.append("limits and parameters the extensions add:")
        width = max(len(n) for n, _ in added)
        lines.extend(f"  {n:<{width}}  {_fmt(v)}" for n, v in added)
    return "\n".join(lines)


# Constants of an extension that name a getParameter limit or string (by prefix); anything the
# extension object carries with that prefix is queried, so the report follows what has landed
_PARAMETER_PREFIXES = ("MAX_", "UNMASKED_")
# Queries that are not limits by name but describe what an extension offers
_EXTRA = {
    "EXT_disjoint_timer_query": ("GPU_DISJOINT_EXT",),
}


def extension_parameters(gl: Any) -> list[tuple[str, Any]]:
    """``(EXTENSION.PNAME, value)`` for every limit/parameter an offered extension adds, read
    at run time through ``getExtension`` + ``getParameter`` (pnames the context rejects are
    left out), plus the timer query counter bits and ASTC profiles, and the compressed formats
    once every extension is enabled."""
    out: list[tuple[str, Any]] = []
    for name in gl.getSupportedExtensions():
        if name.startswith("STACKGL_"):
            continue
        ext = gl.getExtension(name)
        if ext is None:
            continue
        pnames = [a for a in dir(type(ext)) if a.startswith(_PARAMETER_PREFIXES)]
        pnames += [a for a in _EXTRA.get(name, ()) if hasattr(ext, a)]
        for pname in pnames:
            value = getattr(ext, pname)
            if not isinstance(value, int):
                continue
            result = gl.getParameter(value)
            if gl.getError() == E.NO_ERROR:
                out.append((f"{name}.{pname}", result))
        if name == "EXT_disjoint_timer_query":
            for target in ("TIME_ELAPSED_EXT", "TIMESTAMP_EXT"):
                bits = ext.getQueryEXT(getattr(ext, target), ext.QUERY_COUNTER_BITS_EXT)
                out.append((f"{name}.QUERY_COUNTER_BITS_EXT ({target})", bits))
        profiles = getattr(ext, "getSupportedProfiles", None)
        if callable(profiles):
            out.append((f"{name}.getSupportedProfiles()", ", ".join(profiles() or [])))
    formats = gl.getParameter(E.COMPRESSED_TEXTURE_FORMATS)
    if formats is not None and len(formats):
        out.append(("COMPRESSED_TEXTURE_FORMATS (all enabled)", f"{len(formats)} formats"))
    gl.getError()
    return out


def rasterizer_path() -> str:
    """Which rasterizer loops run (``pipeline/compiled.py``) and how to get the other path."""
    import importlib.util
    import os

    from pywebgl.pipeline import compiled

    if compiled.available():
        import numba

        return (f"compiled kernels (Numba {numba.__version__}); "
                "PYWEBGL_COMPILED=0 selects the NumPy path")  # fmt: skip
    if os.environ.get("PYWEBGL_COMPILED", "1").strip().lower() in ("0", "false", "no", "off"):
        return "NumPy (compiled kernels turned off by PYWEBGL_COMPILED)"
    try:
        installed = importlib.util.find_spec("numba") is not None
    except (ImportError, ValueError):  # ValueError: a module blocked as sys.modules[...] = None
        installed = False
    if not installed:
        return ("NumPy (for the compiled kernels, 1.3-2x faster: "
                "pip install 'pywebgl[fast]')")  # fmt: skip
    return "NumPy (Numba is installed but could not compile the kernels on this machine)"


def _run(args: argparse.Namespace) -> int:
    print(report(webgl2=getattr(args, "webgl2", False)))
    return 0


def add_parser(subparsers: Any) -> None:
    """Register ``info`` on the CLI's subparsers."""
    p = subparsers.add_parser("info", help="print the WebGL context's strings, limits, extensions")
    p.add_argument("--webgl2", action="store_true",
                   help="report a WebGL 2 context (getContext('webgl2')) instead")
    p.set_defaults(func=_run)
