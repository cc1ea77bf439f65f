"""The linker's GLSL ES 3.00 rules (The OpenGL ES Shading Language 3.00.6 sections 4.3.4,
4.3.9, 4.6.1, 10 and OpenGL ES 3.0 section 2.12), applied by ``link._link`` when either
shader is 3.00:

* both shaders must be the same version (WebGL 2.0 section 4.3: a 1.00 and a 3.00 shader
  do not link);
* a fragment input needs a vertex output of the same name and type, and the same
  interpolation (``flat`` on both or neither, section 4.3.9); invariance need not match
  (4.6.1: only the output's qualifier counts, unlike 1.00);
* ``layout(location = N)`` of a vertex input takes precedence over ``bindAttribLocation``
  (ES 3.0 section 2.12.5);
* uniform blocks of the same name must match (``blocks_es3.blocks_match``).
"""

from __future__ import annotations

from typing import Any


def version_errors(vu: Any, fu: Any) -> list[str]:
    va, fa = getattr(vu, "version", 100), getattr(fu, "version", 100)
    if va != fa:
        return [f"the vertex shader is GLSL ES {_name(va)} and the fragment shader GLSL ES "
                f"{_name(fa)}: both shaders must use the same version"]
    return []


def _name(v: int) -> str:
    return "3.00" if v == 300 else "1.00"


def varying_errors(vs_sym: Any, fs_sym: Any) -> list[str]:
    if vs_sym.interpolation != fs_sym.interpolation:
        return [f"Interpolation qualifiers of varying '{fs_sym.name}' differ between vertex "
                f"('{vs_sym.interpolation}') and fragment ('{fs_sym.interpolation}') shaders"]
    return []


def attribute_bindings(vu: Any, bindings: dict[str, int]) -> dict[str, int]:
    out = dict(bindings)
    for s, _ in vu.globals:
        if s.storage == "attribute" and s.location is not None:
            out[s.name] = s.location
    return out


def block_errors(vu: Any, fu: Any) -> list[str]:
    from .blocks_es3 import blocks_match

    errors: list[str] = []
    theirs = {b.name: b for b in getattr(fu, "blocks", [])}
    for b in getattr(vu, "blocks", []):
        other = theirs.get(b.name)
        if other is not None and not blocks_match(b, other):
            errors.append(f"uniform block '{b.name}' differs between the vertex and fragment "
                          "shaders (members, types, precisions, layout)")
    return errors
