'use strict'
// window.createImageBitmap(image [, sx, sy, sw, sh] [, options]) and window.ImageBitmap (HTML
// "createImageBitmap" and "cropped to the source rectangle with formatting"), for the
// conformance window and the page runtime alike.
//
// Sources: a decoded <img>, a <canvas> (2D or WebGL: what it shows), ImageData, an open
// ImageBitmap, a Blob (decoded in a later task), and a <video> or OffscreenCanvas that gives
// pixels through Symbol.for('pywebgl.pixels').  The source's pixels are copied when the call
// is made (the Blob's once read); the promise resolves in a later task, never synchronously.
// Every source but an ImageBitmap is straight alpha; the bitmap records whether its copy was
// premultiplied (premultiplyAlpha "default" premultiplies, as Chromium does).

const { ImageBitmap, makeImageBitmap, bitmapState } = require('./image-bitmap')
const { bufferClass } = require('./convert')
const { premultiply, unpremultiply } = require('./alpha')

const PIXELS = Symbol.for('pywebgl.pixels')

const ENUMS = {
  imageOrientation: ['from-image', 'flipY', 'none'], // "none": the legacy name of "from-image"
  premultiplyAlpha: ['default', 'premultiply', 'none'],
  colorSpaceConversion: ['default', 'none'],
  resizeQuality: ['low', 'medium', 'high', 'pixelated'],
}
const SOURCE_TYPES = '(Blob or HTMLCanvasElement or HTMLImageElement or HTMLVideoElement or ' +
  'ImageBitmap or ImageData or OffscreenCanvas or SVGImageElement or VideoFrame)'

// Install window.ImageBitmap and window.createImageBitmap.
//  * decode(bytes): {width, height, data} straight RGBA of encoded image bytes (EXIF orientation
//    applied, as browsers show images), throwing if they are not an image;
//  * queueTask(what, fn): run fn in a later task of the window's event loop;
//  * blobBytes(blob): a Promise of the blob's bytes.
function installCreateImageBitmap (window, { decode, queueTask, blobBytes }) {
  window.ImageBitmap = ImageBitmap
  const fail = (message) => `Failed to execute 'createImageBitmap' on 'Window': ${message}`
  const reject = (error) => window.Promise.reject(error)
  const typeError = (message) => new window.TypeError(fail(message))
  const domError = (message, name) => new window.DOMException(fail(message), name)

  window.createImageBitmap = function createImageBitmap (image, ...rest) {
    const n = arguments.length
    if (n < 1) return reject(typeError('1 argument required, but only 0 present.'))
    // WebIDL overloads: (image, options) and (image, sx, sy, sw, sh, options)
    if (n === 3 || n === 4) return reject(typeError(`Valid arities are: [1, 2, 5, 6], but ${n} arguments provided.`))
    const kind = sourceKind(window, image)
    if (kind === null) return reject(typeError(`The provided value is not of type '${SOURCE_TYPES}'.`))
    let crop = null
    let options
    try {
      if (n >= 5) {
        crop = rest.slice(0, 4).map(toLong)
        options = readOptions(rest[4], typeError)
      } else {
        options = readOptions(rest[0], typeError)
      }
    } catch (error) {
      return reject(error)
    }
    if (crop && crop[2] === 0) return reject(new window.RangeError(fail('The crop rect width is 0.')))
    if (crop && crop[3] === 0) return reject(new window.RangeError(fail('The crop rect height is 0.')))
    if (options.resizeWidth === 0 || options.resizeHeight === 0) {
      return reject(domError('The resize width or height is 0.', 'InvalidStateError'))
    }

    if (kind === 'blob') {
      return new window.Promise((resolve, rejectPromise) => {
        blobBytes(image).then((bytes) => queueTask('createImageBitmap(Blob)', () => {
          let pixels
          try {
            pixels = decode(bytes)
          } catch (error) {
            rejectPromise(domError('The source image could not be decoded.', 'InvalidStateError'))
            return
          }
          resolve(makeBitmap(pixels, false, crop, options))
        }), () => rejectPromise(domError('The source image could not be read.', 'InvalidStateError')))
      })
    }

    let bitmap
    try {
      const source = sourceSnapshot(image, kind)
      if (typeof source === 'string') return reject(domError(source, 'InvalidStateError'))
      bitmap = makeBitmap(source.pixels, source.premultiplied, crop, options)
    } catch (error) {
      // a promise-returning operation rejects rather than throws (WebIDL), whatever failed
      return reject(error)
    }
    return new window.Promise((resolve) => queueTask('createImageBitmap', () => resolve(bitmap)))
  }
}

// 'image' | 'canvas' | 'video' | 'bitmap' | 'imagedata' | 'blob' | 'offscreen', or null
// when `value` is none of the IDL's ImageBitmapSource types.
function sourceKind (window, value) {
  if (value === null || typeof value !== 'object') return null
  if (bitmapState(value)) return 'bitmap'
  // by class tag, so a Blob (or File) of another window of the page counts too
  const tag = Object.prototype.toString.call(value)
  if (tag === '[object Blob]' || tag === '[object File]') return 'blob'
  const element = typeof value.localName === 'string' && value.nodeType === 1 ? value.localName : ''
  if (element === 'img') return 'image'
  if (element === 'canvas') return 'canvas'
  if (element === 'video') return 'video'
  const cls = value.constructor && value.constructor.name
  if (cls === 'ImageData' && Number.isInteger(value.width) && bufferClass(value.data) === 'Uint8ClampedArray') {
    return 'imagedata'
  }
  if ((cls === 'OffscreenCanvas' || cls === 'VideoFrame') && typeof value[PIXELS] === 'function') return 'offscreen'
  return null
}

// {pixels, premultiplied} copied from a source now, or the InvalidStateError message when the
// source has nothing to give (HTML "check the usability of the image argument").
function sourceSnapshot (image, kind) {
  if (kind === 'bitmap') {
    const state = bitmapState(image)
    if (state.closed) return 'The image source is detached.'
    return { pixels: state.pixels, premultiplied: state.premultiplied }
  }
  if (kind === 'image' && !(image.complete && image.naturalWidth > 0 && image.naturalHeight > 0)) {
    return 'The image element contains no image data (it is not loaded, or broken).'
  }
  if (kind === 'imagedata') {
    if (image.data.buffer.byteLength === 0 && image.width * image.height > 0) return 'The ImageData is detached.'
    return { pixels: image, premultiplied: false }
  }
  const pixels = typeof image[PIXELS] === 'function' ? image[PIXELS]() : null
  if (!pixels || !(pixels.width > 0) || !(pixels.height > 0)) {
    return kind === 'video'
      ? 'The provided element has not retrieved data.'
      : `The image source has a zero width or height${kind === 'image' ? ' (not decoded)' : ''}.`
  }
  return { pixels, premultiplied: Boolean(pixels.premultiplied) }
}

// WebIDL `long`
function toLong (value) {
  const n = Number(value)
  return Number.isFinite(n) ? Math.trunc(n) | 0 : 0
}

// The ImageBitmapOptions dictionary; TypeError for a non-object or an unknown enum value.
function readOptions (value, typeError) {
  const out = { imageOrientation: 'from-image', premultiplyAlpha: 'default', colorSpaceConversion: 'default',
    resizeWidth: undefined, resizeHeight: undefined, resizeQuality: 'low' }
  if (value === undefined || value === null) return out
  if (typeof value !== 'object' && typeof value !== 'function') {
    throw typeError("The provided value is not of type 'ImageBitmapOptions'.")
  }
  for (const [name, allowed] of Object.entries(ENUMS)) {
    const member = value[name]
    if (member === undefined) continue
    const text = String(member)
    if (!allowed.includes(text)) {
      throw typeError(`Failed to read the '${name}' property from 'ImageBitmapOptions': The provided value '${text}' is not a valid enum value of type ${name === 'imageOrientation' ? 'ImageOrientation' : name[0].toUpperCase() + name.slice(1)}.`)
    }
    out[name] = text
  }
  for (const name of ['resizeWidth', 'resizeHeight']) {
    const member = value[name]
    if (member === undefined) continue
    // [EnforceRange] unsigned long
    const n = Number(member)
    if (!Number.isFinite(n) || Math.trunc(n) < 0 || Math.trunc(n) > 0xffffffff) {
      throw typeError(`Failed to read the '${name}' property from 'ImageBitmapOptions': Value is outside the 'unsigned long' value range.`)
    }
    out[name] = Math.trunc(n)
  }
  return out
}

// HTML "cropped to the source rectangle with formatting": the crop rectangle (outside the
// source: transparent black), the resize, the vertical flip for imageOrientation "flipY",
// then the alpha made premultiplied or not as premultiplyAlpha asks.
function makeBitmap (pixels, premultiplied, crop, options) {
  let [sx, sy, sw, sh] = crop || [0, 0, pixels.width, pixels.height]
  if (sw < 0) { sx += sw; sw = -sw }
  if (sh < 0) { sy += sh; sh = -sh }
  let { resizeWidth: dw, resizeHeight: dh } = options
  if (dw === undefined && dh === undefined) {
    dw = sw
    dh = sh
  } else if (dh === undefined) {
    dh = Math.ceil(sh * dw / sw)
  } else if (dw === undefined) {
    dw = Math.ceil(sw * dh / sh)
  }
  const flip = options.imageOrientation === 'flipY'
  let out = copyRect(pixels, sx, sy, sw, sh, flip)
  if (dw !== sw || dh !== sh) {
    // filtered in premultiplied form, so transparent texels lend no colour to their neighbours
    if (!premultiplied) premultiply(out.data)
    premultiplied = true
    out = resample(out, dw, dh, options.resizeQuality === 'pixelated')
  }
  const wantPremultiplied = options.premultiplyAlpha !== 'none'
  if (wantPremultiplied && !premultiplied) premultiply(out.data)
  else if (!wantPremultiplied && premultiplied) unpremultiply(out.data)
  return makeImageBitmap(out, { premultiplied: wantPremultiplied })
}

// The sw x sh rectangle at (sx, sy) of `pixels` (rows bottom-first when `flip`), pixels
// outside the source transparent black.
function copyRect (pixels, sx, sy, sw, sh, flip) {
  const data = new Uint8ClampedArray(sw * sh * 4)
  const x0 = Math.max(sx, 0)
  const x1 = Math.min(sx + sw, pixels.width)
  if (x1 > x0) {
    const src = pixels.data
    for (let row = 0; row < sh; row++) {
      const y = sy + row
      if (y < 0 || y >= pixels.height) continue
      const to = ((flip ? sh - 1 - row : row) * sw + (x0 - sx)) * 4
      data.set(src.subarray((y * pixels.width + x0) * 4, (y * pixels.width + x1) * 4), to)
    }
  }
  return { width: sw, height: sh, data }
}

// `pixels` scaled to dw x dh: nearest texel ("pixelated") or bilinear between texel centres.
function resample (pixels, dw, dh, nearest) {
  const { width: sw, height: sh, data: src } = pixels
  const data = new Uint8ClampedArray(dw * dh * 4)
  const at = (x, y, c) => src[(y * sw + x) * 4 + c]
  for (let y = 0; y < dh; y++) {
    const v = (y + 0.5) * sh / dh - 0.5
    const y0 = Math.min(Math.max(Math.floor(v), 0), sh - 1)
    const y1 = Math.min(y0 + 1, sh - 1)
    const fy = nearest ? 0 : Math.min(Math.max(v - y0, 0), 1)
    const yn = Math.min(Math.floor((y + 0.5) * sh / dh), sh - 1)
    for (let x = 0; x < dw; x++) {
      const o = (y * dw + x) * 4
      const u = (x + 0.5) * sw / dw - 0.5
      if (nearest) {
        const xn = Math.min(Math.floor((x + 0.5) * sw / dw), sw - 1)
        for (let c = 0; c < 4; c++) data[o + c] = at(xn, yn, c)
        continue
      }
      const x0 = Math.min(Math.max(Math.floor(u), 0), sw - 1)
      const x1 = Math.min(x0 + 1, sw - 1)
      const fx = Math.min(Math.max(u - x0, 0), 1)
      for (let c = 0; c < 4; c++) {
        const top = at(x0, y0, c) * (1 - fx) + at(x1, y0, c) * fx
        const bottom = at(x0, y1, c) * (1 - fx) + at(x1, y1, c) * fx
        data[o + c] = top * (1 - fy) + bottom * fy
      }
    }
  }
  return { width: dw, height: dh, data }
}

module.exports = { installCreateImageBitmap, makeBitmap, readOptions }
