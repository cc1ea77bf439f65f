"""Benchmark scene "layers": ten textured quads covering the whole canvas, depth test on,
drawn back to front (a fill-rate test: every layer passes the depth test, so a GPU-style
pipeline shades 10 x 500 x 500 fragments a frame; an early-depth resolve can shade only the
top layer).

Written as a lesson page (the shape :class:`pywebgl.lessons.host.LessonHost` runs) using the
WebGL API only, so the same code runs on pywebgl and on the Mesa adapter.  It loads
``crate.gif`` (lesson 5's texture) through the page's ``Image``; each layer has its own texture
scale, scroll and tint, and the scroll moves with the page's clock.
"""

from __future__ import annotations

import numpy as np

from pywebgl.lessons.host import Control, LessonPage

NUMBER = 90  # not a Learning WebGL lesson; the canvas id is "lesson90-canvas"
TITLE = "Ten layered textured full-screen quads"
SUMMARY = "Fill rate: 10 full-canvas textured quads, depth-tested, back to front."
CONTROLS: list[Control] = []
KEYS: list[tuple[int, str]] = []
USES_MOUSE = False
LAYERS = 10

SHADER_FS = """
  precision mediump float;

  varying vec2 vTextureCoord;

  uniform sampler2D uSampler;
  uniform vec3 uTint;

  void main(void) {
    vec4 c = texture2D(uSampler, vTextureCoord);
    gl_FragColor = vec4(c.rgb * uTint, 1.0);
  }
"""

SHADER_VS = """
  attribute vec2 aVertexPosition;
  attribute vec2 aTextureCoord;

  uniform float uDepth;
  uniform vec2 uScale;
  uniform vec2 uScroll;

  varying vec2 vTextureCoord;

  void main(void) {
    gl_Position = vec4(aVertexPosition, uDepth, 1.0);
    vTextureCoord = aTextureCoord * uScale + uScroll;
  }
"""

SCRIPTS = {
    "shader-fs": ("x-shader/x-fragment", SHADER_FS),
    "shader-vs": ("x-shader/x-vertex", SHADER_VS),
}


class Page(LessonPage):
    SCRIPTS = SCRIPTS
    LAYERS = LAYERS

    def __init__(self, host) -> None:
        super().__init__(host)
        self.gl = None
        self.shaderProgram = None
        self.quadBuffer = None
        self.texture = None
        self.lastTime = 0
        self.scroll = 0.0

    def initGL(self, canvas) -> None:
        self.gl = canvas.getContext("experimental-webgl")
        self.gl.viewportWidth = canvas.width
        self.gl.viewportHeight = canvas.height

    def initShaders(self) -> None:
        gl = self.gl
        program = self.shaderProgram = gl.createProgram()
        gl.attachShader(program, self.getShader(gl, "shader-vs"))
        gl.attachShader(program, self.getShader(gl, "shader-fs"))
        gl.linkProgram(program)
        if not gl.getProgramParameter(program, gl.LINK_STATUS):
            self.alert("Could not initialise shaders")
        gl.useProgram(program)
        program.position = gl.getAttribLocation(program, "aVertexPosition")
        program.texcoord = gl.getAttribLocation(program, "aTextureCoord")
        gl.enableVertexAttribArray(program.position)
        gl.enableVertexAttribArray(program.texcoord)
        for name in ("uSampler", "uTint", "uDepth", "uScale", "uScroll"):
            setattr(program, name, gl.getUniformLocation(program, name))

    def initBuffers(self) -> None:
        gl = self.gl
        # x, y, s, t interleaved; a strip covering the whole clip square
        data = np.array([-1, -1, 0, 0,  1, -1, 1, 0,  -1, 1, 0, 1,  1, 1, 1, 1],
                        np.float32)  # fmt: skip
        self.quadBuffer = gl.createBuffer()
        gl.bindBuffer(gl.ARRAY_BUFFER, self.quadBuffer)
        gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW)

    def handleLoadedTexture(self, texture) -> None:
        gl = self.gl
        gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, True)
        gl.bindTexture(gl.TEXTURE_2D, texture)
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, texture.image.data)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_NEAREST)
        gl.generateMipmap(gl.TEXTURE_2D)
        gl.bindTexture(gl.TEXTURE_2D, None)

    def initTexture(self) -> None:
        self.texture = self.gl.createTexture()
        self.texture.image = self.Image()
        self.texture.image.onload = lambda: self.handleLoadedTexture(self.texture)
        self.texture.image.src = "crate.gif"

    def drawScene(self) -> None:
        gl = self.gl
        p = self.shaderProgram
        gl.viewport(0, 0, gl.viewportWidth, gl.viewportHeight)
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
        gl.bindBuffer(gl.ARRAY_BUFFER, self.quadBuffer)
        gl.vertexAttribPointer(p.position, 2, gl.FLOAT, False, 16, 0)
        gl.vertexAttribPointer(p.texcoord, 2, gl.FLOAT, False, 16, 8)
        gl.activeTexture(gl.TEXTURE0)
        gl.bindTexture(gl.TEXTURE_2D, self.texture)
        gl.uniform1i(p.uSampler, 0)
        layers = self.LAYERS
        for layer in range(layers):  # back (z = 0.9) to front (z = -0.9)
            k = layer / (layers - 1)
            gl.uniform1f(p.uDepth, 0.9 - 1.8 * k)
            gl.uniform2f(p.uScale, 1.0 + 0.5 * k, 1.0 + 0.5 * k)
            gl.uniform2f(p.uScroll, self.scroll * (1 + layer), 0.37 * layer)
            gl.uniform3f(p.uTint, 0.55 + 0.45 * k, 0.7 + 0.3 * (1 - k), 1.0)
            gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)

    def animate(self) -> None:
        timeNow = self.Date().getTime()
        if self.lastTime != 0:
            elapsed = timeNow - self.lastTime
            self.scroll = (self.scroll + 0.0002 * elapsed) % 1.0
        self.lastTime = timeNow

    def tick(self) -> None:
        self.requestAnimFrame(self.tick)
        self.drawScene()
        self.animate()

    def webGLStart(self) -> None:
        canvas = self.document.getElementById("lesson90-canvas")
        self.initGL(canvas)
        self.initShaders()
        self.initBuffers()
        self.initTexture()
        self.gl.clearColor(0.0, 0.0, 0.0, 1.0)
        self.gl.enable(self.gl.DEPTH_TEST)
        self.tick()
