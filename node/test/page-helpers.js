'use strict';
// Helpers for the page runtime tests: a page written to a fresh temp directory (with any
// extra files), and a stand-in GL adapter for the tests of DOM behaviour that needs no WebGL.

const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const { spawnSync } = require('node:child_process');
const assert = require('node:assert/strict');
const test = require('node:test');
const { runPage } = require('../lib/conformance/page.js');
const { GLAdapter, REPO_ROOT } = require('../lib/page/gl-adapter');

function writePage(html, files = {}) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'pywebgl-page-test-'));
  fs.writeFileSync(path.join(dir, 'index.html'), html);
  for (const [name, content] of Object.entries(files)) {
    fs.mkdirSync(path.dirname(path.join(dir, name)), { recursive: true });
    fs.writeFileSync(path.join(dir, name), content);
  }
  return path.join(dir, 'index.html');
}

// Records what the canvas module asks of the GL side; contexts are plain objects.
class RecordingAdapter {
  constructor() {
    this.created = [];
    this.resizes = [];
    this.presents = [];
  }
  createContext(canvas, width, height, attributes) {
    const gl = { canvas, width, height, attributes, destroy() {} };
    this.created.push(gl);
    return gl;
  }
  resize(gl, width, height) { this.resizes.push([gl, width, height]); }
  present(gl) { this.presents.push(gl); }
  readDrawingBuffer() { return { width: 1, height: 1, data: new Uint8Array(4) }; }
  attachPixelSource(proto, pixelsOf) { GLAdapter.prototype.attachPixelSource.call(this, proto, pixelsOf); }
  decodeImage(bytes) {
    // the test images are "W H\n" + RGBA bytes, so no decoder is needed
    const newline = bytes.indexOf(10);
    if (newline < 0) throw new Error('not a test image');
    const [width, height] = bytes.subarray(0, newline).toString().split(' ').map(Number);
    return { width, height, data: new Uint8Array(bytes.subarray(newline + 1)) };
  }
}

// ../shared beside the repository (CI), or PYWEBGL_SHARED when the checkout lives elsewhere
function sharedDir() {
  return process.env.PYWEBGL_SHARED || path.resolve(__dirname, '..', '..', '..', 'shared');
}

// DIR/clip.webm made by PyAV (VP8, 16x8, 10 frames per second, 4 frames): the left half red
// on even frames and blue on odd ones, the right half green.  null when Python has no PyAV.
function makeTestVideo(dir) {
  const file = path.join(dir, 'clip.webm');
  const script = `
import av, numpy as np, sys
with av.open(sys.argv[1], 'w') as c:
    s = c.add_stream('libvpx', rate=10)
    s.width, s.height, s.pix_fmt, s.bit_rate = 16, 8, 'yuv420p', 2000000
    for k in range(4):
        a = np.zeros((8, 16, 4), np.uint8)
        a[:, :8] = (255, 0, 0, 255) if k % 2 == 0 else (0, 0, 255, 255)
        a[:, 8:] = (0, 255, 0, 255)
        f = av.VideoFrame.from_ndarray(a, format='rgba').reformat(format='yuv420p')
        f.pts = k
        for p in s.encode(f): c.mux(p)
    for p in s.encode(): c.mux(p)
`;
  const python = process.env.PYWEBGL_PYTHON || 'python3';
  const result = spawnSync(python, ['-c', script, file], { env: { ...process.env, PYTHONPATH: REPO_ROOT } });
  return result.status === 0 ? file : null;
}

// openWindow() for a test file: one conformance window (PAGE of SUITE) shared by its tests,
// since each page run adds a process listener; it is finished and closed after them, so the
// tests must leave nothing in it that another test reads.
function sharedConformanceWindow(suite, page) {
  let shared = null;
  test.after(() => {
    if (shared) {
      shared.finish();
      shared.window.close();
    }
  });
  return () => {
    if (!shared) shared = runPage(suite, page, () => {});
    return { window: shared.window, close: () => {} };
  };
}

// The error a promise rejects with; the test fails when it resolves.
async function rejection(promise) {
  try {
    await promise;
  } catch (error) {
    return error;
  }
  return assert.fail('the promise resolved');
}

module.exports = { RecordingAdapter, makeTestVideo, rejection, sharedConformanceWindow, sharedDir, writePage };
