"""GLSL ES 3.00 uniform blocks (The OpenGL ES Shading Language 3.00.6 section 4.3.7) and their
std140 layout (OpenGL ES 3.0.6 section 2.12.6.4), the reflection the API layer needs for
uniform buffer objects.

``uniform Name { members } inst;`` declares a uniform ``inst`` of a struct type whose fields
are the members; without an instance name every member is a global uniform of its own.
Either way the kernels read each member's value from the ``uniforms`` mapping under its GL
name, ``Name.member`` (``Name[i].member`` for element i of an instance array), which the API
layer decodes from the bound buffer with the offsets below.  ``shared`` and ``packed``
layouts are errors in WebGL 2.0 (section 5.17), so every block is std140.

``BlockInfo``: ``size`` (UNIFORM_BLOCK_DATA_SIZE) and one ``BlockMember`` per basic-type leaf
(struct members flattened to ``Name.s.f``, ``Name.a[0]``), with ``offset``, ``array_stride``,
``matrix_stride`` (0 where not applicable, as glGetActiveUniformsiv reports) and
``row_major``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from . import ast
from .types import StructDef, Type

LAYOUT_WORDS = ("shared", "packed", "std140", "row_major", "column_major")


@dataclass(frozen=True)
class BlockMember:
    name: str  # GL name: "Block.member", "Block.s.f", "Block.arr[0]"
    type_name: str
    array_size: int  # 1 for non-arrays
    offset: int
    array_stride: int
    matrix_stride: int
    row_major: bool
    precision: str | None = None


@dataclass
class BlockInfo:
    name: str
    instance: str | None
    array_size: int | None
    layout: str  # "std140" | "shared" | "packed"
    size: int
    members: list[BlockMember] = field(default_factory=list)
    row_major: bool = False  # the block's own matrix layout qualifier (must match too)


def _round(x: int, a: int) -> int:
    return (x + a - 1) // a * a


def std140(t: Type, row_major: bool) -> tuple[int, int]:
    """(base alignment, size) in bytes of a type under std140 rules 1-10."""
    if t.array is not None:
        align, size = std140(t.element(), row_major)
        stride = _round(size, 16)
        return max(_round(align, 16), 16), stride * t.array
    if t.struct is not None:
        offset, align = 0, 16
        for _, ft in t.struct.fields:
            a, s = std140(ft, row_major)
            offset = _round(offset, a) + s
            align = max(align, a)
        return _round(align, 16), _round(offset, 16)
    if t.is_matrix:  # rules 5/7: an array of C column (R row) vectors, stride 16
        return 16, 16 * (t.rows if row_major else t.size)
    n = t.size
    return (4 if n == 1 else 8 if n == 2 else 16), 4 * n


def layout_members(prefix: str, t: Type, base: int, row_major: bool, precision: str | None,
                   out: list[BlockMember]) -> None:
    """Append the leaves of member ``prefix`` of type ``t`` placed at ``base``."""
    if t.struct is not None:
        elems = range(t.array) if t.array is not None else [None]
        _, esize = std140(t.element(), row_major)
        for i in elems:
            name = prefix if i is None else f"{prefix}[{i}]"
            start = base + (0 if i is None else i * _round(esize, 16))
            offset = start
            for fname, ft in t.struct.fields:
                a, s = std140(ft, row_major)
                offset = _round(offset, a)
                prec = t.struct.precisions.get(fname)
                layout_members(f"{name}.{fname}", ft, offset, row_major, prec, out)
                offset += s
        return
    e = t.element()
    _, esize = std140(e, row_major)
    stride = _round(esize, 16) if t.array is not None else 0
    name = f"{prefix}[0]" if t.array is not None else prefix
    out.append(BlockMember(name, e.name, t.array or 1, base, stride,
                           16 if e.is_matrix else 0, row_major and e.is_matrix, precision))


def declare_block(checker: Any, d: ast.InterfaceBlock) -> None:
    """Check a block declaration and declare its names (``check_es3.CheckerES3``)."""
    from .check import Symbol

    c = checker
    if d.qualifier != "uniform":
        c.err(d.line, d.qualifier, f"'{d.qualifier}' interface blocks are not allowed in GLSL "
              "ES 3.00 (only uniform blocks)")
        return
    layout = {**getattr(c, "block_defaults", {}), **(d.layout or {})}
    for key, value in layout.items():
        if key not in LAYOUT_WORDS or value is not None:
            c.err(d.line, key, "invalid layout qualifier for a uniform block")
            return
    kind = next((w for w in ("std140", "shared", "packed") if w in (d.layout or {})), None) \
        or next((w for w in ("std140", "shared", "packed") if w in layout), "std140")
    if kind != "std140":
        # WebGL 2.0 section 5.17 ("Uniform Buffer Layout"): packed and shared are errors;
        # blocks default to std140
        c.err(d.line, kind, f"layout '{kind}' is not allowed in WebGL 2.0 (use std140)")
        return
    block_major = "row_major" in layout and "column_major" not in (d.layout or {})
    c.check_name(d.block_name, d.line)
    seen_blocks = c.__dict__.setdefault("block_names", set())
    if d.block_name in seen_blocks:
        c.err(d.line, d.block_name, "redefinition of a uniform block")
        return
    seen_blocks.add(d.block_name)
    sd = StructDef(d.block_name, [], d.line)
    majors: dict[str, bool] = {}
    for m in d.members:
        t = c.resolve_type(m.type_spec)
        if t is None:
            return
        if m.qualifier not in (None, "uniform") or any(w not in ("layout", "uniform")
                                                       for w in m.qualifier_words):
            c.err(m.line, m.qualifier_words[0], "invalid qualifier on a uniform block member")
            return
        if t.contains_sampler():
            c.err(m.line, m.type_spec.name, "samplers are not allowed in uniform blocks")
            return
        if t.is_void:
            c.err(m.line, "void", "illegal use of type 'void'")
            return
        major = block_major
        for key, value in (m.layout or {}).items():
            if key not in ("row_major", "column_major") or value is not None:
                c.err(m.line, key, "invalid layout qualifier for a uniform block member")
                return
            major = key == "row_major"
        c.need_precision(t, m.type_spec, m.line)
        prec = c.precision_of(t, m.type_spec)
        size_e = m.type_spec.array_size
        for decl in m.declarators:
            c.check_name(decl.name, decl.line)
            mt = t
            size = None
            if size_e is not None or decl.array_size is not None:
                size = c.array_size(decl.array_size if decl.array_size is not None else
                                    size_e, decl.line)
                if size is None:
                    return
                mt = t.with_array(size)
            if decl.init is not None:
                c.err(decl.line, decl.name, "uniform block members cannot be initialized")
                return
            if sd.field_type(decl.name) is not None:
                c.err(decl.line, decl.name, "duplicate member name in a uniform block")
                return
            sd.fields.append((decl.name, mt))
            sd.precisions[decl.name] = prec
            majors[decl.name] = major
    info = BlockInfo(d.block_name, d.instance, None, kind, 0, row_major=block_major)
    offset = 0
    for fname, ft in sd.fields:
        a, s = std140(ft, majors[fname])
        offset = _round(offset, a)
        layout_members(f"{d.block_name}.{fname}", ft, offset, majors[fname],
                       sd.precisions.get(fname), info.members)
        offset += s
    info.size = _round(offset, 16)
    d.resolved = info
    c.__dict__.setdefault("blocks", []).append(info)
    if d.instance is not None:
        n = None
        if d.array_size is not None:
            n = c.array_size(d.array_size, d.line)
            if n is None:
                return
        info.array_size = n
        c.check_name(d.instance, d.line)
        sym = Symbol(d.instance, Type(d.block_name, sd, n), "uniform", d.line, None,
                     uid=c.new_uid(d.instance), is_global=True, uniform_key=d.block_name)
        if c.declare(d.instance, sym, d.line):
            c.global_decls.append((sym, None))
            c.interface.append(sym)
        return
    for fname, ft in sd.fields:
        sym = Symbol(fname, ft, "uniform", d.line, sd.precisions.get(fname),
                     uid=c.new_uid(fname), is_global=True,
                     uniform_key=f"{d.block_name}.{fname}")
        if c.declare(fname, sym, d.line):
            c.global_decls.append((sym, None))
            c.interface.append(sym)


def blocks_match(a: BlockInfo, b: BlockInfo) -> bool:
    """Section 4.3.7: blocks of one name in both shaders have the same members (names, types,
    precisions, order), layout qualifiers and array size; instance names may differ."""
    return (a.layout == b.layout and a.array_size == b.array_size and a.size == b.size
            and a.members == b.members and a.row_major == b.row_major)
