'use strict'
// window.fetch(url) for pages that load local files: file: URLs (relative ones against the
// page) and data: URLs; any other URL rejects with TypeError "Failed to fetch", as fetch does
// on a network error.  The Response (Fetch standard, the part pages use): ok, status,
// statusText, url, headers.get/has, bodyUsed, body, arrayBuffer(), blob() (a window Blob whose
// type is the file's MIME type), text(), json().  The request completes as a later task.
//
// jsdom's Blob has no arrayBuffer()/text()/bytes() (File API); installBlobReading adds them.

const { implForWrapper } = require('jsdom/lib/jsdom/living/generated/utils.js')

const TYPES = {
  '.json': 'application/json', '.txt': 'text/plain', '.html': 'text/html', '.js': 'text/javascript',
  '.png': 'image/png', '.gif': 'image/gif', '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg',
  '.webp': 'image/webp', '.bmp': 'image/bmp', '.svg': 'image/svg+xml', '.ico': 'image/x-icon',
  '.mp4': 'video/mp4', '.webm': 'video/webm', '.ogv': 'video/ogg', '.ogg': 'audio/ogg',
  '.glsl': 'text/plain', '.vert': 'text/plain', '.frag': 'text/plain', '.obj': 'text/plain',
}

// The MIME type of a URL: a data: URL's own, else by the file's extension.
function contentType (url) {
  const data = /^data:([^,;]*)/i.exec(url)
  if (data) return data[1] ? data[1].toLowerCase() : 'text/plain'
  const match = /(\.[A-Za-z0-9]+)(?:[?#].*)?$/.exec(url)
  return (match && TYPES[match[1].toLowerCase()]) || 'application/octet-stream'
}

// A Promise (of the window) of a Blob's bytes as a Buffer.
function blobBytes (window, blob) {
  return new window.Promise((resolve) => resolve(Buffer.from(implForWrapper(blob)._buffer)))
}

function toArrayBuffer (window, bytes) {
  const out = new window.ArrayBuffer(bytes.length)
  new window.Uint8Array(out).set(bytes)
  return out
}

// Blob.prototype.arrayBuffer(), text() and bytes() (File API "read operation"), when missing.
function installBlobReading (window) {
  const proto = window.Blob.prototype
  const methods = {
    arrayBuffer () { return blobBytes(window, this).then((bytes) => toArrayBuffer(window, bytes)) },
    text () { return blobBytes(window, this).then((bytes) => bytes.toString('utf8')) },
    bytes () { return blobBytes(window, this).then((bytes) => new window.Uint8Array(toArrayBuffer(window, bytes))) },
  }
  for (const [name, fn] of Object.entries(methods)) {
    if (typeof proto[name] !== 'function') {
      Object.defineProperty(proto, name, { configurable: true, writable: true, value: fn })
    }
  }
}

// `read(url)`: the bytes behind an absolute URL (throws for a missing file or a URL that is not
// local); `queueTask(what, fn)`: run fn in a later task; `report(message)`: why a fetch failed.
function makeFetch (window, { read, queueTask, report = () => {} }) {
  class Response {
    constructor (bytes, url) {
      this._bytes = bytes
      this.url = url
      this.ok = true
      this.status = 200
      this.statusText = 'OK'
      this.redirected = false
      this.type = 'basic'
      this.bodyUsed = false
      const fields = new Map([['content-type', contentType(url)], ['content-length', String(bytes.length)]])
      this.headers = {
        get: (name) => fields.get(String(name).toLowerCase()) ?? null,
        has: (name) => fields.has(String(name).toLowerCase()),
        forEach: (fn) => fields.forEach((value, key) => fn(value, key)),
      }
    }

    _take () {
      if (this.bodyUsed) {
        return window.Promise.reject(new window.TypeError("Failed to execute on 'Response': body stream already read"))
      }
      this.bodyUsed = true
      return window.Promise.resolve(this._bytes)
    }

    // the body as a ReadableStream of one chunk (Node's: jsdom has no streams); reading it
    // uses the body up, as the other readers do
    get body () {
      if (!this._stream) {
        const response = this
        this._stream = new ReadableStream({
          pull (controller) {
            if (!response.bodyUsed) {
              response.bodyUsed = true
              controller.enqueue(new window.Uint8Array(toArrayBuffer(window, response._bytes)))
            }
            controller.close()
          },
        })
      }
      return this._stream
    }

    text () { return this._take().then((b) => b.toString('utf8')) }
    json () { return this.text().then((t) => window.JSON.parse(t)) }
    arrayBuffer () { return this._take().then((b) => toArrayBuffer(window, b)) }
    blob () { return this._take().then((b) => new window.Blob([b], { type: this.headers.get('content-type') })) }
  }

  return function fetch (input) {
    if (arguments.length < 1) {
      return window.Promise.reject(new window.TypeError("Failed to execute 'fetch' on 'Window': 1 argument required, but only 0 present."))
    }
    let url
    try {
      url = new URL(String(input && typeof input === 'object' && 'url' in input ? input.url : input), window.document.URL).href
    } catch {
      return window.Promise.reject(new window.TypeError(`Failed to execute 'fetch' on 'Window': Failed to parse URL from ${String(input)}`))
    }
    return new window.Promise((resolve, reject) => {
      queueTask(`fetch ${url}`, () => {
        let bytes
        try {
          bytes = read(url)
        } catch (error) {
          report(`fetch failed: ${error.message}`)
          reject(new window.TypeError('Failed to fetch'))
          return
        }
        resolve(new Response(bytes, url))
      })
    })
  }
}

module.exports = { blobBytes, contentType, installBlobReading, makeFetch }
