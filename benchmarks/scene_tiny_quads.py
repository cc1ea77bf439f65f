"""Benchmark scene "drawcalls": 1,000 tiny quads (2x2 pixels each at 500x500), one draw call
each, blended, with two uniforms changed between draws (an offset and a colour) -- a
draw-call-bound scene: each draw shades 4 fragments, so a frame costs what a draw call costs.

The drawing code (``setup``/``draw_quads``) is shared with ``bench_draw_calls.py``, which
times N such draws on a bare WebGL context; ``Page`` wraps it as a lesson page, the shape
:class:`pywebgl.lessons.host.LessonHost` runs, so ``bench_lessons.py`` drives it on pywebgl
and on the Mesa adapter alike.  WebGL API calls only.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl.lessons.host import Control, LessonPage

NUMBER = 91  # not a Learning WebGL lesson; the canvas id is "lesson91-canvas"
TITLE = "A thousand tiny blended quads"
SUMMARY = "Draw calls: 1,000 draws of a 2x2-pixel quad, uniforms changed between draws."
CONTROLS: list[Control] = []
KEYS: list[tuple[int, str]] = []
USES_MOUSE = False
QUADS = 1000
COLUMNS = 40  # quads per row; 25 rows of 40 cover the canvas sparsely

SHADER_VS = """
  attribute vec2 aVertexPosition;
  uniform vec2 uOffset;
  void main(void) {
    gl_Position = vec4(aVertexPosition + uOffset, 0.0, 1.0);
  }
"""

SHADER_FS = """
  precision mediump float;
  uniform vec4 uColor;
  void main(void) {
    gl_FragColor = uColor;
  }
"""

SCRIPTS = {
    "shader-fs": ("x-shader/x-fragment", SHADER_FS),
    "shader-vs": ("x-shader/x-vertex", SHADER_VS),
}


class QuadScene:
    """A program, a 4-vertex strip buffer and the uniform locations, on any WebGL context."""

    def __init__(self, gl: Any, width: int = 500, height: int = 500) -> None:
        self.gl = gl
        program = gl.createProgram()
        for kind, src in ((gl.VERTEX_SHADER, SHADER_VS), (gl.FRAGMENT_SHADER, SHADER_FS)):
            shader = gl.createShader(kind)
            gl.shaderSource(shader, src)
            gl.compileShader(shader)
            gl.attachShader(program, shader)
        gl.bindAttribLocation(program, 0, "aVertexPosition")
        gl.linkProgram(program)
        if not gl.getProgramParameter(program, gl.LINK_STATUS):
            raise RuntimeError("tiny-quad program did not link: " + gl.getProgramInfoLog(program))
        self.program = program
        # a 2x2-pixel square in clip space, its corner on a pixel centre's neighbourhood
        sx, sy = 4.0 / width, 4.0 / height
        data = np.array([0, 0, sx, 0, 0, sy, sx, sy], np.float32)
        self.buffer = gl.createBuffer()
        gl.bindBuffer(gl.ARRAY_BUFFER, self.buffer)
        gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW)
        self.uOffset = gl.getUniformLocation(program, "uOffset")
        self.uColor = gl.getUniformLocation(program, "uColor")

    def bind(self) -> None:
        """The state every frame starts from: program, attribute array, additive blending."""
        gl = self.gl
        gl.useProgram(self.program)
        gl.bindBuffer(gl.ARRAY_BUFFER, self.buffer)
        gl.enableVertexAttribArray(0)
        gl.vertexAttribPointer(0, 2, gl.FLOAT, False, 0, 0)
        gl.enable(gl.BLEND)
        gl.blendFunc(gl.SRC_ALPHA, gl.ONE)

    def draw_quads(self, n: int, phase: float = 0.0) -> None:
        """``n`` draw calls, each of one quad, its offset and colour set just before."""
        gl = self.gl
        for i in range(n):
            k = i % QUADS
            col, row = k % COLUMNS, k // COLUMNS
            gl.uniform2f(self.uOffset, -0.98 + col * 0.049 + phase, -0.98 + row * 0.078)
            gl.uniform4f(self.uColor, (k % 7) / 7.0, (k % 5) / 5.0, (k % 3) / 3.0, 0.75)
            gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)


class Page(LessonPage):
    SCRIPTS = SCRIPTS

    def __init__(self, host) -> None:
        super().__init__(host)
        self.gl = None
        self.scene: QuadScene | None = None
        self.lastTime = 0
        self.phase = 0.0

    def drawScene(self) -> None:
        gl = self.gl
        gl.viewport(0, 0, gl.viewportWidth, gl.viewportHeight)
        gl.clear(gl.COLOR_BUFFER_BIT)
        self.scene.bind()
        self.scene.draw_quads(QUADS, self.phase)

    def animate(self) -> None:
        timeNow = self.Date().getTime()
        if self.lastTime != 0:
            self.phase = (self.phase + 0.00001 * (timeNow - self.lastTime)) % 0.04
        self.lastTime = timeNow

    def tick(self) -> None:
        self.requestAnimFrame(self.tick)
        self.drawScene()
        self.animate()

    def webGLStart(self) -> None:
        canvas = self.document.getElementById("lesson91-canvas")
        self.gl = canvas.getContext("experimental-webgl")
        self.gl.viewportWidth = canvas.width
        self.gl.viewportHeight = canvas.height
        self.scene = QuadScene(self.gl, canvas.width, canvas.height)
        self.gl.clearColor(0.0, 0.0, 0.0, 1.0)
        self.tick()
