'use strict'
// The WebGL object interfaces (WebGLBuffer, ..., WebGLActiveInfo), built from the IDL table,
// and those the extensions add (WebGLVertexArrayObjectOES, WebGLTimerQueryEXT).

const { TABLE, EXT_TABLE } = require('./idl')

const TOKEN = Symbol('pywebgl.construct')
const ID = Symbol('pywebgl.id')
const CTX = Symbol('pywebgl.context')

function illegal () { return new TypeError('Illegal constructor') }

class WebGLObject {
  constructor (token, id, ctx) {
    if (token !== TOKEN) throw illegal()
    this[ID] = id
    this[CTX] = ctx
    this.label = ''
  }
}

const classes = { WebGLObject }

function defineClass (name) {
  if (classes[name]) return classes[name]
  const info = TABLE.objects[name] || EXT_TABLE.objects[name]
  const Parent = info && info.inherits ? defineClass(info.inherits) : null
  let cls
  if (Parent) {
    cls = { [name]: class extends Parent {} }[name]
  } else {
    cls = {
      [name]: class {
        constructor (token, id, ctx, values) {
          if (token !== TOKEN) throw illegal()
          this[ID] = id
          this[CTX] = ctx
          if (values) this[VALUES] = values
        }
      }
    }[name]
  }
  // read-only IDL attributes of value objects (WebGLActiveInfo, WebGLShaderPrecisionFormat)
  const attrs = info ? info.attributes.filter(a => a.readonly) : []
  attrs.forEach((a, k) => {
    Object.defineProperty(cls.prototype, a.name, {
      get () { return this[VALUES][k] },
      enumerable: true,
      configurable: true
    })
  })
  Object.defineProperty(cls.prototype, Symbol.toStringTag, { value: name, configurable: true })
  classes[name] = cls
  return cls
}

const VALUES = Symbol('pywebgl.values')
for (const name of Object.keys(TABLE.objects)) defineClass(name)
for (const name of Object.keys(EXT_TABLE.objects)) defineClass(name)

// An object type Python hands out that the IDL table does not name (an extension's objects)
function extensionClass (name) {
  if (!classes[name]) {
    classes[name] = { [name]: class extends WebGLObject {} }[name]
  }
  return classes[name]
}

module.exports = { classes, extensionClass, TOKEN, ID, CTX, VALUES }
