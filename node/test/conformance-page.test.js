'use strict';
// One conformance page in a fresh jsdom window (bin/conformance-page.js): the result line the
// Python runner reads, from our own miniature pages in test/fixtures/conformance.

const test = require('node:test');
const assert = require('node:assert/strict');
const path = require('path');
const { spawn, spawnSync } = require('child_process');

const SCRIPT = path.join(__dirname, '..', 'bin', 'conformance-page.js');
const SUITE = path.join(__dirname, 'fixtures', 'conformance');

function run(page, timeoutMs = 120000) {
  const child = spawnSync(process.execPath, [SCRIPT, SUITE, page], { encoding: 'utf8',
    timeout: timeoutMs, killSignal: 'SIGTERM' });
  const lines = child.stdout.split('\n').filter((line) => line.startsWith('@@pywebgl-conformance '));
  assert.ok(lines.length > 0, `no result line; stderr: ${child.stderr}`);
  return { status: child.status, result: JSON.parse(lines.at(-1).slice('@@pywebgl-conformance '.length)) };
}

test('subtest passes, failures and skips are counted; notifyFinished completes the page', () => {
  const { status, result } = run('pages/reports.html');
  assert.equal(status, 0);
  assert.deepEqual(result, { complete: true, pass: 3, fail: 1, skip: 1, error: null });
});

test('an uncaught exception is reported with file:line and later scripts still run', () => {
  const { result } = run('pages/throws.html');
  assert.equal(result.complete, true);
  assert.equal(result.pass, 2);
  assert.equal(result.error, 'pages/thrower.js:2: Error: thrown on purpose');
});

test('a page with nothing left to run that never finished reports complete: false', () => {
  const { status, result } = run('pages/unfinished.html');
  assert.equal(status, 0);
  assert.deepEqual(result, { complete: false, pass: 1, fail: 0, skip: 0, error: null });
});

test('SIGTERM (the runner timing a page out) prints the counts reached so far', async () => {
  const child = spawn(process.execPath, [SCRIPT, SUITE, 'pages/hangs-idle.html']);
  let stdout = '';
  // The first running-count line shows the page is up; then time it out as the runner would.
  child.stdout.on('data', (chunk) => {
    stdout += chunk;
    if (stdout.includes('\n')) child.kill('SIGTERM');
  });
  await new Promise((resolve) => child.on('close', resolve));
  const lines = stdout.trim().split('\n');
  const result = JSON.parse(lines.at(-1).slice('@@pywebgl-conformance '.length));
  assert.equal(result.complete, false);
  assert.equal(result.pass, 2);
});

test('getContext("2d") is the software canvas; a missing page is an error line', () => {
  assert.deepEqual(run('pages/canvas2d.html').result,
    { complete: true, pass: 7, fail: 0, skip: 0, error: null });
  const missing = run('pages/no-such-page.html').result;
  assert.equal(missing.complete, false);
  assert.match(missing.error, /cannot read pages\/no-such-page\.html: ENOENT/);
});

test('postMessage to itself carries event.source; an unhandled rejection is the page error', () => {
  const { result } = run('pages/async.html');
  assert.equal(result.complete, true);
  assert.equal(result.pass, 1);
  assert.equal(result.error, 'unhandled rejection: pages/async.html:6: Error: nobody catches this');
});

const { bridgePackage } = require('../lib/conformance/webgl.js');

test('canvas.toDataURL → <img>: a PNG data URL decoded back to the same pixels',
  { skip: bridgePackage() ? false : 'needs the pywebgl Node package (node/index.js) to decode' },
  () => {
    assert.deepEqual(run('pages/data-url-image.html').result,
      { complete: true, pass: 3, fail: 0, skip: 0, error: null });
  });

test("Closure's CLOSURE_IMPORT_SCRIPT loads a local script synchronously (the deqp pages)", () => {
  assert.deepEqual(run('pages/closure-loader.html').result,
    { complete: true, pass: 3, fail: 0, skip: 0, error: null });
});

test('a pywebgl context in the window: canvas, instanceof, enumerable methods, resize, drawImage',
  { skip: bridgePackage() ? false : 'needs the pywebgl Node package (node/index.js)' }, () => {
    assert.deepEqual(run('pages/webgl-context.html').result,
      { complete: true, pass: 5, fail: 0, skip: 0, error: null });
  });

test('a child frame gets the page\'s WebGL globals; leaving a document releases its contexts', () => {
  assert.deepEqual(run('pages/frames.html').result,
    { complete: true, pass: 4, fail: 0, skip: 0, error: null });
});

test('an <img> without pixels and a <video> are TexImageSources of 0x0 pixels', () => {
  assert.deepEqual(run('pages/empty-sources.html').result,
    { complete: true, pass: 5, fail: 0, skip: 0, error: null });
});

test('an SVG <img> (data: URL) is drawn at its natural size, then at its width/height attributes', () => {
  assert.deepEqual(run('pages/svg-image.html').result,
    { complete: true, pass: 5, fail: 0, skip: 0, error: null });
});

test("canvas.toDataURL('image/jpeg') is a JPEG of the bitmap on black; other types give PNG",
  { skip: bridgePackage() ? false : 'needs the pywebgl Node package (node/index.js) to decode' },
  () => {
    assert.deepEqual(run('pages/jpeg-data-url.html').result,
      { complete: true, pass: 3, fail: 0, skip: 0, error: null });
  });

test('a dedicated Worker runs its script in a thread; messages and transfers both ways', () => {
  assert.deepEqual(run('pages/workers.html').result,
    { complete: true, pass: 4, fail: 0, skip: 0, error: null });
});

test('each animation frame ends with a composite: a preserveDrawingBuffer: false buffer is cleared',
  { skip: bridgePackage() ? false : 'needs the pywebgl Node package (node/index.js)' }, () => {
    assert.deepEqual(run('pages/compositing.html').result,
      { complete: true, pass: 7, fail: 0, skip: 0, error: null });
  });

test('an exception in an animation frame callback is the page error; the next callback runs', () => {
  assert.deepEqual(run('pages/frame-throws.html').result,
    { complete: true, pass: 1, fail: 0, skip: 0, error: 'pages/frame-throws.html:5: Error: frame callback fails' });
});
