'use strict'
// TexImageSource (the 6-argument texImage2D / 7-argument texSubImage2D) as pixels.
//
// A source is, in this order:
//  * an object with a method under Symbol.for('pywebgl.pixels') (a pywebgl context has one;
//    the page runtime puts one on its <img> and <canvas> elements),
//  * anything a function registered with registerImageSource(fn) converts (fn(source)
//    returns pixels or undefined),
//  * ImageData-like: {width, height, data} with data a Uint8ClampedArray or Uint8Array.
// Pixels are {width, height, data}: straight (non-premultiplied) RGBA, top row first.  Python
// applies UNPACK_FLIP_Y_WEBGL, UNPACK_PREMULTIPLY_ALPHA_WEBGL and the format conversion,
// except to pixels marked {asGiven: true} (an ImageBitmap's: already oriented and
// premultiplied or not as it was created), which only get the format conversion.

const { bufferClass } = require('./convert')

const PIXELS = Symbol.for('pywebgl.pixels')
const hooks = []

function registerImageSource (fn) {
  if (typeof fn !== 'function') throw new TypeError('registerImageSource needs a function')
  hooks.push(fn)
}

function asPixels (src) {
  if (src !== null && (typeof src === 'object' || typeof src === 'function')) {
    if (typeof src[PIXELS] === 'function') return src[PIXELS]()
    for (const fn of hooks) {
      const r = fn(src)
      if (r) return r
    }
    return src
  }
  return null
}

// The wire text of a TexImageSource argument: "[blob,width,height]", then ",1" for pixels
// uploaded as given, then the context's unpackColorSpace when it is not sRGB (the pixels are
// sRGB; Python converts them: pywebgl/webgl/color_spaces.py)
function sourceArg (s, src, name, gl) {
  const px = asPixels(src)
  const what = `Failed to execute '${name}' on 'WebGLRenderingContext'`
  if (!px || typeof px !== 'object') {
    throw new TypeError(`${what}: the source is not an ImageData, image or canvas`)
  }
  const w = px.width >>> 0
  const h = px.height >>> 0
  const cls = bufferClass(px.data)
  if ((cls !== 'Uint8ClampedArray' && cls !== 'Uint8Array') || px.data.length < w * h * 4 ||
      typeof px.width !== 'number' || typeof px.height !== 'number') {
    throw new TypeError(`${what}: the source is not an ImageData, image or canvas`)
  }
  const d = px.data
  const bytes = new Uint8Array(d.buffer, d.byteOffset, w * h * 4)
  // an ImageBitmap's pixels are uploaded as given (WebGL 1.0 section 5.14.8: no unpack flip,
  // premultiply or colour conversion)
  const space = gl && !px.asGiven ? gl.unpackColorSpace : 'srgb'
  const tail = space !== 'srgb' ? `,${px.asGiven ? 1 : 0},${JSON.stringify(space)}` : (px.asGiven ? ',1' : '')
  return `[${s.bridge.blob(bytes, 2)},${w},${h}${tail}]`
}

// Whether `src` converts to the IDL's TexImageSource, without reading its pixels: what a lost
// context checks before returning (WebGL 1.0 section 5.15.2: the arguments are converted,
// then the call does nothing).  Elements count by tag (an <img> or <video> that shows
// nothing yet is still one), as do ImageData-shaped objects and pixel sources.
function isTexImageSource (src) {
  if (src === null || typeof src !== 'object') return false
  if (typeof src[PIXELS] === 'function') return true
  const tag = typeof src.tagName === 'string' ? src.tagName.toUpperCase() : ''
  if (tag === 'IMG' || tag === 'CANVAS' || tag === 'VIDEO') return true
  const cls = bufferClass(src.data)
  return (cls === 'Uint8ClampedArray' || cls === 'Uint8Array') && typeof src.width === 'number'
}

// The TypeError texImage2D/texSubImage2D throw when isTexImageSource is false
function notASource (name) {
  return new TypeError(`Failed to execute '${name}' on 'WebGLRenderingContext': the source is not an ImageData, image or canvas`)
}

module.exports = { registerImageSource, sourceArg, asPixels, isTexImageSource, notASource, PIXELS }
