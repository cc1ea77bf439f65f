'use strict';
// Run one Khronos conformance page in a fresh jsdom window and collect what it reports.
//
// js-test-pre.js (and conformance/more/unit.js) report every subtest to
// `window.parent.webglTestHarness.reportResults(url, success, msg, skipped)` and the end of the
// page to `notifyFinished(url)` (js-test-post.js, after "TEST COMPLETE"). The page is the top
// frame, so window.parent is the window itself: the harness object is installed there before
// any script runs, exactly the hooks the official runner (js/webgl-test-harness.js) uses.
// Timers are the real ones: the conformance pages poll and wait, so no fake clock here.

const fs = require('fs');
const path = require('path');
const { pathToFileURL, fileURLToPath } = require('url');
const { JSDOM, ResourceLoader, VirtualConsole } = require('jsdom');
const { readLocal } = require('../page/resources.js');
const { blobBytes, installBlobReading, makeFetch } = require('../fetch.js');
const { installCreateImageBitmap } = require('../create-image-bitmap.js');
const { installImageDecode } = require('../image-element-decode.js');
const { installImageDecoder } = require('../image-decoder.js');
const { decodeImage } = require('./webgl.js');
const { installCanvas } = require('./canvas.js');
const { installImages } = require('./images.js');
const { installVideo } = require('./video.js');
const { installWorkers } = require('./worker.js');
const { installCompositing } = require('./compositing.js');
const { webglClasses } = require('./webgl.js');

// window.postMessage to itself with `event.source === window` (jsdom leaves source null):
// webgl-test-utils.js's setZeroTimeout, which most async pages step with, checks it.
function installPostMessage(window) {
  window.postMessage = function postMessage(data) {
    setTimeout(() => {
      const event = new window.MessageEvent('message', { data, origin: window.location.origin,
        source: window });
      window.dispatchEvent(event);
    }, 0);
  };
}

// The deqp pages load their modules with Closure's debug loader, which document.write()s one
// <script> per dependency and expects them to run before the next parser-inserted script;
// jsdom runs written scripts later. Closure's own hook, CLOSURE_IMPORT_SCRIPT(src, sourceText),
// loads each one synchronously instead (a local file, evaluated with its URL for stack traces).
function installClosureLoader(window, log) {
  window.CLOSURE_IMPORT_SCRIPT = (src, sourceText) => {
    let code = sourceText;
    let url = 'closure-inline';
    if (!code) {
      url = new URL(src, window.document.baseURI).href;
      try {
        code = fs.readFileSync(fileURLToPath(url), 'utf8');
      } catch (error) {
        log(`error: cannot load ${url}: ${error.code || error.message}`);
        return false;
      }
    }
    window.eval(`${code}\n//# sourceURL=${url}`);
    return true;
  };
}

// The WebGL interfaces as window globals (pages test `instanceof` and read constants off
// WebGLRenderingContext), when the pywebgl Node package provides them.
function installWebGLClasses(window) {
  Object.assign(window, webglClasses());
}

// Scripts, stylesheets and frames come from local files only; anything else fails clearly.
// An <iframe>'s window exists when its document is fetched and is parsed after: `onFrame`
// gets it then, so the child's scripts find the same globals the page has.
class LocalResourceLoader extends ResourceLoader {
  constructor(onFrame) {
    super();
    this.onFrame = onFrame;
  }

  fetch(url, options) {
    if (!url.startsWith('file:')) {
      return Promise.reject(new Error(`conformance runner: no network access (${url})`));
    }
    const element = options && options.element;
    if (element && (element.localName === 'iframe' || element.localName === 'frame') && element.contentWindow) {
      this.onFrame(element.contentWindow);
    }
    return super.fetch(url, options);
  }
}

// What every window of the page (the page and its frames) gets before its scripts run.
// `report(error)` records an exception a frame callback threw.
function installWindow(window, reasons, log, report) {
  installPostMessage(window);
  installClosureLoader(window, log);
  installWebGLClasses(window);
  const { webglContexts } = installCanvas(window, reasons);
  installCompositing(window, webglContexts, report);
  installImages(window);
  installVideo(window, log);
  installWorkers(window);
  installImageBitmaps(window, log);
}

// fetch() of file: and data: URLs, Blob reading, createImageBitmap, img.decode() and
// ImageDecoder; their promises settle in later tasks (the real event loop: these pages run on
// real timers).
function installImageBitmaps(window, log) {
  const queueTask = (what, fn) => setTimeout(fn, 0);
  installBlobReading(window);
  window.fetch = makeFetch(window, { read: (url) => readLocal(url, window.document.URL), queueTask,
    report: (message) => log(`error: ${message}`) });
  installCreateImageBitmap(window, { decode: decodeImage, queueTask,
    blobBytes: (blob) => blobBytes(window, blob) });
  installImageDecode(window, queueTask);
  installImageDecoder(window, { decode: decodeImage, queueTask });
}

// "file:line" of the first stack frame inside the suite, relative to `root`.
function errorLocation(error, root) {
  const stack = error && typeof error.stack === 'string' ? error.stack : '';
  for (const match of stack.matchAll(/(file:\/\/[^\s):]+):(\d+)(?::\d+)?/g)) {
    try {
      return `${path.relative(root, fileURLToPath(match[1]))}:${match[2]}`;
    } catch (ignored) {
      // not a file URL we can map
    }
  }
  return null;
}

function describeError(error, root) {
  const value = error && error.detail !== undefined ? error.detail : error;
  const text = value instanceof Object && 'message' in value
    ? `${value.name || 'Error'}: ${value.message}` : String(value);
  const where = errorLocation(value, root) || errorLocation(error, root);
  return (where ? `${where}: ${text}` : text).slice(0, 500);
}

// Load `page` (relative to `root`) and call `done(result)` once: when the page calls
// notifyFinished, or from `finish()` (the caller's timeout or the process exiting).
function runPage(root, page, done, { log = () => {}, progress = () => {} } = {}) {
  const result = { complete: false, pass: 0, fail: 0, skip: 0, error: null };
  const reasons = [];
  let finished = false;
  const finish = () => {
    if (finished) return;
    finished = true;
    if (!result.error && reasons.length) result.error = reasons[0];
    done(result);
  };

  const virtualConsole = new VirtualConsole();
  const report = (error) => {
    const text = describeError(error, root);
    log(`error: ${text}`);
    if (!result.error) result.error = text;
  };
  virtualConsole.on('jsdomError', report);
  for (const level of ['log', 'info', 'warn', 'error']) {
    virtualConsole.on(level, (...args) => log(`${level}: ${args.join(' ')}`));
  }

  // A rejected promise nobody handles (the page's async test steps) ends the page's progress
  // silently in jsdom: record it like an uncaught exception.
  process.on('unhandledRejection', (reason) => {
    const text = `unhandled rejection: ${describeError(reason, root)}`;
    log(`error: ${text}`);
    if (!result.error) result.error = text;
  });

  const file = path.join(root, page);
  let html;
  try {
    html = fs.readFileSync(file, 'utf8');
  } catch (error) {
    result.error = `cannot read ${page}: ${error.code || error.message}`;
    finish();
    return { finish };
  }
  const dom = new JSDOM(html, {
    url: `${pathToFileURL(file).href}?webglVersion=1&quiet=1`,
    runScripts: 'dangerously',
    resources: new LocalResourceLoader((frameWindow) => installWindow(frameWindow, reasons, log, report)),
    pretendToBeVisual: true,
    includeNodeLocations: true, // inline scripts' errors then carry the HTML file's line numbers
    virtualConsole,
    beforeParse(window) {
      window.webglTestHarness = {
        reportResults(url, success, msg, skipped) {
          if (skipped) result.skip += 1;
          else if (success) result.pass += 1;
          else result.fail += 1;
          progress(result);
        },
        notifyFinished() {
          result.complete = true;
          // Let js-test-post.js finish its own statement before the window goes away.
          setImmediate(finish);
        },
      };
      // HTML fires the window's load event once per document; jsdom fired it twice on some
      // pages here (body onload="runTest()" then ran the whole page twice, the second time
      // with shaders cached from the first run's context), so a second one is stopped.
      let loadSeen = false;
      window.addEventListener('load', (event) => {
        if (event.target !== window.document) return;
        if (loadSeen) event.stopImmediatePropagation();
        loadSeen = true;
      }, { capture: true });
      installWindow(window, reasons, log, report);
    },
  });
  return { finish, window: dom.window };
}

module.exports = { runPage, describeError };
