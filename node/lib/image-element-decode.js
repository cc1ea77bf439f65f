'use strict'
// HTMLImageElement.prototype.decode() (HTML "decode()"): a promise that resolves once the
// image is loaded and decoded, and rejects with an EncodingError DOMException when it is
// broken (no src, a missing file, bytes that are not an image) or its src changes before it
// has loaded.  Works on any window whose <img> keeps `complete`, `naturalWidth` and the
// load/error events as HTML does (the conformance window and the page runtime both do).

// `queueTask(what, fn)` runs fn in a later task of the window's event loop.
function installImageDecode (window, queueTask) {
  const encodingError = () => new window.DOMException(
    "Failed to execute 'decode' on 'HTMLImageElement': The source image cannot be decoded.", 'EncodingError')

  window.HTMLImageElement.prototype.decode = function decode () {
    const img = this
    return new window.Promise((resolve, reject) => {
      const settle = () => {
        if (img.naturalWidth > 0 && img.naturalHeight > 0) resolve()
        else reject(encodingError())
      }
      if (img.complete) {
        // already settled: answer in a later task, as the load would have
        queueTask('HTMLImageElement.decode', settle)
        return
      }
      const src = img.src
      const done = (event) => {
        img.removeEventListener('load', done)
        img.removeEventListener('error', done)
        if (img.src !== src) reject(encodingError())
        else if (event.type === 'load') settle()
        else reject(encodingError())
      }
      img.addEventListener('load', done)
      img.addEventListener('error', done)
    })
  }
}

module.exports = { installImageDecode }
