'use strict';
// <video> in the conformance window (lib/conformance/video.js): a page in the suite's style
// (webgl-test-utils' waitVideoUploadable: loop, muted, play(), then requestVideoFrameCallback)
// plays a PyAV-made file picked from <source> children, uploads its frame with texImage2D,
// draws it with drawImage into a 2D canvas, and reports each pixel check to the harness.

const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const { runPage } = require('../lib/conformance/page');
const { makeTestVideo } = require('./page-helpers');

const PAGE = `<!DOCTYPE html><html><body>
<canvas id="gl" width="16" height="8"></canvas><canvas id="c2d" width="16" height="8"></canvas>
<video id="v"><source src="clip.mp4" type='video/mp4; codecs="hvc1"'><source src="clip.webm" type='video/webm; codecs="vp8"'></video>
<script>
const harness = window.parent.webglTestHarness;
const check = (ok, what) => harness.reportResults(location.href, ok, what, false);
const near = (got, want) => want.every((v, i) => Math.abs(got[i] - v) <= 8);
(async () => {
  const v = document.getElementById('v');
  check(v.canPlayType('video/webm; codecs="vp8"') === 'probably', 'canPlayType vp8');
  check(v.canPlayType('video/mp4; codecs="hvc1"') === '', 'canPlayType hvc1');
  v.loop = true;
  v.muted = true;
  await v.play();
  await new Promise((go) => v.requestVideoFrameCallback(go));
  v.pause();
  v.currentTime = 0.1;
  await new Promise((go) => v.addEventListener('seeked', go, { once: true }));
  check(v.currentSrc.endsWith('/clip.webm') && v.videoWidth === 16 && v.videoHeight === 8, 'size and source');
  const gl = document.getElementById('gl').getContext('webgl');
  const tex = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, v);
  gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer());
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
  const px = new Uint8Array(4);
  gl.readPixels(2, 3, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  check(near(px, [0, 0, 255, 255]), 'texture: frame 1 left is blue ' + px);
  gl.readPixels(13, 3, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  check(near(px, [0, 255, 0, 255]), 'texture: right is green ' + px);
  const ctx = document.getElementById('c2d').getContext('2d');
  ctx.drawImage(v, 0, 0);
  const drawn = ctx.getImageData(2, 3, 1, 1).data;
  check(near(drawn, [0, 0, 255, 255]), 'drawImage: frame 1 left is blue ' + drawn);
  check(gl.getError() === gl.NO_ERROR, 'no GL error');
  harness.notifyFinished(location.href);
})();
</script></body></html>`;

test('a <video> plays, seeks and is a texImage2D and drawImage source in the conformance window', async (t) => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'pywebgl-conformance-video-'));
  if (!makeTestVideo(dir)) {
    t.skip("needs PyAV to make the test video: pip install 'pywebgl[video]'");
    return;
  }
  fs.writeFileSync(path.join(dir, 'video.html'), PAGE);
  const logged = [];
  const result = await new Promise((resolve) => {
    const run = runPage(dir, 'video.html', resolve, { log: (line) => logged.push(line) });
    setTimeout(() => run.finish(), 60000).unref();
  });
  assert.deepEqual(result, { complete: true, pass: 7, fail: 0, skip: 0, error: null }, logged.join('\n'));
});
