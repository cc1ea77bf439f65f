'use strict'
// The Python side dies: every context on the bridge is lost, nothing hangs, nothing throws,
// and calls answer as WebGL says for a lost context (WebGL 1.0 section 5.15.2).
const test = require('node:test')
const assert = require('node:assert/strict')
const pkg = require('..')
const { createContext, pixel } = require('../support/helpers')

function waitForExit (pid) {
  const deadline = Date.now() + 20000
  while (Date.now() < deadline) {
    try { process.kill(pid, 0) } catch (e) { return }
    try {
      const stat = require('fs').readFileSync(`/proc/${pid}/stat`, 'latin1')
      if (/^\d+ \(.*\) [ZX]/.test(stat)) return
    } catch (e) { return }
    Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0, 10)
  }
  throw new Error('the Python bridge did not exit')
}

test('kill -9 of the bridge: contexts are lost, events fire, no hang, no throw', { timeout: 60000 }, async () => {
  const canvas = new EventTarget()
  const events = []
  canvas.addEventListener('webglcontextlost', e => events.push(e))
  const gl = createContext(4, 4, {}, { canvas })
  const other = createContext(2, 2)
  const buf = gl.createBuffer()
  const p = gl.createProgram()
  assert.equal(gl.getError(), gl.NO_ERROR)
  const pid = pkg.bridgePid()
  assert.ok(pid > 0)
  process.kill(pid, 'SIGKILL')
  waitForExit(pid)
  gl.clearColor(1, 0, 0, 1) // queued: fine
  gl.clear(gl.COLOR_BUFFER_BIT)
  assert.equal(gl.getError(), gl.CONTEXT_LOST_WEBGL) // the flush finds the pipe closed
  assert.equal(gl.getError(), gl.NO_ERROR) // reported once
  assert.equal(gl.isContextLost(), true)
  assert.equal(other.isContextLost(), true)
  assert.equal(other.getError(), gl.CONTEXT_LOST_WEBGL)
  // every call answers the lost-context default and throws nothing
  // create* still give objects (the IDL's non-nullable returns), which is*() disowns
  const made = [gl.createBuffer(), gl.createTexture(), gl.createProgram(), gl.createShader(gl.VERTEX_SHADER),
    gl.createFramebuffer(), gl.createRenderbuffer()]
  assert.deepEqual(made.map(o => o.constructor.name), ['WebGLBuffer', 'WebGLTexture', 'WebGLProgram',
    'WebGLShader', 'WebGLFramebuffer', 'WebGLRenderbuffer'])
  assert.equal(gl.isBuffer(made[0]), false)
  gl.bindBuffer(gl.ARRAY_BUFFER, made[0])
  // texImage2D of any TexImageSource does nothing, even one with no pixels yet (a <video>)
  const video = { tagName: 'VIDEO' }
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, video)
  gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, gl.RGBA, gl.UNSIGNED_BYTE, video)
  assert.throws(() => gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, 7), TypeError)
  assert.equal(gl.getParameter(gl.VIEWPORT), null)
  assert.equal(gl.isBuffer(buf), false)
  assert.equal(gl.getAttribLocation(p, 'x'), -1)
  assert.equal(gl.getUniformLocation(p, 'x'), null)
  assert.equal(gl.getProgramParameter(p, gl.LINK_STATUS), null)
  assert.equal(gl.checkFramebufferStatus(gl.FRAMEBUFFER), gl.FRAMEBUFFER_UNSUPPORTED)
  assert.equal(gl.getContextAttributes(), null)
  assert.equal(gl.getSupportedExtensions(), null)
  assert.equal(gl.getExtension('OES_standard_derivatives'), null)
  assert.equal(gl.getShaderPrecisionFormat(gl.FRAGMENT_SHADER, gl.HIGH_FLOAT), null)
  const px = new Uint8Array(4).fill(9)
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px)
  assert.deepEqual(Array.from(px), [9, 9, 9, 9]) // untouched
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(4), gl.STATIC_DRAW)
  gl.drawArrays(gl.TRIANGLES, 0, 3)
  gl.finish()
  // TypeErrors from the IDL conversions still come first (they precede the lost check)
  assert.throws(() => gl.bindBuffer(gl.ARRAY_BUFFER, {}), TypeError)
  await new Promise(resolve => setImmediate(resolve))
  assert.equal(events.length, 1)
  assert.equal(events[0].type, 'webglcontextlost')
  // a new context starts a new bridge
  const fresh = createContext(2, 2)
  assert.ok(fresh)
  assert.notEqual(pkg.bridgePid(), pid)
  fresh.clearColor(0, 0, 1, 1)
  fresh.clear(fresh.COLOR_BUFFER_BIT)
  assert.deepEqual(pixel(fresh, 0, 0), [0, 0, 255, 255])
  // objects of the dead bridge are foreign objects to the new one, never someone else's
  fresh.bindBuffer(fresh.ARRAY_BUFFER, buf)
  assert.equal(fresh.getError(), fresh.INVALID_OPERATION)
  assert.equal(fresh.getParameter(fresh.ARRAY_BUFFER_BINDING), null)
})

test('the bridge dying in the middle of a value call returns the lost default', { timeout: 60000 }, () => {
  const gl = createContext(2, 2)
  const pid = pkg.bridgePid()
  process.kill(pid, 'SIGKILL')
  waitForExit(pid)
  assert.equal(gl.isEnabled(gl.BLEND), false)
  assert.equal(gl.isContextLost(), true)
  assert.equal(gl.getError(), gl.CONTEXT_LOST_WEBGL)
})

test('loss reported by pywebgl itself (WEBGL_lose_context) reaches JavaScript', { timeout: 60000 }, async (t) => {
  const canvas = new EventTarget()
  let fired = 0
  // a listener's preventDefault() is what makes the context restorable (WebGL 1.0 5.15.3)
  canvas.addEventListener('webglcontextlost', (e) => { fired++; e.preventDefault() })
  const gl = createContext(2, 2, {}, { canvas })
  const ext = gl.getExtension('WEBGL_lose_context')
  if (!ext) {
    t.skip('pywebgl has no WEBGL_lose_context yet')
    return
  }
  ext.loseContext()
  assert.equal(gl.isContextLost(), true)
  assert.equal(gl.getError(), gl.CONTEXT_LOST_WEBGL)
  assert.equal(gl.getError(), gl.NO_ERROR)
  await new Promise(resolve => setImmediate(resolve))
  assert.equal(fired, 1)
  let restored = 0
  canvas.addEventListener('webglcontextrestored', () => restored++)
  const whileLost = gl.createTexture()
  const restoredEvent = new Promise(resolve => canvas.addEventListener('webglcontextrestored', resolve))
  ext.restoreContext() // reaches Python although the context is lost
  assert.equal(gl.isContextLost(), true, 'the restore runs in a later task')
  await restoredEvent
  assert.equal(gl.isContextLost(), false)
  assert.equal(restored, 1)
  // an object made while lost belongs to no context Python knows: another context's object
  gl.bindTexture(gl.TEXTURE_2D, whileLost)
  assert.equal(gl.getError(), gl.INVALID_OPERATION)
  assert.equal(gl.isTexture(whileLost), false)
})

test('a watchdog loss the page prevents is restored in a later task', { timeout: 60000 }, () => {
  const script = require('node:path').join(__dirname, 'fixtures', 'watchdog-restore.js')
  const done = require('node:child_process').spawnSync(process.execPath, [script], {
    encoding: 'utf8', env: { ...process.env, PYWEBGL_DRAW_TIMEOUT: '0.001' }, timeout: 60000
  })
  const line = done.stdout.trim().split('\n').pop()
  assert.deepEqual(JSON.parse(line), { lostAtOnce: true, events: ['lost', 'restored'], lost: false, error: 0 }, done.stderr)
})
