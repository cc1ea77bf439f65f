"""Chromium's pixels for rows of random BPTC and ASTC blocks: what
test_bptc_astc_decoding_matches_chromium compares pywebgl's decoders with.

Each case is one texture a row of seeded random blocks wide (BC7 and BC6H: 96 blocks; ASTC:
200 blocks of each of the 28 formats, mostly illegal, so the error colour is checked as well
as a few dozen legal blocks), drawn NEAREST on a canvas of its size and read back.  Record
again (headless Chromium, ANGLE on SwiftShader) with
``python3 -m tests.extensions.bptc_astc_chromium``."""

from __future__ import annotations

import base64
from pathlib import Path

import numpy as np

from pywebgl.webgl.compressed import astc, bptc
from tests.differential.compare import load_pixels, save_pixels
from tests.differential.harness import chromium_page

DATA = Path(__file__).parent / "data" / "bptc_astc_chromium.npz"


def cases() -> dict[int, tuple[str, int, int, int]]:
    """format -> (extension, block width, block height, blocks in the row)."""
    out = {bptc.COMPRESSED_RGBA_BPTC_UNORM_EXT: (bptc.EXTENSION_NAME, 4, 4, 96),
           bptc.COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT: (bptc.EXTENSION_NAME, 4, 4, 96)}  # fmt: skip
    for enum, _name, bw, bh, _srgb, _fn in astc.ROWS:
        out[enum] = (astc.EXTENSION_NAME, bw, bh, 200)
    return out


def blocks(fmt: int) -> np.ndarray:
    """The seeded random row of blocks for ``fmt``: uint8 (blocks, 16)."""
    count = cases()[fmt][3]
    return np.random.default_rng([5, fmt]).integers(0, 256, (count, 16), dtype=np.uint8)


_PAGE_JS = r"""
([ext, fmt, w, h, b64]) => {
  const canvas = document.createElement("canvas");
  canvas.width = w; canvas.height = h;
  const gl = canvas.getContext("webgl", {antialias: false, preserveDrawingBuffer: true});
  if (!gl.getExtension(ext)) return "missing " + ext;
  const shader = (kind, src) => {
    const s = gl.createShader(kind); gl.shaderSource(s, src); gl.compileShader(s); return s; };
  const pr = gl.createProgram();
  gl.attachShader(pr, shader(gl.VERTEX_SHADER,
    "attribute vec2 p; varying vec2 uv; void main(){uv=p*0.5+0.5; gl_Position=vec4(p,0.,1.);}"));
  gl.attachShader(pr, shader(gl.FRAGMENT_SHADER,
    "precision highp float; uniform sampler2D t; varying vec2 uv;" +
    "void main(){gl_FragColor=texture2D(t,uv);}"));
  gl.bindAttribLocation(pr, 0, "p"); gl.linkProgram(pr); gl.useProgram(pr);
  gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1,-1,1,-1,-1,1,1,1]), gl.STATIC_DRAW);
  gl.enableVertexAttribArray(0); gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
  gl.bindTexture(gl.TEXTURE_2D, gl.createTexture());
  for (const p of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER])
    gl.texParameteri(gl.TEXTURE_2D, p, gl.NEAREST);
  for (const p of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T])  // NPOT footprints
    gl.texParameteri(gl.TEXTURE_2D, p, gl.CLAMP_TO_EDGE);
  const s = atob(b64); const data = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) data[i] = s.charCodeAt(i);
  gl.compressedTexImage2D(gl.TEXTURE_2D, 0, fmt, w, h, 0, data);
  gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  const err = gl.getError();
  if (err) return "GL error " + err;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let out = ""; for (let i = 0; i < px.length; i++) out += String.fromCharCode(px[i]);
  return btoa(out);
}
"""


def chromium_pixels() -> dict[int, np.ndarray]:
    """Draw every case in headless Chromium: {format: uint8 (h, w, 4), row 0 = texture row 0}."""
    out = {}
    with chromium_page() as page:
        for fmt, (ext, bw, bh, count) in cases().items():
            b64 = base64.b64encode(blocks(fmt).tobytes()).decode()
            reply = page.evaluate(_PAGE_JS, [ext, fmt, bw * count, bh, b64])
            if len(reply) < 64:
                raise RuntimeError(f"{hex(fmt)}: {reply}")
            px = np.frombuffer(base64.b64decode(reply), np.uint8)
            out[fmt] = px.reshape(bh, bw * count, 4).copy()
    return out


def load() -> dict[int, np.ndarray]:
    return load_pixels(DATA)


def main() -> None:
    save_pixels(chromium_pixels(), DATA)


if __name__ == "__main__":
    main()
