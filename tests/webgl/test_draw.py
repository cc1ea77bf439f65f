"""clear, drawArrays, drawElements and readPixels.

Checklist (ES 2.0.25 sections 2.8, 4.2.3, 4.3.1; WebGL 1.0 sections 5.14.11-5.14.12, 6.2,
6.4, 6.6, 6.10, 6.27):
- [x] clear: colour/depth/stencil with scissor and masks (colour mask, depth mask, stencil
      write mask); unknown bits -> INVALID_VALUE; incomplete fb -> INVALID_FRAMEBUFFER_OPERATION
- [x] drawArrays: bad mode -> INVALID_ENUM; negative first/count -> INVALID_VALUE; no program
      -> INVALID_OPERATION; enabled attribute without buffer -> INVALID_OPERATION; vertex
      fetch past the buffer -> INVALID_OPERATION; count 0 -> no draw
- [x] drawElements: bad type (UNSIGNED_INT without the extension) -> INVALID_ENUM; negative
      count/offset -> INVALID_VALUE; misaligned offset, no element buffer, indices past the
      buffer, index past an attribute's data -> INVALID_OPERATION; OES_element_index_uint
- [x] front/back stencil ref/mask mismatch -> INVALID_OPERATION with the stencil test on and a
  stencil buffer bound (WebGL 6.11)
- [x] texture bound to a sampler and attached to the framebuffer -> INVALID_OPERATION
- [x] two sampler types on one unit -> INVALID_OPERATION
- [x] the DrawCall snapshot: mode/first/count, int64 indices, attribute sources (enabled and
      constant), uniform values, texture snapshots with completeness, fixed-function copy,
      target, increasing draw ids
- [x] readPixels: RGBA/UNSIGNED_BYTE; other valid pairs -> INVALID_OPERATION; unknown enums
      -> INVALID_ENUM; negative size -> INVALID_VALUE; caller arrays filled with
      PACK_ALIGNMENT padding; wrong dtype or too small -> INVALID_OPERATION; non-array ->
      TypeError; pixels outside the framebuffer untouched
"""

from __future__ import annotations

import numpy as np
import pytest

from .conftest import errors, float_buffer, make_program


def px(gl, x=0, y=0, w=1, h=1):
    return gl.readPixels(x, y, w, h, gl.RGBA, gl.UNSIGNED_BYTE)


# -- clear ---------------------------------------------------------------------------------
def test_clear_color_scissor_mask(gl):
    gl.clearColor(1, 0.5, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert list(px(gl, 7, 5)[0, 0]) == [255, 128, 0, 255]
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(2, 1, 2, 2)
    gl.colorMask(False, True, True, False)
    gl.clearColor(0, 0, 1, 0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    block = px(gl, 0, 0, 8, 6)
    assert list(block[1, 2]) == [255, 0, 255, 255]  # inside: R, A masked
    assert list(block[0, 2]) == [255, 128, 0, 255]  # below the scissor box
    assert list(block[1, 4]) == [255, 128, 0, 255]


def test_clear_depth_stencil(gl):
    gl.clearDepth(0.25)
    gl.clearStencil(0xAB)
    gl.stencilMask(0x0F)
    gl.clear(gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT)
    assert np.allclose(gl._depth, 0.25, atol=1e-6)
    assert int(gl._stencil[0, 0]) == 0x0B
    gl.depthMask(False)
    gl.clearDepth(1.0)
    gl.clear(gl.DEPTH_BUFFER_BIT)
    assert np.allclose(gl._depth, 0.25, atol=1e-6)
    req = gl.renderer.clears[-1][1]
    assert req.depth == 1.0 and req.depth_mask is False and req.color is None


def test_clear_errors(gl):
    gl.clear(0x1)
    gl.clear(gl.COLOR_BUFFER_BIT | 0x8000)
    assert errors(gl) == [gl.INVALID_VALUE]
    gl.clear(0)  # nothing to clear: no error, no work
    assert gl.renderer.clears == []


# -- draws ---------------------------------------------------------------------------------
@pytest.fixture
def drawing(gl, fake_compiler):
    p = make_program(gl)
    float_buffer(gl, np.arange(12, dtype=np.float32))  # 3 vec4 positions
    gl.enableVertexAttribArray(0)
    gl.vertexAttribPointer(0, 4, gl.FLOAT, False, 0, 0)
    return p


def test_draw_arrays_snapshot(gl, drawing):
    gl.vertexAttrib2f(1, 0.5, 0.25)  # aUV: constant
    gl.uniform4f(gl.getUniformLocation(drawing, "uColor"), 1, 0, 0, 1)
    gl.enable(gl.DEPTH_TEST)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.drawArrays(gl.POINTS, 1, 2)
    first, second = gl.renderer.draws
    assert (first.mode, first.first, first.count, first.indices) == (gl.TRIANGLES, 0, 3, None)
    assert (second.first, second.count) == (1, 2) and second.draw_id > first.draw_id
    a0, a1 = first.attributes[0], first.attributes[1]
    assert a0.enabled and a0.size == 4 and a0.type == gl.FLOAT and a0.data.size == 48
    assert not a1.enabled and list(a1.constant) == [0.5, 0.25, 0, 1]
    assert list(first.uniforms["uColor"][0]) == [1, 0, 0, 1]
    assert first.state.depth_test is True
    gl.disable(gl.DEPTH_TEST)  # the snapshot is a copy
    assert first.state.depth_test is True
    assert first.target.is_default and first.target.color is gl._color
    assert first.executable is drawing._link.executable
    tex = first.textures["uTex"][0]
    assert tex.complete is False and tex.target == gl.TEXTURE_2D


def test_draw_arrays_errors(gl, drawing):
    gl.drawArrays(0x7, 0, 3)
    assert errors(gl) == [gl.INVALID_ENUM]
    gl.drawArrays(gl.TRIANGLES, -1, 3)
    gl.drawArrays(gl.TRIANGLES, 0, -3)
    assert errors(gl) == [gl.INVALID_VALUE]
    gl.drawArrays(gl.TRIANGLES, 1, 3)  # vertex 3 is past the 3-vertex buffer
    assert errors(gl) == [gl.INVALID_OPERATION]
    gl.drawArrays(gl.TRIANGLES, 0, 0)  # count 0: valid no-op
    gl.drawArrays(gl.TRIANGLES, 100, 0)
    assert gl.renderer.draws == []
    gl.enableVertexAttribArray(7)  # enabled, no buffer (not even used by the program)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert errors(gl) == [gl.INVALID_OPERATION]
    gl.disableVertexAttribArray(7)
    gl.useProgram(None)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert errors(gl) == [gl.INVALID_OPERATION]
    assert gl.renderer.draws == []


def test_attribute_stride_range(gl, drawing):
    # 48 bytes; stride 16, offset 4, size 3 floats: vertex 2 needs 4 + 32 + 12 = 48 bytes
    gl.vertexAttribPointer(0, 3, gl.FLOAT, False, 16, 4)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.vertexAttribPointer(0, 3, gl.FLOAT, False, 16, 8)  # now 52 bytes: too many
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert errors(gl) == [gl.INVALID_OPERATION]
    assert len(gl.renderer.draws) == 1


def test_draw_elements(gl, drawing):
    ebuf = gl.createBuffer()
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ebuf)
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, np.array([2, 1, 0, 0], np.uint16), gl.STATIC_DRAW)
    gl.drawElements(gl.TRIANGLES, 3, gl.UNSIGNED_SHORT, 0)
    gl.drawElements(gl.LINES, 2, gl.UNSIGNED_SHORT, 4)
    gl.drawElements(gl.POINTS, 3, gl.UNSIGNED_BYTE, 1)  # bytes 1..3 of [2, 0, 1, 0, ...]
    d0, d1, d2 = gl.renderer.draws
    assert d0.indices.dtype == np.int64 and d0.indices.tolist() == [2, 1, 0]
    assert d1.indices.tolist() == [0, 0] and d1.mode == gl.LINES
    assert d2.indices.tolist() == [0, 1, 0] and d2.mode == gl.POINTS


def test_draw_elements_errors(gl, drawing):
    ebuf = gl.createBuffer()
    gl.drawElements(gl.TRIANGLES, 3, gl.UNSIGNED_SHORT, 0)
    assert errors(gl) == [gl.INVALID_OPERATION]  # no element buffer
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ebuf)
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, np.array([0, 1, 3, 2], np.uint16), gl.STATIC_DRAW)
    gl.drawElements(gl.TRIANGLES, 3, gl.UNSIGNED_INT, 0)
    gl.drawElements(gl.TRIANGLES, 3, gl.FLOAT, 0)
    gl.drawElements(99, 3, gl.UNSIGNED_SHORT, 0)
    assert errors(gl) == [gl.INVALID_ENUM]
    gl.drawElements(gl.TRIANGLES, -1, gl.UNSIGNED_SHORT, 0)
    gl.drawElements(gl.TRIANGLES, 1, gl.UNSIGNED_SHORT, -2)
    assert errors(gl) == [gl.INVALID_VALUE]
    for args in ((3, gl.UNSIGNED_SHORT, 1),  # misaligned
                 (5, gl.UNSIGNED_SHORT, 0),  # past the element buffer
                 (3, gl.UNSIGNED_SHORT, 2)):  # index 3 is past the 3-vertex attribute
        gl.drawElements(gl.TRIANGLES, *args)
        assert errors(gl) == [gl.INVALID_OPERATION], args
    gl.drawElements(gl.TRIANGLES, 0, gl.UNSIGNED_SHORT, 8)  # count 0 at the end: fine
    assert gl.renderer.draws == []
    gl.getExtension("OES_element_index_uint")
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, np.array([2, 0, 1], np.uint32), gl.STATIC_DRAW)
    gl.drawElements(gl.TRIANGLES, 3, gl.UNSIGNED_INT, 0)
    assert gl.renderer.draws[-1].indices.tolist() == [2, 0, 1]


def _framebuffer(gl, with_stencil: bool):
    """A bound 8x6 FBO with a colour renderbuffer and, if asked, an 8-bit stencil one."""
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    formats = [(gl.RGBA4, gl.COLOR_ATTACHMENT0)]
    if with_stencil:
        formats.append((gl.STENCIL_INDEX8, gl.STENCIL_ATTACHMENT))
    for fmt, attachment in formats:
        rb = gl.createRenderbuffer()
        gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
        gl.renderbufferStorage(gl.RENDERBUFFER, fmt, 8, 6)
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, attachment, gl.RENDERBUFFER, rb)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    return fb


def test_stencil_mismatch(gl, drawing):
    # WebGL 1.0 section 6.11: only with the stencil test on and a stencil buffer bound (the
    # fixture's default framebuffer has one)
    gl.stencilFuncSeparate(gl.BACK, gl.ALWAYS, 1, 0xFF)
    gl.drawArrays(gl.TRIANGLES, 0, 3)  # the stencil test is off: anything goes
    assert errors(gl) == [] and len(gl.renderer.draws) == 1
    gl.enable(gl.STENCIL_TEST)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert errors(gl) == [gl.INVALID_OPERATION]
    _framebuffer(gl, with_stencil=False)
    gl.drawArrays(gl.TRIANGLES, 0, 3)  # the test is on, but there is no stencil buffer
    assert errors(gl) == [] and len(gl.renderer.draws) == 2
    _framebuffer(gl, with_stencil=True)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert errors(gl) == [gl.INVALID_OPERATION]
    gl.stencilFuncSeparate(gl.BACK, gl.NEVER, 0, 0xFFFFFFFF)  # func may differ
    gl.stencilMaskSeparate(gl.FRONT, 0x1FF)  # equal once masked to 8 bits
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert len(gl.renderer.draws) == 3
    gl.stencilMaskSeparate(gl.FRONT, 0x1FE)  # 0xFE != 0xFF in 8 bits
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert errors(gl) == [gl.INVALID_OPERATION]
    gl.stencilMask(0xFF)
    gl.stencilFuncSeparate(gl.FRONT, gl.ALWAYS, 256, 0xFF)  # refs clamp to [0, 255]
    gl.stencilFuncSeparate(gl.BACK, gl.ALWAYS, 1000, 0x1FF)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.stencilFuncSeparate(gl.BACK, gl.ALWAYS, -1, 0xFF)  # clamps to 0: differs
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert errors(gl) == [gl.INVALID_OPERATION] and len(gl.renderer.draws) == 4


def test_texture_snapshots_and_feedback(gl, drawing):
    t = gl.createTexture()
    gl.activeTexture(gl.TEXTURE2)
    gl.bindTexture(gl.TEXTURE_2D, t)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  np.full(16, 7, np.uint8))
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.uniform1i(gl.getUniformLocation(drawing, "uTex"), 2)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    snap = gl.renderer.draws[-1].textures["uTex"][0]
    assert snap.complete and snap.min_filter == gl.NEAREST and snap.levels[0][0][0, 0, 0] == 7
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert errors(gl) == [gl.INVALID_OPERATION]
    gl.bindTexture(gl.TEXTURE_2D, None)
    gl.drawArrays(gl.TRIANGLES, 0, 3)  # texture no longer sampled: renders into it
    d = gl.renderer.draws[-1]
    assert d.target.is_default is False and d.target.color is t._faces[0][0].data
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, None, 0)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert errors(gl) == [gl.INVALID_FRAMEBUFFER_OPERATION]


def test_sampler_type_conflict(gl, fake_compiler):
    make_program(gl, "attribute vec4 a;", "uniform sampler2D s; uniform samplerCube c;")
    gl.drawArrays(gl.POINTS, 0, 1)  # both on unit 0
    assert errors(gl) == [gl.INVALID_OPERATION]


def test_matrix_attribute_locations(gl, fake_compiler):
    make_program(gl, "attribute mat3 aM; attribute vec2 aUV;", "", bindings={"aM": 2})
    gl.drawArrays(gl.POINTS, 0, 1)
    call = gl.renderer.draws[-1]
    assert sorted(call.attributes) == [0, 2, 3, 4]  # mat3 takes 3 locations


# -- readPixels ------------------------------------------------------------------------------
def test_read_pixels_new_array(gl):
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(0, 0, 1, 1)
    gl.clearColor(1, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    out = gl.readPixels(-1, -1, 3, 3, gl.RGBA, gl.UNSIGNED_BYTE)
    assert out.shape == (3, 3, 4) and out.dtype == np.uint8
    assert list(out[1, 1]) == [255, 0, 0, 255]  # pixel (0, 0): rows bottom-up
    assert not out[0].any() and not out[:, 0].any()  # outside the framebuffer
    assert out[2, 2].tolist() == [0, 0, 0, 0]
    assert gl.readPixels(0, 0, 0, 0, gl.RGBA, gl.UNSIGNED_BYTE).shape == (0, 0, 4)


def test_read_pixels_into_caller_array(gl):
    gl.clearColor(0, 0, 1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    buf = np.full(3 * 4 * 2, 9, np.uint8)  # 3x2 RGBA, alignment 4: no padding
    assert gl.readPixels(7, 5, 3, 2, gl.RGBA, gl.UNSIGNED_BYTE, buf) is buf
    rows = buf.reshape(2, 12)
    assert rows[0, :4].tolist() == [0, 0, 255, 255]  # (7, 5) inside
    assert rows[0, 4:].tolist() == [9] * 8  # (8, 5), (9, 5) outside: untouched
    assert rows[1].tolist() == [9] * 12
    gl.pixelStorei(gl.PACK_ALIGNMENT, 8)
    padded = np.zeros(8 + 4, np.uint8)  # 1x2 with 8-byte rows: row stride 8, last row 4
    gl.readPixels(0, 0, 1, 2, gl.RGBA, gl.UNSIGNED_BYTE, padded)
    assert padded.tolist() == [0, 0, 255, 255, 0, 0, 0, 0, 0, 0, 255, 255]
    gl.readPixels(0, 0, 1, 2, gl.RGBA, gl.UNSIGNED_BYTE, np.zeros(11, np.uint8))
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, np.zeros(4, np.float32))
    assert errors(gl) == [gl.INVALID_OPERATION]
    shaped = np.zeros((1, 1, 4), np.uint8)
    gl.pixelStorei(gl.PACK_ALIGNMENT, 4)
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, shaped)
    assert shaped[0, 0].tolist() == [0, 0, 255, 255]
    with pytest.raises(TypeError):
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, [0, 0, 0, 0])


def test_read_pixels_errors(gl):
    gl.readPixels(0, 0, 1, 1, gl.RGB, gl.UNSIGNED_BYTE)
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_SHORT_4_4_4_4)
    gl.readPixels(0, 0, 1, 1, gl.ALPHA, gl.UNSIGNED_BYTE)
    assert errors(gl) == [gl.INVALID_OPERATION]
    gl.readPixels(0, 0, 1, 1, gl.LUMINANCE, gl.UNSIGNED_BYTE)
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.INT)
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT)  # without OES_texture_float
    assert errors(gl) == [gl.INVALID_ENUM]
    gl.readPixels(0, 0, -1, 1, gl.RGBA, gl.UNSIGNED_BYTE)
    assert errors(gl) == [gl.INVALID_VALUE]
    # depth-only framebuffer: complete but nothing to read
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, 2, 2)
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, rb)
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE)
    assert errors(gl) == [gl.INVALID_OPERATION]


def test_huge_requests_are_out_of_memory(gl):
    assert gl.readPixels(0, 0, 10**6, 10**6, gl.RGBA, gl.UNSIGNED_BYTE) is None
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer())
    gl.bufferData(gl.ARRAY_BUFFER, 10**12, gl.STATIC_DRAW)
    assert errors(gl) == [gl.OUT_OF_MEMORY]
    assert gl.getBufferParameter(gl.ARRAY_BUFFER, gl.BUFFER_SIZE) == 0
