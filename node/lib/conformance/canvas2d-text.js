'use strict';
// Text on the software 2D canvas (HTML canvas "Text styles", "Drawing text to the bitmap",
// "measureText"): `font` (css-font.js), `textAlign`, `textBaseline`, `direction`,
// fillText / strokeText (text, x, y [, maxWidth]) and measureText → TextMetrics.
// The glyphs come from Python (pywebgl/pages/text.py: Pillow with DejaVu) as a coverage mask
// anchored at the text's origin on the alphabetic baseline; this module moves the anchor for
// textAlign / textBaseline, squeezes the text horizontally to maxWidth, maps it through the
// current transform (nearest sample per device pixel) and composites fillStyle or strokeStyle
// scaled by the coverage and globalAlpha.  Masks are cached per (text, font, stroke), so a
// page drawing one string often asks Python once.

const { parseFont } = require('./css-font.js');
const { rasterizeText } = require('../page/gl-adapter.js');

const ALIGNS = new Set(['start', 'end', 'left', 'right', 'center']);
const BASELINES = new Set(['top', 'hanging', 'middle', 'alphabetic', 'ideographic', 'bottom']);
const DIRECTIONS = new Set(['ltr', 'rtl', 'inherit']);
const DEFAULT_FONT = parseFont('10px sans-serif');
const CACHE_LIMIT = 512;
const cache = new Map(); // "stroke\nfont\ntext" -> raster
let warned = false;

// The raster of `text` ({w, h, left, top, metrics, mask}); an empty one, with a warning on
// stderr once, if Python cannot draw text here.
function textRaster(text, font, stroke) {
  const key = `${stroke}\n${font.text}\n${text}`;
  let raster = cache.get(key);
  if (raster) return raster;
  const request = { text, font: { families: font.families, size: font.size, bold: font.bold,
    italic: font.italic }, stroke };
  try {
    raster = rasterizeText(request);
  } catch (error) {
    if (!warned) process.stderr.write(`pywebgl: canvas text cannot be drawn: ${error.message}\n`);
    warned = true;
    return { w: 0, h: 0, left: 0, top: 0, mask: new Uint8Array(0), metrics: emptyMetrics() };
  }
  if (cache.size >= CACHE_LIMIT) cache.delete(cache.keys().next().value);
  cache.set(key, raster);
  return raster;
}

function emptyMetrics() {
  const names = ['width', 'actualBoundingBoxLeft', 'actualBoundingBoxRight',
    'actualBoundingBoxAscent', 'actualBoundingBoxDescent', 'fontBoundingBoxAscent',
    'fontBoundingBoxDescent', 'emHeightAscent', 'emHeightDescent', 'hangingBaseline',
    'alphabeticBaseline', 'ideographicBaseline'];
  return Object.fromEntries(names.map((name) => [name, 0]));
}

// HTML "text preparation algorithm": ASCII whitespace becomes spaces.
const prepare = (text) => String(text).replace(/[\t\n\f\r]/g, ' ');

// The anchor's offset from (x, y) to the alphabetic baseline's start: [dx, dy], y down.
function anchorOffset(state, metrics) {
  const rtl = state.direction === 'rtl';
  let align = state.textAlign;
  if (align === 'start') align = rtl ? 'right' : 'left';
  if (align === 'end') align = rtl ? 'left' : 'right';
  const dx = align === 'right' ? -metrics.width : align === 'center' ? -metrics.width / 2 : 0;
  const m = metrics;
  const dy = {
    alphabetic: 0,
    top: m.emHeightAscent,
    hanging: m.hangingBaseline,
    middle: (m.emHeightAscent - m.emHeightDescent) / 2,
    ideographic: m.ideographicBaseline,
    bottom: -m.emHeightDescent,
  }[state.textBaseline];
  return [dx, dy];
}

class TextMetrics {
  constructor(values) {
    Object.assign(this, values);
  }
}

function drawText(ctx, text, x, y, maxWidth, stroke, color) {
  ctx._sync();
  if (![x, y].every(Number.isFinite)) return;
  if (maxWidth !== undefined && !(Number(maxWidth) > 0 && Number.isFinite(Number(maxWidth)))) return;
  const state = ctx._state;
  const raster = textRaster(prepare(text), state.fontSpec, stroke ? state.lineWidth : 0);
  if (!raster.w || !raster.h) return;
  const [dx, dy] = anchorOffset(state, raster.metrics);
  // squeeze horizontally (about the anchor) when the text is wider than maxWidth
  const squeeze = maxWidth !== undefined && raster.metrics.width > maxWidth ? maxWidth / raster.metrics.width : 1;
  const originX = x + dx * squeeze;
  const originY = y + dy;
  // the mask's user-space rectangle, then its device pixels (scale + translate transform)
  const userX = originX + raster.left * squeeze;
  const userY = originY + raster.top;
  const [x0, y0, x1, y1] = ctx._deviceRect(userX, userY, raster.w * squeeze, raster.h);
  const [scaleX, scaleY, tx, ty] = state.transform;
  const [r, g, b, a] = color;
  for (let row = y0; row < y1; row++) {
    const my = Math.floor((row + 0.5 - ty) / scaleY - userY);
    if (my < 0 || my >= raster.h) continue;
    for (let col = x0; col < x1; col++) {
      const mx = Math.floor(((col + 0.5 - tx) / scaleX - userX) / squeeze);
      if (mx < 0 || mx >= raster.w) continue;
      const coverage = raster.mask[my * raster.w + mx];
      if (coverage) ctx._composite((row * ctx._width + col) * 4, r, g, b, a * coverage);
    }
  }
}

function installText(Context) {
  const proto = Context.prototype;
  Object.defineProperties(proto, {
    font: {
      configurable: true,
      get() { return this._state.fontSpec.text; },
      set(value) {
        const font = parseFont(value);
        if (font) this._state.fontSpec = font; // an invalid font is ignored (HTML)
      },
    },
    textAlign: {
      configurable: true,
      get() { return this._state.textAlign; },
      set(value) { if (ALIGNS.has(String(value))) this._state.textAlign = String(value); },
    },
    textBaseline: {
      configurable: true,
      get() { return this._state.textBaseline; },
      set(value) { if (BASELINES.has(String(value))) this._state.textBaseline = String(value); },
    },
    direction: {
      configurable: true,
      get() { return this._state.direction; },
      set(value) { if (DIRECTIONS.has(String(value))) this._state.direction = String(value); },
    },
  });

  proto.fillText = function fillText(text, x, y, maxWidth) {
    if (arguments.length < 3) throw new TypeError(`Failed to execute 'fillText' on 'CanvasRenderingContext2D': 3 arguments required, but only ${arguments.length} present.`);
    drawText(this, text, Number(x), Number(y), maxWidth === undefined ? undefined : Number(maxWidth), false, this._state.fillStyle);
  };
  proto.strokeText = function strokeText(text, x, y, maxWidth) {
    if (arguments.length < 3) throw new TypeError(`Failed to execute 'strokeText' on 'CanvasRenderingContext2D': 3 arguments required, but only ${arguments.length} present.`);
    drawText(this, text, Number(x), Number(y), maxWidth === undefined ? undefined : Number(maxWidth), true, this._state.strokeStyle);
  };

  // Every TextMetrics distance is measured from the alignment point (textAlign) and the
  // baseline textBaseline names: x positive to the left for *Left, y positive up for *Ascent.
  proto.measureText = function measureText(text) {
    if (arguments.length < 1) throw new TypeError("Failed to execute 'measureText' on 'CanvasRenderingContext2D': 1 argument required, but only 0 present.");
    const m = textRaster(prepare(text), this._state.fontSpec, 0).metrics;
    const [dx, dy] = anchorOffset(this._state, m);
    return new TextMetrics({
      width: m.width,
      actualBoundingBoxLeft: m.actualBoundingBoxLeft - dx,
      actualBoundingBoxRight: m.actualBoundingBoxRight + dx,
      actualBoundingBoxAscent: m.actualBoundingBoxAscent - dy,
      actualBoundingBoxDescent: m.actualBoundingBoxDescent + dy,
      fontBoundingBoxAscent: m.fontBoundingBoxAscent - dy,
      fontBoundingBoxDescent: m.fontBoundingBoxDescent + dy,
      emHeightAscent: m.emHeightAscent - dy,
      emHeightDescent: m.emHeightDescent + dy,
      hangingBaseline: m.hangingBaseline - dy,
      alphabeticBaseline: -dy,
      ideographicBaseline: m.ideographicBaseline - dy,
    });
  };
}

// The text part of a fresh drawing state.
function textState() {
  return { fontSpec: DEFAULT_FONT, textAlign: 'start', textBaseline: 'alphabetic', direction: 'inherit' };
}

module.exports = { installText, textState, TextMetrics };
