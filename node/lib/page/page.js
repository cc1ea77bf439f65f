'use strict';
// Load an HTML page in a jsdom window made deterministic as the reference harness made its
// pages (../shared/reference/FORMAT.md), then drive it:
//
//   const page = await openPage('lesson06/index.html');   // scripts, body.onload, loading
//   page.runAction({do: 'keydown', keyCode: 70});          // or page.step(16), page.capture()
//
// Loading: classic scripts (inline and src, local files only) run in document order; the
// window's load event runs body.onload (the lessons' onload tick).  Then the page's task queue
// is run to empty with the clock frozen: every image and XMLHttpRequest the page started has
// finished (with its load/error events) before the first action.  The same settling follows
// every action, so a resource the page asks for during a frame is there by the next one.

const path = require('node:path');
const { pathToFileURL } = require('node:url');
const { setImmediate: nextMacrotask } = require('node:timers/promises');
const jsdom = require('jsdom');

const { DEFAULT_EPOCH_MS, DEFAULT_SEED, FakeClock, installDeterminism } = require('./clock');
const { FrameScheduler } = require('./frames');
const { LocalResourceLoader } = require('./resources');
const { makeXMLHttpRequest } = require('./xhr');
const { blobBytes, installBlobReading, makeFetch } = require('../fetch');
const { readLocal } = require('./resources');
const { installCreateImageBitmap } = require('../create-image-bitmap');
const { installImageDecode } = require('../image-element-decode');
const { installImageDecoder } = require('../image-decoder');
const { installImages } = require('./images');
const { installVideo } = require('./video');
const { installCanvas } = require('./canvas');
const { GLAdapter } = require('./gl-adapter');
const { ActionError, keyEvent, mouseEvent, setControl } = require('./events');
const { parseAction } = require('./scenario');

// What the harness forced on every context (manifest determinism.context.forced_attributes).
const FORCED_ATTRIBUTES = Object.freeze({ preserveDrawingBuffer: true, antialias: false });

// Settling gives up after this many tasks: a page that keeps queueing work (an image whose
// onload sets another src, forever) would otherwise never let the scenario start.
const MAX_SETTLE_TASKS = 100000;

class PageError extends Error {}

class Page {
  constructor(options = {}) {
    this.clock = new FakeClock(options.epochMs ?? DEFAULT_EPOCH_MS);
    this.seed = options.seed ?? DEFAULT_SEED;
    this.forcedAttributes = options.forcedAttributes ?? FORCED_ATTRIBUTES;
    this.defaultSize = options.defaultSize ?? null;
    this.log = options.log ?? ((line) => process.stderr.write(`${line}\n`));
    this.errors = []; // page script errors and failed loads, as strings
    this.tasks = []; // [{what, run}]
    this.scheduler = new FrameScheduler(this.clock, (error) => this.scriptError(error));
    this.adapter = options.adapter ?? new GLAdapter((message) => this.report(message));
    this.contexts = []; // [{canvas, gl}] in creation order
    this.mouse = { buttons: 0 };
    this.window = null;
  }

  report(message) {
    this.errors.push(message);
    this.log(`page: ${message}`);
  }

  scriptError(error) {
    const text = error && error.stack ? String(error.stack).split('\n').slice(0, 3).join('\n  ') : String(error);
    this.report(`uncaught ${text}`);
  }

  guard(fn) {
    try {
      fn();
    } catch (error) {
      this.scriptError(error);
    }
  }

  queueResource(what, run) {
    this.tasks.push({ what, run });
  }

  contextCreated(canvas, gl) {
    this.contexts.push({ canvas, gl });
  }

  async load(file) {
    const absolute = path.resolve(file);
    const virtualConsole = new jsdom.VirtualConsole();
    for (const level of ['log', 'info', 'warn', 'error', 'debug']) {
      virtualConsole.on(level, (...args) => this.log(`console.${level}: ${args.map(String).join(' ')}`));
    }
    virtualConsole.on('jsdomError', (error) => {
      if (error && error.type === 'unhandled exception' && error.detail) this.scriptError(error.detail);
      else this.report(error && error.message ? error.message : String(error));
    });
    let loaded;
    const loadEvent = new Promise((resolve) => { loaded = resolve; });
    let dom;
    try {
      dom = await jsdom.JSDOM.fromFile(absolute, {
        url: pathToFileURL(absolute).href,
        runScripts: 'dangerously',
        resources: new LocalResourceLoader((message) => this.report(message)),
        virtualConsole,
        beforeParse: (window) => {
          this.install(window);
          window.addEventListener('load', () => loaded());
        },
      });
    } catch (error) {
      throw new PageError(`cannot load ${file}: ${error.code === 'ENOENT' ? 'no such file' : error.message}`);
    }
    this.dom = dom;
    await loadEvent; // all classic scripts have run and body.onload has returned
    await this.settle();
    return this;
  }

  install(window) {
    this.window = window;
    installDeterminism(window, this.clock, this.seed);
    this.scheduler.install(window);
    window.XMLHttpRequest = makeXMLHttpRequest(window, this);
    // fetch, createImageBitmap and img.decode() settle as tasks of the page's queue
    const queueTask = (what, run) => this.queueResource(what, run);
    installBlobReading(window);
    window.fetch = makeFetch(window, { read: (url) => readLocal(url, window.document.URL), queueTask,
      report: (message) => this.report(message) });
    window.alert = (message) => this.log(`alert: ${message}`);
    window.confirm = () => false;
    window.prompt = () => null;
    installImages(window, this, this.adapter);
    installVideo(window, this, this.adapter);
    installCanvas(window, this, this.adapter, {
      forcedAttributes: this.forcedAttributes,
      defaultSize: this.defaultSize,
    });
    installImageDecode(window, queueTask);
    installCreateImageBitmap(window, { decode: (bytes) => this.adapter.decodeImage(bytes, 'Blob'), queueTask,
      blobBytes: (blob) => blobBytes(window, blob) });
    installImageDecoder(window, { decode: (bytes) => this.adapter.decodeImage(bytes, 'ImageDecoder'), queueTask });
    // jsdom runs classic scripts only: say so rather than let a module page fail in silence
    window.document.addEventListener('DOMContentLoaded', () => {
      for (const script of window.document.querySelectorAll('script[type="module"], script[type="importmap"]')) {
        const what = script.src ? script.src : `inline ${script.type} script`;
        this.report(`not run: ${what} (the page runtime runs classic scripts only)`);
      }
    });
  }

  // Run queued tasks (finished loads) and zero-delay timers until there are none; the clock
  // does not move.  Page promise callbacks run in between (each macrotask ends with them).
  async settle() {
    let count = 0;
    for (;;) {
      await nextMacrotask();
      if (this.tasks.length > 0) {
        const task = this.tasks.shift();
        this.guard(task.run);
      } else if (this.scheduler.hasDueTimers()) {
        this.scheduler.runDueTimers();
      } else {
        await nextMacrotask();
        if (this.tasks.length === 0 && !this.scheduler.hasDueTimers()) return;
      }
      if (++count > MAX_SETTLE_TASKS) {
        throw new PageError(`the page is still loading after ${MAX_SETTLE_TASKS} tasks`);
      }
    }
  }

  // One frame (HTML "update the rendering"): timers and animation callbacks, then the paint,
  // which presents every WebGL canvas in the document (WebGL 1.0 section 2.2: without
  // preserveDrawingBuffer, which the harness forces on, the drawing buffer is then cleared).
  async step(dt) {
    this.scheduler.step(dt);
    for (const { canvas, gl } of this.contexts) {
      if (gl && canvas.isConnected !== false) this.guard(() => this.adapter.present(gl));
    }
    await this.settle();
  }

  get gl() {
    return this.contexts.length > 0 ? this.contexts[0].gl : null;
  }

  get canvas() {
    if (this.contexts.length > 0) return this.contexts[0].canvas;
    return this.window.document.querySelector('canvas');
  }

  // The drawing buffer of the page's (first) WebGL canvas, exactly as the reference harness
  // read it: readPixels(0, 0, w, h, RGBA, UNSIGNED_BYTE) of what is bound, rows top-down.
  capture() {
    const gl = this.gl;
    if (gl === null) throw new PageError('capture: the page has no WebGL context (no canvas.getContext("webgl") call)');
    return this.adapter.readDrawingBuffer(gl, { defaultFramebuffer: false });
  }

  // Apply one FORMAT.md action (already parsed, or raw).  Returns the capture for 'capture'.
  async runAction(raw) {
    const action = parseAction(raw, 'action'); // idempotent on a parsed action
    switch (action.do) {
      case 'frames':
        for (const dt of action.dts) await this.step(dt);
        return null;
      case 'capture':
        return this.capture();
      case 'set':
        setControl(this.window, action.id, action.prop, action.value);
        break;
      case 'keydown':
      case 'keyup':
        keyEvent(this.window, action.do, action.keyCode, action.key || '');
        break;
      case 'mouse':
        mouseEvent(this.window, this.canvas, this.mouse, action.type, action.x, action.y);
        break;
      default:
        throw new ActionError(`unknown action ${JSON.stringify(action.do)}`);
    }
    await this.settle();
    return null;
  }

  close() {
    for (const { gl } of this.contexts) {
      if (gl && typeof gl.destroy === 'function') {
        try { gl.destroy(); } catch { /* already gone */ }
      }
    }
    this.contexts = [];
    if (this.window) this.window.close();
  }
}

async function openPage(file, options = {}) {
  const page = new Page(options);
  return page.load(file);
}

module.exports = { FORCED_ATTRIBUTES, Page, PageError, openPage };
