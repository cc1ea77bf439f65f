'use strict';
// XMLHttpRequest for local files (the lessons load world.txt, Teapot.json and macbook.json
// this way; fetch() is ../fetch.js).  A request completes as a task of the page's task queue (so it has
// finished before the scenario's first action, with the clock frozen); a file that is missing
// or a URL that is not local completes with a network error (status 0, readyState 4, `error`
// event), and the reason is reported on stderr.
//
// XHR states and events as the XHR standard orders them: open() -> OPENED (readystatechange);
// send() -> later HEADERS_RECEIVED, LOADING, DONE with readystatechange for each, then `load`
// and `loadend` (or `error` and `loadend`).  Synchronous requests (open(..., false)) complete
// inside send().

const { readLocal } = require('./resources');
const { contentType } = require('../fetch');

function makeXMLHttpRequest(window, runtime) {
  const { Event, ProgressEvent } = window;

  class XMLHttpRequest {
    constructor() {
      this.readyState = 0;
      this.status = 0;
      this.statusText = '';
      this.responseType = '';
      this.responseURL = '';
      this.timeout = 0;
      this.withCredentials = false;
      this.onreadystatechange = null;
      this.onload = null;
      this.onerror = null;
      this.onloadend = null;
      this.onloadstart = null;
      this.onprogress = null;
      this.onabort = null;
      this.ontimeout = null;
      this._listeners = new Map();
      this._bytes = null;
      this._method = 'GET';
      this._url = '';
      this._async = true;
      this._sent = false;
      this._aborted = false;
      this._mime = null;
    }

    open(method, url, async = true) {
      this._method = String(method).toUpperCase();
      this._url = new URL(String(url), window.document.URL).href;
      this._async = async !== false;
      this._sent = false;
      this._aborted = false;
      this._bytes = null;
      this.status = 0;
      this.statusText = '';
      this._setState(1);
    }

    setRequestHeader() {}
    overrideMimeType(mime) { this._mime = String(mime); }

    getResponseHeader(name) {
      if (this.readyState < 2 || this.status === 0) return null;
      if (String(name).toLowerCase() === 'content-type') return this._mime || contentType(this._url);
      if (String(name).toLowerCase() === 'content-length') return String(this._bytes.length);
      return null;
    }

    getAllResponseHeaders() {
      if (this.readyState < 2 || this.status === 0) return '';
      return `content-length: ${this._bytes.length}\r\ncontent-type: ${this.getResponseHeader('content-type')}\r\n`;
    }

    send() {
      if (this.readyState !== 1 || this._sent) {
        throw new window.DOMException("Failed to execute 'send' on 'XMLHttpRequest': The object's state must be OPENED.", 'InvalidStateError');
      }
      this._sent = true;
      if (!this._async) {
        this._complete();
        return;
      }
      this._fire('loadstart', true);
      runtime.queueResource(`XMLHttpRequest ${this._url}`, () => this._complete());
    }

    abort() {
      if (this._sent && this.readyState !== 4) {
        this._aborted = true;
        this._sent = false;
        this._setState(4);
        this._fire('abort', true);
        this._fire('loadend', true);
      }
      this.readyState = 0;
    }

    _complete() {
      if (this._aborted) return;
      let bytes = null;
      try {
        bytes = readLocal(this._url, window.document.URL);
      } catch (error) {
        runtime.report(`XMLHttpRequest failed: ${error.message}`);
      }
      this.responseURL = this._url;
      if (bytes === null) {
        this._setState(4);
        this._fire('error', true);
        this._fire('loadend', true);
        return;
      }
      this._bytes = bytes;
      this.status = 200;
      this.statusText = 'OK';
      this._setState(2);
      this._setState(3);
      this._setState(4);
      this._fire('load', true);
      this._fire('loadend', true);
    }

    get responseText() {
      if (this.responseType !== '' && this.responseType !== 'text') {
        throw new window.DOMException("The value is only accessible if the object's 'responseType' is '' or 'text'.", 'InvalidStateError');
      }
      return this._bytes && this.readyState >= 3 ? this._bytes.toString('utf8') : '';
    }

    get response() {
      if (this.readyState !== 4 || this._bytes === null) {
        return this.responseType === '' || this.responseType === 'text' ? this.responseText : null;
      }
      switch (this.responseType) {
        case 'json':
          try { return JSON.parse(this._bytes.toString('utf8')); } catch { return null; }
        case 'arraybuffer': {
          const out = new window.ArrayBuffer(this._bytes.length);
          new window.Uint8Array(out).set(this._bytes);
          return out;
        }
        case 'blob':
          return new window.Blob([this._bytes], { type: this.getResponseHeader('content-type') });
        case 'document':
          return new window.DOMParser().parseFromString(this._bytes.toString('utf8'), 'text/html');
        default:
          return this.responseText;
      }
    }

    get responseXML() { return null; }

    addEventListener(type, listener) {
      if (typeof listener !== 'function' && !(listener && typeof listener.handleEvent === 'function')) return;
      const list = this._listeners.get(type) || [];
      if (!list.includes(listener)) list.push(listener);
      this._listeners.set(type, list);
    }

    removeEventListener(type, listener) {
      const list = this._listeners.get(type);
      if (list) this._listeners.set(type, list.filter((l) => l !== listener));
    }

    dispatchEvent(event) {
      Object.defineProperty(event, 'target', { value: this, configurable: true });
      Object.defineProperty(event, 'currentTarget', { value: this, configurable: true });
      const handler = this[`on${event.type}`];
      if (typeof handler === 'function') runtime.guard(() => handler.call(this, event));
      for (const listener of [...(this._listeners.get(event.type) || [])]) {
        runtime.guard(() => (typeof listener === 'function' ? listener.call(this, event) : listener.handleEvent(event)));
      }
      return true;
    }

    _setState(state) {
      this.readyState = state;
      this._fire('readystatechange', false);
    }

    _fire(type, progress) {
      const n = this._bytes ? this._bytes.length : 0;
      const event = progress && ProgressEvent
        ? new ProgressEvent(type, { lengthComputable: n > 0, loaded: n, total: n })
        : new Event(type);
      this.dispatchEvent(event);
    }
  }
  for (const [name, value] of [['UNSENT', 0], ['OPENED', 1], ['HEADERS_RECEIVED', 2], ['LOADING', 3], ['DONE', 4]]) {
    XMLHttpRequest[name] = value;
    XMLHttpRequest.prototype[name] = value;
  }
  return XMLHttpRequest;
}

module.exports = { contentType, makeXMLHttpRequest };
