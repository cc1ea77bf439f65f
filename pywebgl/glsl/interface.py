"""The seam between the GLSL compiler and its two users: the API layer and the pipeline.

The API layer (``pywebgl.webgl.context``) calls exactly two functions of ``pywebgl.glsl``::

    compile_shader(source: str, stage: "vertex" | "fragment",
                   extensions: frozenset[str] = frozenset()) -> CompiledShader
    link_program(vertex: CompiledShader, fragment: CompiledShader,
                 attrib_bindings: dict[str, int]) -> LinkResult

``extensions`` names the WebGL extensions the context has enabled with ``getExtension``
(e.g. ``"OES_standard_derivatives"``); a shader's ``#extension`` directive for one not
enabled fails as the WebGL spec says.

Everything the API layer answers (``getShaderParameter``, ``getShaderInfoLog``,
``getActiveAttrib``, ``getActiveUniform``, ``getUniformLocation``, ``getUniform``) comes
from the dataclasses below; the API layer never looks inside the compiler.

The pipeline runs a linked program through the ``Executable`` protocol, one call per batch
of lanes (vertices or fragments).  Data layout of every GLSL value inside a kernel
(lanes first, C-contiguous):

    float/int/bool scalar  -> shape (n,)        float32 / int32 / bool
    vecN / ivecN / bvecN   -> shape (n, N)
    matC (C columns)       -> shape (n, C, C)   m[:, col, row]  (column major like GLSL)
    matCxR (GLSL ES 3.00)  -> shape (n, C, R)

Uniform values (stored by the API layer, passed in per draw) use the same layout without the
lane axis and with a leading array axis: a uniform of type T and array size S (S = 1 for a
non-array) is ``np.ndarray`` of shape ``(S, *shape(T))``; float types float32, int/bool and
sampler types int32 (bool as 0/1; a sampler's value is its texture unit).  Kernels broadcast
them against lane arrays.

Attributes arrive as float32 arrays of shape (n, 4) per location (the pipeline's vertex fetch
expands size 1-3 arrays with the spec's (0, 0, 0, 1) defaults); a matC attribute occupies C
consecutive locations, column c at location+c.  A GLSL ES 3.00 int/uint input may arrive as
an int32/uint32 (n, 4) array instead (vertexAttribIPointer data: exact beyond 2**24); float32
values are converted (truncated) to the input's type.

Varyings travel packed: one float32 array (n, V) where V = ``sum(v.components for v in
varyings)``; ``VaryingSlot.offset`` says where each starts (a mat3 varying is 9 floats,
column-major; an array ``vec2 v[3]`` is 6 floats).  The rasterizer interpolates the whole
(n, V) block at once and hands the fragment kernel the same layout.

Fragments come in 2x2 quads when the shader needs screen-space derivatives (the pipeline
decides: ``uses_derivatives``, or ``uses_implicit_lod`` with a bound texture whose level of
detail matters, i.e. mipmapped or min filter != mag filter): lane 4q+0 is pixel (x, y),
4q+1 is (x+1, y), 4q+2 is (x, y+1), 4q+3 is (x+1, y+1), with x, y even; lanes outside the
primitive are helper lanes (shaded, never written).  Then ``dFdx(v)`` is ``v[4q+1]-v[4q]``
and ``dFdy(v)`` is ``v[4q+2]-v[4q]`` for all four lanes of the quad ("coarse" derivatives, as
Chromium's SwiftShader computes them), and implicit-LOD texture lookups pass those coordinate
derivatives to the sampler.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, Protocol

import numpy as np

Stage = Literal["vertex", "fragment"]

# GL type enums for reflection (WebGL 1.0 IDL values).
GL_FLOAT = 0x1406
GL_FLOAT_VEC2 = 0x8B50
GL_FLOAT_VEC3 = 0x8B51
GL_FLOAT_VEC4 = 0x8B52
GL_INT = 0x1404
GL_INT_VEC2 = 0x8B53
GL_INT_VEC3 = 0x8B54
GL_INT_VEC4 = 0x8B55
GL_BOOL = 0x8B56
GL_BOOL_VEC2 = 0x8B57
GL_BOOL_VEC3 = 0x8B58
GL_BOOL_VEC4 = 0x8B59
GL_FLOAT_MAT2 = 0x8B5A
GL_FLOAT_MAT3 = 0x8B5B
GL_FLOAT_MAT4 = 0x8B5C
GL_SAMPLER_2D = 0x8B5E
GL_SAMPLER_CUBE = 0x8B60

# GLSL type name -> (GL enum, shape without lane axis, numpy dtype name)
BASIC_TYPES: dict[str, tuple[int, tuple[int, ...], str]] = {
    "float": (GL_FLOAT, (), "float32"),
    "vec2": (GL_FLOAT_VEC2, (2,), "float32"),
    "vec3": (GL_FLOAT_VEC3, (3,), "float32"),
    "vec4": (GL_FLOAT_VEC4, (4,), "float32"),
    "int": (GL_INT, (), "int32"),
    "ivec2": (GL_INT_VEC2, (2,), "int32"),
    "ivec3": (GL_INT_VEC3, (3,), "int32"),
    "ivec4": (GL_INT_VEC4, (4,), "int32"),
    "bool": (GL_BOOL, (), "int32"),
    "bvec2": (GL_BOOL_VEC2, (2,), "int32"),
    "bvec3": (GL_BOOL_VEC3, (3,), "int32"),
    "bvec4": (GL_BOOL_VEC4, (4,), "int32"),
    "mat2": (GL_FLOAT_MAT2, (2, 2), "float32"),
    "mat3": (GL_FLOAT_MAT3, (3, 3), "float32"),
    "mat4": (GL_FLOAT_MAT4, (4, 4), "float32"),
    "sampler2D": (GL_SAMPLER_2D, (), "int32"),
    "samplerCube": (GL_SAMPLER_CUBE, (), "int32"),
}
# GLSL ES 3.00 (WebGL 2.0 IDL values): uint values are uint32 arrays, samplers int32 units.
BASIC_TYPES.update({
    "uint": (0x1405, (), "uint32"),
    "uvec2": (0x8DC6, (2,), "uint32"),
    "uvec3": (0x8DC7, (3,), "uint32"),
    "uvec4": (0x8DC8, (4,), "uint32"),
    "sampler3D": (0x8B5F, (), "int32"),
    "sampler2DShadow": (0x8B62, (), "int32"),
    "sampler2DArray": (0x8DC1, (), "int32"),
    "sampler2DArrayShadow": (0x8DC4, (), "int32"),
    "samplerCubeShadow": (0x8DC5, (), "int32"),
    "isampler2D": (0x8DCA, (), "int32"),
    "isampler3D": (0x8DCB, (), "int32"),
    "isamplerCube": (0x8DCC, (), "int32"),
    "isampler2DArray": (0x8DCF, (), "int32"),
    "usampler2D": (0x8DD2, (), "int32"),
    "usampler3D": (0x8DD3, (), "int32"),
    "usamplerCube": (0x8DD4, (), "int32"),
    "usampler2DArray": (0x8DD7, (), "int32"),
    # matCxR: C columns of R rows, m[:, col, row] like the square ones
    "mat2x3": (0x8B65, (2, 3), "float32"),
    "mat2x4": (0x8B66, (2, 4), "float32"),
    "mat3x2": (0x8B67, (3, 2), "float32"),
    "mat3x4": (0x8B68, (3, 4), "float32"),
    "mat4x2": (0x8B69, (4, 2), "float32"),
    "mat4x3": (0x8B6A, (4, 3), "float32"),
})


@dataclass(frozen=True)
class VariableInfo:
    """A global interface variable of one shader (attribute, uniform or varying)."""

    name: str  # declared name, e.g. "uLights" (struct uniforms are flattened at link time)
    type_name: str  # GLSL type name: "vec3", "mat4", "sampler2D", or a struct name
    array_size: int  # 1 for non-arrays
    precision: str | None  # "lowp" | "mediump" | "highp" | None (bool, structs)
    statically_used: bool
    invariant: bool = False


@dataclass
class CompiledShader:
    """Result of ``compile_shader``.  ``ok`` is COMPILE_STATUS."""

    stage: Stage
    ok: bool
    info_log: str  # "" when there is nothing to say; driver style lines otherwise
    attributes: list[VariableInfo] = field(default_factory=list)
    uniforms: list[VariableInfo] = field(default_factory=list)
    varyings: list[VariableInfo] = field(default_factory=list)
    # Opaque to the API layer: the checked, typed program the linker consumes.
    unit: object | None = None
    version: int = 100  # GLSL ES version that compiled: 100, or 300 for "#version 300 es"


@dataclass(frozen=True)
class ActiveAttribute:
    """One entry of getActiveAttrib; ``location`` is the first location it occupies."""

    name: str
    gl_type: int
    size: int
    location: int
    locations_used: int  # 1, or C for a matC attribute


@dataclass(frozen=True)
class UniformSlot:
    """One active uniform as getActiveUniform lists it (GL naming, ES 2.0 section 2.10.4).

    A struct or array of structs is flattened into one slot per basic-type leaf:
    ``light.color``, ``lights[1].pos``.  An array of a basic type is one slot whose
    ``name`` ends in ``[0]`` (``weights[0]``) and whose ``size`` is the array length;
    ``base_name`` is the name without that suffix (``weights``) — the key of its value in
    the ``uniforms`` mapping passed to the kernels.  getUniformLocation accepts
    ``base_name``, ``base_name + "[0]"`` and ``base_name + "[i]"`` for i < size.
    """

    name: str
    base_name: str
    gl_type: int
    type_name: str
    size: int
    is_array: bool
    # GLSL ES 3.00 uniform block members (ES 3.0.6 section 2.12.6, getActiveUniforms): the
    # index of their block in ``LinkResult.active_blocks`` and their std140 layout in bytes;
    # -1 (and False) for the default block's uniforms, which have locations instead
    block_index: int = -1
    block_offset: int = -1
    array_stride: int = -1
    matrix_stride: int = -1
    row_major: bool = False


@dataclass(frozen=True)
class UniformBlock:
    """One active uniform block as the WebGL 2 queries list it.  An instance array
    ``uniform B { ... } b[2]`` is two blocks, ``B[0]`` and ``B[1]``, sharing the active
    uniforms ``B.m`` (the kernels read ``B[0].m`` / ``B[1].m``).  Every std140 block and all its
    members are active, as in ANGLE (only ``packed`` blocks, which WebGL 2.0 forbids, may be
    optimised away)."""

    name: str
    data_size: int  # UNIFORM_BLOCK_DATA_SIZE (std140)
    uniform_indices: tuple[int, ...]  # its members' indices into LinkResult.uniforms
    vertex: bool  # declared by the vertex shader (UNIFORM_BLOCK_REFERENCED_BY_VERTEX_SHADER)
    fragment: bool
    # what the draw decodes from the bound buffer: (the kernels' ``uniforms`` key, e.g.
    # "B.m" or "B[1].m", without an array's "[0]"; its ``blocks_es3.BlockMember`` layout)
    members: tuple = ()


@dataclass(frozen=True)
class VaryingSlot:
    name: str
    type_name: str
    array_size: int
    components: int  # floats this varying takes in the packed block
    offset: int  # first column in the packed (n, V) block
    # GLSL ES 3.00 ``flat``: not interpolated, every fragment of a primitive takes the
    # provoking vertex's value (the last vertex, ES 3.0 section 2.18) -- and int/uint
    # varyings travel as their bit patterns in these float32 columns, so the rasterizer
    # must copy them, never compute with them
    flat: bool = False


class Sampler(Protocol):
    """What a texture lookup calls (implemented by ``pywebgl.pipeline.sampler``).

    ``coords``: (n, 2) for 2D, (n, 3) direction for cube maps, float32.  Level of detail:
    ``lod`` (n,) explicit (texture2DLod / textureCubeLod, and 0 for implicit lookups in a
    vertex shader), else ``ddx``/``ddy`` — the screen-space derivatives of ``coords``
    (same shape) from which the sampler computes lambda (ES 2.0.25 section 3.7.7) — plus
    an optional ``bias`` (n,).  Returns float32 (n, 4) RGBA; an incomplete texture returns
    (0, 0, 0, 1).

    GLSL ES 3.00 (``runtime_es3``) uses the same call for every sampler type, with
    ``coords`` (n, 3) for 3D textures (s, t, r) and 2D arrays (s, t, layer: the layer
    unnormalised, the sampler rounds and clamps it, ES 3.0 section 3.8.10), and optional
    parts a WebGL 2 sampler implements to be exact:

    * ``size(level: int) -> tuple[int, ...]``: (width, height) of a 2D / cube level,
      (width, height, depth) of a 3D level, (width, height, layers) of a 2D array
      (textureSize; without it: zeros);
    * ``fetch(texels: (n, 2|3) int32, level: (n,) int32) -> (n, 4)``: texelFetch, the
      unfiltered texel (0 outside the level); without it the texel centre is sampled at
      ``lod=level`` (exact for NEAREST and LINEAR filters);
    * ``supports_offset = True`` and ``sample(..., offset=(n | 1, 2|3) int32)``: the
      textureOffset family's texel offset, applied at the selected level (without it the
      coordinate moves by offset / size(0));
    * ``supports_compare = True`` and ``sample(..., compare=(n,) float32)``: shadow
      samplers; the sampler applies TEXTURE_COMPARE_MODE/FUNC and returns the result in
      channel 0 (without it: ``ref <= texel.r``, i.e. COMPARE_REF_TO_TEXTURE with LEQUAL);
    * integer textures (isampler*/usampler*): return the texel values (float32 arrays
      holding integers, or int32/uint32); the kernel converts them to ivec4/uvec4.
    """

    def sample(
        self,
        coords: np.ndarray,
        *,
        lod: np.ndarray | None = None,
        ddx: np.ndarray | None = None,
        ddy: np.ndarray | None = None,
        bias: np.ndarray | None = None,
    ) -> np.ndarray: ...


@dataclass
class VertexOutput:
    position: np.ndarray  # (n, 4) float32 clip coordinates (gl_Position)
    point_size: np.ndarray | None  # (n,) float32 if the shader writes gl_PointSize
    varyings: np.ndarray  # (n, V) float32 packed per Executable.varyings


@dataclass
class FragmentOutput:
    color: np.ndarray  # (m, 4) float32, gl_FragColor / gl_FragData[0], unclamped
    kept: np.ndarray  # (m,) bool, False where the invocation executed `discard`
    # WEBGL_draw_buffers: (m, 4) float32 per fragment output (gl_FragData[i]); None: one
    # output, ``color`` (broadcast to every draw buffer when ``Executable.frag_outputs`` > 1)
    data: list[np.ndarray] | None = None
    depth: np.ndarray | None = None  # (m,) float32 gl_FragDepthEXT (EXT_frag_depth) or None


class Executable(Protocol):
    """The runnable part of a linked program.

    ``uniforms`` maps ``UniformSlot.base_name`` to its value array (layout above).
    ``samplers`` maps a sampler slot's ``base_name`` to one ``Sampler`` per array element.
    """

    varyings: list[VaryingSlot]
    writes_point_size: bool
    uses_derivatives: bool  # dFdx/dFdy/fwidth in the fragment shader
    uses_implicit_lod: bool  # texture2D/texture2DProj/textureCube in the fragment shader
    uses_frag_coord: bool
    uses_front_facing: bool
    uses_point_coord: bool
    may_discard: bool
    # optional (getattr with these defaults): fragment outputs the shader defines
    # (WEBGL_draw_buffers; default 1) and whether it writes gl_FragDepthEXT (default False)
    # frag_outputs: int
    # writes_frag_depth: bool
    # and which back end runs each stage (``glsl/backend.py``): backend: dict[str, str]
    # ({"vertex": "numpy", "fragment": "compiled"}), backend_reason: str
    # GLSL ES 3.00: which of "gl_VertexID" / "gl_InstanceID" the vertex shader reads (default
    # ()); the pipeline passes them as run_vertex(..., builtins=...)
    # vertex_builtins: tuple[str, ...]

    def run_vertex(
        self,
        attributes: dict[int, np.ndarray],  # location -> (n, 4) float32
        uniforms: dict[str, np.ndarray],
        samplers: dict[str, list[Sampler]],
        n: int,
        # GLSL ES 3.00: {"gl_VertexID": (n,) int32, "gl_InstanceID": (1,) or (n,) int32};
        # absent ones read 0 (optional: a WebGL 1 caller passes nothing)
        builtins: dict[str, np.ndarray] | None = None,
    ) -> VertexOutput: ...

    def run_fragment(
        self,
        varyings: np.ndarray,  # (m, V) float32
        frag_coord: np.ndarray,  # (m, 4) float32: window x+0.5, y+0.5, z, 1/w
        front_facing: np.ndarray,  # (m,) bool
        point_coord: np.ndarray | None,  # (m, 2) float32 for points, else None
        uniforms: dict[str, np.ndarray],
        samplers: dict[str, list[Sampler]],
        quads: bool,  # lanes are 2x2 quads (m % 4 == 0) and derivatives are meaningful
    ) -> FragmentOutput: ...


@dataclass
class LinkResult:
    """Result of ``link_program``.  ``ok`` is LINK_STATUS."""

    ok: bool
    info_log: str
    attributes: list[ActiveAttribute] = field(default_factory=list)
    uniforms: list[UniformSlot] = field(default_factory=list)
    executable: Executable | None = None
    # GLSL ES 3.00 uniform blocks of the program (``blocks_es3.BlockInfo``: name, size,
    # members with std140 offsets/strides), vertex shader's first, each name once; their
    # members' values go in ``uniforms`` under the GL names ("Block.member")
    uniform_blocks: list = field(default_factory=list)
    # the same blocks as the API layer lists them (``UniformBlock``; instance arrays per element)
    active_blocks: list[UniformBlock] = field(default_factory=list)
