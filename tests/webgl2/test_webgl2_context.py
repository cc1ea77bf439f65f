"""``Canvas.getContext("webgl2")``: the WebGL2RenderingContext class, its generated IDL table
and constants, the canvas context mode (one kind per canvas), and what a WebGL 1 context
must not gain."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from pywebgl import Canvas
from pywebgl.webgl import WebGL2RenderingContext, WebGLRenderingContext, idl
from pywebgl.webgl import enums_webgl2 as E2

ROOT = Path(__file__).resolve().parents[2]
SHARED_SPECS = ROOT.parent / "shared" / "khronos-webgl" / "specs"


def _tool(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_get_context_webgl2_returns_one_webgl2_context():
    canvas = Canvas(7, 5)
    gl = canvas.getContext("webgl2")
    assert isinstance(gl, WebGL2RenderingContext) and isinstance(gl, WebGLRenderingContext)
    assert canvas.getContext("webgl2") is gl
    assert gl.canvas is canvas and (gl.drawingBufferWidth, gl.drawingBufferHeight) == (7, 5)
    assert repr(gl) == "<WebGL2RenderingContext 7x5>"


@pytest.mark.parametrize("first, second", [("webgl", "webgl2"), ("experimental-webgl", "webgl2"),
                                           ("webgl2", "webgl"), ("webgl2", "experimental-webgl")])
def test_a_canvas_with_one_kind_of_context_gives_null_for_the_other(first, second):
    canvas = Canvas()
    gl = canvas.getContext(first)
    assert gl is not None
    assert canvas.getContext(second) is None
    assert canvas.getContext(first) is gl  # still the same context


def test_unknown_context_ids_stay_null():
    canvas = Canvas()
    assert canvas.getContext("WebGL2") is None and canvas.getContext("webgl3") is None
    assert canvas.getContext("webgl2") is not None


def test_webgl2_context_has_every_idl_operation_and_constant():
    table = idl.load("webgl2")
    gl = Canvas().getContext("webgl2")
    missing = [n for n in table.method_names if not callable(getattr(gl, n, None))]
    assert missing == []
    wrong = {n: v for n, v in table.constants.items() if getattr(gl, n, None) != v}
    assert wrong == {}
    attributes = [a["name"] for a in table.raw["attributes"]]
    assert "drawingBufferFormat" in attributes
    assert [a for a in attributes if not hasattr(gl, a)] == []


def test_webgl1_context_gains_no_webgl2_entry_point_or_constant():
    t1, t2 = idl.load("webgl1"), idl.load("webgl2")
    gl = Canvas().getContext("webgl")
    new_methods = [n for n in t2.method_names if n not in t1.method_names]
    assert len(new_methods) >= 80
    assert [n for n in new_methods if hasattr(gl, n)] == []
    for name in E2.CONSTANTS:
        assert not hasattr(gl, name), name
    assert not hasattr(WebGLRenderingContext, "TEXTURE_3D")


def test_webgl2_constants_module_is_what_its_generator_makes():
    assert _tool("gen_webgl2_enums").render() == (ROOT / "pywebgl/webgl/enums_webgl2.py").read_text()
    assert E2.TEXTURE_3D == 0x806F and E2.FLOAT_MAT2x3 == 0x8B65 and E2.TIMEOUT_IGNORED == -1
    assert E2.RGBA8 == 0x8058 and E2.ENUM_NAMES[0x806F] == "TEXTURE_3D"


def test_webgl2_idl_table_is_what_the_generator_makes_from_the_khronos_idl():
    if not (SHARED_SPECS / "webgl2.idl").is_file():
        pytest.skip(f"needs ../shared's Khronos IDL (not found at {SHARED_SPECS})")
    tool = _tool("gen_webgl_idl")
    sources = [(p.name, p.read_text()) for p in (SHARED_SPECS / "webgl.idl",
                                                 SHARED_SPECS / "webgl2.idl")]
    text = tool.render(tool.build_table(sources, "WebGL2RenderingContext"))
    assert text == idl.table_path("webgl2").read_text()


def test_webgl2_idl_table_flattens_base_overloads_and_objects():
    table = idl.load("webgl2")
    assert table.interface == "WebGL2RenderingContext"
    assert len(table.method_names) == 225 and len(table.constants) == 559
    # WebGL 2 redeclares the WebGL 1 methods it overloads (bufferData gains srcOffset)
    data = table.overloads("bufferData")
    assert len(data) == 3 and [a["name"] for a in data[2].args][-2:] == ["srcOffset", "length"]
    assert table.overloads("texImage3D")[0].args[0]["type"]["idl"] == "GLenum"
    for obj in ("WebGLQuery", "WebGLSampler", "WebGLSync", "WebGLTransformFeedback",
                "WebGLVertexArrayObject"):
        assert table.objects[obj]["inherits"] == "WebGLObject"


def test_webgl2_shaders_ask_for_glsl_es_300_when_the_compiler_takes_it(monkeypatch):
    from pywebgl.glsl import compile_shader
    from pywebgl.webgl import api_programs

    asked = []

    def es3_compiler(source, stage, extensions=frozenset(), max_version=100):
        asked.append(max_version)
        return compile_shader(source, stage, extensions)

    monkeypatch.setattr(api_programs, "_compiler", lambda: (es3_compiler, None))
    for kind in ("webgl", "webgl2"):
        gl = Canvas().getContext(kind)
        shader = gl.createShader(gl.VERTEX_SHADER)
        gl.shaderSource(shader, "void main() { gl_Position = vec4(0.0); }")
        gl.compileShader(shader)
        assert gl.getShaderParameter(shader, gl.COMPILE_STATUS)
    assert asked == [100, 300]  # a WebGL 1 context passes nothing: the default
    monkeypatch.setattr(api_programs, "_compiler", lambda: (compile_shader, None))
    gl = Canvas().getContext("webgl2")  # today's GLSL ES 1.00 compiler: not asked
    shader = gl.createShader(gl.VERTEX_SHADER)
    gl.shaderSource(shader, "void main() { gl_Position = vec4(0.0); }")
    gl.compileShader(shader)
    assert gl.getShaderParameter(shader, gl.COMPILE_STATUS)
