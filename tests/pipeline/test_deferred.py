"""Deferred colour (SoftwareRenderer(defer=True), what the WebGL context uses) against
immediate execution: random command streams through the real API and GLSL compiler must give
identical colour, depth and stencil, with fewer fragments shaded when draws hide each other.

Each stream mixes what can join the deferred colour (resolve-first draws: depth funcs, depth
mask, colour mask all on/off, quads for mipmapping) with everything that must flush it first
(blending, discard, partial colour masks, stencil, clears, readPixels, texSubImage2D on a
sampled texture, rendering into a texture and sampling it, generateMipmap, canvas access).
"""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl import Canvas
from pywebgl.pipeline.software_renderer import SoftwareRenderer

W, H = 40, 32

VS = """
attribute vec3 aPos;
attribute vec2 aUV;
varying vec2 vUV;
uniform vec2 uShift;
void main() {
    vUV = aUV;
    gl_Position = vec4(aPos.xy + uShift, aPos.z, 1.0 + 0.25 * aPos.x);
}
"""
FS_TEX = """
precision mediump float;
varying vec2 vUV;
uniform sampler2D uTex;
uniform vec4 uColor;
void main() { gl_FragColor = mix(uColor, texture2D(uTex, vUV * 3.0), 0.7); }
"""
FS_FLAT = """
precision mediump float;
varying vec2 vUV;
uniform vec4 uColor;
void main() { gl_FragColor = vec4(vUV, uColor.b, uColor.a); }
"""
FS_DISCARD = """
precision mediump float;
varying vec2 vUV;
uniform vec4 uColor;
void main() {
    if (fract(vUV.x * 5.0) < 0.3) discard;
    gl_FragColor = uColor;
}
"""

FUNCS = ["NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"]


def _program(gl, fs: str):
    prog = gl.createProgram()
    for kind, src in ((gl.VERTEX_SHADER, VS), (gl.FRAGMENT_SHADER, fs)):
        sh = gl.createShader(kind)
        gl.shaderSource(sh, src)
        gl.compileShader(sh)
        assert gl.getShaderParameter(sh, gl.COMPILE_STATUS), gl.getShaderInfoLog(sh)
        gl.attachShader(prog, sh)
    gl.bindAttribLocation(prog, 0, "aPos")
    gl.bindAttribLocation(prog, 1, "aUV")
    gl.linkProgram(prog)
    assert gl.getProgramParameter(prog, gl.LINK_STATUS), gl.getProgramInfoLog(prog)
    return prog


def _texture(gl, rng: np.random.Generator, size: int):
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    img = rng.integers(0, 256, (size, size, 4), dtype=np.uint8)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, size, size, 0, gl.RGBA, gl.UNSIGNED_BYTE, img)
    gl.generateMipmap(gl.TEXTURE_2D)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_NEAREST)
    return tex


def run_stream(
    seed: int, defer: bool, calm: bool = False, compiled: bool | None = None
) -> tuple[list[np.ndarray], dict]:
    """Execute the command stream of ``seed``; return every readback and the stats.
    ``calm`` streams are mostly draws, so long runs of deferred draws build up;
    ``compiled`` as SoftwareRenderer's (tests/pipeline/test_compiled.py)."""
    rng = np.random.default_rng(seed)
    renderer = SoftwareRenderer(defer=defer, compiled=compiled)
    canvas = Canvas(W, H)
    gl = canvas.getContext("webgl", {"stencil": True, "preserveDrawingBuffer": True},
                           renderer=renderer)  # fmt: skip
    progs = [_program(gl, fs) for fs in (FS_TEX, FS_FLAT, FS_DISCARD)]
    tex = _texture(gl, rng, 16)
    # a render target: texture colour + depth renderbuffer
    rtt = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, rtt)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 16, 16, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    fbo = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, rtt, 0)
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, 16, 16)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, rb)
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    on_fbo = False
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.enableVertexAttribArray(0)
    gl.enableVertexAttribArray(1)
    reads: list[np.ndarray] = []

    def read() -> None:
        size = 16 if on_fbo else W
        reads.append(gl.readPixels(0, 0, size, 16 if on_fbo else H, gl.RGBA, gl.UNSIGNED_BYTE))

    gl.enable(gl.DEPTH_TEST)
    for _ in range(int(rng.integers(20, 40))):
        op = rng.random()
        if calm and rng.random() < 0.8:
            op *= 0.62
        if op < 0.62:  # a draw
            n = int(rng.integers(1, 6))
            verts = np.empty((3 * n, 5), np.float32)
            verts[:, :2] = rng.uniform(-1.3, 1.3, (3 * n, 2))
            verts[:, 2] = np.repeat(rng.uniform(-1.1, 1.1, n), 3) + rng.uniform(-0.2, 0.2, 3 * n)
            verts[:, 3:] = rng.uniform(0, 1, (3 * n, 2))
            if rng.random() < 0.3:  # equal depths: ties between draws
                verts[:, 2] = 0.25
            gl.bufferData(gl.ARRAY_BUFFER, verts, gl.STREAM_DRAW)
            gl.vertexAttribPointer(0, 3, gl.FLOAT, False, 20, 0)
            gl.vertexAttribPointer(1, 2, gl.FLOAT, False, 20, 12)
            k = int(rng.choice(3, p=[0.5, 0.35, 0.15]))
            prog = progs[k]
            gl.useProgram(prog)
            gl.uniform4f(gl.getUniformLocation(prog, "uColor"), *rng.uniform(0, 1, 4))
            gl.uniform2f(gl.getUniformLocation(prog, "uShift"), *rng.uniform(-0.2, 0.2, 2))
            if k == 0:
                gl.activeTexture(gl.TEXTURE0)
                use_rtt = not on_fbo and rng.random() < 0.3
                gl.bindTexture(gl.TEXTURE_2D, rtt if use_rtt else tex)
                gl.uniform1i(gl.getUniformLocation(prog, "uTex"), 0)
            (gl.enable if rng.random() < 0.85 else gl.disable)(gl.DEPTH_TEST)
            gl.depthFunc(getattr(gl, FUNCS[int(rng.choice(8, p=[.02, .4, .05, .25, .1, .03, .1, .05]))]))
            gl.depthMask(bool(rng.random() < 0.85))
            r = rng.random()
            gl.colorMask(*([True] * 4 if r < 0.8 else [False] * 4 if r < 0.9 else
                           [True, False, True, bool(rng.random() < 0.5)]))  # fmt: skip
            blend = rng.random() < 0.15
            (gl.enable if blend else gl.disable)(gl.BLEND)
            gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA)
            stencil = rng.random() < 0.1
            (gl.enable if stencil else gl.disable)(gl.STENCIL_TEST)
            gl.stencilFunc(gl.EQUAL, 0, 0xFF)
            gl.stencilOp(gl.KEEP, gl.INCR, gl.INCR)
            mode = gl.TRIANGLES if rng.random() < 0.8 else gl.TRIANGLE_STRIP
            gl.drawArrays(mode, 0, 3 * n)
        elif op < 0.70:
            bits = gl.COLOR_BUFFER_BIT * (rng.random() < 0.7) | gl.DEPTH_BUFFER_BIT * (
                rng.random() < 0.7) | gl.STENCIL_BUFFER_BIT * (rng.random() < 0.3)  # fmt: skip
            gl.clearColor(*rng.uniform(0, 1, 4))
            gl.colorMask(True, True, True, True)
            gl.depthMask(True)
            if rng.random() < 0.3:
                gl.enable(gl.SCISSOR_TEST)
                gl.scissor(*(int(v) for v in rng.integers(0, 20, 4)))
            if bits:
                gl.clear(bits)
            gl.disable(gl.SCISSOR_TEST)
        elif op < 0.78:
            read()
        elif op < 0.84:  # in-place texture change while draws sampling it may be pending
            gl.bindTexture(gl.TEXTURE_2D, tex)
            patch = rng.integers(0, 256, (4, 4, 4), dtype=np.uint8)
            gl.texSubImage2D(gl.TEXTURE_2D, int(rng.integers(0, 2)), 2, 2, 4, 4, gl.RGBA,
                             gl.UNSIGNED_BYTE, patch)  # fmt: skip
        elif op < 0.92:  # switch between the canvas and the texture target
            on_fbo = not on_fbo
            gl.bindFramebuffer(gl.FRAMEBUFFER, fbo if on_fbo else None)
            gl.viewport(0, 0, 16 if on_fbo else W, 16 if on_fbo else H)
        elif op < 0.96:
            if not on_fbo:
                gl.bindTexture(gl.TEXTURE_2D, rtt)
                gl.generateMipmap(gl.TEXTURE_2D)
                gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER,
                                 gl.NEAREST_MIPMAP_LINEAR)  # fmt: skip
        else:
            reads.append(canvas.to_array())
    read()
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    reads.append(canvas.to_array())
    reads.append(gl._depth.copy())
    reads.append(gl._stencil.copy())
    assert gl.getError() == gl.NO_ERROR
    return reads, dict(renderer.stats)


@pytest.mark.parametrize("calm", [False, True])
@pytest.mark.parametrize("seed", range(16))
def test_deferred_equals_immediate(seed, calm):
    a, stats_a = run_stream(seed, defer=True, calm=calm)
    b, stats_b = run_stream(seed, defer=False, calm=calm)
    assert len(a) == len(b)
    for i, (x, y) in enumerate(zip(a, b, strict=True)):
        assert np.array_equal(x, y), f"seed {seed}: readback {i} differs"
    assert stats_a["fragments_rasterized"] == stats_b["fragments_rasterized"]
    assert stats_a["fragments_shaded"] <= stats_b["fragments_shaded"]


def test_deferral_skips_hidden_layers():
    """Back-to-front quads (the same pixels: the vertex shader's w = 1 + x/4 keeps them off
    the right edge): each layer wins every pixel, only the last one is shaded."""
    quad = np.array([[-1, -1], [1, -1], [-1, 1], [1, 1]], np.float32)

    def frame(defer: bool):
        renderer = SoftwareRenderer(defer=defer)
        canvas = Canvas(W, H)
        gl = canvas.getContext("webgl", renderer=renderer)
        prog = _program(gl, FS_FLAT)
        gl.useProgram(prog)
        gl.enable(gl.DEPTH_TEST)
        gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer())
        gl.enableVertexAttribArray(0)
        gl.disableVertexAttribArray(1)
        for layer in range(5):
            z = np.full((4, 1), 0.8 - 0.3 * layer, np.float32)
            gl.bufferData(gl.ARRAY_BUFFER, np.hstack([quad, z]), gl.STATIC_DRAW)
            gl.vertexAttribPointer(0, 3, gl.FLOAT, False, 0, 0)
            gl.vertexAttrib2f(1, 0.2 * layer, 1.0 - 0.2 * layer)
            gl.uniform4f(gl.getUniformLocation(prog, "uColor"), 0.0, 0.0, 0.1 * layer, 1.0)
            gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
        shaded_before_read = renderer.stats["fragments_shaded"]
        img = canvas.to_array()
        return img, shaded_before_read, renderer.stats["fragments_shaded"]

    img_d, pending_d, shaded_d = frame(True)
    img_i, _, shaded_i = frame(False)
    assert np.array_equal(img_d, img_i)
    assert pending_d == 0  # nothing shaded until the canvas is read
    assert shaded_d > W * H // 2
    assert shaded_i == 5 * shaded_d  # only the front layer was shaded
    # the front layer's colour: vUV = (0.8, 0.2), blue 0.4
    assert tuple(img_d[5, 5][:3]) == (204, 51, 102)


def _flat_scene(defer: bool, size: int = 16, **attrs):
    renderer = SoftwareRenderer(defer=defer)
    canvas = Canvas(size, size)
    gl = canvas.getContext("webgl", attrs or None, renderer=renderer)
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer())
    quad = np.array([[-1, -1, 0, 0, 0], [1, -1, 0, 1, 0], [-1, 1, 0, 0, 1], [1, 1, 0, 1, 1]],
                    np.float32)  # fmt: skip
    gl.bufferData(gl.ARRAY_BUFFER, quad, gl.STATIC_DRAW)
    gl.enableVertexAttribArray(0)
    gl.enableVertexAttribArray(1)
    gl.vertexAttribPointer(0, 3, gl.FLOAT, False, 20, 0)
    gl.vertexAttribPointer(1, 2, gl.FLOAT, False, 20, 12)
    return canvas, gl, renderer


def test_texture_update_after_a_pending_draw_that_samples_it():
    """texSubImage2D changes texels in place: the pending draw must see the old ones."""
    canvas, gl, renderer = _flat_scene(True)
    prog = _program(gl, FS_TEX)
    gl.useProgram(prog)
    gl.uniform4f(gl.getUniformLocation(prog, "uColor"), 0, 0, 0, 1)
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    red = np.zeros((4, 4, 4), np.uint8)
    red[..., 0] = red[..., 3] = 255
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, red)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    assert renderer._pending is not None  # deferred
    green = np.zeros((4, 4, 4), np.uint8)
    green[..., 1] = green[..., 3] = 255
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, green)
    assert renderer._pending is None  # the upload flushed it first
    px = gl.readPixels(8, 8, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE)[0, 0]
    assert tuple(px) == (round(0.7 * 255), 0, 0, 255)


def test_render_to_texture_then_sample_it_flushes_in_order():
    """Draws into an FBO texture stay pending until the canvas draw that samples it."""
    results = []
    for defer in (True, False):
        canvas, gl, renderer = _flat_scene(defer)
        flat, textured = _program(gl, FS_FLAT), _program(gl, FS_TEX)
        rtt = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_2D, rtt)
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 8, 8, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
        fbo = gl.createFramebuffer()
        gl.bindFramebuffer(gl.FRAMEBUFFER, fbo)
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, rtt, 0)
        gl.viewport(0, 0, 8, 8)
        gl.useProgram(flat)
        gl.uniform4f(gl.getUniformLocation(flat, "uColor"), 0, 0, 0.5, 1)
        gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
        gl.bindFramebuffer(gl.FRAMEBUFFER, None)
        gl.viewport(0, 0, 16, 16)
        gl.useProgram(textured)
        gl.uniform4f(gl.getUniformLocation(textured, "uColor"), 1, 1, 1, 1)
        gl.uniform1i(gl.getUniformLocation(textured, "uTex"), 0)
        gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
        results.append(canvas.to_array())
    assert np.array_equal(results[0], results[1])
    assert results[0][..., 2].max() > 100  # the texture's blue reached the canvas


def test_present_without_preserve_shows_the_deferred_frame():
    """preserveDrawingBuffer false: compositing flushes, shows the frame, then clears."""
    canvas, gl, renderer = _flat_scene(True, preserveDrawingBuffer=False)
    prog = _program(gl, FS_FLAT)
    gl.useProgram(prog)
    gl.uniform4f(gl.getUniformLocation(prog, "uColor"), 0, 0, 1, 1)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    canvas.present()
    shown = canvas.to_array()
    assert tuple(shown[8, 4][2:]) == (255, 255)  # inside the quad (w = 1 + x/4 in VS)
    assert (shown[..., 2] == 255).sum() > 128
    after = gl.readPixels(0, 0, 16, 16, gl.RGBA, gl.UNSIGNED_BYTE)
    assert not after.any()  # the drawing buffer was cleared after compositing


def test_finish_and_flush_complete_deferred_work():
    canvas, gl, renderer = _flat_scene(True)
    prog = _program(gl, FS_FLAT)
    gl.useProgram(prog)
    gl.uniform4f(gl.getUniformLocation(prog, "uColor"), 0, 0, 1, 1)
    for call in (gl.flush, gl.finish):
        gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
        assert renderer._pending is not None
        call()
        assert renderer._pending is None
        assert int(gl._color[8, 4, 2]) == 255  # storage itself holds the colour
        gl.clear(gl.COLOR_BUFFER_BIT)
