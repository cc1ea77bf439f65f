"""Scenes of the texture extensions compared against Chromium (the harness of
``tests/differential``): float / half-float / sRGB storage and filtering, the extension
wrap mode, explicit LOD and gradients, anisotropic filtering, and the API errors.

``python3 -m tests.extensions.texture_format_scenes [NAME ...]`` replays the scenes in
Chromium and stores its outputs in ``data/texture_formats_chromium.npz``
(``test_texture_formats_chromium.py`` compares pywebgl with them).
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tests.differential import compare as C
from tests.differential.harness import Img
from tests.differential.scenes import VS_TEX, checker, clear, level_colors, program, tex_quad

ORACLE = Path(__file__).resolve().parent / "data" / "texture_formats_chromium.npz"
HALF = 0x8D61
SRGB, SRGB_ALPHA = 0x8C40, 0x8C42
MIRROR_CLAMP = 0x8743
MAX_ANISO = 0x84FE

FS_SCALE = """precision highp float; varying vec2 v_uv; uniform sampler2D u_tex;
uniform vec4 u_scale; uniform vec4 u_off;
void main() { gl_FragColor = texture2D(u_tex, v_uv) * u_scale + u_off; }"""

FS_LOD = """#extension GL_EXT_shader_texture_lod : enable
precision highp float; varying vec2 v_uv; uniform sampler2D u_tex;
void main() {
  float lod = v_uv.x * 4.0 - 0.5;
  vec4 a = texture2DLodEXT(u_tex, v_uv, lod);
  vec4 b = texture2DGradEXT(u_tex, v_uv, vec2(v_uv.y * 0.5, 0.0), vec2(0.0, v_uv.x * 0.25));
  gl_FragColor = v_uv.y < 0.5 ? a : b;
}"""


@dataclass
class Scene:
    fn: Callable[[Any], None]
    tol: int = 0
    note: str = "exact"
    w: int = 32
    h: int = 32


SCENES: dict[str, Scene] = {}


def scene(tol: int = 0, note: str = "exact") -> Callable:
    def wrap(fn: Callable[[Any], None]) -> Callable[[Any], None]:
        SCENES[fn.__name__] = Scene(fn, tol, note)
        return fn

    return wrap


def tex(gl: Any, w: int, h: int, data: Any, fmt: int, ty: int, min_f: str, mag_f: str,
        wrap: int | None = None) -> Any:  # fmt: skip
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, getattr(gl, min_f))
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, getattr(gl, mag_f))
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, wrap or gl.CLAMP_TO_EDGE)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, wrap or gl.CLAMP_TO_EDGE)
    gl.texImage2D(gl.TEXTURE_2D, 0, fmt, w, h, 0, fmt, ty, data)
    return t


def draw(gl: Any, prog: Any, box: tuple, scale: float, off: float,
         uv0: tuple = (-0.1, -0.05), uv1: tuple = (1.07, 1.1)) -> None:  # fmt: skip
    gl.uniform4f(gl.getUniformLocation(prog, "u_scale"), scale, scale, scale, scale)
    gl.uniform4f(gl.getUniformLocation(prog, "u_off"), off, off, off, off)
    tex_quad(gl, prog, *box, uv0, uv1)


def floats(seed: int, shape: tuple = (4, 4, 4)) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-2, 6, shape).astype(np.float32)


@scene(note="FLOAT RGBA, values in [-2, 6] scaled into [0, 1]: NEAREST and LINEAR")
def float_nearest_linear(gl: Any) -> None:
    gl.getExtension("OES_texture_float")
    gl.getExtension("OES_texture_float_linear")
    clear(gl)
    prog = program(gl, VS_TEX, FS_SCALE)
    img = floats(1).ravel()
    tex(gl, 4, 4, img, gl.RGBA, gl.FLOAT, "NEAREST", "NEAREST")
    draw(gl, prog, (-1, -1, 0, 1), 0.125, 0.25)
    tex(gl, 4, 4, img, gl.RGBA, gl.FLOAT, "LINEAR", "LINEAR")
    draw(gl, prog, (0, -1, 1, 1), 0.125, 0.25)


@scene(note="HALF_FLOAT_OES from binary16 bits: NEAREST and LINEAR")
def half_float_nearest_linear(gl: Any) -> None:
    gl.getExtension("OES_texture_half_float")
    gl.getExtension("OES_texture_half_float_linear")
    clear(gl)
    prog = program(gl, VS_TEX, FS_SCALE)
    img = floats(2).astype(np.float16).view(np.uint16).ravel()
    tex(gl, 4, 4, img, gl.RGBA, HALF, "NEAREST", "NEAREST")
    draw(gl, prog, (-1, -1, 0, 1), 0.125, 0.25)
    tex(gl, 4, 4, img, gl.RGBA, HALF, "LINEAR", "LINEAR")
    draw(gl, prog, (0, -1, 1, 1), 0.125, 0.25)


@scene(note="FLOAT RGB / LUMINANCE / ALPHA / LUMINANCE_ALPHA expanded to RGBA")
def float_unsized_formats(gl: Any) -> None:
    gl.getExtension("OES_texture_float")
    clear(gl)
    prog = program(gl, VS_TEX, FS_SCALE)
    rng = np.random.default_rng(3)
    formats = ((gl.RGB, 3), (gl.LUMINANCE, 1), (gl.ALPHA, 1), (gl.LUMINANCE_ALPHA, 2))
    for i, (fmt, n) in enumerate(formats):
        data = rng.uniform(-1, 3, 16 * n).astype(np.float32)
        tex(gl, 4, 4, data, fmt, gl.FLOAT, "NEAREST", "NEAREST")
        x0 = -1 + i * 0.5
        draw(gl, prog, (x0, -1, x0 + 0.5, 1), 0.25, 0.25)


@scene(note="LINEAR float textures without the _linear extensions are incomplete")
def float_linear_incomplete(gl: Any) -> None:
    gl.getExtension("OES_texture_float")
    gl.getExtension("OES_texture_half_float")
    clear(gl, 0.2, 0.4, 0.6, 1)
    prog = program(gl, VS_TEX, FS_SCALE)
    tex(gl, 4, 4, floats(4).ravel(), gl.RGBA, gl.FLOAT, "NEAREST", "LINEAR")
    draw(gl, prog, (-1, -1, 0, 0), 0.125, 0.25)
    tex(gl, 4, 4, floats(4).ravel(), gl.RGBA, gl.FLOAT, "LINEAR", "NEAREST")
    draw(gl, prog, (0, -1, 1, 0), 0.125, 0.25)
    bits = floats(5).astype(np.float16).view(np.uint16).ravel()
    tex(gl, 4, 4, bits, gl.RGBA, HALF, "LINEAR", "LINEAR")
    draw(gl, prog, (-1, 0, 0, 1), 0.125, 0.25)
    tex(gl, 4, 4, bits, gl.RGBA, HALF, "NEAREST", "NEAREST")
    draw(gl, prog, (0, 0, 1, 1), 0.125, 0.25)


@scene(note="ImageData uploaded as FLOAT and HALF_FLOAT_OES (premultiplied for half)")
def float_from_image_data(gl: Any) -> None:
    gl.getExtension("OES_texture_float")
    gl.getExtension("OES_texture_half_float")
    clear(gl)
    prog = program(gl, VS_TEX, FS_SCALE)
    img = Img(4, 4, checker(4, 11).tobytes())
    for i, ty in enumerate((gl.FLOAT, HALF)):
        gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, i == 1)
        gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, i == 1)
        t = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_2D, t)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, ty, img)
        draw(gl, prog, (-1 + i, -1, i, 1), 1.0, 0.0)


@scene(note="generateMipmap of FLOAT (with _linear) and HALF_FLOAT_OES textures, level 2")
def float_generate_mipmap(gl: Any) -> None:
    gl.getExtension("OES_texture_float")
    gl.getExtension("OES_texture_float_linear")
    gl.getExtension("OES_texture_half_float")
    clear(gl)
    prog = program(gl, VS_TEX, FS_SCALE)
    big = np.kron(floats(6), np.ones((4, 4, 1), np.float32)) + floats(7, (16, 16, 4)) * 0.1
    tex(gl, 16, 16, big.ravel(), gl.RGBA, gl.FLOAT, "NEAREST_MIPMAP_NEAREST", "NEAREST")
    gl.generateMipmap(gl.TEXTURE_2D)
    gl.getError()
    draw(gl, prog, (-1, -1, -0.5, -0.5), 0.125, 0.25, (0, 0), (1, 1))
    bits = big.astype(np.float16).view(np.uint16).ravel()
    tex(gl, 16, 16, bits, gl.RGBA, HALF, "NEAREST_MIPMAP_NEAREST", "NEAREST")
    gl.generateMipmap(gl.TEXTURE_2D)
    gl.getError()
    draw(gl, prog, (0, -1, 0.5, -0.5), 0.125, 0.25, (0, 0), (1, 1))


@scene(note="SRGB_ALPHA_EXT decoded to linear: NEAREST and LINEAR (decode before filtering)")
def srgb_alpha_nearest_linear(gl: Any) -> None:
    gl.getExtension("EXT_sRGB")
    clear(gl)
    prog = program(gl, VS_TEX, FS_SCALE)
    img = checker(4, 5).ravel()
    tex(gl, 4, 4, img, SRGB_ALPHA, gl.UNSIGNED_BYTE, "NEAREST", "NEAREST")
    draw(gl, prog, (-1, -1, 0, 1), 1.0, 0.0)
    tex(gl, 4, 4, img, SRGB_ALPHA, gl.UNSIGNED_BYTE, "LINEAR", "LINEAR")
    draw(gl, prog, (0, -1, 1, 1), 1.0, 0.0)


@scene(note="SRGB_EXT: every byte value decoded (a 16x16 ramp, one texel per 2x2 px)")
def srgb_decode_ramp(gl: Any) -> None:
    gl.getExtension("EXT_sRGB")
    clear(gl)
    prog = program(gl, VS_TEX, FS_SCALE)
    ramp = np.arange(256, dtype=np.uint8)
    img = np.stack([ramp, ramp[::-1], ramp], -1).ravel()
    tex(gl, 16, 16, img, SRGB, gl.UNSIGNED_BYTE, "NEAREST", "NEAREST")
    draw(gl, prog, (-1, -1, 1, 1), 1.0, 0.0, (0, 0), (1, 1))


@scene(note="MIRROR_CLAMP_TO_EDGE_EXT over uv in [-2, 2.5], NEAREST and LINEAR")
def mirror_clamp_to_edge(gl: Any) -> None:
    gl.getExtension("EXT_texture_mirror_clamp_to_edge")
    clear(gl)
    prog = program(gl, VS_TEX, FS_SCALE)
    img = checker(4, 7).ravel()
    for j, filt in enumerate(("NEAREST", "LINEAR")):
        tex(gl, 4, 4, img, gl.RGBA, gl.UNSIGNED_BYTE, filt, filt, MIRROR_CLAMP)
        draw(gl, prog, (-1 + j, -1, j, 1), 1.0, 0.0, (-2.03, -1.51), (2.02, 2.49))


def _mip_texture(gl: Any, min_f: str) -> None:
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t)
    for lv, w, img in level_colors(16):
        data = np.ascontiguousarray(img, np.uint8).ravel()
        gl.texImage2D(gl.TEXTURE_2D, lv, gl.RGBA, w, w, 0, gl.RGBA, gl.UNSIGNED_BYTE, data)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, getattr(gl, min_f))
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR)


def _lod_scene(min_f: str) -> Callable[[Any], None]:
    def fn(gl: Any) -> None:
        gl.getExtension("EXT_shader_texture_lod")
        clear(gl)
        prog = program(gl, VS_TEX, FS_LOD)
        _mip_texture(gl, min_f)
        tex_quad(gl, prog, -1, -1, 1, 1, (0, 0), (1, 1))

    return fn


for _f in ("NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_LINEAR"):
    _name = f"shader_lod_{_f.lower()}"
    SCENES[_name] = Scene(_lod_scene(_f), 0, "texture2DLodEXT (bottom) / GradEXT (top)")


def _aniso_scene(aniso: float, min_f: str) -> Callable[[Any], None]:
    def fn(gl: Any) -> None:
        gl.getExtension("EXT_texture_filter_anisotropic")
        clear(gl)
        prog = program(gl, VS_TEX, FS_SCALE)
        t = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_2D, t)
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 32, 32, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                      checker(32, 9).ravel())  # fmt: skip
        gl.generateMipmap(gl.TEXTURE_2D)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, getattr(gl, min_f))
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR)
        gl.texParameterf(gl.TEXTURE_2D, MAX_ANISO, aniso)
        # 32 texels over 8 px across and 32 px down (x4), and the transposed footprint
        draw(gl, prog, (-1, -1, -0.5, 1), 1.0, 0.0, (0, 0), (1, 1))
        draw(gl, prog, (-0.5, -1, 1, -0.5), 1.0, 0.0, (0, 0), (1, 1))
        draw(gl, prog, (-0.5, -0.5, 1, 1), 1.0, 0.0, (0.1, 0.2), (0.4, 2.9))

    return fn


for _a, _f in ((16.0, "LINEAR_MIPMAP_LINEAR"), (4.0, "NEAREST_MIPMAP_NEAREST"),
               (2.5, "LINEAR_MIPMAP_NEAREST")):  # fmt: skip
    SCENES[f"anisotropic_{int(_a)}x_{_f.lower()}"] = Scene(
        _aniso_scene(_a, _f), 1, "<= 1: SwiftShader weights the taps in 16-bit fixed point"
    )


@scene(note="exact GL errors of the extensions' texture rules")
def texture_extension_errors(gl: Any) -> None:
    t2d = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t2d)
    f32 = np.zeros(16, np.float32)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, gl.FLOAT, f32)
    gl.getError()
    # (an internalformat of a disabled extension is left out: Chromium reports INVALID_VALUE,
    # pywebgl INVALID_ENUM as for every unknown internalformat; the conformance accepts both)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, MIRROR_CLAMP)
    gl.getError()
    gl.texParameterf(gl.TEXTURE_2D, MAX_ANISO, 2.0)
    gl.getError()
    for name in ("OES_texture_float", "OES_texture_half_float", "WEBGL_depth_texture",
                 "EXT_sRGB", "EXT_texture_filter_anisotropic"):  # fmt: skip
        gl.getExtension(name)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, gl.FLOAT, np.zeros(16, np.uint8))
    gl.getError()
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, HALF, f32)
    gl.getError()
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, gl.FLOAT, f32)
    gl.getError()
    gl.generateMipmap(gl.TEXTURE_2D)  # FLOAT without OES_texture_float_linear
    gl.getError()
    gl.texImage2D(gl.TEXTURE_2D, 0, SRGB_ALPHA, 2, 2, 0, SRGB_ALPHA, gl.UNSIGNED_BYTE, None)
    gl.generateMipmap(gl.TEXTURE_2D)
    gl.getError()
    gl.texImage2D(gl.TEXTURE_2D, 0, SRGB, 2, 2, 0, SRGB_ALPHA, gl.UNSIGNED_BYTE, None)
    gl.getError()
    gl.texImage2D(gl.TEXTURE_2D, 0, SRGB, 2, 2, 0, SRGB, gl.FLOAT, None)
    gl.getError()
    depth = gl.DEPTH_COMPONENT
    gl.texImage2D(gl.TEXTURE_2D, 1, depth, 1, 1, 0, depth, gl.UNSIGNED_INT, None)
    gl.getError()
    gl.texImage2D(gl.TEXTURE_2D, 0, depth, 1, 1, 0, depth, gl.UNSIGNED_INT, np.zeros(1, np.uint32))
    gl.getError()
    gl.texImage2D(gl.TEXTURE_2D, 0, depth, 2, 2, 0, depth, gl.UNSIGNED_BYTE, None)
    gl.getError()
    gl.texImage2D(gl.TEXTURE_2D, 0, depth, 2, 2, 0, depth, gl.UNSIGNED_SHORT, None)
    gl.getError()
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 1, 1, depth, gl.UNSIGNED_SHORT, np.zeros(1, np.uint16))
    gl.getError()
    gl.copyTexSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1)
    gl.getError()
    gl.generateMipmap(gl.TEXTURE_2D)
    gl.getError()
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.DEPTH_STENCIL, 2, 2, 0, gl.DEPTH_STENCIL, 0x84FA, None)
    gl.getError()
    cube = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, cube)
    gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_Y, 0, depth, 1, 1, 0, depth, gl.UNSIGNED_INT,
                  None)  # fmt: skip
    gl.getError()
    gl.texParameterf(gl.TEXTURE_2D, MAX_ANISO, 0.5)
    gl.getError()
    gl.texParameterf(gl.TEXTURE_2D, MAX_ANISO, 3.0)
    gl.getError()


# -- the oracle store --------------------------------------------------------------------------
ATTRS = {"antialias": False, "preserveDrawingBuffer": True}


def load_oracle() -> dict[str, dict]:
    return C.load_oracle(ORACLE)


def record(argv: list[str]) -> int:
    """Record the scenes named in ``argv`` (all by default; ``--check``: compare only)."""
    from tests.differential.harness import run_pywebgl
    from tests.differential.record import pixel_row, record_oracle

    return record_oracle(SCENES, argv, ORACLE,
                         lambda spec: run_pywebgl(spec.fn, spec.w, spec.h, ATTRS),
                         pixel_row(42, text=120))


if __name__ == "__main__":
    raise SystemExit(record(sys.argv[1:]))
