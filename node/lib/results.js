'use strict'
// Results from Python (pywebgl/bridge/dispatch.py Session.encode) as JavaScript values.

const { classes, TOKEN } = require('./objects')

const TYPED = {
  Float32Array, Float64Array, Int8Array, Uint8Array, Int16Array, Uint16Array, Int32Array, Uint32Array
}
const NON_FINITE = { NaN: NaN, Infinity: Infinity, '-Infinity': -Infinity }

// A typed-array result is made in the realm of the context's canvas when it has a window (a
// page's getParameter(BLEND_COLOR) must be `instanceof Float32Array` in the page's own
// scripts, whose Float32Array is the window's, not Node's); without a canvas, Node's.
function typedArray (name, bytes, s) {
  const canvas = s && s.canvas
  const win = canvas && canvas.ownerDocument && canvas.ownerDocument.defaultView
  const Ctor = win && typeof win[name] === 'function' && win[name] !== TYPED[name] ? win[name] : TYPED[name]
  const out = new Ctor(bytes.byteLength / TYPED[name].BYTES_PER_ELEMENT)
  new Uint8Array(out.buffer).set(bytes)
  return out
}

function decodeResult (r, bridge, s) {
  if (r === null || typeof r !== 'object') return r
  if (Array.isArray(r)) return r.map(v => decodeResult(v, bridge, s))
  if (r.k !== undefined) return r // an extension's description (context.js buildExtension)
  if (r.o !== undefined) return bridge.object(r.o, r.c, s)
  if (r.ta !== undefined) {
    return typedArray(r.ta, bridge.replyBlobs[r.b], s)
  }
  if (r.f !== undefined) return NON_FINITE[r.f]
  if (r.ai !== undefined) return new classes.WebGLActiveInfo(TOKEN, 0, null, r.ai)
  if (r.spf !== undefined) return new classes.WebGLShaderPrecisionFormat(TOKEN, 0, null, r.spf)
  if (r.px !== undefined) return r
  const out = {}
  for (const [k, v] of Object.entries(r)) out[k] = decodeResult(v, bridge, s)
  return out
}

module.exports = { decodeResult }
