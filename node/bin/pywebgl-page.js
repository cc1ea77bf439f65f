#!/usr/bin/env node
'use strict';
// Run an HTML WebGL page unmodified on pywebgl and write its drawing buffer as PNGs.
//
//   node bin/pywebgl-page.js PAGE.html [--scenario FILE.json] [--out DIR] [--size WxH]
//                                      [--frames N] [--dt MS]
//   node bin/pywebgl-page.js --jobs JOBS.json        (the form `pywebgl js` / `replay --pages` use)
//   node bin/pywebgl-page.js --session SESSION.json  (one page driven over stdin: `pywebgl batch`)
//
// Without --scenario: load the page (its scripts, body.onload, then every image and
// XMLHttpRequest), step --frames frames (default 1) of --dt ms (default 16) and capture
// DIR/frame.png.  A scenario file is a FORMAT.md action list; each capture writes
// DIR/<tag>.png.  --size sets the size of canvases that have no width/height attributes.
// JOBS.json: {"out": DIR, "epoch_ms", "seed", "forced_attributes", "size": [w, h] | null,
// "jobs": [{"name", "page", "actions", "files": {tag: file}}]}; events are written to stdout
// as JSON lines.  Exit status: 0, 1 if a page failed to load or a scenario failed, 2 for a
// usage error (one line on stderr).
// SESSION.json: {"page", "epoch_ms", "seed", "forced_attributes", "size"}; the page then takes
// one action a line on stdin and answers each on stdout (lib/page/session.js) until stdin ends.

const fs = require('node:fs');
const { runJobs } = require('../lib/page/run');
const { runSession } = require('../lib/page/session');

class UsageError extends Error {}

function parseSize(text) {
  const match = /^(\d+)x(\d+)$/.exec(text || '');
  if (!match || Number(match[1]) < 1 || Number(match[2]) < 1) {
    throw new UsageError(`--size expects WxH (e.g. 640x480), got ${JSON.stringify(text)}`);
  }
  return { width: Number(match[1]), height: Number(match[2]) };
}

function wholeNumber(text, flag) {
  if (!/^\d+$/.test(text || '')) throw new UsageError(`${flag} expects a whole number, got ${JSON.stringify(text)}`);
  return Number(text);
}

function readJSON(file, what) {
  let text;
  try {
    text = fs.readFileSync(file, 'utf8');
  } catch (error) {
    throw new UsageError(`cannot read ${what} ${file}: ${error.code === 'ENOENT' ? 'no such file' : error.message}`);
  }
  try {
    return JSON.parse(text);
  } catch (error) {
    throw new UsageError(`${what} ${file} is not valid JSON: ${error.message}`);
  }
}

function parseArgs(argv) {
  const args = { page: null, scenario: null, out: '.', size: null, frames: 1, dt: 16, jobs: null, session: null };
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    const value = () => {
      if (i + 1 >= argv.length) throw new UsageError(`${arg} needs a value`);
      return argv[++i];
    };
    if (arg === '--scenario') args.scenario = value();
    else if (arg === '--out') args.out = value();
    else if (arg === '--size') args.size = parseSize(value());
    else if (arg === '--frames') args.frames = wholeNumber(value(), '--frames');
    else if (arg === '--dt') args.dt = wholeNumber(value(), '--dt');
    else if (arg === '--jobs') args.jobs = value();
    else if (arg === '--session') args.session = value();
    else if (arg.startsWith('-')) throw new UsageError(`unknown option ${arg}`);
    else if (args.page === null) args.page = arg;
    else throw new UsageError(`unexpected argument ${arg}`);
  }
  if (args.jobs === null && args.session === null && args.page === null) {
    throw new UsageError('expected PAGE.html (or --jobs FILE, or --session FILE)');
  }
  return args;
}

async function main() {
  let args;
  let jobs;
  let options;
  try {
    args = parseArgs(process.argv.slice(2));
    if (args.session !== null) {
      const spec = readJSON(args.session, 'session file');
      if (!spec || typeof spec.page !== 'string') throw new UsageError(`session file ${args.session} needs "page"`);
      const emit = (event) => process.stdout.write(`${JSON.stringify(event)}\n`);
      return (await runSession(spec.page, process.stdin, {
        epochMs: spec.epoch_ms,
        seed: spec.seed,
        forcedAttributes: spec.forced_attributes,
        defaultSize: Array.isArray(spec.size) ? { width: spec.size[0], height: spec.size[1] } : null,
        emit,
      })) ? 0 : 1;
    }
    if (args.jobs !== null) {
      const spec = readJSON(args.jobs, 'jobs file');
      if (!spec || !Array.isArray(spec.jobs) || typeof spec.out !== 'string') {
        throw new UsageError(`jobs file ${args.jobs} needs "out" and a "jobs" list`);
      }
      jobs = spec.jobs;
      options = {
        out: spec.out,
        epochMs: spec.epoch_ms,
        seed: spec.seed,
        forcedAttributes: spec.forced_attributes,
        defaultSize: Array.isArray(spec.size) ? { width: spec.size[0], height: spec.size[1] } : null,
        emit: (event) => process.stdout.write(`${JSON.stringify(event)}\n`),
      };
    } else {
      if (!fs.existsSync(args.page)) throw new UsageError(`no such page ${args.page}`);
      const actions = args.scenario !== null
        ? readJSON(args.scenario, 'scenario')
        : [{ do: 'frames', count: args.frames, dt: args.dt }, { do: 'capture', tag: 'frame' }];
      jobs = [{ page: args.page, actions }];
      options = {
        out: args.out,
        defaultSize: args.size,
        emit: (event) => {
          if (event.event === 'capture') process.stdout.write(`${event.file}\n`);
          else if (event.event === 'error') process.stderr.write(`pywebgl-page: error: ${event.message}\n`);
        },
      };
    }
  } catch (error) {
    if (!(error instanceof UsageError)) throw error;
    process.stderr.write(`pywebgl-page: error: ${error.message}\n`);
    return 2;
  }
  return (await runJobs(jobs, options)) ? 0 : 1;
}

main().then((status) => { process.exitCode = status; });
