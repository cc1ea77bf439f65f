'use strict';
// WebCodecs ImageDecoder and VideoFrame for still images (node/lib/image-decoder.js), fed from
// a fetch Response's body stream or a buffer, in the conformance window.

const test = require('node:test');
const assert = require('node:assert/strict');
const path = require('node:path');
const { bridgePackage } = require('../lib/conformance/webgl.js');
const { encodePNG } = require('../lib/page/png.js');
const { rejection, sharedConformanceWindow } = require('./page-helpers');

const SUITE = path.join(__dirname, 'fixtures', 'conformance');
const NEEDS_BRIDGE = { skip: bridgePackage() ? false : 'needs the pywebgl Node package (node/index.js)' };
const PIXELS = Symbol.for('pywebgl.pixels');
// 2x1: opaque red, half-transparent green
const PNG = encodePNG(2, 1, new Uint8Array([255, 0, 0, 255, 0, 255, 0, 128]));

// One conformance window for the file's tests (page-helpers.js).
const openWindow = sharedConformanceWindow(SUITE, 'pages/image-bitmap-window.html');

test('a Response body streams the file once; reading it uses the body up', async () => {
  const { window, close } = openWindow();
  const response = await window.fetch('fetched.txt');
  const reader = response.body.getReader();
  const first = await reader.read();
  assert.equal(Buffer.from(first.value).toString(), 'fetched text\n');
  assert.equal((await reader.read()).done, true);
  assert.equal(response.bodyUsed, true);
  assert.ok(await rejection(response.text()) instanceof window.TypeError);
  close();
});

test('ImageDecoder: a body stream or a buffer decodes to a VideoFrame that texImage2D and createImageBitmap take', NEEDS_BRIDGE, async () => {
  const { window, close } = openWindow();
  assert.equal(await window.ImageDecoder.isTypeSupported('image/png'), true);
  assert.equal(await window.ImageDecoder.isTypeSupported('image/x-unknown'), false);
  const response = await window.fetch(`data:image/png;base64,${PNG.toString('base64')}`);
  const decoder = new window.ImageDecoder({ data: response.body, type: 'image/png' });
  assert.equal(decoder.type, 'image/png');
  const result = await decoder.decode({ frameIndex: 0 });
  assert.equal(result.complete, true);
  assert.equal(decoder.complete, true);
  const frame = result.image;
  assert.ok(frame instanceof window.VideoFrame);
  assert.deepEqual([frame.codedWidth, frame.codedHeight, frame.displayWidth, frame.format], [2, 1, 2, 'RGBA']);
  assert.deepEqual(Array.from(frame[PIXELS]().data), [255, 0, 0, 255, 0, 255, 0, 128]);
  const bitmap = await window.createImageBitmap(frame, { premultiplyAlpha: 'none' });
  assert.equal(bitmap.width, 2);

  const gl = window.document.createElement('canvas').getContext('webgl');
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, frame);
  gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer());
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  const out = new Uint8Array(8);
  gl.readPixels(0, 0, 2, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
  assert.deepEqual(Array.from(out), [255, 0, 0, 255, 0, 255, 0, 128]);

  frame.close();
  assert.equal(frame.codedWidth, 0);
  assert.equal((await rejection(window.createImageBitmap(frame))).name, 'InvalidStateError');
  const fromBuffer = new window.ImageDecoder({ data: new Uint8Array(PNG), type: 'image/png' });
  assert.equal((await fromBuffer.decode()).image.codedHeight, 1);
  assert.ok(await rejection(fromBuffer.decode({ frameIndex: 1 })) instanceof window.RangeError);
  fromBuffer.close();
  assert.equal((await rejection(fromBuffer.decode())).name, 'InvalidStateError');
  close();
});

test('ImageDecoder: bytes that are no image reject with EncodingError; a missing type or data is a TypeError', NEEDS_BRIDGE, async () => {
  const { window, close } = openWindow();
  const decoder = new window.ImageDecoder({ data: new Uint8Array([1, 2, 3]), type: 'image/png' });
  assert.equal((await rejection(decoder.decode())).name, 'EncodingError');
  assert.equal((await rejection(decoder.completed)).name, 'EncodingError');
  assert.throws(() => new window.ImageDecoder({ data: new Uint8Array(1) }), window.TypeError);
  assert.throws(() => new window.ImageDecoder({ type: 'image/png' }), window.TypeError);
  assert.throws(() => new window.ImageDecoder({ type: 'image/png', data: 'text' }), window.TypeError);
  assert.throws(() => new window.VideoFrame({}), window.TypeError);
  close();
});
