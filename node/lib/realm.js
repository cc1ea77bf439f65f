'use strict'
// Values handed to a page are made in the realm of the page's window (the window of the
// context's canvas, when it has one): a page's `x instanceof Float32Array`, `Array.isArray`
// is fine either way, but `x instanceof Array`, `Array.prototype` additions (conformance
// more/quickCheckAPI.js adds `has`) and `Object.getPrototypeOf(x) === Object.prototype` see
// the window's own intrinsics.  Without a window (headless-gl's use), Node's.

function windowOf (s) {
  const canvas = s && s.canvas
  const doc = canvas && canvas.ownerDocument
  const win = doc && doc.defaultView
  return win && typeof win.Array === 'function' && win.Array !== Array ? win : null
}

// an Array of the page's realm holding `items`
function realmArray (s, items) {
  const win = windowOf(s)
  if (!win) return items
  const out = new win.Array()
  for (const item of items) out.push(item)
  return out
}

// a plain object of the page's realm with the own enumerable properties of `obj`
function realmObject (s, obj) {
  const win = windowOf(s)
  return win ? win.Object.assign(new win.Object(), obj) : obj
}

// a typed array of class `name` of the page's realm holding a copy of `bytes`
function realmTypedArray (s, name, NodeClass, bytes) {
  const win = windowOf(s)
  const Ctor = win && typeof win[name] === 'function' ? win[name] : NodeClass
  const out = new Ctor(bytes.byteLength / NodeClass.BYTES_PER_ELEMENT)
  new Uint8Array(out.buffer).set(bytes)
  return out
}

module.exports = { realmArray, realmObject, realmTypedArray, windowOf }
