"""BPTC decoding against headless Chromium (SwiftShader): random BC7 and BC6H blocks drawn
with NEAREST filtering on a 4x4 canvas in Chromium, read back, and compared with pywebgl's
decoders.  Skipped when Playwright or /usr/bin/chromium is absent."""

from __future__ import annotations

import os

import numpy as np
import pytest

from pywebgl.webgl.compressed import bptc

CHROMIUM = "/usr/bin/chromium"
FLAGS = ["--headless=new", "--no-sandbox", "--use-angle=swiftshader",
         "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"]  # fmt: skip
PAGE = """<canvas id=c width=4 height=4></canvas><script>
function decode(format, blocks) {
  const gl = document.getElementById('c').getContext('webgl', {antialias: false});
  const ext = gl.getExtension('EXT_texture_compression_bptc');
  if (!ext) return null;
  const shader = (kind, src) => {
    const s = gl.createShader(kind); gl.shaderSource(s, src); gl.compileShader(s); return s; };
  const pr = gl.createProgram();
  gl.attachShader(pr, shader(gl.VERTEX_SHADER,
    'attribute vec2 p; varying vec2 uv; void main(){uv=p*0.5+0.5; gl_Position=vec4(p,0.,1.);}'));
  gl.attachShader(pr, shader(gl.FRAGMENT_SHADER,
    'precision highp float; uniform sampler2D t; varying vec2 uv;' +
    'void main(){gl_FragColor=texture2D(t,uv);}'));
  gl.linkProgram(pr); gl.useProgram(pr);
  gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1,-1,1,-1,-1,1,1,1]), gl.STATIC_DRAW);
  gl.enableVertexAttribArray(0); gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
  gl.bindTexture(gl.TEXTURE_2D, gl.createTexture());
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  const out = [];
  for (const block of blocks) {
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, format, 4, 4, 0, new Uint8Array(block));
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
    const px = new Uint8Array(64);
    gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, px);
    out.push(Array.from(px));
  }
  return out;
}
</script>"""


@pytest.fixture(scope="module")
def chromium_decode():
    sync = pytest.importorskip("playwright.sync_api")
    if not os.path.exists(CHROMIUM):
        pytest.skip(f"{CHROMIUM} is absent")
    pw = sync.sync_playwright().start()
    browser = pw.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
    page = browser.new_page()
    page.set_content(PAGE)

    def decode(fmt: int, blocks: np.ndarray) -> np.ndarray:
        got = page.evaluate("([f, b]) => decode(f, b)", [fmt, blocks.tolist()])
        if got is None:
            pytest.skip("this Chromium has no EXT_texture_compression_bptc")
        return np.array(got, dtype=np.uint8).reshape(-1, 4, 4, 4)

    yield decode
    browser.close()
    pw.stop()


def random_blocks(seed: int, count: int) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 256, (count, 16), dtype=np.uint8)


def test_bc7_random_blocks_match_chromium_exactly(chromium_decode):
    blocks = random_blocks(11, 96)  # every mode (and the reserved one) appears
    theirs = chromium_decode(bptc.COMPRESSED_RGBA_BPTC_UNORM_EXT, blocks)
    ours = np.stack([bptc.decode_bc7(b, 4, 4) for b in blocks])
    np.testing.assert_array_equal(ours, theirs)


def test_bc6h_unsigned_random_blocks_match_chromium(chromium_decode):
    blocks = random_blocks(2, 96)
    theirs = chromium_decode(bptc.COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT, blocks)
    ours = np.stack([bptc.decode_bc6h_unsigned(b, 4, 4) for b in blocks])
    want = np.round(np.clip(ours, 0.0, 1.0) * 255)
    # half float -> 8-bit colour buffer: one step for the conversion's rounding
    assert np.abs(want - theirs).max() <= 1
