'use strict';
// <video> in the page runtime (lib/page/video.js): loading and its events in HTML's order,
// play()/pause(), currentTime on the fake clock, seeking, loop and end, <source> selection,
// canPlayType, a missing decoder, requestVideoFrameCallback -- with a stand-in decoder whose
// frame k is filled with the value 10 * k -- and a real video (made with PyAV) uploaded as a
// texture and read back.

const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const { Page } = require('../lib/page/page');
const { PIXELS } = require('../lib/page/gl-adapter');
const { canPlay, frameIndexAt } = require('../lib/page/video');
const { RecordingAdapter, makeTestVideo, writePage } = require('./page-helpers');

const TIMES = [0, 0.1, 0.2, 0.3, 0.4, 0.5];

class VideoAdapter extends RecordingAdapter {
  constructor() {
    super();
    this.opened = [];
    this.paths = [];
    this.contents = [];
    this.frames = [];
  }
  videoDecoder() {
    return {
      support: () => ({ ok: true, reason: '' }),
      open: (file) => {
        if (!fs.existsSync(file)) throw new Error(`cannot open ${file}`);
        this.opened.push(path.basename(file));
        this.paths.push(file);
        this.contents.push(fs.readFileSync(file, 'latin1'));
        return { id: this.opened.length, width: 4, height: 2, duration: 0.6, times: TIMES };
      },
      frame: (id, index) => {
        this.frames.push(index);
        return { width: 4, height: 2, data: new Uint8ClampedArray(4 * 2 * 4).fill(10 * index) };
      },
      close: () => {},
    };
  }
}

const EVENTS = ['loadstart', 'play', 'waiting', 'durationchange', 'resize', 'loadedmetadata', 'loadeddata',
  'canplay', 'playing', 'canplaythrough', 'timeupdate', 'pause', 'seeking', 'seeked', 'ended', 'error', 'emptied'];
const LOGGER = `<script>
  var log = [];
  function watch(v) {
    ${JSON.stringify(EVENTS)}.forEach(function (type) {
      v.addEventListener(type, function () { log.push(type + ' ' + v.readyState); });
    });
  }
</script>`;

async function open(html, adapter = new VideoAdapter()) {
  const page = new Page({ adapter, log: () => {} });
  await page.load(writePage(LOGGER + html, { 'clip.webm': 'stand-in', 'clip.mp4': 'stand-in' }));
  return page;
}

const shownValue = (video) => video[PIXELS]().data[0];

test('src then play(): HTML order of events, the promise resolves at playing, the size is known', async () => {
  const page = await open(`<script>
    var v = document.createElement('video');
    watch(v);
    v.muted = true;
    v.src = 'clip.webm';
    var before = [v.readyState, v.networkState, v.paused, v.videoWidth, isNaN(v.duration)];
    v.play().then(function () { log.push('resolved ' + v.paused); });
  </script>`);
  const w = page.window;
  assert.deepEqual(Array.from(w.before), [0, 3, true, 0, true]); // NETWORK_NO_SOURCE until the task
  assert.deepEqual(Array.from(w.log), ['loadstart 0', 'play 0', 'waiting 0', 'durationchange 1', 'resize 1',
    'loadedmetadata 1', 'loadeddata 2', 'canplay 4', 'playing 4', 'canplaythrough 4', 'resolved false']);
  assert.deepEqual([w.v.videoWidth, w.v.videoHeight, w.v.duration, w.v.readyState, w.v.networkState], [4, 2, 0.6, 4, 1]);
  assert.ok(w.v.currentSrc.endsWith('/clip.webm'));
  assert.equal(w.v.error, null);
  page.close();
});

test('currentTime runs on the fake clock while playing; the pixels are the frame shown then', async () => {
  const page = await open(`<script>
    var v = document.createElement('video');
    v.src = 'clip.webm';
    v.play();
  </script>`);
  const v = page.window.v;
  assert.equal(v.currentTime, 0);
  assert.equal(shownValue(v), 0);
  await page.step(250);
  assert.ok(Math.abs(v.currentTime - 0.25) < 1e-9, v.currentTime);
  assert.equal(shownValue(v), 20); // frame 2 (0.2 s) is shown at 0.25 s
  v.pause();
  await page.step(100);
  assert.ok(Math.abs(v.currentTime - 0.25) < 1e-9);
  assert.equal(v.paused, true);
  page.close();
});

test('setting currentTime seeks: seeking at once, then seeking, timeupdate, seeked as tasks', async () => {
  const page = await open(`<script>
    var v = document.createElement('video');
    v.src = 'clip.webm';
    v.addEventListener('loadeddata', function () {
      watch(v);
      v.currentTime = 0.35;
      log.push('set ' + v.seeking + ' ' + v.currentTime);
    });
  </script>`);
  const v = page.window.v;
  // the seeking task was queued before the next readiness step's
  assert.deepEqual(Array.from(page.window.log), ['set true 0.35', 'seeking 2', 'canplay 4',
    'canplaythrough 4', 'timeupdate 4', 'seeked 4']);
  assert.equal(v.seeking, false);
  assert.equal(shownValue(v), 30);
  page.close();
});

test('the end: without loop playback stops and ended fires; with loop it seeks back to the start', async () => {
  const page = await open(`<script>
    var once = document.createElement('video');
    var looped = document.createElement('video');
    looped.loop = true;
    once.src = looped.src = 'clip.webm';
    once.play();
    looped.play();
    watch(once);
  </script>`);
  const { once, looped, log } = page.window;
  log.length = 0;
  await page.step(700);
  assert.equal(once.ended, true);
  assert.equal(once.paused, true);
  assert.equal(once.currentTime, 0.6);
  assert.deepEqual(Array.from(log).filter((e) => !e.startsWith('timeupdate')), ['pause 4', 'ended 4']);
  assert.equal(looped.ended, false);
  assert.equal(looped.paused, false);
  assert.ok(Math.abs(looped.currentTime - 0.1) < 1e-9, looped.currentTime);
  // play() after the end starts again from 0
  once.play();
  await page.step(0);
  assert.equal(once.currentTime, 0);
  assert.equal(once.paused, false);
  page.close();
});

test('<source> children: a type canPlayType rejects is skipped with error on that <source>', async () => {
  const adapter = new VideoAdapter();
  const page = await open(`<video id="v" muted>
      <source id="hevc" src="clip.mp4" type='video/mp4; codecs="hvc1"'>
      <source id="webm" src="clip.webm" type='video/webm; codecs="vp8"'>
    </video><script>
    var v = document.getElementById('v');
    var sourceErrors = [];
    document.getElementById('hevc').addEventListener('error', function () { sourceErrors.push('hevc'); });
  </script>`, adapter);
  const { v, sourceErrors } = page.window;
  assert.deepEqual(Array.from(sourceErrors), ['hevc']);
  assert.deepEqual(adapter.opened, ['clip.webm']);
  assert.ok(v.currentSrc.endsWith('/clip.webm'));
  assert.equal(v.readyState, 4);
  page.close();
});

test('a data: URL plays from a temporary file that is gone once the decoder has it', async () => {
  const adapter = new VideoAdapter();
  const page = await open(`<script>
    var v = document.createElement('video');
    v.src = 'data:video/webm;base64,${Buffer.from('tiny webm').toString('base64')}';
  </script>`, adapter);
  assert.deepEqual(adapter.contents, ['tiny webm']);
  assert.equal(fs.existsSync(adapter.paths[0]), false);
  assert.equal(page.window.v.readyState, 4);
  page.close();
});

test('canPlayType answers for the containers and codecs PyAV decodes', () => {
  assert.equal(canPlay('video/mp4; codecs="avc1.42E01E, mp4a.40.2"'), 'probably');
  assert.equal(canPlay('video/webm; codecs="vp8, vorbis"'), 'probably');
  assert.equal(canPlay('video/webm; codecs="vp9"'), 'probably');
  assert.equal(canPlay('video/mp4; codecs="vp09.00.10.08"'), 'probably');
  assert.equal(canPlay('video/webm'), 'maybe');
  assert.equal(canPlay('video/mp4; codecs="hvc1"'), '');
  assert.equal(canPlay('video/x-unknown'), '');
  assert.deepEqual([0, 0.05, 0.1, 0.35, 9].map((t) => frameIndexAt(TIMES, t)), [0, 0, 1, 3, 5]);
  assert.equal(frameIndexAt([0.067, 0.1], 0), 0); // a stream starting late shows its first frame
});

test('without a decoder nothing plays: canPlayType is empty, src fires error with a MediaError', async () => {
  const page = await open(`<script>
    var v = document.createElement('video');
    watch(v);
    var answer = v.canPlayType('video/webm');
    v.src = 'clip.webm';
    var rejected = null;
    v.play().catch(function (e) { rejected = e.name; });
  </script>`, new RecordingAdapter());
  const { v, answer, log } = page.window;
  assert.equal(answer, '');
  assert.equal(v.error.code, page.window.MediaError.MEDIA_ERR_SRC_NOT_SUPPORTED);
  assert.match(v.error.message, /video decoding is not available/);
  assert.equal(page.window.rejected, 'NotSupportedError');
  assert.ok(Array.from(log).includes('error 0'));
  assert.ok(page.errors.some((e) => e.includes('video failed')));
  page.close();
});

test('requestVideoFrameCallback runs in the next animation frame with the frame metadata', async () => {
  const page = await open(`<script>
    var v = document.createElement('video');
    v.src = 'clip.webm';
    var calls = [];
    v.play().then(function () {
      v.requestVideoFrameCallback(function (now, meta) {
        calls.push([meta.width, meta.height, meta.mediaTime, meta.presentedFrames]);
      });
    });
  </script>`);
  assert.deepEqual(page.window.calls.length, 0);
  await page.step(16);
  assert.deepEqual(Array.from(page.window.calls, (c) => Array.from(c)), [[4, 2, 0, 1]]);
  page.close();
});

// A real file (page-helpers makeTestVideo): the page uploads the frame shown at 0 s and at
// 0.15 s as a texture and reads it back.
test('a decoded frame uploads as a texture: the pixels of the frame at currentTime', async (t) => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'pywebgl-video-'));
  const file = makeTestVideo(dir);
  if (!file) {
    t.skip("needs PyAV to make the test video: pip install 'pywebgl[video]'");
    return;
  }
  const html = path.join(dir, 'index.html');
  fs.writeFileSync(html, `<canvas id="c" width="16" height="8"></canvas><script>
    var gl = document.getElementById('c').getContext('webgl');
    var v = document.createElement('video');
    v.src = 'clip.webm';
    v.play();
    function upload() {
      var tex = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, tex);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, v);
      var fb = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
      var px = new Uint8Array(16 * 8 * 4);
      gl.readPixels(0, 0, 16, 8, gl.RGBA, gl.UNSIGNED_BYTE, px);
      return [Array.from(px.subarray(4 * (3 * 16 + 2), 4 * (3 * 16 + 2) + 4)),
        Array.from(px.subarray(4 * (3 * 16 + 13), 4 * (3 * 16 + 13) + 4)), gl.getError()];
    }
  </script>`);
  const page = new Page({ log: () => {} });
  await page.load(html);
  const near = (got, want) => got.every((v, i) => Math.abs(v - want[i]) <= 8);
  const w = page.window;
  assert.deepEqual([w.v.videoWidth, w.v.videoHeight, w.v.readyState], [16, 8, 4]);
  let [left, right, error] = w.upload();
  assert.ok(near(left, [255, 0, 0, 255]), `frame 0 left ${left}`);
  assert.ok(near(right, [0, 255, 0, 255]), `frame 0 right ${right}`);
  assert.equal(error, 0);
  await page.step(150); // frame 1 (0.1 s): the left half blue
  [left, right, error] = w.upload();
  assert.ok(near(left, [0, 0, 255, 255]), `frame 1 left ${left}`);
  assert.ok(near(right, [0, 255, 0, 255]), `frame 1 right ${right}`);
  page.close();
});
