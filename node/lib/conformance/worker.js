'use strict';
// Dedicated workers (`new Worker(url)`) for the conformance window, on Node's worker_threads:
// the script (a local file, resolved against the document) runs in a thread of its own whose
// global scope has `self`, `postMessage(data, transfer)`, `onmessage` / `addEventListener`,
// `importScripts(...)` and `close()`.  Messages go both ways by the structured clone
// worker_threads does (with transfer lists: a transferred ArrayBuffer is detached), and
// arrive as `message` events in a later task.  A worker's uncaught error is an `error` event
// on its Worker.  A window that goes away terminates its workers (HTML: a dedicated worker
// lives as long as its owner document).

const { Worker: ThreadWorker } = require('worker_threads');
const { fileURLToPath } = require('url');

// The worker's side: a WorkerGlobalScope on the thread's global, then the script.
const BOOT = `
const { parentPort, workerData } = require('worker_threads');
const fs = require('fs');
const vm = require('vm');
const { fileURLToPath } = require('url');
const scope = globalThis;
const listeners = [];
scope.self = scope;
scope.location = { href: workerData.url, toString() { return workerData.url; } };
scope.postMessage = (data, transfer) => parentPort.postMessage(data, transfer || []);
scope.close = () => { parentPort.close(); process.exit(0); };
scope.addEventListener = (type, fn) => { if (type === 'message') listeners.push(fn); };
scope.removeEventListener = (type, fn) => {
  const k = listeners.indexOf(fn);
  if (type === 'message' && k >= 0) listeners.splice(k, 1);
};
scope.onmessage = null;
scope.importScripts = (...urls) => {
  for (const url of urls) {
    const href = new URL(url, workerData.url).href;
    vm.runInThisContext(fs.readFileSync(fileURLToPath(href), 'utf8'), { filename: href });
  }
};
parentPort.on('message', (data) => {
  const event = { type: 'message', data, target: scope };
  if (typeof scope.onmessage === 'function') scope.onmessage(event);
  for (const fn of listeners.slice()) fn(event);
});
vm.runInThisContext(fs.readFileSync(fileURLToPath(workerData.url), 'utf8'), { filename: workerData.url });
`;

function installWorkers(window) {
  const live = new Set();

  class Worker extends window.EventTarget {
    constructor(url) {
      super();
      const href = new URL(String(url), window.document.baseURI).href;
      if (!href.startsWith('file:')) throw new window.DOMException(`Worker: only local scripts (${href})`, 'SecurityError');
      fileURLToPath(href); // throws for a malformed file URL
      this.onmessage = null;
      this.onerror = null;
      this.thread = new ThreadWorker(BOOT, { eval: true, workerData: { url: href } });
      live.add(this);
      this.thread.on('message', (data) => {
        const event = new window.MessageEvent('message', { data });
        if (typeof this.onmessage === 'function') this.onmessage.call(this, event);
        this.dispatchEvent(event);
      });
      this.thread.on('error', (error) => {
        const event = new window.ErrorEvent('error', { message: String(error && error.message), error });
        if (typeof this.onerror === 'function') this.onerror.call(this, event);
        this.dispatchEvent(event);
      });
      this.thread.on('exit', () => live.delete(this));
    }

    postMessage(data, transfer) {
      const list = Array.isArray(transfer) ? transfer : transfer && transfer.transfer ? transfer.transfer : [];
      this.thread.postMessage(data, list);
    }

    terminate() {
      live.delete(this);
      this.thread.terminate();
    }
  }

  window.Worker = Worker;
  const close = window.close;
  window.close = function closeWindow(...args) {
    for (const worker of [...live]) worker.terminate();
    return close.apply(this, args);
  };
}

module.exports = { installWorkers };
