'use strict';
// <video> in the conformance window: the page runtime's media elements (../page/video.js) on
// the window's real clock and timers, decoding through the pywebgl Node package (PyAV in the
// Python bridge). Files are local (the pages are file: URLs); a file that does not play fires
// `error` with a MediaError whose message says why (for a missing PyAV: the pip extra).

const { fileURLToPath } = require('url');
const { GLAdapter } = require('../page/gl-adapter.js');
const { installMedia } = require('../page/video.js');

function localPath(url) {
  if (!url.startsWith('file:')) throw new Error('conformance runner: no network access');
  return fileURLToPath(url.split(/[?#]/)[0]);
}

function installVideo(window, log = () => {}) {
  if (typeof window.HTMLMediaElement !== 'function') return;
  const reported = new Set();
  installMedia(window, {
    decoder: new GLAdapter(() => {}).videoDecoder(),
    localPath,
    queueTask: (fn) => window.setTimeout(fn, 0),
    now: () => window.performance.now(),
    // A looping video's ticks do not keep Node alive: a page that stopped (an uncaught error)
    // with only a video playing ends as unfinished at once instead of at the runner's timeout.
    setTimer: (fn, ms, endless) => {
      const handle = setTimeout(fn, ms);
      if (endless) handle.unref();
      return handle;
    },
    clearTimer: (handle) => clearTimeout(handle),
    requestFrame: (fn) => window.requestAnimationFrame(fn),
    report: (message) => {
      if (reported.has(message)) return;
      reported.add(message);
      log(`warn: ${message}`);
    },
  });
}

module.exports = { installVideo };
