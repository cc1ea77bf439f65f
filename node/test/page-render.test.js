'use strict';
// The fixture page (fixtures/triangle.html: XHR'd vertices, an <img> texture, rAF, a key and a
// checkbox) drawn by pywebgl through the Node package, and captured.

const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const { execFileSync } = require('node:child_process');
const { Page } = require('../lib/page/page');

const FIXTURE = path.join(__dirname, 'fixtures', 'triangle.html');
const RUNNER = path.join(__dirname, '..', 'bin', 'pywebgl-page.js');

const pixel = (shot, x, y) => Array.from(shot.data.subarray((y * shot.width + x) * 4, (y * shot.width + x) * 4 + 4));

async function open() {
  const page = new Page({ log: () => {} });
  return page.load(FIXTURE);
}

test('the page draws with WebGL; the capture is the drawing buffer, rows top-down', async () => {
  const page = await open();
  await page.step(0);
  const shot = page.capture();
  assert.deepEqual([shot.width, shot.height], [64, 64]);
  assert.deepEqual(pixel(shot, 0, 0), [51, 51, 51, 255]); // clear colour 0.2
  assert.deepEqual(pixel(shot, 32, 32), [255, 0, 0, 255]); // the triangle's middle
  // the apex (clip y 0.8) is near the top of the image and the base (y -0.8) spans the
  // bottom rows 7..57: rows are top-down
  assert.deepEqual(pixel(shot, 32, 12), [255, 0, 0, 255]);
  assert.deepEqual(pixel(shot, 20, 12), [51, 51, 51, 255]);
  assert.deepEqual(pixel(shot, 10, 54), [255, 0, 0, 255]);
  assert.deepEqual(pixel(shot, 10, 60), [51, 51, 51, 255]);
  assert.equal(page.gl.getError(), page.gl.NO_ERROR);
  assert.equal(page.gl.canvas, page.window.document.getElementById('c'));
  assert.equal(page.window.document.getElementById('c').getContext('webgl'), page.gl);
  page.close();
});

test('frames move the fake clock the page animates with', async () => {
  const page = await open();
  await page.step(0);
  assert.deepEqual(pixel(page.capture(), 59, 32), [51, 51, 51, 255]);
  await page.runAction({ do: 'frames', count: 2, dt: 250 }); // 500 ms: shifted by 0.5 (16 px)
  assert.deepEqual(pixel(page.capture(), 59, 32), [255, 0, 0, 255]);
  assert.deepEqual(pixel(page.capture(), 20, 32), [51, 51, 51, 255]);
  page.close();
});

test('the <img> texture, a checkbox and a key reach the drawing', async () => {
  const page = await open();
  await page.runAction({ do: 'set', id: 'textured', prop: 'checked', value: true });
  await page.runAction({ do: 'keydown', keyCode: 32, key: ' ' });
  await page.step(0);
  const shot = page.capture();
  assert.deepEqual(pixel(shot, 0, 0), [0, 51, 255, 255]); // blue clear after the key
  const inside = [];
  for (let x = 24; x < 40; x++) inside.push(pixel(shot, x, 40).join(','));
  // checker.gif: white texels and transparent ones, which WebGL gets as (0, 0, 0, 0)
  assert.deepEqual([...new Set(inside)].sort(), ['0,0,0,0', '255,255,255,255']);
  assert.equal(page.gl.getError(), page.gl.NO_ERROR);
  page.close();
});

test('setting canvas.width resizes the drawing buffer and clears it', async () => {
  const page = await open();
  await page.step(0);
  page.window.document.getElementById('c').width = 32;
  assert.equal(page.gl.drawingBufferWidth, 32);
  const shot = page.capture();
  assert.deepEqual([shot.width, shot.height], [32, 64]);
  assert.deepEqual(pixel(shot, 16, 32), [0, 0, 0, 0]);
  page.close();
});

test('bin/pywebgl-page.js runs a scenario file and writes DIR/<tag>.png', () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'pywebgl-page-run-'));
  const scenario = path.join(dir, 'scenario.json');
  fs.writeFileSync(scenario, JSON.stringify([
    { do: 'frames', count: 1, dt: 0 }, { do: 'capture', tag: 'first' },
    { do: 'keydown', keyCode: 32, key: ' ' }, { do: 'frames', dts: [16] }, { do: 'capture', tag: 'blue' },
  ]));
  const out = execFileSync(process.execPath, [RUNNER, FIXTURE, '--scenario', scenario, '--out', dir], { encoding: 'utf8' });
  assert.deepEqual(out.trim().split('\n'), [path.join(dir, 'first.png'), path.join(dir, 'blue.png')]);
  const png = fs.readFileSync(path.join(dir, 'blue.png'));
  assert.equal(png.subarray(1, 4).toString(), 'PNG');
  assert.equal(png.readUInt32BE(16), 64); // IHDR width
});

test('a canvas 0 pixels wide or high gets a drawing buffer 1 pixel in that dimension', () => {
  const { GLAdapter } = require('../lib/page/gl-adapter');
  const adapter = new GLAdapter((message) => assert.fail(message));
  const gl = adapter.createContext(null, 0, 0, {});
  assert.deepEqual([gl.drawingBufferWidth, gl.drawingBufferHeight], [1, 1]);
  assert.equal(gl.isContextLost(), false);
  adapter.resize(gl, 2, 0);
  assert.deepEqual([gl.drawingBufferWidth, gl.drawingBufferHeight], [2, 1]);
  adapter.resize(gl, 0, 5);
  assert.deepEqual([gl.drawingBufferWidth, gl.drawingBufferHeight], [1, 5]);
  assert.equal(gl.getError(), gl.NO_ERROR);
  gl.destroy();
});
