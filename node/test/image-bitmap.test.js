'use strict';
// createImageBitmap, ImageBitmap, fetch, Blob reading and img.decode() in the conformance
// window (node/lib/create-image-bitmap.js, fetch.js, image-element-decode.js) and the page
// runtime: the bitmaps' pixels from each source with each option, the rejections, and a
// bitmap uploaded to a texture unchanged whatever the unpack flags say.

const test = require('node:test');
const assert = require('node:assert/strict');
const path = require('node:path');
const { bridgePackage } = require('../lib/conformance/webgl.js');
const { encodePNG } = require('../lib/page/png.js');
const { Page } = require('../lib/page/page.js');
const { RecordingAdapter, rejection, sharedConformanceWindow, writePage } = require('./page-helpers');

const SUITE = path.join(__dirname, 'fixtures', 'conformance');
const NEEDS_BRIDGE = { skip: bridgePackage() ? false : 'needs the pywebgl Node package (node/index.js)' };

// One conformance window for the file's tests (page-helpers.js).
const openWindow = sharedConformanceWindow(SUITE, 'pages/image-bitmap-window.html');

// A 2x2 ImageData of the window: red opaque, red transparent / green opaque, green half.
function imageData(window) {
  return new window.ImageData(new window.Uint8ClampedArray([
    255, 0, 0, 255, 255, 0, 0, 0,
    0, 255, 0, 255, 0, 255, 0, 128]), 2, 2);
}

// An ImageBitmap's pixels as drawn onto a 2D canvas and read back (straight alpha).
function drawn(window, bitmap) {
  const canvas = window.document.createElement('canvas');
  canvas.width = bitmap.width;
  canvas.height = bitmap.height;
  const ctx = canvas.getContext('2d');
  ctx.drawImage(bitmap, 0, 0);
  return Array.from(ctx.getImageData(0, 0, bitmap.width, bitmap.height).data);
}

// What a bitmap holds, as given to texImage2D.
const held = (bitmap) => Array.from(bitmap[Symbol.for('pywebgl.pixels')]().data);

test('ImageData: premultiplyAlpha none keeps the bytes, premultiply and default multiply by alpha, flipY flips', async () => {
  const { window, close } = openWindow();
  const source = imageData(window);
  const straight = await window.createImageBitmap(source, { premultiplyAlpha: 'none' });
  assert.ok(straight instanceof window.ImageBitmap);
  assert.equal(straight.width, 2);
  assert.equal(straight.height, 2);
  assert.deepEqual(held(straight), [255, 0, 0, 255, 255, 0, 0, 0, 0, 255, 0, 255, 0, 255, 0, 128]);
  const premultiplied = [255, 0, 0, 255, 0, 0, 0, 0, 0, 255, 0, 255, 0, 128, 0, 128];
  assert.deepEqual(held(await window.createImageBitmap(source, { premultiplyAlpha: 'premultiply' })), premultiplied);
  assert.deepEqual(held(await window.createImageBitmap(source)), premultiplied);
  const flipped = await window.createImageBitmap(source, { imageOrientation: 'flipY', premultiplyAlpha: 'none' });
  assert.deepEqual(held(flipped), [0, 255, 0, 255, 0, 255, 0, 128, 255, 0, 0, 255, 255, 0, 0, 0]);
  // "none" is the legacy name of "from-image": no flip for a source without an orientation
  const none = await window.createImageBitmap(source, { imageOrientation: 'none', premultiplyAlpha: 'none' });
  assert.deepEqual(held(none), held(straight));
  close();
});

test('the promise resolves in a later task, never synchronously or in the same microtask checkpoint', async () => {
  const { window, close } = openWindow();
  let resolved = false;
  const promise = window.createImageBitmap(imageData(window)).then(() => { resolved = true; });
  for (let i = 0; i < 10; i++) await Promise.resolve();
  assert.equal(resolved, false);
  await promise;
  assert.equal(resolved, true);
  close();
});

test('a crop rectangle: negative sizes count from the other edge, outside the source is transparent black', async () => {
  const { window, close } = openWindow();
  const source = imageData(window);
  const crop = await window.createImageBitmap(source, 1, 1, 2, 2, { premultiplyAlpha: 'none' });
  assert.deepEqual(held(crop), [0, 255, 0, 128, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
  const negative = await window.createImageBitmap(source, 2, 1, -1, -1, { premultiplyAlpha: 'none' });
  assert.equal(negative.width, 1);
  assert.deepEqual(held(negative), [255, 0, 0, 0]);
  const away = await window.createImageBitmap(source, -5, -5, 2, 1);
  assert.deepEqual(held(away), [0, 0, 0, 0, 0, 0, 0, 0]);
  close();
});

test('resizeWidth/resizeHeight: pixelated picks the nearest texel, one size alone keeps the aspect ratio', async () => {
  const { window, close } = openWindow();
  const source = imageData(window);
  const big = await window.createImageBitmap(source,
    { resizeWidth: 4, resizeHeight: 4, resizeQuality: 'pixelated', premultiplyAlpha: 'none' });
  assert.equal(big.width, 4);
  const px = held(big);
  // the top row: the opaque red texel twice, then the transparent one twice (no colour left once
  // premultiplied for the resize)
  assert.deepEqual(px.slice(0, 16), [255, 0, 0, 255, 255, 0, 0, 255, 0, 0, 0, 0, 0, 0, 0, 0]);
  assert.deepEqual(px.slice(48, 64), [0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 128, 0, 255, 0, 128]);
  const wide = await window.createImageBitmap(source, 0, 0, 2, 1, { resizeWidth: 6 });
  assert.deepEqual([wide.width, wide.height], [6, 3]);
  // filtered in premultiplied form: the transparent red texel lends no colour
  const smooth = await window.createImageBitmap(source, 0, 0, 2, 1,
    { resizeWidth: 1, resizeHeight: 1, resizeQuality: 'high', premultiplyAlpha: 'none' });
  assert.deepEqual(held(smooth), [255, 0, 0, 128]);
  close();
});

test('bad arguments: TypeError for a non-source, 3 or 4 arguments and an unknown enum; RangeError and InvalidStateError for zero sizes', async () => {
  const { window, close } = openWindow();
  const source = imageData(window);
  for (const bad of [undefined, null, 7, {}, { width: 1, height: 1, data: new window.Uint8ClampedArray(4) }]) {
    const error = await rejection(window.createImageBitmap(bad));
    assert.ok(error instanceof window.TypeError, String(error));
  }
  assert.ok(await rejection(window.createImageBitmap()) instanceof window.TypeError);
  assert.ok(await rejection(window.createImageBitmap(source, 0, 0)) instanceof window.TypeError);
  const enumError = await rejection(window.createImageBitmap(source, { premultiplyAlpha: 'sometimes' }));
  assert.ok(enumError instanceof window.TypeError);
  assert.match(enumError.message, /sometimes/);
  assert.ok(await rejection(window.createImageBitmap(source, 'flipY')) instanceof window.TypeError);
  assert.ok(await rejection(window.createImageBitmap(source, { resizeWidth: -1 })) instanceof window.TypeError);
  const zero = await rejection(window.createImageBitmap(source, 0, 0, 0, 1));
  assert.ok(zero instanceof window.RangeError);
  const resize = await rejection(window.createImageBitmap(source, { resizeHeight: 0 }));
  assert.equal(resize.name, 'InvalidStateError');
  close();
});

test('from an ImageBitmap: premultiplied to straight and back; a closed one rejects, reads 0x0 and cannot be drawn', async () => {
  const { window, close } = openWindow();
  const premultiplied = await window.createImageBitmap(imageData(window), { premultiplyAlpha: 'premultiply' });
  const straight = await window.createImageBitmap(premultiplied, { premultiplyAlpha: 'none' });
  // the transparent texel's red is gone once premultiplied; the half green comes back whole
  assert.deepEqual(held(straight), [255, 0, 0, 255, 0, 0, 0, 0, 0, 255, 0, 255, 0, 255, 0, 128]);
  const fromStraight = await window.createImageBitmap(
    await window.createImageBitmap(imageData(window), { premultiplyAlpha: 'none' }), { premultiplyAlpha: 'none' });
  assert.deepEqual(held(fromStraight).slice(4, 8), [255, 0, 0, 0]);
  premultiplied.close();
  assert.deepEqual([premultiplied.width, premultiplied.height], [0, 0]);
  const error = await rejection(window.createImageBitmap(premultiplied));
  assert.equal(error.name, 'InvalidStateError');
  assert.ok(error instanceof window.DOMException);
  const ctx = window.document.createElement('canvas').getContext('2d');
  assert.throws(() => ctx.drawImage(premultiplied, 0, 0), { name: 'InvalidStateError' });
  assert.throws(() => new window.ImageBitmap(), TypeError);
  close();
});

test('a 2D canvas is copied when the call is made; drawImage of a premultiplied bitmap draws straight colours', async () => {
  const { window, close } = openWindow();
  const canvas = window.document.createElement('canvas');
  canvas.width = 2;
  canvas.height = 1;
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = 'rgba(255, 0, 0, 1)';
  ctx.fillRect(0, 0, 1, 1);
  ctx.fillStyle = 'rgba(0, 0, 255, 0.6)';
  ctx.fillRect(1, 0, 1, 1);
  const promise = window.createImageBitmap(canvas);
  ctx.clearRect(0, 0, 2, 1); // after the call: not in the bitmap
  const bitmap = await promise;
  assert.deepEqual(held(bitmap), [255, 0, 0, 255, 0, 0, 153, 153]);
  assert.deepEqual(drawn(window, bitmap), [255, 0, 0, 255, 0, 0, 255, 153]);
  const empty = window.document.createElement('canvas');
  empty.width = 0;
  assert.equal((await rejection(window.createImageBitmap(empty))).name, 'InvalidStateError');
  close();
});

test('an <img> without an image rejects with InvalidStateError; decode() of a broken one with EncodingError', async () => {
  const { window, close } = openWindow();
  const img = new window.Image();
  assert.equal((await rejection(window.createImageBitmap(img))).name, 'InvalidStateError');
  assert.equal((await rejection(img.decode())).name, 'EncodingError');
  img.src = 'no-such-image.png';
  const error = await rejection(img.decode());
  assert.equal(error.name, 'EncodingError');
  assert.ok(error instanceof window.DOMException);
  assert.equal(img.complete, true);
  assert.equal((await rejection(window.createImageBitmap(img))).name, 'InvalidStateError');
  close();
});

test('fetch: file: URLs relative to the page (text, json, arrayBuffer, blob with its MIME type), data: URLs; others reject', async () => {
  const { window, close } = openWindow();
  const text = await window.fetch('fetched.txt');
  assert.equal(text.ok, true);
  assert.equal(text.status, 200);
  assert.match(text.url, /^file:.*\/pages\/fetched\.txt$/);
  assert.equal(text.headers.get('Content-Type'), 'text/plain');
  assert.equal(await text.text(), 'fetched text\n');
  assert.ok(await rejection(text.text()) instanceof window.TypeError); // the body is read once
  assert.equal((await (await window.fetch('fetched.json')).json()).answer, 42);
  const buffer = await (await window.fetch('fetched.json')).arrayBuffer();
  assert.ok(buffer instanceof window.ArrayBuffer);
  assert.equal(buffer.byteLength, 14);
  const blob = await (await window.fetch('data:image/png;base64,iVBORw0KGgo=')).blob();
  assert.ok(blob instanceof window.Blob);
  assert.equal(blob.type, 'image/png');
  assert.deepEqual(Array.from(new Uint8Array(await blob.arrayBuffer())), [0x89, 0x50, 0x4e, 0x47, 13, 10, 26, 10]);
  assert.equal(await new window.Blob(['a', 'b']).text(), 'ab');
  for (const url of ['https://example.com/x.png', 'no-such-file.txt']) {
    const error = await rejection(window.fetch(url));
    assert.ok(error instanceof window.TypeError);
    assert.equal(error.message, 'Failed to fetch');
  }
  close();
});

// A PNG (our own encoder) of a 2x2 image: red, half-transparent blue / green, white.
const PNG = encodePNG(2, 2, new Uint8Array([255, 0, 0, 255, 0, 0, 255, 128, 0, 255, 0, 255, 255, 255, 255, 255]));

test('a Blob decodes to a bitmap; an undecodable Blob rejects with InvalidStateError', NEEDS_BRIDGE, async () => {
  const { window, close } = openWindow();
  const blob = new window.Blob([PNG], { type: 'image/png' });
  const bitmap = await window.createImageBitmap(blob, { premultiplyAlpha: 'none', imageOrientation: 'flipY' });
  assert.deepEqual(held(bitmap), [0, 255, 0, 255, 255, 255, 255, 255, 255, 0, 0, 255, 0, 0, 255, 128]);
  const error = await rejection(window.createImageBitmap(new window.Blob(['not an image'])));
  assert.equal(error.name, 'InvalidStateError');
  close();
});

test('an <img>: decode() resolves once loaded, and its bitmap has the image pixels', NEEDS_BRIDGE, async () => {
  const { window, close } = openWindow();
  const img = new window.Image();
  img.src = `data:image/png;base64,${PNG.toString('base64')}`;
  await img.decode();
  assert.equal(img.naturalWidth, 2);
  const bitmap = await window.createImageBitmap(img, { premultiplyAlpha: 'none' });
  assert.deepEqual(held(bitmap), [255, 0, 0, 255, 0, 0, 255, 128, 0, 255, 0, 255, 255, 255, 255, 255]);
  assert.deepEqual(held(await window.createImageBitmap(img, 1, 0, 1, 1)), [0, 0, 128, 128]);
  close();
});

test('texImage2D of a bitmap ignores UNPACK_FLIP_Y and UNPACK_PREMULTIPLY_ALPHA; a WebGL canvas is a source', NEEDS_BRIDGE, async () => {
  const { window, close } = openWindow();
  const canvas = window.document.createElement('canvas');
  canvas.width = 2;
  canvas.height = 2;
  const gl = canvas.getContext('webgl');
  const bitmap = await window.createImageBitmap(imageData(window), { premultiplyAlpha: 'none' });
  const readBack = (source) => {
    const texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, source);
    const fb = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
    const out = new Uint8Array(16);
    gl.readPixels(0, 0, 2, 2, gl.RGBA, gl.UNSIGNED_BYTE, out);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return Array.from(out);
  };
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, true);
  gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, true);
  // texture row 0 is the bitmap's top row: unflipped, and its alpha-0 red kept
  assert.deepEqual(readBack(bitmap), [255, 0, 0, 255, 255, 0, 0, 0, 0, 255, 0, 255, 0, 255, 0, 128]);
  assert.equal(gl.getError(), gl.NO_ERROR);
  assert.equal(gl.getParameter(gl.UNPACK_FLIP_Y_WEBGL), true); // the caller's pixel store stays
  // the same ImageData through the flags: flipped and premultiplied
  assert.deepEqual(readBack(imageData(window)), [0, 255, 0, 255, 0, 128, 0, 128, 255, 0, 0, 255, 0, 0, 0, 0]);
  gl.clearColor(0, 0, 1, 1);
  gl.clear(gl.COLOR_BUFFER_BIT);
  const shown = await window.createImageBitmap(canvas);
  assert.deepEqual(held(shown).slice(0, 4), [0, 0, 255, 255]);
  close();
});

test('the page runtime: createImageBitmap of a fetched Blob and of a decoded <img>, settled before the first action', async () => {
  const testImage = Buffer.concat([Buffer.from('2 1\n'), Buffer.from([10, 20, 30, 255, 200, 100, 50, 0])]);
  const logged = [];
  const page = new Page({ adapter: new RecordingAdapter(), log: (line) => logged.push(line) });
  await page.load(writePage(`<script>
    var log = [];
    fetch('tex.img').then(function (r) { return r.blob(); })
      .then(function (blob) { return createImageBitmap(blob, { premultiplyAlpha: 'none' }); })
      .then(function (bitmap) { log.push('blob ' + (bitmap instanceof ImageBitmap) + ' ' + bitmap.width + 'x' + bitmap.height); window.fromBlob = bitmap; });
    var img = new Image();
    img.src = 'tex.img';
    img.decode().then(function () { return createImageBitmap(img, 1, 0, 1, 1); })
      .then(function (bitmap) { window.fromImage = bitmap; log.push('img ' + bitmap.width); });
    var broken = new Image();
    broken.src = 'missing.img';
    broken.decode().catch(function (e) { log.push(e.name); });
  </script>`, { 'tex.img': testImage }));
  assert.deepEqual(Array.from(page.window.log).sort(), ['EncodingError', 'blob true 2x1', 'img 1']);
  assert.deepEqual(held(page.window.fromBlob), [10, 20, 30, 255, 200, 100, 50, 0]);
  assert.deepEqual(held(page.window.fromImage), [0, 0, 0, 0]); // default: premultiplied
  page.close();
});

test('an OffscreenCanvas-like pixel source is taken; one whose pixels fail rejects instead of throwing', async () => {
  const { window, close } = openWindow();
  const PIXELS = Symbol.for('pywebgl.pixels');
  class OffscreenCanvas {
    constructor(fail) { this.fail = fail; }
    [PIXELS]() {
      if (this.fail) throw new Error('the pixels are gone');
      return { width: 1, height: 1, data: new Uint8ClampedArray([9, 8, 7, 255]) };
    }
  }
  assert.deepEqual(held(await window.createImageBitmap(new OffscreenCanvas(false))), [9, 8, 7, 255]);
  let promise;
  assert.doesNotThrow(() => { promise = window.createImageBitmap(new OffscreenCanvas(true)); });
  assert.match((await rejection(promise)).message, /the pixels are gone/);
  close();
});
