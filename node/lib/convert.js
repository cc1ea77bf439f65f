'use strict'
// WebIDL conversions (WebIDL section 3.2), done in JavaScript before a call is queued so a
// TypeError is thrown synchronously by the call that caused it.  Each converter returns the
// argument's text on the wire (a JSON token) or, for bulk data, a blob index.

const TWO_63 = 2 ** 63
const TWO_64 = 2 ** 64

// ToNumber that throws TypeError for Symbol and BigInt, as WebIDL's numeric conversions do.
function toNumber (v) {
  if (typeof v === 'number') return v
  if (typeof v === 'bigint') throw new TypeError('Cannot convert a BigInt value to a number')
  return +v // Symbol throws TypeError here
}

// A number as a JSON token Python's json reads back exactly (NaN, Infinity, and -0.0 kept).
function num (n) {
  if (n === 0 && 1 / n < 0) return '-0.0'
  return '' + n
}

// unsigned long (GLenum, GLuint, GLbitfield): ToUint32
function ulong (v) { return (typeof v === 'number' ? v : toNumber(v)) >>> 0 }
// long (GLint, GLsizei): ToInt32
function long (v) { return (typeof v === 'number' ? v : toNumber(v)) | 0 }
// long long (GLintptr, GLsizeiptr): NaN/inf -> 0, truncate, wrap modulo 2^64 to signed
function longlong (v) {
  let n = toNumber(v)
  if (!Number.isFinite(n)) return 0
  n = Math.trunc(n)
  if (n >= -TWO_63 && n < TWO_63) return n === 0 ? 0 : n
  n = n % TWO_64
  if (n < 0) n += TWO_64
  return n >= TWO_63 ? n - TWO_64 : n
}
// unsigned long long (WEBGL_multi_draw's list offsets): NaN/inf -> 0, truncate, modulo 2^64
function ulonglong (v) {
  let n = toNumber(v)
  if (!Number.isFinite(n)) return 0
  n = Math.trunc(n) % TWO_64
  if (n < 0) n += TWO_64
  return n === 0 ? 0 : n
}
// unrestricted float (GLfloat, GLclampf)
function float (v) { return num(Math.fround(typeof v === 'number' ? v : toNumber(v))) }
// DOMString: ToString (Symbol throws TypeError)
function domString (v) {
  if (typeof v === 'string') return v
  if (typeof v === 'symbol') throw new TypeError('Cannot convert a Symbol value to a string')
  return `${v}`
}

const TYPED_KINDS = {
  ArrayBuffer: 0,
  SharedArrayBuffer: 0,
  Int8Array: 1,
  Uint8Array: 2,
  Uint8ClampedArray: 3,
  Int16Array: 4,
  Uint16Array: 5,
  Int32Array: 6,
  Uint32Array: 7,
  Float32Array: 8,
  Float64Array: 9,
  BigInt64Array: 10,
  BigUint64Array: 11,
  DataView: 12
}

const toStringTag = Object.prototype.toString

// The class name of an ArrayBuffer / ArrayBufferView, also for objects from another realm
// (a jsdom page's typed arrays), or null.
function bufferClass (v) {
  if (v === null || typeof v !== 'object') return null
  if (ArrayBuffer.isView(v)) {
    const tag = toStringTag.call(v).slice(8, -1)
    return tag in TYPED_KINDS ? tag : 'DataView'
  }
  const tag = toStringTag.call(v).slice(8, -1)
  return tag === 'ArrayBuffer' || tag === 'SharedArrayBuffer' ? tag : null
}

// The bytes of a BufferSource as a Uint8Array view (no copy) and its blob kind.
function bytesOf (v, cls) {
  if (cls === 'ArrayBuffer' || cls === 'SharedArrayBuffer') {
    return [new Uint8Array(v), 0]
  }
  return [new Uint8Array(v.buffer, v.byteOffset, v.byteLength), TYPED_KINDS[cls]]
}

// Float32List / Int32List: the typed array itself, or a sequence converted element-wise.
function list (v, Ctor, convertElement, what) {
  const cls = bufferClass(v)
  if (cls === Ctor.name) return v
  if (v === null || (typeof v !== 'object' && typeof v !== 'function')) {
    throw new TypeError(`${what}: not a ${Ctor.name} or a sequence`)
  }
  if (typeof v[Symbol.iterator] !== 'function') {
    throw new TypeError(`${what}: not a ${Ctor.name} or a sequence`)
  }
  const out = []
  for (const x of v) out.push(convertElement(x))
  return Ctor.from(out)
}

function floatElement (x) { return Math.fround(toNumber(x)) }
function intElement (x) { return toNumber(x) | 0 }

module.exports = {
  toNumber,
  num,
  ulong,
  long,
  longlong,
  ulonglong,
  float,
  domString,
  bufferClass,
  bytesOf,
  list,
  floatElement,
  intElement,
  TYPED_KINDS
}
