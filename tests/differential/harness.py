"""Differential harness: one scene, two WebGL implementations, the same calls.

A *scene* is a plain function ``scene(gl)`` written against the WebGL 1.0 API names (constants
as ``gl.TRIANGLES``, typed arrays as NumPy arrays, image sources as :class:`Img`).  It runs

* in Python on ``pywebgl.Canvas(w, h).getContext("webgl", attrs)`` through :class:`Recorder`,
  a thin proxy that forwards every call to pywebgl and writes it into a JSON-able command list
  (independently of pywebgl's verdict on it: the browser judges the calls for itself), and
* in Chromium (ANGLE on SwiftShader, the implementation that made ../shared/reference) by the
  small replayer in ``REPLAYER_JS``, on a fresh canvas of the same size and attributes.

Outputs compared: every ``readPixels`` the scene makes (the destination array's bytes after the
call, padding included), every ``getError``/``checkFramebufferStatus`` answer, and a final
``readPixels(0, 0, w, h, RGBA, UNSIGNED_BYTE)`` of whatever framebuffer is bound at the end.

Encoding of one command: ``[name, [args...], handle?]``; args are JSON numbers/bools/strings/
null, ``{"o": handle}`` for objects the scene got back from an earlier call (buffers,
textures, uniform locations, ...), ``{"b": blob, "k": "Float32Array"}`` for typed data,
``{"img": blob, "w": w, "h": h}`` for an ImageData source, ``{"n": "NaN"}`` for non-finite.
Attribute locations: before every ``linkProgram`` the recorder pins pywebgl's locations with
``bindAttribLocation`` in the browser (bindings take effect at link, ES 2.0.25 section 2.10.4),
so ``getAttribLocation`` answers from pywebgl hold on both sides.
"""

from __future__ import annotations

import base64
import json
import math
import os
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

Scene = Callable[[Any], None]

TYPED = {
    np.dtype(np.float32): "Float32Array",
    np.dtype(np.int8): "Int8Array",
    np.dtype(np.uint8): "Uint8Array",
    np.dtype(np.int16): "Int16Array",
    np.dtype(np.uint16): "Uint16Array",
    np.dtype(np.int32): "Int32Array",
    np.dtype(np.uint32): "Uint32Array",
}
OUTPUT_QUERIES = ("getError", "checkFramebufferStatus")


@dataclass
class Img:
    """An ImageData stand-in: straight RGBA bytes, top row first (what pywebgl accepts as an
    ImageData-like source and what the replayer wraps in a real ``ImageData``)."""

    width: int
    height: int
    data: bytes


@dataclass
class Run:
    """What one implementation produced for one scene."""

    outputs: list[np.ndarray] = field(default_factory=list)
    messages: list[str] = field(default_factory=list)


def premultiplied(rgba: np.ndarray) -> np.ndarray:
    """Straight RGBA uint8 -> premultiplied, round(c * a / 255) (what gets composited)."""
    a = np.asarray(rgba, np.uint8)
    out = a.copy()
    alpha = a[..., 3:4].astype(np.uint32)
    out[..., :3] = (a[..., :3].astype(np.uint32) * alpha + 127) // 255
    return np.ascontiguousarray(out)


class _ExtensionRecorder:
    """An extension object of a recorded context: its method calls are recorded as
    ``["ext:METHOD", [{"o": handle}, args...]]`` (constants read through as they are)."""

    def __init__(self, recorder: Recorder, ext: Any, handle: int) -> None:
        self._recorder, self._ext, self._handle = recorder, ext, handle

    def __getattr__(self, name: str) -> Any:
        attr = getattr(self._ext, name)
        if not callable(attr):
            return attr

        def call(*args: Any) -> Any:
            rec = self._recorder
            encoded = [{"o": self._handle}] + [  # a sequence<GLenum> stays a JS array
                [rec._encode(name, x) for x in a] if isinstance(a, list) else rec._encode(name, a)
                for a in args
            ]
            result = attr(*args)
            rec.commands.append([f"ext:{name}", encoded])
            return result

        return call


class Recorder:
    """Forwards to a pywebgl context and records each call for the browser."""

    def __init__(self, gl: Any) -> None:
        self._gl = gl
        self.commands: list[list[Any]] = []
        self.blobs: list[bytes] = []
        self.outputs: list[np.ndarray] = []
        self._handles: dict[int, int] = {}
        self._keep: list[Any] = []  # keep recorded objects alive so id() stays unique

    def __getattr__(self, name: str) -> Any:
        attr = getattr(self._gl, name)
        if not callable(attr) or name.startswith("_"):
            return attr

        def call(*args: Any) -> Any:
            prefix: list[list[Any]] = []
            # encode before the call: a readPixels destination is recorded as it was given
            # (pywebgl's pixels must not become part of the program and its digest)
            encoded = [self._encode(name, a) for a in args]
            result = attr(*args)
            if name == "getExtension" and result is not None:
                self._handles[id(result)] = handle = len(self._handles) + 1
                self._keep.append(result)
                self.commands.append([name, encoded, handle])
                return _ExtensionRecorder(self, result, handle)
            if name == "linkProgram":
                prefix = self._attribute_bindings(args[0])
            command: list[Any] = [name, encoded]
            if result is not None and not isinstance(result, (bool, int, float, str, np.ndarray)):
                handle = len(self._handles) + 1
                self._handles[id(result)] = handle
                self._keep.append(result)
                command.append(handle)
            self.commands.extend(prefix)
            self.commands.append(command)
            if name == "readPixels":
                self.outputs.append(np.array(args[6], copy=True))
            elif name in OUTPUT_QUERIES:
                self.outputs.append(np.array([int(result)], dtype=np.int64))
            return result

        return call

    def _attribute_bindings(self, program: Any) -> list[list[Any]]:
        gl = self._gl
        if not gl.getProgramParameter(program, gl.LINK_STATUS):
            return []
        out = []
        for i in range(int(gl.getProgramParameter(program, gl.ACTIVE_ATTRIBUTES) or 0)):
            info = gl.getActiveAttrib(program, i)
            if info is None:
                continue
            loc = gl.getAttribLocation(program, info.name)
            if loc is not None and loc >= 0:
                out.append(["bindAttribLocation", [self._encode("", program), int(loc), info.name]])
        gl.getError()  # the queries above must not disturb the scene's error state
        return out

    def _blob(self, data: bytes) -> int:
        self.blobs.append(data)
        return len(self.blobs) - 1

    def _encode(self, name: str, value: Any) -> Any:
        if value is None or isinstance(value, (bool, str)):
            return value
        if isinstance(value, np.bool_):
            return bool(value)
        if isinstance(value, (int, np.integer)):
            return int(value)
        if isinstance(value, (float, np.floating)):
            f = float(value)
            if math.isfinite(f):
                return f
            return {"n": "NaN" if math.isnan(f) else ("Infinity" if f > 0 else "-Infinity")}
        if id(value) in self._handles:
            return {"o": self._handles[id(value)]}
        if isinstance(value, Img):
            return {"img": self._blob(bytes(value.data)), "w": value.width, "h": value.height}
        if isinstance(value, (list, tuple)) and value and all(isinstance(v, str) for v in value):
            return list(value)  # a sequence<DOMString> (transformFeedbackVaryings)
        if isinstance(value, (list, tuple)):
            dtype = np.int32 if name.endswith("iv") else np.float32
            value = np.asarray(value, dtype=dtype)
        if isinstance(value, np.ndarray):
            kind = TYPED.get(value.dtype)
            if kind is None:
                raise TypeError(f"{name}: no typed array for {value.dtype}")
            return {"b": self._blob(np.ascontiguousarray(value).tobytes()), "k": kind}
        raise TypeError(f"{name}: cannot record a {type(value).__name__}")


def run_pywebgl(
    scene: Scene, width: int, height: int, attrs: dict[str, Any], composite: bool = False
) -> tuple[Run, dict]:
    """Run ``scene`` on pywebgl; return its outputs and the recorded program for the browser.

    ``composite``: also output what the canvas *shows* (straight RGBA, top row first): pywebgl's
    ``Canvas.to_array()`` against the browser's ``drawImage`` of the WebGL canvas into a 2D
    canvas read back with ``getImageData`` (un-premultiplied by the browser)."""
    import pywebgl

    canvas = pywebgl.Canvas(width, height)
    gl = canvas.getContext("webgl", dict(attrs))
    rec = Recorder(gl)
    scene(rec)
    final = np.zeros((height, width, 4), dtype=np.uint8)
    rec.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, final)
    if composite:
        rec.outputs.append(premultiplied(canvas.to_array()))
    program = {
        "composite": composite,
        "w": width,
        "h": height,
        "attrs": attrs,
        "cmds": rec.commands,
        "blobs": [base64.b64encode(b).decode() for b in rec.blobs],
    }
    return Run(outputs=rec.outputs), program


REPLAYER_JS = r"""
window.runScene = (spec) => {
  const TYPED = {Float32Array, Int8Array, Uint8Array, Int16Array, Uint16Array, Int32Array,
                 Uint32Array};
  const NONFINITE = {NaN: NaN, Infinity: Infinity, "-Infinity": -Infinity};
  const bytes = spec.blobs.map((b64) => {
    const s = atob(b64); const u = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) u[i] = s.charCodeAt(i);
    return u;
  });
  const canvas = document.createElement("canvas");
  canvas.width = spec.w; canvas.height = spec.h;
  document.body.appendChild(canvas);
  const gl = canvas.getContext(spec.context || "webgl", spec.attrs);
  const objects = new Map();
  const outputs = []; const messages = [];
  const toB64 = (view) => {
    const u = new Uint8Array(view.buffer, view.byteOffset, view.byteLength);
    let s = ""; for (let i = 0; i < u.length; i += 0x8000)
      s += String.fromCharCode.apply(null, u.subarray(i, i + 0x8000));
    return btoa(s);
  };
  const decode = (v) => {
    if (v === null || typeof v !== "object") return v;
    if (Array.isArray(v)) return v.map(decode);
    if ("o" in v) return objects.get(v.o);
    if ("n" in v) return NONFINITE[v.n];
    if ("b" in v) {
      const src = bytes[v.b]; const buf = src.slice().buffer; const C = TYPED[v.k];
      return new C(buf, 0, src.length / C.BYTES_PER_ELEMENT);
    }
    if ("img" in v) return new ImageData(new Uint8ClampedArray(bytes[v.img]), v.w, v.h);
    throw new Error("bad arg " + JSON.stringify(v));
  };
  for (const [name, raw, handle] of spec.cmds) {
    try {
      const args = raw.map(decode);
      const result = name.startsWith("ext:")  // a method of an extension object (args[0])
        ? args[0][name.slice(4)].apply(args[0], args.slice(1))
        : gl[name].apply(gl, args);
      if (handle !== undefined) objects.set(handle, result);
      if (name === "readPixels") outputs.push(toB64(args[6]));
      else if (name === "getError" || name === "checkFramebufferStatus")
        outputs.push(toB64(new Float64Array([result])));
      else if (name === "compileShader" && !gl.getShaderParameter(args[0], gl.COMPILE_STATUS))
        messages.push("compile: " + gl.getShaderInfoLog(args[0]));
      else if (name === "linkProgram" && !gl.getProgramParameter(args[0], gl.LINK_STATUS))
        messages.push("link: " + gl.getProgramInfoLog(args[0]));
    } catch (e) { messages.push(name + ": " + e); }
  }
  if (spec.composite) {
    const c2 = document.createElement("canvas");
    c2.width = spec.w; c2.height = spec.h;
    const ctx = c2.getContext("2d");
    ctx.drawImage(canvas, 0, 0);
    outputs.push(toB64(ctx.getImageData(0, 0, spec.w, spec.h).data));
  }
  const ext = gl.getExtension("WEBGL_lose_context");
  if (ext) ext.loseContext();
  canvas.remove();
  return {outputs, messages};
};
window.ready = true;
"""

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--headless=new", "--no-sandbox", "--disable-background-networking",
    "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic",
    "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
]  # fmt: skip


def skip_unless_live_browser() -> None:
    """Skip the calling test unless the opt-in live Chromium check can run: it is asked for
    (``PYWEBGL_BROWSER_DIFF=1``), chromium is installed and Playwright's package imports."""
    import pytest

    if os.environ.get("PYWEBGL_BROWSER_DIFF") != "1":
        pytest.skip("live browser check is opt-in: set PYWEBGL_BROWSER_DIFF=1")
    if not Path(CHROMIUM).exists():
        pytest.skip(f"needs chromium at {CHROMIUM}")
    pytest.importorskip("playwright.sync_api")


@contextmanager
def chromium_page() -> Iterator[Any]:
    """A blank page of headless Chromium on ANGLE/SwiftShader (Playwright, never installed)."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
        try:
            yield browser.new_page()
        finally:
            browser.close()


def live_browser_session() -> Iterator[Browser]:
    """Body of a module-scoped ``live_browser`` fixture: one replaying ``Browser`` for the
    module's opt-in live checks (skipped as ``skip_unless_live_browser`` says)."""
    skip_unless_live_browser()
    with Browser() as browser:
        yield browser


class Browser:
    """One Chromium page running ``REPLAYER_JS`` (context manager)."""

    def __enter__(self) -> Browser:
        self._session = chromium_page()
        self.page = self._session.__enter__()
        self.page.set_content("<html><body></body></html>")
        self.page.add_script_tag(content=REPLAYER_JS)
        self.page.wait_for_function("window.ready === true")
        return self

    def __exit__(self, *exc: Any) -> None:
        self._session.__exit__(*exc)

    def reproduce(self, name: str, spec: Any, stored: list[np.ndarray]) -> None:
        """Assert that replaying scene ``spec`` (a ``scenes.Spec``) here gives exactly the
        ``stored`` oracle outputs."""
        ours, program = run_pywebgl(spec.fn, spec.w, spec.h, spec.attrs, spec.composite)
        theirs = self.run(program, ours.outputs)
        assert len(theirs.outputs) == len(stored)
        for i, (a, b) in enumerate(zip(theirs.outputs, stored, strict=True)):
            assert np.array_equal(a, b), f"{name}: browser output {i} changed; re-record"

    def run(self, program: dict, like: list[np.ndarray]) -> Run:
        """Replay ``program``; decode each output with the dtype/shape of pywebgl's ``like``."""
        reply = self.page.evaluate("(spec) => runScene(spec)", json.loads(json.dumps(program)))
        outputs = []
        for i, b64 in enumerate(reply["outputs"]):
            raw = base64.b64decode(b64)
            ref = like[i] if i < len(like) else None
            if ref is not None and ref.dtype == np.int64 and ref.size == 1:
                outputs.append(np.array([int(np.frombuffer(raw, np.float64)[0])], np.int64))
            elif ref is not None and len(raw) == ref.nbytes:
                outputs.append(np.frombuffer(raw, ref.dtype).reshape(ref.shape).copy())
            else:
                outputs.append(np.frombuffer(raw, np.uint8).copy())
        if program.get("composite") and outputs:
            outputs[-1] = premultiplied(outputs[-1].reshape(program["h"], program["w"], 4))
        return Run(outputs=outputs, messages=list(reply["messages"]))
