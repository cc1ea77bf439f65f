"""Semantic analysis: scopes, types, constant expressions, WebGL's rules and Appendix A.

Walks the parsed tree once, annotating it in place (``ast`` docstring) and collecting
diagnostics.  Errors are reported per expression/statement and the walk continues with an
"error type" (None) that suppresses follow-on errors, so one shader can report several.

Rules enforced (GLSL ES 1.00 rev 17 unless noted):

* no implicit conversions (4.1.10); operator typing (5.9), constructors (5.4), swizzles (5.5),
  l-values (5.8), scoping incl. the for-init scope and parameter scope (4.2, 6.1);
* qualifiers: attribute (VS only; float/vec/mat), varying (float/vec/mat and arrays of them),
  uniform/attribute/varying only global, const needs a constant initializer, global
  initializers constant (4.3), no array initializers (4.1.9);
* reserved names: ``gl_``, ``webgl_``/``_webgl_`` prefixes (WebGL 1.0 section 6.17) and ``__``
  anywhere (3.8);
* default precision: a fragment shader must have a float precision in scope where a float type
  is declared (4.5.3);
* functions: prototypes/definitions agree, no redefinition, no overloading on return type only,
  built-ins may be overloaded but not redefined (6.1); recursion is forbidden (static call
  graph, Appendix A section 7 / WebGL); ``void main()`` required;
* Appendix A section 4 loops: ``for`` only, ``for (int|float i = c0; i relop c1; i++ | i-- | ++i
  | --i | i += c | i -= c)``, the index not assigned in the body nor passed to out/inout;
  ``while``/``do`` rejected;
* Appendix A section 5 indexing, as ANGLE's ValidateLimitations applies it for WebGL: every
  index expression must be a constant-index-expression (constants and loop indices) except
  when indexing a uniform in a vertex shader;
* ``gl_FragColor`` and ``gl_FragData`` not both written (3.8 of the ES 2.0 spec);
  derivatives need ``#extension GL_OES_standard_derivatives``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from pywebgl import limits

from . import ast
from .diagnostics import Sink
from .interface import VariableInfo
from .types import BASIC_ES100, BOOL, FLOAT, INT, VOID, StructDef, Type, vec_type

SWIZZLE_SETS = ("xyzw", "rgba", "stpq")
RELOPS = ("<", ">", "<=", ">=")
RESERVED_OPS = {"%", "<<", ">>", "&", "|", "^", "~", "%=", "<<=", ">>=", "&=", "|=", "^="}


MAX_STRUCT_NESTING = 4  # WebGL 1.0: structures nest at most 4 deep
MAX_ARRAY_SIZE = 1 << 28  # elements of one array dimension (the byte limits below bite first)
# ANGLE (ValidateTypeSizeLimitations): a private variable (local, global, const, varying,
# parameter; 4 bytes per scalar component) of 64 KiB or more fails to compile, and any
# variable of 2 GiB or more; uniforms are then limited at link time by the uniform vectors.
MAX_PRIVATE_VARIABLE_BYTES = 64 * 1024
MAX_CALL_STACK_DEPTH = 256  # ANGLE's limit on the static call depth
MAX_VARIABLE_BYTES = 2 * 1024 * 1024 * 1024


def struct_depth(sd: StructDef) -> int:
    """1 for a struct of basic fields, 1 + the deepest struct field otherwise."""
    return 1 + max((struct_depth(t.struct) for _, t in sd.fields if t.struct is not None),
                   default=0)


@dataclass(eq=False)
class Symbol:
    name: str
    type: Type
    storage: str  # 'local' | 'global' | 'const' | 'attribute' | 'uniform' | 'varying' | 'param'
    line: int = 0
    precision: str | None = None
    const_value: Any = None
    param_qual: str = ""  # 'in' | 'out' | 'inout' for parameters
    builtin: str = ""  # '' or 'in' | 'out' | 'uniform' | 'const' for gl_* variables
    uid: str = ""
    used: bool = False
    written: bool = False
    invariant: bool = False
    loop_index: bool = False
    is_global: bool = False
    readonly_param: bool = False  # const in
    interpolation: str = "smooth"  # GLSL ES 3.00 varyings: 'smooth' | 'flat'
    location: int | None = None  # GLSL ES 3.00 layout(location = N)
    uniform_key: str = ""  # GLSL ES 3.00 uniform block members: "Block.member"


@dataclass(eq=False)
class Function:
    name: str
    ret: Type
    params: list[tuple[str, Type, str | None]]  # (qualifier, type, name)
    line: int
    decl: ast.FunctionDecl | None = None  # the definition
    uid: str = ""
    calls: set = field(default_factory=set)  # Functions called
    globals_used: set = field(default_factory=set)
    param_syms: list[Symbol] = field(default_factory=list)
    discards: bool = False
    const_params: tuple | None = None  # which parameters are 'const in' (must match)
    has_prototype: bool = False  # a body-less declaration was seen

    def signature(self) -> tuple[str, ...]:
        return tuple(str(t) for _, t, _ in self.params)

    def describe(self) -> str:
        return f"{self.name}({', '.join(str(t) for _, t, _ in self.params)})"


@dataclass
class LoopPlan:
    index: Symbol
    start: Any  # python int/float
    relop: str
    limit: Any
    step: Any  # signed increment


@dataclass
class Unit:
    """The checked program of one shader: what ``CompiledShader.unit`` holds."""

    stage: str
    tree: ast.TranslationUnit
    globals: list[tuple[Symbol, ast.Expr | None]]
    functions: list[Function]  # reachable from main, callees first
    main: Function
    builtins_used: set[str]
    uses_derivatives: bool = False
    uses_implicit_lod: bool = False
    may_discard: bool = False
    writes_point_size: bool = False
    writes_frag_data: bool = False
    # WEBGL_draw_buffers: fragment outputs the shader defines (0 writes no colour; gl_FragData
    # with GL_EXT_draw_buffers, or gl_FragColor broadcast with it, define all of them)
    frag_outputs: int = 1
    frag_data_size: int = 1  # gl_FragData's array size (gl_MaxDrawBuffers)
    writes_frag_depth: bool = False  # EXT_frag_depth's gl_FragDepthEXT is written
    source_key: tuple = ()
    code: Any = None  # codegen product (set lazily)
    invariant_builtins: frozenset = frozenset()  # e.g. {"gl_Position"} (section 4.6.1)
    invariant_all: bool = False  # "#pragma STDGL invariant(all)" in a vertex shader (4.6.1)
    version: int = 100  # 300: GLSL ES 3.00 (check_es3.py)
    frag_outputs_es3: list = field(default_factory=list)  # 3.00 fragment ``out`` Symbols
    blocks: list = field(default_factory=list)  # 3.00 uniform blocks (blocks_es3.BlockInfo)


class Scope:
    def __init__(self, parent: Scope | None, kind: str = "block") -> None:
        self.parent = parent
        self.names: dict[str, Any] = {}  # Symbol | list[Function] | StructDef(type)
        self.types: dict[str, StructDef] = {}
        self.precision: dict[str, str] = {}
        self.kind = kind

    def lookup(self, name: str) -> Any:
        s: Scope | None = self
        while s is not None:
            if name in s.names:
                return s.names[name]
            s = s.parent
        return None

    def lookup_type(self, name: str) -> StructDef | None:
        s: Scope | None = self
        while s is not None:
            if name in s.types:
                return s.types[name]
            if name in s.names:  # a variable shadows the struct name
                return None
            s = s.parent
        return None

    def default_precision(self, kind: str) -> str | None:
        s: Scope | None = self
        while s is not None:
            if kind in s.precision:
                return s.precision[kind]
            s = s.parent
        return None


class _Abort(Exception):
    pass


class Checker:
    version = 100  # the GLSL ES version checked (check_es3.CheckerES3: 300)
    basic_types: frozenset[str] = BASIC_ES100  # built-in type names of that version

    def __init__(self, stage: str, extensions: dict[str, str], sink: Sink,
                 enabled: frozenset[str] = frozenset()) -> None:
        self.context_extensions = enabled
        self.stage = stage
        self.ext = extensions
        self.sink = sink
        self.globals_scope = Scope(None, "global")
        self.scope = self.globals_scope
        self.functions: dict[str, list[Function]] = {}
        self.current: Function | None = None
        self.uid_counter = 0
        self.loop_indices: list[Symbol] = []
        self.loop_depth = 0
        self.global_decls: list[tuple[Symbol, ast.Expr | None]] = []
        self.builtins_used: set[str] = set()
        self.uses_derivatives = False
        self.uses_implicit_lod = False
        self.writes_frag_color_line = 0
        self.writes_frag_data_line = 0
        self.uses_frag_output: dict[str, int] = {}  # gl_FragColor/gl_FragData -> first line
        self.interface: list[Symbol] = []
        self.struct_counter = 0
        self._install_builtins()

    # -- helpers ------------------------------------------------------------------------
    def err(self, line: int, token: str, message: str) -> None:
        self.sink.error(line, token, message)

    def new_uid(self, name: str) -> str:
        self.uid_counter += 1
        return f"v{self.uid_counter}_{name}"[:80]

    def push(self, kind: str = "block") -> None:
        self.scope = Scope(self.scope, kind)

    def pop(self) -> None:
        assert self.scope.parent is not None
        self.scope = self.scope.parent

    def builtin_lookup(self):  # noqa: ANN201 - (lookup, is_builtin) of the built-in table
        from .builtins import is_builtin, lookup

        return lookup, is_builtin

    def ext_on(self, glsl_name: str) -> bool:
        """Whether ``#extension glsl_name`` enabled it (enable, require or warn)."""
        beh = self.ext.get(glsl_name) or self.ext.get("all")
        return beh in ("enable", "require", "warn")

    def _install_builtins(self) -> None:
        g = self.globals_scope
        # WEBGL_draw_buffers: gl_MaxDrawBuffers (and gl_FragData's size) is MAX_DRAW_BUFFERS
        # once the context enabled the extension, fixed at compile time (conformance
        # webgl-draw-buffers: no directive needed); gl_FragData[i > 0] and the broadcast of
        # gl_FragColor need the shader's #extension GL_EXT_draw_buffers
        self.draw_buffers_on = self.stage == "fragment" and self.ext_on("GL_EXT_draw_buffers")
        self.frag_data_size = 1
        if self.draw_buffers_on or "WEBGL_draw_buffers" in self.context_extensions:
            self.frag_data_size = limits.MAX_DRAW_BUFFERS
        g.precision = {"int": "highp" if self.stage == "vertex" else "mediump",
                       "sampler2D": "lowp", "samplerCube": "lowp"}
        if self.stage == "vertex":
            g.precision["float"] = "highp"

        def var(name: str, tname: str, kind: str, prec: str | None = "highp",
                array: int | None = None, struct: StructDef | None = None) -> Symbol:
            t = Type(tname, struct, array)
            s = Symbol(name, t, "builtin", 0, prec, builtin=kind, uid="b_" + name,
                       is_global=True)
            g.names[name] = s
            return s

        consts = {
            "gl_MaxVertexAttribs": limits.MAX_VERTEX_ATTRIBS,
            "gl_MaxVertexUniformVectors": limits.MAX_VERTEX_UNIFORM_VECTORS,
            "gl_MaxVaryingVectors": limits.MAX_VARYING_VECTORS,
            "gl_MaxVertexTextureImageUnits": limits.MAX_VERTEX_TEXTURE_IMAGE_UNITS,
            "gl_MaxCombinedTextureImageUnits": limits.MAX_COMBINED_TEXTURE_IMAGE_UNITS,
            "gl_MaxTextureImageUnits": limits.MAX_TEXTURE_IMAGE_UNITS,
            "gl_MaxFragmentUniformVectors": limits.MAX_FRAGMENT_UNIFORM_VECTORS,
            "gl_MaxDrawBuffers": self.frag_data_size,
        }
        import numpy as np

        for name, value in consts.items():
            s = var(name, "int", "const", "mediump")
            s.storage = "const"
            s.const_value = np.array([value], dtype=np.int32)
        dr = StructDef("gl_DepthRangeParameters", [("near", FLOAT), ("far", FLOAT),
                                                   ("diff", FLOAT)])
        var("gl_DepthRange", "gl_DepthRangeParameters", "uniform", None, struct=dr)
        g.types["gl_DepthRangeParameters"] = dr
        if self.stage == "vertex":
            var("gl_Position", "vec4", "out")
            var("gl_PointSize", "float", "out", "mediump")
            # GL_ANGLE_multi_draw (WEBGL_multi_draw): read-only, a uniform of the draw
            from .builtins import MULTI_DRAW_EXTENSION

            beh = self.ext.get(MULTI_DRAW_EXTENSION) or self.ext.get("all")
            if beh in ("enable", "require", "warn"):
                var("gl_DrawID", "int", "uniform", "highp")
        else:
            var("gl_FragCoord", "vec4", "in", "mediump")
            var("gl_FrontFacing", "bool", "in", None)
            var("gl_PointCoord", "vec2", "in", "mediump")
            var("gl_FragColor", "vec4", "out", "mediump")
            var("gl_FragData", "vec4", "out", "mediump", array=self.frag_data_size)
            if self.ext_on("GL_EXT_frag_depth"):  # EXT_frag_depth: highp where available
                var("gl_FragDepthEXT", "float", "out", "highp")

    def frag_output_count(self) -> int:
        """How many draw buffers the shader writes: gl_FragData[0..size-1] when it uses
        gl_FragData, all of them when gl_FragColor broadcasts (GL_EXT_draw_buffers enabled:
        webgl-draw-buffers-broadcast-return), else 1 for gl_FragColor and 0 for neither."""
        if self.stage != "fragment":
            return 0
        if "gl_FragData" in self.uses_frag_output:
            return self.frag_data_size if self.draw_buffers_on else 1
        if "gl_FragColor" in self.uses_frag_output:
            return limits.MAX_DRAW_BUFFERS if self.draw_buffers_on else 1
        return 0

    # -- names --------------------------------------------------------------------------
    def check_name(self, name: str, line: int) -> None:
        if name.startswith("gl_"):
            self.err(line, name, "reserved built-in name")
        elif name.startswith("webgl_") or name.startswith("_webgl_"):
            self.err(line, name, "identifiers starting with webgl_ or _webgl_ are reserved "
                     "(WebGL)")
        elif "__" in name:
            self.err(line, name, "identifiers containing two consecutive underscores (__) are "
                     "reserved")

    def declare(self, name: str, obj: Any, line: int) -> bool:
        if name in self.scope.names or name in self.scope.types:
            prev = self.scope.names.get(name)
            if isinstance(prev, list) and isinstance(obj, list):
                return True
            self.err(line, name, "redefinition")
            return False
        # ES 1.00 section 4.2.6 / 6.1: a local may hide a function, but in the global scope
        # functions and variables share one name space
        self.scope.names[name] = obj
        return True

    # -- types --------------------------------------------------------------------------
    def resolve_type(self, spec: ast.TypeSpec) -> Type | None:
        if spec.struct is not None:
            sd = self.define_struct(spec.struct)
            t = Type(sd.name or f"__anon{self.struct_counter}", sd)
        elif spec.name in self.basic_types:
            t = Type(spec.name)
        else:
            sd = self.scope.lookup_type(spec.name)
            if sd is None:
                self.err(spec.line, spec.name, "undeclared type")
                return None
            t = Type(sd.name, sd)
        spec.resolved = t
        if spec.precision is not None:
            if t.kind not in ("float", "int", "uint", "sampler"):  # (uint: GLSL ES 3.00)
                self.err(spec.line, spec.precision, "precision qualifiers only apply to float, "
                         "int and sampler types")
        return t

    def define_struct(self, spec: ast.StructSpec) -> StructDef:
        if spec.resolved is not None:
            return spec.resolved
        self.struct_counter += 1
        sd = StructDef(spec.name, [], spec.line)
        spec.resolved = sd
        if spec.name:
            self.check_name(spec.name, spec.line)
        seen: set[str] = set()
        for ftspec, members in spec.fields:
            if ftspec.struct is not None:
                # (unreachable since the parser rejects embedded definitions as ANGLE does)
                if not ftspec.struct.name:
                    self.err(ftspec.line, "struct", "embedded struct definitions must be named")
            ft = self.resolve_type(ftspec)
            if ft is None:
                continue
            if ft.struct is not None and struct_depth(ft.struct) + 1 > MAX_STRUCT_NESTING:
                # WebGL 1.0 spec "Maximum Nesting of Structures"
                self.err(ftspec.line, members[0][0] if members else "",
                         f"Reference of struct type {ft.struct.name or '<anonymous>'} exceeds "
                         f"maximum allowed nesting level of {MAX_STRUCT_NESTING}")
                continue
            if ft.is_void:
                self.err(ftspec.line, "void", "illegal use of type 'void'")
                continue
            self.need_precision(ft, ftspec, ftspec.line)
            for mname, size, mline in members:
                self.check_name(mname, mline)
                if mname in seen:
                    self.err(mline, mname, "duplicate field name in structure")
                    continue
                seen.add(mname)
                mt = ft
                if size is not None:
                    n = self.array_size(size, mline)
                    if n is None:
                        continue
                    mt = ft.with_array(n)
                sd.fields.append((mname, mt))
                sd.precisions[mname] = self.precision_of(ft, ftspec)
        if spec.name:
            if spec.name in self.scope.types or spec.name in self.scope.names:
                self.err(spec.line, spec.name, "redefinition of struct")
            else:
                self.scope.types[spec.name] = sd
        return sd

    def array_size(self, e: ast.Expr, line: int) -> int | None:
        t = self.expr(e)
        if t is None:
            return None
        if t != INT or e.const is None:
            self.err(line, "", "array size must be a constant integer expression")
            return None
        n = int(e.const.reshape(-1)[0])
        if n <= 0:
            self.err(line, "", "array size must be greater than zero")
            return None
        if n > MAX_ARRAY_SIZE:
            self.err(line, "", f"array size too large (this implementation allows at most "
                     f"{MAX_ARRAY_SIZE} elements)")
            return None
        return n

    def need_precision(self, t: Type, spec: ast.TypeSpec | None, line: int) -> None:
        """Section 4.5.3: no default float precision in a fragment shader."""
        if self.stage != "fragment":
            return
        if t.element().kind == "float" and (spec is None or spec.precision is None):
            if self.scope.default_precision("float") is None:
                self.err(line, "", "No precision specified for (float)")

    def precision_of(self, t: Type, spec: ast.TypeSpec | None) -> str | None:
        if spec is not None and spec.precision is not None:
            return spec.precision
        k = t.element().kind
        if k == "float":
            return self.scope.default_precision("float")
        if k == "int":
            return self.scope.default_precision("int")
        if k == "sampler":
            return self.scope.default_precision(t.name)
        return None

    # -- translation unit ----------------------------------------------------------------
    def run(self, tree: ast.TranslationUnit) -> Unit | None:
        for d in tree.decls:
            try:
                self.external(d)
            except _Abort:
                pass
        deep = tree_too_deep(tree)
        if deep is not None:
            self.err(deep, "", "Expression too complex.")
        main = None
        for f in self.functions.get("main", []):
            if f.decl is not None:
                main = f
        if main is None:
            last = tree.decls[-1].line if tree.decls else 1
            self.err(last, "", "Missing main()")
            return None
        # static call graph: recursion and reachability
        order: list[Function] = []
        state: dict[int, int] = {}

        def visit(f: Function, chain: list[Function]) -> None:
            st = state.get(id(f), 0)
            if st == 1:
                cyc = [g.name for g in chain[chain.index(f):]] + [f.name]
                self.err(f.line, f.name, "Recursive function call in the following call chain: "
                         + " -> ".join(cyc))
                return
            if st == 2:
                return
            state[id(f)] = 1
            for g in sorted(f.calls, key=lambda x: x.line):
                if g.decl is None:
                    if from_main[0]:
                        self.err(f.line, g.name, f"function '{g.describe()}' is used but not "
                                 "defined")
                    continue
                visit(g, chain + [f])
            state[id(f)] = 2
            order.append(f)

        from_main = [True]
        visit(main, [])
        from_main[0] = False
        # recursion anywhere in the static call graph is an error, even in functions that
        # main never calls (ANGLE builds the call graph of every function)
        reachable = list(order)
        for fs in self.functions.values():
            for f in fs:
                if f.decl is not None and state.get(id(f), 0) == 0:
                    visit(f, [])
        order = reachable
        self.check_call_depth()
        for f in order:
            for g in f.calls:
                if g.discards:
                    f.discards = True
            for s in f.globals_used:
                s.used = True
        for f in order:  # second pass for discards through chains
            f.discards = f.discards or any(g.discards for g in f.calls)
        # ES 2.0.25 section 3.8.2 / ANGLE: any static use of both (reads too, in any function)
        if len(self.uses_frag_output) == 2:
            self.err(max(self.uses_frag_output.values()), "",
                     "cannot use both gl_FragData and gl_FragColor")
        return Unit(self.stage, tree, self.global_decls, order, main, self.builtins_used,
                    uses_derivatives=self.uses_derivatives,
                    uses_implicit_lod=self.uses_implicit_lod,
                    may_discard=main.discards,
                    writes_point_size="gl_PointSize" in self.builtins_written(order),
                    writes_frag_data=bool(self.writes_frag_data_line),
                    frag_outputs=self.frag_output_count(),
                    frag_data_size=self.frag_data_size,
                    writes_frag_depth="gl_FragDepthEXT" in self.builtins_written(order),
                    invariant_builtins=frozenset(
                        n for n, x in self.globals_scope.names.items()
                        if isinstance(x, Symbol) and x.builtin and x.invariant))

    def check_call_depth(self) -> None:
        """ANGLE: a function whose longest call chain (itself included, leaves being 1) is
        longer than MAX_CALL_STACK_DEPTH fails, reachable from main or not."""
        depth: dict[int, int] = {}
        for fs in self.functions.values():
            for root in fs:
                if root.decl is None or id(root) in depth:
                    continue
                stack: list[tuple[Function, bool]] = [(root, False)]
                while stack:
                    f, done = stack.pop()
                    if done:
                        depth[id(f)] = 1 + max((depth.get(id(g), 0) for g in f.calls
                                                if g.decl is not None), default=0)
                        if depth[id(f)] > MAX_CALL_STACK_DEPTH:
                            self.err(f.line, "", "Call stack too deep (larger than "
                                     f"{MAX_CALL_STACK_DEPTH}) in function: {f.name}")
                            return
                        continue
                    if id(f) in depth or depth.get(id(f)) == -1:
                        continue
                    depth[id(f)] = -1  # in progress (recursion is reported elsewhere)
                    stack.append((f, True))
                    stack.extend((g, False) for g in f.calls
                                 if g.decl is not None and id(g) not in depth)

    def builtins_written(self, order: list[Function]) -> set[str]:
        g = self.globals_scope.names
        return {n for n, s in g.items() if isinstance(s, Symbol) and s.builtin == "out" and
                s.written and s.used}

    def external(self, d: ast.Stmt) -> None:
        if isinstance(d, ast.FunctionDecl):
            self.function(d)
        elif isinstance(d, ast.PrecisionDecl):
            self.precision_decl(d)
        elif isinstance(d, ast.VarDecl):
            self.var_decl(d, is_global=True)
        elif isinstance(d, ast.StructDecl):
            self.resolve_type(d.type_spec)
        elif isinstance(d, ast.InvariantDecl):
            self.invariant_decl(d)
        else:
            self.err(d.line, "", "syntax error")

    def precision_decl(self, d: ast.PrecisionDecl) -> None:
        if d.type_name not in ("float", "int", "sampler2D", "samplerCube"):
            self.err(d.line, d.type_name, "illegal type argument for default precision "
                     "qualifier")
            return
        self.scope.precision[d.type_name] = d.precision

    def invariant_decl(self, d: ast.InvariantDecl) -> None:
        if self.scope is not self.globals_scope:
            self.err(d.line, "invariant", "invariant can only be used at global scope")
            return
        for name, line in d.names:
            s = self.scope.lookup(name)
            if not isinstance(s, Symbol):
                self.err(line, name, "undeclared identifier")
                continue
            ok = (s.storage == "varying" and self.stage == "vertex") or (
                s.builtin == "out" and s.name in ("gl_Position", "gl_PointSize")) or (
                s.storage == "varying" and self.stage == "fragment") or (
                s.builtin == "in" and s.name in ("gl_FragCoord", "gl_PointCoord")) or (
                s.name in ("gl_FragColor", "gl_FragData"))  # ANGLE accepts these outputs too
            if not ok:
                self.err(line, name, "invariant qualifier applied to a non-output variable")
                continue
            s.invariant = True

    # -- declarations ----------------------------------------------------------------------
    def var_decl(self, d: ast.VarDecl, is_global: bool) -> None:
        base = self.resolve_type(d.type_spec)
        if base is None or not self.decl_qualifiers_ok(d, base, is_global):
            for decl in d.declarators:  # declare anyway so uses do not cascade
                if decl.name not in self.scope.names:
                    self.scope.names[decl.name] = Symbol(decl.name, None, "local", decl.line)  # type: ignore[arg-type]
            return
        if not d.declarators:
            return
        self.declare_vars(d, base, is_global)

    def decl_qualifiers_ok(self, d: ast.VarDecl, base: Type, is_global: bool) -> bool:
        """Section 4.3 rules on a declaration's qualifier and type; reports and returns
        False when the declaration is unusable."""
        spec = d.type_spec
        q = d.qualifier
        empty_ok = bool(d.declarators)  # False: an empty declaration
        if not d.declarators and spec.struct is None:
            # an empty declaration ("uniform float;") declares nothing, but ANGLE still checks
            # its qualifier and the type's precision (fragment shader floats)
            self.need_precision(base, spec, d.line)
        if q in ("attribute", "uniform", "varying") and not is_global:
            self.err(d.line, q, f"{q} can only be declared at global scope")
            return False
        if d.invariant and q != "varying":
            self.err(d.line, "invariant", "invariant can only qualify varyings")
        if q == "attribute":
            if self.stage != "vertex":
                self.err(d.line, "attribute", "attributes can only be declared in vertex "
                         "shaders")
                return False
            if (base.kind in ("int", "bool") if not empty_ok else
                    (base.struct is not None or base.kind != "float")):
                self.err(d.line, "attribute", "cannot be bool, int, sampler or struct: "
                         f"'{base}'")
                return False
        if q == "varying":
            if (base.kind in ("int", "bool") if not empty_ok else
                    (base.struct is not None or base.kind != "float")):
                self.err(d.line, "varying", f"varying cannot be of type '{base}'")
                return False
        if not d.declarators:  # (ANGLE: no type checks on an empty declaration's struct,
            return True  # void or sampler type)
        if base.is_void:
            self.err(d.line, "void", "illegal use of type 'void'")
            return False
        if base.contains_sampler() and q != "uniform":
            self.err(d.line, spec.name, "samplers must be uniform (or function parameters)")
            return False
        return True

    def size_ok(self, t: Type, private: bool, name: str, line: int) -> bool:
        size = t.components * (t.array or 1) * 4
        if private and size >= MAX_PRIVATE_VARIABLE_BYTES:
            self.err(line, name, "Size of declared private variable exceeds "
                     "implementation-defined limit")
            return False
        if size >= MAX_VARIABLE_BYTES:
            self.err(line, name, "Size of declared variable exceeds implementation-defined "
                     "limit")
            return False
        return True

    def declare_vars(self, d: ast.VarDecl, base: Type, is_global: bool) -> None:
        spec = d.type_spec
        q = d.qualifier
        self.need_precision(base, spec, d.line)
        prec = self.precision_of(base, spec)
        for decl in d.declarators:
            self.check_name(decl.name, decl.line)
            t = base
            if decl.unsized_array:
                self.err(decl.line, decl.name, "implicitly sized arrays are not allowed")
                continue
            if decl.array_size is not None:
                n = self.array_size(decl.array_size, decl.line)
                if n is None:
                    continue
                t = base.with_array(n)
                if q == "attribute":
                    self.err(decl.line, decl.name, "cannot declare arrays of attributes")
                    continue
                if q == "const":
                    self.err(decl.line, decl.name, "arrays cannot be const (they cannot be "
                             "initialized in GLSL ES 1.00)")
                    continue
            if not self.size_ok(t, q != "uniform", decl.name, decl.line):
                continue
            storage = q or ("global" if is_global else "local")
            sym = Symbol(decl.name, t, storage, decl.line, prec, uid=self.new_uid(decl.name),
                         is_global=is_global, invariant=d.invariant)
            decl.sym = sym
            init_t = None
            if decl.init is not None:
                if q in ("attribute", "uniform", "varying"):
                    self.err(decl.line, decl.name, f"cannot initialize a {q}")
                    self.expr(decl.init)
                elif t.is_array:
                    self.err(decl.line, decl.name, "arrays cannot be initialized in GLSL ES 1.00")
                    self.expr(decl.init)
                else:
                    init_t = self.expr(decl.init)
                    if init_t is not None and init_t != t:
                        self.err(decl.line, "=", f"cannot convert from '{init_t}' to '{t}'")
                        init_t = None
                    elif init_t is not None and (q == "const" or is_global) and \
                            decl.init.const is None:
                        if q == "const":
                            self.err(decl.line, "=", "assigning non-constant to 'const "
                                     f"{t}'")
                        elif not self.global_init_ok(decl.init):
                            self.err(decl.line, "=", "global variable initializers must be "
                                     "constant expressions")
                            init_t = None
                        else:
                            # ANGLE for WebGL (ESSL 1.00 legacy content): uniforms and other
                            # globals may appear in a global initializer, with a warning
                            self.sink.warning(decl.line, "=", "global variable initializers "
                                              "should be constant expressions (uniforms and "
                                              "globals are allowed in global initializers for "
                                              "legacy compatibility)")
                    if init_t is not None and q == "const":
                        sym.const_value = decl.init.const
            self.declare_declarator(decl, sym, q, init_t is not None,
                                    q in ("attribute", "uniform", "varying"))

    def declare_declarator(self, decl: ast.Declarator, sym: Symbol, q: str | None,
                           init_checked: bool, interface: bool) -> bool:
        """Enter a checked declarator in scope (False: its name was taken): a ``const``
        needs an initializer (section 4.3.2); a global joins the globals initialised in
        order (with its initializer when that checked) and, for ``interface`` storage, the
        shader interface."""
        if decl.init is None and q == "const":
            self.err(decl.line, decl.name, "variables with qualifier 'const' must be "
                     "initialized")
        if not self.declare(decl.name, sym, decl.line):
            return False
        if sym.is_global:
            self.global_decls.append((sym, decl.init if init_checked else None))
            if interface:
                self.interface.append(sym)
        return True

    def global_init_ok(self, e: ast.Expr) -> bool:
        """ANGLE's ValidateGlobalInitializer for WebGL ESSL 1.00: constants, uniforms, globals
        and math built-ins; no user calls, texture lookups, assignments, inputs."""
        stack = [e]
        while stack:
            x = stack.pop()
            if x.const is not None:
                continue
            if isinstance(x, ast.Ident):
                s = x.sym
                if s is None:
                    return False
                if s.storage in ("const", "global", "uniform") or s.builtin in ("const",
                                                                                 "uniform"):
                    s.used = True  # a use in a global initializer is a static use
                    continue
                return False
            if isinstance(x, (ast.Assign, ast.Postfix)) or (isinstance(x, ast.Unary) and
                                                             x.op in ("++", "--")):
                return False
            if isinstance(x, ast.Call):
                if x.kind == "user" or (x.kind == "builtin" and (
                        x.target.name.startswith("texture") or x.target.extension)):
                    return False
            for attr in ("left", "right", "cond", "then", "other", "base", "index", "operand"):
                sub = getattr(x, attr, None)
                if isinstance(sub, ast.Expr):
                    stack.append(sub)
            if isinstance(x, ast.Call):
                stack.extend(x.args)
        return True

    # -- functions -----------------------------------------------------------------------
    def resolve_return_type(self, spec: ast.TypeSpec) -> Type | None:
        return self.resolve_type(spec)

    def function(self, d: ast.FunctionDecl) -> None:
        ret = self.resolve_return_type(d.return_spec)
        if ret is None:
            return
        self.check_name(d.name, d.line)
        if ret.contains_array() and self.version < 300:
            self.err(d.line, d.name, "functions cannot return arrays")
        if ret.contains_sampler():
            self.err(d.line, d.name, "functions cannot return samplers")
        if not ret.is_void:
            self.need_precision(ret, d.return_spec, d.line)
        params: list[tuple[str, Type, str | None]] = []
        ok = True
        for p in d.params:
            pt = self.resolve_type(p.type_spec)
            if pt is None:
                ok = False
                continue
            if pt.is_void:
                self.err(p.line, "void", "illegal use of type 'void'")
                ok = False
                continue
            if p.array_size is not None:
                n = self.array_size(p.array_size, p.line)
                if n is None:
                    ok = False
                    continue
                pt = pt.with_array(n)
            if not self.size_ok(pt, True, p.name or "", p.line):
                ok = False
                continue
            if pt.contains_sampler() and p.qualifier != "in":
                self.err(p.line, p.name or "", "samplers cannot be output parameters")
                ok = False
            if p.const and p.qualifier != "in":
                self.err(p.line, "const", "const can only be used with in parameters")
                ok = False
            params.append((p.qualifier, pt, p.name))
        if not ok:
            return
        if d.name == "main":
            if params:
                self.err(d.line, "main", "function cannot take any parameter(s)")
            if not ret.is_void:
                self.err(d.line, "main", "main function cannot return a value")
        sig = tuple(str(t) for _, t, _ in params)
        const_params = tuple(bool(p.const) for p in d.params)
        lookup, is_builtin = self.builtin_lookup()
        if is_builtin(d.name) and (lookup(d.name, sig) is not None or self.version >= 300):
            # (GLSL ES 3.00 section 6.1: built-in names cannot be overloaded either)
            self.err(d.line, d.name, "built-in functions cannot be redefined")
            return
        existing = self.globals_scope.names.get(d.name)
        if (existing is not None and not isinstance(existing, list)) or \
                d.name in self.globals_scope.types:  # a struct name too (one name space)
            self.err(d.line, d.name, "redefinition")
            return
        if self.scope is not self.globals_scope:
            self.err(d.line, d.name, "functions can only be declared at global scope")
            return
        overloads = self.functions.setdefault(d.name, [])
        self.globals_scope.names[d.name] = overloads
        func = None
        for f in overloads:
            if f.signature() == sig:
                func = f
                if f.ret != ret:
                    self.err(d.line, d.name, "function return types do not match the earlier "
                             "declaration")
                    return
                if [q for q, _, _ in f.params] != [q for q, _, _ in params] or \
                        f.const_params not in (None, const_params):
                    self.err(d.line, d.name, "function parameter qualifiers do not match the "
                             "earlier declaration")
                    return
                if d.body is not None and f.decl is not None:
                    self.err(d.line, d.name, "function already has a body")
                    return
                if d.body is None:
                    # ANGLE (ESSL 1.00): a second prototype of the same signature is an error
                    # (a prototype after the definition is not)
                    if f.has_prototype and self.version < 300:
                        self.err(d.line, "function", "duplicate function prototype "
                                 "declarations are not allowed")
                    f.has_prototype = True
                    return
        if func is None:
            func = Function(d.name, ret, params, d.line, uid=f"f{len(overloads)}_{d.name}")
            overloads.append(func)
        func.const_params = const_params  # ANGLE: 'const' must match across declarations
        if d.body is None:
            func.has_prototype = True
            d.func = func
            return
        func.decl = d
        func.params = params
        func.line = d.line
        d.func = func
        # parameters live in the function's outermost scope (section 6.1)
        self.push("function")
        self.current = func
        func.param_syms = []
        for p, (q, pt, name) in zip(d.params, params, strict=False):
            self.need_precision(pt, p.type_spec, p.line)
            psym = Symbol(name or "", pt, "param", p.line, self.precision_of(pt, p.type_spec),
                          param_qual=q, uid=self.new_uid(name or "p"), readonly_param=p.const)
            p.sym = psym
            func.param_syms.append(psym)
            if name:
                self.check_name(name, p.line)
                self.declare(name, psym, p.line)
        self.returned_value = False
        try:
            for s in d.body.stmts:
                self.stmt(s)
        finally:
            self.current = None
            self.pop()
        if not ret.is_void and not self.returned_value:
            # ANGLE: a non-void function without any 'return <value>' is an error (a missing
            # return on only some paths is not)
            self.err(d.line, d.name, "Function does not return a value")

    # -- statements ------------------------------------------------------------------------
    def stmt(self, s: ast.Stmt) -> None:
        try:
            self._stmt(s)
        except _Abort:
            pass

    def _stmt(self, s: ast.Stmt) -> None:
        if isinstance(s, ast.Block):
            if s.scoped:
                self.push()
            try:
                for x in s.stmts:
                    self.stmt(x)
            finally:
                if s.scoped:
                    self.pop()
        elif isinstance(s, ast.VarDecl):
            self.var_decl(s, is_global=False)
        elif isinstance(s, ast.ExprStmt):
            self.expr(s.expr)
        elif isinstance(s, ast.EmptyStmt):
            pass
        elif isinstance(s, ast.If):
            self.condition(s.cond, "if")
            self.sub(s.then)
            if s.other is not None:
                self.sub(s.other)
        elif isinstance(s, ast.For):
            self.for_stmt(s)
        elif isinstance(s, (ast.While, ast.DoWhile)):
            self.err(s.line, "while" if isinstance(s, ast.While) else "do",
                     "This type of loop is not allowed")
            self.push()
            self.loop_depth += 1
            if isinstance(s, ast.While):
                if s.cond_decl is not None:
                    self.var_decl(s.cond_decl, False)
                elif s.cond is not None:
                    self.condition(s.cond, "while")
                self.sub(s.body)
            else:
                self.sub(s.body)
                self.condition(s.cond, "do")
            self.loop_depth -= 1
            self.pop()
        elif isinstance(s, ast.Jump):
            self.jump(s)
        elif isinstance(s, ast.PrecisionDecl):
            self.precision_decl(s)
        elif isinstance(s, ast.StructDecl):
            self.resolve_type(s.type_spec)
        elif isinstance(s, ast.InvariantDecl):
            self.invariant_decl(s)
        elif isinstance(s, ast.FunctionDecl):
            self.err(s.line, s.name, "functions can only be declared at global scope")
        else:
            self.err(s.line, "", "syntax error")

    def sub(self, s: ast.Stmt) -> None:
        if isinstance(s, ast.Block):
            self.stmt(s)
        else:
            self.push()
            try:
                self.stmt(s)
            finally:
                self.pop()

    def condition(self, e: ast.Expr, what: str) -> None:
        t = self.expr(e)
        if t is not None and t != BOOL:
            self.err(e.line, what, "boolean expression expected")

    def jump(self, s: ast.Jump) -> None:
        if s.kind in ("break", "continue"):
            if self.loop_depth == 0:
                self.err(s.line, s.kind, f"{s.kind} statement only allowed in loops")
            return
        if s.kind == "discard":
            if self.stage != "fragment":
                self.err(s.line, "discard", "discard is only allowed in fragment shaders")
            elif self.current is not None:
                self.current.discards = True
            return
        f = self.current
        assert f is not None
        if s.value is None:
            if not f.ret.is_void:
                self.err(s.line, "return", "non-void function must return a value")
            return
        t = self.expr(s.value)
        self.returned_value = True
        if f.ret.is_void:
            self.err(s.line, "return", "void function cannot return a value")
        elif t is not None and t != f.ret:
            self.err(s.line, "return", "function return is not matching type")

    def for_stmt(self, s: ast.For) -> None:
        self.push()
        self.loop_depth += 1
        try:
            if s.init is not None:
                self.stmt(s.init)
            if s.cond_decl is not None:
                self.var_decl(s.cond_decl, False)
            elif s.cond is not None:
                self.condition(s.cond, "for")
            if s.step is not None:
                self.expr(s.step)
            plan = s.plan = self.loop_plan(s)
            if plan is not None:
                self.loop_indices.append(plan.index)
            try:
                # grammar (section 9): the body is statement_no_new_scope, so a braced body
                # shares the for-init scope and cannot redeclare the loop index (6.3)
                if isinstance(s.body, ast.Block):
                    for x in s.body.stmts:
                        self.stmt(x)
                else:
                    self.sub(s.body)
            finally:
                if plan is not None:
                    self.loop_indices.pop()
        finally:
            self.loop_depth -= 1
            self.pop()

    def loop_plan(self, s: ast.For) -> LoopPlan | None:
        """Appendix A section 4: the only for loops ES 1.00 allows (errors for others);
        the plan marks the loop index, which the body may not assign."""
        plan = None
        ok = True
        # Appendix A section 4: the for statement's structure
        idx = None
        if not (isinstance(s.init, ast.VarDecl) and len(s.init.declarators) == 1
                and s.init.qualifier is None and s.init.declarators[0].sym is not None
                and s.init.declarators[0].init is not None
                and s.init.declarators[0].sym.type in (INT, FLOAT)):
            self.err(s.line, "for", "Invalid init declaration in for loop (Appendix A: "
                     "'int|float i = constant-expression')")
            ok = False
        else:
            d = s.init.declarators[0]
            idx = d.sym
            if d.init.const is None:
                self.err(d.line, d.name, "Loop index must be initialized with a constant "
                         "expression")
                ok = False
        if ok:
            c = s.cond
            if not (isinstance(c, ast.Binary) and c.op in RELOPS + ("==", "!=")
                    and isinstance(c.left, ast.Ident) and c.left.sym is idx
                    and c.right.const is not None and c.right.type == idx.type):
                self.err(s.line, "for", "Invalid condition in for loop (Appendix A: "
                         "'loop-index relop constant-expression')")
                ok = False
        step_v = None
        if ok:
            e = s.step
            one = 1 if idx.type == INT else 1.0
            if isinstance(e, (ast.Postfix, ast.Unary)) and e.op in ("++", "--") and \
                    isinstance(e.operand, ast.Ident) and e.operand.sym is idx:
                step_v = one if e.op == "++" else -one
            elif isinstance(e, ast.Assign) and e.op in ("+=", "-=") and \
                    isinstance(e.target, ast.Ident) and e.target.sym is idx and \
                    e.value.const is not None and e.value.type == idx.type:
                v = e.value.const.reshape(-1)[0].item()
                step_v = v if e.op == "+=" else -v
            else:
                self.err(s.line, "for", "Invalid expression in for loop (Appendix A: "
                         "'i++', 'i--', 'i += constant', 'i -= constant')")
                ok = False
        if ok:
            idx.loop_index = True
            start = s.init.declarators[0].init.const.reshape(-1)[0].item()
            limit = s.cond.right.const.reshape(-1)[0].item()
            plan = LoopPlan(idx, start, s.cond.op, limit, step_v)
        return plan

    # -- expressions -------------------------------------------------------------------------
    def expr(self, e: ast.Expr) -> Type | None:
        t = self._expr(e)
        e.type = t
        return t

    def _expr(self, e: ast.Expr) -> Type | None:
        import numpy as np

        if isinstance(e, ast.IntLit):
            v = e.value
            if v > 0x7FFFFFFF:
                if v > 0xFFFFFFFF:
                    self.err(e.line, str(v), "integer constant overflow")
                v = v - (1 << 32) if v <= 0xFFFFFFFF else 0
            e.const = np.array([v], dtype=np.int32)
            return INT
        if isinstance(e, ast.FloatLit):
            e.const = np.array([e.value], dtype=np.float32)
            return FLOAT
        if isinstance(e, ast.BoolLit):
            e.const = np.array([e.value], dtype=np.bool_)
            return BOOL
        if isinstance(e, ast.Ident):
            return self.ident(e)
        if isinstance(e, ast.Binary):
            return self.binary(e)
        if isinstance(e, ast.Unary):
            return self.unary(e)
        if isinstance(e, ast.Postfix):
            t = self.expr(e.operand)
            return self.incdec(e, e.operand, t)
        if isinstance(e, ast.Assign):
            return self.assign(e)
        if isinstance(e, ast.Ternary):
            return self.ternary(e)
        if isinstance(e, ast.Comma):
            self.expr(e.left)
            rt = self.expr(e.right)
            # ANGLE folds a comma of constant operands in ES 1.00 (e.g. ``float a[(1, 2)]``)
            if e.left.const is not None and e.right.const is not None:
                e.const = e.right.const
            return rt
        if isinstance(e, ast.Call):
            return self.call(e)
        if isinstance(e, ast.Index):
            return self.index(e)
        if isinstance(e, ast.Field):
            return self.field_(e)
        self.err(e.line, "", "syntax error")
        return None

    def fold(self, e: ast.Expr) -> None:
        from .constfold import fold

        e.const = fold(e)

    def ident(self, e: ast.Ident) -> Type | None:
        s = self.scope.lookup(e.name)
        if isinstance(s, Symbol) and s.builtin and s.name in ("gl_FragColor", "gl_FragData"):
            self.uses_frag_output.setdefault(s.name, e.line)
        if s is None:
            self.err(e.line, e.name, "undeclared identifier")
            # declare it to avoid repeated errors
            self.scope.names[e.name] = Symbol(e.name, None, "local", e.line)  # type: ignore[arg-type]
            return None
        if isinstance(s, list):
            self.err(e.line, e.name, "function name used as a variable")
            return None
        if not isinstance(s, Symbol):
            self.err(e.line, e.name, "syntax error")
            return None
        if s.type is None:
            return None
        e.sym = s
        if s.builtin:
            self.builtins_used.add(s.name)
        if self.current is not None and (s.is_global or s.builtin):
            self.current.globals_used.add(s)
        if s.const_value is not None:
            e.const = s.const_value
        return s.type

    def ternary(self, e: ast.Ternary) -> Type | None:
        """Section 5.7: a boolean condition and two operands of one type."""
        ct = self.expr(e.cond)
        at = self.expr(e.then)
        bt = self.expr(e.other)
        if ct is not None and ct != BOOL:
            self.err(e.line, "?:", "boolean expression expected")
            return None
        if at is None or bt is None:
            return None
        if at != bt:
            return self.bad_operands("?:", at, bt, e.line)
        refused = self.ternary_refusal(at)
        if refused is not None:
            self.err(e.line, "?:", refused)
            return None
        if e.cond.const is not None and e.then.const is not None and \
                e.other.const is not None:
            e.type = at  # fold() normalises by the expression's type
            self.fold(e)
        return at

    def ternary_refusal(self, t: Type) -> str | None:
        """Why ``?:`` may not yield operands of type ``t`` (None: it may)."""
        if t.is_array:
            return "ternary operator is not allowed for arrays"
        if t.is_struct:  # ANGLE (WebGL, ESSL 1.00): structures are not allowed either
            return "ternary operator is not allowed for structures in ESSL 1.0 and webgl"
        return None

    def bad_operands(self, op: str, a: Type, b: Type, line: int) -> None:
        self.err(line, op, f"wrong operand types - no operation '{op}' exists that takes a "
                 f"left-hand operand of type '{a}' and a right operand of type '{b}' (or "
                 "there is no acceptable conversion)")
        return None

    # operator typing (section 5.9)
    def arith_type(self, op: str, a: Type, b: Type, line: int) -> Type | None:
        def bad() -> None:
            self.bad_operands(op, a, b, line)

        if not (a.is_numeric_basic and b.is_numeric_basic) or a.kind == "bool" or \
                b.kind == "bool" or a.kind != b.kind:
            bad()
            return None
        if a == b:
            return a
        if a.is_scalar:
            return b
        if b.is_scalar:
            return a
        if op == "*":
            if a.is_vector and b.is_matrix and a.size == b.size:
                return a
            if a.is_matrix and b.is_vector and a.size == b.size:
                return b
        bad()
        return None

    def binary(self, e: ast.Binary) -> Type | None:
        a = self.expr(e.left)
        b = self.expr(e.right)
        op = e.op
        if op in RESERVED_OPS:
            self.err(e.line, op, "reserved operator: bit-wise and modulus operators are "
                     "supported in GLSL ES 3.00 and above only")
            return None
        if a is None or b is None:
            return None
        t: Type | None
        if op in ("+", "-", "*", "/"):
            t = self.arith_type(op, a, b, e.line)
        elif op in RELOPS:
            if a != b or not a.is_scalar or a.kind == "bool":
                return self.bad_operands(op, a, b, e.line)
            t = BOOL
        elif op in ("==", "!="):
            if a != b or a.is_array or a.contains_sampler() or a.contains_array():
                return self.bad_operands(op, a, b, e.line)
            t = BOOL
        elif op in ("&&", "||", "^^"):
            if a != BOOL or b != BOOL:
                return self.bad_operands(op, a, b, e.line)
            t = BOOL
        else:
            self.err(e.line, op, "syntax error")
            return None
        if t is not None and e.left.const is not None and e.right.const is not None:
            e.type = t
            self.fold(e)
        return t

    def unary(self, e: ast.Unary) -> Type | None:
        t = self.expr(e.operand)
        if e.op in ("++", "--"):
            return self.incdec(e, e.operand, t)
        if e.op == "~":
            self.err(e.line, "~", "reserved operator: bit-wise operators are supported in "
                     "GLSL ES 3.00 and above only")
            return None
        if t is None:
            return None
        if e.op in ("-", "+"):
            if not t.is_numeric_basic or t.kind == "bool":
                self.err(e.line, e.op, f"wrong operand type - no operation '{e.op}' exists "
                         f"that takes an operand of type '{t}' (or there is no acceptable "
                         "conversion)")
                return None
        elif e.op == "!":
            if t != BOOL:
                self.err(e.line, "!", f"wrong operand type - no operation '!' exists that "
                         f"takes an operand of type '{t}' (or there is no acceptable "
                         "conversion)")
                return None
        if e.operand.const is not None:
            e.type = t
            self.fold(e)
        return t

    def incdec(self, e: ast.Expr, target: ast.Expr, t: Type | None) -> Type | None:
        op = e.op  # type: ignore[attr-defined]
        if t is None:
            return None
        if not t.is_numeric_basic or t.kind == "bool":
            self.err(e.line, op, f"wrong operand type - no operation '{op}' exists that takes "
                     f"an operand of type '{t}' (or there is no acceptable conversion)")
            return None
        self.lvalue(target, op)
        return t

    def assign(self, e: ast.Assign) -> Type | None:
        lt = self.expr(e.target)
        rt = self.expr(e.value)
        if e.op in RESERVED_OPS:
            self.err(e.line, e.op, "reserved operator: bit-wise and modulus operators are "
                     "supported in GLSL ES 3.00 and above only")
            return None
        if lt is None or rt is None:
            self.lvalue(e.target, e.op, quiet_types=True)
            return None
        if not self.lvalue(e.target, e.op):
            return None
        if e.op == "=":
            if lt != rt:
                self.err(e.line, "=", f"cannot convert from '{rt}' to '{lt}'")
                return None
            if lt.contains_array():
                self.err(e.line, "=", "arrays cannot be assigned in GLSL ES 1.00")
                return None
            if lt.contains_sampler():
                self.err(e.line, "=", "samplers cannot be assigned")
                return None
            return lt
        op = e.op[0]
        t = self.arith_type(op, lt, rt, e.line)
        if t is None:
            return None
        if t != lt:
            self.err(e.line, e.op, f"wrong operand types - no operation '{e.op}' exists that "
                     f"takes a left-hand operand of type '{lt}' and a right operand of type "
                     f"'{rt}' (or there is no acceptable conversion)")
            return None
        return lt

    def lvalue(self, e: ast.Expr, op: str, quiet_types: bool = False) -> bool:
        """Section 5.8 l-value rules; marks the root symbol written."""
        from .codegen_numpy import lvalue_target

        root = lvalue_target(e)
        swz: list[tuple[int, ...]] = []
        while True:
            if isinstance(root, (ast.Ternary, ast.Comma)) and lvalue_target(root) is not root:
                root = lvalue_target(root)
            elif isinstance(root, ast.Index):
                root = root.base
            elif isinstance(root, ast.Field):
                if root.swizzle is not None:
                    swz.append(root.swizzle)
                root = root.base
            else:
                break
        if not isinstance(root, ast.Ident) or root.sym is None:
            if not quiet_types and not (isinstance(root, ast.Ident)):
                self.err(e.line, op, "l-value required")
            return False
        s: Symbol = root.sym
        for sw in swz:
            if len(set(sw)) != len(sw):
                self.err(e.line, op, "l-value of swizzle cannot have duplicate components")
                return False
        reason = None
        if s.storage == "const" or s.builtin == "const":
            reason = "can't modify a const"
        elif s.storage == "uniform" or s.builtin == "uniform":
            reason = "can't modify a uniform"
        elif s.storage == "attribute":
            reason = "can't modify an attribute"
        elif s.storage == "varying" and self.stage == "fragment":
            reason = "can't modify a varying in a fragment shader"
        elif s.builtin == "in":
            reason = "can't modify an input"
        elif s.readonly_param:
            reason = "can't modify a const parameter"
        elif s.loop_index and s in self.loop_indices:
            self.err(e.line, s.name, "Loop index cannot be statically assigned to within the "
                     "body of the loop")
            return False
        if reason:
            self.err(e.line, op, f"l-value required \"{s.name}\" ({reason})")
            return False
        s.written = True
        if s.name == "gl_FragColor" and s.builtin:
            self.writes_frag_color_line = self.writes_frag_color_line or e.line
        if s.name == "gl_FragData" and s.builtin:
            self.writes_frag_data_line = self.writes_frag_data_line or e.line
        return True

    def index(self, e: ast.Index) -> Type | None:
        bt = self.expr(e.base)
        it = self.expr(e.index)
        if bt is None or it is None:
            return None
        if it != INT:
            self.err(e.line, "[", "integer expression required for an index")
            return None
        if bt.is_array:
            n = bt.array
            rt = bt.element()
        elif bt.is_vector:
            n = bt.size
            rt = Type(vec_type(bt.kind, 1).name)
        elif bt.is_matrix:
            n = bt.size
            rt = vec_type("float", bt.size)
        else:
            self.err(e.line, "[", f"'{bt}' cannot be indexed (only arrays, vectors and "
                     "matrices can)")
            return None
        frag_data = (isinstance(e.base, ast.Ident) and e.base.name == "gl_FragData"
                     and bt.is_array)
        if frag_data and not self.draw_buffers_on and (
            e.index.const is not None and int(e.index.const.reshape(-1)[0]) != 0
        ):  # ANGLE: without GL_EXT_draw_buffers only gl_FragData[0] (a loop index passes)
            self.err(e.line, "[", "array index for gl_FragData must be zero when "
                     "GL_EXT_draw_buffers is disabled")
            return None
        if e.index.const is not None:
            k = int(e.index.const.reshape(-1)[0])
            if k < 0 or k >= n:
                self.err(e.line, "[", f"array index out of range '{k}'")
                return None
        else:
            # Appendix A section 5 as ANGLE's ValidateLimitations applies it: in a vertex
            # shader only an index applied directly to a uniform variable may be dynamic
            # (``u[i]``, ``u[i].f``, also for sampler arrays; but not ``u[i][j]`` or
            # ``s.a[i]``, whose operands are not the uniform itself).
            sym = e.base.sym if isinstance(e.base, ast.Ident) else None
            is_uniform = sym is not None and (sym.storage == "uniform" or
                                              sym.builtin == "uniform")
            exempt = self.stage == "vertex" and is_uniform
            if not exempt and not self.const_index_expr(e.index):
                self.err(e.line, "[]", "Index expression must be constant")
                return None
        if e.base.const is not None and e.index.const is not None:
            e.type = rt
            self.fold(e)
        return rt

    def const_index_expr(self, e: ast.Expr) -> bool:
        """Appendix A section 5: constant expressions, loop indices and combinations."""
        if e.const is not None:
            return True
        if isinstance(e, ast.Ident):
            return e.sym is not None and (e.sym.loop_index and e.sym in self.loop_indices)
        if isinstance(e, ast.Binary):
            return self.const_index_expr(e.left) and self.const_index_expr(e.right)
        if isinstance(e, ast.Unary):
            return e.op in ("-", "+", "!") and self.const_index_expr(e.operand)
        if isinstance(e, ast.Ternary):
            return all(self.const_index_expr(x) for x in (e.cond, e.then, e.other))
        if isinstance(e, ast.Comma):  # ANGLE accepts ``a[(i, 1)]``
            return self.const_index_expr(e.left) and self.const_index_expr(e.right)
        if isinstance(e, ast.Call):
            return e.kind in ("ctor", "builtin") and all(self.const_index_expr(a)
                                                         for a in e.args)
        if isinstance(e, ast.Field):
            return self.const_index_expr(e.base)
        if isinstance(e, ast.Index):
            return self.const_index_expr(e.base) and self.const_index_expr(e.index)
        return False

    def field_(self, e: ast.Field) -> Type | None:
        bt = self.expr(e.base)
        if bt is None:
            return None
        if bt.is_struct:
            ft = bt.struct.field_type(e.name)
            if ft is None:
                self.err(e.line, e.name, "no such field in structure")
                return None
            if e.base.const is not None:
                e.type = ft
                self.fold(e)
            return ft
        if bt.is_vector:
            name = e.name
            comps = None
            for letters in SWIZZLE_SETS:
                if all(c in letters for c in name):
                    comps = tuple(letters.index(c) for c in name)
                    break
            if comps is None:
                self.err(e.line, name, "illegal vector field selection (swizzle components "
                         "must come from one set: xyzw, rgba or stpq)")
                return None
            if len(comps) > 4:
                self.err(e.line, name, "illegal vector field selection (at most 4 components)")
                return None
            if any(c >= bt.size for c in comps):
                self.err(e.line, name, f"vector field selection out of range for '{bt}'")
                return None
            e.swizzle = comps
            rt = vec_type(bt.kind, len(comps))
            if e.base.const is not None:
                e.type = rt
                self.fold(e)
            return rt
        self.err(e.line, e.name, f"field selection requires a structure or vector on the "
                 f"left-hand side (type is '{bt}')")
        return None

    # -- calls ---------------------------------------------------------------------------------
    def call(self, e: ast.Call) -> Type | None:
        if e.type_spec is not None:
            return self.constructor(e)
        s = self.scope.lookup(e.name)
        sd = self.scope.lookup_type(e.name)
        if sd is not None:
            return self.constructor(e, sd)
        argt = [self.expr(a) for a in e.args]
        if isinstance(s, Symbol):
            self.err(e.line, e.name, "not a function (it is a variable)")
            return None
        if any(t is None for t in argt):
            return None
        sig = tuple(str(t) for t in argt)
        if isinstance(s, list):
            for f in s:
                if f.signature() == sig:
                    return self.user_call(e, f)
        lookup, is_builtin = self.builtin_lookup()
        b = lookup(e.name, sig)
        if b is not None:
            return self.builtin_call(e, b, argt)
        if s is None and not is_builtin(e.name):
            self.err(e.line, e.name, "no matching overloaded function found")
            return None
        self.err(e.line, e.name, "no matching overloaded function found")
        return None

    def user_call(self, e: ast.Call, f: Function) -> Type | None:
        e.kind = "user"
        e.target = f
        if self.current is not None:
            self.current.calls.add(f)
        for (q, _, _), a in zip(f.params, e.args, strict=False):
            if q in ("out", "inout"):
                root = a
                while isinstance(root, (ast.Index, ast.Field)):
                    root = root.base
                if isinstance(root, ast.Ident) and root.sym is not None and \
                        root.sym.loop_index and root.sym in self.loop_indices:
                    self.err(a.line, root.sym.name, "Loop index cannot be used as argument to a "
                             "function out or inout parameter")
                    return None
                if not self.lvalue(a, f"{q} parameter"):
                    return None
        return f.ret

    def builtin_call(self, e: ast.Call, b: Any, argt: list[Type]) -> Type | None:
        e.kind = "builtin"
        e.target = b
        if self.stage not in b.stages:
            self.err(e.line, e.name, f"no matching overloaded function found ('{e.name}' "
                     f"with these arguments is not available in {self.stage} shaders)")
            return None
        if b.extension is not None:
            beh = self.ext.get(b.extension) or self.ext.get("all")
            if beh not in ("enable", "require", "warn"):
                self.err(e.line, e.name, f"extension '{b.extension}' is not enabled "
                         "(#extension ... : enable)")
                return None
            if beh == "warn":
                self.sink.warning(e.line, e.name, f"extension '{b.extension}' is being used")
        if b.needs_quads and self.stage == "fragment":
            if b.name.startswith("texture"):
                self.uses_implicit_lod = True
            else:
                self.uses_derivatives = True
        rt = Type(b.returns)
        if all(a.const is not None for a in e.args) and not b.name.startswith("texture") \
                and b.extension is None:
            e.type = rt
            self.fold(e)
        return rt

    def constructor(self, e: ast.Call, sd: StructDef | None = None) -> Type | None:
        e.kind = "ctor"
        if sd is not None:
            t = Type(sd.name, sd)
        else:
            t = self.resolve_type(e.type_spec)
            if t is None:
                return None
        argt = [self.expr(a) for a in e.args]
        e.target = t
        if any(a is None for a in argt):
            return None
        name = str(t)
        if t.is_struct:
            fields = t.struct.fields
            if len(argt) != len(fields):
                self.err(e.line, name, "Number of constructor parameters does not match the "
                         "number of structure fields")
                return None
            for (fname, ft), at in zip(fields, argt, strict=True):
                if ft != at:
                    self.err(e.line, name, f"Structure constructor arguments do not match "
                             f"structure fields (field '{fname}' is '{ft}', got '{at}')")
                    return None
            if t.contains_array() or t.contains_sampler():
                self.err(e.line, name, "cannot construct a structure containing arrays or "
                         "samplers")
                return None
        else:
            if t.is_sampler or t.is_void:
                self.err(e.line, name, f"cannot construct type '{name}'")
                return None
            if not argt:
                self.err(e.line, name, "constructor does not have any arguments")
                return None
            for a in argt:
                if not a.is_numeric_basic:
                    self.err(e.line, name, f"cannot convert a '{a}' in a constructor")
                    return None
            need = t.components
            if len(argt) == 1:
                a = argt[0]
                if t.is_matrix and a.is_matrix:
                    pass
                elif a.components < need and not a.is_scalar:
                    self.err(e.line, name, "not enough data provided for construction")
                    return None
            else:
                if t.is_matrix and any(a.is_matrix for a in argt):
                    self.err(e.line, name, "constructing matrix from matrix can only take one "
                             "argument")
                    return None
                total = 0
                for i, a in enumerate(argt):
                    if total >= need:
                        self.err(e.line, name, "too many arguments")
                        return None
                    total += a.components
                    del i
                if total < need:
                    self.err(e.line, name, "not enough data provided for construction")
                    return None
        if all(a.const is not None for a in e.args):
            e.type = t
            self.fold(e)
        return t

    # -- reflection ---------------------------------------------------------------------------
    def interface_info(self) -> tuple[list[VariableInfo], list[VariableInfo], list[VariableInfo]]:
        attrs, unis, vars_ = [], [], []
        for s in self.interface:
            vi = VariableInfo(s.name, str(s.type.element()), s.type.array or 1, s.precision,
                              s.used, s.invariant)
            {"attribute": attrs, "uniform": unis, "varying": vars_}[s.storage].append(vi)
        return attrs, unis, vars_


MAX_TREE_DEPTH = 256  # ANGLE's limit on the depth of a shader's tree (WebGL)


def tree_too_deep(tree: ast.TranslationUnit) -> int | None:
    """The line of a node deeper than ``MAX_TREE_DEPTH`` in ANGLE's tree shape, or None.

    ANGLE (limitExpressionComplexity, which Chromium enables) rejects a shader whose
    intermediate tree is deeper than 256 levels.  Its shape, calibrated against Chromium: a
    function definition, each block (if/loop bodies are blocks even without braces), if and
    loop nodes, declarations (+1 for an initializer), return-with-value, every operator,
    call, constructor, index, swizzle and field selection is one level; identifiers and
    literals are leaves; parentheses are free.  Iterative (the tree may be deep)."""
    stack: list[tuple[object, int]] = []
    for d in tree.decls:
        if isinstance(d, ast.FunctionDecl):
            if d.body is not None:
                stack.append((d.body, 2))
        elif isinstance(d, ast.VarDecl):
            stack.append((d, 1))
    while stack:
        n, depth = stack.pop()
        if depth > MAX_TREE_DEPTH:
            return getattr(n, "line", 1)
        if isinstance(n, ast.Block):
            stack.extend((s, depth + 1) for s in n.stmts)
        elif isinstance(n, ast.ExprStmt):
            stack.append((n.expr, depth))
        elif isinstance(n, ast.VarDecl):
            for dc in n.declarators:
                if dc.init is not None:
                    stack.append((dc.init, depth + 2))
        elif isinstance(n, ast.If):
            stack.append((n.cond, depth + 1))
            for br in (n.then, n.other):
                if br is not None:
                    stack.append((br, depth + 1) if isinstance(br, ast.Block) else
                                 (br, depth + 2))
        elif isinstance(n, (ast.For, ast.While, ast.DoWhile)):
            for part in ("init", "cond", "cond_decl", "step"):
                sub = getattr(n, part, None)
                if sub is not None:
                    stack.append((sub, depth + 1))
            body = n.body
            stack.append((body, depth + 1) if isinstance(body, ast.Block) else (body, depth + 2))
        elif isinstance(n, ast.Jump):
            if n.value is not None:
                stack.append((n.value, depth + 1))
        elif isinstance(n, ast.Expr):
            for attr in ("left", "right", "operand", "target", "value", "cond", "then", "other",
                         "base", "index"):
                sub = getattr(n, attr, None)
                if isinstance(sub, ast.Expr):
                    stack.append((sub, depth + 1))
            if isinstance(n, ast.Call):
                stack.extend((a, depth + 1) for a in n.args)
    return None


def check(tree: ast.TranslationUnit, stage: str, extensions: dict[str, str],
          sink: Sink, enabled: frozenset[str] = frozenset(), checker_cls: type | None = None
          ) -> tuple[Unit | None, Checker]:
    """``extensions``: the shader's #extension behaviours (GLSL names); ``enabled``: the
    WebGL extensions enabled on the context (some built-in constants follow them);
    ``checker_cls``: ``Checker`` or a dialect's subclass (``check_es3.CheckerES3``)."""
    checker_cls = checker_cls or Checker
    c = checker_cls(stage, extensions, sink, enabled)
    unit = c.run(tree)
    return unit, c


__all__ = ["check", "Checker", "Unit", "Symbol", "Function", "LoopPlan", "VOID"]
