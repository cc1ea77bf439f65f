"""WebGL 2 scenes run on pywebgl and replayed in Chromium's WebGL 2 (ANGLE on SwiftShader)
with the differential harness (``tests/differential``): core instancing and vertex arrays,
drawRangeElements, sampler objects, NPOT textures, clearBuffer* with two draw buffers,
blitFramebuffer (scaling, flips, LINEAR, scissor) and a multisample resolve.  The browser's
outputs (every readPixels, every getError, the final frame) are stored in
``data/webgl2_scenes_chromium.npz`` with a digest of each recorded call stream:

    python3 -m tests.webgl2.chromium_scenes      # replay in Chromium, store, report
"""

from __future__ import annotations

import base64
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tests.differential import compare as C
from tests.differential.harness import Recorder, Run
from tests.gl_programs import build_program

DATA = Path(__file__).resolve().parent / "data" / "webgl2_scenes_chromium.npz"
ATTRS = {"antialias": False, "preserveDrawingBuffer": True, "alpha": True}
W = H = 32

COLOR_VS = """
attribute vec2 aPosition; attribute vec2 aOffset; attribute vec4 aColor;
varying vec4 vColor;
void main() {
  vColor = aColor;
  gl_PointSize = 4.0;
  gl_Position = vec4(aPosition * 0.2 + aOffset, 0.0, 1.0);
}
"""
COLOR_FS = "precision mediump float; varying vec4 vColor; void main() { gl_FragColor = vColor; }"
TEX_VS = """
attribute vec2 aPosition; varying vec2 vUv; uniform vec2 uScale;
void main() { vUv = (aPosition * 0.5 + 0.5) * uScale; gl_Position = vec4(aPosition, 0.0, 1.0); }
"""
TEX_FS = """precision mediump float; varying vec2 vUv; uniform sampler2D uTex;
void main() { gl_FragColor = texture2D(uTex, vUv); }
"""
QUAD = np.array([-1, -1, 1, -1, -1, 1, 1, 1], np.float32)


def _read(gl: Any) -> None:
    gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, np.zeros((H, W, 4), np.uint8))


def _array(gl: Any, loc: int, data: Any, size: int, divisor: int = 0) -> Any:
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(gl.ARRAY_BUFFER, np.asarray(data, np.float32), gl.STATIC_DRAW)
    gl.enableVertexAttribArray(loc)
    gl.vertexAttribPointer(loc, size, gl.FLOAT, False, 0, 0)
    gl.vertexAttribDivisor(loc, divisor)
    return buf


def _texture(gl: Any, w: int, h: int, seed: int) -> Any:
    rng = np.random.default_rng(seed)
    pixels = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
    pixels[..., 3] = 255
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, w, h, 0, gl.RGBA, gl.UNSIGNED_BYTE, pixels)
    return tex


def instancing_and_vertex_arrays(gl: Any) -> None:
    build_program(gl, COLOR_VS, COLOR_FS, attributes=["aPosition", "aOffset", "aColor"],
                  check=False)
    quads = gl.createVertexArray()
    gl.bindVertexArray(quads)
    _array(gl, 0, [-1, -1, 1, -1, -1, 1, 1, 1], 2)
    offsets = [[-0.6, -0.6], [0.0, -0.6], [0.6, -0.6], [-0.6, 0.2], [0.0, 0.2], [0.6, 0.2]]
    _array(gl, 1, offsets, 2, 1)
    _array(gl, 2, [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], 4, 2)
    points = gl.createVertexArray()  # every attribute per instance: allowed in ES 3.0
    gl.bindVertexArray(points)
    _array(gl, 0, [0, 0], 2, 7)
    _array(gl, 1, [[-0.8, 0.8], [-0.4, 0.8], [0.0, 0.8], [0.4, 0.8], [0.8, 0.8]], 2, 1)
    _array(gl, 2, [[1, 1, 0, 1], [0, 1, 1, 1], [1, 0, 1, 1], [1, 1, 1, 1], [1, 0.5, 0, 1]],
           4, 1)
    gl.clearColor(0.1, 0.1, 0.1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.bindVertexArray(quads)
    gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 4, 6)
    gl.bindVertexArray(points)
    gl.drawArraysInstanced(gl.POINTS, 0, 1, 5)
    gl.getError()
    _read(gl)
    gl.bindVertexArray(quads)
    idx = gl.createBuffer()
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, idx)
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, np.array([0, 1, 2, 2, 1, 3], np.uint32),
                  gl.STATIC_DRAW)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawElementsInstanced(gl.TRIANGLES, 6, gl.UNSIGNED_INT, 0, 4)
    gl.drawRangeElements(gl.TRIANGLES, 0, 3, 3, gl.UNSIGNED_INT, 12)
    gl.getError()
    gl.drawRangeElements(gl.TRIANGLES, 3, 0, 3, gl.UNSIGNED_INT, 0)
    gl.getError()  # INVALID_VALUE: end < start
    gl.bindVertexArray(None)
    gl.drawArrays(gl.TRIANGLES, 0, 3)  # the default vertex array has no enabled arrays
    gl.getError()


def samplers_and_npot(gl: Any) -> None:
    prog = build_program(gl, TEX_VS, TEX_FS, attributes=["aPosition"], check=False)
    _array(gl, 0, QUAD, 2)
    scale = gl.getUniformLocation(prog, "uScale")
    _texture(gl, 3, 5, 7)  # NPOT with REPEAT wrapping: complete in WebGL 2 (not in WebGL 1)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR)
    gl.uniform2f(scale, 2.0, 1.5)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    _read(gl)
    sampler = gl.createSampler()
    gl.samplerParameteri(sampler, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.samplerParameteri(sampler, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    gl.samplerParameteri(sampler, gl.TEXTURE_WRAP_S, gl.MIRRORED_REPEAT)
    gl.samplerParameteri(sampler, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)
    gl.bindSampler(0, sampler)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    _read(gl)
    gl.bindSampler(0, None)  # the texture's own LINEAR/REPEAT again
    gl.uniform2f(scale, 1.0, 1.0)
    gl.generateMipmap(gl.TEXTURE_2D)  # NPOT mipmaps: allowed in WebGL 2
    gl.getError()
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST_MIPMAP_NEAREST)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    gl.getError()


def _color_rb(gl: Any, fmt: int, w: int, h: int, samples: int = 0) -> Any:
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    if samples:
        gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, fmt, w, h)
    else:
        gl.renderbufferStorage(gl.RENDERBUFFER, fmt, w, h)
    return rb


def clear_buffers(gl: Any) -> None:
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    a, b = _color_rb(gl, gl.RGBA8, W, H), _color_rb(gl, gl.RGBA4, W, H)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, a)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT1, gl.RENDERBUFFER, b)
    ds = _color_rb(gl, gl.DEPTH24_STENCIL8, W, H)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT, gl.RENDERBUFFER, ds)
    gl.checkFramebufferStatus(gl.FRAMEBUFFER)
    gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT1])
    gl.clearBufferfv(gl.COLOR, 0, np.array([1.0, 0.25, 0.0, 1.0], np.float32))
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(4, 4, 20, 12)
    gl.clearBufferfv(gl.COLOR, 1, np.array([9, 9, 0.0, 0.5, 0.6, 7], np.float32), 2)
    gl.disable(gl.SCISSOR_TEST)
    gl.clearBufferfi(gl.DEPTH_STENCIL, 0, 0.25, 3)
    gl.clearBufferiv(gl.COLOR, 0, np.array([1, 2, 3, 4], np.int32))
    gl.getError()  # INVALID_OPERATION: a fixed-point draw buffer
    gl.clearBufferfv(gl.COLOR, 8, np.array([1, 1, 1, 1], np.float32))
    gl.getError()  # INVALID_VALUE: drawbuffer >= MAX_DRAW_BUFFERS
    gl.enable(gl.RASTERIZER_DISCARD)
    gl.clearBufferfv(gl.COLOR, 0, np.array([0, 0, 1, 1], np.float32))  # discarded
    gl.disable(gl.RASTERIZER_DISCARD)
    gl.readBuffer(gl.COLOR_ATTACHMENT1)
    _read(gl)
    gl.readBuffer(gl.COLOR_ATTACHMENT0)
    _read(gl)
    # the depth and stencil clears, seen through depth and stencil tests
    build_program(gl, COLOR_VS, COLOR_FS, attributes=["aPosition", "aOffset", "aColor"],
                  check=False)
    _array(gl, 0, [-5, -5, 5, -5, -5, 5, 5, 5], 2)
    gl.vertexAttrib2f(1, 0.0, 0.0)
    gl.vertexAttrib4f(2, 0.0, 1.0, 0.0, 1.0)
    gl.drawBuffers([gl.COLOR_ATTACHMENT0])
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.GREATER)  # z 0 maps to depth 0.5 > 0.25: passes
    gl.enable(gl.STENCIL_TEST)
    gl.stencilFunc(gl.EQUAL, 3, 0xFF)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    gl.getError()
    _read(gl)


def blits(gl: Any) -> None:
    src_fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, src_fb)
    tex = _texture(gl, 4, 4, 3)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0)
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, None)
    gl.clearColor(0.2, 0.2, 0.2, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.blitFramebuffer(0, 0, 4, 4, 0, 0, 16, 16, gl.COLOR_BUFFER_BIT, gl.NEAREST)  # 4x
    gl.blitFramebuffer(0, 0, 4, 4, 32, 0, 16, 16, gl.COLOR_BUFFER_BIT, gl.NEAREST)  # x flip
    gl.blitFramebuffer(1, 1, 3, 3, 0, 16, 16, 32, gl.COLOR_BUFFER_BIT, gl.LINEAR)  # 8x linear
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(20, 20, 8, 8)
    gl.blitFramebuffer(0, 4, 4, 0, 16, 16, 32, 32, gl.COLOR_BUFFER_BIT, gl.NEAREST)  # y flip
    gl.disable(gl.SCISSOR_TEST)
    gl.blitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, gl.DEPTH_BUFFER_BIT, gl.LINEAR)
    gl.getError()  # INVALID_OPERATION: LINEAR depth
    gl.blitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, 0x8000, gl.NEAREST)
    gl.getError()  # INVALID_VALUE: mask bits
    gl.blitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, gl.COLOR_BUFFER_BIT, gl.LINEAR_MIPMAP_LINEAR)
    gl.getError()  # INVALID_ENUM: filter
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, None)
    _read(gl)
    # the drawing buffer blitted (shrunk, from a part outside it) into a renderbuffer
    dst_fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, dst_fb)
    rb = _color_rb(gl, gl.RGBA8, W, H)
    gl.framebufferRenderbuffer(gl.DRAW_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    gl.clearColor(0, 0, 1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.blitFramebuffer(-8, -8, 40, 40, 0, 0, 24, 24, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    gl.getError()
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, dst_fb)
    _read(gl)
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)


def multisample_resolve(gl: Any) -> None:
    ms_fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, ms_fb)
    rb = _color_rb(gl, gl.RGBA8, W, H, samples=4)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    gl.checkFramebufferStatus(gl.FRAMEBUFFER)
    gl.clearColor(0.5, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    build_program(gl, COLOR_VS, COLOR_FS, attributes=["aPosition", "aOffset", "aColor"],
                  check=False)
    _array(gl, 0, [-2.5, -2.5, 2.5, -2.5, -2.5, 2.5, 2.5, 2.5], 2)  # pixels 8..24: whole
    gl.vertexAttrib2f(1, 0.0, 0.0)
    gl.vertexAttrib4f(2, 0.0, 0.75, 1.0, 1.0)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, None)
    gl.blitFramebuffer(0, 0, W, H, 0, 0, W, H, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    gl.getError()
    gl.blitFramebuffer(0, 0, W, H, 0, 0, W // 2, H // 2, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    gl.getError()  # INVALID_OPERATION: a resolve cannot scale
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)


UNIFORM_VS = """
attribute vec2 aPosition; uniform mat4 uM; uniform vec4 uShift[3];
void main() { gl_Position = uM * vec4(aPosition, 0.0, 1.0) + uShift[1]; }
"""
UNIFORM_FS = """precision mediump float; uniform bool uRed; uniform bvec2 uGreen;
uniform vec4 uColor[2];
void main() {
  gl_FragColor = uColor[1] + vec4(uRed ? 1.0 : 0.0, uGreen.y ? 1.0 : 0.0, 0.0, 0.0);
}
"""


def uniforms(gl: Any) -> None:
    """Transposed matrices, srcOffset/srcLength of vector setters, uniform*ui on bools."""
    prog = build_program(gl, UNIFORM_VS, UNIFORM_FS, attributes=["aPosition"], check=False)
    _array(gl, 0, [-0.5, -0.5, 0.5, -0.5, -0.5, 0.5], 2)
    loc = lambda name: gl.getUniformLocation(prog, name)  # noqa: E731
    # row-major: x' = 0.5 x + 0.25, y' = y (a translation in the last column)
    rows = np.array([0.5, 0, 0, 0.25, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], np.float32)
    gl.uniformMatrix4fv(loc("uM"), True, np.concatenate([np.zeros(3, np.float32), rows]), 3)
    gl.getError()
    gl.uniform4fv(loc("uShift"), np.array([9, 9, 0, 0.25, 0, 0, 0, 0, 0, 0, 0, 9], np.float32),
                  2, 8)  # uShift[0] = (0, .25, 0, 0), uShift[1] = 0
    gl.uniform4fv(loc("uShift[1]"), np.array([0, 0, 0, 0, 0, -0.25, 0, 0], np.float32), 4)
    gl.uniform4fv(loc("uColor"), np.array([0, 0, 0, 1, 0, 0, 0.5, 1], np.float32))
    gl.uniform1ui(loc("uRed"), 7)
    gl.uniform2ui(loc("uGreen"), 0, 1)
    gl.getError()
    gl.uniform1ui(loc("uColor"), 1)  # a float uniform: INVALID_OPERATION
    gl.getError()
    gl.uniformMatrix2x3fv(loc("uM"), False, np.zeros(6, np.float32))  # not a mat2x3
    gl.getError()
    gl.uniform4fv(loc("uColor"), np.zeros(8, np.float32), 9)  # srcOffset past the end
    gl.getError()
    gl.uniform4fv(loc("uColor"), np.zeros(8, np.float32), 2, 4)  # one vec4 from element 2
    gl.getError()
    gl.uniform1i(loc("uRed"), 1)
    gl.getError()
    gl.clearColor(0, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.uniform4fv(loc("uColor[1]"), np.array([0, 0, 0.5, 1], np.float32))
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.getError()


def _textured_quads(gl: Any, prog: Any, textures: list[Any]) -> None:
    """Draw each texture into its own cell of a 4 x 4 grid (NEAREST, magnified)."""
    scale = gl.getUniformLocation(prog, "uScale")
    gl.uniform2f(scale, 1.0, 1.0)
    cell = W // 4
    for i, tex in enumerate(textures):
        gl.bindTexture(gl.TEXTURE_2D, tex)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
        gl.viewport((i % 4) * cell, (i // 4) * cell, cell, cell)
        gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    gl.viewport(0, 0, W, H)


def sized_textures(gl: Any) -> None:
    """ES 3.0 sized formats sampled (each format's stored precision and channel fill),
    texStorage2D + texSubImage2D, the unpack row length / skips, a PIXEL_UNPACK_BUFFER."""
    prog = build_program(gl, TEX_VS, TEX_FS, attributes=["aPosition"], check=False)
    _array(gl, 0, QUAD, 2)
    rng = np.random.default_rng(11)
    texel = rng.random((2, 2, 4)).astype(np.float32)
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1)
    uploads = [
        (gl.R8, gl.RED, gl.UNSIGNED_BYTE, (texel[..., :1] * 255).astype(np.uint8)),
        (gl.RG8, gl.RG, gl.UNSIGNED_BYTE, (texel[..., :2] * 255).astype(np.uint8)),
        (gl.RGB8, gl.RGB, gl.UNSIGNED_BYTE, (texel[..., :3] * 255).astype(np.uint8)),
        (gl.R16F, gl.RED, gl.FLOAT, texel[..., :1] * 0.5 + 0.25),
        (gl.RG16F, gl.RG, gl.HALF_FLOAT, (texel[..., :2] * 0.9).astype(np.float16).view(np.uint16)),
        (gl.RGBA16F, gl.RGBA, gl.FLOAT, texel),
        (gl.R32F, gl.RED, gl.FLOAT, texel[..., :1]),
        (gl.R11F_G11F_B10F, gl.RGB, gl.FLOAT, texel[..., :3] * 0.8),
        (gl.RGB9_E5, gl.RGB, gl.FLOAT, texel[..., :3] * 0.7),
        (gl.RGBA8_SNORM, gl.RGBA, gl.BYTE, ((texel * 2 - 1) * 127).astype(np.int8)),
        (gl.RGB10_A2, gl.RGBA, gl.UNSIGNED_INT_2_10_10_10_REV,
         np.array([0x3FF | (512 << 10) | (3 << 30), 100 | (900 << 20) | (1 << 30),
                   (300 << 10) | (2 << 30), 1023 << 20], np.uint32)),
        (gl.SRGB8_ALPHA8, gl.RGBA, gl.UNSIGNED_BYTE, (texel * 255).astype(np.uint8)),
        (gl.RGB565, gl.RGB, gl.UNSIGNED_SHORT_5_6_5,
         np.array([0xF800, 0x07E0, 0x001F, 0x1234], np.uint16)),
    ]
    textures = []
    for ifmt, fmt, ty, data in uploads:
        tex = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_2D, tex)
        gl.texImage2D(gl.TEXTURE_2D, 0, ifmt, 2, 2, 0, fmt, ty, np.ascontiguousarray(data))
        gl.getError()
        textures.append(tex)
    # immutable storage, filled with a sub-image read through row length and skips
    store = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, store)
    gl.texStorage2D(gl.TEXTURE_2D, 2, gl.RGBA8, 2, 2)
    big = (rng.random((4, 5, 4)) * 255).astype(np.uint8)
    gl.pixelStorei(gl.UNPACK_ROW_LENGTH, 5)
    gl.pixelStorei(gl.UNPACK_SKIP_PIXELS, 2)
    gl.pixelStorei(gl.UNPACK_SKIP_ROWS, 1)
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 2, 2, gl.RGBA, gl.UNSIGNED_BYTE, big)
    gl.getError()
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    gl.getError()  # INVALID_OPERATION: immutable
    gl.pixelStorei(gl.UNPACK_ROW_LENGTH, 0)
    gl.pixelStorei(gl.UNPACK_SKIP_PIXELS, 0)
    gl.pixelStorei(gl.UNPACK_SKIP_ROWS, 0)
    textures.append(store)
    # from a pixel unpack buffer, at a byte offset
    pbo = gl.createBuffer()
    gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, pbo)
    gl.bufferData(gl.PIXEL_UNPACK_BUFFER, (rng.random(32) * 255).astype(np.uint8), gl.STATIC_DRAW)
    from_pbo = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, from_pbo)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE, 12)
    gl.getError()
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE, 20)
    gl.getError()  # INVALID_OPERATION: the buffer is too small from offset 20
    gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, None)
    textures.append(from_pbo)
    gl.clearColor(0.2, 0.2, 0.2, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    _textured_quads(gl, prog, textures)
    gl.getError()


def pack_parameters(gl: Any) -> None:
    """readPixels through PACK_ROW_LENGTH / SKIP_PIXELS / SKIP_ROWS / ALIGNMENT and a
    dstOffset, partly outside the framebuffer; a float read buffer read as RGBA/FLOAT."""
    build_program(gl, COLOR_VS, COLOR_FS, attributes=["aPosition", "aOffset", "aColor"],
                  check=False)
    _array(gl, 0, [-5, -5, 5, -5, -5, 5], 2)
    _array(gl, 2, [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], 4)
    gl.vertexAttrib2f(1, 0.0, 0.0)
    gl.clearColor(0.25, 0.5, 0.75, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.pixelStorei(gl.PACK_ROW_LENGTH, 9)
    gl.pixelStorei(gl.PACK_SKIP_PIXELS, 2)
    gl.pixelStorei(gl.PACK_SKIP_ROWS, 1)
    gl.pixelStorei(gl.PACK_ALIGNMENT, 8)
    out = np.full(600, 7, np.uint8)
    gl.readPixels(-2, 28, 6, 6, gl.RGBA, gl.UNSIGNED_BYTE, out, 5)
    gl.getError()
    gl.readPixels(0, 0, 6, 6, gl.RGBA, gl.UNSIGNED_BYTE, np.zeros(10, np.uint8))
    gl.getError()  # INVALID_OPERATION: the view is too small
    gl.readPixels(0, 0, 2, 2, gl.RGBA, gl.FLOAT, np.zeros(64, np.float32))
    gl.getError()  # INVALID_OPERATION: a fixed-point buffer reads as UNSIGNED_BYTE
    gl.readPixels(0, 0, 2, 2, gl.RGBA, gl.UNSIGNED_BYTE, np.zeros(64, np.uint16))
    gl.getError()  # INVALID_OPERATION: view type
    gl.readPixels(0, 0, 2, 2, gl.RGBA, 0x1234, np.zeros(64, np.uint8))
    gl.getError()  # INVALID_ENUM
    for name in ("PACK_ROW_LENGTH", "PACK_SKIP_PIXELS", "PACK_SKIP_ROWS"):
        gl.pixelStorei(getattr(gl, name), 0)
    gl.pixelStorei(gl.PACK_ALIGNMENT, 4)
    gl.getExtension("EXT_color_buffer_float")
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    rb = _color_rb(gl, gl.RGBA32F, 4, 4)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    gl.clearBufferfv(gl.COLOR, 0, np.array([-1.5, 0.25, 3.0, 0.5], np.float32))
    gl.readPixels(1, 1, 2, 2, gl.RGBA, gl.FLOAT, np.zeros(16, np.float32))
    gl.getError()
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)


TF_VS = """
attribute vec2 aPosition; varying vec4 vColor;
void main() {
  vColor = vec4(aPosition * 0.5 + 0.5, 0.25, 1.0);
  gl_Position = vec4(aPosition * 0.8, 0.0, 1.0);
}
"""
REPLAY_VS = """
attribute vec4 aPosition; attribute vec4 aColor; varying vec4 vColor;
void main() { vColor = aColor; gl_Position = aPosition; }
"""


def transform_feedback(gl: Any) -> None:
    """Capture triangles (interleaved, then into separate buffers) with RASTERIZER_DISCARD,
    then draw the captured vertices as TRIANGLES with back faces culled: the captured
    values, their order and the triangles' winding all show in the pixels."""
    capture = gl.createProgram()
    for kind, src in ((gl.VERTEX_SHADER, TF_VS), (gl.FRAGMENT_SHADER, COLOR_FS)):
        shader = gl.createShader(kind)
        gl.shaderSource(shader, src)
        gl.compileShader(shader)
        gl.attachShader(capture, shader)
    gl.bindAttribLocation(capture, 0, "aPosition")
    gl.transformFeedbackVaryings(capture, ["gl_Position", "vColor"], gl.INTERLEAVED_ATTRIBS)
    gl.linkProgram(capture)
    replay = build_program(gl, REPLAY_VS, COLOR_FS, attributes=["aPosition", "aColor"],
                           use=False, check=False)
    strip = _array(gl, 0, [-1, -1, 0, -1, -1, 0, 0, 0.2, -0.6, 0.8], 2)
    out = gl.createBuffer()
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, out)
    gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, 9 * 32, gl.STREAM_COPY)
    tf = gl.createTransformFeedback()
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, tf)
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, out)
    gl.useProgram(capture)
    gl.enable(gl.RASTERIZER_DISCARD)
    gl.beginTransformFeedback(gl.TRIANGLES)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.drawArrays(gl.TRIANGLES, 1, 4)  # one whole triangle: the fourth vertex is not drawn
    gl.getError()
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 5)
    gl.getError()  # INVALID_OPERATION: not the begun primitive mode (ES 3.0)
    gl.drawElements(gl.TRIANGLES, 3, gl.UNSIGNED_SHORT, 0)
    gl.getError()  # INVALID_OPERATION (ES 3.0: no indexed draws while capturing)
    gl.drawArrays(gl.TRIANGLES, 2, 3)
    gl.getError()
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.getError()  # INVALID_OPERATION: the buffer is full
    gl.endTransformFeedback()
    gl.disable(gl.RASTERIZER_DISCARD)
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, None)
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, None)
    gl.useProgram(replay)
    gl.bindBuffer(gl.ARRAY_BUFFER, out)
    gl.vertexAttribPointer(0, 4, gl.FLOAT, False, 32, 0)
    gl.enableVertexAttribArray(1)
    gl.vertexAttribPointer(1, 4, gl.FLOAT, False, 32, 16)
    gl.enable(gl.CULL_FACE)
    gl.clearColor(0, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawArrays(gl.TRIANGLES, 0, 9)
    gl.getError()
    _read(gl)
    # separate buffers: positions and colours of a fan
    gl.transformFeedbackVaryings(capture, ["vColor", "gl_Position"], gl.SEPARATE_ATTRIBS)
    gl.linkProgram(capture)
    colors, positions = gl.createBuffer(), gl.createBuffer()
    for i, buf in enumerate((colors, positions)):
        gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, buf)
        gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, 9 * 16, gl.STREAM_COPY)
        gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, i, buf)
    gl.useProgram(capture)
    gl.bindBuffer(gl.ARRAY_BUFFER, strip)
    gl.vertexAttribPointer(0, 2, gl.FLOAT, False, 0, 0)
    gl.disableVertexAttribArray(1)
    gl.beginTransformFeedback(gl.TRIANGLES)
    gl.pauseTransformFeedback()
    gl.drawArrays(gl.TRIANGLE_FAN, 0, 5)  # paused: any mode draws, nothing is recorded
    gl.resumeTransformFeedback()
    gl.drawArraysInstanced(gl.TRIANGLES, 1, 3, 3)
    gl.getError()
    gl.endTransformFeedback()
    gl.useProgram(replay)
    gl.bindBuffer(gl.ARRAY_BUFFER, positions)
    gl.vertexAttribPointer(0, 4, gl.FLOAT, False, 0, 0)
    gl.bindBuffer(gl.ARRAY_BUFFER, colors)
    gl.enableVertexAttribArray(1)
    gl.vertexAttribPointer(1, 4, gl.FLOAT, False, 0, 0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawArrays(gl.TRIANGLES, 0, 9)
    gl.getError()  # INVALID_OPERATION: the buffers are bound for transform feedback still
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, None)
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 1, None)
    gl.drawArrays(gl.TRIANGLES, 0, 9)
    gl.getError()
    gl.disable(gl.CULL_FACE)


def primitive_restart(gl: Any) -> None:
    """Primitive restart, always on in WebGL 2: the largest index of each type cuts strips
    and fans, and counts for no range check; in a list it drops the partial primitive."""
    build_program(gl, COLOR_VS, COLOR_FS, attributes=["aPosition", "aOffset", "aColor"],
                  check=False)
    xs = np.linspace(-4.5, 4.5, 10)
    grid = np.stack([np.repeat(xs, 2), np.tile([-1.0, 1.0], 10)], axis=1)
    _array(gl, 0, grid, 2)
    colors = np.stack([np.linspace(0, 1, 20), np.linspace(1, 0, 20), np.full(20, 0.5),
                       np.ones(20)], axis=1)
    _array(gl, 2, colors, 4)
    rows = [(-0.75, np.uint8, gl.UNSIGNED_BYTE), (0.0, np.uint16, gl.UNSIGNED_SHORT),
            (0.75, np.uint32, gl.UNSIGNED_INT)]
    gl.clearColor(0, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    for y, dtype, gl_type in rows:
        cut = np.iinfo(dtype).max
        idx = np.array([0, 1, 2, 3, cut, 6, 7, 8, 9, 10, 11, cut, cut, 14, 15, 16, 17],
                       dtype=dtype)
        buf = gl.createBuffer()
        gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, buf)
        gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, idx, gl.STATIC_DRAW)
        gl.vertexAttrib2f(1, 0.0, y)
        gl.drawElements(gl.TRIANGLE_STRIP, idx.size, gl_type, 0)
        gl.getError()
    tris = np.array([0, 1, 2, 0xFFFF, 3, 4, 5, 6, 0xFFFF, 7, 9, 8], np.uint16)
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer())
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, tris, gl.STATIC_DRAW)
    gl.vertexAttrib2f(1, 0.0, -0.4)
    gl.drawElements(gl.TRIANGLES, tris.size, gl.UNSIGNED_SHORT, 0)
    gl.getError()


def drawing_buffer_storage(gl: Any) -> None:
    """drawingBufferStorage: an sRGB drawing buffer of another size (clears and draws
    encoded), then RGBA8 again; the formats and sizes it refuses."""
    gl.drawingBufferStorage(gl.SRGB8_ALPHA8, 20, 12)
    gl.getError()
    gl.viewport(0, 0, 20, 12)
    gl.clearColor(0.5, 0.25, 0.0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    build_program(gl, COLOR_VS, COLOR_FS, attributes=["aPosition", "aOffset", "aColor"],
                  check=False)
    _array(gl, 0, [-5, -5, 5, -5, 0, 5], 2)
    _array(gl, 2, [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], 4)
    gl.vertexAttrib2f(1, 0.0, 0.0)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    _read(gl)
    for fmt, w, h in ((gl.RGB8, 4, 4), (gl.RGBA8, -1, 4), (gl.RGBA8, 100000, 4)):
        gl.drawingBufferStorage(fmt, w, h)
        gl.getError()
    gl.drawingBufferStorage(gl.RGBA8, W, H)
    gl.viewport(0, 0, W, H)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.getError()


def texture_level_range(gl: Any) -> None:
    """TEXTURE_BASE_LEVEL / MAX_LEVEL choose the levels sampled: a base level of 1 samples
    level 1's colour; a max level below a mip filter's chain keeps it complete."""
    prog = build_program(gl, TEX_VS, TEX_FS, attributes=["aPosition"], check=False)
    _array(gl, 0, QUAD, 2)
    gl.uniform2f(gl.getUniformLocation(prog, "uScale"), 1.0, 1.0)
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    for level, (size, color) in enumerate([(4, (255, 0, 0)), (2, (0, 255, 0)),
                                           (1, (0, 0, 255))]):
        texels = np.zeros((size, size, 4), np.uint8)
        texels[...] = (*color, 255)
        gl.texImage2D(gl.TEXTURE_2D, level, gl.RGBA, size, size, 0, gl.RGBA,
                      gl.UNSIGNED_BYTE, texels)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    cells = [(1, 1000), (2, 1000), (0, 0)]
    for i, (base, top) in enumerate(cells):
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_BASE_LEVEL, base)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, top)
        gl.viewport(i * 10, 0, 10, 10)
        gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    # levels 1..2 only, with a mipmap filter: complete because MAX_LEVEL ends the chain
    partial = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, partial)
    gl.texImage2D(gl.TEXTURE_2D, 1, gl.RGBA, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  np.full(16, 200, np.uint8))
    gl.texImage2D(gl.TEXTURE_2D, 2, gl.RGBA, 1, 1, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  np.full(4, 90, np.uint8))
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_BASE_LEVEL, 1)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, 2)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST_MIPMAP_NEAREST)
    gl.viewport(0, 12, 10, 10)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    gl.getError()
    gl.viewport(0, 0, W, H)


FLAT_VS = """#version 300 es
in vec4 aPosition;
uniform uint uSalt;
flat out uint k;
void main() {
  k = uint(gl_VertexID) * 3u + uSalt;
  gl_Position = aPosition;
  gl_PointSize = 3.0;
}"""
FLAT_FS = """#version 300 es
precision highp float;
flat in uint k;
out vec4 o;
void main() { o = vec4((uvec4(k) >> uvec4(0u, 8u, 16u, 24u)) & 255u) / 255.0; }"""
BLOCK_VS = """#version 300 es
in vec4 aPosition;
uniform Offset { vec2 shift; vec3 unused; };
void main() { gl_Position = aPosition + vec4(shift, 0, 0); }"""
BLOCK_FS = """#version 300 es
precision highp float;
uniform Material {
  vec4 colour;
  layout(row_major) mat2 swap;
  float weights[2];
  ivec2 signs;
  bool on;
} material;
out vec4 o;
void main() {
  vec2 rg = material.swap * material.colour.rg;
  float a = material.on ? float(material.signs.x + material.signs.y) : 0.0;
  o = vec4(rg, material.weights[0] + material.weights[1], a);
}"""


def flat_varyings_and_uniform_blocks(gl: Any) -> None:
    """GLSL ES 3.00 flat varyings (the provoking vertex of triangles, strips, fans, lines,
    loops, points and clipped pieces, integer bits as colour bytes) and uniform blocks read
    from buffers at std140 offsets, with the draws refused for missing/small buffers; an
    integer output into the RGBA8 drawing buffer."""
    prog = build_program(gl, FLAT_VS, FLAT_FS, attributes=["aPosition"], check=False)
    salt = gl.getUniformLocation(prog, "uSalt")
    gl.clearColor(0, 0, 0, 0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    cells = [  # (mode, xy per vertex, salt) drawn into a 4 x 2 grid of 8 x 16 cells
        (gl.TRIANGLE_STRIP, [-1, -1, 1, -1, -1, 1, 1, 1, 1, 0.5], 0x7F800001),
        (gl.TRIANGLE_FAN, [0, 0, 1, -1, 1, 1, -1, 1, -1, -1], 0xFFC00001),
        (gl.TRIANGLES, [-1, -1, 1, -1, -1, 1, 1, 1, -1, 1, 1, -1], 0x80000000),
        (gl.LINES, [-1, -0.9375, 1, -0.9375, -1, 0.0625, 1, 0.0625], 0x01020304),
        (gl.LINE_STRIP, [-1, -0.4375, 1, -0.4375, -0.25, 0.9], 0x00000001),
        (gl.LINE_LOOP, [-0.75, -0.8125, 0.75, -0.8125, 0.75, 0.8125, -0.75, 0.8125],
         0x11223344),
        (gl.POINTS, [-0.5, -0.5, 0.5, 0.5, -0.25, 0.75], 0x55667788),
    ]
    for i, (mode, xy, s) in enumerate(cells):
        gl.viewport((i % 4) * 8, (i // 4) * 16, 8, 16)
        verts = np.array(xy, np.float32).reshape(-1, 2)
        _array(gl, 0, np.concatenate([verts, np.zeros_like(verts),
                                      np.ones((len(verts), 1), np.float32)], axis=1)
               [:, [0, 1, 2, 4]], 4)
        gl.uniform1ui(salt, s)
        gl.drawArrays(mode, 0, len(verts))
    # a triangle through the near plane (w < 0 behind the eye): clipped pieces keep k(2)
    gl.viewport(24, 16, 8, 16)
    _array(gl, 0, [-1, -1, 0, 1, 3, -1, 0.5, 1, -0.5, 1.5, 0, -0.5], 4)
    gl.uniform1ui(salt, 0xFFFFFFF0)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.getError()
    _read(gl)

    prog = build_program(gl, BLOCK_VS, BLOCK_FS, attributes=["aPosition"], check=False)
    gl.viewport(0, 0, W, H)
    _array(gl, 0, [-1, -1, 0, 1, 0, -1, 0, 1, -1, 1, 0, 1], 4)
    gl.uniformBlockBinding(prog, gl.getUniformBlockIndex(prog, "Material"), 3)
    gl.uniformBlockBinding(prog, gl.getUniformBlockIndex(prog, "Offset"), 1)
    gl.drawArrays(gl.TRIANGLES, 0, 3)  # no buffers yet: INVALID_OPERATION
    gl.getError()
    mat = np.zeros(24, np.float32)  # std140: colour 0, swap 16 (rows), weights 48/64,
    mat[0:4] = [0.2, 0.6, 0, 0]      # signs 80, on 88; 96 bytes
    mat[4:6], mat[8:10] = [0, 1], [1, 0]
    mat[12], mat[16] = 0.25, 0.5
    mat.view(np.int32)[20:22] = [-2, 3]
    mat.view(np.uint32)[22] = 7
    buf = gl.createBuffer()
    gl.bindBuffer(gl.UNIFORM_BUFFER, buf)
    gl.bufferData(gl.UNIFORM_BUFFER, mat, gl.DYNAMIC_DRAW)
    gl.bindBufferBase(gl.UNIFORM_BUFFER, 3, buf)
    shift = np.zeros(64 + 8, np.float32)  # a second 256-byte slot holds shift (0.5, 0.25)
    shift[0:2], shift[64:66] = [9, 9], [0.5, 0.25]
    sbuf = gl.createBuffer()
    gl.bindBuffer(gl.UNIFORM_BUFFER, sbuf)
    gl.bufferData(gl.UNIFORM_BUFFER, shift, gl.DYNAMIC_DRAW)
    gl.bindBufferRange(gl.UNIFORM_BUFFER, 1, sbuf, 256, 16)  # 16 < 32: INVALID_OPERATION
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.getError()
    gl.bindBufferRange(gl.UNIFORM_BUFFER, 1, sbuf, 256, 32)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.getError()
    # an unsigned integer output into the RGBA8 drawing buffer: INVALID_OPERATION
    build_program(gl, BLOCK_VS.replace("uniform Offset { vec2 shift; vec3 unused; };",
                                       "const vec2 shift = vec2(0);"),
                  "#version 300 es\nprecision mediump float;\nout uvec4 o;\n"
                  "void main() { o = uvec4(1u); }", attributes=["aPosition"], check=False)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.getError()


@dataclass
class Scene:
    fn: Any
    tol: int
    note: str


SCENES: dict[str, Scene] = {
    "instancing_and_vertex_arrays": Scene(instancing_and_vertex_arrays, 0, "exact"),
    "samplers_and_npot": Scene(samplers_and_npot, 1, "bilinear weights round, <= 1"),
    "clear_buffers": Scene(clear_buffers, 0, "exact"),
    "blits": Scene(blits, 1, "LINEAR blit weights round, <= 1"),
    "multisample_resolve": Scene(multisample_resolve, 0, "whole-pixel coverage: exact"),
    "uniforms": Scene(uniforms, 0, "exact"),
    "sized_textures": Scene(sized_textures, 1, "unorm8 rounding of sampled float texels, <= 1"),
    "pack_parameters": Scene(pack_parameters, 0, "exact"),
    "transform_feedback": Scene(transform_feedback, 0, "exact"),
    "drawing_buffer_storage": Scene(drawing_buffer_storage, 0, "exact"),
    "texture_level_range": Scene(texture_level_range, 0, "exact"),
    "primitive_restart": Scene(primitive_restart, 1,
                               "6 interpolated colours round the other way, <= 1"),
    "flat_varyings_and_uniform_blocks": Scene(flat_varyings_and_uniform_blocks, 0, "exact"),
}


def run_pywebgl(scene: Scene, compiled: bool | None = None) -> tuple[Run, dict]:
    """Run a scene on a pywebgl WebGL 2 context; its outputs and the program to replay."""
    from pywebgl import Canvas
    from pywebgl.pipeline.software_renderer import SoftwareRenderer

    canvas = Canvas(W, H)
    gl = canvas.getContext("webgl2", dict(ATTRS),
                           renderer=SoftwareRenderer(defer=True, compiled=compiled))
    rec = Recorder(gl)
    scene.fn(rec)
    rec.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, np.zeros((H, W, 4), np.uint8))
    program = {"composite": False, "w": W, "h": H, "attrs": ATTRS, "context": "webgl2",
               "cmds": rec.commands, "blobs": [base64.b64encode(b).decode() for b in rec.blobs]}
    return Run(outputs=rec.outputs), program


def load() -> dict[str, dict]:
    return C.load_oracle(DATA)


def main(argv: list[str]) -> int:
    from tests.differential.record import pixel_row, record_oracle

    return record_oracle(SCENES, argv, DATA, run_pywebgl, pixel_row(30))


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
