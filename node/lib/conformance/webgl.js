'use strict';
// Where the conformance window gets its WebGL contexts and image decoding: the pywebgl Node
// package (node/index.js, headless-gl's createContext backed by the Python bridge), through the
// page runtime's adapter (node/lib/page/gl-adapter.js), which also carries its workarounds for
// the package as merged (typed-array arguments copied at the call; GC releases sent in their
// own batch so no reply is lost). Loaded lazily, so the 2D shim and the page loader work (and
// are testable) without the package.

const path = require('path');
const { GLAdapter } = require('../page/gl-adapter.js');

const WEBGL_CLASSES = ['WebGLRenderingContext', 'WebGL2RenderingContext', 'WebGLBuffer', 'WebGLFramebuffer',
  'WebGLProgram', 'WebGLRenderbuffer', 'WebGLShader', 'WebGLTexture', 'WebGLUniformLocation',
  'WebGLActiveInfo', 'WebGLShaderPrecisionFormat', 'WebGLObject', 'WebGLContextEvent'];

let loaded;
const ADAPTER = Symbol('pywebgl.conformance.adapter');

function bridgePackage() {
  if (loaded === undefined) {
    try {
      loaded = require(path.join(__dirname, '..', '..', 'index.js'));
    } catch (error) {
      if (error.code !== 'MODULE_NOT_FOUND' || !String(error.message).includes('index.js')) throw error;
      loaded = null;
    }
  }
  return loaded;
}

// A WebGL context for `canvas` or null (as getContext returns null when WebGL is unavailable);
// `reasons` collects why, for the page's result line.
function createWebGL(canvas, attrs, reasons) {
  const adapter = new GLAdapter((reason) => reasons.push(`WebGL unavailable: ${reason}`));
  const gl = adapter.createContext(canvas, canvas.width, canvas.height, attrs || {});
  if (!gl) {
    if (bridgePackage()) reasons.push('WebGL unavailable: createContext returned null');
    return null;
  }
  // WebIDL operations are enumerable (`for (name in gl)` sees them: conformance/more's
  // wrapGLContext copies the context that way); the adapter's own wrappers are not.
  for (const name of Object.getOwnPropertyNames(gl)) {
    const property = Object.getOwnPropertyDescriptor(gl, name);
    if (typeof property.value === 'function' && !property.enumerable && property.configurable) {
      Object.defineProperty(gl, name, { ...property, enumerable: true });
    }
  }
  gl[ADAPTER] = adapter;
  return gl;
}

// The adapter that made a context: resizes go through it (its size rules)
function resizeWebGL(gl, width, height) {
  (gl[ADAPTER] || new GLAdapter(() => {})).resize(gl, width, height);
}

// Decoded RGBA pixels of an image file's bytes (Pillow, through the package).
// `size` ({width, height}) rasterizes an SVG at that size.
function decodeImage(bytes, size) {
  if (!bridgePackage()) throw new Error('image decoding needs the pywebgl Node package (node/index.js)');
  return new GLAdapter(() => {}).decodeImage(bytes, undefined, size);
}

// The WebGL interfaces the package provides, by name (a window's or a worker's globals:
// pages test `instanceof` and read constants off WebGLRenderingContext).
function webglClasses() {
  const pkg = bridgePackage();
  const classes = {};
  if (!pkg) return classes;
  for (const name of WEBGL_CLASSES) {
    if (pkg[name] !== undefined) classes[name] = pkg[name];
  }
  return classes;
}

module.exports = { createWebGL, resizeWebGL, decodeImage, bridgePackage, webglClasses };
