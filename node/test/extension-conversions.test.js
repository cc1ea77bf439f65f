'use strict'
// Extension methods generated from the extension table (pywebgl/webgl/extensions/
// idl_extensions.json) against a bridge whose not-yet-offered extensions are echoes
// (fixtures/echo_extensions.py): the WebIDL conversions, typed arrays and sequences as raw
// bytes, object arguments and results, batching of void calls and the lost-context answers.
const path = require('path')
process.env.PYWEBGL_PYTHON = path.join(__dirname, 'fixtures', 'echo-python')

const test = require('node:test')
const assert = require('node:assert/strict')
const { createContext } = require('../support/helpers')
const { EXT_TABLE } = require('../lib/idl')

function echo (gl, name) {
  const ext = gl.getExtension(name)
  assert.ok(ext, `${name} is offered`)
  if (typeof ext.echoLog !== 'function') return null // pywebgl implements it: not an echo
  ext.echoLog()
  return ext
}

test('every extension of the table is offered and is an instance of its own class', () => {
  const gl = createContext(2, 2)
  const supported = gl.getSupportedExtensions()
  for (const [name, info] of Object.entries(EXT_TABLE.extensions)) {
    assert.ok(supported.includes(name), name)
    const ext = gl.getExtension(name)
    assert.equal(Object.prototype.toString.call(ext), `[object ${name}]`)
    assert.equal(ext.constructor.name, name)
    assert.equal(gl.getExtension(name.toLowerCase()), ext, 'the same object on every call')
    for (const [k, v] of Object.entries(info.constants)) assert.equal(ext[k], v, `${name}.${k}`)
    for (const m of info.methods) {
      assert.equal(typeof ext[m.name], 'function', `${name}.${m.name}`)
      assert.equal(ext[m.name].length, m.args.length)
    }
    assert.throws(() => new ext.constructor(), TypeError)
  }
})

test('drawBuffersWEBGL: a sequence of GLenum arrives as a list of ints, converted element-wise', (t) => {
  const gl = createContext(2, 2)
  const ext = echo(gl, 'WEBGL_draw_buffers')
  if (!ext) return t.skip('WEBGL_draw_buffers is implemented: covered by its own tests')
  ext.drawBuffersWEBGL([ext.COLOR_ATTACHMENT0_WEBGL, '36065', -1, 2 ** 32 + 5, NaN])
  ext.drawBuffersWEBGL(new Set([gl.NONE]))
  const log = ext.echoLog()
  assert.deepEqual(log, [
    ['drawBuffersWEBGL', [{ list: [0x8CE0, 36065, 4294967295, 5, 0] }]],
    ['drawBuffersWEBGL', [{ list: [0] }]]
  ])
  assert.throws(() => ext.drawBuffersWEBGL(5), TypeError)
  assert.throws(() => ext.drawBuffersWEBGL(null), TypeError)
  assert.throws(() => ext.drawBuffersWEBGL(), TypeError)
  assert.deepEqual(ext.echoLog(), [], 'a call that threw sent nothing')
})

test('multiDraw*WEBGL: Int32Array or sequence lists as int32 bytes, offsets as unsigned long long', (t) => {
  const gl = createContext(2, 2)
  const ext = echo(gl, 'WEBGL_multi_draw')
  if (!ext) return t.skip('WEBGL_multi_draw is implemented: covered by its own tests')
  const firsts = new Int32Array([7, 0, 3, 9])
  ext.multiDrawArraysWEBGL(gl.TRIANGLES, firsts.subarray(1), 1, [3, '6', 2.9, -1], -1, 2)
  firsts[2] = 100 // the call took the contents when it was made
  ext.multiDrawElementsInstancedWEBGL(gl.POINTS, [1], 0, gl.UNSIGNED_SHORT, new Int32Array(2), 0,
    [4, 5], 2 ** 40, 1)
  const log = ext.echoLog()
  assert.deepEqual(log[0], ['multiDrawArraysWEBGL', [4,
    { dtype: 'int32', values: [0, 3, 9] }, 1,
    { dtype: 'int32', values: [3, 6, 2, -1] }, 2 ** 64 - 1, 2]])
  assert.deepEqual(log[1], ['multiDrawElementsInstancedWEBGL', [0,
    { dtype: 'int32', values: [1] }, 0, 0x1403,
    { dtype: 'int32', values: [0, 0] }, 0,
    { dtype: 'int32', values: [4, 5] }, 2 ** 40, 1]])
  assert.throws(() => ext.multiDrawArraysWEBGL(gl.TRIANGLES, 3, 0, [1], 0, 1), TypeError)
  // another typed array is an iterable: the sequence branch of the union (WebIDL 3.2.24)
  ext.multiDrawArraysWEBGL(gl.TRIANGLES, new Float32Array([1.75, -2.5]), 0, [1], 0, 1)
  assert.deepEqual(ext.echoLog()[0][1][1], { dtype: 'int32', values: [1, -2] })
})

test('ANGLE_instanced_arrays and polygon offset clamp: numeric conversions; void calls are batched', (t) => {
  const gl = createContext(2, 2)
  const inst = echo(gl, 'ANGLE_instanced_arrays')
  if (!inst) return t.skip('ANGLE_instanced_arrays is implemented: covered by its own tests')
  inst.drawElementsInstancedANGLE(gl.TRIANGLES, '6', gl.UNSIGNED_SHORT, 2 ** 33 + 0.5, -3.7)
  inst.vertexAttribDivisorANGLE(-1, undefined)
  // nothing reached Python yet? the calls are queued; echoLog (a round trip) sends them first
  assert.deepEqual(inst.echoLog(), [
    ['drawElementsInstancedANGLE', [4, 6, 0x1403, 2 ** 33, -3]],
    ['vertexAttribDivisorANGLE', [4294967295, 0]]
  ])
  assert.throws(() => inst.drawArraysInstancedANGLE(gl.POINTS, 0, 1), TypeError, 'too few arguments')
  assert.throws(() => inst.drawArraysInstancedANGLE.call({}, 0, 0, 0, 0), TypeError, 'illegal invocation')
  const clamp = echo(gl, 'EXT_polygon_offset_clamp')
  if (clamp) {
    clamp.polygonOffsetClampEXT(0.1, '2', NaN)
    const [[name, [factor, units, c]]] = clamp.echoLog()
    assert.equal(name, 'polygonOffsetClampEXT')
    assert.equal(factor, Math.fround(0.1))
    assert.equal(units, 2)
    assert.ok(Number.isNaN(c))
  }
})

test('OES_vertex_array_object: objects made in JavaScript, identity kept, nullable arguments', (t) => {
  const gl = createContext(2, 2)
  const ext = echo(gl, 'OES_vertex_array_object')
  if (!ext) return t.skip('OES_vertex_array_object is implemented: covered by its own tests')
  const { WebGLVertexArrayObjectOES } = require('../lib/objects').classes
  const vao = ext.createVertexArrayOES()
  assert.ok(vao instanceof WebGLVertexArrayObjectOES)
  assert.equal(Object.prototype.toString.call(vao), '[object WebGLVertexArrayObjectOES]')
  assert.notEqual(ext.createVertexArrayOES(), vao)
  ext.bindVertexArrayOES(vao)
  ext.bindVertexArrayOES(null)
  assert.equal(ext.isVertexArrayOES(vao), true)
  assert.equal(ext.isVertexArrayOES(null), false)
  assert.throws(() => ext.bindVertexArrayOES(gl.createBuffer()), TypeError)
  assert.throws(() => ext.bindVertexArrayOES({}), TypeError)
  const log = ext.echoLog()
  assert.deepEqual(log.map(e => e[0]), ['createVertexArrayOES', 'createVertexArrayOES',
    'bindVertexArrayOES', 'bindVertexArrayOES', 'isVertexArrayOES', 'isVertexArrayOES'])
  assert.deepEqual(log[2][1], [{ object: 'WebGLVertexArrayObjectOES' }])
  assert.deepEqual(log[3][1], [null])
})

test('an object returned by an extension is the JavaScript object that went in', (t) => {
  const gl = createContext(2, 2)
  const ext = echo(gl, 'EXT_disjoint_timer_query')
  if (!ext) return t.skip('EXT_disjoint_timer_query is implemented: covered by its own tests')
  const q = ext.createQueryEXT()
  assert.equal(ext.getQueryObjectEXT(q, ext.QUERY_RESULT_EXT), q)
})

test('a lost context: extension calls answer as WebGL says without reaching Python', () => {
  const gl = createContext(2, 2)
  const names = ['OES_vertex_array_object', 'EXT_disjoint_timer_query']
  const exts = names.map(n => gl.getExtension(n))
  const lose = gl.getExtension('WEBGL_lose_context')
  lose.loseContext()
  assert.equal(gl.isContextLost(), true, 'loseContext is synchronous')
  assert.equal(gl.getExtension('OES_vertex_array_object'), null)
  const [vaoExt, timer] = exts
  // a create* call makes an object Python never sees (as Chromium does; the suite's
  // context-lost pages expect one), which no is*() call recognises
  const whileLost = vaoExt.createVertexArrayOES()
  assert.ok(whileLost instanceof Object)
  assert.equal(vaoExt.isVertexArrayOES(whileLost), false)
  assert.equal(vaoExt.isVertexArrayOES(null), false)
  assert.equal(vaoExt.bindVertexArrayOES(null), undefined)
  assert.equal(timer.getQueryEXT(timer.TIME_ELAPSED_EXT, timer.CURRENT_QUERY_EXT), null)
  assert.equal(gl.getError(), gl.CONTEXT_LOST_WEBGL)
  lose.restoreContext()
})
