'use strict';
// Rectangle paths on the software 2D canvas (HTML canvas "Building paths", "Drawing paths to
// the canvas"): beginPath, rect, closePath, fill and stroke of rectangle subpaths, and
// strokeRect.  A rectangle is fixed in device space by the transform current when rect() is
// called (HTML: path points are transformed as they are added); fill and stroke cover the
// union of the rectangles (or of their outlines, lineWidth wide, centred on the edges) once,
// so overlaps are not composited twice.  A pixel is covered when its centre is inside (no
// anti-aliasing, as fillRect).  Lines and arcs (moveTo, lineTo, arc) are not implemented.

// Device pixel bounds [x0, y0, x1, y1] of a user-space rectangle under transform t, clipped.
function deviceBounds(t, x, y, w, h, width, height) {
  const [sx, sy, tx, ty] = t;
  let x0 = sx * x + tx;
  let x1 = sx * (x + w) + tx;
  let y0 = sy * y + ty;
  let y1 = sy * (y + h) + ty;
  if (x1 < x0) [x0, x1] = [x1, x0];
  if (y1 < y0) [y0, y1] = [y1, y0];
  const clip = (v, max) => Math.min(Math.max(Math.round(v), 0), max);
  return [clip(x0, width), clip(y0, height), clip(x1, width), clip(y1, height)];
}

// The outline of a rectangle as four user-space rectangles, lineWidth wide.
function outline({ x, y, w, h }, lineWidth) {
  const half = lineWidth / 2;
  const [left, right] = w < 0 ? [x + w, x] : [x, x + w];
  const [top, bottom] = h < 0 ? [y + h, y] : [y, y + h];
  return [
    { x: left - half, y: top - half, w: right - left + lineWidth, h: lineWidth },
    { x: left - half, y: bottom - half, w: right - left + lineWidth, h: lineWidth },
    { x: left - half, y: top + half, w: lineWidth, h: bottom - top - lineWidth },
    { x: right - half, y: top + half, w: lineWidth, h: bottom - top - lineWidth },
  ].filter((r) => r.w > 0 && r.h > 0);
}

// Composite `color` once over every device pixel one of `rects` ({x, y, w, h, t}) covers.
function paint(ctx, rects, color) {
  const width = ctx._width;
  const covered = new Uint8Array(width * ctx._height);
  for (const r of rects) {
    const [x0, y0, x1, y1] = deviceBounds(r.t, r.x, r.y, r.w, r.h, width, ctx._height);
    for (let row = y0; row < y1; row++) covered.fill(1, row * width + x0, row * width + x1);
  }
  const [red, green, blue, alpha] = color;
  for (let i = 0; i < covered.length; i++) {
    if (covered[i]) ctx._composite(i * 4, red, green, blue, alpha * 255);
  }
}

function installPaths(Context) {
  const proto = Context.prototype;
  const path = (ctx) => {
    if (!ctx._path) ctx._path = [];
    return ctx._path;
  };
  proto.beginPath = function beginPath() { this._path = []; };
  proto.closePath = function closePath() {}; // a rectangle subpath is already closed
  proto.rect = function rect(x, y, w, h) {
    if (arguments.length < 4) throw new TypeError(`Failed to execute 'rect' on 'CanvasRenderingContext2D': 4 arguments required, but only ${arguments.length} present.`);
    const values = [x, y, w, h].map(Number);
    if (!values.every(Number.isFinite)) return; // HTML: infinite or NaN arguments are ignored
    const [rx, ry, rw, rh] = values;
    path(this).push({ x: rx, y: ry, w: rw, h: rh, t: this._state.transform.slice() });
  };
  proto.fill = function fill() {
    this._sync();
    paint(this, path(this), this._state.fillStyle);
  };
  proto.stroke = function stroke() {
    this._sync();
    const lineWidth = this._state.lineWidth;
    paint(this, path(this).flatMap((r) => outline(r, lineWidth).map((o) => ({ ...o, t: r.t }))),
      this._state.strokeStyle);
  };
  proto.strokeRect = function strokeRect(x, y, w, h) {
    this._sync();
    const values = [x, y, w, h].map(Number);
    if (!values.every(Number.isFinite)) return;
    const [rx, ry, rw, rh] = values;
    const t = this._state.transform.slice();
    paint(this, outline({ x: rx, y: ry, w: rw, h: rh }, this._state.lineWidth).map((o) => ({ ...o, t })),
      this._state.strokeStyle);
  };
}

module.exports = { deviceBounds, installPaths };
