'use strict'
// Extension objects as a browser has them: one class per extension of the extension table
// (pywebgl/webgl/extensions/idl_extensions.json, the WebGL extension registry's IDL), with its
// constants on the prototype and its methods generated from the table like the context's own:
// WebIDL conversions in JavaScript, void calls queued with the context's calls, value calls
// sent with the queue and answered, create* ids allocated here.  On the wire an extension call
// is `-9, extension object id, method index, args...` (pywebgl/bridge/ext_calls.py).

const C = require('./convert')
const { EXT_TABLE } = require('./idl')
const { classes, extensionClass, TOKEN, ID, CTX } = require('./objects')
const A = require('./arguments')

const OP_EXT_METHOD = -9
const OP_EXT_CALL = -5 // by name, JSON arguments: members Python has beyond the table
const EXT_STATE = Symbol('pywebgl.extension.context')
const EXT_NAME = Symbol('pywebgl.extension.name')
const OP_TASK_BOUNDARY = -10
// Calls after which a timer query's result waits for the event loop to turn
// (pywebgl/webgl/timer_queries.py): Python hears of the turn from the first call queued then
const TASK_BOUNDARY = new Set(['EXT_disjoint_timer_query.endQueryEXT',
  'EXT_disjoint_timer_query.queryCounterEXT'])
// WEBGL_lose_context's calls change whether the context is lost, so they wait for Python, and
// restoreContext works on a lost context (WebGL 1.0 section 5.15.2)
const SYNC = new Set(['WEBGL_lose_context'])

// The context state behind an extension object named `name` (a method called on another
// object is a TypeError, as WebIDL's brand check makes it)
function extState (self, name) {
  const s = self && self[EXT_NAME] === name && self[EXT_STATE]
  if (!s) throw new TypeError('Illegal invocation')
  return s
}

function scheduleTaskBoundary (s) {
  if (s.taskBoundaryScheduled) return
  s.taskBoundaryScheduled = true
  setImmediate(() => {
    s.taskBoundaryScheduled = false
    if (!s.lost && !s.bridge.dead) s.queue(`,${OP_TASK_BOUNDARY}`)
  })
}

const HELPERS = {
  C,
  scheduleTaskBoundary,
  objArg: A.objArg,
  bufferArg: A.bufferArg,
  viewArg: A.viewArg,
  float32Arg: A.float32Arg,
  int32Arg: A.int32Arg,
  uint32SeqArg: A.uint32SeqArg,
  extState,
  classes,
  TOKEN,
  ID,
  CTX
}

// The method for extension operation `m` of extension `ext`.
function generate (ext, m) {
  const params = m.args.map((_, k) => `a${k}`)
  const required = m.args.filter(a => !a.optional).length
  const what = JSON.stringify(`Failed to execute '${m.name}' on '${ext}'`)
  const lines = [`const s = extState(this, ${JSON.stringify(ext)})`]
  lines.push(`if (arguments.length < ${required}) throw new TypeError(${what} + ': ${required} argument(s) required, but only ' + arguments.length + ' present.')`)
  m.args.forEach((a, k) => lines.push(`const c${k} = ${A.conversion(a.type, `a${k}`, what)}`))
  const text = `',${OP_EXT_METHOD},' + this[ID] + ',${m.index}'` + params.map((_, k) => ` + ',' + c${k}`).join('')
  const lost = A.lostValue(m)
  const cls = m.returns.name
  if (m.name.startsWith('create') && m.args.length === 0 && classes[cls]) {
    // lost: a new object Python never sees, as the context's own create* make (their IDL
    // return types are not nullable; a destroy()ed context answers null)
    lines.push(`if (s.lost) return s.destroyed ? null : new classes.${cls}(TOKEN, s.bridge.nextId++, this[CTX])`)
    lines.push('const id = s.bridge.nextId++')
    lines.push(`const obj = new classes.${cls}(TOKEN, id, this[CTX])`)
    lines.push('s.bridge.track(id, obj)')
    lines.push(`s.queue(${text} + ',' + id)`)
    lines.push('return obj')
  } else if (SYNC.has(ext)) {
    lines.push('if (s.bridge.dead || s.destroyed) return')
    lines.push('if (s.lost) s.callsWhileLost = true')
    lines.push(`s.call(${text}, undefined)`)
    if (m.name === 'restoreContext') lines.push('if (s.lost) s.scheduleRestore()')
  } else if (cls === 'undefined') {
    lines.push('if (s.lost) return')
    lines.push(`s.queue(${text})`)
    if (TASK_BOUNDARY.has(`${ext}.${m.name}`)) lines.push('scheduleTaskBoundary(s)')
  } else {
    lines.push(`if (s.lost) return ${JSON.stringify(lost)}`)
    lines.push(`return s.call(${text}, ${JSON.stringify(lost)})`)
  }
  const factory = new Function(...Object.keys(HELPERS), // eslint-disable-line no-new-func
    `return function ${m.name} (${params.join(', ')}) {\n${lines.join('\n')}\n}`)
  const fn = factory(...Object.values(HELPERS))
  Object.defineProperty(fn, 'length', { value: m.args.length })
  return fn
}

// One class per extension of the table (not constructible from scripts, as in a browser)
const extensionClasses = {}
for (const [name, info] of Object.entries(EXT_TABLE.extensions)) {
  const cls = {
    [name]: class {
      constructor (token) { if (token !== TOKEN) throw new TypeError('Illegal constructor') }
    }
  }[name]
  for (const [k, v] of Object.entries(info.constants)) {
    Object.defineProperty(cls.prototype, k, { value: v, enumerable: true })
  }
  for (const m of info.methods) {
    Object.defineProperty(cls.prototype, m.name, {
      value: generate(name, m), writable: true, enumerable: true, configurable: true
    })
  }
  Object.defineProperty(cls.prototype, Symbol.toStringTag, { value: name, configurable: true })
  extensionClasses[name] = cls
}

// A member Python has beyond the table: forwarded by name, arguments as JSON, one round trip.
function forwarded (s, extName, method) {
  const name = JSON.stringify(extName)
  return function (...args) {
    if (s.bridge.dead || s.destroyed) return null
    const wire = args.map(a => (a && a[ID] !== undefined) ? { o: a[ID] } : a)
    return s.call(`,${OP_EXT_CALL},${name},${JSON.stringify(method)},${JSON.stringify(wire)}`, null)
  }
}

// The JavaScript object for the extension Python described ({o: id, c: class, k: constants,
// m: method names}) on the context whose state is `s`.
function build (s, d, gl) {
  const Cls = extensionClasses[d.c]
  const ext = Cls ? new Cls(TOKEN) : Object.create(extensionClass(d.c).prototype)
  Object.defineProperty(ext, EXT_STATE, { value: s })
  Object.defineProperty(ext, EXT_NAME, { value: d.c })
  ext[ID] = d.o
  ext[CTX] = gl
  for (const [k, v] of Object.entries(d.k || {})) if (!(k in ext)) ext[k] = v
  for (const method of d.m || []) if (!(method in ext)) ext[method] = forwarded(s, d.c, method)
  return ext
}

module.exports = { build, extensionClasses, SYNC }
