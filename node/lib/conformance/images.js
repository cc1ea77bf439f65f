'use strict';
// <img> in the conformance window: jsdom fetches no images without the native `canvas` package,
// so setting `src` (or parsing <img src>) reads the local file (or a base64 data: URL, as
// canvas.toDataURL makes), decodes it (Pillow, through the
// pywebgl Node package) and then fires `load` as a task (or `error` for a missing/undecodable file),
// with naturalWidth/naturalHeight/width/height/complete set and the pixels behind img[PIXELS].

const fs = require('fs');
const { fileURLToPath } = require('url');
const { PIXELS } = require('./canvas2d.js');
const { decodeImage } = require('./webgl.js');

const DECODED = Symbol('conformance.decodedImage');
const noPixels = () => ({ width: 0, height: 0, data: new Uint8Array(0) });

function installImages(window) {
  const proto = window.HTMLImageElement.prototype;
  const src = Object.getOwnPropertyDescriptor(proto, 'src');
  Object.defineProperty(proto, 'src', {
    configurable: true,
    enumerable: src.enumerable,
    get() { return src.get.call(this); },
    set(value) {
      src.set.call(this, value);
      loadImage(window, this);
    },
  });
  const dimension = (name, natural) => {
    const attribute = Object.getOwnPropertyDescriptor(proto, name);
    Object.defineProperty(proto, name, {
      configurable: true,
      get() {
        if (this.hasAttribute(name)) return attribute.get.call(this);
        return this[DECODED] ? this[DECODED][natural] : 0;
      },
      set(value) { attribute.set.call(this, value); },
    });
  };
  dimension('width', 'width');
  dimension('height', 'height');
  Object.defineProperty(proto, 'naturalWidth', { configurable: true,
    get() { return this[DECODED] ? this[DECODED].width : 0; } });
  Object.defineProperty(proto, 'naturalHeight', { configurable: true,
    get() { return this[DECODED] ? this[DECODED].height : 0; } });
  Object.defineProperty(proto, 'complete', { configurable: true,
    get() { return !this.getAttribute('src') || this[DECODED] !== undefined; } });
  // An <img> with nothing decoded (no src, loading, broken) and a <video> (jsdom plays none)
  // are still TexImageSources: texImage2D gets 0x0 pixels from them, as in the page runtime,
  // never a TypeError (conformance more/quickCheckAPI passes both and expects no exception).
  proto[PIXELS] = function imagePixels() {
    const decoded = this[DECODED];
    if (decoded && decoded.svgBytes) return svgAtElementSize(this, decoded);
    return decoded || noPixels();
  };
  if (typeof window.HTMLVideoElement === 'function') {
    window.HTMLVideoElement.prototype[PIXELS] = noPixels;
  }

  window.document.addEventListener('DOMContentLoaded', () => {
    for (const img of window.document.querySelectorAll('img[src]')) {
      if (img[DECODED] === undefined) loadImage(window, img);
    }
  });
}

function loadImage(window, img) {
  const url = img.src;
  img[DECODED] = undefined;
  const fire = (type) => {
    if (img.src !== url) return; // superseded by a later src
    img.dispatchEvent(new window.Event(type));
  };
  const read = imageReader(url);
  if (!read) {
    setTimeout(() => fire('error'), 0);
    return;
  }
  read((error, bytes) => {
    if (img.src !== url) return;
    if (error) {
      fire('error');
      return;
    }
    try {
      const decoded = decodeImage(bytes);
      img[DECODED] = { width: decoded.width, height: decoded.height,
        data: new Uint8ClampedArray(decoded.data.buffer, decoded.data.byteOffset, decoded.data.length) };
      // An SVG is drawn at the element's size when it is used (it has no pixel grid).
      if (decoded.svg) img[DECODED].svgBytes = bytes;
    } catch (decodeError) {
      fire('error');
      return;
    }
    fire('load');
  });
}

// An SVG image as a TexImageSource is drawn at the element's width/height attributes (its
// layout size, as browsers rasterize SVG: conformance texture-upload-size), else at its
// natural size; one with no natural size (only a viewBox) is 0x0 until both are set. One
// raster per size is kept.
function svgAtElementSize(img, decoded) {
  const width = img.hasAttribute('width') ? img.width : decoded.width;
  const height = img.hasAttribute('height') ? img.height : decoded.height;
  if (!width || !height) return noPixels();
  if (width === decoded.width && height === decoded.height) return decoded;
  const key = `${width}x${height}`;
  if (!decoded.sized || decoded.sized.key !== key) {
    const raster = decodeImage(decoded.svgBytes, { width, height });
    decoded.sized = { key, width: raster.width, height: raster.height,
      data: new Uint8ClampedArray(raster.data.buffer, raster.data.byteOffset, raster.data.length) };
  }
  return decoded.sized;
}

// A function reading the image's bytes (node-style callback), or null for a URL we cannot load.
// data: URLs are base64 or percent-encoded text (RFC 2397).
function imageReader(url) {
  const data = /^data:([^,]*),(.*)$/s.exec(url);
  if (data) {
    const bytes = /;base64$/i.test(data[1]) ? Buffer.from(data[2], 'base64')
      : Buffer.from(decodeURIComponent(data[2]), 'utf8');
    return (callback) => setImmediate(() => callback(null, bytes));
  }
  if (!url.startsWith('file:')) return null;
  try {
    const file = fileURLToPath(url.split(/[?#]/)[0]);
    return (callback) => fs.readFile(file, callback);
  } catch (error) {
    return null;
  }
}

module.exports = { installImages };
