'use strict';
// <canvas> in the conformance window: getContext('2d') → the software 2D shim,
// getContext('webgl' | 'experimental-webgl') → a pywebgl context (the same object on each call;
// another context type on the same canvas → null, HTML "getContext"), width/height changes reset
// the 2D bitmap or resize the WebGL drawing buffer, and canvas[PIXELS]() hands either one's pixels
// to texImage2D / drawImage (all of it context-holder.js, shared with OffscreenCanvas, which
// is a window global here too, with transferControlToOffscreen).

const { CanvasRenderingContext2D, ImageData, PIXELS } = require('./canvas2d.js');
const { ContextHolder } = require('./context-holder.js');
const { installOffscreenCanvas } = require('./offscreen-canvas.js');
const { createWebGL, resizeWebGL } = require('./webgl.js');
const { encodeWithPython } = require('../page/gl-adapter.js');
const { encodePNG } = require('../page/png.js');

const HOLDER = Symbol('conformance.canvasContext');
const PLACEHOLDER = Symbol('conformance.placeholderFor');

function installCanvas(window, reasons) {
  const proto = window.HTMLCanvasElement.prototype;
  if (typeof window.ImageData !== 'function') window.ImageData = ImageData;
  window.CanvasRenderingContext2D = CanvasRenderingContext2D;

  // Every WebGL context the window made ({gl, host}): released when the window closes; the
  // ones an element shows are presented after each animation frame (compositing.js).
  const webgl = [];
  const backend = {
    create: (host, attrs) => createWebGL(host, attrs, reasons),
    resize: resizeWebGL,
  };
  const report = (message) => reasons.push(message);
  const holderOf = (canvas) => {
    if (!canvas[HOLDER]) Object.defineProperty(canvas, HOLDER, { value: new ContextHolder(canvas, backend, report) });
    return canvas[HOLDER];
  };
  const remember = (host, kind, context) => {
    if (kind === 'webgl') webgl.push({ gl: context, host });
  };

  proto.getContext = function getContext(type, attrs) {
    if (this[PLACEHOLDER]) {
      throw new window.DOMException("Failed to execute 'getContext' on 'HTMLCanvasElement': Cannot get context from a canvas that has transferred its control to offscreen.", 'InvalidStateError');
    }
    const kind = type === 'experimental-webgl' ? 'webgl' : String(type);
    const holder = holderOf(this);
    const had = holder.context;
    const context = holder.get(kind, attrs || {});
    if (context && !had) remember(this, kind, context);
    return context;
  };

  const OffscreenCanvas = installOffscreenCanvas(window, backend, { onContext: remember, report });
  const placeholders = new WeakMap(); // OffscreenCanvas -> the element it was transferred from

  // HTML transferControlToOffscreen(): an OffscreenCanvas of the canvas's size whose frames
  // the canvas shows (its WebGL context is presented after each animation frame, so a
  // preserveDrawingBuffer: false buffer is cleared); the canvas itself can no longer get a
  // context or be resized (InvalidStateError).
  proto.transferControlToOffscreen = function transferControlToOffscreen() {
    if (this[HOLDER] && this[HOLDER].context) {
      throw new window.DOMException("Failed to execute 'transferControlToOffscreen' on 'HTMLCanvasElement': Cannot transfer control from a canvas that has a rendering context.", 'InvalidStateError');
    }
    if (this[PLACEHOLDER]) {
      throw new window.DOMException("Failed to execute 'transferControlToOffscreen' on 'HTMLCanvasElement': Cannot transfer control from a canvas for more than one time.", 'InvalidStateError');
    }
    const offscreen = new OffscreenCanvas(this.width, this.height);
    Object.defineProperty(this, PLACEHOLDER, { value: offscreen });
    placeholders.set(offscreen, this);
    return offscreen;
  };

  // A window that goes away (an <iframe> navigated or removed) releases its WebGL contexts,
  // as a browser frees a discarded document's (conformance context-release-upon-reload).
  const close = window.close;
  window.close = function closeWindow(...args) {
    for (const { gl } of webgl.splice(0)) {
      try {
        if (typeof gl.destroy === 'function') gl.destroy();
      } catch (ignored) {
        // already lost or destroyed
      }
    }
    return close.apply(this, args);
  };

  // The contexts a document shows: an element's (compositing skips one not in the
  // document) and an OffscreenCanvas's whose placeholder is in the document.
  const shownContexts = () => webgl.filter(({ host }) => !(host instanceof OffscreenCanvas)
    || (placeholders.has(host) && placeholders.get(host).isConnected)).map(({ gl }) => gl);

  for (const name of ['width', 'height']) {
    const original = Object.getOwnPropertyDescriptor(proto, name);
    Object.defineProperty(proto, name, {
      configurable: true,
      enumerable: original.enumerable,
      get() { return original.get.call(this); },
      set(value) {
        if (this[PLACEHOLDER]) {
          throw new window.DOMException(`Failed to set the '${name}' property on 'HTMLCanvasElement': Cannot resize canvas after call to transferControlToOffscreen().`, 'InvalidStateError');
        }
        original.set.call(this, value);
        if (this[HOLDER]) this[HOLDER].resized();
      },
    });
  }

  // jsdom has no layout: a canvas's client size is its CSS width/height in px when set, else
  // its bitmap size (a replaced element without borders or padding), so pages that resize a
  // canvas through its style and wait for the layout see it happen.
  for (const [name, css] of [['clientWidth', 'width'], ['clientHeight', 'height']]) {
    Object.defineProperty(proto, name, {
      configurable: true,
      get() {
        const px = /^\s*([\d.]+)px\s*$/.exec(this.style[css] || '');
        return px ? Math.round(Number(px[1])) : this[css];
      },
    });
  }

  // PNG only (HTML: an unsupported type falls back to PNG).
  // HTML toDataURL(type, quality): PNG unless another supported type (JPEG, by Pillow) is
  // asked for; an unsupported type gives PNG, which pages detect (premultiplyalpha-test).
  proto.toDataURL = function toDataURL(type, quality) {
    const { width, height, data } = this[PIXELS]();
    if (!width || !height) return 'data:,';
    if (String(type).toLowerCase() === 'image/jpeg') {
      const jpeg = encodeWithPython('image/jpeg', width, height, data, quality);
      if (jpeg) return `data:image/jpeg;base64,${jpeg.toString('base64')}`;
    }
    return `data:image/png;base64,${encodePNG(width, height, data).toString('base64')}`;
  };

  // A placeholder shows its OffscreenCanvas's drawing buffer.
  proto[PIXELS] = function canvasPixels() {
    if (this[PLACEHOLDER]) return this[PLACEHOLDER][PIXELS]();
    return holderOf(this).pixels();
  };
  return { webglContexts: shownContexts };
}

module.exports = { installCanvas };
