'use strict'
// headless-gl's createContext, resize and destroy, context attributes and the canvas option.
const test = require('node:test')
const assert = require('node:assert/strict')
const { createContext, pixel } = require('../support/helpers')

test('createContext takes headless-gl\'s options; bad sizes give null', () => {
  assert.equal(createContext(0, 10), null)
  assert.equal(createContext(10, -1), null)
  const gl = createContext(5, 7, { alpha: false, depth: false, stencil: true, antialias: true,
    preserveDrawingBuffer: true, premultipliedAlpha: false })
  assert.equal(gl.drawingBufferWidth, 5)
  assert.equal(gl.drawingBufferHeight, 7)
  const a = gl.getContextAttributes()
  assert.deepEqual([a.alpha, a.depth, a.stencil, a.antialias, a.preserveDrawingBuffer,
    a.premultipliedAlpha], [false, false, true, false, true, false])
  assert.equal(gl.getParameter(gl.STENCIL_BITS), 8)
  assert.equal(gl.getParameter(gl.DEPTH_BITS), 0)
  assert.equal(gl.canvas, null) // headless-gl has none
  // the drawing buffer starts cleared to transparent black
  assert.deepEqual(pixel(gl, 0, 0), [0, 0, 0, 255]) // alpha: false reads back opaque
})

test('resize (on the context and through STACKGL_resize_drawingbuffer) resets the buffer', () => {
  const gl = createContext(4, 4, { preserveDrawingBuffer: true })
  gl.clearColor(0, 1, 0, 1)
  gl.clear(gl.COLOR_BUFFER_BIT)
  gl.resize(8, 2)
  assert.deepEqual([gl.drawingBufferWidth, gl.drawingBufferHeight], [8, 2])
  assert.deepEqual(pixel(gl, 7, 1), [0, 0, 0, 0]) // reset
  assert.deepEqual(Array.from(gl.getParameter(gl.VIEWPORT)), [0, 0, 4, 4]) // viewport kept
  const ext = gl.getExtension('STACKGL_resize_drawingbuffer')
  assert.equal(gl.getExtension('stackgl_resize_drawingbuffer'), ext)
  ext.resize(3, 5)
  assert.deepEqual([gl.drawingBufferWidth, gl.drawingBufferHeight], [3, 5])
  assert.throws(() => gl.resize(0, 5), /Invalid surface dimensions/)
})

test('the drawing buffer is never cleared behind the program\'s back (no compositor)', () => {
  const gl = createContext(2, 2) // preserveDrawingBuffer false, as in headless-gl
  gl.clearColor(0, 0, 1, 1)
  gl.clear(gl.COLOR_BUFFER_BIT)
  gl.flush()
  assert.deepEqual(pixel(gl, 1, 1), [0, 0, 255, 255])
  assert.deepEqual(pixel(gl, 1, 1), [0, 0, 255, 255])
})

test('destroy frees the context; later calls do nothing and throw nothing', () => {
  const gl = createContext(4, 4)
  const buf = gl.createBuffer()
  gl.getExtension('STACKGL_destroy_context').destroy()
  assert.equal(gl.isContextLost(), true)
  gl.bindBuffer(gl.ARRAY_BUFFER, buf)
  gl.clear(gl.COLOR_BUFFER_BIT)
  assert.equal(gl.createBuffer(), null)
  assert.equal(gl.getParameter(gl.VIEWPORT), null)
  gl.destroy() // twice is fine
  const other = createContext(4, 4) // the bridge carries on for everyone else
  other.clearColor(1, 1, 1, 1)
  other.clear(other.COLOR_BUFFER_BIT)
  assert.deepEqual(pixel(other, 0, 0), [255, 255, 255, 255])
})

test('typed arrays, sequences and dictionaries are made in the realm of the canvas\'s window', () => {
  const { JSDOM } = require('jsdom')
  const { window } = new JSDOM('<canvas></canvas>', { runScripts: 'outside-only' })
  const canvas = window.document.querySelector('canvas')
  const gl = createContext(4, 4, {}, { canvas })
  gl.blendColor(0.25, 0.5, 0.75, 1)
  const color = gl.getParameter(gl.BLEND_COLOR)
  // the page's scripts see their window's Float32Array (js-test-pre.js shouldBeType)
  assert.ok(window.eval('(v) => v instanceof Float32Array')(color))
  assert.ok(!(color instanceof Float32Array))
  assert.deepEqual(Array.from(color), [0.25, 0.5, 0.75, 1])
  const attrib = gl.getVertexAttrib(0, gl.CURRENT_VERTEX_ATTRIB)
  assert.ok(window.eval('(v) => v instanceof Float32Array && v.buffer instanceof ArrayBuffer')(attrib))
  assert.deepEqual(Array.from(attrib), [0, 0, 0, 1])
  assert.ok(window.eval('(v) => v instanceof Int32Array')(gl.getParameter(gl.VIEWPORT)))
  // sequences and dictionaries too: Array.prototype additions and Object.prototype are the page's
  const program = gl.createProgram()
  const shader = gl.createShader(gl.VERTEX_SHADER)
  gl.attachShader(program, shader)
  window.eval('Array.prototype.has = function (v) { return this.indexOf(v) !== -1 }')
  assert.ok(gl.getAttachedShaders(program).has(shader))
  assert.ok(window.eval('(v) => v instanceof Array')(gl.getSupportedExtensions()))
  assert.ok(window.eval('(v) => Object.getPrototypeOf(v) === Object.prototype')(gl.getContextAttributes()))
  assert.equal(gl.getContextAttributes().alpha, true)
  // without a window (headless-gl's use) they are Node's own
  const plain = createContext(4, 4)
  assert.ok(plain.getParameter(plain.BLEND_COLOR) instanceof Float32Array)
  assert.ok(plain.getParameter(plain.MAX_VIEWPORT_DIMS) instanceof Int32Array)
  assert.ok(plain.getSupportedExtensions() instanceof Array)
})

test('a canvas passed by the host is gl.canvas', () => {
  const canvas = new EventTarget()
  const gl = createContext(4, 4, {}, { canvas })
  assert.equal(gl.canvas, canvas)
})

test('several contexts share one bridge and keep their own state', () => {
  const a = createContext(2, 2)
  const b = createContext(3, 3)
  a.clearColor(1, 0, 0, 1)
  b.clearColor(0, 1, 0, 1)
  a.clear(a.COLOR_BUFFER_BIT)
  b.clear(b.COLOR_BUFFER_BIT)
  assert.deepEqual(pixel(a, 0, 0), [255, 0, 0, 255])
  assert.deepEqual(pixel(b, 2, 2), [0, 255, 0, 255])
})
