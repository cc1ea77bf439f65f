'use strict';
// <canvas>: where canvases get their contexts (one module, so a 2D shim can be added here).
//  * getContext('webgl' | 'experimental-webgl', attrs) -> a pywebgl context (through the GL
//    adapter), created on the first call and returned by every later call whatever the
//    attributes (HTML: "return the same object"); gl.canvas === the canvas.  The attributes
//    the reference harness forced (preserveDrawingBuffer: true, antialias: false) override
//    the page's.
//  * once a canvas has a context of one kind, asking for another kind returns null (HTML).
//  * getContext('2d') (and anything else) returns null: no 2D canvas yet.
//  * setting width or height (the property or the attribute), even to the same value, resizes
//    the drawing buffer and resets it to transparent black (HTML "set bitmap dimensions" and
//    WebGL 1.0 section 2.2), through gl.resize(w, h).
//  * a canvas without width/height attributes is 300x150 (HTML), or the runtime's default size
//    (`pywebgl js --size WxH`).
//  * OffscreenCanvas (../conformance/offscreen-canvas.js, shared with the conformance window):
//    'webgl' through the adapter with the forced attributes, '2d' the conformance window's
//    software shim; never presented or captured (it is in no document).

const { defineOffscreenCanvas } = require('../conformance/offscreen-canvas.js');
const { ImageBitmap } = require('../image-bitmap.js');

const WEBGL_NAMES = new Set(['webgl', 'experimental-webgl']);

function installCanvas(window, runtime, adapter, options) {
  const proto = window.HTMLCanvasElement.prototype;
  const contexts = new WeakMap(); // canvas -> {kind, gl}
  const defaultSize = options.defaultSize || null; // {width, height}
  const forced = options.forcedAttributes || {};
  const setAttribute = window.Element.prototype.setAttribute;
  const removeAttribute = window.Element.prototype.removeAttribute;

  const sizeOf = (canvas, key, fallback) => {
    const attr = canvas.getAttribute(key);
    if (attr !== null) {
      // HTML: "rules for parsing non-negative integers"; an invalid value means the default
      const match = /^[\t\n\f\r ]*\+?(\d+)/.exec(attr);
      if (match) return Math.min(Number(match[1]), 0x7fffffff);
    }
    if (defaultSize) return defaultSize[key];
    return fallback;
  };

  function resized(canvas) {
    const entry = contexts.get(canvas);
    if (entry && entry.gl) adapter.resize(entry.gl, canvas.width, canvas.height);
  }

  Object.defineProperty(proto, 'width', {
    configurable: true,
    enumerable: true,
    get() { return sizeOf(this, 'width', 300); },
    set(value) { setAttribute.call(this, 'width', String(toUnsignedLong(value))); resized(this); },
  });
  Object.defineProperty(proto, 'height', {
    configurable: true,
    enumerable: true,
    get() { return sizeOf(this, 'height', 150); },
    set(value) { setAttribute.call(this, 'height', String(toUnsignedLong(value))); resized(this); },
  });
  proto.setAttribute = function (name, value) {
    setAttribute.call(this, name, value);
    const key = String(name).toLowerCase();
    if (key === 'width' || key === 'height') resized(this);
  };
  proto.removeAttribute = function (name) {
    removeAttribute.call(this, name);
    const key = String(name).toLowerCase();
    if (key === 'width' || key === 'height') resized(this);
  };

  proto.getContext = function getContext(kind, attributes) {
    if (arguments.length < 1) {
      throw new window.TypeError("Failed to execute 'getContext' on 'HTMLCanvasElement': 1 argument required, but only 0 present.");
    }
    const name = String(kind);
    const entry = contexts.get(this);
    if (entry) return entry.kind === name || (WEBGL_NAMES.has(name) && WEBGL_NAMES.has(entry.kind)) ? entry.gl : null;
    if (!WEBGL_NAMES.has(name)) return null;
    const requested = attributes !== null && typeof attributes === 'object' ? { ...attributes } : {};
    const gl = adapter.createContext(this, this.width, this.height, { ...requested, ...forced });
    if (gl === null) return null; // creation failed: the adapter said why on stderr
    contexts.set(this, { kind: name, gl });
    runtime.contextCreated(this, gl);
    return gl;
  };

  proto.toDataURL = function toDataURL() {
    const entry = contexts.get(this);
    if (!entry) return 'data:,';
    return `data:image/png;base64,${adapter.encodePNG(entry.gl).toString('base64')}`;
  };

  // A WebGL canvas as a TexImageSource: its drawing buffer (top-down, straight alpha).
  adapter.attachPixelSource(proto, (canvas) => {
    const entry = contexts.get(canvas);
    return entry ? adapter.readDrawingBuffer(entry.gl, { defaultFramebuffer: true }) : null;
  });

  window.OffscreenCanvas = defineOffscreenCanvas(window, {
    create: (host, attrs) => adapter.createContext(host, host.width, host.height, { ...attrs, ...forced }),
    resize: (gl, width, height) => adapter.resize(gl, width, height),
  }, { report: (message) => runtime.report(message) });
  if (typeof window.ImageBitmap !== 'function') window.ImageBitmap = ImageBitmap;

  return { contextOf: (canvas) => (contexts.get(canvas) || {}).gl || null };
}

function toUnsignedLong(value) {
  const n = Number(value);
  if (!Number.isFinite(n)) return 0;
  return ((Math.trunc(n) % 2 ** 32) + 2 ** 32) % 2 ** 32;
}

module.exports = { WEBGL_NAMES, installCanvas };
