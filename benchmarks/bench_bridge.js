'use strict'
// The Node <-> Python bridge: batched void calls per second, microseconds per value-returning
// round trip (getError), MB/s for bufferData and readPixels.
//
//   node benchmarks/bench_bridge.js [--rounds 3]
//
// Each figure is the best of --rounds runs (the machine is shared).  A benchmark, not a test.

const path = require('path')
const createContext = require(path.join(__dirname, '..', 'node'))

const argv = process.argv.slice(2)
const rounds = Number(argv[argv.indexOf('--rounds') + 1]) || 3

function best (fn) {
  let top = Infinity
  for (let i = 0; i < rounds; i++) top = Math.min(top, fn())
  return top
}

function seconds (fn) {
  const t0 = process.hrtime.bigint()
  fn()
  return Number(process.hrtime.bigint() - t0) / 1e9
}

const gl = createContext(512, 512)
gl.getError() // started and connected

// depthMask costs pywebgl itself ~0.5 us: the figure is mostly the bridge's own cost
const N_CALLS = 300000
const callTime = best(() => seconds(() => {
  for (let i = 0; i < N_CALLS; i++) gl.depthMask(i & 1)
  gl.getError() // the batch has run in Python when this returns
}))

// a void extension call (generated from the extension table): queued like depthMask; each
// of these records INVALID_OPERATION in Python (no query is active), a little more work
const timer = gl.getExtension('EXT_disjoint_timer_query')
const extTime = best(() => seconds(() => {
  for (let i = 0; i < N_CALLS; i++) timer.endQueryEXT(timer.TIME_ELAPSED_EXT)
  gl.getError()
}))
const N_EXT_TRIPS = 5000
const extTripTime = best(() => seconds(() => {
  for (let i = 0; i < N_EXT_TRIPS; i++) timer.getQueryEXT(timer.TIME_ELAPSED_EXT, timer.QUERY_COUNTER_BITS_EXT)
}))

// a typical per-draw call: a 4x4 matrix as a Float32Array (a blob per call)
const N_MATRIX = 50000
const prog = gl.createProgram()
const vs = gl.createShader(gl.VERTEX_SHADER)
gl.shaderSource(vs, 'uniform mat4 m; attribute vec4 p; void main() { gl_Position = m * p; }')
gl.compileShader(vs)
const fs = gl.createShader(gl.FRAGMENT_SHADER)
gl.shaderSource(fs, 'void main() { gl_FragColor = vec4(1.0); }')
gl.compileShader(fs)
gl.attachShader(prog, vs)
gl.attachShader(prog, fs)
gl.linkProgram(prog)
gl.useProgram(prog)
const loc = gl.getUniformLocation(prog, 'm')
const matrix = new Float32Array(16)
const matrixTime = best(() => seconds(() => {
  for (let i = 0; i < N_MATRIX; i++) { matrix[0] = i; gl.uniformMatrix4fv(loc, false, matrix) }
  gl.getError()
}))

const N_TRIPS = 5000
const tripTime = best(() => seconds(() => {
  for (let i = 0; i < N_TRIPS; i++) gl.getError()
}))

const MB = 1 << 20
const data = new Uint8Array(64 * MB)
for (let i = 0; i < data.length; i += 4096) data[i] = i & 255
const buf = gl.createBuffer()
gl.bindBuffer(gl.ARRAY_BUFFER, buf)
const uploadTime = best(() => seconds(() => {
  gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW)
  gl.getError()
}))

const pixels = new Uint8Array(512 * 512 * 4)
const N_READS = 20
const readTime = best(() => seconds(() => {
  for (let i = 0; i < N_READS; i++) gl.readPixels(0, 0, 512, 512, gl.RGBA, gl.UNSIGNED_BYTE, pixels)
}))

const rows = [
  ['batched void calls (depthMask)', `${Math.round(N_CALLS / callTime).toLocaleString('en')} calls/s`, '>= 300,000'],
  ['batched void extension calls', `${Math.round(N_CALLS / extTime).toLocaleString('en')} calls/s`, ''],
  ['extension round trip (getQueryEXT)', `${(extTripTime / N_EXT_TRIPS * 1e6).toFixed(1)} us`, ''],
  ['batched uniformMatrix4fv', `${Math.round(N_MATRIX / matrixTime).toLocaleString('en')} calls/s`, ''],
  ['round trip (getError)', `${(tripTime / N_TRIPS * 1e6).toFixed(1)} us`, '<= 30'],
  ['bufferData 64 MiB', `${Math.round(data.length / MB / uploadTime)} MB/s`, '>= 500'],
  ['readPixels 512x512 RGBA', `${Math.round(pixels.length * N_READS / MB / readTime)} MB/s`, '>= 500']
]
const os = require('os')
console.log(`${os.cpus().length} CPUs, load average ${os.loadavg().map(v => v.toFixed(1)).join(' ')}`)
for (const [what, value, target] of rows) {
  console.log(`${what.padEnd(34)} ${value.padStart(18)}   ${target ? 'target ' + target : ''}`)
}
