'use strict'
// WebGL objects keep their identity across the bridge, and every class works with instanceof.
const test = require('node:test')
const assert = require('node:assert/strict')
const pkg = require('..')
const { createContext, program, POSITION_VS, COLOR_FS } = require('../support/helpers')

const gl = createContext(4, 4)

test('results map back to the very same JavaScript objects', () => {
  const buf = gl.createBuffer()
  gl.bindBuffer(gl.ARRAY_BUFFER, buf)
  assert.equal(gl.getParameter(gl.ARRAY_BUFFER_BINDING), buf)
  const tex = gl.createTexture()
  gl.bindTexture(gl.TEXTURE_2D, tex)
  assert.equal(gl.getParameter(gl.TEXTURE_BINDING_2D), tex)
  const fb = gl.createFramebuffer()
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
  assert.equal(gl.getParameter(gl.FRAMEBUFFER_BINDING), fb)
  gl.bindFramebuffer(gl.FRAMEBUFFER, null)
  assert.equal(gl.getParameter(gl.FRAMEBUFFER_BINDING), null)
  const p = program(gl, POSITION_VS, COLOR_FS)
  gl.useProgram(p)
  assert.equal(gl.getParameter(gl.CURRENT_PROGRAM), p)
  const shaders = gl.getAttachedShaders(p)
  assert.equal(shaders.length, 2)
  assert.ok(shaders.every(s => s instanceof pkg.WebGLShader))
  assert.deepEqual(gl.getAttachedShaders(p), shaders) // same objects again
  gl.bindBuffer(gl.ARRAY_BUFFER, buf)
  gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0)
  assert.equal(gl.getVertexAttrib(0, gl.VERTEX_ATTRIB_ARRAY_BUFFER_BINDING), buf)
})

test('instanceof and the exported classes', () => {
  assert.ok(gl instanceof pkg.WebGLRenderingContext)
  const made = {
    WebGLBuffer: gl.createBuffer(),
    WebGLTexture: gl.createTexture(),
    WebGLFramebuffer: gl.createFramebuffer(),
    WebGLRenderbuffer: gl.createRenderbuffer(),
    WebGLProgram: gl.createProgram(),
    WebGLShader: gl.createShader(gl.VERTEX_SHADER)
  }
  for (const [name, obj] of Object.entries(made)) {
    assert.ok(obj instanceof pkg[name], name)
    assert.ok(obj instanceof pkg.WebGLObject, name)
    assert.equal(Object.prototype.toString.call(obj), `[object ${name}]`)
  }
  const p = program(gl, POSITION_VS, COLOR_FS)
  const loc = gl.getUniformLocation(p, 'color')
  assert.ok(loc instanceof pkg.WebGLUniformLocation)
  assert.equal(gl.getUniformLocation(p, 'nope'), null)
  assert.ok(gl.getActiveUniform(p, 0) instanceof pkg.WebGLActiveInfo)
  assert.ok(gl.getShaderPrecisionFormat(gl.FRAGMENT_SHADER, gl.HIGH_FLOAT) instanceof
    pkg.WebGLShaderPrecisionFormat)
  assert.throws(() => new pkg.WebGLBuffer(), TypeError)
  assert.throws(() => new pkg.WebGLRenderingContext(), TypeError)
})

test('constants live on the prototype and on the constructor', () => {
  assert.equal(gl.TRIANGLES, 4)
  assert.equal(pkg.WebGLRenderingContext.TRIANGLES, 4)
  assert.equal(pkg.WebGLRenderingContext.prototype.COLOR_BUFFER_BIT, 0x4000)
  assert.equal(gl.CONTEXT_LOST_WEBGL, 0x9242)
  assert.equal(Object.keys(pkg.WebGLRenderingContext).filter(k => /^[A-Z]/.test(k)).length, 297)
  assert.throws(() => pkg.WebGLRenderingContext.prototype.clear.call({}, 0), TypeError)
})

test('deleted objects stay the same objects and is* answers false', () => {
  const buf = gl.createBuffer()
  gl.bindBuffer(gl.ARRAY_BUFFER, buf)
  assert.equal(gl.isBuffer(buf), true)
  gl.deleteBuffer(buf)
  assert.equal(gl.isBuffer(buf), false)
  assert.equal(gl.getParameter(gl.ARRAY_BUFFER_BINDING), null)
  gl.bindBuffer(gl.ARRAY_BUFFER, buf)
  assert.equal(gl.getError(), gl.INVALID_OPERATION)
})

test('WebGL2RenderingContext is an interface object: WebGL 2 constants, no constructor', () => {
  const W = pkg.WebGL2RenderingContext
  assert.equal(W.TEXTURE_3D, 0x806F)
  assert.equal(W.prototype.SRGB8_ALPHA8, 0x8C43)
  assert.equal(W.RGBA, gl.RGBA) // the WebGL 1 constants are there too
  assert.throws(() => new W(), TypeError)
  assert.equal(gl instanceof W, false) // createContext makes WebGL 1 contexts
})
