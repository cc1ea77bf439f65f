"""The compiled shader back end (``codegen_numba``, ``PYWEBGL_BACKEND=compiled``) gives the
NumPy back end's bytes: built-ins over edge inputs (NaN, inf, denormals, negative zero),
discard and control flow, texture filter/wrap/mipmap/cube lookups, every lesson scene, the
differential scenes and the rendered conformance programs.  Skipped without Numba.

Bit equality is asserted on raw float32 outputs, with every NaN counted equal to every
other NaN: which NaN operand NumPy's loops propagate (sign, payload) depends on the loop it
picks, and no pixel can tell them apart (a NaN colour channel stores the same byte).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("numba", reason="the compiled back end needs Numba (pip install '.[fast]')")

from pywebgl import Canvas  # noqa: E402
from pywebgl.glsl import backend, compile_shader, link_program  # noqa: E402
from pywebgl.glsl.codegen_numba import Decline, generate  # noqa: E402

HERE = Path(__file__).resolve().parent
F32 = np.float32

VS = ("attribute vec4 a_position; varying vec4 a; varying vec4 b; varying vec4 c;\n"
      "void main() { gl_Position = a_position; a = a_position; b = a_position; "
      "c = a_position; }")
HEAD = "precision highp float;\nvarying vec4 a;\nvarying vec4 b;\nvarying vec4 c;\n"


@pytest.fixture(autouse=True)
def _compiled(monkeypatch, tmp_path_factory) -> None:
    monkeypatch.setenv("PYWEBGL_BACKEND", "compiled")
    monkeypatch.delenv("PYWEBGL_COMPILED", raising=False)


def _link(fs_body: str, head: str = HEAD):
    vs = compile_shader(VS, "vertex")
    fs = compile_shader(head + fs_body, "fragment")
    assert fs.ok, fs.info_log
    r = link_program(vs, fs, {})
    assert r.ok, r.info_log
    return r.executable


def _same(x: np.ndarray, y: np.ndarray) -> bool:
    x, y = np.asarray(x), np.asarray(y)
    if x.shape != y.shape:
        return False
    if x.dtype.kind != "f":
        return bool(np.array_equal(x, y))
    nan = np.isnan(x)
    return bool(np.array_equal(nan, np.isnan(y)) and
                np.array_equal(x[~nan].view(np.uint32), y[~nan].view(np.uint32)))


EDGE = np.array([0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 2.0, 3.0, 1e-40, -1e-40, 1e-45, 1.1754944e-38,
                 np.inf, -np.inf, np.nan, -np.nan, 3.4028235e38, -3.4028235e38, 1e20, -1e20,
                 0.1, 7.25, -13.5, 100.0, 0.999999, 1.000001, 1e-7, 65504.0], dtype=F32)


def _lanes(m: int, seed: int) -> np.ndarray:
    """(m, 12) varyings a, b, c: every pair of edge values plus random ones."""
    rng = np.random.default_rng(seed)
    v = rng.choice(EDGE, size=(m, 12)).astype(F32)
    rnd = rng.standard_normal((m, 12)).astype(F32) * F32(4.0)
    pick = rng.random((m, 12)) < 0.3
    v[pick] = rnd[pick]
    return v


def _run_both(exe, v: np.ndarray, quads: bool = False):
    m = v.shape[0]
    fc = np.zeros((m, 4), F32)
    fc[:, 0] = np.arange(m) % 16 + 0.5
    fc[:, 1] = np.arange(m) // 16 + 0.5
    ff = np.ones(m, bool)
    uniforms = {"u": np.array([0.75], F32), "ui": np.array([3], np.int32),
                "w": np.array([0.5, -1.0, 2.0, 1e-39], F32),
                "uv": np.array([[0.25, -2.0, 0.0, 5.0]], F32)}
    got = exe.run_fragment(v, fc, ff, None, uniforms, {}, quads)
    want = exe._np.run_fragment(v, fc, ff, None, uniforms, {}, quads)
    return got, want


def _assert_same_fragments(exe, seeds=(1, 2), sizes=(7, 256)) -> None:
    assert exe.backend["fragment"] == "compiled", exe.backend_reason
    for m in sizes:
        for seed in seeds:
            v = _lanes(m, seed)
            got, want = _run_both(exe, v)
            assert _same(got.kept, want.kept)
            bad = ~np.all(_eq_mask(got.color, want.color), axis=1)
            assert not bad.any(), (f"{int(bad.sum())} lanes differ; first: inputs "
                                   f"{v[bad][0].tolist()} compiled {got.color[bad][0].tolist()} "
                                   f"numpy {np.asarray(want.color)[bad][0].tolist()}")


def _eq_mask(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    x, y = np.asarray(x, F32), np.asarray(y, F32)
    return (x.view(np.uint32) == y.view(np.uint32)) | (np.isnan(x) & np.isnan(y))


# -- built-ins over edge inputs -------------------------------------------------------------

UNARY = ["radians", "degrees", "sqrt", "inversesqrt", "abs", "sign", "floor", "ceil", "fract",
         "sin", "cos", "tan", "asin", "acos", "atan", "exp", "log", "exp2", "log2"]
BINARY = ["mod", "min", "max", "step", "pow", "atan", "reflect", "matrixCompMult"]


@pytest.mark.parametrize("name", UNARY)
def test_unary_builtin_matches_numpy(name: str) -> None:
    exe = _link(f"void main() {{ gl_FragColor = {name}(a) + vec4({name}(b.x)); }}")
    _assert_same_fragments(exe)


@pytest.mark.parametrize("name", BINARY)
def test_binary_builtin_matches_numpy(name: str) -> None:
    if name == "matrixCompMult":
        body = "mat2 r = matrixCompMult(mat2(a), mat2(b)); gl_FragColor = vec4(r[0], r[1]);"
    elif name == "reflect":
        body = "gl_FragColor = vec4(reflect(a.xyz, b.xyz), reflect(a.x, b.x));"
    elif name in ("mod", "min", "max"):
        body = (f"gl_FragColor = {name}(a, b) + {name}(a, b.x) + "
                f"vec4({name}(a.xy, b.zw), {name}(a.z, b.w), {name}(c.x, c.y));")
    elif name == "step":
        body = "gl_FragColor = step(a, b) + step(b.x, a) + vec4(step(a.xy, b.zw), step(a.z, b.w), 0.0);"
    else:
        body = (f"gl_FragColor = {name}(a, b) + "
                f"vec4({name}(a.xy, b.zw), {name}(a.z, b.w), {name}(c.x, c.y));")
    _assert_same_fragments(_link(f"void main() {{ {body} }}"))


@pytest.mark.parametrize("body", [
    "gl_FragColor = clamp(a, b, c) + clamp(a, b.x, c.y);",
    "gl_FragColor = mix(a, b, c) + mix(a, b, c.x);",
    "gl_FragColor = smoothstep(a, b, c) + smoothstep(a.x, b.y, c);",
    "gl_FragColor = vec4(refract(a.xyz, b.xyz, c.x), refract(a.x, b.x, c.y));",
    "gl_FragColor = vec4(faceforward(a.xyz, b.xyz, c.xyz), faceforward(a.x, b.x, c.x));",
    "gl_FragColor = vec4(length(c.x), length(a.xyz), length(a.xy), distance(a.zx, b.yy));",
    "gl_FragColor = vec4(dot(a.zyx, b.xyz), dot(a.xyz, b.xyz), dot(a.xy, b.xy), dot(a.x, b.x));",
    "gl_FragColor = vec4(cross(a.xyz, b.xyz), distance(a.xyz, c.xyz));",
    "gl_FragColor = vec4(normalize(b.xzy), normalize(c.xy).x) + vec4(normalize(c.w));",
    "bvec4 l = lessThan(a, b); bvec4 e = equal(a, b); bvec4 g = greaterThanEqual(a, c);\n"
    "gl_FragColor = vec4(l) + vec4(e) * 2.0 + vec4(g) * 4.0 + vec4(any(l), all(g), "
    "float(not(e).x), float(notEqual(a.xy, b.xy).y));",
    "ivec4 i = ivec4(a * 10.0); ivec4 j = ivec4(b * 3.0) + ivec4(1);\n"
    "gl_FragColor = vec4(i / j) + vec4(i * j) + vec4(-i) + vec4(i - j * 7);",
    "bool t = a.x > b.x ^^ c.y < 0.0; bool u = !(a.y == b.y) || c.z >= a.w && b.z != 0.0;\n"
    "gl_FragColor = vec4(float(t), float(u), float(bool(a.x)), float(int(b.y)));",
    "mat3 m = mat3(a.xyz, b.xyz, c.xyz); mat3 n = m * 2.0 + mat3(1.0) - m / c.w;\n"
    "mat4 q = mat4(m); mat2 p = mat2(q);\n"
    "gl_FragColor = vec4(n[0] + n[1] + n[2], p[1][0]) + q[3] + vec4(m[2], 0.0);",
    "vec4 v = a; v.zx = b.yw; v.y += c.x; v[1] *= 2.0; v.w = v.w / c.y;\n"
    "float s = 0.0; for (int k = 0; k < 4; k++) { v[k] += 9.0; s += a[k] * w[k]; }\n"
    "mat2 mm = mat2(a); for (int k = 1; k >= 0; k--) { mm[k] = mm[k].yx; }\n"
    "gl_FragColor = v.wzyx + vec4(s, mm[0], mm[1].y) + (a.x > 0.0 ? b : c);",
    "float x = a.x; x++; ++x; float y = x--; gl_FragColor = vec4(x, y, --x, -x);",
    "gl_FragColor = vec4(uv.x * u, float(ui) * a.y, uv.zw) + vec4(a.x, a.y, a.z, 1.0);",
])
def test_expression_matches_numpy(body: str) -> None:
    head = HEAD + "uniform float u; uniform int ui; uniform vec4 uv; uniform float w[4];\n"
    _assert_same_fragments(_link(f"void main() {{ {body} }}", head))


def test_discard_and_early_return_keep_the_numpy_lanes() -> None:
    exe = _link("""void main() {
      gl_FragColor = vec4(0.25);
      if (a.x > 0.5) discard;
      if (b.y < 0.0) { gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); return; }
      for (int i = 0; i < 4; i++) {
        if (float(i) > c.z) break;
        if (float(i) == c.w) continue;
        gl_FragColor += vec4(0.125);
        if (c.x > 10.0) discard;
      }
      gl_FragColor.a = pow(abs(a.z), 2.0);
    }""")
    _assert_same_fragments(exe, seeds=(1, 2, 3))
    v = _lanes(256, 4)
    got, want = _run_both(exe, v)
    assert (~want.kept).any() and want.kept.any()  # the test exercises both outcomes


def test_user_functions_are_expanded() -> None:
    exe = _link("""
    float f(float x, inout vec2 acc, out float y) {
      acc += vec2(x, 1.0);
      y = x * 2.0;
      if (x < 0.0) return -x;
      for (int i = 0; i < 3; i++) { if (float(i) > x) return float(i); }
      return x;
    }
    void g(vec4 p) { if (p.w > 1.0) discard; }
    void main() {
      vec2 acc = vec2(0.0);
      float y;
      float r = f(a.x, acc, y) + f(b.y, acc, y);
      g(c);
      gl_FragColor = vec4(r, acc, y);
    }""")
    _assert_same_fragments(exe, seeds=(1, 2, 3))


def test_arrays_and_structs_match_numpy() -> None:
    head = HEAD + """struct L { vec3 dir; float k; bool on; };
    struct M { L l[2]; ivec2 n; };
    uniform L ul; uniform L uls[2]; uniform float w[4];
    """
    exe = _link("""
    L make(vec3 d, float k) { return L(d, k, k > 0.0); }
    void main() {
      float x[3]; vec2 y[2];
      x[0] = a.x; x[1] = a.y; x[2] = x[0] * x[1];
      y[0] = b.xy; y[1] = y[0].yx * 2.0;
      M m; m.l[0] = make(a.xyz, c.x); m.l[1] = ul; m.n = ivec2(3, -1);
      vec3 acc = vec3(0.0);
      for (int i = 0; i < 2; i++) {
        if (m.l[i].on) acc += m.l[i].dir * m.l[i].k;
        acc += uls[i].dir * w[i + 1];
        y[i].x += x[i + 1];
        m.l[i].dir.y = float(m.n[i]);
      }
      L q = m.l[1];
      bool same = q == ul;
      gl_FragColor = vec4(acc + m.l[0].dir, float(same) + y[0].x + y[1].y + x[2]);
    }""", head)
    assert exe.backend["fragment"] == "compiled", exe.backend_reason
    for m in (7, 256):
        v = _lanes(m, 3)
        fc = np.zeros((m, 4), F32)
        uniforms = {"ul.dir": np.array([[0.5, -1.0, 2.0]], F32), "ul.k": np.array([1.5], F32),
                    "ul.on": np.array([1], np.int32), "w": np.array([0.5, -1.0, 2.0, 3.0], F32),
                    "uls[0].dir": np.array([[1.0, 2.0, 3.0]], F32),
                    "uls[1].dir": np.array([[-1.0, 0.25, 8.0]], F32)}
        got = exe.run_fragment(v, fc, np.ones(m, bool), None, uniforms, {}, False)
        want = exe._np.run_fragment(v, fc, np.ones(m, bool), None, uniforms, {}, False)
        assert np.all(_eq_mask(got.color, want.color))


def test_derivatives_of_lane_invariant_values_match_numpy(monkeypatch) -> None:
    """The NumPy kernel's derivative of a uniform is 0, even of inf (inf - inf would be
    NaN): the compiled back end passes such arguments with one lane, as NumPy has them."""
    monkeypatch.setenv("PYWEBGL_BACKEND", "compiled")
    head = "#extension GL_OES_standard_derivatives : enable\n" + HEAD + "uniform float u;\n"
    vs = compile_shader(VS, "vertex")
    src = head + ("void main() { vec2 p = a.xy * 3.0; p.x += b.z;\n"
                  " gl_FragColor = vec4(dFdx(p), dFdy(u / 0.0), fwidth(a.z + u)); }")
    fs = compile_shader(src, "fragment", frozenset({"OES_standard_derivatives"}))
    assert fs.ok, fs.info_log
    exe = link_program(vs, fs, {}).executable
    assert exe.backend["fragment"] == "compiled", exe.backend_reason
    v = _lanes(256, 5)
    fc = np.zeros((256, 4), F32)
    for quads in (True, False):
        got = exe.run_fragment(v, fc, np.ones(256, bool), None, {"u": np.array([2.0], F32)},
                               {}, quads)
        want = exe._np.run_fragment(v, fc, np.ones(256, bool), None,
                                    {"u": np.array([2.0], F32)}, {}, quads)
        assert np.all(_eq_mask(got.color, want.color))
    # a variable assigned a lane-invariant value in one arm: NumPy's shape is a run-time
    # matter, so that derivative stays on NumPy
    fs = compile_shader(head + "void main() { vec2 p = a.xy; if (a.z > 0.0) p = vec2(u);\n"
                        " gl_FragColor = vec4(dFdx(p), 0.0, 1.0); }", "fragment",
                        frozenset({"OES_standard_derivatives"}))
    exe = link_program(vs, fs, {}).executable
    assert exe.backend["fragment"] == "numpy" and "lane shape" in exe.backend_reason


def test_split_points_under_masks_match_numpy() -> None:
    # exp2/sin inside divergent ifs, after a discard, and nested in each other
    exe = _link("""void main() {
      vec4 r = vec4(0.0);
      if (a.x > 0.0) { r.x = exp2(b.x); if (a.y > 0.0) r.y = sin(c.y); }
      else { r.z = log2(abs(b.z)) + pow(abs(sin(a.z)), 2.5); }
      if (r.x > 4.0) discard;
      r.w = cos(r.x + r.z);
      gl_FragColor = r;
    }""")
    _assert_same_fragments(exe, seeds=(1, 2, 3))


@pytest.mark.parametrize("src, why", [
    ("uniform mat4 m; void main() { gl_FragColor = m * a; }", "matrix products"),
    ("void main() { gl_FragColor = normalize(a.xyzz); }", "built-in normalize"),
    ("uniform sampler2D t[2]; void main() { for (int i = 0; i < 2; i++) "
     "{ gl_FragColor += texture2D(t[i], a.xy); } }", "inside a loop"),
    ("void main() { for (int i = 0; i < 2000; i++) { gl_FragColor += vec4(a.x); } }",
     "loop of more than"),
    ("void main() { for (int i = 0; i < 2; i++) { gl_FragColor += sin(a); } }",
     "inside a loop"),
])
def test_uncovered_programs_stay_on_numpy(src: str, why: str) -> None:
    vs = compile_shader(VS, "vertex")
    fs = compile_shader(HEAD + src, "fragment")
    assert fs.ok, fs.info_log
    with pytest.raises(Decline, match=why):
        generate(fs.unit)
    exe = link_program(vs, fs, {}).executable
    assert exe.backend["fragment"] == "numpy" and why in exe.backend_reason
    got, want = _run_both(exe, _lanes(64, 1))
    assert _same(got.color, want.color)


def test_generated_code_has_a_real_file_and_glsl_lines(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("PYWEBGL_KERNEL_CACHE", str(tmp_path))
    exe = _link("void main() {\n  vec4 x = a * 2.0;\n  gl_FragColor = sin(x);\n}")
    _run_both(exe, _lanes(8, 1))
    files = list(tmp_path.glob("glsl_fs_*.py"))
    assert len(files) == 1
    text = files[0].read_text()
    assert "# glsl:6" in text and "# glsl:7" in text and "def run(" in text


def test_auto_compiles_a_program_once_it_is_hot(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("PYWEBGL_KERNEL_CACHE", str(tmp_path))
    monkeypatch.setenv("PYWEBGL_BACKEND", "auto")
    monkeypatch.setattr(backend, "HOT_LANES", 600)
    runs = _spy_compiled(monkeypatch)
    exe = _link("void main() { gl_FragColor = a * 0.5 + exp2(b); }")
    assert exe.backend["fragment"] == "compiled" and "after 600 lanes" in exe.backend_reason
    for k in range(5):  # 256 lanes each: NumPy while fewer than 600 lanes were shaded
        got, want = _run_both(exe, _lanes(256, k))
        assert _same(got.color, want.color)
        assert runs[0] == max(0, k - 1)
    # a new program with the same source finds its kernels cached: compiled at once
    runs[0] = 0
    exe2 = _link("void main() { gl_FragColor = a * 0.5 + exp2(b); }")
    _run_both(exe2, _lanes(8, 1))
    assert runs[0] == 1


def test_an_unusable_kernel_cache_falls_back_to_numpy(tmp_path, monkeypatch) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    monkeypatch.setenv("PYWEBGL_KERNEL_CACHE", str(blocker / "shaders"))
    exe = _link("void main() { gl_FragColor = a * 0.25 + vec4(0.125); }")
    with pytest.warns(RuntimeWarning, match="could not be built"):
        got, want = _run_both(exe, _lanes(16, 1))
    assert _same(got.color, want.color)
    assert exe.backend["fragment"] == "numpy" and "compiling it failed" in exe.backend_reason


def test_backend_selection(monkeypatch) -> None:
    monkeypatch.setenv("PYWEBGL_BACKEND", "numpy")
    assert backend.active()[0] == "numpy"
    exe = _link("void main() { gl_FragColor = a; }")
    assert exe.backend == {"vertex": "numpy", "fragment": "numpy"}
    monkeypatch.setenv("PYWEBGL_BACKEND", "auto")
    assert backend.active()[0] == "compiled"
    monkeypatch.setenv("PYWEBGL_COMPILED", "0")
    kind, why = backend.active()
    assert kind == "numpy" and "PYWEBGL_COMPILED=0" in why
    monkeypatch.delenv("PYWEBGL_COMPILED")
    monkeypatch.setenv("PYWEBGL_BACKEND", "fast-please")
    with pytest.warns(RuntimeWarning, match="PYWEBGL_BACKEND='fast-please' is not one of"):
        assert backend.requested() == "auto"


# -- textures: the lookups run through the same runtime functions ------------------------


def _draw_textured(fs_body: str, tex: dict, size: int = 24) -> np.ndarray:
    w = h = size
    gl = Canvas(w, h).getContext("webgl", {"antialias": False, "preserveDrawingBuffer": True})
    vs = ("attribute vec2 p; varying vec2 uv; void main() { gl_Position = vec4(p, 0.0, 1.0); "
          "uv = p * 1.7 + vec2(0.3, -0.2); }")
    fs = "precision highp float; varying vec2 uv; uniform sampler2D s; uniform samplerCube q;" \
        + fs_body
    prog = gl.createProgram()
    for src, kind in ((vs, gl.VERTEX_SHADER), (fs, gl.FRAGMENT_SHADER)):
        sh = gl.createShader(kind)
        gl.shaderSource(sh, src)
        gl.compileShader(sh)
        assert gl.getShaderParameter(sh, gl.COMPILE_STATUS), gl.getShaderInfoLog(sh)
        gl.attachShader(prog, sh)
    gl.linkProgram(prog)
    gl.useProgram(prog)
    rng = np.random.default_rng(5)
    plain = {"min": GL_LINEAR, "mag": GL_LINEAR, "wrap": GL_CLAMP}
    for unit, cube in ((0, False), (1, True)):  # a 2D texture on unit 0, a cube map on 1
        params = tex if bool(tex.get("cube")) == cube else plain
        target = gl.TEXTURE_CUBE_MAP if cube else gl.TEXTURE_2D
        gl.activeTexture(gl.TEXTURE0 + unit)
        gl.bindTexture(target, gl.createTexture())
        faces = [gl.TEXTURE_CUBE_MAP_POSITIVE_X + f for f in range(6)] if cube \
            else [gl.TEXTURE_2D]
        for face in faces:
            img = rng.integers(0, 256, (8, 8, 4), dtype=np.uint8)
            gl.texImage2D(face, 0, gl.RGBA, 8, 8, 0, gl.RGBA, gl.UNSIGNED_BYTE, img)
        if params.get("mipmap"):
            gl.generateMipmap(target)
        gl.texParameteri(target, gl.TEXTURE_MIN_FILTER, params["min"])
        gl.texParameteri(target, gl.TEXTURE_MAG_FILTER, params["mag"])
        gl.texParameteri(target, gl.TEXTURE_WRAP_S, params.get("wrap", gl.REPEAT))
        gl.texParameteri(target, gl.TEXTURE_WRAP_T, params.get("wrap", gl.REPEAT))
    gl.uniform1i(gl.getUniformLocation(prog, "s"), 0)
    gl.uniform1i(gl.getUniformLocation(prog, "q"), 1)
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(gl.ARRAY_BUFFER, np.array([-1, -1, 1, -1, -1, 1, 1, 0.6], F32), gl.STATIC_DRAW)
    loc = gl.getAttribLocation(prog, "p")
    gl.enableVertexAttribArray(loc)
    gl.vertexAttribPointer(loc, 2, gl.FLOAT, False, 0, 0)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    assert gl.getError() == 0
    return gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE)


GL_NEAREST, GL_LINEAR = 0x2600, 0x2601
GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR = 0x2700, 0x2703
GL_REPEAT, GL_CLAMP, GL_MIRRORED = 0x2901, 0x812F, 0x8370
TEXTURES = {
    "nearest-repeat": {"min": GL_NEAREST, "mag": GL_NEAREST},
    "linear-clamp": {"min": GL_LINEAR, "mag": GL_LINEAR, "wrap": GL_CLAMP},
    "linear-mirrored": {"min": GL_LINEAR, "mag": GL_LINEAR, "wrap": GL_MIRRORED},
    "mip-nearest": {"min": GL_NEAREST_MIPMAP_NEAREST, "mag": GL_LINEAR, "mipmap": True},
    "mip-linear": {"min": GL_LINEAR_MIPMAP_LINEAR, "mag": GL_NEAREST, "mipmap": True},
    "cube-linear": {"min": GL_LINEAR, "mag": GL_LINEAR, "cube": True, "wrap": GL_CLAMP},
    "cube-mip": {"min": GL_LINEAR_MIPMAP_LINEAR, "mag": GL_LINEAR, "cube": True,
                 "mipmap": True, "wrap": GL_CLAMP},
}
LOOKUPS = [
    "void main() { gl_FragColor = texture2D(s, uv * 3.0) * 0.5 + texture2D(s, uv, 1.5) * 0.5; }",
    "void main() { vec4 c = vec4(0.2); if (uv.x > 0.4) { c = texture2D(s, uv.yx * 5.0); }\n"
    " else { c = texture2DProj(s, vec3(uv, 1.5)); } if (c.g < 0.2) discard;\n"
    " gl_FragColor = c + textureCube(q, vec3(uv, 0.5 - uv.x)); }",
    "void main() { gl_FragColor = texture2D(s, vec2(0.3, 0.6)) + "
    "textureCube(q, vec3(uv.x, -1.0, uv.y * 3.0), -0.5); }",
    "uniform vec2 k; void main() { vec2 c = uv * 2.0; c += vec2(0.1); vec2 d = c.yx;\n"
    " gl_FragColor = texture2D(s, d) * 0.5 + texture2D(s, k / 0.0) * 0.25 +"
    " texture2D(s, k) * 0.25; }",
]


@pytest.mark.parametrize("mode", list(TEXTURES))
@pytest.mark.parametrize("lookup", range(len(LOOKUPS)))
def test_texture_lookups_match_numpy(monkeypatch, mode: str, lookup: int) -> None:
    out = {}
    for b in ("numpy", "compiled"):
        monkeypatch.setenv("PYWEBGL_BACKEND", b)
        out[b] = _draw_textured(LOOKUPS[lookup], TEXTURES[mode])
    assert np.array_equal(out["numpy"], out["compiled"]), \
        int((out["numpy"] != out["compiled"]).sum())
    assert len(np.unique(out["numpy"].reshape(-1, 4), axis=0)) > 4  # a real texture image


# -- whole scenes ----------------------------------------------------------------------------


def _spy_compiled(monkeypatch) -> list[int]:
    runs = [0]
    orig = backend.CompiledFragment.run

    def run(self, *args, **kw):
        runs[0] += 1
        return orig(self, *args, **kw)

    monkeypatch.setattr(backend.CompiledFragment, "run", run)
    return runs


def _lesson_frames(lesson: int) -> list[np.ndarray]:
    from pywebgl.lessons.host import FORCED_REFERENCE_ATTRIBUTES, LessonHost

    canvas = Canvas(160, 120)
    host = LessonHost(lesson, canvas=canvas, context_attributes=FORCED_REFERENCE_ATTRIBUTES)
    host.start()
    frames = []
    for _ in range(3):
        host.step(250)
        if host.pending_frames == 0:
            host.page.drawScene()
        frames.append(host.gl.readPixels(0, 0, 160, 120, host.gl.RGBA, host.gl.UNSIGNED_BYTE))
    host.close()
    return frames


@pytest.mark.parametrize("lesson", range(1, 17))
def test_lesson_frames_match_numpy(monkeypatch, lesson: int) -> None:
    monkeypatch.setenv("PYWEBGL_BACKEND", "numpy")
    want = _lesson_frames(lesson)
    monkeypatch.setenv("PYWEBGL_BACKEND", "compiled")
    runs = _spy_compiled(monkeypatch)
    got = _lesson_frames(lesson)
    for i, (g, w) in enumerate(zip(got, want, strict=True)):
        assert np.array_equal(g, w), f"frame {i}: {int((g != w).any(axis=-1).sum())} pixels"
    assert runs[0] > 0, "no fragment shader of this lesson ran compiled"


def test_differential_scenes_match_numpy(monkeypatch) -> None:
    sys.path.insert(0, str(HERE.parent.parent))
    from tests.differential.harness import run_pywebgl
    from tests.differential.scenes import SCENES

    runs = _spy_compiled(monkeypatch)
    differ = []
    for name, spec in SCENES.items():
        outs = {}
        for b in ("numpy", "compiled"):
            monkeypatch.setenv("PYWEBGL_BACKEND", b)
            ours, _ = run_pywebgl(spec.fn, spec.w, spec.h, spec.attrs, spec.composite)
            outs[b] = ours.outputs
        if len(outs["numpy"]) != len(outs["compiled"]) or not all(
                _same(x, y) for x, y in zip(outs["numpy"], outs["compiled"], strict=True)):
            differ.append(name)
    assert not differ, differ
    assert runs[0] > 20


def test_conformance_render_programs_match_numpy(monkeypatch) -> None:
    """A sample of ``conformance_cases.CASES`` (every case: ``PYWEBGL_BACKEND_SWEEP=1``)."""
    import os

    sys.path.insert(0, str(HERE))
    from conformance_cases import CASES
    from oracle.pyside import render

    cases = CASES if os.environ.get("PYWEBGL_BACKEND_SWEEP") == "1" else CASES[::8]
    runs = _spy_compiled(monkeypatch)
    differ = []
    for c in cases:
        out = {}
        for b in ("numpy", "compiled"):
            monkeypatch.setenv("PYWEBGL_BACKEND", b)
            out[b] = render(c.vs, c.fs, list(c.exts), c.w, c.h, c.mode,
                            [list(u) for u in c.uniforms], [list(t) for t in c.textures])
        (ok1, _, p1), (ok2, _, p2) = out["numpy"], out["compiled"]
        if ok1 != ok2 or (p1 is not None and not np.array_equal(p1, p2)):
            differ.append(c.name)
    assert not differ, differ
    assert runs[0] > len(cases) // 3


def test_compiling_a_kernel_is_not_charged_to_the_draw_budget(tmp_path, monkeypatch) -> None:
    """A cold compile takes seconds; the draw's shading budget must not see it.  The budget
    (0.5 s) is ~20x what shading the 200x200 quad takes here, and below a cold compile."""
    monkeypatch.setenv("PYWEBGL_KERNEL_CACHE", str(tmp_path))
    monkeypatch.setenv("PYWEBGL_DRAW_TIMEOUT", "0.5")
    px = _draw_textured("void main() { vec4 c = texture2D(s, uv); float k = 0.0;\n"
                        " for (int i = 0; i < 7; i++) { k += float(i) * 0.01; }\n"
                        " gl_FragColor = vec4(c.rgb * 0.5 + vec3(sin(k)), 1.0); }",
                        TEXTURES["linear-clamp"], size=200)  # several shading chunks
    assert px[..., 3].max() == 255  # drawn, not a lost context's transparent black
    assert list(tmp_path.glob("glsl_fs_*.py"))
