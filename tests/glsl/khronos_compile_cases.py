"""The Khronos suite's pure compile/link shader cases, read from its HTML pages.

A page built on ``GLSLConformanceTester.runTests([...])`` lists cases as object literals
(``vShaderId``/``fShaderId`` naming ``<script type="x-shader/...">`` elements,
``vShaderSuccess``, ``fShaderSuccess``, ``linkSuccess``, ``passMsg``); ``runTest()`` pages
take the ``vertexShader``/``fragmentShader`` elements and read "succeed"/"fail" from the
shader's first line.  Only cases whose outcome is decided by COMPILE_STATUS and
LINK_STATUS are taken: rendering cases (``render``, ``runRenderTests``), cases with JS
shader sources, ``*Prep``/``*Test`` callbacks or ``ignoreResults`` are left out.

``judge`` replays a case the way ``js/glsl-conformance-test.js`` (``runOneTest``) does:
a shader expected to compile must; both compiled, the link status must equal
``linkSuccess``; otherwise ``linkSuccess`` must be false.  Missing shaders are the
harness's default shaders (in the other shader's language version).
"""

from __future__ import annotations

import html
import re
from dataclasses import dataclass
from pathlib import Path

DEFAULT_VS = "attribute vec4 vPosition;\nvoid main()\n{\n    gl_Position = vPosition;\n}"
DEFAULT_FS = ("precision mediump float;\nvoid main()\n{\n"
              "    gl_FragColor = vec4(1.0,0.0,0.0,1.0);\n}")
DEFAULT_VS3 = "#version 300 es\nin vec4 vPosition;\nvoid main()\n{\n    gl_Position = vPosition;\n}"
DEFAULT_FS3 = ("#version 300 es\nprecision mediump float;\nout vec4 my_FragColor;\n"
               "void main()\n{\n    my_FragColor = vec4(1.0,0.0,0.0,1.0);\n}")

_SCRIPT = re.compile(r'<script\s+([^>]*)>(.*?)</script>', re.S | re.I)
_ATTR = re.compile(r'(\w+)\s*=\s*["\']([^"\']*)["\']')
_BOOL = re.compile(r'\b(vShaderSuccess|fShaderSuccess|linkSuccess|render|ignoreResults)\s*:'
                   r'\s*(true|false|!0|!1)')
_ID = re.compile(r'\b(vShaderId|fShaderId)\s*:\s*["\']([^"\']+)["\']')
_MSG = re.compile(r'\bpassMsg\s*:\s*(["\'])((?:\\.|(?!\1).)*)\1')
_UNSUPPORTED = re.compile(r'\b(vShaderSource|fShaderSource|vShaderPrep|fShaderPrep|'
                          r'vShaderTest|fShaderTest|uniforms|uniformBlocks)\s*:'
                          # an expectation computed by the page's script
                          r'|\b(vShaderSuccess|fShaderSuccess|linkSuccess|vShaderId|fShaderId)'
                          r'\s*:(?!\s*(?:true\b|false\b|!0|!1|["\']))')


@dataclass(frozen=True)
class Case:
    page: str
    index: int
    message: str
    vs: str
    fs: str
    vs_success: bool
    fs_success: bool
    link_success: bool
    sets_uniforms: bool = False  # the page sets uniforms/uniform blocks before rendering

    @property
    def id(self) -> str:
        return f"{self.page}#{self.index}"


def _scripts(text: str) -> dict[str, str]:
    out = {}
    for attrs, body in _SCRIPT.findall(text):
        a = dict(_ATTR.findall(attrs))
        if "id" in a:
            out[a["id"]] = html.unescape(body) if "&" in body and "<" not in body else body
    return out


def _objects(array_src: str) -> list[str]:
    """The top-level ``{...}`` literals of a JS array source (strings respected)."""
    objs, depth, start, quote = [], 0, 0, ""
    i = 0
    while i < len(array_src):
        ch = array_src[i]
        if quote:
            if ch == "\\":
                i += 1
            elif ch == quote:
                quote = ""
        elif ch in "\"'`":
            quote = ch
        elif ch == "{":
            if depth == 0:
                start = i
            depth += 1
        elif ch == "}":
            depth -= 1
            if depth == 0:
                objs.append(array_src[start:i + 1])
        elif ch == "]" and depth == 0:
            break
        i += 1
    return objs


def cases_of_page(path: Path, root: Path, rendering: bool = False) -> list[Case]:
    """The page's pure compile/link cases; ``rendering``: instead its rendering cases, whose
    compile and link expectations (not their pixels) the case then holds."""
    text = path.read_text(encoding="utf-8", errors="replace")
    page = str(path.relative_to(root))
    scripts = _scripts(text)
    if "GLSLConformanceTester.runTest()" in text:
        return [] if rendering else _single_case(page, scripts)
    if "GLSLConformanceTester.runRenderTest()" in text:
        return _single_case(page, scripts) if rendering else []
    m = re.search(r"GLSLConformanceTester\.(runTests|runRenderTests)\(\s*\[", text)
    if m is None:
        return []
    all_render = m.group(1) == "runRenderTests"
    out = []
    for k, obj in enumerate(_objects(text[m.end():])):
        if _UNSUPPORTED.search(obj) and not rendering:
            continue
        if rendering and re.search(r"\b(vShaderSource|fShaderSource|vShaderPrep|"
                                   r"fShaderPrep|vShaderTest|fShaderTest)\s*:", obj):
            continue
        if rendering and re.search(r"\b(vShaderSuccess|fShaderSuccess|linkSuccess|vShaderId|"
                                   r"fShaderId)\s*:(?!\s*(?:true\b|false\b|!0|!1|[\"']))", obj):
            continue
        flags = {key: val in ("true", "!0") for key, val in _BOOL.findall(obj)}
        if flags.get("ignoreResults") or (
                bool(flags.get("render") or all_render) != rendering):
            continue
        ids = dict(_ID.findall(obj))
        if any(i not in scripts for i in ids.values()):
            continue
        vs = scripts.get(ids.get("vShaderId", ""))
        fs = scripts.get(ids.get("fShaderId", ""))
        vs_ok = flags.get("vShaderSuccess", False)
        fs_ok = flags.get("fShaderSuccess", False)
        vs, fs, vs_ok, fs_ok = _defaults(vs, fs, vs_ok, fs_ok)
        msg = _MSG.search(obj)
        out.append(Case(page, k, msg.group(2) if msg else "", vs, fs, vs_ok, fs_ok,
                        flags.get("linkSuccess", False),
                        bool(re.search(r"\b(uniforms|uniformBlocks)\s*:", obj))))
    return out


def _defaults(vs: str | None, fs: str | None, vs_ok: bool, fs_ok: bool
              ) -> tuple[str, str, bool, bool]:
    if vs is None and fs is not None:
        vs, vs_ok = (DEFAULT_VS3 if fs.split("\n")[0] == "#version 300 es" else DEFAULT_VS), True
    elif fs is None and vs is not None:
        fs, fs_ok = (DEFAULT_FS3 if vs.split("\n")[0] == "#version 300 es" else DEFAULT_FS), True
    elif vs is None and fs is None:
        vs, fs, vs_ok, fs_ok = DEFAULT_VS, DEFAULT_FS, True, True
    return vs, fs, vs_ok, fs_ok


def _single_case(page: str, scripts: dict[str, str]) -> list[Case]:
    """``runTest()``: trimmed sources, expectation from "// fail ..." / "// succeed ..."."""
    vs = scripts.get("vertexShader")
    fs = scripts.get("fragmentShader")
    vs = vs.strip() if vs is not None else None
    fs = fs.strip() if fs is not None else None
    msg = ""
    vs_ok = fs_ok = True
    for src, which in ((vs, "v"), (fs, "f")):
        if src is None:
            continue
        msg = src.split("\n")[0][3:]
        ok = "fail" not in msg and "succeed" in msg
        if which == "v":
            vs_ok = ok
        else:
            fs_ok = ok
    link = vs_ok and fs_ok
    vs, fs, vs_ok, fs_ok = _defaults(vs, fs, vs_ok, fs_ok)
    return [Case(page, 0, msg, vs, fs, vs_ok, fs_ok, link)]


def load(root: Path, sub: str, rendering: bool = False) -> list[Case]:
    out: list[Case] = []
    for path in sorted((root / sub).rglob("*.html")):
        out += cases_of_page(path, root, rendering)
    return out


def judge(case: Case, max_version: int) -> tuple[bool, str]:
    """(agrees, what differed) for one case, as runOneTest decides."""
    from pywebgl.glsl import compile_shader, link_program

    v = compile_shader(case.vs, "vertex", max_version=max_version)
    f = compile_shader(case.fs, "fragment", max_version=max_version)
    if case.vs_success and not v.ok:
        return False, f"vertex shader should compile: {v.info_log.strip()[:300]}"
    if case.fs_success and not f.ok:
        return False, f"fragment shader should compile: {f.info_log.strip()[:300]}"
    if v.ok and f.ok:
        bindings = {}
        if "vPosition" in case.vs:
            bindings["vPosition"] = 0
        if "texCoord0" in case.vs:
            bindings["texCoord0"] = 1
        linked = link_program(v, f, bindings)
        if linked.ok != case.link_success:
            return False, (f"link status {linked.ok}, expected {case.link_success}: "
                           f"{linked.info_log.strip()[:300]}")
        return True, ""
    if case.link_success:
        return False, "a shader failed to compile, the program should link"
    return True, ""
