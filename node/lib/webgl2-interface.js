'use strict'
// The WebGL2RenderingContext interface object: its constants (pywebgl/webgl/idl_webgl2.json,
// generated from the Khronos webgl2.idl by tools/gen_webgl_idl.py), on the constructor and its
// prototype as in a browser, and no public constructor. Pages read WebGL 2 enum values off it
// even on a WebGL 1 context (conformance textures/misc/texture-srgb-upload). The JavaScript
// windows do not create WebGL 2 contexts yet: getContext('webgl2') answers null there, so no
// object of this class exists (pywebgl's Python API has them: pywebgl/webgl/context_webgl2.py).

const path = require('path')
const TABLE2 = require(path.join(__dirname, '..', '..', 'pywebgl', 'webgl', 'idl_webgl2.json'))

class WebGL2RenderingContext {
  constructor () {
    throw new TypeError('Illegal constructor')
  }
}

for (const [name, value] of Object.entries(TABLE2.constants)) {
  Object.defineProperty(WebGL2RenderingContext.prototype, name, { value, enumerable: true })
  Object.defineProperty(WebGL2RenderingContext, name, { value, enumerable: true })
}
Object.defineProperty(WebGL2RenderingContext.prototype, Symbol.toStringTag,
  { value: 'WebGL2RenderingContext', configurable: true })

module.exports = { WebGL2RenderingContext }
