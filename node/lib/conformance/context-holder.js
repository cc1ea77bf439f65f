'use strict';
// One canvas's rendering context, the part <canvas> (canvas.js, and the page runtime's
// page/canvas.js) and OffscreenCanvas (offscreen-canvas.js) share: HTML "context mode".
//  * get(kind, attrs): the first call makes the context ('2d' → the software 2D shim,
//    'webgl' → a pywebgl context through `webgl.create(host, attrs)`); later calls with the
//    same kind return the same object, with another kind null;
//  * resized(): the host's width/height changed: the 2D bitmap is reset, the WebGL drawing
//    buffer resized (even to the same size: HTML "set bitmap dimensions", WebGL 1.0 2.2);
//  * pixels(): what the canvas holds as {width, height, data: RGBA top-down, straight alpha},
//    the pixel hook of texImage2D and drawImage (Symbol.for('pywebgl.pixels'));
//  * transfer(): pixels(), then the bitmap reset (OffscreenCanvas transferToImageBitmap).

const { CanvasRenderingContext2D } = require('./canvas2d.js');

const PIXELS = Symbol.for('pywebgl.pixels');
const TRANSFER = Symbol.for('pywebgl.transfer');

class ContextHolder {
  // `webgl`: {create(host, attrs) → gl | null, resize(gl, width, height)}; `report(message)`
  // hears why a resize failed (an attribute setter never throws for it).
  constructor(host, webgl, report = () => {}) {
    this.host = host;
    this.webgl = webgl;
    this.report = report;
    this.kind = null;
    this.context = null;
  }

  get(kind, attrs) {
    if (this.context) return this.kind === kind ? this.context : null;
    let context = null;
    if (kind === '2d') context = new CanvasRenderingContext2D(this.host);
    else if (kind === 'webgl' && this.webgl) context = this.webgl.create(this.host, attrs);
    if (context) {
      this.kind = kind;
      this.context = context;
    }
    return context;
  }

  resized() {
    if (!this.context) return;
    if (this.kind === '2d') {
      this.context._reset();
      return;
    }
    // A size the bridge refuses must not make the attribute setter throw (HTML setters do
    // not): the drawing buffer keeps its size and the page's result says why.
    try {
      this.webgl.resize(this.context, this.host.width, this.host.height);
    } catch (error) {
      this.report(`canvas resize to ${this.host.width}x${this.host.height} failed: ${error.message}`);
    }
  }

  pixels() {
    if (!this.context) {
      const { width, height } = this.host;
      return { width, height, data: new Uint8ClampedArray(width * height * 4) };
    }
    if (this.kind === '2d') return this.context[PIXELS]();
    return webglPixels(this.context);
  }

  // The bitmap handed over and the canvas left with a new one: transparent black for 2D (the
  // context's state is kept: HTML resets only the bitmap), the WebGL drawing buffer cleared.
  transfer() {
    if (this.kind === '2d') {
      const { width, height, data } = this.context[PIXELS]();
      const copy = { width, height, data: new Uint8ClampedArray(data) };
      data.fill(0);
      return copy;
    }
    // the package's context reads and clears in one bridge call; another one is only read
    const gl = this.context;
    return typeof gl[TRANSFER] === 'function' ? gl[TRANSFER]() : webglPixels(gl);
  }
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

module.exports = { ContextHolder, webglPixels, PIXELS };
