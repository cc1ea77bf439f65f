'use strict';
// The software 2D canvas the conformance pages draw with (node/lib/conformance/canvas2d.js).

const test = require('node:test');
const assert = require('node:assert/strict');
const { CanvasRenderingContext2D, ImageData, PIXELS } = require('../lib/conformance/canvas2d.js');
const { parseColor } = require('../lib/conformance/css-color.js');

function canvas(width, height) {
  return { width, height };
}

function pixel(ctx, x, y) {
  return Array.from(ctx.getImageData(x, y, 1, 1).data);
}

test('CSS colours: named, #rgb, #rrggbb, #rrggbbaa, rgb(), rgba(), hsl(), invalid', () => {
  assert.deepEqual(parseColor('red'), [255, 0, 0, 1]);
  assert.deepEqual(parseColor(' Lime '), [0, 255, 0, 1]);
  assert.deepEqual(parseColor('#0f8'), [0, 255, 136, 1]);
  assert.deepEqual(parseColor('#102030'), [16, 32, 48, 1]);
  assert.deepEqual(parseColor('#10203080'), [16, 32, 48, 128 / 255]);
  assert.deepEqual(parseColor('rgb(1, 2, 3)'), [1, 2, 3, 1]);
  assert.deepEqual(parseColor('rgba(255,0,0,0.5)'), [255, 0, 0, 0.5]);
  assert.deepEqual(parseColor('rgb(100%, 0%, 50%)'), [255, 0, 128, 1]);
  assert.deepEqual(parseColor('hsl(120, 100%, 50%)'), [0, 255, 0, 1]);
  assert.deepEqual(parseColor('transparent'), [0, 0, 0, 0]);
  assert.equal(parseColor('not-a-colour'), null);
  assert.equal(parseColor('#12'), null);
  assert.equal(parseColor('rgb(1, 2)'), null);
});

test('fillRect fills whole pixels; an invalid fillStyle keeps the previous one', () => {
  const ctx = new CanvasRenderingContext2D(canvas(4, 4));
  ctx.fillStyle = '#00ff00';
  ctx.fillStyle = 'bogus';
  assert.equal(ctx.fillStyle, '#00ff00');
  ctx.fillRect(1, 1, 2, 2);
  assert.deepEqual(pixel(ctx, 0, 0), [0, 0, 0, 0]);
  assert.deepEqual(pixel(ctx, 1, 1), [0, 255, 0, 255]);
  assert.deepEqual(pixel(ctx, 2, 2), [0, 255, 0, 255]);
  assert.deepEqual(pixel(ctx, 3, 3), [0, 0, 0, 0]);
  ctx.clearRect(0, 0, 2, 2);
  assert.deepEqual(pixel(ctx, 1, 1), [0, 0, 0, 0]);
  assert.deepEqual(pixel(ctx, 2, 2), [0, 255, 0, 255]);
});

test('source-over with globalAlpha and translucent colours; copy replaces', () => {
  const ctx = new CanvasRenderingContext2D(canvas(2, 1));
  ctx.fillStyle = 'rgb(0, 0, 255)';
  ctx.fillRect(0, 0, 2, 1);
  ctx.globalAlpha = 0.5;
  ctx.fillStyle = 'rgb(255, 0, 0)';
  ctx.fillRect(0, 0, 1, 1);
  const [r, g, b, a] = pixel(ctx, 0, 0);
  assert.ok(Math.abs(r - 128) <= 1 && g === 0 && Math.abs(b - 128) <= 1 && a === 255, `${[r, g, b, a]}`);
  ctx.globalAlpha = 1;
  ctx.globalCompositeOperation = 'copy';
  ctx.fillStyle = 'rgba(0, 255, 0, 0.2)';
  ctx.fillRect(1, 0, 1, 1);
  assert.deepEqual(pixel(ctx, 1, 0), [0, 255, 0, 51]);
});

test('putImageData / getImageData round-trip, clipped at the edges', () => {
  const ctx = new CanvasRenderingContext2D(canvas(3, 3));
  const image = ctx.createImageData(2, 2);
  assert.ok(image instanceof ImageData);
  image.data.set([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]);
  ctx.putImageData(image, 2, 2);
  assert.deepEqual(pixel(ctx, 2, 2), [1, 2, 3, 4]);
  const read = ctx.getImageData(1, 1, 3, 3);
  assert.deepEqual(Array.from(read.data.slice(16, 20)), [1, 2, 3, 4]); // (2,2) is (1,1) here
  assert.deepEqual(Array.from(read.data.slice(32, 36)), [0, 0, 0, 0]); // outside the canvas
  assert.throws(() => ctx.getImageData(0, 0, 0, 1), RangeError);
});

test('drawImage scales with nearest sampling, from ImageData-like and canvas sources', () => {
  const source = new CanvasRenderingContext2D(canvas(2, 1));
  source.fillStyle = 'red';
  source.fillRect(0, 0, 1, 1);
  source.fillStyle = 'blue';
  source.fillRect(1, 0, 1, 1);
  const sourceCanvas = { [PIXELS]: () => source[PIXELS]() };
  const ctx = new CanvasRenderingContext2D(canvas(4, 2));
  ctx.drawImage(sourceCanvas, 0, 0, 4, 2);
  assert.deepEqual(pixel(ctx, 1, 1), [255, 0, 0, 255]);
  assert.deepEqual(pixel(ctx, 2, 0), [0, 0, 255, 255]);
  const sub = new CanvasRenderingContext2D(canvas(2, 2));
  sub.drawImage(source[PIXELS](), 1, 0, 1, 1, 0, 0, 2, 2); // the blue texel only
  assert.deepEqual(pixel(sub, 0, 1), [0, 0, 255, 255]);
  assert.throws(() => sub.drawImage(sourceCanvas, 0, 0, 1), TypeError);
});

test('translate/scale apply to rectangles; save/restore bring back state', () => {
  const ctx = new CanvasRenderingContext2D(canvas(4, 4));
  ctx.save();
  ctx.translate(2, 0);
  ctx.scale(2, 2);
  ctx.fillStyle = 'white';
  ctx.fillRect(0, 0, 1, 1);
  ctx.restore();
  assert.equal(ctx.fillStyle, '#000000');
  assert.deepEqual(pixel(ctx, 3, 1), [255, 255, 255, 255]);
  assert.deepEqual(pixel(ctx, 1, 1), [0, 0, 0, 0]);
  ctx.fillRect(0, 0, 1, 1);
  assert.deepEqual(pixel(ctx, 0, 0), [0, 0, 0, 255]);
});

test('a size change resets the bitmap; unsupported drawing says so', () => {
  const element = canvas(2, 2);
  const ctx = new CanvasRenderingContext2D(element);
  ctx.fillRect(0, 0, 2, 2);
  element.width = 3;
  assert.equal(ctx.getImageData(0, 0, 3, 2).data.length, 24);
  assert.deepEqual(pixel(ctx, 0, 0), [0, 0, 0, 0]);
  assert.throws(() => ctx.arc(0, 0, 1, 0, 1), /not implemented/);
});

test('rectangle paths: fill covers the union once, stroke and strokeRect outline with lineWidth', () => {
  const ctx = new CanvasRenderingContext2D(canvas(8, 8));
  ctx.fillStyle = 'rgba(255, 0, 0, 0.5)';
  ctx.beginPath();
  ctx.rect(0, 0, 4, 4);
  ctx.rect(2, 2, 4, 4); // overlaps the first: still composited once
  ctx.fill();
  assert.deepEqual(pixel(ctx, 1, 1), pixel(ctx, 3, 3));
  assert.deepEqual(pixel(ctx, 6, 6), [0, 0, 0, 0]);
  ctx.beginPath();
  ctx.fill(); // an empty path draws nothing
  assert.deepEqual(pixel(ctx, 6, 6), [0, 0, 0, 0]);

  const box = new CanvasRenderingContext2D(canvas(8, 8));
  box.strokeStyle = '#0000ff';
  box.lineWidth = 2;
  box.strokeRect(2, 2, 4, 4); // edges 2 px wide centred on x = 2 and 6, y = 2 and 6
  assert.deepEqual(pixel(box, 1, 1), [0, 0, 255, 255]);
  assert.deepEqual(pixel(box, 6, 4), [0, 0, 255, 255]);
  assert.deepEqual(pixel(box, 4, 4), [0, 0, 0, 0], 'hollow');
  assert.deepEqual(pixel(box, 0, 0), [0, 0, 0, 0]);
  box.lineWidth = -1; // ignored (HTML)
  assert.equal(box.lineWidth, 2);

  const moved = new CanvasRenderingContext2D(canvas(8, 8));
  moved.translate(4, 4);
  moved.beginPath();
  moved.rect(0, 0, 2, 2);
  moved.resetTransform(); // the rectangle was fixed when added
  moved.strokeStyle = '#00ff00';
  moved.stroke();
  moved.fill();
  assert.deepEqual(pixel(moved, 4, 4), [0, 0, 0, 255]);
  assert.deepEqual(pixel(moved, 1, 1), [0, 0, 0, 0]);
  assert.throws(() => moved.lineTo(1, 1), /not implemented/);
});
