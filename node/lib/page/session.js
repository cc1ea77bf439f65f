'use strict';
// A page session: one page, kept open and driven one FORMAT.md action at a time, for callers
// that need frames as they go (`pywebgl batch PAGE.html` renders a chunk of frames this way).
//
// Requests are JSON lines on `input`, answers JSON lines through `emit`, one per request:
//   started          -> {event: 'ready', page_errors: [...]}      or {event: 'error', message}
//   {do: ...}        -> {event: 'ok', clock_ms}                    (any action but capture)
//   {do: 'capture', file: PATH}
//                    -> {event: 'capture', file, width, height, clock_ms}: the drawing buffer
//                       as raw RGBA bytes, rows top-down (as `capture` in a scenario reads it)
//   a bad request or a failed action -> {event: 'error', message}; the session goes on.
// The session ends, closing the page, when `input` ends.  The page is the same one `runJob`
// would run with the same options, so frame i here is frame i of `pywebgl js --scenario`.

const fs = require('node:fs');
const readline = require('node:readline');
const { Page } = require('./page');
const { parseAction } = require('./scenario');

const messageOf = (error) => (error && error.message ? error.message : String(error));

async function answer(page, request) {
  if (request === null || typeof request !== 'object' || request.do !== 'capture') {
    await page.runAction(parseAction(request, 'request'));
    return { event: 'ok', clock_ms: page.clock.now };
  }
  if (typeof request.file !== 'string' || request.file === '') {
    throw new Error("request: a session 'capture' needs the 'file' to write the pixels to");
  }
  const shot = page.capture();
  fs.writeFileSync(request.file, Buffer.from(shot.data.buffer, shot.data.byteOffset, shot.data.byteLength));
  return { event: 'capture', file: request.file, width: shot.width, height: shot.height, clock_ms: page.clock.now };
}

// options: as runJob's ({epochMs, seed, forcedAttributes, defaultSize, log}) plus emit(event).
// Returns false if the page did not load.
async function runSession(file, input, options) {
  const emit = options.emit;
  const page = new Page({
    epochMs: options.epochMs, seed: options.seed, forcedAttributes: options.forcedAttributes,
    defaultSize: options.defaultSize, log: options.log,
  });
  try {
    try {
      await page.load(file);
    } catch (error) {
      emit({ event: 'error', message: messageOf(error) });
      return false;
    }
    emit({ event: 'ready', page_errors: page.errors });
    const lines = readline.createInterface({ input, crlfDelay: Infinity });
    for await (const line of lines) {
      if (line.trim() === '') continue;
      try {
        emit(await answer(page, JSON.parse(line)));
      } catch (error) {
        emit({ event: 'error', message: messageOf(error) });
      }
    }
    return true;
  } finally {
    page.close();
  }
}

module.exports = { runSession };
