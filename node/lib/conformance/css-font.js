'use strict';
// The CSS font shorthand as the 2D canvas's `font` attribute takes it (CSS Fonts 3 "font",
// HTML canvas "font"): [style || variant || weight || stretch]? size [/ line-height]? family,
// e.g. '20pt Arial', 'italic bold 12px/30px Georgia, serif'. parseFont returns null for a
// string that is not one (the attribute then keeps its old value) or
// {style, variant, weight, stretch, size (CSS px), families, bold, italic, text} where `text`
// is the serialized value the attribute reads back (size in px: '20pt Arial' → '26.6667px
// Arial'). Relative sizes (em, %, larger, smaller) are relative to 10px, the canvas's default
// font (HTML: an OffscreenCanvas has no element to inherit from; jsdom computes no styles).

const BASE_PX = 10;
const UNITS = {
  px: 1, pt: 96 / 72, pc: 16, in: 96, cm: 96 / 2.54, mm: 96 / 25.4, q: 96 / 101.6,
  em: BASE_PX, rem: 16, ex: BASE_PX / 2, ch: BASE_PX / 2, '%': BASE_PX / 100,
};
const KEYWORD_SIZES = {
  'xx-small': 9, 'x-small': 10, small: 13, medium: 16, large: 18, 'x-large': 24,
  'xx-large': 32, 'xxx-large': 48, larger: BASE_PX * 1.2, smaller: BASE_PX / 1.2,
};
const STYLES = new Set(['italic', 'oblique']);
const VARIANTS = new Set(['small-caps']);
const WEIGHTS = new Set(['bold', 'bolder', 'lighter']);
const STRETCHES = new Set(['ultra-condensed', 'extra-condensed', 'condensed', 'semi-condensed',
  'semi-expanded', 'expanded', 'extra-expanded', 'ultra-expanded']);
const SIZE = /^\+?(\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?(px|pt|pc|in|cm|mm|q|em|rem|ex|ch|%)$/i;

function fontSize(token) {
  const lower = token.toLowerCase();
  if (KEYWORD_SIZES[lower] !== undefined) return KEYWORD_SIZES[lower];
  const match = SIZE.exec(token);
  if (!match) return null;
  return parseFloat(token) * UNITS[match[2].toLowerCase()];
}

// The family list: comma-separated names, each quoted or a run of identifiers.
function parseFamilies(text) {
  const families = [];
  for (const part of text.split(',')) {
    const name = part.trim();
    if (!name) return null;
    const quoted = /^(["'])(.*)\1$/.exec(name);
    if (quoted) families.push(quoted[2]);
    else if (/^-?[a-z_][\w-]*(\s+-?[a-z_][\w-]*)*$/i.test(name)) families.push(name.replace(/\s+/g, ' '));
    else return null;
  }
  return families.length ? families : null;
}

function formatPx(px) {
  return `${Number(px.toPrecision(6))}px`;
}

function parseFont(value) {
  // the leading words, then the first word that is a size (possibly with "/line-height"),
  // then the families
  const tokens = String(value).trim().split(/\s+/);
  const at = tokens.findIndex((token) => fontSize(token.split('/')[0]) !== null);
  if (at < 0) return null;
  const size = fontSize(tokens[at].split('/')[0]);
  let rest = tokens.slice(at + 1).join(' ');
  if (tokens[at].endsWith('/')) rest = rest.replace(/^\S+\s*/, ''); // "12px/ 30px"
  else if (!tokens[at].includes('/') && rest.startsWith('/')) rest = rest.replace(/^\/\s*\S*\s*/, '');
  const families = parseFamilies(rest);
  if (!families) return null;
  const font = { style: 'normal', variant: 'normal', weight: 'normal', stretch: 'normal' };
  const seen = new Set();
  for (const word of tokens.slice(0, at)) {
    const lower = word.toLowerCase();
    let key = null;
    if (lower === 'normal') continue;
    if (STYLES.has(lower)) key = 'style';
    else if (VARIANTS.has(lower)) key = 'variant';
    else if (WEIGHTS.has(lower) || (/^\d+$/.test(lower) && +lower >= 1 && +lower <= 1000)) key = 'weight';
    else if (STRETCHES.has(lower)) key = 'stretch';
    if (key === null || seen.has(key)) return null;
    seen.add(key);
    font[key] = lower;
  }
  const weight = font.weight === 'bold' || font.weight === 'bolder' ? 700
    : font.weight === 'lighter' ? 100 : font.weight === 'normal' ? 400 : Number(font.weight);
  const keywords = ['style', 'variant', 'weight', 'stretch'].map((k) => font[k]).filter((w) => w !== 'normal');
  const names = families.map((f) => (/^[\w-]+( [\w-]+)*$/.test(f) ? f : `"${f}"`)).join(', ');
  const text = [...keywords, formatPx(size), names].join(' ');
  return { ...font, size, families, bold: weight >= 600, italic: font.style !== 'normal', text };
}

module.exports = { parseFont };
