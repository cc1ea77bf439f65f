'use strict';
// <video> (and <audio>) playback for jsdom windows, which play no media themselves: HTML
// "Media elements" reduced to a local file decoded up front.  Used by the page runtime
// (page.js) and the conformance window (../conformance/video.js); they differ only in `host`:
//
//   host.decoder  {support() -> {ok, reason}, open(path) -> {id, width, height, duration, times},
//                  frame(id, index) -> {width, height, data}, close(id)}   (Python, PyAV)
//   host.localPath(url) -> a file path, or throws (pages load local files only)
//   host.queueTask(fn)  a task of the window's event loop
//   host.now()          the window's clock in ms (performance.now(): fake in the page runtime)
//   host.setTimer(fn, ms, endless) / host.clearTimer(handle): playback's timers (`endless` for
//                       a looping video, which would tick forever);
//   host.requestFrame(fn) (an animation frame)
//   host.report(message)  a reason worth saying once (a file that does not play)
//
// The element: src / <source> children (their `type` asked of canPlayType) / load(), the
// readyState and networkState steps with their events in HTML's order (loadstart,
// durationchange, loadedmetadata, loadeddata, canplay, [playing], canplaythrough), play() (a
// promise, resolved at "playing"), pause(), currentTime on the window's clock (seeking with
// seeking/timeupdate/seeked), loop (a seek to 0), ended, error (a MediaError), timeupdate
// every 250 ms while playing, requestVideoFrameCallback (at the next animation frame showing a
// frame not yet presented), and the pixels of the current frame behind
// Symbol.for('pywebgl.pixels') for texImage2D and drawImage.

const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');

const PIXELS = Symbol.for('pywebgl.pixels');
const STATE = Symbol('pywebgl.media');

const HAVE_NOTHING = 0;
const HAVE_METADATA = 1;
const HAVE_CURRENT_DATA = 2;
const HAVE_FUTURE_DATA = 3;
const HAVE_ENOUGH_DATA = 4;
const NETWORK_EMPTY = 0;
const NETWORK_IDLE = 1;
const NETWORK_LOADING = 2;
const NETWORK_NO_SOURCE = 3;
const TIMEUPDATE_MS = 250; // HTML: timeupdate every 15 to 250 ms during playback

// What the decoder (FFmpeg through PyAV) plays: containers and the codecs named in a type's
// `codecs` parameter (by the part before the first dot, RFC 6381).  Audio codecs are accepted
// and ignored (audio is never played).  HEVC is not claimed: FFmpeg decodes no HEVC alpha
// layer, and pages then pick their WebM <source>.
const PLAYABLE = {
  'video/mp4': ['avc1', 'avc3', 'vp09', 'mp4a', 'opus'],
  'video/webm': ['vp8', 'vp9', 'vp8.0', 'vp09', 'vorbis', 'opus'],
  'video/ogg': ['theora', 'vorbis', 'opus'],
  'audio/mp4': ['mp4a', 'opus'],
  'audio/webm': ['vorbis', 'opus'],
  'audio/ogg': ['vorbis', 'opus'],
};

// HTML canPlayType: "probably" when every listed codec is playable, "maybe" for a playable
// container without codecs, "" otherwise.
function canPlay(type) {
  const text = String(type);
  const [essence, ...params] = text.split(';');
  const codecsList = PLAYABLE[essence.trim().toLowerCase()];
  if (!codecsList) return '';
  const param = params.map((p) => p.trim()).find((p) => /^codecs\s*=/i.test(p));
  if (param === undefined) return 'maybe';
  const value = param.replace(/^codecs\s*=\s*/i, '').replace(/^"|"$/g, '');
  const codecs = value.split(',').map((c) => c.trim().toLowerCase()).filter(Boolean);
  if (codecs.length === 0) return 'maybe';
  const known = (codec) => codecsList.includes(codec) || codecsList.includes(codec.split('.')[0]);
  return codecs.every(known) ? 'probably' : '';
}

// The frame shown at `seconds`: the last whose presentation time is not after it (the first
// frame before any, as browsers show it at 0 when the stream starts late).
function frameIndexAt(times, seconds) {
  let lo = 0;
  let hi = times.length - 1;
  if (hi < 0 || seconds <= times[0]) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= seconds + 1e-9) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

// A data: URL's bytes go to a private temporary file that is removed once the decoder has
// it open (FFmpeg reads files by path).
function openDataURL(decoder, url) {
  const match = /^data:([^,]*?)(;base64)?,(.*)$/is.exec(url);
  if (!match) throw new Error('malformed data: URL');
  const bytes = match[2] ? Buffer.from(match[3], 'base64') : Buffer.from(decodeURIComponent(match[3]), 'latin1');
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'pywebgl-video-'));
  const file = path.join(dir, 'media');
  try {
    fs.writeFileSync(file, bytes, { mode: 0o600 });
    return decoder.open(file);
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

function installMedia(window, host) {
  const mediaProto = window.HTMLMediaElement.prototype;
  const videoProto = window.HTMLVideoElement.prototype;
  const elementProto = window.Element.prototype;
  const setAttribute = elementProto.setAttribute;
  const removeAttribute = elementProto.removeAttribute;
  const srcDescriptor = Object.getOwnPropertyDescriptor(mediaProto, 'src');
  let support = null;
  const decoderSupport = () => {
    if (support === null) support = host.decoder.support();
    return support;
  };

  class MediaError {
    constructor(code, message) {
      this.code = code;
      this.message = message;
    }
  }
  Object.assign(MediaError, { MEDIA_ERR_ABORTED: 1, MEDIA_ERR_NETWORK: 2, MEDIA_ERR_DECODE: 3,
    MEDIA_ERR_SRC_NOT_SUPPORTED: 4 });
  Object.assign(MediaError.prototype, { MEDIA_ERR_ABORTED: 1, MEDIA_ERR_NETWORK: 2, MEDIA_ERR_DECODE: 3,
    MEDIA_ERR_SRC_NOT_SUPPORTED: 4 });
  window.MediaError = MediaError;

  class TimeRanges {
    constructor(ranges) { this._ranges = ranges; }
    get length() { return this._ranges.length; }
    start(i) { return this._range(i)[0]; }
    end(i) { return this._range(i)[1]; }
    _range(i) {
      const range = this._ranges[i >>> 0];
      if (!range) throw new window.DOMException('index out of range', 'IndexSizeError');
      return range;
    }
  }
  window.TimeRanges = TimeRanges;

  const state = (el) => {
    if (!el[STATE]) {
      el[STATE] = {
        generation: 0, networkState: NETWORK_EMPTY, readyState: HAVE_NOTHING, paused: true,
        seeking: false, error: null, info: null, currentSrc: '', position: 0, anchor: null,
        pending: [], timer: null, frames: new Map(), nextFrameId: 1, framePending: false,
        lastPresented: -1, presentedFrames: 0, shown: null, played: false,
      };
    }
    return el[STATE];
  };

  const fire = (el, type) => el.dispatchEvent(new window.Event(type));
  const task = (el, s, fn) => {
    const generation = s.generation;
    host.queueTask(() => { if (s.generation === generation) fn(); });
  };
  const duration = (s) => (s.info ? s.info.duration : NaN);
  const advancing = (s) => !s.paused && !s.seeking && s.readyState >= HAVE_FUTURE_DATA &&
    s.anchor !== null;

  // The current playback position, with the clock's progress since `anchor` folded in; a
  // position that reached the end loops (HTML: a seek to 0) or ends playback.
  const position = (el, s) => {
    if (!advancing(s)) return s.position;
    const now = host.now();
    let t = s.position + ((now - s.anchor) / 1000) * (Number(el.playbackRate) || 0);
    s.position = t;
    s.anchor = now;
    const end = duration(s);
    if (t >= end) {
      if (el.loop && end > 0) {
        t %= end;
        s.position = t;
        startSeek(el, s, t, { keepAnchor: true });
      } else {
        s.position = end;
        reachedEnd(el, s);
      }
    }
    return s.position;
  };

  const ended = (el, s) => s.readyState >= HAVE_METADATA && !el.loop && s.position >= duration(s);

  function settlePending(s, error) {
    const pending = s.pending;
    s.pending = [];
    for (const { resolve, reject } of pending) {
      if (error) reject(error);
      else resolve(undefined);
    }
  }

  function schedule(el, s) {
    if (s.timer !== null) host.clearTimer(s.timer);
    s.timer = null;
    if (!advancing(s)) return;
    const left = (duration(s) - s.position) * 1000 / Math.max(1e-6, Number(el.playbackRate) || 1);
    const ms = Math.max(4, Math.min(TIMEUPDATE_MS, left));
    s.timer = host.setTimer(() => {
      s.timer = null;
      if (!advancing(s)) return;
      position(el, s);
      if (advancing(s)) fire(el, 'timeupdate');
      schedule(el, s);
    }, ms, Boolean(el.loop));
  }

  function reachedEnd(el, s) {
    s.anchor = null;
    if (s.timer !== null) host.clearTimer(s.timer);
    s.timer = null;
    task(el, s, () => {
      fire(el, 'timeupdate');
      if (!s.paused && ended(el, s)) {
        s.paused = true;
        fire(el, 'pause');
        settlePending(s, new window.DOMException('The playback ended', 'AbortError'));
      }
      fire(el, 'ended');
    });
  }

  function startSeek(el, s, t, { keepAnchor = false } = {}) {
    const end = duration(s);
    s.position = Math.max(0, Math.min(Number.isFinite(end) ? end : t, t));
    s.anchor = keepAnchor && s.anchor !== null ? host.now() : null;
    s.seeking = true;
    s.lastPresented = -1;
    task(el, s, () => {
      fire(el, 'seeking');
      task(el, s, () => {
        s.seeking = false;
        if (!s.paused && s.readyState >= HAVE_FUTURE_DATA) s.anchor = host.now();
        fire(el, 'timeupdate');
        fire(el, 'seeked');
        schedule(el, s);
      });
    });
  }

  // HTML "media element load algorithm".
  function loadMedia(el) {
    const s = state(el);
    if (s.networkState === NETWORK_LOADING || s.networkState === NETWORK_IDLE) task(el, s, () => fire(el, 'abort'));
    const hadMedia = s.networkState !== NETWORK_EMPTY;
    s.generation++;
    if (s.timer !== null) host.clearTimer(s.timer);
    s.timer = null;
    if (hadMedia) {
      task(el, s, () => fire(el, 'emptied'));
      if (s.info) host.decoder.close(s.info.id);
      s.info = null;
      s.readyState = HAVE_NOTHING;
      if (!s.paused) {
        s.paused = true;
        settlePending(s, new window.DOMException('The play() request was interrupted by a new load request', 'AbortError'));
      }
      s.seeking = false;
      s.position = 0;
      s.anchor = null;
      s.shown = null;
      s.currentSrc = '';
    }
    s.error = null;
    selectResource(el, s);
  }

  // HTML "resource selection algorithm": the src attribute, else the <source> children in
  // order, skipping those whose type canPlayType rejects or whose file does not play.
  function selectResource(el, s) {
    s.networkState = NETWORK_NO_SOURCE;
    task(el, s, () => {
      const candidates = [];
      if (el.hasAttribute('src')) {
        candidates.push({ raw: el.getAttribute('src'), node: null });
      } else {
        for (const child of el.children) {
          if (child.localName === 'source' && child.hasAttribute('src')) {
            candidates.push({ raw: child.getAttribute('src'), type: child.getAttribute('type'), node: child });
          }
        }
      }
      if (candidates.length === 0) {
        s.networkState = NETWORK_EMPTY;
        return;
      }
      s.networkState = NETWORK_LOADING;
      fire(el, 'loadstart');
      tryCandidate(el, s, candidates, 0);
    });
  }

  function tryCandidate(el, s, candidates, i) {
    if (i >= candidates.length) {
      s.networkState = NETWORK_NO_SOURCE; // waiting for another <source>, as HTML says
      return;
    }
    const candidate = candidates[i];
    const failed = (reason) => {
      if (candidate.node === null) {
        s.error = new MediaError(MediaError.MEDIA_ERR_SRC_NOT_SUPPORTED, reason);
        s.networkState = NETWORK_NO_SOURCE;
        fire(el, 'error');
        settlePending(s, new window.DOMException(reason, 'NotSupportedError'));
      } else {
        fire(candidate.node, 'error');
        tryCandidate(el, s, candidates, i + 1);
      }
    };
    if (candidate.node !== null && candidate.type && canPlayType(candidate.type) === '') {
      task(el, s, () => failed(`unsupported type ${candidate.type}`));
      return;
    }
    task(el, s, () => {
      let url;
      let info;
      try {
        url = new URL(candidate.raw, window.document.baseURI).href;
        const ok = decoderSupport();
        if (!ok.ok) throw new Error(ok.reason);
        info = /^data:/i.test(url) ? openDataURL(host.decoder, url) : host.decoder.open(host.localPath(url));
      } catch (error) {
        const reason = `${url || candidate.raw}: ${error.message}`;
        host.report(`video failed: ${reason}`);
        failed(reason);
        return;
      }
      s.info = info;
      s.currentSrc = url;
      haveMetadata(el, s);
    });
  }

  // The readiness steps of a file decoded up front: metadata, the current frame, then the
  // whole resource, each its own task with its events (HTML "ready states").
  function haveMetadata(el, s) {
    s.readyState = HAVE_METADATA;
    s.position = Math.max(0, Math.min(s.position, duration(s)));
    fire(el, 'durationchange');
    fire(el, 'resize');
    fire(el, 'loadedmetadata');
    task(el, s, () => {
      s.readyState = HAVE_CURRENT_DATA;
      fire(el, 'loadeddata');
      task(el, s, () => {
        s.readyState = HAVE_ENOUGH_DATA;
        s.networkState = NETWORK_IDLE;
        fire(el, 'canplay');
        if (s.paused && el.autoplay) {
          s.paused = false;
          fire(el, 'play');
        }
        if (!s.paused) startPlaying(el, s);
        fire(el, 'canplaythrough');
        fire(el, 'suspend');
      });
    });
  }

  // HTML "notify about playing the media element".
  function startPlaying(el, s) {
    s.anchor = host.now();
    fire(el, 'playing');
    settlePending(s, null);
    schedule(el, s);
  }

  function canPlayType(type) {
    return decoderSupport().ok ? canPlay(type) : '';
  }

  const define = (proto, name, get, set) => Object.defineProperty(proto, name, {
    configurable: true, enumerable: true, get, ...(set ? { set } : {}),
  });

  Object.defineProperty(mediaProto, 'src', {
    configurable: true,
    enumerable: true,
    get: srcDescriptor.get,
    set(value) { setAttribute.call(this, 'src', String(value)); loadMedia(this); },
  });
  mediaProto.setAttribute = function (name, value) {
    setAttribute.call(this, name, value);
    if (String(name).toLowerCase() === 'src') loadMedia(this);
  };
  mediaProto.removeAttribute = function (name) {
    removeAttribute.call(this, name);
    if (String(name).toLowerCase() === 'src') loadMedia(this);
  };
  mediaProto.load = function load() { loadMedia(this); };
  mediaProto.canPlayType = function (type) { return canPlayType(type); };

  mediaProto.play = function play() {
    const el = this;
    const s = state(el);
    if (s.error && s.error.code === MediaError.MEDIA_ERR_SRC_NOT_SUPPORTED) {
      return window.Promise.reject(new window.DOMException(s.error.message, 'NotSupportedError'));
    }
    const promise = new window.Promise((resolve, reject) => s.pending.push({ resolve, reject }));
    if (s.networkState === NETWORK_EMPTY) selectResource(el, s);
    if (ended(el, s)) startSeek(el, s, 0);
    if (s.paused) {
      s.paused = false;
      s.played = true;
      task(el, s, () => fire(el, 'play'));
      if (s.readyState <= HAVE_CURRENT_DATA) task(el, s, () => fire(el, 'waiting'));
      else task(el, s, () => { if (!s.paused) startPlaying(el, s); });
    } else if (s.readyState >= HAVE_FUTURE_DATA) {
      task(el, s, () => settlePending(s, null));
    }
    return promise;
  };

  mediaProto.pause = function pause() {
    const el = this;
    const s = state(el);
    if (s.networkState === NETWORK_EMPTY) selectResource(el, s);
    if (!s.paused) {
      position(el, s);
      s.paused = true;
      s.anchor = null;
      if (s.timer !== null) host.clearTimer(s.timer);
      s.timer = null;
      task(el, s, () => {
        fire(el, 'timeupdate');
        fire(el, 'pause');
        settlePending(s, new window.DOMException('The play() request was interrupted by a call to pause()', 'AbortError'));
      });
    }
  };
  mediaProto.fastSeek = function fastSeek(time) { this.currentTime = time; };

  define(mediaProto, 'currentTime', function () { return position(this, state(this)); }, function (value) {
    const t = Number(value);
    if (!Number.isFinite(t)) throw new TypeError("Failed to set the 'currentTime' property on 'HTMLMediaElement': The provided double value is non-finite.");
    const s = state(this);
    if (s.readyState === HAVE_NOTHING) {
      s.position = Math.max(0, t); // the default playback start position
      return;
    }
    startSeek(this, s, t);
  });
  define(mediaProto, 'duration', function () { return duration(state(this)); });
  define(mediaProto, 'paused', function () { return state(this).paused; });
  define(mediaProto, 'ended', function () { const s = state(this); position(this, s); return ended(this, s); });
  define(mediaProto, 'seeking', function () { return state(this).seeking; });
  define(mediaProto, 'readyState', function () { return state(this).readyState; });
  define(mediaProto, 'networkState', function () { return state(this).networkState; });
  define(mediaProto, 'error', function () { return state(this).error; });
  define(mediaProto, 'currentSrc', function () { return state(this).currentSrc; });
  const whole = (el) => { const s = state(el); return new TimeRanges(s.info ? [[0, s.info.duration]] : []); };
  define(mediaProto, 'buffered', function () { return whole(this); });
  define(mediaProto, 'seekable', function () { return whole(this); });
  define(mediaProto, 'played', function () { return state(this).played ? whole(this) : new TimeRanges([]); });

  define(videoProto, 'videoWidth', function () { const s = state(this); return s.info ? s.info.width : 0; });
  define(videoProto, 'videoHeight', function () { const s = state(this); return s.info ? s.info.height : 0; });

  // The current frame: {width, height, data} (RGBA top-down, straight alpha), or null before
  // HAVE_CURRENT_DATA.  The last frame fetched is kept: a page uploads the same one often.
  const currentFrame = (el) => {
    const s = state(el);
    if (s.readyState < HAVE_CURRENT_DATA || !s.info) return null;
    const index = frameIndexAt(s.info.times, position(el, s));
    if (s.shown && s.shown.index === index) return s.shown.pixels;
    const pixels = host.decoder.frame(s.info.id, index);
    s.shown = { index, pixels };
    return pixels;
  };
  Object.defineProperty(videoProto, PIXELS, {
    configurable: true,
    writable: true,
    value: function pixels() {
      let frame = null;
      try {
        frame = currentFrame(this);
      } catch (error) {
        host.report(`video frame: ${error.message}`);
      }
      return frame || { width: 0, height: 0, data: new Uint8ClampedArray(0) };
    },
  });

  // requestVideoFrameCallback (WICG video-rvfc): callbacks run in an animation frame once a
  // frame not presented before is shown, with that frame's metadata.
  function presentFrame(el, s) {
    s.framePending = false;
    if (s.frames.size === 0) return;
    const index = s.readyState >= HAVE_CURRENT_DATA && s.info ? frameIndexAt(s.info.times, position(el, s)) : -1;
    if (index < 0 || index === s.lastPresented) {
      s.framePending = true;
      host.requestFrame(() => presentFrame(el, s));
      return;
    }
    s.lastPresented = index;
    s.presentedFrames += 1;
    const now = host.now();
    const callbacks = [...s.frames.values()];
    s.frames.clear();
    const metadata = {
      presentationTime: now, expectedDisplayTime: now, width: s.info.width, height: s.info.height,
      mediaTime: s.info.times[index], presentedFrames: s.presentedFrames, processingDuration: 0,
    };
    for (const callback of callbacks) {
      try {
        callback.call(el, now, metadata);
      } catch (error) {
        host.report(`requestVideoFrameCallback: ${error && error.stack ? error.stack : error}`);
      }
    }
  }
  videoProto.requestVideoFrameCallback = function requestVideoFrameCallback(callback) {
    if (typeof callback !== 'function') {
      throw new TypeError("Failed to execute 'requestVideoFrameCallback' on 'HTMLVideoElement': parameter 1 is not a function");
    }
    const s = state(this);
    const id = s.nextFrameId++;
    s.frames.set(id, callback);
    if (!s.framePending) {
      s.framePending = true;
      host.requestFrame(() => presentFrame(this, s));
    }
    return id;
  };
  videoProto.cancelVideoFrameCallback = function cancelVideoFrameCallback(id) {
    state(this).frames.delete(Number(id));
  };

  // Media elements the parser made (a src attribute, or <source> children): HTML runs the load
  // algorithm when src is set and resource selection when a <source> is inserted into an
  // element with no resource (networkState NETWORK_EMPTY).
  const adopt = (node) => {
    if (node instanceof window.HTMLMediaElement) {
      const s = state(node);
      if (s.networkState === NETWORK_EMPTY && (node.hasAttribute('src') || node.querySelector('source'))) {
        selectResource(node, s);
      }
    } else if (node.localName === 'source' && node.parentNode instanceof window.HTMLMediaElement) {
      adopt(node.parentNode);
    }
    if (node.querySelectorAll) for (const media of node.querySelectorAll('video, audio')) adopt(media);
  };
  const observer = new window.MutationObserver((records) => {
    for (const record of records) for (const node of record.addedNodes) adopt(node);
  });
  observer.observe(window.document, { childList: true, subtree: true });
  return { MediaError, canPlay };
}

// The page runtime's media elements: the fake clock and its timers and animation frames
// (FORMAT.md), loads as tasks of the page's queue (so settling finishes them), files through
// the GL adapter's decoder (an adapter without one: no video plays, and canPlayType says so).
function installVideo(window, runtime, adapter) {
  const { resolveLocal } = require('./resources');
  const reason = 'video decoding is not available (the GL adapter has no videoDecoder)';
  const decoder = typeof adapter.videoDecoder === 'function' ? adapter.videoDecoder() : {
    support: () => ({ ok: false, reason }), open: () => { throw new Error(reason); },
    frame: () => null, close: () => {},
  };
  return installMedia(window, {
    decoder,
    localPath: (url) => resolveLocal(url, window.document.URL),
    queueTask: (fn) => runtime.queueResource('video', fn),
    now: () => window.performance.now(),
    setTimer: (fn, ms) => window.setTimeout(fn, ms),
    clearTimer: (handle) => window.clearTimeout(handle),
    requestFrame: (fn) => window.requestAnimationFrame(fn),
    report: (message) => runtime.report(message),
  });
}

module.exports = { installMedia, installVideo, canPlay, frameIndexAt };
