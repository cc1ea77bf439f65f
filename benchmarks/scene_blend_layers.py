"""Benchmark scene "blend": four textured quads covering the whole canvas, blended
(``SRC_ALPHA, ONE_MINUS_SRC_ALPHA``), no depth test -- a fill-bound scene no early-depth
resolve can shorten: every layer's 500 x 500 fragments are shaded and blended, 1M a frame.

The page is ``scene_layers.Page`` (same shaders, texture and scroll) with four layers,
blending on and the depth test off; the fragment shader's alpha is replaced by 0.5.
"""

from __future__ import annotations

import scene_layers

from pywebgl.lessons.host import Control

NUMBER = 92  # not a Learning WebGL lesson; the canvas id is "lesson92-canvas"
TITLE = "Four blended textured full-screen quads"
SUMMARY = "Fill rate: 4 full-canvas textured quads, alpha-blended, no depth test."
CONTROLS: list[Control] = []
KEYS: list[tuple[int, str]] = []
USES_MOUSE = False

SCRIPTS = {
    "shader-fs": ("x-shader/x-fragment",
                  scene_layers.SHADER_FS.replace("c.rgb * uTint, 1.0", "c.rgb * uTint, 0.5")),
    "shader-vs": scene_layers.SCRIPTS["shader-vs"],
}  # fmt: skip


class Page(scene_layers.Page):
    SCRIPTS = SCRIPTS
    LAYERS = 4

    def webGLStart(self) -> None:
        canvas = self.document.getElementById("lesson92-canvas")
        self.initGL(canvas)
        self.initShaders()
        self.initBuffers()
        self.initTexture()
        gl = self.gl
        gl.clearColor(0.0, 0.0, 0.0, 1.0)
        gl.enable(gl.BLEND)
        gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA)
        self.tick()
