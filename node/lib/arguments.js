'use strict'
// Argument conversions of generated methods (the context's in context.js, the extensions' in
// extensions.js): `conversion(type, a, what)` is the JavaScript expression converting argument
// `a` of IDL type `type` to its wire text, using the helpers below; `lostValue(m)` is what
// method `m` returns on a lost context.

const C = require('./convert')
const { TABLE } = require('./idl')
const { classes, ID } = require('./objects')

function objArg (v, Cls, nullable, what) {
  if (v === null || v === undefined) {
    if (nullable) return 'null'
    throw new TypeError(`${what}: argument is not a ${Cls.name}`)
  }
  if (!(v instanceof Cls)) throw new TypeError(`${what}: argument is not a ${Cls.name}`)
  return v[ID]
}

function bufferArg (s, v, nullable, what) {
  if (v === null || v === undefined) {
    if (nullable) return 'null'
    throw new TypeError(`${what}: argument is not an ArrayBuffer or ArrayBufferView`)
  }
  const cls = C.bufferClass(v)
  if (cls === null) throw new TypeError(`${what}: argument is not an ArrayBuffer or ArrayBufferView`)
  const [bytes, kind] = C.bytesOf(v, cls)
  return s.bridge.blob(bytes, kind)
}

function viewArg (s, v, nullable, what) {
  if (v !== null && v !== undefined && !ArrayBuffer.isView(v)) {
    throw new TypeError(`${what}: argument is not an ArrayBufferView`)
  }
  return bufferArg(s, v, nullable, what)
}

function float32Arg (s, v, what) {
  const arr = C.list(v, Float32Array, C.floatElement, what)
  return s.bridge.blob(new Uint8Array(arr.buffer, arr.byteOffset, arr.byteLength), 8)
}

function int32Arg (s, v, what) {
  const arr = C.list(v, Int32Array, C.intElement, what)
  return s.bridge.blob(new Uint8Array(arr.buffer, arr.byteOffset, arr.byteLength), 6)
}

// sequence<GLenum> (drawBuffersWEBGL): any iterable, converted element-wise, as Uint32 bytes
function uint32SeqArg (s, v, what) {
  if (v === null || (typeof v !== 'object' && typeof v !== 'function') ||
      typeof v[Symbol.iterator] !== 'function') {
    throw new TypeError(`${what}: argument is not a sequence`)
  }
  const arr = Uint32Array.from(Array.from(v, C.ulong))
  return s.bridge.blob(new Uint8Array(arr.buffer), 7)
}

// The JavaScript expression converting argument `a` of type `ty` (inside a generated method)
function conversion (ty, a, what) {
  const idl = ty.idl
  if (idl === 'Float32List') return `float32Arg(s, ${a}, ${what})`
  if (idl === 'Int32List') return `int32Arg(s, ${a}, ${what})`
  const nullable = !!ty.nullable
  if (ty.name === 'sequence' && ty.of[0].name === 'unsigned long') return `uint32SeqArg(s, ${a}, ${what})`
  switch (ty.name) {
    case 'unsigned long': return `C.ulong(${a})`
    case 'unsigned long long': return `C.ulonglong(${a})`
    case 'long': return `C.long(${a})`
    case 'long long': return `C.longlong(${a})`
    case 'unrestricted float': return `C.float(${a})`
    case 'boolean': return `(${a} ? 'true' : 'false')`
    case 'DOMString': return `JSON.stringify(C.domString(${a}))`
    case 'AllowSharedBufferSource': return `bufferArg(s, ${a}, ${nullable}, ${what})`
    case 'ArrayBufferView': return `viewArg(s, ${a}, ${nullable}, ${what})`
  }
  if (classes[ty.name]) return `objArg(${a}, classes.${ty.name}, ${nullable}, ${what})`
  throw new Error(`no conversion for IDL type ${JSON.stringify(ty)}`)
}

// What a method returns on a lost context (WebGL 1.0 section 5.15.2 and the
// [WebGLHandlesContextLoss] methods)
function lostValue (m) {
  switch (m.name) {
    case 'getAttribLocation': return -1
    case 'checkFramebufferStatus': return TABLE.constants.FRAMEBUFFER_UNSUPPORTED
  }
  const r = m.returns
  if (r.name === 'undefined') return undefined
  if (r.nullable || r.name === 'any' || r.name === 'object') return null
  switch (r.name) {
    case 'boolean': return false
    case 'unsigned long': case 'long': case 'long long': return 0
  }
  return null
}

module.exports = { objArg, bufferArg, viewArg, float32Arg, int32Arg, uint32SeqArg, conversion, lostValue }
