'use strict';
// Animation frames and timers on the fake clock (FORMAT.md "Frames").

const test = require('node:test');
const assert = require('node:assert/strict');
const { Page } = require('../lib/page/page');
const { RecordingAdapter, writePage } = require('./page-helpers');

async function open(html) {
  const page = new Page({ adapter: new RecordingAdapter(), log: () => {} });
  return page.load(writePage(html));
}

test('requestAnimationFrame only queues; a step advances the clock, then runs each queued callback once', async () => {
  const page = await open(`<script>
    var log = [];
    function tick(t) { log.push('tick ' + Date.now() + ' ' + t); requestAnimationFrame(tick); }
  </script><body onload="tick(0)">`);
  const log = page.window.log;
  assert.deepEqual(Array.from(log), ['tick 1000000 0']); // the onload tick, synchronous
  await page.step(0);
  assert.deepEqual(Array.from(log), ['tick 1000000 0', 'tick 1000000 0']);
  await page.step(16);
  await page.step(50);
  assert.deepEqual(Array.from(log).slice(2), ['tick 1000016 16', 'tick 1000066 66']);
  assert.equal(page.scheduler.framesRun, 3);
  page.close();
});

test('callbacks queued during a frame wait for the next step; cancelAnimationFrame removes one', async () => {
  const page = await open(`<script>
    var log = [];
    requestAnimationFrame(function () { log.push('a'); requestAnimationFrame(function () { log.push('c'); }); });
    var id = requestAnimationFrame(function () { log.push('cancelled'); });
    webkitRequestAnimationFrame(function () { log.push('b'); });
    cancelAnimationFrame(id);
  </script>`);
  await page.step(16);
  assert.deepEqual(Array.from(page.window.log), ['a', 'b']);
  await page.step(16);
  assert.deepEqual(Array.from(page.window.log), ['a', 'b', 'c']);
  page.close();
});

test("setTimeout(cb, 1000/60), webgl-utils' fallback, is a frame callback", async () => {
  const page = await open(`<script>
    var log = [];
    window.setTimeout(function () { log.push(Date.now()); }, 1000 / 60);
  </script>`);
  assert.deepEqual(Array.from(page.window.log), []);
  await page.step(0);
  assert.deepEqual(Array.from(page.window.log), [1000000]);
  page.close();
});

test('other timers fire on the fake clock: zero delay while settling, the rest at the step that reaches them', async () => {
  const page = await open(`<script>
    var log = [];
    setTimeout(function () { log.push('zero ' + Date.now()); }, 0);
    setTimeout(function (x) { log.push('hundred ' + Date.now() + ' ' + x); }, 100, 'arg');
    var gone = setTimeout(function () { log.push('cleared'); }, 10);
    clearTimeout(gone);
    var n = 0;
    var iv = setInterval(function () { log.push('interval ' + Date.now()); if (++n === 2) clearInterval(iv); }, 40);
  </script>`);
  assert.deepEqual(Array.from(page.window.log), ['zero 1000000']);
  await page.step(50);
  assert.deepEqual(Array.from(page.window.log).slice(1), ['interval 1000050']);
  await page.step(50); // the interval is due again at 1000090 (50 + 40), before the 100 ms timeout
  assert.deepEqual(Array.from(page.window.log).slice(2), ['interval 1000100', 'hundred 1000100 arg']);
  await page.step(50);
  assert.equal(page.window.log.length, 4);
  page.close();
});

test('an exception in one frame callback is reported and the others still run', async () => {
  const page = await open(`<script>
    var log = [];
    requestAnimationFrame(function () { throw new Error('boom'); });
    requestAnimationFrame(function () { log.push('after'); });
  </script>`);
  await page.step(16);
  assert.deepEqual(Array.from(page.window.log), ['after']);
  assert.ok(page.errors.some((e) => e.includes('boom')), page.errors.join('\n'));
  page.close();
});

test('a setTimeout(f, 0) loop is clamped to 4 ms after 5 nested rounds (HTML timers), so loading ends', async () => {
  const page = await open(`<script>
    var times = [];
    function again() { times.push(Date.now()); setTimeout(again, 0); }
    setTimeout(again, 0);
  </script>`);
  assert.deepEqual(Array.from(page.window.times), [1000000, 1000000, 1000000, 1000000, 1000000]);
  await page.step(10); // the clamped one (due at +4) fires; the one it sets is due at +14
  assert.deepEqual(Array.from(page.window.times).slice(5), [1000010]);
  page.close();
});

test('each frame step ends by presenting the WebGL canvases in the document, after the callbacks', async () => {
  const adapter = new RecordingAdapter();
  const page = new Page({ adapter, log: () => {} });
  await page.load(writePage(`<canvas id="shown"></canvas><script>
    var shown = document.getElementById('shown').getContext('webgl');
    var detached = document.createElement('canvas').getContext('webgl');
    var presentsSeen = [];
    requestAnimationFrame(function () { presentsSeen.push(window.presentsSoFar()); });
  </script>`));
  page.window.presentsSoFar = () => adapter.presents.length;
  assert.equal(adapter.presents.length, 0); // loading is no frame
  await page.step(16);
  assert.deepEqual(Array.from(page.window.presentsSeen), [0]); // the callback ran first
  assert.deepEqual(adapter.presents, [page.window.shown]); // the detached canvas is never painted
  await page.step(16);
  assert.equal(adapter.presents.length, 2);
  page.close();
});
