"""Shaders, programs and uniforms (ES 2.0.25 sections 2.10-2.10.5; WebGL 1.0 sections
5.14.9-5.14.10, 6.20-6.22).

The compiler is reached through exactly ``pywebgl.glsl.compile_shader`` and
``pywebgl.glsl.link_program`` (seam: ``pywebgl/glsl/interface.py``), imported lazily by
``_compiler()``; its results answer every shader and program query.  Uniform values live on
the program, one array per ``UniformSlot.base_name`` shaped ``(size, *shape)`` (float32, or
int32 for int/bool/sampler types), zero at link.  Setters replace the array rather than
writing into it, so a ``DrawCall`` holding the previous dict keeps its values.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.glsl.interface import BASIC_TYPES, LinkResult, UniformSlot
from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import validate as V
from pywebgl.webgl.objects import (
    WebGLActiveInfo,
    WebGLProgram,
    WebGLShader,
    WebGLShaderPrecisionFormat,
    WebGLUniformLocation,
)

# KHR_parallel_shader_compile: compiles and links are synchronous here, so once the extension
# is enabled the status is always true (extensions/khr_parallel_shader_compile.py)
COMPLETION_STATUS_KHR = 0x91B1

# gl type -> (shape, dtype) of one element
UNIFORM_LAYOUT: dict[int, tuple[tuple[int, ...], str]] = {
    gl: (shape, dtype) for gl, shape, dtype in BASIC_TYPES.values()
}
# gl type -> (category, components): category float / int / bool / sampler / mat
_CATEGORY: dict[int, tuple[str, int]] = {
    E.FLOAT: ("float", 1), E.FLOAT_VEC2: ("float", 2), E.FLOAT_VEC3: ("float", 3),
    E.FLOAT_VEC4: ("float", 4),
    E.INT: ("int", 1), E.INT_VEC2: ("int", 2), E.INT_VEC3: ("int", 3), E.INT_VEC4: ("int", 4),
    E.BOOL: ("bool", 1), E.BOOL_VEC2: ("bool", 2), E.BOOL_VEC3: ("bool", 3),
    E.BOOL_VEC4: ("bool", 4),
    E.FLOAT_MAT2: ("mat", 2), E.FLOAT_MAT3: ("mat", 3), E.FLOAT_MAT4: ("mat", 4),
    E.SAMPLER_2D: ("sampler", 1), E.SAMPLER_CUBE: ("sampler", 1),
    # the GLSL ES 3.00 types (WebGL 2; ES 3.0.6 table 2.10): uint, non-square matrices
    # ("mCR": C columns of R rows), the samplers of the new kinds
    E.UNSIGNED_INT: ("uint", 1), E2.UNSIGNED_INT_VEC2: ("uint", 2),
    E2.UNSIGNED_INT_VEC3: ("uint", 3), E2.UNSIGNED_INT_VEC4: ("uint", 4),
    E2.FLOAT_MAT2x3: ("m23", 6), E2.FLOAT_MAT2x4: ("m24", 8), E2.FLOAT_MAT3x2: ("m32", 6),
    E2.FLOAT_MAT3x4: ("m34", 12), E2.FLOAT_MAT4x2: ("m42", 8), E2.FLOAT_MAT4x3: ("m43", 12),
    **{t: ("sampler", 1) for t in (
        E2.SAMPLER_3D, E2.SAMPLER_2D_SHADOW, E2.SAMPLER_2D_ARRAY, E2.SAMPLER_2D_ARRAY_SHADOW,
        E2.SAMPLER_CUBE_SHADOW, E2.INT_SAMPLER_2D, E2.INT_SAMPLER_3D, E2.INT_SAMPLER_CUBE,
        E2.INT_SAMPLER_2D_ARRAY, E2.UNSIGNED_INT_SAMPLER_2D, E2.UNSIGNED_INT_SAMPLER_3D,
        E2.UNSIGNED_INT_SAMPLER_CUBE, E2.UNSIGNED_INT_SAMPLER_2D_ARRAY)},
}  # fmt: skip
SAMPLER_TYPES = frozenset({E.SAMPLER_2D, E.SAMPLER_CUBE})
_INDEXED = re.compile(r"(.*)\[(\d+)\]")


def _compiler() -> tuple[Callable[..., Any], Callable[..., Any]]:
    """The compiler's two entry points (tests replace this function)."""
    from pywebgl.glsl import compile_shader, link_program

    return compile_shader, link_program


class ProgramAPI:
    # -- shaders ---------------------------------------------------------------------------
    def _shader_ok(self: Any, shader: Any) -> bool:
        return self._check_object(shader, WebGLShader, "shader", alive_ok=True)

    def _program_ok(self: Any, program: Any) -> bool:
        return self._check_object(program, WebGLProgram, "program", alive_ok=True)

    def shaderSource(self: Any, shader: WebGLShader, source: str) -> None:
        if not isinstance(source, str):
            raise TypeError("shaderSource: source must be a string")
        if self._shader_ok(shader):
            shader._source = source

    def getShaderSource(self: Any, shader: WebGLShader) -> str | None:
        return shader._source if self._shader_ok(shader) else None

    def compileShader(self: Any, shader: WebGLShader) -> None:
        if not self._shader_ok(shader):
            return
        from pywebgl.glsl.interface import CompiledShader

        stage = "vertex" if shader._type == E.VERTEX_SHADER else "fragment"
        try:
            compile_shader, _ = _compiler()
            result = compile_shader(
                shader._source, stage, extensions=self._shader_extensions(),
                **self._compile_options(compile_shader),
            )
        except Exception as exc:  # noqa: BLE001 - compileShader never raises
            result = CompiledShader(stage, False, f"ERROR: internal compiler error: {exc}\n")
        shader._compiled = result

    def _compile_options(self: Any, compile_shader: Callable[..., Any]) -> dict[str, Any]:
        """Keyword arguments for the compiler beyond source, stage and extensions (a WebGL 2
        context asks for GLSL ES 3.00: context_webgl2.py)."""
        return {}

    def getShaderParameter(self: Any, shader: WebGLShader, pname: int) -> Any:
        if not self._shader_ok(shader):
            return None
        p = V.to_int(pname)
        if p == E.SHADER_TYPE:
            return shader._type
        if p == E.DELETE_STATUS:
            return shader._deleted
        if p == E.COMPILE_STATUS:
            return bool(shader._compiled is not None and shader._compiled.ok)
        if p == COMPLETION_STATUS_KHR and self._extension_enabled("KHR_parallel_shader_compile"):
            return True
        self._error(E.INVALID_ENUM, "getShaderParameter: pname")
        return None

    def getShaderInfoLog(self: Any, shader: WebGLShader) -> str | None:
        if not self._shader_ok(shader):
            return None
        return "" if shader._compiled is None else shader._compiled.info_log

    def getShaderPrecisionFormat(
        self: Any, shadertype: int, precisiontype: int
    ) -> WebGLShaderPrecisionFormat | None:
        st, pt = V.to_int(shadertype), V.to_int(precisiontype)
        if st not in (E.VERTEX_SHADER, E.FRAGMENT_SHADER):
            self._error(E.INVALID_ENUM, "getShaderPrecisionFormat: shadertype")
            return None
        # Every precision runs as float32 / int32 in the NumPy kernels.
        if pt in (E.LOW_FLOAT, E.MEDIUM_FLOAT, E.HIGH_FLOAT):
            return WebGLShaderPrecisionFormat(127, 127, 23)
        if pt in (E.LOW_INT, E.MEDIUM_INT, E.HIGH_INT):
            return WebGLShaderPrecisionFormat(31, 30, 0)
        self._error(E.INVALID_ENUM, "getShaderPrecisionFormat: precisiontype")
        return None

    # -- attachment ------------------------------------------------------------------------
    def attachShader(self: Any, program: WebGLProgram, shader: WebGLShader) -> None:
        if not self._program_ok(program) or not self._check_object(shader, WebGLShader, "shader"):
            return
        if shader in program._shaders:
            self._error(E.INVALID_OPERATION, "attachShader: already attached")
            return
        if any(s._type == shader._type for s in program._shaders):  # WebGL 1.0 5.14.9
            self._error(E.INVALID_OPERATION, "attachShader: a shader of this type is attached")
            return
        program._shaders.append(shader)
        shader._attach_count += 1

    def detachShader(self: Any, program: WebGLProgram, shader: WebGLShader) -> None:
        if not self._program_ok(program) or not self._shader_ok(shader):
            return
        if shader not in program._shaders:
            self._error(E.INVALID_OPERATION, "detachShader: not attached")
            return
        program._shaders.remove(shader)
        shader._attach_count -= 1

    def getAttachedShaders(self: Any, program: WebGLProgram) -> list[WebGLShader] | None:
        return list(program._shaders) if self._program_ok(program) else None

    # -- linking ----------------------------------------------------------------------------
    def bindAttribLocation(self: Any, program: WebGLProgram, index: int, name: str) -> None:
        if not isinstance(name, str):
            raise TypeError("bindAttribLocation: name must be a string")
        i = V.to_int(index)
        if not self._program_ok(program):
            return
        if i < 0 or i >= limits.MAX_VERTEX_ATTRIBS:
            self._error(E.INVALID_VALUE, "bindAttribLocation: index")
            return
        if V.name_error(name):
            self._error(E.INVALID_VALUE, "bindAttribLocation: invalid name")
            return
        if name.startswith("gl_") or V.is_reserved_name(name):
            self._error(E.INVALID_OPERATION, "bindAttribLocation: reserved name")
            return
        program._attrib_bindings[name] = i

    def linkProgram(self: Any, program: WebGLProgram) -> None:
        if not self._program_ok(program):
            return
        program._link_generation += 1
        program._validate_status = False
        shaders = {s._type: s for s in program._shaders}
        vs, fs = shaders.get(E.VERTEX_SHADER), shaders.get(E.FRAGMENT_SHADER)
        result: LinkResult
        if vs is None or fs is None:
            result = LinkResult(False, "ERROR: a vertex and a fragment shader must be attached\n")
        elif not (vs._compiled and vs._compiled.ok and fs._compiled and fs._compiled.ok):
            result = LinkResult(False, "ERROR: attached shaders must compile successfully\n")
        else:
            try:
                _, link_program = _compiler()
                result = link_program(vs._compiled, fs._compiled, dict(program._attrib_bindings))
            except Exception as exc:  # noqa: BLE001 - linkProgram never raises
                result = LinkResult(False, f"ERROR: internal linker error: {exc}\n")
        if program._in_use and not result.ok and program._kept_executable is None:
            if program._link_status and program._link is not None:
                program._kept_executable = (program._link, program._uniform_values)
        elif result.ok:
            program._kept_executable = None  # a successful relink is used at once
        program._link_status = bool(result.ok)
        program._info_log = result.info_log
        if result.ok:
            program._link = result
            program._uniform_values = {
                slot.base_name: _zero_uniform(slot) for slot in result.uniforms
            }
        else:
            program._link = LinkResult(False, result.info_log)
            program._uniform_values = {}

    def useProgram(self: Any, program: WebGLProgram | None) -> None:
        if program is not None:
            if not self._check_object(program, WebGLProgram, "program", bind=True):
                return
            if not program._link_status:
                self._error(E.INVALID_OPERATION, "useProgram: program not linked")
                return
        old = self._program.current
        if old is not None:
            old._kept_executable = None  # useProgram replaces whatever executable was in use
        if old is not None and old is not program:
            old._in_use = False
            if old._deleted:
                self._free_program(old)
        if program is not None:
            program._in_use = True
        self._program.current = program

    def validateProgram(self: Any, program: WebGLProgram) -> None:
        if self._program_ok(program):
            program._validate_status = program._link_status and self._sampler_conflict(
                program._link, program._uniform_values
            ) is None

    @staticmethod
    def _executable(program: WebGLProgram | None) -> tuple[LinkResult, dict] | None:
        """The executable a draw with ``program`` current runs: the last successful link,
        kept even after a failed relink of the current program (ES 2.0.25 2.10.3)."""
        if program is None:
            return None
        if program._kept_executable is not None:
            return program._kept_executable
        if program._link_status and program._link is not None:
            return program._link, program._uniform_values
        return None

    @staticmethod
    def _sampler_conflict(link: LinkResult | None, values: dict) -> int | None:
        """A texture unit two samplers of different types use (ES 2.0.25 section 2.10.5)."""
        if link is None:
            return None
        seen: dict[int, int] = {}
        for slot in link.uniforms:
            if slot.gl_type in SAMPLER_TYPES:
                for unit in values[slot.base_name].reshape(-1).tolist():
                    if seen.setdefault(unit, slot.gl_type) != slot.gl_type:
                        return unit
        return None

    def getProgramParameter(self: Any, program: WebGLProgram, pname: int) -> Any:
        if not self._program_ok(program):
            return None
        p = V.to_int(pname)
        link = program._link
        if p == E.DELETE_STATUS:
            return program._deleted
        if p == E.LINK_STATUS:
            return program._link_status
        if p == E.VALIDATE_STATUS:
            return program._validate_status
        if p == E.ATTACHED_SHADERS:
            return len(program._shaders)
        if p == E.ACTIVE_ATTRIBUTES:
            return 0 if link is None else len(link.attributes)
        if p == E.ACTIVE_UNIFORMS:
            return 0 if link is None else len(link.uniforms)
        if p == COMPLETION_STATUS_KHR and self._extension_enabled("KHR_parallel_shader_compile"):
            return True
        self._error(E.INVALID_ENUM, "getProgramParameter: pname")
        return None

    def getProgramInfoLog(self: Any, program: WebGLProgram) -> str | None:
        return program._info_log if self._program_ok(program) else None

    # -- reflection ---------------------------------------------------------------------------
    def getActiveAttrib(self: Any, program: WebGLProgram, index: int) -> WebGLActiveInfo | None:
        if not self._program_ok(program):
            return None
        i = V.to_int(index)
        attrs = [] if program._link is None else program._link.attributes
        if i < 0 or i >= len(attrs):
            self._error(E.INVALID_VALUE, "getActiveAttrib: index")
            return None
        a = attrs[i]
        return WebGLActiveInfo(a.name, a.size, a.gl_type)

    def getActiveUniform(self: Any, program: WebGLProgram, index: int) -> WebGLActiveInfo | None:
        if not self._program_ok(program):
            return None
        i = V.to_int(index)
        slots = [] if program._link is None else program._link.uniforms
        if i < 0 or i >= len(slots):
            self._error(E.INVALID_VALUE, "getActiveUniform: index")
            return None
        s = slots[i]
        return WebGLActiveInfo(s.name, s.size, s.gl_type)

    def _query_name(self: Any, program: Any, name: Any, fn: str) -> bool:
        if not isinstance(name, str):
            raise TypeError(f"{fn}: name must be a string")
        if not self._program_ok(program):
            return False
        if V.name_error(name):
            self._error(E.INVALID_VALUE, f"{fn}: invalid name")
            return False
        if not program._link_status:
            self._error(E.INVALID_OPERATION, f"{fn}: program not linked")
            return False
        return True

    def getAttribLocation(self: Any, program: WebGLProgram, name: str) -> int:
        if not self._query_name(program, name, "getAttribLocation"):
            return -1
        if V.is_reserved_name(name) or name.startswith("gl_"):
            return -1
        for a in program._link.attributes:
            if a.name == name:
                return a.location
        return -1

    def getUniformLocation(
        self: Any, program: WebGLProgram, name: str
    ) -> WebGLUniformLocation | None:
        if not self._query_name(program, name, "getUniformLocation"):
            return None
        if V.is_reserved_name(name) or name.startswith("gl_"):
            return None
        # uniform block members have no location (ES 3.0.6 section 2.12.6): they come from
        # the bound uniform buffer
        slots = [s for s in program._link.uniforms if getattr(s, "block_index", -1) < 0]
        for slot in slots:
            if slot.base_name == name:
                return WebGLUniformLocation(program, slot, 0, program._link_generation)
        m = _INDEXED.fullmatch(name)
        if m is not None:
            base, idx = m.group(1), int(m.group(2))
            for slot in slots:
                if slot.base_name == base and slot.is_array and idx < slot.size:
                    return WebGLUniformLocation(program, slot, idx, program._link_generation)
        return None

    def getUniform(self: Any, program: WebGLProgram, location: WebGLUniformLocation) -> Any:
        if not isinstance(location, WebGLUniformLocation):
            raise TypeError("getUniform: location must be a WebGLUniformLocation")
        if not self._program_ok(program):
            return None
        if (
            location._program is not program
            or location._generation != program._link_generation
            or not program._link_status
        ):
            self._error(E.INVALID_OPERATION, "getUniform: location not valid for program")
            return None
        slot = location._slot
        value = program._uniform_values[slot.base_name][location._index]
        cat, n = _CATEGORY[slot.gl_type]
        if cat == "float":
            return float(value) if n == 1 else value.astype(np.float32).copy()
        if cat in ("int", "sampler"):
            return int(value) if n == 1 else value.astype(np.int32).copy()
        if cat == "bool":
            return bool(value) if n == 1 else [bool(v) for v in value]
        return value.astype(np.float32).reshape(-1).copy()  # mat: column-major

    # -- uniform setters (WebGL 1.0 section 5.14.10, ES 2.0.25 section 2.10.4) ------------------
    def _set_uniform(
        self: Any, location: Any, kind: str, n: int, values: np.ndarray, vector_call: bool
    ) -> None:
        if location is None:
            return  # WebGL: a null location is silently ignored
        if not isinstance(location, WebGLUniformLocation):
            raise TypeError("uniform*: location must be a WebGLUniformLocation or None")
        if location._context is not self:
            self._error(E.INVALID_OPERATION, "uniform*: location from another context")
            return
        cur = self._program.current
        if cur is None or location._program is not cur:
            self._error(E.INVALID_OPERATION, "uniform*: location is not from the current program")
            return
        if location._generation != cur._link_generation:
            self._error(E.INVALID_OPERATION, "uniform*: location from before the last link")
            return
        slot: UniformSlot = location._slot
        cat, comps = _CATEGORY[slot.gl_type]
        # kinds: "f", "i", "u" (WebGL 2 uniform*ui), "m" (square n x n), "mCR" (WebGL 2)
        elem = n * n if kind == "m" else n
        if vector_call and (values.size == 0 or values.size % elem):
            self._error(E.INVALID_VALUE, "uniform*v: array length not a multiple of the type")
            return
        if kind == "m":
            ok = cat == "mat" and comps == n
        elif kind.startswith("m"):
            ok = cat == kind
        elif kind == "f":
            ok = cat in ("float", "bool") and comps == n
        elif kind == "u":  # ES 3.0.6 section 2.12.6: Uniform*ui loads uint and bool
            ok = cat in ("uint", "bool") and comps == n
        else:
            ok = (cat in ("int", "bool") and comps == n) or (cat == "sampler" and n == 1)
        if not ok:
            self._error(E.INVALID_OPERATION, "uniform*: setter does not match the uniform type")
            return
        count = values.size // elem
        if count > 1 and not slot.is_array:
            self._error(E.INVALID_OPERATION, "uniform*v: several values for a non-array")
            return
        if cat == "sampler" and (
            (values < 0).any() or (values >= limits.MAX_COMBINED_TEXTURE_IMAGE_UNITS).any()
        ):
            self._error(E.INVALID_VALUE, "uniform1i: sampler unit out of range")
            return
        old = cur._uniform_values[slot.base_name]
        k = min(count, slot.size - location._index)
        shape, _dtype = UNIFORM_LAYOUT[slot.gl_type]
        block = values[: k * elem]
        if cat == "bool":
            block = (block != 0).astype(np.int32)
        if k == old.shape[0]:  # the whole uniform (a non-array, the common case): no merge
            new = block.reshape(old.shape).astype(old.dtype)
        else:
            new = old.copy()
            new[location._index : location._index + k] = block.reshape((k, *shape))
        cur._uniform_values[slot.base_name] = new  # copy-on-write: draw snapshots keep theirs

    def _uf(self: Any, location: Any, n: int, *xs: Any) -> None:
        with np.errstate(over="ignore"):  # doubles beyond float32 become +-inf, as in JS
            vals = np.array([V.to_float(x) for x in xs], dtype=np.float32)
        self._set_uniform(location, "f", n, vals, False)

    def _ui(self: Any, location: Any, n: int, *xs: Any) -> None:
        vals = np.array([V.to_int(x) for x in xs], dtype=np.int64).astype(np.int32)
        self._set_uniform(location, "i", n, vals, False)

    def uniform1f(self: Any, location: Any, x: float) -> None:
        self._uf(location, 1, x)

    def uniform2f(self: Any, location: Any, x: float, y: float) -> None:
        self._uf(location, 2, x, y)

    def uniform3f(self: Any, location: Any, x: float, y: float, z: float) -> None:
        self._uf(location, 3, x, y, z)

    def uniform4f(self: Any, location: Any, x: float, y: float, z: float, w: float) -> None:
        self._uf(location, 4, x, y, z, w)

    def uniform1i(self: Any, location: Any, x: int) -> None:
        self._ui(location, 1, x)

    def uniform2i(self: Any, location: Any, x: int, y: int) -> None:
        self._ui(location, 2, x, y)

    def uniform3i(self: Any, location: Any, x: int, y: int, z: int) -> None:
        self._ui(location, 3, x, y, z)

    def uniform4i(self: Any, location: Any, x: int, y: int, z: int, w: int) -> None:
        self._ui(location, 4, x, y, z, w)

    def uniform1fv(self: Any, location: Any, v: Any) -> None:
        self._set_uniform(location, "f", 1, V.float_sequence(v), True)

    def uniform2fv(self: Any, location: Any, v: Any) -> None:
        self._set_uniform(location, "f", 2, V.float_sequence(v), True)

    def uniform3fv(self: Any, location: Any, v: Any) -> None:
        self._set_uniform(location, "f", 3, V.float_sequence(v), True)

    def uniform4fv(self: Any, location: Any, v: Any) -> None:
        self._set_uniform(location, "f", 4, V.float_sequence(v), True)

    def uniform1iv(self: Any, location: Any, v: Any) -> None:
        self._set_uniform(location, "i", 1, V.int_sequence(v), True)

    def uniform2iv(self: Any, location: Any, v: Any) -> None:
        self._set_uniform(location, "i", 2, V.int_sequence(v), True)

    def uniform3iv(self: Any, location: Any, v: Any) -> None:
        self._set_uniform(location, "i", 3, V.int_sequence(v), True)

    def uniform4iv(self: Any, location: Any, v: Any) -> None:
        self._set_uniform(location, "i", 4, V.int_sequence(v), True)

    def _uniform_matrix(self: Any, location: Any, n: int, transpose: Any, value: Any) -> None:
        vals = V.float_sequence(value)
        if location is not None and V.to_bool(transpose):
            self._error(E.INVALID_VALUE, "uniformMatrix*fv: transpose must be false")
            return
        self._set_uniform(location, "m", n, vals, True)

    def uniformMatrix2fv(self: Any, location: Any, transpose: bool, value: Any) -> None:
        self._uniform_matrix(location, 2, transpose, value)

    def uniformMatrix3fv(self: Any, location: Any, transpose: bool, value: Any) -> None:
        self._uniform_matrix(location, 3, transpose, value)

    def uniformMatrix4fv(self: Any, location: Any, transpose: bool, value: Any) -> None:
        self._uniform_matrix(location, 4, transpose, value)


def _zero_uniform(slot: UniformSlot) -> np.ndarray:
    shape, dtype = UNIFORM_LAYOUT[slot.gl_type]
    return np.zeros((max(slot.size, 1), *shape), dtype=dtype)
