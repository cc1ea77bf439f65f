'use strict'
// WebGLRenderingContext: every IDL method generated from the table (conversions, then either
// queued as a void call or sent with the queue and answered), plus the few written by hand
// (overloads, readPixels, extensions, context loss).

const C = require('./convert')
const { TABLE, OVERLOADS } = require('./idl')
const { classes, TOKEN, ID } = require('./objects')
const { decodeResult } = require('./results')
const { realmArray, realmObject } = require('./realm')
const images = require('./images')
const extensions = require('./extensions')
const { objArg, bufferArg, viewArg, float32Arg, int32Arg, conversion, lostValue } = require('./arguments')

const STATE = Symbol('pywebgl.state')
const OP = { READ_CANVAS: -7, RESIZE: -3, DESTROY: -4, TASK_BOUNDARY: -10, PRESENT: -11, TRANSFER: -13, LOSS_PREVENTED: -14 }
const CONTEXT_LOST_WEBGL = TABLE.constants.CONTEXT_LOST_WEBGL
const MAX_BLOB = 2 ** 31 // no pywebgl buffer is larger: bigger data is OUT_OF_MEMORY
const STACKGL = ['STACKGL_destroy_context', 'STACKGL_resize_drawingbuffer']

class WebGLRenderingContext {
  constructor (token) {
    if (token !== TOKEN) throw new TypeError('Illegal constructor')
  }
}

// -- per-context state, kept behind a symbol ----------------------------------------------
class ContextState {
  constructor (bridge, id, width, height, attrs, extensions, canvas) {
    this.bridge = bridge
    this.id = id
    this.width = width
    this.height = height
    this.attrs = attrs
    this.extensionNames = extensions
    this.extensions = new Map()
    this.canvas = canvas || null
    this.lost = false
    this.lostErrorPending = false
    this.destroyed = false
  }

  // queue a void call (text is ",index,arg,...")
  queue (text) {
    const b = this.bridge
    if (b.currentContext !== this.id) b.select(this.id)
    b.queue(text)
  }

  // A restore restoreContext() requested (or a prevented watchdog loss) happens in a later
  // task (WebGL 1.0 section 5.15.3): Python runs it at the task boundary sent then, and the
  // reply's "rs" fires webglcontextrestored.
  scheduleRestore () {
    if (this.restoreScheduled) return
    this.restoreScheduled = true
    setTimeout(() => {
      this.restoreScheduled = false
      if (this.lost && !this.destroyed && !this.bridge.dead) this.call(`,${OP.TASK_BOUNDARY}`, null)
    }, 0)
  }

  // send the queue ending with this call; the decoded result
  call (text, lostValue) {
    const b = this.bridge
    if (b.currentContext !== this.id) b.select(this.id)
    b.text += text
    const reply = b.send(true)
    if (reply === null) return lostValue
    if (reply.l) for (const id of reply.l) markLost(b, id)
    if (reply.rs) for (const id of reply.rs) markRestored(b, id)
    if (reply.t) {
      const [kind, message] = reply.t
      throw kind === 'TypeError' ? new TypeError(message) : new Error(message)
    }
    return decodeResult(reply.r, b, this)
  }
}

function markLost (bridge, ctxId) {
  const ctx = bridge.contexts.get(ctxId)
  if (ctx) ctx._markLost('lost by pywebgl')
}

function markRestored (bridge, ctxId) {
  const ctx = bridge.contexts.get(ctxId)
  if (ctx) ctx._markRestored()
}

function state (self) {
  const s = self && self[STATE]
  if (!s) throw new TypeError('Illegal invocation')
  return s
}

const HELPERS = { C, objArg, bufferArg, viewArg, float32Arg, int32Arg, state, classes, TOKEN, ID }

const CREATES = new Set(['createBuffer', 'createFramebuffer', 'createProgram',
  'createRenderbuffer', 'createShader', 'createTexture'])

// Generate the method for a non-overloaded IDL operation.
function generate (m) {
  const n = m.args.length
  const params = m.args.map((_, k) => `a${k}`)
  const required = m.args.filter(a => !a.optional).length
  const what = JSON.stringify(`Failed to execute '${m.name}' on 'WebGLRenderingContext'`)
  const lines = [`const s = state(this)`]
  lines.push(`if (arguments.length < ${required}) throw new TypeError(${what} + ': ${required} argument(s) required, but only ' + arguments.length + ' present.')`)
  m.args.forEach((a, k) => lines.push(`const c${k} = ${conversion(a.type, `a${k}`, what)}`))
  const args = params.map((_, k) => ` + ',' + c${k}`).join('')
  const lost = lostValue(m)
  if (CREATES.has(m.name)) {
    const cls = m.returns.name
    // lost: a new object that Python never sees, so after a restore it is another
    // context's object (INVALID_OPERATION), and meanwhile is*() answers false (the current
    // suite's context-lost.html expects non-null objects; the IDL makes them non-nullable)
    // (a destroy()ed context, headless-gl's, answers null as before)
    lines.push(`if (s.lost) return s.destroyed ? null : new classes.${cls}(TOKEN, s.bridge.nextId++, this)`)
    lines.push('const id = s.bridge.nextId++')
    lines.push(`const obj = new classes.${cls}(TOKEN, id, this)`)
    lines.push('s.bridge.track(id, obj)')
    lines.push(`s.queue(',${m.index}'${args} + ',' + id)`)
    lines.push('return obj')
  } else if (m.returns.name === 'undefined') {
    lines.push('if (s.lost) return')
    lines.push(`s.queue(',${m.index}'${args})`)
  } else {
    lines.push(`if (s.lost) return ${JSON.stringify(lost)}`)
    lines.push(`return s.call(',${m.index}'${args}, ${JSON.stringify(lost)})`)
  }
  const body = lines.join('\n')
  const factory = new Function(...Object.keys(HELPERS), // eslint-disable-line no-new-func
    `return function ${m.name} (${params.join(', ')}) {\n${body}\n}`)
  const fn = factory(...Object.values(HELPERS))
  Object.defineProperty(fn, 'length', { value: n })
  return fn
}

const proto = WebGLRenderingContext.prototype
for (const [name, overloads] of OVERLOADS) {
  if (overloads.length === 1) proto[name] = generate(overloads[0])
}

// KHR_parallel_shader_compile: COMPLETION_STATUS_KHR is true on a lost context (so a page
// polling it never waits forever); every other lost answer is the generated one
const COMPLETION_STATUS_KHR = 0x91B1
for (const name of ['getShaderParameter', 'getProgramParameter']) {
  const generated = proto[name]
  proto[name] = {
    [name]: function (object, pname) {
      const r = generated.apply(this, arguments)
      if (r === null && state(this).lost && C.ulong(pname) === COMPLETION_STATUS_KHR) return true
      return r
    }
  }[name]
  Object.defineProperty(proto[name], 'length', { value: 2 })
}

// -- overloads and hand-written methods ----------------------------------------------------
function index (name, k) { return OVERLOADS.get(name)[k].index }
const BUFFER_DATA_SIZE = index('bufferData', 0)
const BUFFER_DATA = index('bufferData', 1)
const TEX_IMAGE_PIXELS = index('texImage2D', 0)
const TEX_IMAGE_SOURCE = index('texImage2D', 1)
const TEX_SUB_PIXELS = index('texSubImage2D', 0)
const TEX_SUB_SOURCE = index('texSubImage2D', 1)
const READ_PIXELS = index('readPixels', 0)
const GET_ERROR = index('getError', 0)
const GET_EXTENSION = index('getExtension', 0)
const FLUSH = index('flush', 0)
const FINISH = index('finish', 0)

function fail (name, msg) {
  return new TypeError(`Failed to execute '${name}' on 'WebGLRenderingContext': ${msg}`)
}

proto.bufferData = function bufferData (target, data, usage) {
  const s = state(this)
  if (arguments.length < 3) throw fail('bufferData', '3 arguments required')
  const t = C.ulong(target)
  let text
  const cls = (data === null || data === undefined) ? null : C.bufferClass(data)
  if (data === null || data === undefined) {
    text = `,${BUFFER_DATA},${t},null,`
  } else if (cls !== null) {
    const [bytes, kind] = C.bytesOf(data, cls)
    text = bytes.byteLength > MAX_BLOB
      ? `,${BUFFER_DATA_SIZE},${t},${bytes.byteLength},` // same outcome: OUT_OF_MEMORY
      : `,${BUFFER_DATA},${t},${s.bridge.blob(bytes, kind)},`
  } else {
    text = `,${BUFFER_DATA_SIZE},${t},${C.longlong(data)},`
  }
  const u = C.ulong(usage)
  if (s.lost) return
  s.queue(text + u)
  s.bridge.maybeSend()
}

proto.texImage2D = function texImage2D (target, level, internalformat, a3, a4, a5, a6, a7, a8) {
  const s = state(this)
  const n = arguments.length
  if (n === 6) {
    const t = C.ulong(target); const l = C.long(level); const f = C.long(internalformat)
    const fmt = C.ulong(a3); const ty = C.ulong(a4)
    if (s.lost) { // converted, then nothing (no pixels read, no blob sent)
      if (!images.isTexImageSource(a5)) throw images.notASource('texImage2D')
      return
    }
    const src = images.sourceArg(s, a5, 'texImage2D', this)
    s.queue(`,${TEX_IMAGE_SOURCE},${t},${l},${f},${fmt},${ty},${src}`)
  } else if (n >= 9) {
    const t = C.ulong(target); const l = C.long(level); const f = C.long(internalformat)
    const w = C.long(a3); const h = C.long(a4); const b = C.long(a5)
    const fmt = C.ulong(a6); const ty = C.ulong(a7)
    const px = viewArg(s, a8, true, 'texImage2D')
    if (s.lost) return
    s.queue(`,${TEX_IMAGE_PIXELS},${t},${l},${f},${w},${h},${b},${fmt},${ty},${px}`)
  } else {
    throw fail('texImage2D', `no overload takes ${n} arguments (6 or 9)`)
  }
  s.bridge.maybeSend()
}

proto.texSubImage2D = function texSubImage2D (target, level, x, y, a4, a5, a6, a7, a8) {
  const s = state(this)
  const n = arguments.length
  if (n === 7) {
    const t = C.ulong(target); const l = C.long(level); const xo = C.long(x); const yo = C.long(y)
    const fmt = C.ulong(a4); const ty = C.ulong(a5)
    if (s.lost) { // converted, then nothing (no pixels read, no blob sent)
      if (!images.isTexImageSource(a6)) throw images.notASource('texSubImage2D')
      return
    }
    const src = images.sourceArg(s, a6, 'texSubImage2D', this)
    s.queue(`,${TEX_SUB_SOURCE},${t},${l},${xo},${yo},${fmt},${ty},${src}`)
  } else if (n >= 9) {
    const t = C.ulong(target); const l = C.long(level); const xo = C.long(x); const yo = C.long(y)
    const w = C.long(a4); const h = C.long(a5); const fmt = C.ulong(a6); const ty = C.ulong(a7)
    const px = viewArg(s, a8, true, 'texSubImage2D')
    if (s.lost) return
    s.queue(`,${TEX_SUB_PIXELS},${t},${l},${xo},${yo},${w},${h},${fmt},${ty},${px}`)
  } else {
    throw fail('texSubImage2D', `no overload takes ${n} arguments (7 or 9)`)
  }
  s.bridge.maybeSend()
}

proto.readPixels = function readPixels (x, y, width, height, format, type, pixels) {
  const s = state(this)
  if (arguments.length < 7) throw fail('readPixels', '7 arguments required')
  const a = [C.long(x), C.long(y), C.long(width), C.long(height), C.ulong(format), C.ulong(type)]
  if (pixels !== null && pixels !== undefined && !ArrayBuffer.isView(pixels)) {
    throw fail('readPixels', 'parameter 7 is not of type ArrayBufferView')
  }
  if (s.lost) return
  const px = viewArg(s, pixels, true, 'readPixels')
  const r = s.call(`,${READ_PIXELS},${a.join(',')},${px}`, undefined)
  if (r && r.px !== undefined) {
    const src = s.bridge.replyBlobs[r.px]
    new Uint8Array(pixels.buffer, pixels.byteOffset, pixels.byteLength).set(
      src.subarray(0, pixels.byteLength))
  }
}

proto.getError = function getError () {
  const s = state(this)
  if (s.lost) {
    if (s.lostErrorPending) { s.lostErrorPending = false; return CONTEXT_LOST_WEBGL }
    if (!s.callsWhileLost) return 0
    // a WEBGL_lose_context call made while lost may have recorded an error (loseContext on a
    // lost context: INVALID_OPERATION, WEBGL_lose_context): Python has it, after the
    // CONTEXT_LOST_WEBGL this side may already have reported
    let r = s.call(`,${GET_ERROR}`, 0)
    if (r === CONTEXT_LOST_WEBGL) r = s.call(`,${GET_ERROR}`, 0)
    if (!r) s.callsWhileLost = false
    return r || 0
  }
  const r = s.call(`,${GET_ERROR}`, 0)
  if (s.lost) {
    // lost during this batch: report CONTEXT_LOST_WEBGL once (Python may already have)
    if (r === CONTEXT_LOST_WEBGL) s.lostErrorPending = false
    else if (r === 0 && s.lostErrorPending) { s.lostErrorPending = false; return CONTEXT_LOST_WEBGL }
  }
  return r === null || r === undefined ? 0 : r
}

proto.flush = function flush () {
  const s = state(this)
  if (s.lost) return
  s.queue(`,${FLUSH}`)
  s.bridge.send(false) // the frame's calls go now
}

proto.finish = function finish () {
  const s = state(this)
  if (s.lost) return
  s.call(`,${FINISH}`, undefined) // returns when Python has run everything
}

proto.isContextLost = function isContextLost () { return state(this).lost }

proto.getContextAttributes = function getContextAttributes () {
  const s = state(this)
  return s.lost ? null : realmObject(s, Object.assign({}, s.attrs)) // a new object each call
}

proto.getSupportedExtensions = function getSupportedExtensions () {
  const s = state(this)
  if (s.lost) return null
  // headless-gl's pair is answered here (resize and destroy are this object's own methods);
  // a Python side that lists them too is not listed twice
  return realmArray(s, s.extensionNames.filter(n => !STACKGL.includes(n)).concat(STACKGL))
}

proto.getExtension = function getExtension (name) {
  const s = state(this)
  if (arguments.length < 1) throw fail('getExtension', '1 argument required')
  const key = C.domString(name).toLowerCase()
  if (s.lost) return null
  if (s.extensions.has(key)) return s.extensions.get(key)
  let ext = null
  if (key === 'stackgl_resize_drawingbuffer') {
    ext = new STACKGLResizeDrawingBuffer(this)
  } else if (key === 'stackgl_destroy_context') {
    ext = new STACKGLDestroyContext(this)
  } else {
    const d = s.call(`,${GET_EXTENSION},${JSON.stringify(key)}`, null)
    if (d) ext = extensions.build(s, d, this)
  }
  if (ext) s.extensions.set(key, ext)
  return ext
}

class STACKGLResizeDrawingBuffer {
  constructor (gl) { this.resize = gl.resize.bind(gl) }
}
class STACKGLDestroyContext {
  constructor (gl) { this.destroy = gl.destroy.bind(gl) }
}

// -- attributes and headless-gl's own methods ---------------------------------------------
Object.defineProperties(proto, {
  canvas: { get () { return state(this).canvas }, configurable: true, enumerable: true },
  drawingBufferWidth: { get () { return state(this).width }, configurable: true, enumerable: true },
  drawingBufferHeight: { get () { return state(this).height }, configurable: true, enumerable: true },
  drawingBufferFormat: { get () { return TABLE.constants.RGBA8 }, configurable: true, enumerable: true }
})
for (const name of ['drawingBufferColorSpace', 'unpackColorSpace']) {
  const key = Symbol(name)
  Object.defineProperty(proto, name, {
    get () { state(this); return this[key] || 'srgb' },
    // a PredefinedColorSpace enum: WebIDL ignores the assignment of any other string
    set (v) {
      state(this)
      const value = C.domString(v)
      if (value === 'srgb' || value === 'display-p3') this[key] = value
    },
    configurable: true,
    enumerable: true
  })
}

// headless-gl: resize(w, h) reallocates the drawing buffer (contents reset, viewport kept)
proto.resize = function resize (width, height) {
  const s = state(this)
  const w = width | 0
  const h = height | 0
  if (!(w > 0 && h > 0)) throw new Error('Invalid surface dimensions')
  if (s.lost || (w === s.width && h === s.height)) return
  const r = s.call(`,${OP.RESIZE},${w},${h}`, null)
  if (r) { s.width = r.w; s.height = r.h }
}

// headless-gl: destroy() frees the context; every later call behaves as on a lost context
proto.destroy = function destroy () {
  const s = state(this)
  if (s.destroyed) return
  s.destroyed = true
  if (!s.lost) s.queue(`,${OP.DESTROY}`)
  s.lost = true
  s.bridge.contexts.delete(s.id)
}

// The drawing buffer as straight RGBA rows, top row first (what a canvas shows), for the
// page runtime's <canvas> image sources: {width, height, data: Uint8Array}.
proto[Symbol.for('pywebgl.pixels')] = function pixels () {
  const s = state(this)
  if (s.lost) return { width: s.width, height: s.height, data: new Uint8Array(s.width * s.height * 4) }
  const r = s.call(`,${OP.READ_CANVAS}`, null)
  const data = new Uint8Array(s.bridge.replyBlobs[r.px])
  return { width: r.w, height: r.h, data }
}

// OffscreenCanvas.transferToImageBitmap: the drawing buffer as pixels() gives it, then reset to
// its initial values (colour, depth and stencil) whatever preserveDrawingBuffer says (HTML
// "transferToImageBitmap": the canvas gets a new, cleared bitmap).
proto[Symbol.for('pywebgl.transfer')] = function transfer () {
  const s = state(this)
  if (s.lost) return { width: s.width, height: s.height, data: new Uint8Array(s.width * s.height * 4) }
  const r = s.call(`,${OP.TRANSFER}`, null)
  if (!r) return { width: s.width, height: s.height, data: new Uint8Array(s.width * s.height * 4) }
  return { width: r.w, height: r.h, data: new Uint8Array(s.bridge.replyBlobs[r.px]) }
}

// The window composited the canvas (after an animation frame's callbacks): a drawing buffer
// drawn into since the last present becomes the shown frame and, without
// preserveDrawingBuffer, is cleared (WebGL 1.0 section 2.2). Queued: no reply is awaited.
proto[Symbol.for('pywebgl.present')] = function present () {
  const s = state(this)
  if (!s.lost && !s.bridge.dead) s.queue(`,${OP.PRESENT}`)
}

proto._markLost = function _markLost (reason) {
  const s = state(this)
  if (s.lost) return
  s.lost = true
  s.lostErrorPending = true
  // a listener's preventDefault() makes the context restorable (WebGL 1.0 section 5.15.3):
  // Python, which decides restoreContext(), hears of it
  dispatchContextEvent(s.canvas, 'webglcontextlost', reason, () => {
    if (s.lost && !s.destroyed && !s.bridge.dead) {
      s.queue(`,${OP.LOSS_PREVENTED}`)
      s.scheduleRestore()
    }
  })
}

proto._markRestored = function _markRestored () {
  const s = state(this)
  if (!s.lost || s.destroyed || s.bridge.dead) return
  s.lost = false
  s.lostErrorPending = false
  // Python forgot every extension object but WEBGL_lose_context's (context_loss.py): so do we
  for (const key of [...s.extensions.keys()]) {
    if (key !== 'webgl_lose_context' && !key.startsWith('stackgl_')) s.extensions.delete(key)
  }
  dispatchContextEvent(s.canvas, 'webglcontextrestored', '')
}

// fire webglcontextlost on the canvas in a later task, as a browser does (never throws)
function dispatchContextEvent (canvas, type, reason, onPrevented) {
  if (!canvas || typeof canvas.dispatchEvent !== 'function') return
  setImmediate(() => {
    try {
      // an element's window, or the one an OffscreenCanvas belongs to
      const win = (canvas.ownerDocument && canvas.ownerDocument.defaultView) || canvas[Symbol.for('pywebgl.window')]
      const Ev = (win && (win.WebGLContextEvent || win.Event)) || globalThis.Event
      const ev = new Ev(type, { cancelable: true, statusMessage: reason })
      if (ev.statusMessage === undefined) Object.defineProperty(ev, 'statusMessage', { value: reason })
      canvas.dispatchEvent(ev)
      if (ev.defaultPrevented && onPrevented) onPrevented()
    } catch (e) {
      process.stderr.write(`pywebgl: ${type} listener failed: ${e && e.message}\n`)
    }
  })
}

// constants on the prototype and on the constructor (as in a browser)
for (const [k, v] of Object.entries(TABLE.constants)) {
  Object.defineProperty(proto, k, { value: v, enumerable: true })
  Object.defineProperty(WebGLRenderingContext, k, { value: v, enumerable: true })
}
Object.defineProperty(proto, Symbol.toStringTag, { value: 'WebGLRenderingContext', configurable: true })
// headless-gl's own members are not WebIDL operations: `for (name in gl)` does not see them
// (conformance offscreencanvas/methods.html lists the context's enumerable functions)
for (const name of ['resize', 'destroy', '_markLost', '_markRestored']) {
  Object.defineProperty(proto, name, { enumerable: false })
}

function newContext (bridge, id, width, height, attrs, extensions, canvas) {
  const gl = new WebGLRenderingContext(TOKEN)
  const s = new ContextState(bridge, id, width, height, attrs, extensions, canvas)
  s.gl = gl
  Object.defineProperty(gl, STATE, { value: s })
  return gl
}

module.exports = { WebGLRenderingContext, newContext, STATE }
