"""Program entry points WebGL 2 adds or widens (ES 3.0.6 sections 2.12.6-2.12.7, 3.9.2;
WebGL 2.0 section 3.7.8): uniform*ui(v), the non-square uniformMatrix*fv, transposed
matrices, the srcOffset/srcLength forms of every vector setter, getFragDataLocation and the
uniform-block queries.

GLSL ES 1.00 programs have no uint uniforms, no non-square matrices, no user-declared
fragment outputs and no uniform blocks, so on them: uniform*ui sets bool uniforms (ES 3.0.6
section 2.12.6) and is INVALID_OPERATION for the rest, getFragDataLocation is -1,
ACTIVE_UNIFORM_BLOCKS is 0, every block index is INVALID_VALUE and getUniformBlockIndex
answers INVALID_INDEX.  GLSL ES 3.00 programs answer from the executable's
``frag_data_locations`` and the link's ``active_blocks`` / uniform slots (std140 layout);
``uniform_buffers.py`` feeds the blocks at draw time.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import validate as V
from pywebgl.webgl.objects import WebGLProgram

_MATRICES = {"2x3": (2, 3), "3x2": (3, 2), "2x4": (2, 4), "4x2": (4, 2), "3x4": (3, 4),
             "4x3": (4, 3)}


def _sub(ctx: Any, arr: np.ndarray, src_offset: Any, src_length: Any, fn: str) -> np.ndarray | None:
    """``data`` from element srcOffset, srcLength elements (0: the rest): WebGL 2.0 section
    3.7.8, INVALID_VALUE past the end."""
    off, n = V.to_int(src_offset) & 0xFFFFFFFF, V.to_int(src_length) & 0xFFFFFFFF
    if off > arr.size or off + n > arr.size:
        ctx._error(E.INVALID_VALUE, f"{fn}: srcOffset/srcLength outside data")
        return None
    return arr[off:] if n == 0 else arr[off:off + n]


def _uint_sequence(values: Any, fn: str) -> np.ndarray:
    return (np.asarray(V.int_sequence(values, fn), dtype=np.int64) & 0xFFFFFFFF).astype(np.uint32)


class Webgl2ProgramAPI:
    # -- uniform setters ----------------------------------------------------------------------
    def _vector(self: Any, location: Any, kind: str, n: int, data: Any, src_offset: Any,
                src_length: Any, fn: str) -> None:
        if kind == "f":
            arr = V.float_sequence(data, fn)
        elif kind == "u":
            arr = _uint_sequence(data, fn)
        else:
            arr = V.int_sequence(data, fn)
        part = _sub(self, arr, src_offset, src_length, fn)
        if part is not None:
            self._set_uniform(location, kind, n, part, True)

    def _uu(self: Any, location: Any, n: int, *xs: Any) -> None:
        vals = (np.array([V.to_int(x) for x in xs], dtype=np.int64) & 0xFFFFFFFF).astype(np.uint32)
        self._set_uniform(location, "u", n, vals, False)

    def uniform1ui(self: Any, location: Any, v0: int) -> None:
        self._uu(location, 1, v0)

    def uniform2ui(self: Any, location: Any, v0: int, v1: int) -> None:
        self._uu(location, 2, v0, v1)

    def uniform3ui(self: Any, location: Any, v0: int, v1: int, v2: int) -> None:
        self._uu(location, 3, v0, v1, v2)

    def uniform4ui(self: Any, location: Any, v0: int, v1: int, v2: int, v3: int) -> None:
        self._uu(location, 4, v0, v1, v2, v3)

    def _matrix(self: Any, location: Any, shape: tuple[int, int], transpose: Any, data: Any,
                src_offset: Any, src_length: Any, fn: str) -> None:
        cols, rows = shape
        arr = _sub(self, V.float_sequence(data, fn), src_offset, src_length, fn)
        if arr is None:
            return
        kind = "m" if cols == rows else f"m{cols}{rows}"
        n = cols if cols == rows else cols * rows
        if V.to_bool(transpose) and arr.size % (cols * rows) == 0 and arr.size:
            # given row by row: to the column-major order the uniform stores
            arr = arr.reshape(-1, rows, cols).transpose(0, 2, 1).reshape(-1)
        self._set_uniform(location, kind, n, arr, True)

    def getFragDataLocation(self: Any, program: WebGLProgram, name: str) -> int:
        """-1 for a name that is no user-declared fragment output (GLSL ES 1.00 programs have
        none: gl_FragColor / gl_FragData are built-ins); INVALID_OPERATION before a link."""
        if not isinstance(name, str):
            raise TypeError("getFragDataLocation: name must be a string")
        if not self._program_ok(program):
            return -1
        if not program._link_status:
            self._error(E.INVALID_OPERATION, "getFragDataLocation: program not linked")
            return -1
        outputs = getattr(program._link.executable, "frag_data_locations", None) or {}
        return int(outputs.get(name, -1))

    # -- uniform blocks and uniform reflection (ES 3.0.6 section 2.12.6) -------------------
    def linkProgram(self: Any, program: WebGLProgram) -> None:
        super().linkProgram(program)  # type: ignore[misc]
        if isinstance(program, WebGLProgram) and program._link_status:
            # a successful link resets every block's binding to 0 (ES 3.0.6 section 2.12.6.4)
            program._block_bindings = {}

    def _blocks(self: Any, program: WebGLProgram) -> list[Any]:
        return list(getattr(program._link, "active_blocks", None) or [])

    def getUniformBlockIndex(self: Any, program: WebGLProgram, uniformBlockName: str) -> int:  # noqa: N803
        if not isinstance(uniformBlockName, str):
            raise TypeError("getUniformBlockIndex: name must be a string")
        if not self._program_ok(program):
            return E2.INVALID_INDEX
        for i, block in enumerate(self._blocks(program)):
            if block.name == uniformBlockName:
                return i
        return E2.INVALID_INDEX

    def _block(self: Any, program: Any, index: Any, fn: str) -> Any:
        if not self._program_ok(program):
            return None
        blocks = self._blocks(program)
        i = V.to_int(index) & 0xFFFFFFFF
        if i >= len(blocks):
            self._error(E.INVALID_VALUE, f"{fn}: uniformBlockIndex past ACTIVE_UNIFORM_BLOCKS")
            return None
        return blocks[i]

    def getActiveUniformBlockName(self: Any, program: WebGLProgram,
                                  uniformBlockIndex: int) -> str | None:  # noqa: N803
        block = self._block(program, uniformBlockIndex, "getActiveUniformBlockName")
        return None if block is None else block.name

    def getActiveUniformBlockParameter(self: Any, program: WebGLProgram,
                                       uniformBlockIndex: int, pname: int) -> Any:  # noqa: N803
        fn = "getActiveUniformBlockParameter"
        p = V.to_int(pname)
        if p not in _BLOCK_PNAMES:
            self._error(E.INVALID_ENUM, f"{fn}: pname")
            return None
        block = self._block(program, uniformBlockIndex, fn)
        return None if block is None else _BLOCK_PNAMES[p](block, program)

    def uniformBlockBinding(self: Any, program: WebGLProgram, uniformBlockIndex: int,
                            uniformBlockBinding: int) -> None:  # noqa: N803
        fn = "uniformBlockBinding"
        block = self._block(program, uniformBlockIndex, fn)
        if block is None:
            return
        binding = V.to_int(uniformBlockBinding) & 0xFFFFFFFF
        if binding >= len(self._buffers2.uniform_bindings):
            self._error(E.INVALID_VALUE, f"{fn}: binding past MAX_UNIFORM_BUFFER_BINDINGS")
            return
        program._block_bindings = {**getattr(program, "_block_bindings", {}), block.name: binding}

    def getUniformIndices(self: Any, program: WebGLProgram, uniformNames: Any) -> Any:  # noqa: N803
        if isinstance(uniformNames, (str, bytes)) or not hasattr(uniformNames, "__iter__"):
            raise TypeError("getUniformIndices: uniformNames must be a sequence of strings")
        names = list(uniformNames)
        if not all(isinstance(n, str) for n in names):
            raise TypeError("getUniformIndices: uniformNames must be a sequence of strings")
        if not self._program_ok(program):
            return None
        slots = [] if program._link is None else program._link.uniforms
        index = {}
        for i, slot in enumerate(slots):
            index.setdefault(slot.name, i)
            # an array by its name without "[0]" too; block members by their GL name only
            # (their base_name is the kernels' key, "Block.member")
            short = slot.name[:-3] if slot.is_array else slot.name
            index.setdefault(short if slot.block_index >= 0 else slot.base_name, i)
        return [index.get(n, E2.INVALID_INDEX) for n in names]

    def getActiveUniforms(self: Any, program: WebGLProgram, uniformIndices: Any,
                          pname: int) -> Any:  # noqa: N803
        fn = "getActiveUniforms"
        indices = [V.to_int(i) & 0xFFFFFFFF for i in uniformIndices]
        p = V.to_int(pname)
        if not self._program_ok(program):
            return None
        if p not in _UNIFORM_PNAMES:
            self._error(E.INVALID_ENUM, f"{fn}: pname")
            return None
        slots = [] if program._link is None else program._link.uniforms
        if any(i >= len(slots) for i in indices):
            self._error(E.INVALID_VALUE, f"{fn}: an index past ACTIVE_UNIFORMS")
            return None
        return [_UNIFORM_PNAMES[p](slots[i]) for i in indices]

    def getProgramParameter(self: Any, program: WebGLProgram, pname: int) -> Any:
        p = V.to_int(pname)
        if p == E2.ACTIVE_UNIFORM_BLOCKS and self._program_ok(program):
            return len(self._blocks(program))
        if p == E2.TRANSFORM_FEEDBACK_BUFFER_MODE and self._program_ok(program):
            return getattr(program, "_tf_mode", E2.INTERLEAVED_ATTRIBS)
        if p == E2.TRANSFORM_FEEDBACK_VARYINGS and self._program_ok(program):
            return len(getattr(program, "_tf_varyings", []))
        return super().getProgramParameter(program, pname)  # type: ignore[misc]


def _setter(kind: str, n: int, name: str) -> Any:
    def method(self: Any, location: Any, data: Any, srcOffset: int = 0,  # noqa: N803
               srcLength: int = 0) -> None:  # noqa: N803
        self._vector(location, kind, n, data, srcOffset, srcLength, name)

    method.__name__ = method.__qualname__ = name
    method.__doc__ = f"``{name}(location, data, srcOffset = 0, srcLength = 0)`` (WebGL 2)."
    return method


def _matrix_setter(shape: tuple[int, int], name: str) -> Any:
    def method(self: Any, location: Any, transpose: bool, data: Any, srcOffset: int = 0,  # noqa: N803
               srcLength: int = 0) -> None:  # noqa: N803
        self._matrix(location, shape, transpose, data, srcOffset, srcLength, name)

    method.__name__ = method.__qualname__ = name
    method.__doc__ = (f"``{name}(location, transpose, data, srcOffset = 0, srcLength = 0)`` "
                      "(WebGL 2: transpose may be true).")
    return method


for _n in range(1, 5):
    for _kind, _suffix in (("f", "fv"), ("i", "iv"), ("u", "uiv")):
        _name = f"uniform{_n}{_suffix}"
        setattr(Webgl2ProgramAPI, _name, _setter(_kind, _n, _name))
    _name = f"uniformMatrix{_n}fv"
    if _n > 1:
        setattr(Webgl2ProgramAPI, _name, _matrix_setter((_n, _n), _name))
for _label, _shape in _MATRICES.items():
    _name = f"uniformMatrix{_label}fv"
    setattr(Webgl2ProgramAPI, _name, _matrix_setter(_shape, _name))

_BLOCK_PNAMES: dict[int, Any] = {
    E2.UNIFORM_BLOCK_BINDING: lambda b, prog: getattr(prog, "_block_bindings", {}).get(b.name, 0),
    E2.UNIFORM_BLOCK_DATA_SIZE: lambda b, prog: int(b.data_size),
    E2.UNIFORM_BLOCK_ACTIVE_UNIFORMS: lambda b, prog: len(b.uniform_indices),
    E2.UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES: lambda b, prog: np.array(b.uniform_indices,
                                                                      dtype=np.uint32),
    E2.UNIFORM_BLOCK_REFERENCED_BY_VERTEX_SHADER: lambda b, prog: bool(b.vertex),
    E2.UNIFORM_BLOCK_REFERENCED_BY_FRAGMENT_SHADER: lambda b, prog: bool(b.fragment),
}
# the default uniform block's members: no block, no buffer layout (ES 3.0.6 table 6.x)
_UNIFORM_PNAMES: dict[int, Any] = {
    E2.UNIFORM_TYPE: lambda s: s.gl_type,
    E2.UNIFORM_SIZE: lambda s: s.size,
    E2.UNIFORM_BLOCK_INDEX: lambda s: getattr(s, "block_index", -1),
    E2.UNIFORM_OFFSET: lambda s: getattr(s, "block_offset", -1),
    E2.UNIFORM_ARRAY_STRIDE: lambda s: getattr(s, "array_stride", -1),
    E2.UNIFORM_MATRIX_STRIDE: lambda s: getattr(s, "matrix_stride", -1),
    E2.UNIFORM_IS_ROW_MAJOR: lambda s: bool(getattr(s, "row_major", False)),
}
del _n, _kind, _suffix, _name, _label, _shape
