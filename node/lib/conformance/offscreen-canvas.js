'use strict';
// OffscreenCanvas (HTML "The OffscreenCanvas interface") for a window: a canvas without an
// element, an EventTarget (webglcontextlost/restored are fired at it).
//  * new OffscreenCanvas(width, height): [EnforceRange] unsigned long long sizes (TypeError
//    for NaN, infinities, negatives, too large);
//  * width/height: setting either resets the 2D bitmap or resizes the WebGL drawing buffer;
//  * getContext(id, options): id is an OffscreenRenderingContextId ("2d", "bitmaprenderer",
//    "webgl", "webgl2", "webgpu"; anything else is a TypeError, so "experimental-webgl" is
//    one); '2d' and 'webgl' give the same contexts <canvas> gets (context-holder.js; the
//    WebGL context's .canvas is this object), the other ids null; once a context exists,
//    another id gives null;
//  * transferToImageBitmap(): the bitmap as an ImageBitmap (node/lib/image-bitmap.js), and
//    a new cleared one for the canvas (the WebGL colour, depth and stencil buffers are reset
//    whatever preserveDrawingBuffer says); InvalidStateError without a context;
//  * convertToBlob({type, quality}): a Blob of the bitmap, image/png or image/jpeg (Pillow);
//    another type gives PNG (HTML "serialising bitmaps to a file");
//  * a TexImageSource and a drawImage source (Symbol.for('pywebgl.pixels')).

const { ContextHolder, PIXELS } = require('./context-holder.js');
const { makeImageBitmap, ImageBitmap } = require('../image-bitmap.js');
const { encodeWithPython } = require('../page/gl-adapter.js');
const { encodePNG } = require('../page/png.js');

const CONTEXT_IDS = new Set(['2d', 'bitmaprenderer', 'webgl', 'webgl2', 'webgpu']);
const SUPPORTED = new Set(['2d', 'webgl']);
const HOLDER = Symbol('pywebgl.offscreenCanvas');
const MAX_SAFE = Number.MAX_SAFE_INTEGER;

// `webgl`: {create(host, attrs), resize(gl, w, h)} as ContextHolder takes them; `onContext(
// canvas, kind, context)` hears each context made (the window releases its WebGL contexts).
function defineOffscreenCanvas(window, webgl, { onContext = () => {}, report = () => {} } = {}) {
  // WebIDL [EnforceRange] unsigned long long
  const enforceRange = (value, what) => {
    const n = Number(value);
    if (!Number.isFinite(n) || Math.trunc(n) < 0 || Math.trunc(n) > MAX_SAFE) {
      throw new window.TypeError(`${what}: Value ${String(value)} is outside the 'unsigned long long' value range.`);
    }
    return Math.trunc(n);
  };
  const holderOf = (canvas) => {
    const holder = canvas && canvas[HOLDER];
    if (!holder) throw new window.TypeError('Illegal invocation');
    return holder;
  };

  class OffscreenCanvas extends window.EventTarget {
    constructor(width, height) {
      super();
      if (arguments.length < 2) {
        throw new window.TypeError(`Failed to construct 'OffscreenCanvas': 2 arguments required, but only ${arguments.length} present.`);
      }
      const size = {
        width: enforceRange(width, "Failed to construct 'OffscreenCanvas'"),
        height: enforceRange(height, "Failed to construct 'OffscreenCanvas'"),
      };
      const holder = new ContextHolder(this, webgl, report);
      holder.size = size;
      Object.defineProperty(this, HOLDER, { value: holder });
    }

    get width() { return holderOf(this).size.width; }
    set width(value) {
      const holder = holderOf(this);
      holder.size.width = enforceRange(value, "Failed to set the 'width' property on 'OffscreenCanvas'");
      holder.resized();
    }
    get height() { return holderOf(this).size.height; }
    set height(value) {
      const holder = holderOf(this);
      holder.size.height = enforceRange(value, "Failed to set the 'height' property on 'OffscreenCanvas'");
      holder.resized();
    }

    getContext(contextId, options) {
      const holder = holderOf(this);
      if (arguments.length < 1) {
        throw new window.TypeError("Failed to execute 'getContext' on 'OffscreenCanvas': 1 argument required, but only 0 present.");
      }
      const id = String(contextId);
      if (!CONTEXT_IDS.has(id)) {
        throw new window.TypeError(`Failed to execute 'getContext' on 'OffscreenCanvas': The provided value '${id}' is not a valid enum value of type OffscreenRenderingContextId.`);
      }
      if (!SUPPORTED.has(id)) return null;
      const had = holder.context;
      const context = holder.get(id, options !== null && typeof options === 'object' ? options : {});
      if (context && !had) onContext(this, id, context);
      return context;
    }

    transferToImageBitmap() {
      const holder = holderOf(this);
      if (!holder.context) {
        throw new window.DOMException("Failed to execute 'transferToImageBitmap' on 'OffscreenCanvas': Cannot transfer an ImageBitmap from an OffscreenCanvas with no context", 'InvalidStateError');
      }
      return makeImageBitmap(holder.transfer(), { premultiplied: false });
    }

    convertToBlob(options) {
      const holder = holderOf(this);
      const { width, height } = holder.size;
      if (!width || !height) {
        return Promise.reject(new window.DOMException("Failed to execute 'convertToBlob' on 'OffscreenCanvas': The size of the OffscreenCanvas is zero.", 'IndexSizeError'));
      }
      const type = options && options.type !== undefined ? String(options.type).toLowerCase() : 'image/png';
      const quality = options && typeof options.quality === 'number' ? options.quality : undefined;
      try {
        const pixels = holder.pixels();
        let bytes = null;
        let mime = 'image/png';
        if (type === 'image/jpeg') {
          bytes = encodeWithPython('image/jpeg', pixels.width, pixels.height, pixels.data, quality);
          if (bytes) mime = 'image/jpeg';
        }
        if (!bytes) bytes = encodePNG(pixels.width, pixels.height, pixels.data);
        return Promise.resolve(new window.Blob([bytes], { type: mime }));
      } catch (error) {
        return Promise.reject(new window.DOMException(`convertToBlob: ${error.message}`, 'EncodingError'));
      }
    }

    [PIXELS]() { return holderOf(this).pixels(); }
  }
  Object.defineProperty(OffscreenCanvas.prototype, Symbol.toStringTag, { value: 'OffscreenCanvas', configurable: true });
  // the window the context's events are made in (node/lib/context.js)
  Object.defineProperty(OffscreenCanvas.prototype, Symbol.for('pywebgl.window'), { value: window });
  return OffscreenCanvas;
}

// OffscreenCanvas and ImageBitmap as window globals.
function installOffscreenCanvas(window, webgl, options) {
  const OffscreenCanvas = defineOffscreenCanvas(window, webgl, options);
  window.OffscreenCanvas = OffscreenCanvas;
  if (typeof window.ImageBitmap !== 'function') window.ImageBitmap = ImageBitmap;
  return OffscreenCanvas;
}

module.exports = { defineOffscreenCanvas, installOffscreenCanvas };
