'use strict';
// <canvas> in the conformance window: getContext('2d') → the software 2D shim,
// getContext('webgl' | 'experimental-webgl') → a pywebgl context (the same object on each call;
// another context type on the same canvas → null, HTML "getContext"), width/height changes reset
// the 2D bitmap or resize the WebGL drawing buffer, and canvas[PIXELS]() hands either one's pixels
// to texImage2D / drawImage.

const { CanvasRenderingContext2D, ImageData, PIXELS } = require('./canvas2d.js');
const { createWebGL, resizeWebGL } = require('./webgl.js');
const { encodeWithPython } = require('../page/gl-adapter.js');
const { encodePNG } = require('../page/png.js');

const CONTEXT = Symbol('conformance.canvasContext');

function installCanvas(window, reasons) {
  const proto = window.HTMLCanvasElement.prototype;
  if (typeof window.ImageData !== 'function') window.ImageData = ImageData;
  window.CanvasRenderingContext2D = CanvasRenderingContext2D;

  proto.getContext = function getContext(type, attrs) {
    const current = this[CONTEXT];
    const kind = type === 'experimental-webgl' ? 'webgl' : String(type);
    if (current) return current.kind === kind ? current.context : null;
    let context = null;
    if (kind === '2d') context = new CanvasRenderingContext2D(this);
    else if (kind === 'webgl') context = createWebGL(this, attrs, reasons);
    if (context) this[CONTEXT] = { kind, context };
    if (context && kind === 'webgl') webglContexts.push(context);
    return context;
  };

  // A window that goes away (an <iframe> navigated or removed) releases its WebGL contexts,
  // as a browser frees a discarded document's (conformance context-release-upon-reload).
  const webglContexts = [];
  const close = window.close;
  window.close = function closeWindow(...args) {
    for (const gl of webglContexts.splice(0)) {
      try {
        if (typeof gl.destroy === 'function') gl.destroy();
      } catch (ignored) {
        // already lost or destroyed
      }
    }
    return close.apply(this, args);
  };

  for (const name of ['width', 'height']) {
    const original = Object.getOwnPropertyDescriptor(proto, name);
    Object.defineProperty(proto, name, {
      configurable: true,
      enumerable: original.enumerable,
      get() { return original.get.call(this); },
      set(value) {
        original.set.call(this, value);
        const current = this[CONTEXT];
        if (!current) return;
        if (current.kind === '2d') current.context._reset();
        else {
          // A size the bridge refuses (0x0) must not make the attribute setter throw (HTML
          // setters do not): the drawing buffer keeps its size and the page's result says why.
          try {
            resizeWebGL(current.context, this.width, this.height);
          } catch (error) {
            reasons.push(`canvas resize to ${this.width}x${this.height} failed: ${error.message}`);
          }
        }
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

  proto[PIXELS] = function canvasPixels() {
    const current = this[CONTEXT];
    if (!current) {
      return { width: this.width, height: this.height,
        data: new Uint8ClampedArray(this.width * this.height * 4) };
    }
    if (current.kind === '2d') return current.context[PIXELS]();
    return webglPixels(current.context);
  };
  return { webglContexts: () => webglContexts.slice() };
}

// The WebGL drawing buffer, top-down RGBA (readPixels is bottom-up), read with the default
// framebuffer bound and the caller's binding and pack alignment restored.
function webglPixels(gl) {
  if (typeof gl[PIXELS] === 'function') return gl[PIXELS]();
  const width = gl.drawingBufferWidth;
  const height = gl.drawingBufferHeight;
  const bound = gl.getParameter(gl.FRAMEBUFFER_BINDING);
  const alignment = gl.getParameter(gl.PACK_ALIGNMENT);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.pixelStorei(gl.PACK_ALIGNMENT, 1);
  const bottomUp = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
  gl.pixelStorei(gl.PACK_ALIGNMENT, alignment);
  gl.bindFramebuffer(gl.FRAMEBUFFER, bound);
  const data = new Uint8ClampedArray(bottomUp.length);
  const row = width * 4;
  for (let y = 0; y < height; y++) {
    data.set(bottomUp.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  }
  return { width, height, data };
}

module.exports = { installCanvas };
