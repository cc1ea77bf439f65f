'use strict';
// The global scope of a dedicated worker (HTML "DedicatedWorkerGlobalScope"), run as the
// entry file of a worker_threads thread (worker.js starts it with workerData {url, source}):
// self, location, postMessage(data, transfer), onmessage / addEventListener('message'),
// importScripts(...urls), close(), requestAnimationFrame (dedicated workers have it for
// OffscreenCanvas), OffscreenCanvas with 2D and WebGL contexts (the package, through a bridge
// of this thread's own), ImageData, ImageBitmap, the WebGL interfaces, and nested Workers (a
// file: URL or a blob: URL of this thread's Blobs, Node's URL.createObjectURL).  Then the
// script: the file at `url`, or `source` (a blob: URL's text).

const { parentPort, workerData } = require('worker_threads');
const fs = require('fs');
const vm = require('vm');
const { resolveObjectURL } = require('buffer');
const { fileURLToPath } = require('url');
const { ImageData } = require('./canvas2d.js');
const { defineOffscreenCanvas } = require('./offscreen-canvas.js');
const { createWebGL, resizeWebGL, webglClasses } = require('./webgl.js');
const { defineWorker } = require('./worker.js');
const { encodeMessage, decodeMessage } = require('./worker-messages.js');
const { ImageBitmap } = require('../image-bitmap.js');
const { bridgePid, getBridge } = require('../bridge.js');

const FRAME_MS = 1000 / 60;

function installScope(scope, url) {
  const listeners = [];
  scope.self = scope;
  scope.location = { href: url, toString() { return url; } };
  scope.postMessage = (data, transfer) => parentPort.postMessage(...encodeMessage(data, transfer));
  scope.close = () => {
    parentPort.close();
    process.exit(0);
  };
  // The thread ends once nothing is left to run and nobody listens for messages (a browser
  // keeps such a worker, but nothing it could do is observable); a listener keeps it.
  let onmessage = null;
  const keepAlive = () => (onmessage || listeners.length ? parentPort.ref() : parentPort.unref());
  scope.addEventListener = (type, fn) => {
    if (type === 'message') listeners.push(fn);
    keepAlive();
  };
  scope.removeEventListener = (type, fn) => {
    const k = listeners.indexOf(fn);
    if (type === 'message' && k >= 0) listeners.splice(k, 1);
    keepAlive();
  };
  Object.defineProperty(scope, 'onmessage', {
    configurable: true,
    get: () => onmessage,
    set: (fn) => {
      onmessage = typeof fn === 'function' ? fn : null;
      keepAlive();
    },
  });
  scope.importScripts = (...urls) => {
    for (const item of urls) {
      const href = new URL(item, url).href;
      vm.runInThisContext(fs.readFileSync(fileURLToPath(href), 'utf8'), { filename: href });
    }
  };
  parentPort.on('message', (data) => {
    const event = new MessageEvent('message', { data: decodeMessage(data) });
    if (onmessage) onmessage.call(scope, event);
    for (const fn of listeners.slice()) fn(event);
  });
  keepAlive();
  // ending, the thread's Python bridge goes too (its pipes closed: Python reads end-of-file)
  process.on('exit', () => {
    if (bridgePid() !== null) getBridge().die('the worker ended');
  });

  // animation frames on a 60 Hz grid of the thread's clock (nothing is presented: a worker's
  // OffscreenCanvas is shown only through transferToImageBitmap)
  scope.requestAnimationFrame = (callback) => {
    const now = performance.now();
    return setTimeout(() => callback(performance.now()), Math.ceil(now / FRAME_MS) * FRAME_MS - now || FRAME_MS);
  };
  scope.cancelAnimationFrame = (id) => clearTimeout(id);

  const report = (message) => process.stderr.write(`pywebgl: worker ${url}: ${message}\n`);
  const reasons = { push: report };
  scope.OffscreenCanvas = defineOffscreenCanvas(scope, {
    create: (host, attrs) => createWebGL(host, attrs, reasons),
    resize: resizeWebGL,
  }, { report });
  scope.ImageData = ImageData;
  scope.ImageBitmap = ImageBitmap;
  Object.assign(scope, webglClasses());

  scope.Worker = defineWorker({
    EventTarget,
    messageEvent: (data) => new MessageEvent('message', { data }),
    errorEvent: (error) => Object.assign(new Event('error'), { message: String(error && error.message), error }),
    securityError: (message) => new DOMException(message, 'SecurityError'),
    script: async (href) => {
      const blob = resolveObjectURL(href);
      if (!blob) throw new Error('no such blob URL');
      return blob.text();
    },
    baseURL: () => url,
  }, new Set());
}

installScope(globalThis, workerData.url);
const code = workerData.source !== null ? workerData.source : fs.readFileSync(fileURLToPath(workerData.url), 'utf8');
vm.runInThisContext(code, { filename: workerData.url });
