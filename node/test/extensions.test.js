'use strict'
// Extension objects from JavaScript against pywebgl's own extension classes: the classes of
// the extension table, getExtension's identity rules, WEBGL_lose_context's synchronous loss
// and the objects forgotten by a restore (WebGL 1.0 sections 5.14.14 and 5.15.2).
const test = require('node:test')
const assert = require('node:assert/strict')
const { createContext } = require('../support/helpers')

test('an extension object is an instance of its class, with the constants of its IDL', () => {
  const gl = createContext(2, 2)
  const ext = gl.getExtension('OES_standard_derivatives')
  assert.equal(Object.prototype.toString.call(ext), '[object OES_standard_derivatives]')
  assert.equal(ext.FRAGMENT_SHADER_DERIVATIVE_HINT_OES, 0x8B8B)
  assert.equal(gl.getExtension('oes_STANDARD_derivatives'), ext)
  gl.hint(ext.FRAGMENT_SHADER_DERIVATIVE_HINT_OES, gl.NICEST)
  assert.equal(gl.getParameter(ext.FRAGMENT_SHADER_DERIVATIVE_HINT_OES), gl.NICEST)
  assert.equal(gl.getError(), gl.NO_ERROR)
  assert.equal(gl.getExtension('NOT_an_extension'), null)
})

test('loseContext is synchronous; restore forgets every extension object but its own', async () => {
  const canvas = new EventTarget()
  const events = []
  canvas.addEventListener('webglcontextlost', e => { events.push(e.type); e.preventDefault() })
  canvas.addEventListener('webglcontextrestored', e => events.push(e.type))
  const gl = createContext(2, 2, {}, { canvas })
  const lose = gl.getExtension('WEBGL_lose_context')
  const deriv = gl.getExtension('OES_standard_derivatives')
  assert.equal(Object.prototype.toString.call(lose), '[object WEBGL_lose_context]')
  lose.loseContext()
  assert.equal(gl.isContextLost(), true)
  assert.equal(gl.getError(), gl.CONTEXT_LOST_WEBGL)
  assert.equal(gl.getError(), gl.NO_ERROR)
  assert.equal(gl.getExtension('OES_standard_derivatives'), null)
  lose.loseContext() // INVALID_OPERATION, reported after the restore
  await new Promise(resolve => setImmediate(resolve))
  lose.restoreContext()
  assert.equal(gl.isContextLost(), false)
  await new Promise(resolve => setImmediate(resolve))
  assert.deepEqual(events, ['webglcontextlost', 'webglcontextrestored'])
  assert.equal(gl.getExtension('WEBGL_lose_context'), lose, 'kept across the restore')
  const again = gl.getExtension('OES_standard_derivatives')
  assert.ok(again && again !== deriv, 'a new object after the restore')
  assert.throws(() => lose.loseContext.call(deriv), TypeError)
})
