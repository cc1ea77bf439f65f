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
* uniform blocks of the same name must match (``blocks_es3.blocks_match``);
* every std140 block and all its members are active (``active_blocks``).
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



def active_blocks(vu: Any, fu: Any, slots: list) -> tuple[list, list]:
    """The program's ``interface.UniformBlock``s, and its uniform slots with the block
    members renamed as GL lists them (ES 3.0.6 section 2.12.6): ``member`` for a block
    without instance name, ``Block.member`` with one -- once for an instance array, whose
    elements are the blocks ``Block[i]`` -- every member present, carrying its block index
    and std140 layout."""
    from .interface import BASIC_TYPES, UniformBlock, UniformSlot

    infos: dict[str, Any] = {}
    for unit in (vu, fu):
        for info in getattr(unit, "blocks", []):
            infos.setdefault(info.name, info)
    mine = tuple(f"{n}{c}" for n in infos for c in ".[")
    out_slots = [s for s in slots if not s.base_name.startswith(mine)]
    declared = [{b.name for b in getattr(u, "blocks", [])} for u in (vu, fu)]
    blocks: list = []
    for info in infos.values():
        first = len(blocks)
        indices = []
        for m in info.members:
            gl_name = m.name if info.instance is not None else m.name[len(info.name) + 1:]
            is_array = m.name.endswith("[0]")  # (a basic-type array leaf)
            key = m.name[:-3] if is_array else m.name
            indices.append(len(out_slots))
            out_slots.append(UniformSlot(
                gl_name, key if info.array_size is None else gl_name,
                BASIC_TYPES[m.type_name][0], m.type_name, m.array_size, is_array,
                block_index=first, block_offset=m.offset, array_stride=m.array_stride,
                matrix_stride=m.matrix_stride, row_major=m.row_major))
        elements = [None] if info.array_size is None else list(range(info.array_size))
        for i in elements:
            name = info.name if i is None else f"{info.name}[{i}]"
            members = []
            for m in info.members:  # the kernels' keys: "Block.m", "Block[i].m"
                key = name + m.name[len(info.name):]
                members.append((key[:-3] if key.endswith("[0]") else key, m))
            blocks.append(UniformBlock(name, info.size, tuple(indices),
                                       info.name in declared[0], info.name in declared[1],
                                       tuple(members)))
    return blocks, out_slots
