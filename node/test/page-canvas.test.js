'use strict';
// <canvas>: getContext, the forced attributes, size changes -> drawing buffer resizes.

const test = require('node:test');
const assert = require('node:assert/strict');
const { Page } = require('../lib/page/page');
const { RecordingAdapter, writePage } = require('./page-helpers');

async function open(html, options = {}) {
  const adapter = new RecordingAdapter();
  const page = new Page({ adapter, log: () => {}, ...options });
  await page.load(writePage(html));
  return { page, adapter };
}

test('getContext returns one context per canvas, whatever the name or attributes; other kinds get null', async () => {
  const { page, adapter } = await open(`<canvas id="c" width="64" height="32"></canvas><script>
    var c = document.getElementById('c');
    var a = c.getContext('experimental-webgl', { antialias: true, stencil: true });
    var b = c.getContext('webgl');
    var two = c.getContext('2d');
    var other = document.createElement('canvas').getContext('2d');
  </script>`);
  const w = page.window;
  assert.equal(w.a, w.b);
  assert.equal(w.two, null);
  assert.equal(w.other, null);
  assert.equal(adapter.created.length, 1);
  const gl = adapter.created[0];
  assert.equal(gl.canvas, w.c);
  assert.deepEqual([gl.width, gl.height], [64, 32]);
  // the harness's forced attributes override the page's request; the rest is passed on
  assert.deepEqual(gl.attributes, { antialias: false, stencil: true, preserveDrawingBuffer: true });
  assert.equal(page.gl, gl);
  page.close();
});

test('setting width or height (even unchanged, property or attribute) resizes the drawing buffer', async () => {
  const { page, adapter } = await open(`<canvas id="c" width="64" height="32"></canvas><script>
    var c = document.getElementById('c');
    c.width = 10;               // before any context: nothing to resize
    var gl = c.getContext('webgl');
    c.width = 100;
    c.height = 32;
    c.setAttribute('height', '50');
  </script>`);
  const gl = adapter.created[0];
  assert.deepEqual(adapter.resizes.map(([g, w, h]) => [g === gl, w, h]), [[true, 100, 32], [true, 100, 32], [true, 100, 50]]);
  assert.deepEqual([gl.width, gl.height], [10, 32]);
  page.close();
});

test('a canvas without size attributes is 300x150, or the default size given', async () => {
  const html = '<canvas id="c"></canvas><canvas id="d" width="7"></canvas><script>var gl = document.getElementById("c").getContext("webgl");</script>';
  let { page, adapter } = await open(html);
  assert.deepEqual([adapter.created[0].width, adapter.created[0].height], [300, 150]);
  page.close();
  ({ page, adapter } = await open(html, { defaultSize: { width: 64, height: 48 } }));
  assert.deepEqual([adapter.created[0].width, adapter.created[0].height], [64, 48]);
  const d = page.window.document.getElementById('d');
  assert.deepEqual([d.width, d.height], [7, 48]);
  page.close();
});

test('capture without a WebGL context says so', async () => {
  const { page } = await open('<canvas></canvas>');
  assert.throws(() => page.capture(), /no WebGL context/);
  page.close();
});

test('OffscreenCanvas: WebGL through the adapter with the forced attributes, 2D by the software shim, never captured', async () => {
  const { page, adapter } = await open(`<script>
    var off = new OffscreenCanvas(8, 4);
    var gl = off.getContext('webgl', { antialias: true, alpha: false });
    var again = off.getContext('webgl');
    var none = off.getContext('2d');
    off.width = 16;
    var flat = new OffscreenCanvas(2, 1);
    var ctx = flat.getContext('2d');
    ctx.fillStyle = '#00ff00';
    ctx.fillRect(0, 0, 2, 1);
    var bitmap = flat.transferToImageBitmap();
    var cleared = ctx.getImageData(0, 0, 1, 1).data.join(',');
  </script>`);
  const w = page.window;
  assert.equal(w.gl, w.again);
  assert.equal(w.none, null);
  assert.equal(adapter.created.length, 1);
  const gl = adapter.created[0];
  assert.equal(gl.canvas, w.off);
  assert.deepEqual([gl.width, gl.height], [8, 4]);
  assert.deepEqual(gl.attributes, { antialias: false, alpha: false, preserveDrawingBuffer: true });
  assert.deepEqual(adapter.resizes.map(([g, width, height]) => [g === gl, width, height]), [[true, 16, 4]]);
  assert.equal(page.gl, null, 'an OffscreenCanvas is not the page\'s canvas');
  assert.ok(w.bitmap instanceof w.ImageBitmap);
  assert.deepEqual([w.bitmap.width, w.bitmap.height], [2, 1]);
  assert.equal(w.cleared, '0,0,0,0');
  page.close();
});
