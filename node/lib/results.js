'use strict'
// Results from Python (pywebgl/bridge/dispatch.py Session.encode) as JavaScript values.

const { classes, TOKEN } = require('./objects')
const { realmArray, realmObject, realmTypedArray } = require('./realm')

const TYPED = {
  Float32Array, Float64Array, Int8Array, Uint8Array, Int16Array, Uint16Array, Int32Array, Uint32Array
}
const NON_FINITE = { NaN: NaN, Infinity: Infinity, '-Infinity': -Infinity }

function decodeResult (r, bridge, s) {
  if (r === null || typeof r !== 'object') return r
  if (Array.isArray(r)) return realmArray(s, r.map(v => decodeResult(v, bridge, s)))
  if (r.k !== undefined) return r // an extension's description (context.js buildExtension)
  if (r.o !== undefined) return bridge.object(r.o, r.c, s)
  if (r.ta !== undefined) {
    // in the page's realm: getParameter(BLEND_COLOR) is `instanceof Float32Array` there
    return realmTypedArray(s, r.ta, TYPED[r.ta], bridge.replyBlobs[r.b])
  }
  if (r.f !== undefined) return NON_FINITE[r.f]
  if (r.ai !== undefined) return new classes.WebGLActiveInfo(TOKEN, 0, null, r.ai)
  if (r.spf !== undefined) return new classes.WebGLShaderPrecisionFormat(TOKEN, 0, null, r.spf)
  if (r.px !== undefined) return r
  const out = {}
  for (const [k, v] of Object.entries(r)) out[k] = decodeResult(v, bridge, s)
  return realmObject(s, out)
}

module.exports = { decodeResult }
