'use strict';
// Animation frames that end with compositing, as a browser's event loop does (HTML "update the
// rendering": run the animation frame callbacks, then paint). Each frame, at 60 Hz, runs the
// callbacks requested before it, once, in order, with one timestamp, then presents every WebGL
// canvas of the window's document: a drawing buffer drawn into since the last frame becomes the shown frame
// and, with preserveDrawingBuffer false, is cleared (WebGL 1.0 section 2.2, "The Drawing
// Buffer"). Pages see it after wtu.waitForComposite (5 frames) and readPixels / drawImage.
// This replaces jsdom's own requestAnimationFrame, which has no paint step to hook.

const PRESENT = Symbol.for('pywebgl.present');
const FRAME_MS = 1000 / 60;

// `contexts()`: the window's WebGL contexts now; `report(error)`: a callback's exception (the
// next callback still runs, as in a browser).
function installCompositing(window, contexts, report) {
  let queue = []; // [{id, callback}]
  let nextId = 1;
  let timer = null;

  const present = () => {
    for (const gl of contexts()) {
      // a canvas outside the document is never painted, so its buffer stays as drawn
      // (conformance canvas/buffer-offscreen-test.html)
      if (gl.canvas && gl.canvas.isConnected === false) continue;
      try {
        if (typeof gl[PRESENT] === 'function') gl[PRESENT]();
      } catch (error) {
        report(error);
      }
    }
  };

  const frame = () => {
    timer = null;
    const callbacks = queue;
    queue = [];
    const now = window.performance.now();
    for (const { callback } of callbacks) {
      try {
        callback.call(window, now);
      } catch (error) {
        report(error);
      }
    }
    present();
  };

  // The next frame starts on the 60 Hz grid of the window's clock.
  const schedule = () => {
    if (timer !== null) return;
    const now = window.performance.now();
    timer = window.setTimeout(frame, Math.max(0, Math.ceil(now / FRAME_MS) * FRAME_MS - now));
  };

  window.requestAnimationFrame = function requestAnimationFrame(callback) {
    if (typeof callback !== 'function') {
      throw new window.TypeError("Failed to execute 'requestAnimationFrame' on 'Window': "
        + "The callback provided as parameter 1 is not a function.");
    }
    const id = nextId++;
    queue.push({ id, callback });
    schedule();
    return id;
  };
  window.cancelAnimationFrame = function cancelAnimationFrame(id) {
    queue = queue.filter((entry) => entry.id !== id);
  };
  return { present };
}

module.exports = { installCompositing, FRAME_MS };
