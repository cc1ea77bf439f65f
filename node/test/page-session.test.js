'use strict';
// A page session (lib/page/session.js, `bin/pywebgl-page.js --session`): one page kept open,
// one action a request, the drawing buffer written as raw RGBA; bad requests are answered
// with an error and the session goes on; the end of the input closes it.

const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const { PassThrough } = require('node:stream');
const { spawnSync } = require('node:child_process');
const { runSession } = require('../lib/page/session');

const FIXTURE = path.join(__dirname, 'fixtures', 'triangle.html');
const RUNNER = path.join(__dirname, '..', 'bin', 'pywebgl-page.js');

const pixel = (bytes, width, x, y) => Array.from(bytes.subarray((y * width + x) * 4, (y * width + x) * 4 + 4));

test('a session answers each request in order and captures raw RGBA, rows top-down', async () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'pywebgl-session-'));
  const input = new PassThrough();
  const events = [];
  const done = runSession(FIXTURE, input, { emit: (e) => events.push(e), log: () => {} });
  const file = path.join(dir, 'shot.rgba');
  for (const request of [
    { do: 'frames', count: 1, dt: 0 },
    { do: 'capture', file },
    { do: 'jump' },
    { do: 'capture' },
    { do: 'keydown', keyCode: 32, key: ' ' },
    { do: 'frames', count: 2, dt: 250 },
  ]) input.write(`${JSON.stringify(request)}\n`);
  input.write('not json\n');
  input.end();
  assert.equal(await done, true);
  assert.deepEqual(events.map((e) => e.event), ['ready', 'ok', 'capture', 'error', 'error', 'ok', 'ok', 'error']);
  assert.deepEqual(events[0].page_errors, []);
  assert.deepEqual([events[1].clock_ms, events[6].clock_ms], [1000000, 1000500]);
  assert.deepEqual([events[2].width, events[2].height, events[2].file], [64, 64, file]);
  assert.match(events[3].message, /unknown action "jump"/);
  assert.match(events[4].message, /needs the 'file'/);
  const bytes = fs.readFileSync(file);
  assert.equal(bytes.length, 64 * 64 * 4);
  assert.deepEqual(pixel(bytes, 64, 0, 0), [51, 51, 51, 255]); // clear colour 0.2
  assert.deepEqual(pixel(bytes, 64, 32, 12), [255, 0, 0, 255]); // apex near the top: top-down
  assert.deepEqual(pixel(bytes, 64, 32, 60), [51, 51, 51, 255]);
});

test('a page that cannot load ends the session with an error event', async () => {
  const events = [];
  const ok = await runSession(path.join(__dirname, 'fixtures', 'missing.html'), new PassThrough(), {
    emit: (e) => events.push(e), log: () => {},
  });
  assert.equal(ok, false);
  assert.equal(events.length, 1);
  assert.equal(events[0].event, 'error');
  assert.match(events[0].message, /no such file/);
});

test('bin/pywebgl-page.js --session reads requests on stdin until it ends', () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'pywebgl-session-bin-'));
  const spec = path.join(dir, 'session.json');
  fs.writeFileSync(spec, JSON.stringify({ page: FIXTURE, epoch_ms: 5000, seed: 1, size: null }));
  const run = spawnSync(process.execPath, [RUNNER, '--session', spec], {
    input: '{"do": "frames", "count": 1, "dt": 16}\n', encoding: 'utf8',
  });
  assert.equal(run.status, 0, run.stderr);
  const events = run.stdout.trim().split('\n').map((line) => JSON.parse(line));
  assert.deepEqual(events, [{ event: 'ready', page_errors: [] }, { event: 'ok', clock_ms: 5016 }]);
});
