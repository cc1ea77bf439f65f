'use strict'
// WebCodecs ImageDecoder and the VideoFrame it yields, for still images: the bytes (a
// BufferSource, or a ReadableStream such as a fetch Response's body) are decoded by Pillow
// (the window's image decoder: first frame, EXIF orientation applied), and decode() gives
// {image: VideoFrame, complete: true}.  A VideoFrame is a TexImageSource and an
// ImageBitmapSource through Symbol.for('pywebgl.pixels').  Animated images show their first
// frame only: every track has frameCount 1, and a later frameIndex is a RangeError.

const { bufferClass, bytesOf } = require('./convert')

const PIXELS = Symbol.for('pywebgl.pixels')
const TOKEN = Symbol('pywebgl.videoFrameToken') // pages cannot construct frames here
const TYPES = ['image/png', 'image/jpeg', 'image/gif', 'image/webp', 'image/bmp', 'image/x-icon']

// `decode(bytes)`: {width, height, data} straight RGBA, throwing if the bytes are no image;
// `queueTask(what, fn)`: run fn in a later task of the window.
function installImageDecoder (window, { decode, queueTask }) {
  const fail = (cls, what, message) => `Failed to ${what} '${cls}': ${message}`

  class VideoFrame {
    constructor (token, pixels, timestamp) {
      if (token !== TOKEN) {
        throw new window.TypeError(fail('VideoFrame', 'construct', 'only an ImageDecoder makes frames here.'))
      }
      this._pixels = { width: pixels.width, height: pixels.height, data: pixels.data }
      this._closed = false
      this.timestamp = timestamp
      this.duration = null
    }

    get format () { return this._closed ? null : 'RGBA' }
    get codedWidth () { return this._closed ? 0 : this._pixels.width }
    get codedHeight () { return this._closed ? 0 : this._pixels.height }
    get displayWidth () { return this.codedWidth }
    get displayHeight () { return this.codedHeight }
    get visibleRect () {
      return this._closed ? null : { x: 0, y: 0, width: this.codedWidth, height: this.codedHeight }
    }

    clone () {
      if (this._closed) throw new window.DOMException(fail('VideoFrame', "execute 'clone' on", 'the frame is closed.'), 'InvalidStateError')
      return new VideoFrame(TOKEN, this._pixels, this.timestamp)
    }

    close () {
      this._closed = true
      this._pixels = { width: 0, height: 0, data: new Uint8Array(0) }
    }

    [PIXELS] () { return this._pixels }
  }

  class ImageDecoder {
    constructor (init) {
      const error = (message) => new window.TypeError(fail('ImageDecoder', 'construct', message))
      if (init === null || typeof init !== 'object') throw error('1 argument (an ImageDecoderInit) required.')
      if (init.type === undefined) throw error('required member type is undefined.')
      if (init.data === undefined) throw error('required member data is undefined.')
      this.type = String(init.type)
      this.complete = false
      this._closed = false
      const data = init.data
      let bytes
      if (data !== null && typeof data === 'object' && typeof data.getReader === 'function') {
        bytes = readStream(data)
      } else {
        const cls = bufferClass(data)
        if (cls === null) throw error("member data is not of type '(AllowSharedBufferSource or ReadableStream)'.")
        bytes = Promise.resolve(Buffer.from(bytesOf(data, cls)[0]))
      }
      // decoded in a later task once all the bytes are there; a failure rejects every decode()
      this._frame = new window.Promise((resolve, reject) => {
        bytes.then((buffer) => queueTask('ImageDecoder', () => {
          try {
            const pixels = decode(buffer)
            this.complete = true
            resolve(pixels)
          } catch (decodeError) {
            reject(new window.DOMException(fail('ImageDecoder', "execute 'decode' on", 'the image could not be decoded.'), 'EncodingError'))
          }
        }), () => reject(new window.DOMException(fail('ImageDecoder', 'read data for', 'the stream failed.'), 'NotReadableError')))
      })
      this._frame.catch(() => {}) // reported through decode(), completed and tracks.ready
      this.completed = this._frame.then(() => undefined)
      this.completed.catch(() => {})
      const track = { animated: false, frameCount: 1, repetitionCount: 0, selected: true }
      const tracks = [track]
      tracks.ready = this._frame.then(() => undefined)
      tracks.ready.catch(() => {})
      tracks.selectedIndex = 0
      tracks.selectedTrack = track
      this.tracks = tracks
    }

    decode (options = {}) {
      if (this._closed) {
        return window.Promise.reject(new window.DOMException(fail('ImageDecoder', "execute 'decode' on", 'the decoder is closed.'), 'InvalidStateError'))
      }
      const frameIndex = options && options.frameIndex !== undefined ? Number(options.frameIndex) >>> 0 : 0
      return this._frame.then((pixels) => {
        if (frameIndex !== 0) {
          throw new window.RangeError(fail('ImageDecoder', "execute 'decode' on", `frame index ${frameIndex} is out of range (1 frame).`))
        }
        return { image: new VideoFrame(TOKEN, pixels, 0), complete: true }
      })
    }

    reset () {}

    close () { this._closed = true }

    static isTypeSupported (type) {
      return window.Promise.resolve(TYPES.includes(String(type).toLowerCase()))
    }
  }

  window.VideoFrame = VideoFrame
  window.ImageDecoder = ImageDecoder
}

// All the chunks of a ReadableStream of bytes, as one Buffer.
async function readStream (stream) {
  const reader = stream.getReader()
  const chunks = []
  for (;;) {
    const { done, value } = await reader.read()
    if (done) break
    const cls = bufferClass(value)
    if (cls === null) throw new TypeError('ImageDecoder: the stream gave a chunk that is not bytes')
    chunks.push(Buffer.from(bytesOf(value, cls)[0]))
  }
  return Buffer.concat(chunks)
}

module.exports = { installImageDecoder }
