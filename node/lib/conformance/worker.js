'use strict';
// Dedicated workers (`new Worker(url)`) for the conformance window, on Node's worker_threads:
// the script (a local file resolved against the document, or a blob: URL made by
// URL.createObjectURL) runs in a thread of its own whose global scope worker-scope.js makes
// (self, postMessage, onmessage, importScripts, close, OffscreenCanvas, nested workers).
// Messages go both ways by worker_threads' structured clone (with transfer lists: a
// transferred ArrayBuffer is detached; ImageBitmaps as worker-messages.js carries them) and
// arrive as `message` events in a later task.  A worker's uncaught error is an `error` event
// on its Worker.  A window that goes away terminates its workers (HTML: a dedicated worker
// lives as long as its owner document).

const path = require('path');
const { Worker: ThreadWorker } = require('worker_threads');
const { fileURLToPath } = require('url');
const { encodeMessage, decodeMessage } = require('./worker-messages.js');

const SCOPE = path.join(__dirname, 'worker-scope.js');

// The Worker class of a global: `env` = {EventTarget, messageEvent(data), errorEvent(error),
// securityError(message), script(href) → Promise<source text> for a blob: URL, baseURL()}.
function defineWorker(env, live) {
  return class Worker extends env.EventTarget {
    constructor(url) {
      super();
      const href = new URL(String(url), env.baseURL()).href;
      if (!href.startsWith('file:') && !href.startsWith('blob:')) throw env.securityError(`Worker: only local scripts (${href})`);
      if (href.startsWith('file:')) fileURLToPath(href); // throws for a malformed file URL
      this.onmessage = null;
      this.onerror = null;
      this.thread = null;
      this.pending = []; // messages posted before a blob: script has been read
      this.terminated = false;
      live.add(this);
      if (href.startsWith('file:')) this.start(href, null);
      else {
        env.script(href).then((source) => this.start(href, source),
          (error) => this.fail(new Error(`Worker: cannot read ${href}: ${error && error.message}`)));
      }
    }

    start(href, source) {
      if (this.terminated) return;
      // A worker's WebGL contexts get a Python bridge of their own (one per thread): without
      // the compiled kernels, whose loading costs seconds a worker's small canvases never
      // win back, unless PYWEBGL_COMPILED says otherwise (the same pixels either way).
      const threadEnv = { ...process.env, PYWEBGL_COMPILED: process.env.PYWEBGL_COMPILED ?? '0' };
      this.thread = new ThreadWorker(SCOPE, { workerData: { url: href, source }, env: threadEnv });
      this.thread.on('message', (data) => {
        const event = env.messageEvent(decodeMessage(data));
        if (typeof this.onmessage === 'function') this.onmessage.call(this, event);
        this.dispatchEvent(event);
      });
      this.thread.on('error', (error) => this.fail(error));
      this.thread.on('exit', () => live.delete(this));
      for (const [message, list] of this.pending.splice(0)) this.thread.postMessage(message, list);
    }

    fail(error) {
      const event = env.errorEvent(error);
      if (typeof this.onerror === 'function') this.onerror.call(this, event);
      this.dispatchEvent(event);
    }

    postMessage(data, transfer) {
      const [message, list] = encodeMessage(data, transfer);
      if (this.thread) this.thread.postMessage(message, list);
      else if (!this.terminated) this.pending.push([message, list]);
    }

    terminate() {
      this.terminated = true;
      live.delete(this);
      if (this.thread) this.thread.terminate();
    }
  };
}

// URL.createObjectURL / revokeObjectURL for the window's Blobs (jsdom has neither): a blob:
// URL names the Blob until revoked; a Worker reads its script from it.
function installBlobURLs(window) {
  const blobs = new Map();
  let next = 1;
  window.URL.createObjectURL = function createObjectURL(blob) {
    if (!(blob instanceof window.Blob)) throw new window.TypeError("Failed to execute 'createObjectURL' on 'URL': Overload resolution failed.");
    const url = `blob:${window.location.origin === 'null' ? 'null' : window.location.origin}/pywebgl-${next++}`;
    blobs.set(url, blob);
    return url;
  };
  window.URL.revokeObjectURL = function revokeObjectURL(url) { blobs.delete(String(url)); };
  return (href) => new Promise((resolve, reject) => {
    const blob = blobs.get(href);
    if (!blob) {
      reject(new Error('no such blob URL'));
      return;
    }
    const reader = new window.FileReader();
    reader.onload = () => resolve(String(reader.result));
    reader.onerror = () => reject(reader.error || new Error('FileReader failed'));
    reader.readAsText(blob);
  });
}

function installWorkers(window) {
  const live = new Set();
  const script = installBlobURLs(window);
  window.Worker = defineWorker({
    EventTarget: window.EventTarget,
    messageEvent: (data) => new window.MessageEvent('message', { data }),
    errorEvent: (error) => new window.ErrorEvent('error', { message: String(error && error.message), error }),
    securityError: (message) => new window.DOMException(message, 'SecurityError'),
    script,
    baseURL: () => window.document.baseURI,
  }, live);
  const close = window.close;
  window.close = function closeWindow(...args) {
    for (const worker of [...live]) worker.terminate();
    return close.apply(this, args);
  };
}

module.exports = { installWorkers, defineWorker };
