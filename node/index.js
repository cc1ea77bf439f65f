'use strict'
// pywebgl for Node.js: headless-gl's API (`const gl = require('gl')(width, height, options)`)
// backed by pywebgl's software WebGL running in a Python child process (lib/bridge.js).

const { getBridge, bridgePid, BridgeError } = require('./lib/bridge')
const { WebGLRenderingContext, newContext } = require('./lib/context')
const { classes } = require('./lib/objects')
const images = require('./lib/images')
const videos = require('./lib/videos')

const ATTRIBUTES = {
  alpha: true,
  depth: true,
  stencil: false,
  antialias: true,
  premultipliedAlpha: true,
  preserveDrawingBuffer: false,
  preferLowPowerToHighPerformance: false,
  failIfMajorPerformanceCaveat: false
}
const OP_CREATE = -2

function flag (options, name) {
  if (!options || typeof options !== 'object' || !(name in options)) return ATTRIBUTES[name]
  return !!options[name]
}

// createContext(width, height, attributes?, {canvas}?) -> WebGLRenderingContext | null
function createContext (width, height, options, host) {
  width = width | 0
  height = height | 0
  if (!(width > 0 && height > 0)) return null
  const attrs = {}
  for (const name of Object.keys(ATTRIBUTES)) attrs[name] = flag(options, name)
  if (options && typeof options === 'object' && typeof options.powerPreference === 'string') {
    attrs.powerPreference = options.powerPreference
  }
  let bridge
  try {
    bridge = getBridge()
  } catch (e) {
    const reason = e instanceof BridgeError ? e.message : String(e && e.stack)
    process.stderr.write(`pywebgl: createContext failed: ${reason}\n`)
    return null
  }
  const id = bridge.nextId++
  bridge.select(id)
  bridge.text += `,${OP_CREATE},${id},${width},${height},${JSON.stringify(attrs)}`
  const r = bridge.send(true)
  if (!r || !r.r) {
    process.stderr.write(`pywebgl: createContext failed: ${bridge.deathReason || 'no context'}\n`)
    return null
  }
  const info = r.r
  const canvas = host && typeof host === 'object' ? host.canvas : undefined
  const gl = newContext(bridge, id, info.w, info.h, info.attrs, info.ext, canvas)
  bridge.contexts.set(id, gl)
  return gl
}

// Ask Python to decode image file bytes (PNG, JPEG, GIF, ...) with Pillow:
// {width, height, data: Uint8Array straight RGBA, top row first, svg: true for an SVG};
// throws Error if it cannot. `size` ({width, height}) rasterizes an SVG at that size.
function decodeImage (bytes, size) {
  const { bufferClass, bytesOf } = require('./lib/convert')
  const cls = bufferClass(bytes)
  if (cls === null) throw new TypeError('decodeImage needs an ArrayBuffer or a typed array')
  const bridge = getBridge()
  const [view] = bytesOf(bytes, cls)
  const blob = bridge.blob(view, 2)
  const sized = size && size.width > 0 && size.height > 0
  bridge.text += `,-6,${blob}` + (sized ? `,${size.width >>> 0},${size.height >>> 0}` : ',0,0')
  const r = bridge.send(true)
  if (!r) throw new Error(`decodeImage: ${bridge.deathReason}`)
  if (r.r.error) throw new Error(r.r.error)
  return { width: r.r.w, height: r.r.h, data: new Uint8Array(bridge.replyBlobs[r.r.px]), svg: Boolean(r.r.svg) }
}

// Ask Python to draw a 2D canvas's text (pywebgl/pages/text.py): `request` is {text, font:
// {families, size, bold, italic}}; returns {w, h, left, top, metrics, mask: Uint8Array
// coverage w*h, rows top-down}; throws Error if it cannot.
function rasterizeText (request) {
  const bridge = getBridge()
  bridge.text += `,-12,${JSON.stringify(JSON.stringify(request))}`
  const r = bridge.send(true)
  if (!r) throw new Error(`rasterizeText: ${bridge.deathReason}`)
  if (r.r.error) throw new Error(r.r.error)
  const { px, ...header } = r.r
  return { ...header, mask: new Uint8Array(bridge.replyBlobs[px]) }
}

module.exports = createContext
module.exports.createContext = createContext
module.exports.WebGLRenderingContext = WebGLRenderingContext
// the interface object only (constants): createContext makes WebGL 1 contexts
module.exports.WebGL2RenderingContext = require('./lib/webgl2-interface').WebGL2RenderingContext
module.exports.registerImageSource = images.registerImageSource
module.exports.decodeImage = decodeImage
module.exports.videoSupport = videos.videoSupport
module.exports.openVideo = videos.openVideo
module.exports.videoFrame = videos.videoFrame
module.exports.closeVideo = videos.closeVideo
module.exports.rasterizeText = rasterizeText
module.exports.bridgePid = bridgePid
for (const [name, cls] of Object.entries(classes)) module.exports[name] = cls
