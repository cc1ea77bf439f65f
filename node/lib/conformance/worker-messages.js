'use strict';
// Messages between a window and its workers (worker_threads' structured clone) carrying
// ImageBitmaps (HTML: an ImageBitmap is serializable and transferable): worker_threads
// clones class instances as plain objects and refuses them in a transfer list, so a bitmap
// travels as a marked record of its pixels and is made again on arrival; the transfer list
// keeps only what worker_threads can transfer (ArrayBuffers, MessagePorts).  A transferred
// bitmap is closed on the sending side (HTML "transfer steps": width and height then read 0).

const { bitmapState, makeImageBitmap, ImageBitmap } = require('../image-bitmap.js');

const MARK = '__pywebglImageBitmap';
const MAX_DEPTH = 8;

function encode(value, depth = 0) {
  if (value === null || typeof value !== 'object' || depth > MAX_DEPTH) return value;
  const bitmap = bitmapState(value);
  if (bitmap) {
    const { width, height, data } = bitmap.pixels;
    return { [MARK]: { width, height, data: new Uint8ClampedArray(data), premultiplied: bitmap.premultiplied } };
  }
  if (ArrayBuffer.isView(value) || value instanceof ArrayBuffer) return value;
  if (Array.isArray(value)) return value.map((item) => encode(item, depth + 1));
  if (Object.getPrototypeOf(value) !== Object.prototype) return value;
  const out = {};
  for (const [key, item] of Object.entries(value)) out[key] = encode(item, depth + 1);
  return out;
}

// [message, transfer list] ready for worker_threads' postMessage.
function encodeMessage(data, transfer) {
  const list = Array.isArray(transfer) ? transfer : transfer && Array.isArray(transfer.transfer) ? transfer.transfer : [];
  const message = encode(data);
  for (const item of list) {
    if (item instanceof ImageBitmap) item.close();
  }
  return [message, list.filter((item) => !(item instanceof ImageBitmap))];
}

function decodeMessage(value, depth = 0) {
  if (value === null || typeof value !== 'object' || depth > MAX_DEPTH) return value;
  if (value[MARK]) {
    const { width, height, data, premultiplied } = value[MARK];
    return makeImageBitmap({ width, height, data }, { premultiplied });
  }
  if (ArrayBuffer.isView(value) || value instanceof ArrayBuffer) return value;
  if (Array.isArray(value)) return value.map((item) => decodeMessage(item, depth + 1));
  if (Object.getPrototypeOf(value) !== Object.prototype) return value;
  for (const key of Object.keys(value)) value[key] = decodeMessage(value[key], depth + 1);
  return value;
}

module.exports = { encodeMessage, decodeMessage };
