'use strict';
// OffscreenCanvas in the conformance window and its workers (node/lib/conformance/
// offscreen-canvas.js, context-holder.js, worker-scope.js), through miniature pages in
// test/fixtures/conformance/pages run by bin/conformance-page.js.

const test = require('node:test');
const assert = require('node:assert/strict');
const path = require('path');
const { spawnSync } = require('child_process');
const { bridgePackage } = require('../lib/conformance/webgl.js');

const SCRIPT = path.join(__dirname, '..', 'bin', 'conformance-page.js');
const SUITE = path.join(__dirname, 'fixtures', 'conformance');
const skip = bridgePackage() ? false : 'needs the pywebgl Node package (node/index.js)';

function run(page) {
  const child = spawnSync(process.execPath, [SCRIPT, SUITE, page, '--verbose'], { encoding: 'utf8', timeout: 120000 });
  const lines = child.stdout.split('\n').filter((line) => line.startsWith('@@pywebgl-conformance '));
  assert.ok(lines.length > 0, `no result line; stderr: ${child.stderr}`);
  const failures = (child.stdout + child.stderr).split('\n').filter((line) => /FAIL|error/.test(line));
  return { result: JSON.parse(lines.at(-1).slice('@@pywebgl-conformance '.length)), failures };
}

test('OffscreenCanvas: constructor and getContext rules, 2D and WebGL contexts as texture and drawImage sources',
  { skip }, () => {
    const { result, failures } = run('pages/offscreen-canvas.html');
    assert.deepEqual(result, { complete: true, pass: 19, fail: 0, skip: 0, error: null }, failures.join('\n'));
  });

test('transferToImageBitmap hands over the bitmap and clears the canvas; convertToBlob; transferControlToOffscreen',
  { skip }, () => {
    const { result, failures } = run('pages/offscreen-transfer.html');
    assert.deepEqual(result, { complete: true, pass: 14, fail: 0, skip: 0, error: null }, failures.join('\n'));
  });

test('a blob: URL worker draws on its own OffscreenCanvas and transfers the ImageBitmap back', { skip }, () => {
  const { result, failures } = run('pages/offscreen-worker.html');
  assert.deepEqual(result, { complete: true, pass: 5, fail: 0, skip: 0, error: null }, failures.join('\n'));
});
