"""Chromium's pixels for random blocks of every compressed format: what
test_compressed_texture_chromium compares pywebgl with.

For each format a 32x32 texture of seeded random blocks (so every mode of every format
occurs) is drawn NEAREST over a 32x32 canvas with ``texture_draw.SAMPLE_FRAGMENT`` (signed
formats scaled by 0.5 and offset by 0.5 to land in [0, 1]) and read back.  Record again
(headless Chromium, ANGLE on SwiftShader, as ../shared/reference was made) with
``python3 -m tests.extensions.compressed_chromium``."""

from __future__ import annotations

import base64
from pathlib import Path
from typing import Any

import numpy as np

from pywebgl.webgl import compressed as C
from tests.differential.compare import load_pixels, save_pixels
from tests.differential.harness import chromium_page

from .texture_draw import SAMPLE_FRAGMENT, VERTEX

SIZE = 32
SEED = 20261225
DATA = Path(__file__).parent / "data" / "compressed_chromium.npz"
EXTENSIONS = sorted({f.extension for f in C.FORMATS.values()})


def formats() -> list[int]:
    return sorted(C.FORMATS)


def blocks(fmt: int) -> np.ndarray:
    """The seeded random upload for ``fmt``."""
    rng = np.random.default_rng([SEED, fmt])
    return rng.integers(0, 256, C.byte_length(C.FORMATS[fmt], SIZE, SIZE), dtype=np.uint8)


def scale_offset(fmt: int) -> tuple[tuple[float, ...], tuple[float, ...]]:
    if "SIGNED" in C.FORMATS[fmt].name:
        return (0.5, 0.5, 0.5, 1.0), (0.5, 0.5, 0.5, 0.0)
    return (1.0, 1.0, 1.0, 1.0), (0.0, 0.0, 0.0, 0.0)


_PAGE_JS = r"""
([vs, fs, exts, fmt, w, h, b64, scale, offset]) => {
  const canvas = document.createElement("canvas");
  canvas.width = w; canvas.height = h;
  const gl = canvas.getContext("webgl", {antialias: false, preserveDrawingBuffer: true});
  for (const e of exts) if (!gl.getExtension(e)) return "missing " + e;
  const prog = gl.createProgram();
  for (const [kind, src] of [[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]]) {
    const sh = gl.createShader(kind); gl.shaderSource(sh, src); gl.compileShader(sh);
    gl.attachShader(prog, sh);
  }
  gl.bindAttribLocation(prog, 0, "pos"); gl.linkProgram(prog); gl.useProgram(prog);
  gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, -1, -1, 1, 1, 1]), gl.STATIC_DRAW);
  gl.enableVertexAttribArray(0); gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
  gl.uniform4fv(gl.getUniformLocation(prog, "scale"), scale);
  gl.uniform4fv(gl.getUniformLocation(prog, "offset"), offset);
  gl.bindTexture(gl.TEXTURE_2D, gl.createTexture());
  for (const p of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER])
    gl.texParameteri(gl.TEXTURE_2D, p, gl.NEAREST);
  for (const p of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T])  // also NPOT sizes
    gl.texParameteri(gl.TEXTURE_2D, p, gl.CLAMP_TO_EDGE);
  const s = atob(b64); const data = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) data[i] = s.charCodeAt(i);
  gl.compressedTexImage2D(gl.TEXTURE_2D, 0, fmt, w, h, 0, data);
  gl.clearColor(0, 0, 0, 0); gl.clear(gl.COLOR_BUFFER_BIT);
  gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  const err = gl.getError();
  if (err) return "GL error " + err;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let out = ""; for (let i = 0; i < px.length; i++) out += String.fromCharCode(px[i]);
  return btoa(out);
}
"""


def draw_in_chromium(page: Any, extensions: list[str], fmt: int, w: int, h: int,
                     data: np.ndarray, scale: tuple[float, ...] = (1.0, 1.0, 1.0, 1.0),
                     offset: tuple[float, ...] = (0.0, 0.0, 0.0, 0.0)) -> np.ndarray:  # fmt: skip
    """Upload ``data`` as a w x h ``fmt`` texture in a fresh canvas of Chromium's ``page`` and
    draw it over the canvas (NEAREST, texel * scale + offset): uint8 (h, w, 4), row 0 bottom."""
    b64 = base64.b64encode(np.ascontiguousarray(data).tobytes()).decode()
    reply = page.evaluate(_PAGE_JS, [VERTEX, SAMPLE_FRAGMENT, extensions, fmt, w, h, b64,
                                     list(scale), list(offset)])  # fmt: skip
    if len(reply) < 64:
        raise RuntimeError(f"{hex(fmt)}: {reply}")
    return np.frombuffer(base64.b64decode(reply), np.uint8).reshape(h, w, 4).copy()


def chromium_pixels() -> dict[int, np.ndarray]:
    """Draw every format in headless Chromium: {format: uint8 (SIZE, SIZE, 4), row 0 bottom}."""
    with chromium_page() as page:
        return {fmt: draw_in_chromium(page, EXTENSIONS, fmt, SIZE, SIZE, blocks(fmt),
                                      *scale_offset(fmt)) for fmt in formats()}  # fmt: skip


def load() -> dict[int, np.ndarray]:
    return load_pixels(DATA)


def main() -> None:
    save_pixels(chromium_pixels(), DATA)


if __name__ == "__main__":
    main()
