"""Linker: joins a vertex and a fragment ``CompiledShader`` into a ``LinkResult``.

Checks (OpenGL ES 2.0.25 section 2.10.3-2.10.4, GLSL ES 1.00 section 4.3.5 / 10 / Appendix A.7,
WebGL 1.0 sections 6.x):

1. both shaders compiled, one of each stage;
2. every varying the fragment shader statically uses is declared by the vertex shader with the
   same type and array size (precision may differ; ``invariant`` must match);
3. uniforms declared in both shaders have the same type (struct members recursively) and, as
   WebGL requires, the same precision -- checked, as ANGLE does, only for uniforms both
   shaders statically use, and not for bool or sampler uniforms;
4. active attributes get locations: ``bindAttribLocation`` bindings first, the rest in
   declaration order into the lowest free run of locations (a matC takes C consecutive
   locations); locations beyond ``MAX_VERTEX_ATTRIBS`` and two active attributes sharing a
   location (aliasing: the WebGL 1.0 spec's "Attribute Aliasing" section makes that a link
   failure) fail;
5. ``MAX_VARYING_VECTORS`` and ``MAX_VERTEX/FRAGMENT_UNIFORM_VECTORS`` are checked with the
   packing algorithm of GLSL ES 1.00 Appendix A.7 (as ANGLE's VariablePacker does; a mat2
   counts as two 4-column rows); the samplers each shader uses against its texture-unit limit
   and, counting a sampler both shaders use once, against ``MAX_COMBINED_TEXTURE_IMAGE_UNITS``.

``gl_Position`` need not be written (ES 2.0 only says the result is undefined; browsers link
such programs), so no check is made.

Reflection: active uniforms are the statically used ones of either shader, flattened per
``UniformSlot`` (``light.color``, ``lights[1].pos``, ``weights[0]``), vertex shader first, in
declaration order; active attributes are the statically used ones of the vertex shader, in
declaration order.

The returned ``Executable`` (``ProgramExecutable``) adapts the per-stage kernels of
``codegen_numpy`` to the ``interface.Executable`` calls: it builds the attribute values from
locations (a disabled or missing location reads (0, 0, 0, 1)), unpacks/packs varyings with
the ``VaryingSlot`` layout, and returns lane arrays the caller may keep: outputs that are
views of an input are copied, a uniform (lane-1) colour becomes a read-only broadcast view,
no ``discard`` gives a shared read-only all-kept mask.  ``uniforms["gl_DepthRange"]``
(float32 ``(3,)`` near, far, far-near) feeds the ``gl_DepthRange`` built-in; when absent
(0, 1, 1) is used.  Neither the API layer nor the pipeline passes it yet, so a shader
reads (0, 1, 1) whatever ``depthRange`` is set to (a known gap).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl import limits

from . import link_es3
from .backend import choose as choose_backend
from .diagnostics import link_log
from .interface import (
    BASIC_TYPES,
    ActiveAttribute,
    CompiledShader,
    FragmentOutput,
    LinkResult,
    Sampler,
    UniformSlot,
    VaryingSlot,
    VertexOutput,
)
from .types import Type

F32 = np.float32

# ----------------------------------------------------------------- Appendix A.7 packing --

# (columns per row, rows per element) of each basic type; sort order mat4, mat2, vec4, mat3,
# vec3, vec2, float (scalars of int/bool/sampler count as float for uniforms)
_PACK = {
    "mat4": (4, 4, 0), "mat2": (4, 2, 1), "vec4": (4, 1, 2), "ivec4": (4, 1, 2),
    "bvec4": (4, 1, 2), "mat3": (3, 3, 3), "vec3": (3, 1, 4), "ivec3": (3, 1, 4),
    "bvec3": (3, 1, 4), "vec2": (2, 1, 5), "ivec2": (2, 1, 5), "bvec2": (2, 1, 5),
    "float": (1, 1, 6), "int": (1, 1, 6), "bool": (1, 1, 6), "sampler2D": (1, 1, 6),
    "samplerCube": (1, 1, 6),
    # GLSL ES 3.00 types, packed like their int counterparts
    "uvec4": (4, 1, 2), "uvec3": (3, 1, 4), "uvec2": (2, 1, 5), "uint": (1, 1, 6),
    "mat2x4": (4, 2, 2), "mat3x4": (4, 3, 2), "mat4x4": (4, 4, 0), "mat2x3": (3, 2, 4),
    "mat4x3": (3, 4, 4), "mat3x2": (2, 3, 5), "mat4x2": (2, 4, 5),
}  # fmt: skip


def leaves(t: Type, count: int = 1) -> list[tuple[str, int]]:
    """(basic type name, array elements) of every basic-type leaf of ``t``."""
    n = count * (t.array or 1)
    if t.struct is not None:
        out = []
        for _, ft in t.struct.fields:
            out += leaves(ft, n)
        return out
    return [(t.name, n)]


def pack_fits(items: list[tuple[str, int]], max_rows: int) -> bool:
    """GLSL ES 1.00 Appendix A.7: can these (type, array size) variables be packed into
    ``max_rows`` rows of 4 columns?"""
    entries = sorted(((_PACK[t][2], _PACK[t][0], _PACK[t][1] * n) for t, n in items),
                     key=lambda e: e[0])
    grid = np.zeros((max_rows, 4), dtype=bool)
    top = 0
    for _, cols, rows in entries:
        if cols == 4:
            top += rows
            if top > max_rows:
                return False
    if top:
        grid[:top] = True
    rows3 = sum(r for _, c, r in entries if c == 3)
    if top + rows3 > max_rows:
        return False
    grid[top:top + rows3, 0:3] = True
    top2 = top + rows3
    avail2 = max_rows - top2
    avail01 = avail2
    avail23 = avail2
    for _, cols, rows in entries:
        if cols != 2:
            continue
        if rows <= avail01:
            avail01 -= rows
        elif rows <= avail23:
            avail23 -= rows
        else:
            return False
    used01 = avail2 - avail01
    used23 = avail2 - avail23
    grid[top2:top2 + used01, 0:2] = True
    if used23:
        grid[max_rows - used23:, 2:4] = True
    for _, cols, rows in entries:
        if cols != 1:
            continue
        best = None  # (run size, column, first row)
        for col in range(4):
            free = ~grid[:, col]
            r = 0
            while r < max_rows:
                if free[r]:
                    s = r
                    while r < max_rows and free[r]:
                        r += 1
                    size = r - s
                    if size >= rows and (best is None or size < best[0]):
                        best = (size, col, s)
                else:
                    r += 1
        if best is None:
            return False
        _, col, s = best
        grid[s:s + rows, col] = True
    return True


# ---------------------------------------------------------------------------- helpers --


def same_type(a: Type, b: Type) -> bool:
    if a.array != b.array:
        return False
    if (a.struct is None) != (b.struct is None):
        return False
    if a.struct is None:
        return a.name == b.name
    if a.name != b.name or len(a.struct.fields) != len(b.struct.fields):
        return False
    return all(fa == fb and same_type(ta, tb) for (fa, ta), (fb, tb) in
               zip(a.struct.fields, b.struct.fields, strict=True))


def _member_precision_mismatch(name: str, a: Type, b: Type) -> str | None:
    """The first struct member (``u.a``, ``u.s.b``) whose precision differs, or None."""
    sa, sb = a.struct, b.struct
    for (fa, ta), (_, tb) in zip(sa.fields, sb.fields, strict=True):
        full = f"{name}.{fa}"
        if ta.struct is not None:
            bad = _member_precision_mismatch(full, ta, tb)
            if bad:
                return bad
        elif ta.element().kind != "bool" and not ta.is_sampler and \
                sa.precisions.get(fa) != sb.precisions.get(fa):
            return full
    return None


def uniform_slots(name: str, t: Type) -> list[UniformSlot]:
    """GL naming of the leaves of a uniform (ES 2.0.25 section 2.10.4)."""
    if t.struct is not None:
        if t.array is not None:
            out = []
            for i in range(t.array):
                out += uniform_slots(f"{name}[{i}]", t.element())
            return out
        out = []
        for f, ft in t.struct.fields:
            out += uniform_slots(f"{name}.{f}", ft)
        return out
    gl_type = BASIC_TYPES[t.name][0]
    if t.array is not None:
        return [UniformSlot(f"{name}[0]", name, gl_type, t.name, t.array, True)]
    return [UniformSlot(name, name, gl_type, t.name, 1, False)]


def _sampler_count(t: Type) -> int:
    return sum(n for tn, n in leaves(t) if Type(tn).is_sampler)


# ------------------------------------------------------------------------ executable --


def _fresh(v: np.ndarray, n: int, tail: tuple[int, ...]) -> np.ndarray:
    """A new C-contiguous float32 ``(n, *tail)`` array with the values of lane array ``v``."""
    out = np.empty((n,) + tail, dtype=F32)
    out[...] = v
    return out


_GENERIC_DEFAULT = np.array([[0, 0, 0, 1]], dtype=F32)
_GENERIC_DEFAULT.flags.writeable = False


def _made_by_kernel(v: np.ndarray, shape: tuple[int, ...], inputs: dict) -> bool:
    """Whether lane array ``v`` is a C-contiguous float32 array of ``shape`` that the kernel
    created in this call (so the caller may own it without a copy): it owns its data and is
    none of the input arrays.  With one lane the answer is no: lane-1 constants of the
    kernel's pool own their data too.  (C order: the pipeline views rows as words.)"""
    return (v.shape == shape and shape[0] > 1 and v.dtype == F32 and v.flags.owndata
            and v.flags.c_contiguous and not any(v is b for b in inputs.values()))


_KEPT = np.ones(0, dtype=bool)


def _all_kept(m: int) -> np.ndarray:
    """A read-only all-True (m,) array (a view of one shared buffer: no discard, the common
    case, costs no allocation)."""
    global _KEPT
    if _KEPT.shape[0] < m:
        _KEPT = np.ones(max(m, 2 * _KEPT.shape[0], 1024), dtype=bool)
        _KEPT.flags.writeable = False
    return _KEPT[:m]


def _color_lanes(v: np.ndarray, m: int, inputs: dict[str, np.ndarray]) -> np.ndarray:
    """The fragment colour as ``(m, 4)`` float32 lanes without a copy where none is needed:
    an array the kernel made in this call is returned as is, a lane-1 (uniform) colour as a
    read-only broadcast view; anything else (a view of an input) is copied."""
    if _made_by_kernel(v, (m, 4), inputs):
        return v
    if v.ndim == 2 and v.shape == (1, 4):
        return np.broadcast_to(v if v.dtype == F32 else v.astype(F32), (m, 4))
    return _fresh(v, m, (4,))


class ProgramExecutable:
    """``interface.Executable`` over the two generated kernels."""

    def __init__(self, vs_unit: Any, fs_unit: Any, attrs: list[tuple[str, Type, int]],
                 varyings: list[VaryingSlot], vs_types: dict[str, Type],
                 fs_types: dict[str, Type]) -> None:
        self.vs_kernel = vs_unit.code
        self.fs_kernel = fs_unit.code
        self.attrs = attrs  # (name, type, location)
        self.varyings = varyings
        self.width = sum(v.components for v in varyings)
        self.vs_types = vs_types
        self.fs_types = fs_types
        self.writes_point_size = bool(vs_unit.writes_point_size)
        self.uses_derivatives = bool(fs_unit.uses_derivatives)
        self.uses_implicit_lod = bool(fs_unit.uses_implicit_lod)
        used = fs_unit.builtins_used
        self.uses_frag_coord = "gl_FragCoord" in used
        self.uses_front_facing = "gl_FrontFacing" in used
        self.uses_point_coord = "gl_PointCoord" in used
        self.may_discard = bool(fs_unit.may_discard)
        self.frag_outputs = int(fs_unit.frag_outputs)  # WEBGL_draw_buffers
        self.writes_frag_depth = bool(fs_unit.writes_frag_depth)  # EXT_frag_depth
        # GLSL ES 3.00 fragment outputs, name -> location (getFragDataLocation); an array
        # answers for its elements too, "o[i]" -> location + i (ES 3.0 section 3.9.2.3)
        self.frag_data_locations: dict[str, int] = {}
        # and location -> "float" | "int" | "uint": the type a draw buffer must match
        self.frag_output_kinds: dict[int, str] = {}
        for s in getattr(fs_unit, "frag_outputs_es3", ()):
            loc = int(s.location or 0)
            self.frag_data_locations[s.name] = loc
            for i in range(s.type.array or 0):
                self.frag_data_locations[f"{s.name}[{i}]"] = loc + i
            for i in range(s.type.array or 1):
                self.frag_output_kinds[loc + i] = s.type.element().kind
        # GLSL ES 3.00: the vertex built-ins run_vertex(builtins=...) must supply
        self.vertex_builtins = tuple(sorted({"gl_VertexID", "gl_InstanceID"}
                                            & set(vs_unit.builtins_used)))
        self._attr_plan = [(name, loc, t.size, bool(t.is_matrix)) for name, t, loc in attrs]
        self._attr_types = {name: t for name, t, _ in attrs}
        # (name, first column, end column, per-lane shape) of each fragment-shader varying
        self._fs_slots: list[tuple[str, int, int, tuple[int, ...]]] = []
        for slot in varyings:
            t = fs_types[slot.name]
            e = t.element()
            shape: tuple[int, ...] = ((t.array,) if t.array is not None else ())
            shape += (e.size, e.rows) if e.is_matrix else ((e.size,) if e.size > 1 else ())
            if e.struct is not None:  # GLSL ES 3.00 struct varyings: the packed columns
                shape = (slot.components,)
            self._fs_slots.append((slot.name, slot.offset, slot.offset + slot.components, shape))

    @staticmethod
    def _attr_value(t: Type, loc: int, attributes: dict[int, np.ndarray], n: int) -> np.ndarray:
        def col(i: int) -> np.ndarray:
            a = attributes.get(i)
            if a is None:
                a = np.broadcast_to(np.array([[0, 0, 0, 1]], dtype=F32), (n, 4))
            return np.asarray(a, dtype=F32)

        size = t.size
        if t.is_matrix:  # column k of a matCxR at location + k
            return np.stack([col(loc + k)[:, :t.rows] for k in range(size)], axis=1)
        a = col(loc)
        return a[:, 0] if size == 1 else a[:, :size]

    def run_vertex(self, attributes: dict[int, np.ndarray], uniforms: dict[str, np.ndarray],
                   samplers: dict[str, list[Sampler]], n: int,
                   builtins: dict[str, np.ndarray] | None = None) -> VertexOutput:
        if n <= 0:  # nothing to shade (kernels assume at least one lane)
            return VertexOutput(np.zeros((0, 4), F32),
                                np.zeros(0, F32) if self.writes_point_size else None,
                                np.zeros((0, self.width), F32))
        A = {}
        for name, loc, size, matrix in self._attr_plan:
            if matrix:
                A[name] = self._attr_value(self._attr_types[name], loc, attributes, n)
                continue
            a = attributes.get(loc)
            if a is None:
                a = np.broadcast_to(_GENERIC_DEFAULT, (n, 4))
            elif isinstance(a, np.ndarray) and a.dtype.kind in "iu" and \
                    self._attr_types[name].kind in ("int", "uint"):
                pass  # GLSL ES 3.00 integer inputs (vertexAttribI*): values kept exact
            elif not (isinstance(a, np.ndarray) and a.dtype == F32):
                a = np.asarray(a, dtype=F32)
            A[name] = a[:, 0] if size == 1 else a[:, :size]  # (as _attr_value)
        with np.errstate(all="ignore"):
            out = self.vs_kernel.fn(n, A, uniforms, samplers, {}, builtins or {}, False)
        # fresh arrays: the kernel's result may be a view of an input (gl_Position = a)
        pos = out["position"]
        if not _made_by_kernel(pos, (n, 4), A):
            pos = _fresh(pos, n, (4,))
        ps = None
        if self.writes_point_size:
            ps = out["point_size"]
            if not _made_by_kernel(ps, (n,), A):
                ps = _fresh(ps, n, ())
        block = np.empty((n, self.width), dtype=F32)
        vals = out["varyings"]
        for slot in self.varyings:
            v = vals[slot.name]
            block[:, slot.offset:slot.offset + slot.components] = \
                v.reshape(v.shape[0], slot.components)
        return VertexOutput(pos, ps, block)

    def run_fragment(self, varyings: np.ndarray, frag_coord: np.ndarray,
                     front_facing: np.ndarray, point_coord: np.ndarray | None,
                     uniforms: dict[str, np.ndarray], samplers: dict[str, list[Sampler]],
                     quads: bool) -> FragmentOutput:
        m = int(frag_coord.shape[0]) if frag_coord is not None else int(varyings.shape[0])
        if m <= 0:
            return FragmentOutput(np.zeros((0, 4), F32), np.zeros(0, bool))
        V: dict[str, np.ndarray] = {}
        varyings = np.asarray(varyings, dtype=F32)
        for name, lo, hi, shape in self._fs_slots:
            V[name] = varyings[:, lo:hi].reshape((m,) + shape)
        pc = point_coord if point_coord is not None else np.zeros((1, 2), dtype=F32)
        B = {"gl_FragCoord": np.asarray(frag_coord, dtype=F32),
             "gl_FrontFacing": np.asarray(front_facing, dtype=bool),
             "gl_PointCoord": np.asarray(pc, dtype=F32)}
        with np.errstate(all="ignore"):
            out = self.fs_kernel.fn(m, {}, uniforms, samplers, V, B, bool(quads))
        color = _color_lanes(out["color"], m, B)
        data = None
        if "data" in out:  # gl_FragData[i], (m | 1, N, 4)
            fd = out["data"]
            data = [_color_lanes(np.ascontiguousarray(fd[:, i]), m, B)
                    for i in range(fd.shape[1])]
        depth = None
        if "depth" in out:
            depth = np.array(np.broadcast_to(np.asarray(out["depth"], F32), (m,)))
        d = out["discard"]
        if d is False:
            kept = _all_kept(m)
        elif d is None:
            kept = np.zeros(m, dtype=bool)
        else:
            kept = ~np.broadcast_to(d, (m,))
        return FragmentOutput(color, np.ascontiguousarray(kept), data, depth)


# ------------------------------------------------------------------------------ link --


def link_program(vertex: CompiledShader, fragment: CompiledShader,
                 attrib_bindings: dict[str, int]) -> LinkResult:
    try:
        return _link(vertex, fragment, attrib_bindings)
    except Exception as e:  # noqa: BLE001 - a link never raises
        return LinkResult(False, link_log([f"internal linker error: {type(e).__name__}: {e}"]))


def _link(vs: CompiledShader, fs: CompiledShader, bindings: dict[str, int]) -> LinkResult:
    errors: list[str] = []
    if vs is None or fs is None or vs.stage != "vertex" or fs.stage != "fragment":
        return LinkResult(False, link_log(["a program needs one vertex and one fragment "
                                           "shader"]))
    if not vs.ok or vs.unit is None:
        errors.append("the vertex shader did not compile")
    if not fs.ok or fs.unit is None:
        errors.append("the fragment shader did not compile")
    if errors:
        return LinkResult(False, link_log(errors))
    vu, fu = vs.unit, fs.unit
    vsyms = {s.name: s for s, _ in vu.globals}
    es3 = 300 in (getattr(vu, "version", 100), getattr(fu, "version", 100))
    if es3:  # GLSL ES 3.00 rules (link_es3.py)
        errors += link_es3.version_errors(vu, fu) + link_es3.block_errors(vu, fu)
        if errors:
            return LinkResult(False, link_log(errors))
        bindings = link_es3.attribute_bindings(vu, bindings)

    # 2. varyings
    slots: list[VaryingSlot] = []
    fs_types: dict[str, Type] = {}
    offset = 0
    pack_items: list[tuple[str, int]] = []
    for s, _ in fu.globals:
        if s.storage != "varying":
            continue
        v = vsyms.get(s.name)
        # ANGLE checks only the varyings the fragment shader statically uses (a mismatch of
        # an unused one is a warning in its log)
        if not s.used:
            continue
        if v is not None and v.storage == "varying":
            if not same_type(v.type, s.type):
                errors.append(f"Types of varying '{s.name}' differ between vertex and fragment "
                              f"shaders ('{v.type}' vs '{s.type}')")
                continue
            if es3 and link_es3.varying_errors(v, s):
                errors += link_es3.varying_errors(v, s)
                continue
            if not es3 and (v.invariant or vu.invariant_all) != s.invariant:
                errors.append(f"Invariance of varying '{s.name}' differs between vertex and "
                              "fragment shaders")
                continue
        if v is None or v.storage != "varying":
            errors.append(f"Varying '{s.name}' is statically used in the fragment shader but "
                          "not declared in the vertex shader")
            continue
        comps = s.type.components * (s.type.array or 1)
        slots.append(VaryingSlot(s.name, s.type.name, s.type.array or 1, comps, offset,
                                 flat=s.interpolation == "flat"))
        fs_types[s.name] = s.type
        offset += comps
        pack_items += leaves(s.type)
    # GLSL ES 1.00 section 4.6.4: an invariant fragment input needs its vertex output invariant
    # (ANGLE: only when the fragment shader uses it)
    for fs_name, vs_name in (("gl_FragCoord", "gl_Position"), ("gl_PointCoord", "gl_PointSize")):
        if fs_name in fu.invariant_builtins and fs_name in fu.builtins_used and \
                vs_name not in vu.invariant_builtins and not vu.invariant_all:
            errors.append(f"{fs_name} can only be declared invariant if and only if {vs_name} "
                          "is declared invariant")
    if not pack_fits(pack_items, limits.MAX_VARYING_VECTORS):
        errors.append(f"Varyings do not fit in {limits.MAX_VARYING_VECTORS} vectors (GLSL ES "
                      "1.00 Appendix A.7 packing)")

    # 3. uniforms
    for s, _ in fu.globals:
        if s.storage != "uniform" or s.uniform_key:  # (3.00 block members: block_errors)
            continue
        v = vsyms.get(s.name)
        if v is None or v.storage != "uniform":
            continue
        if not same_type(v.type, s.type):
            errors.append(f"Types of uniform '{s.name}' differ between vertex and fragment "
                          "shaders")
        elif v.used and s.used:
            # WebGL: precisions must match too (ANGLE: for uniforms both stages use,
            # struct members included)
            if v.type.struct is None:
                if v.precision != s.precision and v.type.element().kind != "bool" and \
                        not v.type.is_sampler:  # (ANGLE ignores sampler precision here)
                    errors.append(f"Precisions of uniform '{s.name}' differ between vertex and "
                                  f"fragment shaders ('{v.precision}' vs '{s.precision}')")
            else:
                bad = _member_precision_mismatch(s.name, v.type, s.type)
                if bad:
                    errors.append(f"Precisions of uniform '{s.name}' member '{bad}' differ "
                                  "between vertex and fragment shaders")
    for unit, lim, tex_lim, what in ((vu, limits.MAX_VERTEX_UNIFORM_VECTORS,
                                      limits.MAX_VERTEX_TEXTURE_IMAGE_UNITS, "vertex"),
                                     (fu, limits.MAX_FRAGMENT_UNIFORM_VECTORS,
                                      limits.MAX_TEXTURE_IMAGE_UNITS, "fragment")):
        items: list[tuple[str, int]] = []
        samplers = 0
        for s, _ in unit.globals:
            if s.storage == "uniform" and s.used:
                items += [(t, n) for t, n in leaves(s.type) if not Type(t).is_sampler]
                samplers += _sampler_count(s.type)
        if not pack_fits(items, lim):
            errors.append(f"Uniforms of the {what} shader do not fit in {lim} vectors (GLSL ES "
                          "1.00 Appendix A.7 packing)")
        if samplers > tex_lim:
            errors.append(f"The {what} shader uses {samplers} samplers; the limit is {tex_lim}")
    combined = sum(_sampler_count(s.type) for u in (vu, fu) for s, _ in u.globals
                   if s.storage == "uniform" and s.used)
    shared = sum(_sampler_count(s.type) for s, _ in fu.globals if s.storage == "uniform"
                 and s.used and s.name in vsyms and vsyms[s.name].used)
    if combined - shared > limits.MAX_COMBINED_TEXTURE_IMAGE_UNITS:
        errors.append("Too many samplers in the program (MAX_COMBINED_TEXTURE_IMAGE_UNITS)")

    # 4. attributes
    active = [s for s, _ in vu.globals if s.storage == "attribute" and s.used]
    used_locs: dict[int, str] = {}
    placed: list[tuple[str, Type, int]] = []
    maxa = limits.MAX_VERTEX_ATTRIBS

    def occupy(name: str, loc: int, width: int) -> bool:
        for k in range(loc, loc + width):
            if k in used_locs:
                errors.append(f"Attributes '{used_locs[k]}' and '{name}' are aliased to "
                              f"location {k}")
                return False
        for k in range(loc, loc + width):
            used_locs[k] = name
        return True

    for s in active:
        if s.name in bindings:
            loc = int(bindings[s.name])
            width = s.type.size if s.type.is_matrix else 1
            if loc < 0 or loc + width > maxa:
                errors.append(f"Attribute '{s.name}' bound to location {loc} does not fit in "
                              f"MAX_VERTEX_ATTRIBS ({maxa})")
                continue
            if occupy(s.name, loc, width):
                placed.append((s.name, s.type, loc))
    for s in active:
        if s.name in bindings:
            continue
        width = s.type.size if s.type.is_matrix else 1
        loc = next((k for k in range(0, maxa - width + 1)
                    if all(j not in used_locs for j in range(k, k + width))), None)
        if loc is None:
            errors.append(f"Too many active attributes (MAX_VERTEX_ATTRIBS = {maxa})")
            break
        occupy(s.name, loc, width)
        placed.append((s.name, s.type, loc))
    if errors:
        return LinkResult(False, link_log(errors))
    order = {s.name: i for i, s in enumerate(active)}
    placed.sort(key=lambda p: order[p[0]])
    attributes = [ActiveAttribute(name, BASIC_TYPES[t.name][0], 1, loc,
                                  t.size if t.is_matrix else 1) for name, t, loc in placed]

    # reflection of uniforms
    uslots: list[UniformSlot] = []
    seen: set[str] = set()
    for unit in (vu, fu):
        for s, _ in unit.globals:
            key = s.uniform_key or s.name  # 3.00 block members: "Block.member"
            if s.storage == "uniform" and s.used and key not in seen:
                seen.add(key)
                uslots += uniform_slots(key, s.type)
    exe = choose_backend(ProgramExecutable(vu, fu, placed, slots,
                                           {s.name: s.type for s, _ in vu.globals}, fs_types),
                         vu, fu)
    blocks = {}
    for unit in (vu, fu):
        for b in getattr(unit, "blocks", []):
            blocks.setdefault(b.name, b)
    api_blocks, uslots = link_es3.active_blocks(vu, fu, uslots)
    return LinkResult(True, "", attributes, uslots, exe, list(blocks.values()), api_blocks)
