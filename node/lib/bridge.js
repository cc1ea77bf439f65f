'use strict'
// The channel to the Python child (pywebgl/bridge/README.md): two FIFOs, blocking
// fs.writeSync / fs.readSync on plain fds, one batch of queued calls per request frame.

const fs = require('fs')
const os = require('os')
const path = require('path')
const childProcess = require('child_process')
const { TABLE, EXT_TABLE } = require('./idl')
const { classes, extensionClass, TOKEN } = require('./objects')

const REPO_ROOT = path.resolve(__dirname, '..', '..')
const FLAG_REPLY = 1
const MAX_BATCH = 1 << 20 // send queued calls once they hold this many bytes
const COPY_LIMIT = 1 << 16 // blobs this large are sent with their call instead of copied
const CONNECT_TIMEOUT_MS = Number(process.env.PYWEBGL_BRIDGE_TIMEOUT_MS || 120000)
const SPIN_NS = 200000n // how long a reply is polled for before a blocking read

const sleepCell = new Int32Array(new SharedArrayBuffer(4))
function sleep (ms) { Atomics.wait(sleepCell, 0, 0, ms) }

class BridgeError extends Error {}

// Object and context ids are unique in the process, across bridges: an object of a dead
// bridge passed to a context of a new one is a foreign object there, never another's.
let idBase = 1

// True while the process `pid` exists and is not a zombie (a child that already exited).
function alive (pid) {
  try {
    const stat = fs.readFileSync(`/proc/${pid}/stat`, 'latin1')
    return !/^\d+ \(.*\) [ZX]/.test(stat)
  } catch (e) {
    try { process.kill(pid, 0); return true } catch (e2) { return false }
  }
}

class Bridge {
  constructor () {
    this.text = '' // queued calls: ",code,arg,..." (the leading comma is dropped at send)
    this.blobs = [] // [Uint8Array, kind] per blob
    this.blobBytes = 0
    this.sendNow = false // a large blob is queued: send with its call
    this.currentContext = 0
    this.nextId = idBase
    this.dead = false
    this.deathReason = ''
    this.contexts = new Map() // context id -> WebGLRenderingContext
    this.released = []
    this.objects = new Map() // object id -> WeakRef(JS object), for results
    this.finalizer = new FinalizationRegistry(id => {
      const ref = this.objects.get(id)
      if (ref && ref.deref()) return // a newer JS object carries this id now
      this.objects.delete(id)
      this.released.push(id) // Python forgets the id at the next send
    })
    this.reqFd = -1
    this.repFd = -1
    this.child = null
    this.readBuf = Buffer.allocUnsafe(1 << 16)
    this.replyBlobs = []
  }

  // Spawn Python and connect; throws BridgeError with a reason on failure.
  start () {
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'pywebgl-'))
    this.dir = dir
    const req = path.join(dir, 'request')
    const rep = path.join(dir, 'reply')
    try {
      childProcess.execFileSync('mkfifo', ['-m', '600', req, rep], { stdio: 'ignore' })
    } catch (e) {
      throw new BridgeError(`cannot create FIFOs with mkfifo: ${e.message}`)
    }
    const python = process.env.PYWEBGL_PYTHON || 'python3'
    const env = Object.assign({}, process.env)
    // The repo's own pywebgl first, so the Python side matches this package's IDL table.
    if (fs.existsSync(path.join(REPO_ROOT, 'pywebgl', 'bridge', '__main__.py'))) {
      env.PYTHONPATH = env.PYTHONPATH ? `${REPO_ROOT}${path.delimiter}${env.PYTHONPATH}` : REPO_ROOT
    }
    const child = childProcess.spawn(python, ['-m', 'pywebgl.bridge', req, rep], {
      stdio: ['ignore', 'ignore', 'inherit'],
      env
    })
    child.on('error', () => {}) // reported synchronously below (no pid)
    child.unref()
    this.child = child
    if (child.pid === undefined) {
      this._cleanup()
      throw new BridgeError(`cannot start Python (${python}); set PYWEBGL_PYTHON`)
    }
    try {
      this._connect(req, rep, child.pid)
    } finally {
      this._cleanup()
    }
    const hello = this._readReply()
    if (!hello || !hello.hello) throw new BridgeError('the Python bridge did not greet')
    if (hello.hello.idl !== TABLE.sha256 || hello.hello.ext !== EXT_TABLE.sha256) {
      throw new BridgeError('the Python pywebgl was generated from another IDL table')
    }
    process.on('exit', () => { if (!this.dead) this.send(false) })
  }

  _connect (req, rep, pid) {
    const deadline = Date.now() + CONNECT_TIMEOUT_MS
    const { O_WRONLY, O_RDONLY, O_NONBLOCK } = fs.constants
    // 1. the request FIFO: a non-blocking open fails (ENXIO) until Python opens it to read
    let probe = -1
    while (probe < 0) {
      try {
        probe = fs.openSync(req, O_WRONLY | O_NONBLOCK)
      } catch (e) {
        if (e.code !== 'ENXIO') throw new BridgeError(`cannot open ${req}: ${e.message}`)
        if (!alive(pid)) throw new BridgeError('the Python bridge exited during start-up (see stderr)')
        if (Date.now() > deadline) throw new BridgeError('the Python bridge did not start in time')
        sleep(2)
      }
    }
    this.reqFd = fs.openSync(req, O_WRONLY) // blocking fd; a reader exists, so no wait
    fs.closeSync(probe)
    // 2. the reply FIFO: opened non-blocking (never waits), polled until Python's hello
    const repProbe = fs.openSync(rep, O_RDONLY | O_NONBLOCK)
    const first = Buffer.allocUnsafe(4096)
    let got = 0
    while (true) {
      let n = 0
      try {
        n = fs.readSync(repProbe, first, got, first.length - got, null)
      } catch (e) {
        if (e.code !== 'EAGAIN') throw new BridgeError(`cannot read ${rep}: ${e.message}`)
      }
      got += n
      if (got >= 4 && got >= 4 + first.readUInt32LE(0)) break
      if (!alive(pid)) throw new BridgeError('the Python bridge exited during start-up (see stderr)')
      if (Date.now() > deadline) throw new BridgeError('the Python bridge did not answer in time')
      if (n === 0) sleep(1)
    }
    this.repFd = fs.openSync(rep, O_RDONLY) // blocking; the writer is connected
    this.repSpinFd = repProbe // the same FIFO, non-blocking: polled briefly before blocking
    this.pending = first.subarray(0, got)
  }

  _cleanup () {
    try { fs.rmSync(this.dir, { recursive: true, force: true }) } catch (e) {}
  }

  // -- objects ---------------------------------------------------------------------------
  track (id, obj) {
    this.objects.set(id, new WeakRef(obj))
    this.finalizer.register(obj, id)
  }

  // The JS object for an id in a result: the same object while it lives, else a new one.
  object (id, className, s) {
    const ref = this.objects.get(id)
    const known = ref && ref.deref()
    if (known) return known
    const Cls = classes[className] || extensionClass(className || 'WebGLObject')
    const obj = new Cls(TOKEN, id, s && s.gl)
    this.track(id, obj)
    return obj
  }

  // -- queueing -------------------------------------------------------------------------
  select (ctxId) {
    if (this.currentContext !== ctxId) {
      this.text += ',-1,' + ctxId
      this.currentContext = ctxId
    }
  }

  queue (text) {
    this.text += text
    if (this.sendNow || this.text.length > MAX_BATCH) this.send(false)
  }

  // WebGL takes an array argument's contents at the call, but a queued call is sent later:
  // a small blob is copied now (a page may reuse one Float32Array for successive uniform
  // calls); a large one is not copied but sent with the call that queues it (queue() runs
  // before that call returns to the caller).
  blob (bytes, kind) {
    if (bytes.byteLength >= COPY_LIMIT) {
      this.sendNow = true
    } else {
      bytes = Buffer.from(bytes)
    }
    this.blobs.push(bytes, kind)
    this.blobBytes += bytes.byteLength
    return (this.blobs.length >> 1) - 1
  }

  maybeSend () {
    if (this.blobBytes > MAX_BATCH || this.text.length > MAX_BATCH) this.send(false)
  }

  // Send the queued calls; with wantReply, wait for and return the decoded reply object.
  send (wantReply) {
    if (this.dead) return null
    this.sendNow = false
    // Objects the GC collected are forgotten after every call queued so far; with a reply
    // wanted, the value-returning call must stay last, so the release waits for the next send.
    let released = null
    if (this.released.length) {
      released = ',-8,[' + this.released.join(',') + ']'
      this.released = []
      if (!wantReply) {
        this.text += released
        released = null
      }
    }
    if (!this.text && !wantReply) return null
    const text = this.text ? '[' + this.text.slice(1) + ']' : '[]'
    const blobs = this.blobs
    this.text = ''
    this.blobs = []
    this.blobBytes = 0
    const textLen = Buffer.byteLength(text)
    let size = 8 + textLen
    for (let i = 0; i < blobs.length; i += 2) size += 8 + blobs[i].byteLength
    const head = Buffer.allocUnsafe(12 + textLen)
    head.writeUInt32LE(size, 0)
    head.writeUInt32LE(wantReply ? FLAG_REPLY : 0, 4)
    head.writeUInt32LE(textLen, 8)
    head.write(text, 12)
    try {
      if (blobs.length === 0) {
        writeAll(this.reqFd, head)
      } else {
        const parts = [head]
        for (let i = 0; i < blobs.length; i += 2) {
          const h = Buffer.alloc(8)
          h.writeUInt32LE(blobs[i].byteLength, 0)
          h[4] = blobs[i + 1]
          parts.push(h, blobs[i])
        }
        writevAll(this.reqFd, parts)
      }
      const reply = wantReply ? this._readReply() : null
      if (released) this.text = released + this.text
      return reply
    } catch (e) {
      this.die(e.code === 'EPIPE' ? 'the Python bridge exited' : `bridge I/O failed: ${e.message}`)
      return null
    }
  }

  // -- replies --------------------------------------------------------------------------
  // One reply frame.  Small replies arrive in one read into the reused buffer; reply blobs
  // may alias it, so callers copy what they keep before the next call.
  _readReply () {
    let buf = this.readBuf
    let got = 0
    if (this.pending && this.pending.length) {
      got = this.pending.copy(buf, 0)
      this.pending = null
    }
    while (got < 4) got += this._readSome(buf, got)
    const total = 4 + buf.readUInt32LE(0)
    if (total > buf.length) {
      const big = Buffer.allocUnsafe(total)
      buf.copy(big, 0, 0, got)
      buf = big
    }
    while (got < total) got += this._readSome(buf, got, total - got)
    const payload = buf.subarray(4, total)
    const textLen = payload.readUInt32LE(0)
    const reply = JSON.parse(payload.toString('utf8', 4, 4 + textLen))
    const blobs = []
    let pos = 4 + textLen
    while (pos < payload.length) {
      const n = payload.readUInt32LE(pos)
      blobs.push(payload.subarray(pos + 4, pos + 4 + n))
      pos += 4 + n
    }
    this.replyBlobs = blobs
    return reply
  }

  // A reply usually comes within tens of microseconds: poll the non-blocking fd for up to
  // SPIN_NS before sleeping in read(), so waking this process is not part of the round trip.
  _readSome (buf, offset, max) {
    const len = max || buf.length - offset
    const until = process.hrtime.bigint() + SPIN_NS
    while (this.repSpinFd >= 0) {
      try {
        const n = fs.readSync(this.repSpinFd, buf, offset, len, null)
        if (n > 0) return n
        break // end of file: the blocking read below reports it
      } catch (e) {
        if (e.code !== 'EAGAIN' || process.hrtime.bigint() > until) break
      }
    }
    const r = fs.readSync(this.repFd, buf, offset, len, null)
    if (r === 0) throw Object.assign(new Error('end of file'), { code: 'EOF' })
    return r
  }

  // -- death ----------------------------------------------------------------------------
  die (reason) {
    if (this.dead) return
    this.dead = true
    this.deathReason = reason
    idBase = this.nextId
    for (const fd of [this.reqFd, this.repFd, this.repSpinFd]) {
      try { if (fd >= 0) fs.closeSync(fd) } catch (e) {}
    }
    this.reqFd = this.repFd = this.repSpinFd = -1
    for (const ctx of this.contexts.values()) ctx._markLost(reason)
  }
}

function writeAll (fd, buf) {
  let off = 0
  while (off < buf.length) off += fs.writeSync(fd, buf, off, buf.length - off)
}

function writevAll (fd, parts) {
  let total = 0
  for (const p of parts) total += p.byteLength
  let written = fs.writevSync(fd, parts)
  while (written < total) {
    // a partial writev (a signal): finish part by part
    let skip = written
    const rest = []
    for (const p of parts) {
      if (skip >= p.byteLength) { skip -= p.byteLength; continue }
      rest.push(skip ? p.subarray(skip) : p)
      skip = 0
    }
    parts = rest
    total -= written
    written = fs.writevSync(fd, parts)
  }
}

let shared = null
// The one bridge of this Node process (started at the first createContext).
function getBridge () {
  if (shared === null || shared.dead) {
    if (shared) idBase = Math.max(idBase, shared.nextId)
    const b = new Bridge()
    b.start()
    shared = b
  }
  return shared
}

// The running bridge's Python process id, or null (diagnostics, tests)
function bridgePid () {
  return shared && !shared.dead && shared.child ? shared.child.pid : null
}

module.exports = { Bridge, BridgeError, getBridge, bridgePid, FLAG_REPLY }
