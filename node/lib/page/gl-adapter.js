'use strict';
// Everything the page runtime needs from the Node package (node/index.js, headless-gl's API
// backed by the Python bridge), in one place:
//  * createContext(canvas, w, h, attrs): a WebGLRenderingContext whose gl.canvas is `canvas`;
//  * resize(gl, w, h): gl.resize (headless-gl's STACKGL_resize_drawingbuffer);
//  * readDrawingBuffer(gl): {width, height, data} of the default framebuffer, rows top-down;
//  * present(gl): the canvas composited at the end of a frame (Symbol.for('pywebgl.present'));
//  * attachPixelSource(proto, pixelsOf): makes elements TexImageSources for texImage2D;
//  * decodeImage(bytes, url, size): {width, height, data: RGBA top-down, straight alpha} by
//    Pillow (an SVG by pywebgl/bridge/svg.py, at `size` {width, height} when given);
//  * rasterizeText(request): a 2D canvas's text mask and metrics (pywebgl/pages/text.py).
//  * videoDecoder(): video files decoded by PyAV over the bridge, for <video> (./video.js).

const path = require('node:path');
const { spawnSync } = require('node:child_process');
const { encodePNG: pngBytes } = require('./png');

const PACKAGE_DIR = path.resolve(__dirname, '..', '..');
const REPO_ROOT = path.resolve(PACKAGE_DIR, '..');
const PIXELS = Symbol.for('pywebgl.pixels');
const PRESENT = Symbol.for('pywebgl.present');

let packageModule; // undefined: not loaded yet; null: not available

// A canvas 0 pixels wide or high still has a drawing buffer, 1 pixel in that dimension, as
// browsers make it (WebGL 1.0 section 2.2 lets the buffer differ from the requested size;
// conformance context/zero-sized-canvas.html expects 1).
const bufferSize = (n) => Math.max(1, Number(n) >>> 0);

function loadPackage() {
  if (packageModule === undefined) {
    try {
      packageModule = require(path.join(PACKAGE_DIR, 'index.js'));
    } catch (error) {
      if (error && error.code === 'MODULE_NOT_FOUND' && String(error.message).includes('index.js')) {
        packageModule = null;
      } else {
        throw error;
      }
    }
  }
  return packageModule;
}

class GLAdapter {
  constructor(report) {
    this.report = report;
  }

  createContext(canvas, width, height, attributes) {
    const createContext = loadPackage();
    if (typeof createContext !== 'function') {
      this.report('getContext: the pywebgl Node package (node/index.js) is not available');
      return null;
    }
    const gl = createContext(bufferSize(width), bufferSize(height), attributes, { canvas });
    if (!gl) return null; // createContext said why on stderr
    if (gl.canvas !== canvas) {
      Object.defineProperty(gl, 'canvas', { value: canvas, configurable: true, enumerable: true });
    }
    return gl;
  }

  resize(gl, width, height) {
    const [w, h] = [bufferSize(width), bufferSize(height)];
    if (typeof gl.resize === 'function') {
      gl.resize(w, h);
    } else {
      const ext = gl.getExtension('STACKGL_resize_drawingbuffer');
      if (ext) ext.resize(w, h);
    }
  }

  // The default framebuffer's pixels (FORMAT.md "readback": readPixels(0, 0, w, h, RGBA,
  // UNSIGNED_BYTE), rows flipped to top-down).  With `defaultFramebuffer`, whatever is bound
  // is set aside for the read (a canvas used as an image); without, it reads what is bound,
  // exactly as the reference harness did.
  readDrawingBuffer(gl, { defaultFramebuffer = true } = {}) {
    const width = gl.drawingBufferWidth;
    const height = gl.drawingBufferHeight;
    let bound = null;
    if (defaultFramebuffer) {
      bound = gl.getParameter(gl.FRAMEBUFFER_BINDING);
      if (bound) gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    }
    const bottomUp = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
    if (bound) gl.bindFramebuffer(gl.FRAMEBUFFER, bound);
    const data = new Uint8Array(bottomUp.length);
    const stride = width * 4;
    for (let y = 0; y < height; y++) {
      data.set(bottomUp.subarray((height - 1 - y) * stride, (height - y) * stride), y * stride);
    }
    return { width, height, data };
  }

  // The window composited the canvas (after a frame's callbacks; WebGL 1.0 section 2.2).
  present(gl) {
    const present = gl[PRESENT];
    if (typeof present === 'function') present.call(gl);
  }

  encodePNG(gl) {
    const { width, height, data } = this.readDrawingBuffer(gl);
    return pngBytes(width, height, data);
  }

  // node/index.js reads a TexImageSource's pixels from its Symbol.for('pywebgl.pixels')
  // method: {width, height, data: RGBA top-down, straight alpha}.  An element with nothing to
  // show (an image not loaded yet, or broken) gives 0x0 pixels, as its width and height are.
  attachPixelSource(proto, pixelsOf) {
    Object.defineProperty(proto, PIXELS, {
      configurable: true,
      writable: true,
      value: function pixels() {
        return pixelsOf(this) || { width: 0, height: 0, data: new Uint8Array(0) };
      },
    });
  }

  decodeImage(bytes, url, size) {
    const pkg = loadPackage();
    if (!pkg || typeof pkg.decodeImage !== 'function') return decodeWithPython(bytes, url);
    const pixels = pkg.decodeImage(bytes, size);
    if (bytes.length >= 4 && bytes.toString('latin1', 0, 4) === 'GIF8') clearTransparent(pixels.data);
    return pixels;
  }

  // {support, open, frame, close} of the package's video decoding (node/lib/videos.js); without
  // the package, support() says so and nothing opens.
  videoDecoder() {
    const pkg = loadPackage();
    if (!pkg || typeof pkg.openVideo !== 'function') {
      const reason = 'video decoding needs the pywebgl Node package (node/index.js)';
      return {
        support: () => ({ ok: false, reason }),
        open: () => { throw new Error(reason); },
        frame: () => null,
        close: () => {},
      };
    }
    return { support: pkg.videoSupport, open: pkg.openVideo, frame: pkg.videoFrame, close: pkg.closeVideo };
  }
}

// A browser's GIF decoder yields transparent pixels as (0, 0, 0, 0) where Pillow keeps the
// palette colour (the rule pywebgl.lessons.assets applies to the lessons' own GIFs).
function clearTransparent(data) {
  for (let i = 3; i < data.length; i += 4) {
    if (data[i] === 0) {
      data[i - 3] = 0;
      data[i - 2] = 0;
      data[i - 1] = 0;
    }
  }
}

// Decode image bytes with Pillow in a short-lived Python process (python3 -m
// pywebgl.pages.decode): stdin the file's bytes, stdout "W H\n" then W*H*4 RGBA bytes.
function decodeWithPython(bytes, url) {
  const python = process.env.PYWEBGL_PYTHON || 'python3';
  const env = { ...process.env, PYTHONPATH: [REPO_ROOT, process.env.PYTHONPATH].filter(Boolean).join(path.delimiter) };
  const result = spawnSync(python, ['-m', 'pywebgl.pages.decode', String(url)], {
    input: bytes, env, maxBuffer: 1 << 30, stdio: ['pipe', 'pipe', 'pipe'],
  });
  if (result.error) throw new Error(`cannot run ${python} to decode ${url}: ${result.error.message}`);
  if (result.status !== 0) {
    const message = String(result.stderr).trim().split('\n').pop() || `exit status ${result.status}`;
    throw new Error(`${url}: ${message}`);
  }
  const out = result.stdout;
  const newline = out.indexOf(10);
  const [width, height] = out.subarray(0, newline).toString('latin1').split(' ').map(Number);
  const data = new Uint8Array(out.buffer, out.byteOffset + newline + 1, width * height * 4);
  return { width, height, data };
}

// Encode RGBA pixels (top-down, straight alpha) as `type` (image/jpeg or image/png) with
// Pillow in a short-lived Python process (python3 -m pywebgl.pages.encode); null if it fails.
function encodeWithPython(type, width, height, data, quality) {
  const python = process.env.PYWEBGL_PYTHON || 'python3';
  const env = { ...process.env, PYTHONPATH: [REPO_ROOT, process.env.PYTHONPATH].filter(Boolean).join(path.delimiter) };
  const args = ['-m', 'pywebgl.pages.encode', type, String(width), String(height)];
  if (typeof quality === 'number' && quality >= 0 && quality <= 1) args.push(String(quality));
  const result = spawnSync(python, args, {
    input: Buffer.from(data.buffer, data.byteOffset, width * height * 4), env, maxBuffer: 1 << 30,
  });
  return result.status === 0 ? result.stdout : null;
}

// A 2D canvas's text, {text, font: {families, size, bold, italic}, stroke?}: {w, h, left, top,
// metrics, mask} (pywebgl/pages/text.py), over the package's bridge when there is one, else
// from a short-lived python3 -m pywebgl.pages.text.  Throws Error if neither can draw it.
function rasterizeText(request) {
  const pkg = loadPackage();
  if (pkg && typeof pkg.rasterizeText === 'function') return pkg.rasterizeText(request);
  const python = process.env.PYWEBGL_PYTHON || 'python3';
  const env = { ...process.env, PYTHONPATH: [REPO_ROOT, process.env.PYTHONPATH].filter(Boolean).join(path.delimiter) };
  const result = spawnSync(python, ['-m', 'pywebgl.pages.text'], {
    input: JSON.stringify(request), env, maxBuffer: 1 << 28, stdio: ['pipe', 'pipe', 'pipe'],
  });
  if (result.error) throw new Error(`cannot run ${python} to draw text: ${result.error.message}`);
  if (result.status !== 0) {
    throw new Error(String(result.stderr).trim().split('\n').pop() || `exit status ${result.status}`);
  }
  const out = result.stdout;
  const newline = out.indexOf(10);
  const header = JSON.parse(out.subarray(0, newline).toString('utf8'));
  return { ...header, mask: new Uint8Array(out.subarray(newline + 1, newline + 1 + header.w * header.h)) };
}

module.exports = {
  GLAdapter, PIXELS, REPO_ROOT, decodeWithPython, encodeWithPython, loadPackage, rasterizeText,
};
