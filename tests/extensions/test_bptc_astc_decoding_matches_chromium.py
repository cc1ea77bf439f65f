"""BPTC and ASTC decoding against headless Chromium (SwiftShader): a row of random BC7, BC6H or
ASTC blocks (every ASTC footprint) uploaded as one texture, drawn with NEAREST filtering on a
canvas of the texture's size in Chromium, read back, and compared with pywebgl's decoders.
Skipped when Playwright or /usr/bin/chromium is absent."""

from __future__ import annotations

import os

import numpy as np
import pytest

from pywebgl.webgl.compressed import astc, bptc

CHROMIUM = "/usr/bin/chromium"
FLAGS = ["--headless=new", "--no-sandbox", "--use-angle=swiftshader",
         "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"]  # fmt: skip
PAGE = """<canvas id=c width=4 height=4></canvas><script>
function decode(extension, format, w, h, blocks) {
  const canvas = document.getElementById('c');
  canvas.width = w; canvas.height = h;
  const gl = canvas.getContext('webgl', {antialias: false});
  gl.viewport(0, 0, w, h);
  if (!gl.getExtension(extension)) return null;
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
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);  // NPOT footprints
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  gl.compressedTexImage2D(gl.TEXTURE_2D, 0, format, w, h, 0, new Uint8Array(blocks));
  gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return Array.from(px);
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

    def decode(ext: str, fmt: int, blocks: np.ndarray, bw: int = 4, bh: int = 4) -> np.ndarray:
        """(h, w, 4) pixels of ``blocks`` (n, 16) as one texture n blocks wide."""
        w, h = bw * len(blocks), bh
        got = page.evaluate("(a) => decode(...a)", [ext, fmt, w, h, blocks.reshape(-1).tolist()])
        if got is None:
            pytest.skip(f"this Chromium has no {ext}")
        return np.array(got, dtype=np.uint8).reshape(h, w, 4)

    yield decode
    browser.close()
    pw.stop()


def random_blocks(seed: int, count: int) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 256, (count, 16), dtype=np.uint8)


def test_bc7_random_blocks_match_chromium_exactly(chromium_decode):
    blocks = random_blocks(11, 96)  # every mode (and the reserved one) appears
    theirs = chromium_decode(bptc.EXTENSION_NAME, bptc.COMPRESSED_RGBA_BPTC_UNORM_EXT, blocks)
    ours = bptc.decode_bc7(blocks, 4 * len(blocks), 4)
    np.testing.assert_array_equal(ours, theirs)


def test_bc6h_unsigned_random_blocks_match_chromium(chromium_decode):
    blocks = random_blocks(2, 96)
    theirs = chromium_decode(bptc.EXTENSION_NAME, bptc.COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT, blocks)
    ours = bptc.decode_bc6h_unsigned(blocks, 4 * len(blocks), 4)
    want = np.round(np.clip(ours, 0.0, 1.0) * 255)
    # half float -> 8-bit colour buffer: one step for the conversion's rounding
    assert np.abs(want - theirs).max() <= 1


def srgb_to_linear8(encoded: np.ndarray) -> np.ndarray:
    c = encoded / 255.0
    linear = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    return np.round(linear * 255)


@pytest.mark.parametrize("srgb", [False, True])
def test_astc_random_blocks_match_chromium_in_every_footprint(chromium_decode, srgb):
    rng = np.random.default_rng(5)
    for enum, _name, bw, bh, is_srgb, _fn in astc.ROWS:
        if is_srgb != srgb:
            continue
        blocks = rng.integers(0, 256, (200, 16), dtype=np.uint8)  # mostly illegal: magenta
        theirs = chromium_decode(astc.EXTENSION_NAME, enum, blocks, bw, bh).astype(int)
        ours = astc.decode(blocks, bw * len(blocks), bh, bw, bh, srgb).astype(int)
        assert (ours != [255, 0, 255, 255]).any(axis=-1).sum() > bw * bh  # some legal blocks
        # UNORM16 -> 8 bits: one step for the rounding.
        assert np.abs(ours[..., 3] - theirs[..., 3]).max() <= 1, (bw, bh)
        if not srgb:
            assert np.abs(ours - theirs).max() <= 1, (bw, bh)
            continue
        # sRGB: Chromium samples the texels decoded to linear.  pywebgl keeps the top 8 bits of
        # the interpolated value (as the spec says); SwiftShader's conversion of some texels
        # lands a neighbouring sRGB code, so allow one code either side (plus rounding).
        rgb = ours[..., :3]
        lo = srgb_to_linear8(np.maximum(rgb - 1, 0)) - 1
        hi = srgb_to_linear8(np.minimum(rgb + 1, 255)) + 1
        assert ((lo <= theirs[..., :3]) & (theirs[..., :3] <= hi)).all(), (bw, bh)
