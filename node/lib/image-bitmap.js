'use strict'
// ImageBitmap (HTML "ImageBitmap"): a bitmap whose pixels were oriented and premultiplied (or
// not) once, when it was made, and are uploaded by texImage2D/texSubImage2D exactly as they are
// (WebGL 1.0 section 5.14.8 ignores UNPACK_FLIP_Y_WEBGL, UNPACK_PREMULTIPLY_ALPHA_WEBGL and
// UNPACK_COLORSPACE_CONVERSION_WEBGL for one). Pages cannot construct one; makeImageBitmap is
// what createImageBitmap and OffscreenCanvas.transferToImageBitmap use.
//
// The pixels are {width, height, data}: RGBA bytes, top row first; `premultiplied` says whether
// the colour channels were multiplied by alpha (drawImage of the bitmap undoes that).

const PIXELS = Symbol.for('pywebgl.pixels')
const BITMAP = Symbol('pywebgl.imageBitmap')
const TOKEN = Symbol('pywebgl.imageBitmapToken')

class ImageBitmap {
  constructor (token, pixels, premultiplied) {
    if (token !== TOKEN) throw new TypeError('Illegal constructor')
    this[BITMAP] = { pixels, premultiplied: Boolean(premultiplied), closed: false }
  }

  get width () { return this[BITMAP].closed ? 0 : this[BITMAP].pixels.width }
  get height () { return this[BITMAP].closed ? 0 : this[BITMAP].pixels.height }

  // HTML "close()": the bitmap's data is released; width and height read 0 from then on.
  close () {
    const bitmap = this[BITMAP]
    bitmap.closed = true
    bitmap.pixels = { width: 0, height: 0, data: new Uint8ClampedArray(0) }
  }

  // The pixel hook: as given to texImage2D (asGiven), never flipped or premultiplied again.
  [PIXELS] () {
    const { pixels } = this[BITMAP]
    return { width: pixels.width, height: pixels.height, data: pixels.data, asGiven: true }
  }
}

// A new ImageBitmap owning `pixels` ({width, height, data: Uint8ClampedArray RGBA}).
function makeImageBitmap (pixels, { premultiplied = false } = {}) {
  return new ImageBitmap(TOKEN, pixels, premultiplied)
}

// {pixels, premultiplied, closed} of a bitmap, or null if `value` is not one.
function bitmapState (value) {
  return value instanceof ImageBitmap ? value[BITMAP] : null
}

module.exports = { ImageBitmap, makeImageBitmap, bitmapState }
