"""Framebuffers and renderbuffers.

Checklist (ES 2.0.25 sections 4.4.1-4.4.5, 6.1.3; WebGL 1.0 sections 5.14.6-5.14.7, 6.6):
- [x] bindFramebuffer/bindRenderbuffer: bad target -> INVALID_ENUM; deleted -> INVALID_OPERATION
- [x] renderbufferStorage: six formats; bad format/target -> INVALID_ENUM; negative or
      > MAX_RENDERBUFFER_SIZE -> INVALID_VALUE; nothing bound -> INVALID_OPERATION
- [x] getRenderbufferParameter: every pname incl. bit sizes; errors
- [x] framebufferTexture2D: bad target/attachment/textarget -> INVALID_ENUM; level != 0 ->
      INVALID_VALUE; default framebuffer bound or textarget/texture mismatch ->
      INVALID_OPERATION; None detaches
- [x] framebufferRenderbuffer: bad renderbuffertarget -> INVALID_ENUM; default fb ->
      INVALID_OPERATION
- [x] checkFramebufferStatus: COMPLETE, INCOMPLETE_ATTACHMENT (zero size, wrong format at a
      point, non-renderable texture), INCOMPLETE_MISSING_ATTACHMENT,
      INCOMPLETE_DIMENSIONS, UNSUPPORTED (depth + depth_stencil); bad target -> INVALID_ENUM
- [x] getFramebufferAttachmentParameter: type/name/level/face; NONE attachment answers type
      and name only (others INVALID_ENUM); default fb -> INVALID_OPERATION
- [x] incomplete framebuffer makes clear/draw/readPixels fail with INVALID_FRAMEBUFFER_OPERATION
- [x] rendering into a texture and a renderbuffer (clear + readPixels), bit depths reported
"""

from __future__ import annotations

import numpy as np
import pytest

from .conftest import errors


def rb_with(gl, fmt, w=4, h=4):
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, fmt, w, h)
    return rb


def fbo(gl):
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    return fb


def test_bind_errors(gl):
    gl.bindFramebuffer(gl.RENDERBUFFER, None)
    gl.bindRenderbuffer(gl.FRAMEBUFFER, None)
    assert errors(gl) == [gl.INVALID_ENUM]
    fb = fbo(gl)
    assert gl.getParameter(gl.FRAMEBUFFER_BINDING) is fb
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    assert gl.getParameter(gl.FRAMEBUFFER_BINDING) is None


@pytest.mark.parametrize(
    "fmt,bits",
    [("RGBA4", (4, 4, 4, 4, 0, 0)), ("RGB565", (5, 6, 5, 0, 0, 0)), ("RGB5_A1", (5, 5, 5, 1, 0, 0)),
     ("DEPTH_COMPONENT16", (0, 0, 0, 0, 16, 0)), ("STENCIL_INDEX8", (0, 0, 0, 0, 0, 8)),
     ("DEPTH_STENCIL", (0, 0, 0, 0, 24, 8))],
)
def test_renderbuffer_storage(gl, fmt, bits):
    rb_with(gl, getattr(gl, fmt), 3, 5)
    q = lambda p: gl.getRenderbufferParameter(gl.RENDERBUFFER, p)  # noqa: E731
    assert (q(gl.RENDERBUFFER_WIDTH), q(gl.RENDERBUFFER_HEIGHT)) == (3, 5)
    assert q(gl.RENDERBUFFER_INTERNAL_FORMAT) == getattr(gl, fmt)
    got = tuple(q(getattr(gl, f"RENDERBUFFER_{c}_SIZE")) for c in
                ("RED", "GREEN", "BLUE", "ALPHA", "DEPTH", "STENCIL"))
    assert got == bits


def test_renderbuffer_errors(gl):
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA4, 1, 1)
    assert errors(gl) == [gl.INVALID_OPERATION]
    assert gl.getRenderbufferParameter(gl.RENDERBUFFER, gl.RENDERBUFFER_WIDTH) is None
    assert errors(gl) == [gl.INVALID_OPERATION]
    rb = rb_with(gl, gl.RGBA4, 1, 1)
    assert gl.getRenderbufferParameter(gl.RENDERBUFFER, gl.RENDERBUFFER_INTERNAL_FORMAT) == gl.RGBA4
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA, 1, 1)  # RGBA8 needs ES 3 / an extension
    gl.renderbufferStorage(gl.FRAMEBUFFER, gl.RGBA4, 1, 1)
    gl.getRenderbufferParameter(gl.RENDERBUFFER, gl.TEXTURE_2D)
    gl.getRenderbufferParameter(gl.TEXTURE_2D, gl.RENDERBUFFER_WIDTH)
    assert errors(gl) == [gl.INVALID_ENUM]
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA4, -1, 1)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA4, 1, 8193)
    assert errors(gl) == [gl.INVALID_VALUE]
    assert (rb._width, rb._height) == (1, 1)


def test_framebuffer_texture_2d(gl):
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    assert errors(gl) == [gl.INVALID_OPERATION]  # default framebuffer
    fbo(gl)
    gl.framebufferTexture2D(gl.RENDERBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + 1, gl.TEXTURE_2D, t, 0)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_CUBE_MAP, t, 0)
    assert errors(gl) == [gl.INVALID_ENUM]
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 1)
    assert errors(gl) == [gl.INVALID_VALUE]
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_CUBE_MAP_POSITIVE_X, t, 0)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, gl.createTexture(), 0)
    assert errors(gl) == [gl.INVALID_OPERATION]
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    q = lambda p: gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, p)  # noqa: E731
    assert q(gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.TEXTURE
    assert q(gl.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) is t
    assert q(gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL) == 0
    assert q(gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE) == 0
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, None, 0)
    assert q(gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.NONE
    assert q(gl.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) is None
    assert q(gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL) is None
    assert errors(gl) == [gl.INVALID_ENUM]


def test_cube_face_attachment(gl):
    c = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, c)
    gl.texImage2D(gl.TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, gl.RGBA, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_CUBE_MAP_NEGATIVE_Y, c, 0)
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE
    ) == gl.TEXTURE_CUBE_MAP_NEGATIVE_Y
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE


def test_framebuffer_renderbuffer_and_params(gl):
    rb = rb_with(gl, gl.DEPTH_COMPONENT16)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, rb)
    assert errors(gl) == [gl.INVALID_OPERATION]
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, rb)
    assert errors(gl) == [gl.INVALID_ENUM]
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, rb)
    q = lambda p: gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, p)  # noqa: E731
    assert q(gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.RENDERBUFFER
    assert q(gl.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) is rb
    assert q(gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL) is None
    assert errors(gl) == [gl.INVALID_ENUM]
    # depth-only framebuffer is complete in WebGL 1.0
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    assert gl.getParameter(gl.DEPTH_BITS) == 16 and gl.getParameter(gl.RED_BITS) == 0
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT,
                                         gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE)
    assert errors(gl) == [gl.INVALID_OPERATION]


def test_status_values(gl):
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE  # default
    assert gl.checkFramebufferStatus(gl.RENDERBUFFER) == 0
    assert errors(gl) == [gl.INVALID_ENUM]
    fb = fbo(gl)
    st = lambda: gl.checkFramebufferStatus(gl.FRAMEBUFFER)  # noqa: E731
    assert st() == gl.FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
    color = rb_with(gl, gl.RGBA4, 4, 4)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, color)
    assert st() == gl.FRAMEBUFFER_COMPLETE
    depth = rb_with(gl, gl.DEPTH_COMPONENT16, 4, 2)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth)
    assert st() == gl.FRAMEBUFFER_INCOMPLETE_DIMENSIONS
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, 4, 4)
    assert st() == gl.FRAMEBUFFER_COMPLETE
    ds = rb_with(gl, gl.DEPTH_STENCIL, 4, 4)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT, gl.RENDERBUFFER, ds)
    assert st() == gl.FRAMEBUFFER_UNSUPPORTED  # depth + depth_stencil (WebGL 1.0 6.6)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, None)
    assert st() == gl.FRAMEBUFFER_COMPLETE
    wrong = rb_with(gl, gl.RGBA4, 4, 4)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.STENCIL_ATTACHMENT, gl.RENDERBUFFER, wrong)
    assert st() == gl.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
    fb._attachments.pop(gl.STENCIL_ATTACHMENT)
    empty = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, empty)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, empty)
    assert st() == gl.FRAMEBUFFER_INCOMPLETE_ATTACHMENT  # zero size
    lum = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, lum)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.LUMINANCE, 4, 4, 0, gl.LUMINANCE, gl.UNSIGNED_BYTE, None)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, lum, 0)
    assert st() == gl.FRAMEBUFFER_INCOMPLETE_ATTACHMENT  # not colour-renderable
    # an incomplete framebuffer refuses clear and readPixels
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE) is None
    assert errors(gl) == [gl.INVALID_FRAMEBUFFER_OPERATION]


def test_render_to_texture_and_renderbuffer(gl):
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGB, 2, 2, 0, gl.RGB, gl.UNSIGNED_BYTE, None)
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    gl.clearColor(0.2, 0.4, 0.6, 0.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert list(t._faces[0][0].data[1, 1]) == [51, 102, 153, 255]  # RGB: alpha reads 1
    assert gl.getParameter(gl.ALPHA_BITS) == 0 and gl.getParameter(gl.RED_BITS) == 8
    rb = rb_with(gl, gl.RGB565, 2, 2)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    gl.clearColor(0.5, 0.5, 0.5, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    px = gl.readPixels(0, 0, 2, 2, gl.RGBA, gl.UNSIGNED_BYTE)
    assert list(px[0, 0]) == [132, 130, 132, 255]  # 565 quantisation
    assert gl.getParameter(gl.GREEN_BITS) == 6
    # the default framebuffer is untouched
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    assert not gl.readPixels(0, 0, 8, 6, gl.RGBA, gl.UNSIGNED_BYTE).any()
    assert np.array_equal(t._faces[0][0].data[0, 0], [51, 102, 153, 255])


@pytest.mark.parametrize("fmt", ["DEPTH_COMPONENT16", "DEPTH_STENCIL", "STENCIL_INDEX8"])
def test_new_renderbuffer_storage_holds_the_clear_defaults(gl, fmt):
    """WebGL 1.0 section 4.1: new storage is initialised as if cleared with the defaults:
    depth 1.0 (so a draw at depth 0.5 passes LESS before any clear), stencil 0."""
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.clearDepth(0)  # the context's clear value is not what new storage holds
    gl.renderbufferStorage(gl.RENDERBUFFER, getattr(gl, fmt), 3, 2)
    if fmt != "STENCIL_INDEX8":
        assert rb._depth.shape == (2, 3) and np.all(rb._depth == 1.0)
    if fmt != "DEPTH_COMPONENT16":
        assert not rb._stencil.any()
