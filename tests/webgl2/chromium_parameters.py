"""What headless Chromium (ANGLE on SwiftShader) answers on a fresh 16x16 WebGL 2 canvas:
``getParameter`` of every constant of ``WebGL2RenderingContext`` that is a valid pname (no
error), and ``getSupportedExtensions()``, stored as ``data/chromium_webgl2_parameters.json``
(the oracle ``test_webgl2_parameters.py`` reads):

    python3 -m tests.webgl2.chromium_parameters      # probe the browser, store the JSON
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

DATA = Path(__file__).resolve().parent / "data" / "chromium_webgl2_parameters.json"

PROBE_JS = r"""
(() => {
  const canvas = document.createElement("canvas");
  canvas.width = 16; canvas.height = 16;
  const gl = canvas.getContext("webgl2", {antialias: false});
  const parameters = {};
  for (const name of Object.keys(WebGL2RenderingContext.prototype)) {
    if (!/^[A-Z][A-Z0-9_x]*$/.test(name)) continue;
    const value = gl.getParameter(gl[name]);
    if (gl.getError() !== gl.NO_ERROR) continue;
    if (value === null || typeof value !== "object") parameters[name] = value;
    else if (ArrayBuffer.isView(value) || Array.isArray(value)) parameters[name] = Array.from(value);
    else parameters[name] = "object";
  }
  return {parameters, extensions: gl.getSupportedExtensions()};
})()
"""


def main(argv: list[str]) -> int:
    from tests.differential.harness import chromium_page

    with chromium_page() as page:
        page.set_content("<html><body></body></html>")
        result = page.evaluate(PROBE_JS)
    DATA.write_text(json.dumps(result, indent=1, sort_keys=True) + "\n")
    print(f"{len(result['parameters'])} pnames, {len(result['extensions'])} extensions")
    return 0


def load() -> dict:
    return json.loads(DATA.read_text())


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
