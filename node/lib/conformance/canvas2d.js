'use strict';
// A small software CanvasRenderingContext2D: what the conformance pages draw with on a 2D canvas
// (fillStyle + fillRect/clearRect, getImageData/putImageData/createImageData, drawImage from
// images, canvases and ImageData with nearest-neighbour scaling, globalAlpha, 'source-over' and
// 'copy' compositing, save/restore, translate/scale). The backing store is RGBA8 with straight
// alpha, top-down, so getImageData returns it as is (HTML canvas: getImageData is unpremultiplied).
// Text (font, textAlign, textBaseline, fillText, strokeText, measureText) is canvas2d-text.js,
// rectangle paths (beginPath, rect, fill, stroke, strokeRect) canvas2d-path.js. Lines, arcs,
// gradients and rotation are not implemented; calling them throws a clear error.

const { parseColor } = require('./css-color.js');
const { installText, textState } = require('./canvas2d-text.js');
const { deviceBounds, installPaths } = require('./canvas2d-path.js');

// The pixel hook shared with the WebGL bridge: source[PIXELS]() → {width, height, data} with
// data an RGBA Uint8Array/Uint8ClampedArray, top-down rows, straight alpha.
const PIXELS = Symbol.for('pywebgl.pixels');

const { bitmapState } = require('../image-bitmap.js');
const { unpremultiply } = require('../alpha.js');

class ImageData {
  constructor(dataOrWidth, widthOrHeight, height) {
    if (typeof dataOrWidth === 'number') {
      const width = dataOrWidth >>> 0;
      const rows = widthOrHeight >>> 0;
      if (width === 0 || rows === 0) throw new RangeError('ImageData: width and height must be > 0');
      this.width = width;
      this.height = rows;
      this.data = new Uint8ClampedArray(width * rows * 4);
    } else {
      const data = dataOrWidth;
      const width = widthOrHeight >>> 0;
      // the page's Uint8ClampedArray is its window's, not this module's: compare by class name
      if (Object.prototype.toString.call(data) !== '[object Uint8ClampedArray]') {
        throw new TypeError('ImageData: data must be a Uint8ClampedArray');
      }
      if (width === 0 || data.length % (4 * width) !== 0) throw new RangeError('ImageData: bad width');
      this.width = width;
      this.height = height === undefined ? data.length / (4 * width) : height >>> 0;
      this.data = data;
    }
  }
}

// Pixels of any drawImage / texImage2D source, or null if it has none (an image not loaded).
// An ImageBitmap's are straight alpha here whatever it holds (this canvas stores straight
// alpha); a closed one cannot be drawn (HTML drawImage: InvalidStateError).
function sourcePixels(source) {
  const bitmap = bitmapState(source);
  if (bitmap) {
    if (bitmap.closed) {
      throw new DOMException("Failed to execute 'drawImage' on 'CanvasRenderingContext2D': The image source is detached.", 'InvalidStateError');
    }
    const { width, height, data } = bitmap.pixels;
    return bitmap.premultiplied ? { width, height, data: unpremultiply(Uint8ClampedArray.from(data)) } : bitmap.pixels;
  }
  if (source && typeof source[PIXELS] === 'function') return source[PIXELS]();
  if (source && source.data && Number.isInteger(source.width) && Number.isInteger(source.height)) {
    return source;
  }
  return null;
}

class CanvasRenderingContext2D {
  constructor(canvas) {
    this.canvas = canvas;
    this._width = 0;
    this._height = 0;
    this._pixels = new Uint8ClampedArray(0);
    this._state = defaultState();
    this._stack = [];
    this._sync();
  }

  // Setting canvas.width/height resets the bitmap and the state (HTML canvas, "width").
  _reset() {
    this._width = this.canvas.width >>> 0;
    this._height = this.canvas.height >>> 0;
    this._pixels = new Uint8ClampedArray(this._width * this._height * 4);
    this._state = defaultState();
    this._stack = [];
    this._path = [];
  }

  _sync() {
    if (this._width !== this.canvas.width >>> 0 || this._height !== this.canvas.height >>> 0) {
      this._reset();
    }
  }

  get fillStyle() { return this._state.fillStyleText; }
  set fillStyle(value) {
    const color = parseColor(String(value));
    if (color) {
      this._state.fillStyle = color;
      this._state.fillStyleText = String(value);
    }
  }
  get strokeStyle() { return this._state.strokeStyleText; }
  set strokeStyle(value) {
    const color = parseColor(String(value));
    if (color) {
      this._state.strokeStyle = color;
      this._state.strokeStyleText = String(value);
    }
  }
  get lineWidth() { return this._state.lineWidth; }
  set lineWidth(value) {
    const width = Number(value);
    if (Number.isFinite(width) && width > 0) this._state.lineWidth = width; // HTML: others ignored
  }
  get globalAlpha() { return this._state.globalAlpha; }
  set globalAlpha(value) {
    const alpha = Number(value);
    if (Number.isFinite(alpha) && alpha >= 0 && alpha <= 1) this._state.globalAlpha = alpha;
  }
  get globalCompositeOperation() { return this._state.composite; }
  set globalCompositeOperation(value) {
    if (value === 'source-over' || value === 'copy') this._state.composite = value;
  }
  get imageSmoothingEnabled() { return this._state.smoothing; }
  set imageSmoothingEnabled(value) { this._state.smoothing = Boolean(value); }

  save() {
    this._stack.push({ ...this._state, transform: this._state.transform.slice() });
  }
  restore() {
    if (this._stack.length) this._state = this._stack.pop();
  }
  translate(x, y) {
    const t = this._state.transform;
    t[2] += t[0] * x;
    t[3] += t[1] * y;
  }
  scale(x, y) {
    const t = this._state.transform;
    t[0] *= x;
    t[1] *= y;
  }
  setTransform(a, b, c, d, e, f) {
    if (b !== 0 || c !== 0) throw new Error('canvas2d shim: rotation/skew transforms are not supported');
    this._state.transform = [a, d, e, f];
  }
  resetTransform() { this._state.transform = [1, 1, 0, 0]; }

  // A user-space rectangle → device pixel bounds [x0, y0, x1, y1] clipped to the canvas.
  _deviceRect(x, y, w, h) {
    return deviceBounds(this._state.transform, x, y, w, h, this._width, this._height);
  }

  fillRect(x, y, w, h) {
    this._sync();
    if (![x, y, w, h].every(Number.isFinite)) return;
    const [x0, y0, x1, y1] = this._deviceRect(x, y, w, h);
    const [r, g, b, a] = this._state.fillStyle;
    for (let row = y0; row < y1; row++) {
      for (let col = x0; col < x1; col++) {
        this._composite((row * this._width + col) * 4, r, g, b, a * 255);
      }
    }
  }

  clearRect(x, y, w, h) {
    this._sync();
    if (![x, y, w, h].every(Number.isFinite)) return;
    const [x0, y0, x1, y1] = this._deviceRect(x, y, w, h);
    for (let row = y0; row < y1; row++) {
      this._pixels.fill(0, (row * this._width + x0) * 4, (row * this._width + x1) * 4);
    }
  }

  // Straight-alpha source-over (or copy) of one source pixel with alpha `sa` in 0..255.
  _composite(offset, r, g, b, sa) {
    const p = this._pixels;
    const alpha = (sa / 255) * this._state.globalAlpha;
    if (this._state.composite === 'copy' || alpha >= 1 || p[offset + 3] === 0) {
      p[offset] = r;
      p[offset + 1] = g;
      p[offset + 2] = b;
      p[offset + 3] = alpha * 255;
      return;
    }
    const da = p[offset + 3] / 255;
    const outA = alpha + da * (1 - alpha);
    if (outA <= 0) {
      p.fill(0, offset, offset + 4);
      return;
    }
    for (let i = 0; i < 3; i++) {
      const s = [r, g, b][i];
      p[offset + i] = (s * alpha + p[offset + i] * da * (1 - alpha)) / outA;
    }
    p[offset + 3] = outA * 255;
  }

  createImageData(widthOrImageData, height) {
    if (widthOrImageData instanceof ImageData) {
      return new ImageData(widthOrImageData.width, widthOrImageData.height);
    }
    return new ImageData(Math.abs(widthOrImageData), Math.abs(height));
  }

  getImageData(x, y, w, h) {
    this._sync();
    if (!(w | 0) || !(h | 0)) throw new RangeError('getImageData: width and height must be non-zero');
    const image = new ImageData(Math.abs(w | 0), Math.abs(h | 0));
    copyRect(this._pixels, this._width, this._height, x | 0, y | 0, image.data, image.width,
      image.height, 0, 0, image.width, image.height);
    return image;
  }

  putImageData(image, dx, dy, dirtyX = 0, dirtyY = 0, dirtyW = image.width, dirtyH = image.height) {
    this._sync();
    copyRect(image.data, image.width, image.height, dirtyX | 0, dirtyY | 0, this._pixels,
      this._width, this._height, (dx | 0) + (dirtyX | 0), (dy | 0) + (dirtyY | 0),
      dirtyW | 0, dirtyH | 0);
  }

  drawImage(source, ...args) {
    this._sync();
    const pixels = sourcePixels(source);
    if (!pixels || !pixels.width || !pixels.height) return; // nothing loaded: draws nothing
    let sx = 0;
    let sy = 0;
    let sw = pixels.width;
    let sh = pixels.height;
    let dx;
    let dy;
    let dw = sw;
    let dh = sh;
    if (args.length === 2) [dx, dy] = args;
    else if (args.length === 4) [dx, dy, dw, dh] = args;
    else if (args.length === 8) [sx, sy, sw, sh, dx, dy, dw, dh] = args;
    else throw new TypeError(`drawImage: ${args.length + 1} arguments is not a valid overload`);
    if (!sw || !sh) return;
    const [x0, y0, x1, y1] = this._deviceRect(dx, dy, dw, dh);
    const [scaleX, scaleY, tx, ty] = this._state.transform;
    const data = pixels.data;
    for (let row = y0; row < y1; row++) {
      // Nearest sample: the source texel under this device pixel's centre.
      const v = ((row + 0.5 - ty) / scaleY - dy) / dh;
      const srcY = Math.floor(sy + v * sh);
      if (srcY < 0 || srcY >= pixels.height) continue;
      for (let col = x0; col < x1; col++) {
        const u = ((col + 0.5 - tx) / scaleX - dx) / dw;
        const srcX = Math.floor(sx + u * sw);
        if (srcX < 0 || srcX >= pixels.width) continue;
        const s = (srcY * pixels.width + srcX) * 4;
        this._composite((row * this._width + col) * 4, data[s], data[s + 1], data[s + 2], data[s + 3]);
      }
    }
  }

  // The pixel hook: this canvas as a TexImageSource / drawImage source.
  [PIXELS]() {
    this._sync();
    return { width: this._width, height: this._height, data: this._pixels };
  }
}

installText(CanvasRenderingContext2D);

installPaths(CanvasRenderingContext2D);

for (const name of ['moveTo', 'lineTo', 'arc', 'createLinearGradient', 'createRadialGradient',
  'createPattern', 'rotate', 'transform', 'clip']) {
  CanvasRenderingContext2D.prototype[name] = function unsupported() {
    throw new Error(`canvas2d shim: ${name}() is not implemented`);
  };
}

function defaultState() {
  return {
    fillStyle: [0, 0, 0, 1], fillStyleText: '#000000', strokeStyle: [0, 0, 0, 1],
    strokeStyleText: '#000000', lineWidth: 1, ...textState(), globalAlpha: 1,
    composite: 'source-over', smoothing: true, transform: [1, 1, 0, 0],
  };
}

// Copy a w×h rectangle between RGBA buffers, clipping both sides (outside pixels read as 0).
function copyRect(src, srcW, srcH, sx, sy, dst, dstW, dstH, dx, dy, w, h) {
  for (let row = 0; row < h; row++) {
    const fromY = sy + row;
    const toY = dy + row;
    if (toY < 0 || toY >= dstH) continue;
    for (let col = 0; col < w; col++) {
      const fromX = sx + col;
      const toX = dx + col;
      if (toX < 0 || toX >= dstW) continue;
      const d = (toY * dstW + toX) * 4;
      if (fromX < 0 || fromY < 0 || fromX >= srcW || fromY >= srcH) {
        dst.fill(0, d, d + 4);
      } else {
        const s = (fromY * srcW + fromX) * 4;
        dst[d] = src[s];
        dst[d + 1] = src[s + 1];
        dst[d + 2] = src[s + 2];
        dst[d + 3] = src[s + 3];
      }
    }
  }
}

module.exports = { CanvasRenderingContext2D, ImageData, PIXELS, sourcePixels };
