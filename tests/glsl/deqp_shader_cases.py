"""dEQP's GLES3 shader library cases (``deqp/data/gles3/shaders/*.test``) as compile/link
cases, specialised the way ``deqp/modules/shared/glsShaderLibraryCase.js`` does.

A ``both`` source gives two cases, the source as the vertex shader (``${DECLARATIONS}`` =
``in highp vec4 dEQP_Position;`` plus an ``in`` per input value and an ``out`` per output,
``${OUTPUT}`` writes gl_Position) with a generated fragment shader, and as the fragment
shader (``layout(location = 0) out mediump vec4 dEQP_FragColor;``, comparison functions,
``ref_`` uniforms) with a generated vertex shader.  ``vertex`` + ``fragment`` sources are
specialised as the "only" variants.  ``expect`` is ``pass`` (the default) or
``build_successful`` (compile and link), ``compile_fail``, ``link_fail`` or
``compile_or_link_fail``.  Value checks are not replayed: only COMPILE/LINK_STATUS.
"""

from __future__ import annotations

import re
import textwrap
from dataclasses import dataclass
from pathlib import Path

_VALUE = re.compile(r"^\s*(input|output|uniform)\s+(?:(?:lowp|mediump|highp)\s+)?(\w+)"
                    r"(?:\s*\[\s*\d*\s*\])?\s+([\w.]+)\s*(?:=\s*(.*))?$", re.S)
_NUMBER = re.compile(r"true|false|[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_FLOAT_OF = {"int": "float", "uint": "float", "bool": "float", "ivec": "vec", "uvec": "vec",
             "bvec": "vec"}


@dataclass(frozen=True)
class DeqpCase:
    id: str
    expect: str
    vs: str
    fs: str
    # (storage, type, name, per-value component lists) of the case's value block
    values: tuple = ()


def _parse_values(text: str) -> list[list[float]]:
    """``[ a | b ]`` or one value: each value's numbers (true/false as 1/0)."""
    text = text.strip()
    items = text[1:-1].split("|") if text.startswith("[") else [text]
    return [[1.0 if n == "true" else 0.0 if n == "false" else float(n)
             for n in _NUMBER.findall(re.sub(r"\b[a-z]+[234](?:x[234])?\s*\(", "(",
                                                 re.sub(r"(\d)[uU]\b", r"\1", it)))]
            for it in items]


def _float_type(t: str) -> str:
    for prefix, repl in _FLOAT_OF.items():
        if t.startswith(prefix) and (t == prefix or t[len(prefix):].isdigit()):
            return repl + t[len(prefix):]
    return t


def _is_float(t: str) -> bool:
    return _float_type(t) == t


def _compare_functions(values: list[tuple[str, str, str]], use_float: bool) -> str:
    out = ""
    for t in sorted({t for s, t, _ in values if s == "output"}):
        if _is_float(t):
            if t.startswith("mat"):
                cols = int(t[3])
                rows = int(t[5]) if "x" in t else cols
                parts = [f"abs(a[{i}]-b[{i}])" for i in range(cols)]
                diff = parts[0]
                for p in parts[1:]:
                    diff = f"max({diff}, {p})"
                out += (f"bool isOk ({t} a, {t} b, float eps) {{ vec{rows} diff = {diff}; "
                        f"return all(lessThanEqual(diff, vec{rows}(eps))); }}\n")
            elif t == "float":
                out += ("bool isOk (float a, float b, float eps) { return (abs(a-b) <= "
                        "(eps*abs(b) + eps)); }\n")
            else:
                out += (f"bool isOk ({t} a, {t} b, float eps) {{ return all(lessThanEqual("
                        "abs(a-b), (eps*abs(b) + eps))); }\n")
        elif use_float:
            ft = _float_type(t)
            if t.startswith(("bool", "bvec")):
                half = "0.5" if ft == "float" else f"{ft}(0.5)"
                body = "(a > 0.5) == b" if ft == "float" else f"greaterThan(a, {half}) == b"
            elif ft == "float":
                one = "1u" if t == "uint" else "1"
                body = (f"float(b) <= a + 0.5 && a + 0.5 <= float(b+{one})")
            else:
                body = f"{t}(floor(a + 0.5)) == b"
            out += f"bool isOk ({ft} a, {t} b) {{ return ({body}); }}\n"
        else:
            out += f"bool isOk ({t} a, {t} b) {{ return (a == b); }}\n"
    return out


def _compare_op(dst: str, values: list[tuple[str, str, str]], prefix: str) -> str:
    out, first = "", True
    for s, t, name in values:
        if s != "output":
            continue
        out += "bool RES = " if first else "RES = RES && "
        first = False
        out += (f"isOk({name}, ref_{name}, 0.05);\n" if _is_float(t) else
                f"isOk({prefix}{name}, ref_{name});\n")
    return out + (f"{dst} = vec4(1.0);\n" if first else f"{dst} = vec4(RES, RES, RES, 1.0);\n")


def _vertex_case(src: str, values: list, version: str) -> tuple[str, str]:
    decl, setup, output = "in highp vec4 dEQP_Position;\n", "", "gl_Position = dEQP_Position;\n"
    for s, t, name in values:
        ft = _float_type(t)
        if s == "input":
            if _is_float(t):
                decl += f"in {ft} {name};\n"
            else:
                decl += f"in {ft} a_{name};\n"
                setup += f"{t} {name} = {t}(a_{name});\n"
        elif s == "output":
            if _is_float(t):
                decl += f"out {ft} {name};\n"
            else:
                decl += f"out {ft} v_{name};\n{t} {name};\n"
                output += f"v_{name} = {ft}({name});\n"
    vs = _fill(src, decl, setup, output, "gl_Position")
    fs = f"#version {version}\nprecision highp float;\nprecision highp int;\n\n"
    fs += "layout(location = 0) out mediump vec4 dEQP_FragColor;\n\n"
    fs += _compare_functions(values, True) + "\n"
    for s, t, name in values:
        if s == "output":
            ft = _float_type(t)
            fs += f"in {ft} {name};\n" if _is_float(t) else f"in {ft} v_{name};\n"
            fs += f"uniform {t} ref_{name};\n"
    fs += "\nvoid main()\n {\n\t" + _compare_op("dEQP_FragColor", values, "v_") + "}\n"
    return vs, fs


def _fragment_case(src: str, values: list, version: str) -> tuple[str, str]:
    vs = (f"#version {version}\nprecision highp float;\nprecision highp int;\n\n"
          "in highp vec4 dEQP_Position;\n")
    body = "\tgl_Position = dEQP_Position;\n"
    decl = _compare_functions(values, False)
    decl += "layout(location = 0) out mediump vec4 dEQP_FragColor;\n"
    setup = ""
    for s, t, name in values:
        ft = _float_type(t)
        if s == "input":
            vs += f"in {ft} a_{name};\n"
            if _is_float(t):
                vs += f"out {ft} {name};\n"
                body += f"\t{name} = a_{name};\n"
                decl += f"in {ft} {name};\n"
            else:
                vs += f"out {ft} v_{name};\n"
                body += f"\tv_{name} = a_{name};\n"
                decl += f"in {ft} v_{name};\n"
                scale = " * 1.0025" if t.startswith(("int", "ivec")) else ""
                setup += f"{t} {name} = {t}(v_{name}{scale});\n"
        elif s == "output":
            decl += f"uniform {t} ref_{name};\n{t} {name};\n"
    vs += "\nvoid main()\n {\n" + body + "}\n"
    output = _compare_op("dEQP_FragColor", values, "")
    return vs, _fill(src, decl, setup, output, "dEQP_FragColor")


def _fill(src: str, decl: str, setup: str, output: str, position_or_color: str) -> str:
    return (src.replace("${DECLARATIONS}", decl)
            .replace("${DECLARATIONS:single-line}", decl.replace("\n", " "))
            .replace("${SETUP}", setup).replace("${OUTPUT}", output)
            .replace("${POSITION_FRAG_COLOR}", position_or_color))


def _only(vs_src: str, fs_src: str, values: list) -> tuple[str, str]:
    vdecl, vsetup = "in highp vec4 dEQP_Position;\n", ""
    fdecl = _compare_functions(values, False)
    fdecl += "layout(location = 0) out mediump vec4 dEQP_FragColor;\n"
    for s, t, name in values:
        if s == "input":
            if _is_float(t):
                vdecl += f"in {t} {name};\n"
            else:
                vdecl += f"in {_float_type(t)} a_{name};\n"
                vsetup += f"{t} {name} = {t}(a_{name});\n"
        elif s == "uniform" and "." not in name:
            vdecl += f"uniform {t} {name};\n"
            fdecl += f"uniform {t} {name};\n"
        elif s == "output":
            fdecl += f"uniform {t} ref_{name};\n{t} {name};\n"
    vs = (vs_src.replace("${VERTEX_DECLARATIONS}", vdecl)
          .replace("${VERTEX_DECLARATIONS:single-line}", vdecl.replace("\n", " "))
          .replace("${VERTEX_SETUP}", vsetup)
          .replace("${VERTEX_OUTPUT}", "gl_Position = dEQP_Position;\n"))
    fs = (fs_src.replace("${FRAGMENT_DECLARATIONS}", fdecl)
          .replace("${FRAGMENT_DECLARATIONS:single-line}", fdecl.replace("\n", " "))
          .replace("${FRAGMENT_OUTPUT}", _compare_op("dEQP_FragColor", values, ""))
          .replace("${FRAG_COLOR}", "dEQP_FragColor"))
    return vs, fs


_SOURCE = re.compile(r'^\s*(both|vertex|fragment)\s+""\n(.*?)\n\s*""\s*$', re.S | re.M)


def _cases_of(text: str, file_id: str) -> list[DeqpCase]:
    out: list[DeqpCase] = []
    groups: list[str] = []
    lines = text.split("\n")
    i = 0
    while i < len(lines):
        words = lines[i].split()
        if words[:1] == ["group"]:
            groups.append(words[1])
        elif words[:1] == ["end"] and groups:
            groups.pop()
        elif words[:1] == ["case"]:
            j = i + 1
            while j < len(lines) and lines[j].split()[:1] != ["end"]:
                if lines[j].strip().endswith('""') and lines[j].split()[0] in (
                        "both", "vertex", "fragment"):  # skip the source up to its closing ""
                    j += 1
                    while j < len(lines) and lines[j].strip() != '""':
                        j += 1
                j += 1
            out += _case(words[1], "\n".join(lines[i + 1:j]),
                         ".".join([file_id] + groups + [words[1]]))
            i = j
        i += 1
    return out


def _case(name: str, body: str, cid: str) -> list[DeqpCase]:
    expect = re.search(r"^\s*expect\s+(\w+)", body, re.M)
    version = re.search(r"^\s*version\s+(\d+)", body, re.M)
    ver = version.group(1) if version else "100"
    ver_text = f"{ver} es" if ver == "300" else ver
    values = []
    # (the sources are string literals of the .test format: "\\" is one backslash)
    sources = {kind: textwrap.dedent(src).replace("\\\\", "\\")
               for kind, src in _SOURCE.findall(body)}
    head = _SOURCE.sub("", body)  # (shader text may contain "values" and braces)
    vb = re.search(r"^\s*values\s*\{([^}]*)\}", head, re.M)
    data = []
    for item in (vb.group(1) if vb else "").split(";"):
        m = _VALUE.match(item)
        if m:
            values.append((m.group(1), m.group(2), m.group(3)))
            data.append((m.group(1), m.group(2), m.group(3),
                         _parse_values(m.group(4)) if m.group(4) else []))
    exp = expect.group(1) if expect else "pass"
    if "both" in sources:
        src = sources["both"]
        vs1, fs1 = _vertex_case(src, values, ver_text)
        vs2, fs2 = _fragment_case(src, values, ver_text)
        return [DeqpCase(cid + ".vertex", exp, vs1, fs1, tuple(data)),
                DeqpCase(cid + ".fragment", exp, vs2, fs2, tuple(data))]
    if "vertex" in sources and "fragment" in sources:
        vs, fs = _only(sources["vertex"], sources["fragment"], values)
        return [DeqpCase(cid, exp, vs, fs, tuple(data))]
    return []


def load(root: Path) -> list[DeqpCase]:
    out: list[DeqpCase] = []
    for path in sorted(root.glob("*.test")):
        out += _cases_of(path.read_text(encoding="utf-8"), path.stem)
    return out


def judge(case: DeqpCase) -> tuple[bool, str]:
    from pywebgl.glsl import compile_shader, link_program

    v = compile_shader(case.vs, "vertex", max_version=300)
    f = compile_shader(case.fs, "fragment", max_version=300)
    compiled = v.ok and f.ok
    linked = compiled and link_program(v, f, {}).ok
    log = (v.info_log + f.info_log).strip()[:300]
    if case.expect in ("pass", "build_successful"):
        return linked, log if not compiled else "link failed"
    if case.expect == "compile_fail":
        return not compiled, "compiled"
    if case.expect == "link_fail":
        return compiled and not linked, log if not compiled else "linked"
    if case.expect == "compile_or_link_fail":
        return not linked, "linked"
    return False, f"unknown expectation {case.expect}"


# --------------------------------------------------------------- running the values --

_SHAPES = {"float": (), "int": (), "uint": (), "bool": ()}
_DTYPES = {"float": "float32", "int": "int32", "uint": "uint32", "bool": "int32"}


def _glsl_shape(t: str) -> tuple[int, ...] | None:
    from pywebgl.glsl.types import BASIC, Type

    if t not in BASIC or Type(t).is_sampler:
        return None
    tt = Type(t)
    if tt.is_matrix:
        return (tt.size, tt.rows)
    return (tt.size,) if tt.size > 1 else ()


def _value(t: str, nums: list[float]):  # noqa: ANN202 - a typed NumPy value, lane axis first
    import numpy as np

    from pywebgl.glsl.types import Type

    shape = _glsl_shape(t)
    count = int(np.prod(shape)) if shape else 1
    tt = Type(t)
    if len(nums) == 1 and count > 1:
        if tt.is_matrix:
            m = np.zeros(shape)
            for k in range(min(shape)):
                m[k, k] = nums[0]
            flat = m
        else:
            flat = np.full(shape, nums[0])
    else:
        flat = np.array(nums[:count], dtype=np.float64).reshape(shape)
    return flat.astype(_DTYPES[tt.kind])


def runnable(case: DeqpCase) -> bool:
    return (case.expect == "pass" and bool(case.values) and
            all(_glsl_shape(t) is not None and "." not in n and v for _, t, n, v in case.values))


def run_values(case: DeqpCase) -> tuple[bool, str]:
    """Run the case once per value index as dEQP draws it: inputs as attributes, outputs
    compared against ``ref_`` uniforms by the generated shader, which writes
    (RES, RES, RES, 1); every index must give RES true."""
    import numpy as np

    from pywebgl.glsl import compile_shader, link_program

    v = compile_shader(case.vs, "vertex", max_version=300)
    f = compile_shader(case.fs, "fragment", max_version=300)
    linked = link_program(v, f, {})
    if not linked.ok:
        return False, "did not link"
    exe = linked.executable
    locs = {a.name: a.location for a in linked.attributes}
    count = max(len(vals) for s, _, _, vals in case.values if s != "uniform") \
        if any(s != "uniform" for s, _, _, _ in case.values) else 1
    for i in range(count):
        attrs = {}
        uniforms = {}
        for storage, t, name, vals in case.values:
            val = _value(t, vals[min(i, len(vals) - 1)])
            if storage == "input":
                for key in (name, "a_" + name):
                    if key in locs:
                        cols = val.reshape(val.shape[0], -1) if val.ndim == 2 else \
                            val.reshape(1, -1)
                        for c in range(cols.shape[0]):
                            a = np.array([[0, 0, 0, 1]], np.float32)
                            a[0, : cols.shape[1]] = cols[c]
                            attrs[locs[key] + c] = a
            elif storage == "output":
                uniforms["ref_" + name] = val[None]
            else:
                uniforms[name] = val[None]
        if "dEQP_Position" in locs:
            attrs[locs["dEQP_Position"]] = np.array([[0, 0, 0, 1]], np.float32)
        out = exe.run_vertex(attrs, uniforms, {}, 1)
        frag = exe.run_fragment(out.varyings, np.zeros((1, 4), np.float32), np.ones(1, bool),
                                None, uniforms, {}, False)
        color = np.asarray(frag.color)[0]
        if not (color[:3] > 0.5).all():
            return False, f"value {i}: the comparison failed ({color.tolist()})"
    return True, ""
