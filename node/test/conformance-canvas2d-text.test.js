'use strict';
// Text on the software 2D canvas (node/lib/conformance/canvas2d-text.js, css-font.js): the
// CSS font shorthand, glyph coverage from Python's rasterizer where measureText says it is,
// textAlign / textBaseline moving it, maxWidth squeezing it, strokeText outlines.

const test = require('node:test');
const assert = require('node:assert/strict');
const { CanvasRenderingContext2D, PIXELS } = require('../lib/conformance/canvas2d.js');
const { parseFont } = require('../lib/conformance/css-font.js');

function whiteCanvas(width, height) {
  const ctx = new CanvasRenderingContext2D({ width, height });
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, width, height);
  ctx.fillStyle = '#000000';
  return ctx;
}

// The bounding box [x0, y0, x1, y1) of the pixels that are not white, or null.
function inkBox(ctx) {
  const { width, height, data } = ctx[PIXELS]();
  let box = null;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = (y * width + x) * 4;
      if (data[i] === 255 && data[i + 1] === 255 && data[i + 2] === 255) continue;
      box = box ? [Math.min(box[0], x), Math.min(box[1], y), Math.max(box[2], x + 1), Math.max(box[3], y + 1)]
        : [x, y, x + 1, y + 1];
    }
  }
  return box;
}

test('the font shorthand: sizes in px/pt/em, weight, style, families; invalid values ignored', () => {
  assert.equal(parseFont('20pt Arial').text, '26.6667px Arial');
  const font = parseFont('italic bold 12px/30px Georgia, serif');
  assert.deepEqual([font.size, font.bold, font.italic, font.families], [12, true, true, ['Georgia', 'serif']]);
  assert.equal(parseFont('2em "Times New Roman"').size, 20); // relative to the 10px default
  assert.equal(parseFont('600 16px monospace').bold, true);
  for (const bad of ['Arial', '12px', 'foo 12px Arial', 'bold bold 12px x', '12px ,']) {
    assert.equal(parseFont(bad), null, bad);
  }
  const ctx = new CanvasRenderingContext2D({ width: 1, height: 1 });
  assert.equal(ctx.font, '10px sans-serif');
  ctx.font = '20pt Arial';
  ctx.font = 'not a font';
  assert.equal(ctx.font, '26.6667px Arial');
});

test('fillText puts coverage inside the box measureText gives, and nothing outside it', () => {
  const ctx = whiteCanvas(240, 60);
  ctx.font = '20pt Arial';
  const m = ctx.measureText('1234567890');
  assert.ok(m.width > 100 && m.width < 200, `width ${m.width}`);
  ctx.fillText('1234567890', 10, 40);
  const box = inkBox(ctx);
  assert.ok(box, 'some pixels are not white');
  // the measured box, as device pixels (the origin is the alphabetic baseline's start)
  const want = [10 - m.actualBoundingBoxLeft, 40 - m.actualBoundingBoxAscent,
    10 + m.actualBoundingBoxRight, 40 + m.actualBoundingBoxDescent];
  for (let k = 0; k < 4; k++) assert.ok(Math.abs(box[k] - want[k]) <= 1, `ink ${box} vs measured ${want}`);
  const { data } = ctx[PIXELS]();
  const dark = data.filter((v, i) => i % 4 === 0 && v < 64).length;
  assert.ok(dark > 150, `${dark} dark pixels`);
});

test('textAlign and textBaseline move the text by the measured width and em box', () => {
  const boxes = {};
  for (const align of ['left', 'center', 'right', 'start', 'end']) {
    const ctx = whiteCanvas(300, 60);
    ctx.font = '20px sans-serif';
    ctx.textAlign = align;
    ctx.fillText('Hello', 150, 40);
    boxes[align] = inkBox(ctx);
  }
  const width = (() => { const c = whiteCanvas(1, 1); c.font = '20px sans-serif'; return c.measureText('Hello').width; })();
  assert.ok(Math.abs(boxes.left[0] - boxes.center[0] - width / 2) <= 1, JSON.stringify(boxes));
  assert.ok(Math.abs(boxes.left[0] - boxes.right[0] - width) <= 1, JSON.stringify(boxes));
  assert.deepEqual(boxes.start, boxes.left);
  assert.deepEqual(boxes.end, boxes.right);
  const tops = {};
  for (const baseline of ['alphabetic', 'top', 'middle', 'bottom']) {
    const ctx = whiteCanvas(120, 80);
    ctx.font = '20px sans-serif';
    ctx.textBaseline = baseline;
    ctx.fillText('H', 10, 40);
    tops[baseline] = inkBox(ctx)[1];
  }
  assert.ok(tops.top > tops.middle && tops.middle > tops.alphabetic && tops.alphabetic > tops.bottom,
    JSON.stringify(tops));
  const ctx = whiteCanvas(1, 1);
  ctx.font = '20px sans-serif';
  ctx.textBaseline = 'top';
  const m = ctx.measureText('H');
  assert.ok(Math.abs(m.emHeightAscent) < 1e-9, 'the em box top is the top baseline');
  assert.ok(m.alphabeticBaseline < 0, 'the alphabetic baseline is below the top one');
});

test('maxWidth squeezes the text; fillStyle and globalAlpha colour it; strokeText outlines it', () => {
  const wide = whiteCanvas(300, 40);
  wide.font = '20px sans-serif';
  wide.fillText('squeezed', 0, 30, 40);
  const box = inkBox(wide);
  assert.ok(box[2] - box[0] <= 41, `ink ${box}`);
  wide.fillText('x', 0, 30, 0); // maxWidth 0: nothing drawn (HTML)
  assert.deepEqual(inkBox(wide), box);

  const red = whiteCanvas(60, 40);
  red.font = '30px sans-serif';
  red.fillStyle = 'rgb(255, 0, 0)';
  red.globalAlpha = 0.5;
  red.fillText('I', 10, 32);
  const { data } = red[PIXELS]();
  let reddest = 255;
  for (let i = 0; i < data.length; i += 4) reddest = Math.min(reddest, data[i + 1]);
  assert.ok(reddest >= 126 && reddest <= 129, `green channel ${reddest}: half-covered by red`);

  const filled = whiteCanvas(80, 60);
  filled.font = '40px sans-serif';
  filled.fillText('O', 10, 50);
  const stroked = whiteCanvas(80, 60);
  stroked.font = '40px sans-serif';
  stroked.strokeStyle = '#000000';
  stroked.strokeText('O', 10, 50);
  const count = (ctx) => ctx[PIXELS]().data.filter((v, i) => i % 4 === 0 && v < 128).length;
  const inner = (ctx) => { const b = inkBox(ctx); return ctx.getImageData((b[0] + b[2]) >> 1, (b[1] + b[3]) >> 1, 1, 1).data[0]; };
  assert.ok(count(stroked) > 0 && count(stroked) !== count(filled), `${count(stroked)} vs ${count(filled)}`);
  assert.equal(inner(stroked), 255, 'an O is hollow');
});
