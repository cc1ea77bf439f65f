// Replays pywebgl's recorded WebGL command lists on the browser's real WebGL context.
// The encoding is described in pywebgl/viewer/remote.py: one message per frame holding
// [name, [args...]] or [name, [args...], handle]; objects are {"o": id}, uniform locations
// {"u": handle}, typed data {"b": blob, "k": "Float32Array"}, image sources
// {"img": blob, "w": w, "h": h} (straight RGBA rows, wrapped in an ImageData) and non-finite
// numbers {"n": "NaN"}.  pywebgl has already validated every call; anything the browser still
// objects to (getError, exceptions, compile/link failures) is collected in the frame report.

const TYPED = {
  Float32Array, Float64Array, Int8Array, Uint8Array, Int16Array, Uint16Array, Int32Array,
  Uint32Array,
};
const NONFINITE = { NaN: NaN, Infinity: Infinity, "-Infinity": -Infinity };
const GL_NO_ERROR = 0;

export class Replayer {
  constructor(canvas, attributes) {
    this.canvas = canvas;
    this.gl = canvas.getContext("webgl", attributes) ||
      canvas.getContext("experimental-webgl", attributes);
    this.objects = new Map(); // pywebgl _id -> WebGL object
    this.locations = new Map(); // recorder handle -> WebGLUniformLocation
    this.locationNames = new Map(); // handle -> uniform name (for inspection / tests)
    this.uniforms = {}; // uniform name -> last values set (debugging aid, read by tests)
    this.frames = 0;
    this.commands = 0;
    this.lost = false;
    this.onlost = null;
    this.onrestored = null;
    this.disposed = false;
    canvas.addEventListener("webglcontextlost", (event) => {
      event.preventDefault();
      this.lost = true;
      if (this.onlost && !this.disposed) this.onlost();
    });
    canvas.addEventListener("webglcontextrestored", () => {
      this.lost = false;
      if (this.onrestored) this.onrestored();
    });
  }

  get ok() {
    return this.gl !== null;
  }

  // Give the context back now (browsers keep only a few alive; a lesson restart makes a new one).
  dispose() {
    this.disposed = true;
    const ext = this.gl && this.gl.getExtension("WEBGL_lose_context");
    if (ext) ext.loseContext();
    if (this.extensions) this.extensions.clear();
    this.objects.clear();
    this.locations.clear();
  }

  // Replay one frame.  Returns {errors: [GL codes], messages: [text]}.
  replay(header, buffer, payloadOffset) {
    const gl = this.gl;
    const report = { errors: [], messages: [] };
    if (!gl || this.lost || gl.isContextLost()) {
      return report;
    }
    const blobs = header.blobs || [];
    const decode = (value, name) => {
      if (value === null || typeof value !== "object") return value;
      if (Array.isArray(value)) return value.map((v) => decode(v, name));
      if ("o" in value) return this.objects.has(value.o) ? this.objects.get(value.o) : null;
      if ("u" in value) return this.locations.has(value.u) ? this.locations.get(value.u) : null;
      if ("n" in value) return NONFINITE[value.n];
      if ("b" in value) {
        const [offset, length] = blobs[value.b];
        const Ctor = TYPED[value.k] || Uint8Array;
        return new Ctor(buffer, payloadOffset + offset, length / Ctor.BYTES_PER_ELEMENT);
      }
      if ("img" in value) {
        const [offset, length] = blobs[value.img];
        const pixels = new Uint8ClampedArray(buffer, payloadOffset + offset, length);
        return new ImageData(pixels, value.w, value.h);
      }
      throw new Error(`${name}: unknown argument encoding ${JSON.stringify(value)}`);
    };
    for (const command of header.cmds) {
      const [name, rawArgs, handle] = command;
      this.commands += 1;
      try {
        if (name === "_free") {
          for (const h of rawArgs) {
            this.locations.delete(h);
            this.locationNames.delete(h);
          }
          continue;
        }
        // "EXTENSION.method": a call on the browser's own extension object
        const dot = name.indexOf(".");
        const target = dot < 0 ? gl : this.extension(name.slice(0, dot));
        const fn = target ? target[name.slice(dot + 1)] : undefined;
        if (typeof fn !== "function") {
          report.messages.push(`${name}: not a WebGL function in this browser`);
          continue;
        }
        const args = rawArgs.map((a) => decode(a, name));
        const result = fn.apply(target, args);
        if (handle !== undefined) {
          if (name === "getUniformLocation") {
            this.locations.set(handle, result);
            this.locationNames.set(handle, args[1]);
          } else {
            this.objects.set(handle, result);
          }
        }
        this.afterCall(name, args, rawArgs, result, report);
      } catch (err) {
        report.messages.push(`${name}: ${err && err.message ? err.message : err}`);
      }
    }
    for (let i = 0; i < 16; i++) {
      const code = gl.getError();
      if (code === GL_NO_ERROR || code === gl.CONTEXT_LOST_WEBGL) break;
      report.errors.push(code);
    }
    this.frames += 1;
    return report;
  }

  // The browser's extension object (getExtension was replayed when the page enabled it)
  extension(name) {
    if (!this.extensions) this.extensions = new Map();
    if (!this.extensions.has(name)) this.extensions.set(name, this.gl.getExtension(name));
    return this.extensions.get(name);
  }

  afterCall(name, args, rawArgs, result, report) {
    const gl = this.gl;
    const method = name.slice(name.indexOf(".") + 1);
    if (method.startsWith("delete") && rawArgs[0] && rawArgs[0].o !== undefined) {
      this.objects.delete(rawArgs[0].o);
    } else if (name === "compileShader") {
      if (args[0] && !gl.getShaderParameter(args[0], gl.COMPILE_STATUS)) {
        const log = gl.getShaderInfoLog(args[0]);
        report.messages.push(`shader #${rawArgs[0].o} failed to compile in the browser: ${log}`);
      }
    } else if (name === "linkProgram") {
      if (args[0] && !gl.getProgramParameter(args[0], gl.LINK_STATUS)) {
        const log = gl.getProgramInfoLog(args[0]);
        report.messages.push(`program #${rawArgs[0].o} failed to link in the browser: ${log}`);
      }
    } else if (name === "getExtension" && result === null) {
      report.messages.push(`the browser lacks extension ${args[0]}`);
    } else if (name.startsWith("uniform") && rawArgs[0] && rawArgs[0].u !== undefined) {
      const uname = this.locationNames.get(rawArgs[0].u);
      if (uname !== undefined) {
        const values = name.startsWith("uniformMatrix") ? args[2] : args.slice(1);
        this.uniforms[uname] = Array.from(
          values.length === 1 && typeof values[0] === "object" ? values[0] : values,
        );
      }
    }
  }

  // The drawing buffer as top-down RGBA rows (readPixels gives bottom-up).
  readTopDown() {
    const gl = this.gl;
    const w = gl.drawingBufferWidth;
    const h = gl.drawingBufferHeight;
    const raw = new Uint8Array(w * h * 4);
    const bound = gl.getParameter(gl.FRAMEBUFFER_BINDING);
    if (bound) gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, raw);
    if (bound) gl.bindFramebuffer(gl.FRAMEBUFFER, bound);
    const out = new Uint8Array(raw.length);
    const row = w * 4;
    for (let y = 0; y < h; y++) {
      out.set(raw.subarray((h - 1 - y) * row, (h - y) * row), y * row);
    }
    return { width: w, height: h, data: out };
  }
}

// Decodes PNG frames to their exact RGBA bytes (a 2D canvas would premultiply and lose
// precision where alpha < 255): upload to a texture with no conversions, read it back.
export class ExactDecoder {
  constructor() {
    this.canvas = document.createElement("canvas");
    this.canvas.width = this.canvas.height = 1;
    this.gl = this.canvas.getContext("webgl", { antialias: false });
    if (this.gl) {
      const gl = this.gl;
      this.texture = gl.createTexture();
      this.framebuffer = gl.createFramebuffer();
    }
  }

  async decode(blob) {
    const gl = this.gl;
    const bitmap = await createImageBitmap(blob, {
      premultiplyAlpha: "none",
      colorSpaceConversion: "none",
    });
    const w = bitmap.width;
    const h = bitmap.height;
    if (!gl) {
      const c = new OffscreenCanvas(w, h);
      const ctx = c.getContext("2d");
      ctx.drawImage(bitmap, 0, 0);
      return { width: w, height: h, data: new Uint8Array(ctx.getImageData(0, 0, w, h).data.buffer), bitmap };
    }
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, bitmap);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, this.texture, 0);
    const data = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, data); // texture row 0 = image top
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return { width: w, height: h, data, bitmap };
  }
}

// Per-pixel comparison of two top-down RGBA images of one size.  `premultiply` compares in
// premultiplied space (the software frame arrives straight, the drawing buffer is
// premultiplied).  Fills `out` (ImageData) with the difference picture.
export function compareImages(soft, browser, { premultiply = false, threshold = 16, out = null } = {}) {
  const a = soft.data;
  const b = browser.data;
  const n = soft.width * soft.height;
  let differing = 0;
  let over = 0;
  let maxDelta = 0;
  let sum = 0;
  const pix = out ? out.data : null;
  for (let i = 0; i < n; i++) {
    const k = i * 4;
    let r = a[k], g = a[k + 1], bl = a[k + 2];
    const al = a[k + 3];
    if (premultiply && al !== 255) {
      r = Math.round((r * al) / 255);
      g = Math.round((g * al) / 255);
      bl = Math.round((bl * al) / 255);
    }
    const d = Math.max(
      Math.abs(r - b[k]), Math.abs(g - b[k + 1]), Math.abs(bl - b[k + 2]), Math.abs(al - b[k + 3]),
    );
    if (d > 0) differing++;
    if (d > threshold) over++;
    if (d > maxDelta) maxDelta = d;
    sum += d;
    if (pix) {
      if (d === 0) {
        const lum = (a[k] * 0.3 + a[k + 1] * 0.59 + a[k + 2] * 0.11) * 0.25;
        pix[k] = pix[k + 1] = pix[k + 2] = lum;
      } else {
        pix[k] = Math.min(255, 96 + d * 8);
        pix[k + 1] = d > threshold ? 255 : 0;
        pix[k + 2] = 0;
      }
      pix[k + 3] = 255;
    }
  }
  return { differing, over, maxDelta, total: n, meanDelta: sum / n, threshold };
}
