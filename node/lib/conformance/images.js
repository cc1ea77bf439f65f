'use strict';
// <img> in the conformance window: jsdom fetches no images without the native `canvas` package,
// so setting `src` (or parsing <img src>) reads the local file (or a base64 data: URL, as
// canvas.toDataURL makes), decodes it (Pillow, through the
// pywebgl Node package) and then fires `load` as a task (or `error` for a missing/undecodable file),
// with naturalWidth/naturalHeight/width/height/complete set and the pixels behind img[PIXELS]
// (a broken image is complete with 0x0 pixels, as HTML has it).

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
  // An <img> with nothing decoded (no src, loading, broken) is still a TexImageSource:
  // texImage2D gets 0x0 pixels from it, as in the page runtime, never a TypeError
  // (conformance more/quickCheckAPI passes one and expects no exception; <video>: ./video.js).
  proto[PIXELS] = function imagePixels() { return this[DECODED] || noPixels(); };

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
    if (type === 'error') img[DECODED] = null; // broken: complete, with nothing to show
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
    } catch (decodeError) {
      fire('error');
      return;
    }
    fire('load');
  });
}

// A function reading the image's bytes (node-style callback), or null for a URL we cannot load.
function imageReader(url) {
  const data = /^data:[^,]*;base64,(.*)$/s.exec(url);
  if (data) {
    const bytes = Buffer.from(data[1], 'base64');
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
