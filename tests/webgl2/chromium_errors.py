"""The GL errors of WebGL 2 entry points against Chromium's WebGL 2 (ANGLE on SwiftShader):
call sequences with ``getError()`` after every call, replayed in the browser by the
differential harness; the browser's answers are stored in ``data/webgl2_errors_chromium.npz``:

    python3 -m tests.webgl2.chromium_errors      # replay in Chromium, store, report
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np

from tests.differential import compare as C
from tests.differential.harness import Run

from .chromium_scenes import Scene, run_pywebgl

DATA = Path(__file__).resolve().parent / "data" / "webgl2_errors_chromium.npz"


def _checked(gl: Any, *calls: tuple) -> None:
    """Run each ``(method, *args)`` then read the error."""
    for name, *args in calls:
        getattr(gl, name)(*args)
        gl.getError()


def buffer_errors(gl: Any) -> None:
    a, b, e = gl.createBuffer(), gl.createBuffer(), gl.createBuffer()
    data = np.arange(16, dtype=np.float32)
    _checked(
        gl,
        ("bindBuffer", gl.ELEMENT_ARRAY_BUFFER, e),
        ("bindBuffer", gl.ARRAY_BUFFER, e),  # element buffer elsewhere: INVALID_OPERATION
        ("bindBuffer", gl.COPY_READ_BUFFER, a),
        ("bindBuffer", gl.ELEMENT_ARRAY_BUFFER, a),  # another target's buffer: INVALID_OP
        ("bindBuffer", gl.UNIFORM_BUFFER, a),  # non-element targets mix freely
        ("bindBuffer", 0x1234, a),
        ("bufferData", gl.COPY_READ_BUFFER, data, gl.STATIC_COPY),
        ("bufferData", gl.COPY_READ_BUFFER, data, gl.DYNAMIC_READ, 4, 8),
        ("bufferData", gl.COPY_READ_BUFFER, data, gl.STATIC_DRAW, 17),  # srcOffset past end
        ("bufferData", gl.COPY_READ_BUFFER, data, gl.STATIC_DRAW, 10, 7),
        ("bufferData", gl.COPY_READ_BUFFER, data, 0x1234),
        ("bindBuffer", gl.COPY_WRITE_BUFFER, b),
        ("bufferData", gl.COPY_WRITE_BUFFER, 64, gl.STREAM_COPY),
        ("bufferSubData", gl.COPY_WRITE_BUFFER, 4, data, 2, 4),
        ("bufferSubData", gl.COPY_WRITE_BUFFER, 60, data, 0, 2),  # past the end
        ("copyBufferSubData", gl.COPY_READ_BUFFER, gl.COPY_WRITE_BUFFER, 0, 8, 16),
        ("copyBufferSubData", gl.COPY_READ_BUFFER, gl.COPY_WRITE_BUFFER, 20, 0, 16),
        ("copyBufferSubData", gl.COPY_READ_BUFFER, gl.COPY_WRITE_BUFFER, -1, 0, 4),
        ("copyBufferSubData", gl.COPY_WRITE_BUFFER, gl.COPY_WRITE_BUFFER, 0, 8, 16),  # overlap
        ("copyBufferSubData", gl.COPY_WRITE_BUFFER, gl.COPY_WRITE_BUFFER, 0, 16, 16),
        ("copyBufferSubData", gl.COPY_READ_BUFFER, gl.PIXEL_PACK_BUFFER, 0, 0, 4),  # none
        ("copyBufferSubData", gl.ELEMENT_ARRAY_BUFFER, gl.COPY_WRITE_BUFFER, 0, 0, 0),
        ("getBufferSubData", gl.COPY_WRITE_BUFFER, 0, np.zeros(4, np.float32)),
        ("getBufferSubData", gl.COPY_WRITE_BUFFER, 60, np.zeros(4, np.float32)),
        ("getBufferSubData", gl.COPY_WRITE_BUFFER, 0, np.zeros(4, np.float32), 5),
        ("getBufferSubData", gl.COPY_WRITE_BUFFER, 0, np.zeros(4, np.float32), 1, 4),
        ("getBufferSubData", gl.PIXEL_UNPACK_BUFFER, 0, np.zeros(4, np.float32)),
        ("bindBufferBase", gl.UNIFORM_BUFFER, 0, a),
        ("bindBufferBase", gl.UNIFORM_BUFFER, 72, a),  # past MAX_UNIFORM_BUFFER_BINDINGS
        ("bindBufferBase", gl.ARRAY_BUFFER, 0, a),
        ("bindBufferRange", gl.UNIFORM_BUFFER, 1, a, 256, 16),
        ("bindBufferRange", gl.UNIFORM_BUFFER, 1, a, 16, 16),  # unaligned offset
        ("bindBufferRange", gl.UNIFORM_BUFFER, 1, a, 0, 0),  # size 0
        ("bindBufferRange", gl.TRANSFORM_FEEDBACK_BUFFER, 0, b, 4, 8),
        ("bindBufferRange", gl.TRANSFORM_FEEDBACK_BUFFER, 0, b, 2, 8),  # offset % 4
        ("bindBufferRange", gl.TRANSFORM_FEEDBACK_BUFFER, 4, b, 0, 8),  # index past 4
        ("bindBufferBase", gl.UNIFORM_BUFFER, 0, e),  # the element buffer: INVALID_OP
        ("getIndexedParameter", gl.UNIFORM_BUFFER_BINDING, 0),
        ("getIndexedParameter", gl.UNIFORM_BUFFER_SIZE, 80),
        ("getIndexedParameter", gl.ARRAY_BUFFER, 0),
        ("getBufferParameter", gl.UNIFORM_BUFFER, gl.BUFFER_SIZE),
        ("getBufferParameter", gl.PIXEL_PACK_BUFFER, gl.BUFFER_SIZE),  # nothing bound
    )


def draw_state_errors(gl: Any) -> None:
    vao, buf = gl.createVertexArray(), gl.createBuffer()
    _checked(
        gl,
        ("bindVertexArray", vao),
        ("bindBuffer", gl.ARRAY_BUFFER, buf),  # Chromium validates pointers only with one
        ("vertexAttribDivisor", 16, 1),
        ("vertexAttribIPointer", 0, 4, gl.INT, 16, 0),
        ("vertexAttribIPointer", 0, 4, gl.FLOAT, 16, 0),  # not an integer type
        ("vertexAttribIPointer", 0, 5, gl.INT, 0, 0),
        ("vertexAttribIPointer", 0, 2, gl.SHORT, 3, 0),  # unaligned stride
        ("vertexAttribIPointer", 0, 2, gl.SHORT, 256, 0),
        ("vertexAttribIPointer", 0, 2, gl.SHORT, 0, 3),  # unaligned offset
        ("vertexAttribIPointer", 0, 2, gl.SHORT, 0, -2),
        ("bindBuffer", gl.ARRAY_BUFFER, None),
        ("vertexAttribIPointer", 0, 2, gl.SHORT, 0, 4),  # no ARRAY_BUFFER, offset != 0
        ("vertexAttribI4i", 15, 1, 2, 3, 4),
        ("vertexAttribI4ui", 16, 1, 2, 3, 4),
        ("vertexAttribI4iv", 1, np.array([1, 2, 3], np.int32)),
        ("vertexAttribI4uiv", 1, np.array([1, 2, 3, 4], np.uint32)),
        ("getVertexAttrib", 0, gl.VERTEX_ATTRIB_ARRAY_INTEGER),
        ("getVertexAttrib", 0, gl.VERTEX_ATTRIB_ARRAY_DIVISOR),
        ("deleteVertexArray", vao),
        ("bindVertexArray", vao),  # deleted
        ("drawBuffers", [gl.BACK]),
        ("drawBuffers", [gl.COLOR_ATTACHMENT0]),  # the default framebuffer: INVALID_OP
        ("drawBuffers", [gl.NONE, gl.NONE]),
        ("drawBuffers", [0x1234]),
        ("enable", gl.RASTERIZER_DISCARD),
        ("disable", gl.RASTERIZER_DISCARD),
        ("hint", gl.FRAGMENT_SHADER_DERIVATIVE_HINT, gl.FASTEST),
        ("clearBufferfv", gl.DEPTH, 1, np.array([1], np.float32)),
        ("clearBufferfv", gl.STENCIL, 0, np.array([1], np.float32)),  # fv has no STENCIL
        ("clearBufferiv", gl.DEPTH, 0, np.array([1], np.int32)),
        ("clearBufferuiv", gl.DEPTH, 0, np.array([1], np.uint32)),
        ("clearBufferfv", gl.COLOR, 0, np.array([1, 1, 1], np.float32)),  # too short
        ("clearBufferfi", gl.DEPTH_STENCIL, 1, 1.0, 0),
        ("clearBufferfi", gl.COLOR, 0, 1.0, 0),
        ("clearBufferuiv", gl.COLOR, 0, np.array([1, 1, 1, 1], np.uint32)),
    )


def object_errors(gl: Any) -> None:
    s, q, q2 = gl.createSampler(), gl.createQuery(), gl.createQuery()
    sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0)
    gl.getError()
    _checked(
        gl,
        ("bindSampler", 0, s),
        ("bindSampler", 64, s),  # past MAX_COMBINED_TEXTURE_IMAGE_UNITS
        ("samplerParameteri", s, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_NEAREST),
        ("samplerParameteri", s, gl.TEXTURE_MAG_FILTER, gl.LINEAR_MIPMAP_NEAREST),
        ("samplerParameteri", s, gl.TEXTURE_WRAP_R, gl.CLAMP_TO_EDGE),
        ("samplerParameterf", s, gl.TEXTURE_MIN_LOD, -2.5),
        ("samplerParameteri", s, gl.TEXTURE_COMPARE_MODE, gl.COMPARE_REF_TO_TEXTURE),
        ("samplerParameteri", s, gl.TEXTURE_COMPARE_FUNC, gl.GEQUAL),
        ("samplerParameteri", s, gl.TEXTURE_COMPARE_FUNC, gl.LINEAR),
        ("samplerParameteri", s, gl.TEXTURE_BASE_LEVEL, 1),  # a texture parameter only
        ("getSamplerParameter", s, gl.TEXTURE_WRAP_R),
        ("getSamplerParameter", s, gl.TEXTURE_MAX_ANISOTROPY_EXT if False else 0x84FE),
        ("deleteSampler", s),
        ("bindSampler", 0, s),
        ("beginQuery", gl.ANY_SAMPLES_PASSED, q),
        ("beginQuery", gl.ANY_SAMPLES_PASSED_CONSERVATIVE, q2),  # an occlusion query is active
        ("beginQuery", gl.TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, q),  # q is active
        ("getQueryParameter", q, gl.QUERY_RESULT_AVAILABLE),  # active
        ("getQuery", gl.ANY_SAMPLES_PASSED, gl.CURRENT_QUERY),
        ("getQuery", gl.ANY_SAMPLES_PASSED, gl.QUERY_RESULT),
        ("endQuery", gl.ANY_SAMPLES_PASSED_CONSERVATIVE),  # not active
        ("endQuery", gl.ANY_SAMPLES_PASSED),
        ("beginQuery", gl.TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, q),  # q has another target
        ("beginQuery", 0x1234, q2),
        ("getQueryParameter", q2, gl.QUERY_RESULT),  # never begun
        ("getQueryParameter", q, 0x1234),
        ("getSyncParameter", sync, gl.SYNC_STATUS),
        ("getSyncParameter", sync, gl.SYNC_CONDITION),
        ("getSyncParameter", sync, 0x1234),
        ("clientWaitSync", sync, 0, 0),
        ("clientWaitSync", sync, gl.SYNC_FLUSH_COMMANDS_BIT, 0),
        ("clientWaitSync", sync, 2, 0),
        ("clientWaitSync", sync, 0, 1),  # above MAX_CLIENT_WAIT_TIMEOUT_WEBGL
        ("waitSync", sync, 0, -1),
        ("waitSync", sync, 0, 0),
        ("waitSync", sync, 1, -1),
        ("fenceSync", 0x1234, 0),
        ("fenceSync", gl.SYNC_GPU_COMMANDS_COMPLETE, 1),
        ("deleteSync", sync),
        ("deleteQuery", q),
        ("deleteQuery", q2),
    )


def framebuffer_errors(gl: Any) -> None:
    fb, rb = gl.createFramebuffer(), gl.createRenderbuffer()
    _checked(
        gl,
        ("readBuffer", gl.COLOR_ATTACHMENT0),  # default framebuffer: INVALID_OPERATION
        ("readBuffer", gl.NONE),
        ("readBuffer", gl.BACK),
        ("readBuffer", 0x1234),
        ("bindFramebuffer", gl.READ_FRAMEBUFFER, fb),
        ("readBuffer", gl.BACK),  # a framebuffer object: INVALID_OPERATION
        ("readBuffer", gl.COLOR_ATTACHMENT3),
        ("bindFramebuffer", gl.DRAW_FRAMEBUFFER, fb),
        ("bindRenderbuffer", gl.RENDERBUFFER, rb),
        ("renderbufferStorageMultisample", gl.RENDERBUFFER, 5, gl.RGBA8, 4, 4),
        ("renderbufferStorageMultisample", gl.RENDERBUFFER, -1, gl.RGBA8, 4, 4),
        ("renderbufferStorageMultisample", gl.RENDERBUFFER, 4, gl.RGBA8, 4, 4),
        ("getRenderbufferParameter", gl.RENDERBUFFER, gl.RENDERBUFFER_SAMPLES),
        ("renderbufferStorage", gl.RENDERBUFFER, gl.RGBA32F, 4, 4),  # needs the extension
        ("renderbufferStorage", gl.RENDERBUFFER, gl.DEPTH32F_STENCIL8, 4, 4),
        ("framebufferRenderbuffer", gl.READ_FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
         gl.RENDERBUFFER, rb),
        ("framebufferRenderbuffer", gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT8, gl.RENDERBUFFER, rb),
        ("getFramebufferAttachmentParameter", gl.READ_FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
         gl.FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE),
        ("getFramebufferAttachmentParameter", gl.READ_FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
         gl.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE),
        ("getFramebufferAttachmentParameter", gl.READ_FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
         gl.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME),
        ("checkFramebufferStatus", gl.READ_FRAMEBUFFER),
        ("checkFramebufferStatus", gl.DRAW_FRAMEBUFFER),
        ("getInternalformatParameter", gl.RENDERBUFFER, gl.RGBA8, gl.SAMPLES),
        ("getInternalformatParameter", gl.RENDERBUFFER, gl.RGBA8, gl.RENDERBUFFER_WIDTH),
        ("getInternalformatParameter", gl.TEXTURE_2D, gl.RGBA8, gl.SAMPLES),
        ("invalidateFramebuffer", gl.FRAMEBUFFER, [gl.COLOR_ATTACHMENT0, gl.DEPTH_ATTACHMENT]),
        ("invalidateFramebuffer", gl.FRAMEBUFFER, [gl.COLOR]),  # only the default's names
        ("invalidateSubFramebuffer", gl.READ_FRAMEBUFFER, [gl.STENCIL_ATTACHMENT], 0, 0, -1, 1),
        ("invalidateFramebuffer", 0x1234, [gl.COLOR_ATTACHMENT0]),
        ("bindFramebuffer", gl.FRAMEBUFFER, None),
        ("invalidateFramebuffer", gl.FRAMEBUFFER, [gl.COLOR, gl.DEPTH, gl.STENCIL]),
        ("invalidateFramebuffer", gl.FRAMEBUFFER, [gl.COLOR_ATTACHMENT0]),
        ("getFramebufferAttachmentParameter", gl.FRAMEBUFFER, gl.BACK,
         gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
        ("getFramebufferAttachmentParameter", gl.FRAMEBUFFER, gl.BACK,
         gl.FRAMEBUFFER_ATTACHMENT_RED_SIZE),
        ("getFramebufferAttachmentParameter", gl.FRAMEBUFFER, gl.STENCIL,
         gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
        ("blitFramebuffer", 0, 0, 1, 1, 0, 0, 1, 1, gl.COLOR_BUFFER_BIT, gl.NEAREST),  # one image
    )


def texture_errors(gl: Any) -> None:
    t2, t3, ta = gl.createTexture(), gl.createTexture(), gl.createTexture()
    u8, f32 = np.zeros(64, np.uint8), np.zeros(64, np.float32)
    gl.bindTexture(gl.TEXTURE_2D, t2)
    tex2d = [
        ("texImage2D", gl.TEXTURE_2D, 0, gl.R8, 2, 2, 0, gl.RED, gl.UNSIGNED_BYTE, u8),
        ("texImage2D", gl.TEXTURE_2D, 0, gl.R8, 2, 2, 0, gl.RED, gl.FLOAT, f32),  # bad type
        ("texImage2D", gl.TEXTURE_2D, 0, gl.R8, 2, 2, 0, gl.RG, gl.UNSIGNED_BYTE, u8),
        ("texImage2D", gl.TEXTURE_2D, 0, gl.RGBA16F, 2, 2, 0, gl.RGBA, gl.HALF_FLOAT,
         np.zeros(64, np.uint16)),
        ("texImage2D", gl.TEXTURE_2D, 0, gl.RGBA16F, 2, 2, 0, gl.RGBA, gl.HALF_FLOAT, f32),
        ("texImage2D", gl.TEXTURE_2D, 0, gl.RGBA32F, 2, 2, 0, gl.RGBA, gl.FLOAT, f32),
        ("texImage2D", gl.TEXTURE_2D, 0, gl.RGBA, 2, 2, 0, gl.RGBA, gl.FLOAT, f32),
        ("texImage2D", gl.TEXTURE_2D, 0, gl.RGBA8UI, 2, 2, 0, gl.RGBA_INTEGER,
         gl.UNSIGNED_BYTE, u8),
        ("texImage2D", gl.TEXTURE_2D, 0, gl.RGBA8UI, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE, u8),
        ("texImage2D", gl.TEXTURE_2D, 0, gl.DEPTH_COMPONENT24, 2, 2, 0, gl.DEPTH_COMPONENT,
         gl.UNSIGNED_INT, np.zeros(16, np.uint32)),
        ("texImage2D", gl.TEXTURE_2D, 0, gl.DEPTH24_STENCIL8, 2, 2, 0, gl.DEPTH_STENCIL,
         gl.UNSIGNED_INT_24_8, None),
        ("texImage2D", gl.TEXTURE_2D, 0, gl.RGB9_E5, 2, 2, 0, gl.RGB,
         gl.UNSIGNED_INT_5_9_9_9_REV, np.zeros(4, np.uint32)),
        ("texImage2D", gl.TEXTURE_2D, 0, gl.RGBA8, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE,
         np.zeros(8, np.uint8)),  # too small
        ("texImage2D", gl.TEXTURE_2D, 0, gl.RGBA8, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE, u8, 60),
        ("texImage2D", gl.TEXTURE_2D, 0, 0x1234, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE, u8),
        ("texImage2D", gl.TEXTURE_2D, 0, gl.RGBA8, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE, 0),
        ("texImage2D", gl.TEXTURE_2D, 1, gl.RGBA8, 3, 5, 0, gl.RGBA, gl.UNSIGNED_BYTE, None),
        ("texSubImage2D", gl.TEXTURE_2D, 1, 0, 0, 3, 5, gl.RGBA, gl.UNSIGNED_BYTE,
         np.zeros(60, np.uint8)),
        ("texSubImage2D", gl.TEXTURE_2D, 1, 0, 0, 1, 1, gl.RGBA, gl.FLOAT, f32),
        ("pixelStorei", gl.UNPACK_ROW_LENGTH, -1),
        ("pixelStorei", gl.UNPACK_SKIP_IMAGES, 2),
        ("pixelStorei", gl.UNPACK_SKIP_IMAGES, 0),
        ("texParameteri", gl.TEXTURE_2D, gl.TEXTURE_BASE_LEVEL, -1),
        ("texParameteri", gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, 5),
        ("texParameterf", gl.TEXTURE_2D, gl.TEXTURE_MIN_LOD, 2.5),
        ("texParameteri", gl.TEXTURE_2D, gl.TEXTURE_COMPARE_MODE, gl.LINEAR),
        ("texParameteri", gl.TEXTURE_2D, gl.TEXTURE_WRAP_R, gl.CLAMP_TO_EDGE),
        ("getTexParameter", gl.TEXTURE_2D, gl.TEXTURE_IMMUTABLE_FORMAT),
        ("texStorage2D", gl.TEXTURE_2D, 2, gl.RGBA, 4, 4),  # unsized
        ("texStorage2D", gl.TEXTURE_2D, 4, gl.RGBA8, 4, 4),  # too many levels
        ("texStorage2D", gl.TEXTURE_2D, 0, gl.RGBA8, 4, 4),
        ("texStorage2D", gl.TEXTURE_2D, 3, gl.RGBA8, 4, 4),
        ("texStorage2D", gl.TEXTURE_2D, 1, gl.RGBA8, 4, 4),  # immutable already
        ("texImage2D", gl.TEXTURE_2D, 0, gl.RGBA8, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, None),
        ("texSubImage2D", gl.TEXTURE_2D, 2, 0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE,
         np.zeros(4, np.uint8)),
        ("copyTexImage2D", gl.TEXTURE_2D, 0, gl.RGBA, 0, 0, 2, 2, 0),
        ("generateMipmap", gl.TEXTURE_2D),
        ("bindTexture", gl.TEXTURE_3D, t2),  # a 2D texture
        ("bindTexture", gl.TEXTURE_3D, t3),
        ("texImage3D", gl.TEXTURE_3D, 0, gl.RGBA8, 2, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE,
         np.zeros(32, np.uint8)),
        ("texImage3D", gl.TEXTURE_3D, 0, gl.DEPTH_COMPONENT16, 2, 2, 2, 0, gl.DEPTH_COMPONENT,
         gl.UNSIGNED_SHORT, None),  # depth in 3D
        ("texImage3D", gl.TEXTURE_3D, 0, gl.RGBA8, 2, 2, 4096, 0, gl.RGBA, gl.UNSIGNED_BYTE,
         None),  # depth past MAX_3D_TEXTURE_SIZE
        ("texSubImage3D", gl.TEXTURE_3D, 0, 0, 0, 1, 2, 2, 1, gl.RGBA, gl.UNSIGNED_BYTE,
         np.zeros(16, np.uint8)),
        ("texSubImage3D", gl.TEXTURE_3D, 0, 0, 0, 2, 2, 2, 1, gl.RGBA, gl.UNSIGNED_BYTE,
         np.zeros(16, np.uint8)),  # past the depth
        ("texStorage3D", gl.TEXTURE_3D, 3, gl.RGBA8, 4, 4, 1),
        ("copyTexSubImage3D", gl.TEXTURE_3D, 0, 0, 0, 0, 0, 0, 2, 2),
        ("copyTexSubImage3D", gl.TEXTURE_3D, 0, 0, 0, 1, 0, 0, 2, 2),  # no such layer
        ("bindTexture", gl.TEXTURE_2D_ARRAY, ta),
        ("texStorage3D", gl.TEXTURE_2D_ARRAY, 3, gl.R32F, 4, 4, 5),
        ("texStorage3D", gl.TEXTURE_2D_ARRAY, 3, gl.R32F, 4, 4, 5),
        ("texSubImage3D", gl.TEXTURE_2D_ARRAY, 1, 0, 0, 4, 2, 2, 1, gl.RED, gl.FLOAT, f32),
        ("copyTexSubImage3D", gl.TEXTURE_2D_ARRAY, 0, 0, 0, 0, 0, 0, 2, 2),  # float <- fixed
        ("getTexParameter", gl.TEXTURE_2D_ARRAY, gl.TEXTURE_IMMUTABLE_LEVELS),
    ]
    copy = gl.createTexture()
    tex2d += [
        ("bindTexture", gl.TEXTURE_2D, copy),
        ("copyTexImage2D", gl.TEXTURE_2D, 0, gl.RGBA8, 0, 0, 2, 2, 0),
        ("copyTexImage2D", gl.TEXTURE_2D, 0, gl.R8, 0, 0, 2, 2, 0),
        ("copyTexImage2D", gl.TEXTURE_2D, 0, gl.RGB565, 0, 0, 2, 2, 0),
        ("copyTexImage2D", gl.TEXTURE_2D, 0, gl.RGBA16F, 0, 0, 2, 2, 0),  # float <- fixed
        ("copyTexImage2D", gl.TEXTURE_2D, 0, gl.RGBA8UI, 0, 0, 2, 2, 0),  # integer
        ("copyTexImage2D", gl.TEXTURE_2D, 0, gl.RGBA8, 0, 0, 2, 2, 1),  # border
    ]
    _checked(gl, *tex2d)


SCENES: dict[str, Scene] = {
    "buffer_errors": Scene(buffer_errors, 0, "exact"),
    "draw_state_errors": Scene(draw_state_errors, 0, "exact"),
    "object_errors": Scene(object_errors, 0, "exact"),
    "framebuffer_errors": Scene(framebuffer_errors, 0, "exact"),
    "texture_errors": Scene(texture_errors, 0, "exact"),
}


def load() -> dict[str, dict]:
    return C.load_oracle(DATA)


def error_row(name: str, scene: Scene, ours: Run, theirs: Run) -> str:
    """The scenes' getError answers that differ, as (output index, ours, Chromium's)."""
    errs = [(i, int(a[0]), int(b[0])) for i, (a, b) in
            enumerate(zip(ours.outputs, theirs.outputs, strict=False))
            if a.ndim == 1 and a[0] != b[0]]
    return f"{name:22s} {'ok' if not errs else 'DIFF'} (index, ours, chromium): {errs} " \
        f"{theirs.messages or ''}"


def main(argv: list[str]) -> int:
    from tests.differential.record import record_oracle

    return record_oracle(SCENES, argv, DATA, run_pywebgl, error_row)


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
