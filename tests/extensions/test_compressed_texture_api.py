"""compressedTexImage2D / compressedTexSubImage2D and the five compressed texture extensions
(WEBGL_compressed_texture_s3tc, _s3tc_srgb, _etc1, _etc, EXT_texture_compression_rgtc):
enabling, COMPRESSED_TEXTURE_FORMATS, the exact data size, each extension's dimension and
sub-image rules, and the calls that refuse compressed levels (WebGL 1.0 section 5.14.8,
ES 2.0.25 sections 3.7.3 and 3.7.11)."""

from __future__ import annotations

import numpy as np
import pytest

from pywebgl import Canvas
from pywebgl.webgl import compressed as C
from pywebgl.webgl.basic_renderer import ClearOnlyRenderer
from pywebgl.webgl.compressed import etc, rgtc, s3tc

EXTENSIONS = {
    "WEBGL_compressed_texture_s3tc": [0x83F0, 0x83F1, 0x83F2, 0x83F3],
    "WEBGL_compressed_texture_s3tc_srgb": [0x8C4C, 0x8C4D, 0x8C4E, 0x8C4F],
    "EXT_texture_compression_rgtc": [0x8DBB, 0x8DBC, 0x8DBD, 0x8DBE],
    "WEBGL_compressed_texture_etc1": [0x8D64],
    "WEBGL_compressed_texture_etc": list(range(0x9270, 0x927A)),
    "EXT_texture_compression_bptc": [0x8E8C, 0x8E8D, 0x8E8E, 0x8E8F],
    "WEBGL_compressed_texture_astc": list(range(0x93B0, 0x93BE)) + list(range(0x93D0, 0x93DE)),
}
BLOCK_ALIGNED = [f for n in ("WEBGL_compressed_texture_s3tc", "WEBGL_compressed_texture_s3tc_srgb",
                             "EXT_texture_compression_rgtc") for f in EXTENSIONS[n]]  # fmt: skip
ANY_SIZE = EXTENSIONS["WEBGL_compressed_texture_etc"]
DXT1, DXT5 = s3tc.COMPRESSED_RGB_S3TC_DXT1_EXT, s3tc.COMPRESSED_RGBA_S3TC_DXT5_EXT


@pytest.fixture
def gl():
    ctx = Canvas(8, 8).getContext("webgl", renderer=ClearOnlyRenderer())
    yield ctx
    assert ctx.getError() == ctx.NO_ERROR, "a test left an error unread"


def enable_all(gl) -> None:
    for name in EXTENSIONS:
        assert gl.getExtension(name) is not None


def err(gl) -> int:
    return gl.getError()


def zeros(fmt: int, w: int, h: int) -> np.ndarray:
    return np.zeros(C.byte_length(C.FORMATS[fmt], w, h), dtype=np.uint8)


def tex2d(gl):
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t)
    return t


def test_every_extension_is_offered_with_its_constants():
    gl = Canvas(4, 4).getContext("webgl", renderer=ClearOnlyRenderer())
    supported = gl.getSupportedExtensions()
    for name, formats in EXTENSIONS.items():
        assert name in supported
        ext = gl.getExtension(name)
        assert type(ext).__name__ == name and gl.getExtension(name) is ext
        consts = {k: v for k, v in vars(type(ext)).items() if k.startswith("COMPRESSED_")}
        assert sorted(consts.values()) == formats
        for k, v in consts.items():
            assert C.FORMATS[v].name == k and C.FORMATS[v].extension == name


def test_formats_are_invalid_enum_until_their_extension_is_enabled(gl):
    tex2d(gl)
    assert gl.getParameter(gl.COMPRESSED_TEXTURE_FORMATS).tolist() == []
    listed: list[int] = []
    for name, formats in EXTENSIONS.items():
        for f in formats:
            gl.compressedTexImage2D(gl.TEXTURE_2D, 0, f, 4, 4, 0, zeros(f, 4, 4))
            assert err(gl) == gl.INVALID_ENUM, hex(f)
            gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 4, 4, f, zeros(f, 4, 4))
            assert err(gl) == gl.INVALID_ENUM, hex(f)
        gl.getExtension(name)
        listed += formats
        got = gl.getParameter(gl.COMPRESSED_TEXTURE_FORMATS)
        assert got.dtype == np.uint32 and got.tolist() == sorted(listed)
        for f in formats:
            gl.compressedTexImage2D(gl.TEXTURE_2D, 0, f, 4, 4, 0, zeros(f, 4, 4))
            assert err(gl) == gl.NO_ERROR, hex(f)


def test_unknown_enums_stay_invalid_enum(gl):
    enable_all(gl)
    tex2d(gl)
    for f in (gl.RGBA, 0x83F4, 0x8D65, 0x927A):
        gl.compressedTexImage2D(gl.TEXTURE_2D, 0, f, 4, 4, 0, np.zeros(16, np.uint8))
        assert err(gl) == gl.INVALID_ENUM


def test_data_must_be_exactly_the_blocks(gl):
    enable_all(gl)
    tex2d(gl)
    for f, fmt in C.FORMATS.items():
        need = C.byte_length(fmt, 8, 8)
        for n in (need - 1, need + 1, need + fmt.block_bytes, 0):
            gl.compressedTexImage2D(gl.TEXTURE_2D, 0, f, 8, 8, 0, np.zeros(n, np.uint8))
            assert err(gl) == gl.INVALID_VALUE, (fmt.name, n)
        # the element type of the view does not matter: its bytes are the blocks
        gl.compressedTexImage2D(gl.TEXTURE_2D, 0, f, 8, 8, 0, np.zeros(need // 2, np.uint16))
        assert err(gl) == gl.NO_ERROR


def test_data_must_be_an_array_buffer_view(gl):
    enable_all(gl)
    tex2d(gl)
    for bad in (None, [0] * 8, 8):
        with pytest.raises(TypeError):
            gl.compressedTexImage2D(gl.TEXTURE_2D, 0, DXT1, 4, 4, 0, bad)
        with pytest.raises(TypeError):
            gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 4, 4, DXT1, bad)
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, DXT1, 4, 4, 0, bytes(8))
    assert err(gl) == gl.NO_ERROR


@pytest.mark.parametrize("fmt", BLOCK_ALIGNED)
def test_s3tc_and_rgtc_need_a_block_aligned_base_level(gl, fmt):
    enable_all(gl)
    tex2d(gl)
    cases = [  # (level, width, height, error): the implied base is (w << level, h << level)
        (0, 4, 3, gl.INVALID_OPERATION), (0, 3, 4, gl.INVALID_OPERATION),
        (0, 2, 2, gl.INVALID_OPERATION), (0, 4, 4, gl.NO_ERROR), (0, 12, 12, gl.NO_ERROR),
        (1, 1, 1, gl.INVALID_OPERATION), (1, 1, 2, gl.INVALID_OPERATION),
        (1, 2, 2, gl.NO_ERROR), (2, 1, 1, gl.NO_ERROR), (0, 0, 0, gl.NO_ERROR),
        (2, 1, 3, gl.INVALID_VALUE),  # WebGL 1: NPOT above level 0
    ]  # fmt: skip
    for level, w, h, want in cases:
        gl.compressedTexImage2D(gl.TEXTURE_2D, level, fmt, w, h, 0, zeros(fmt, w, h))
        assert err(gl) == want, (level, w, h)


@pytest.mark.parametrize("fmt", ANY_SIZE + [etc.COMPRESSED_RGB_ETC1_WEBGL])
def test_etc_formats_take_any_size(gl, fmt):
    enable_all(gl)
    tex2d(gl)
    for level, w, h in ((0, 3, 3), (0, 5, 7), (1, 1, 1), (2, 2, 1)):
        gl.compressedTexImage2D(gl.TEXTURE_2D, level, fmt, w, h, 0, zeros(fmt, w, h))
        assert err(gl) == gl.NO_ERROR, (level, w, h)


def test_image_argument_errors(gl):
    enable_all(gl)
    data = zeros(DXT1, 4, 4)
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, DXT1, 4, 4, 0, data)
    assert err(gl) == gl.INVALID_OPERATION  # no texture bound
    tex2d(gl)
    gl.compressedTexImage2D(gl.TEXTURE_CUBE_MAP, 0, DXT1, 4, 4, 0, data)
    assert err(gl) == gl.INVALID_ENUM  # not an image target
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, DXT1, 4, 4, 1, data)
    assert err(gl) == gl.INVALID_VALUE  # border
    gl.compressedTexImage2D(gl.TEXTURE_2D, -1, DXT1, 4, 4, 0, data)
    assert err(gl) == gl.INVALID_VALUE
    gl.compressedTexImage2D(gl.TEXTURE_2D, 14, DXT1, 4, 4, 0, data)
    assert err(gl) == gl.INVALID_VALUE  # log2(8192) = 13 is the last level
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, DXT1, 8196, 4, 0, zeros(DXT1, 8196, 4))
    assert err(gl) == gl.INVALID_VALUE  # wider than MAX_TEXTURE_SIZE
    gl.compressedTexImage2D(gl.TEXTURE_2D, 12, DXT1, 4, 4, 0, data)
    assert err(gl) == gl.INVALID_VALUE  # 4 > 8192 >> 12
    cube = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, cube)
    gl.compressedTexImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X, 0, DXT1, 8, 4, 0, zeros(DXT1, 8, 4))
    assert err(gl) == gl.INVALID_VALUE  # cube faces are square


def test_levels_keep_the_decoded_texels_and_their_kind(gl):
    enable_all(gl)
    t = tex2d(gl)
    white = np.frombuffer(bytes([0xFF, 0xFF, 0, 0, 0, 0, 0, 0]), np.uint8)
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, DXT1, 4, 4, 0, white)
    lv = t._faces[0][0]
    assert (lv.internal_format, lv.type) == (DXT1, 0)  # compressed: no pixel type
    assert lv.data.dtype == np.uint8 and (lv.data == 255).all()
    red = np.frombuffer(bytes([0x7F, 0x7F] + [0] * 6), np.uint8)  # signed BC4: +1.0
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, rgtc.COMPRESSED_SIGNED_RED_RGTC1_EXT, 4, 4, 0, red)
    lv = t._faces[0][0]
    assert lv.data.dtype == np.float32
    assert lv.data[0, 0].tolist() == [1.0, 0.0, 0.0, 1.0]
    assert gl.getError() == gl.NO_ERROR


def test_cube_faces_and_a_full_mip_chain_make_a_complete_texture(gl):
    from pywebgl.webgl.validate import texture_complete

    enable_all(gl)
    cube = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, cube)
    for face in range(6):
        for level, size in enumerate((8, 4, 2, 1)):
            gl.compressedTexImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, level, DXT5, size,
                                    size, 0, zeros(DXT5, size, size))  # fmt: skip
    assert err(gl) == gl.NO_ERROR
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR)
    assert texture_complete(cube)


def test_sub_image_rules(gl):
    enable_all(gl)
    tex2d(gl)
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 4, 4, DXT1, zeros(DXT1, 4, 4))
    assert err(gl) == gl.INVALID_OPERATION  # no level yet
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, DXT1, 16, 12, 0, zeros(DXT1, 16, 12))
    cases = [  # (x, y, w, h, format, error)
        (12, 8, 4, 4, DXT1, gl.NO_ERROR), (0, 0, 16, 12, DXT1, gl.NO_ERROR),
        (0, 0, 4, 3, DXT1, gl.INVALID_OPERATION), (0, 0, 3, 4, DXT1, gl.INVALID_OPERATION),
        (1, 0, 4, 4, DXT1, gl.INVALID_OPERATION), (0, 1, 4, 4, DXT1, gl.INVALID_OPERATION),
        (4, 0, 16, 12, DXT1, gl.INVALID_VALUE), (0, 4, 16, 12, DXT1, gl.INVALID_VALUE),
        (-4, 0, 4, 4, DXT1, gl.INVALID_VALUE), (0, 0, -4, 4, DXT1, gl.INVALID_VALUE),
        (0, 0, 4, 4, s3tc.COMPRESSED_RGBA_S3TC_DXT1_EXT, gl.INVALID_OPERATION),
        (0, 0, 0, 0, DXT1, gl.NO_ERROR),
    ]  # fmt: skip
    for x, y, w, h, f, want in cases:
        gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, x, y, w, h, f, zeros(f, max(w, 0), max(h, 0)))
        assert err(gl) == want, (x, y, w, h, hex(f))
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 8, 4, DXT1, zeros(DXT1, 4, 4))
    assert err(gl) == gl.INVALID_VALUE  # 8x4 needs two blocks
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 4, 4, gl.RGBA, zeros(DXT1, 4, 4))
    assert err(gl) == gl.INVALID_ENUM


def test_sub_images_may_end_off_the_block_grid_at_the_level_edge(gl):
    enable_all(gl)
    tex2d(gl)
    f = etc.COMPRESSED_RGBA8_ETC2_EAC
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, f, 6, 6, 0, zeros(f, 6, 6))
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 4, 4, 2, 2, f, zeros(f, 2, 2))
    assert err(gl) == gl.NO_ERROR
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 2, 2, f, zeros(f, 2, 2))
    assert err(gl) == gl.INVALID_OPERATION
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 0, 4, 4, 2, f, zeros(f, 4, 2))
    assert err(gl) == gl.NO_ERROR


def test_sub_image_replaces_only_its_blocks(gl):
    enable_all(gl)
    t = tex2d(gl)
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, DXT1, 8, 8, 0, zeros(DXT1, 8, 8))
    white = np.frombuffer(bytes([0xFF, 0xFF, 0, 0, 0, 0, 0, 0]), np.uint8)
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 4, 0, 4, 4, DXT1, white)
    assert err(gl) == gl.NO_ERROR
    data = t._faces[0][0].data
    assert (data[0:4, 4:8] == 255).all()
    assert (data[:, 0:4, :3] == 0).all() and (data[4:, :, :3] == 0).all()  # zero blocks: black


def test_etc1_has_no_sub_image_updates(gl):
    enable_all(gl)
    tex2d(gl)
    f = etc.COMPRESSED_RGB_ETC1_WEBGL
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, f, 8, 8, 0, zeros(f, 8, 8))
    gl.compressedTexSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 4, 4, f, zeros(f, 4, 4))
    assert err(gl) == gl.INVALID_OPERATION


def test_uncompressed_calls_refuse_compressed_levels(gl):
    enable_all(gl)
    tex2d(gl)
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, DXT5, 4, 4, 0, zeros(DXT5, 4, 4))
    gl.generateMipmap(gl.TEXTURE_2D)
    assert err(gl) == gl.INVALID_OPERATION
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE,
                     np.zeros(4, np.uint8))  # fmt: skip
    assert err(gl) == gl.INVALID_OPERATION
    gl.copyTexSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2)
    assert err(gl) == gl.INVALID_OPERATION
    gl.copyTexImage2D(gl.TEXTURE_2D, 0, DXT5, 0, 0, 4, 4, 0)
    assert err(gl) == gl.INVALID_ENUM
    gl.texImage2D(gl.TEXTURE_2D, 0, DXT5, 4, 4, 0, DXT5, gl.UNSIGNED_BYTE, None)
    assert err(gl) == gl.INVALID_ENUM
    # an uncompressed image may replace the compressed one
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    gl.generateMipmap(gl.TEXTURE_2D)
    assert err(gl) == gl.NO_ERROR


def test_out_of_memory_keeps_the_old_level(gl):
    enable_all(gl)
    t = tex2d(gl)
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, DXT1, 4, 4, 0, zeros(DXT1, 4, 4))
    gl._storage.limit = 4096  # bytes: a 64x64 level decodes to 16 KiB
    gl.compressedTexImage2D(gl.TEXTURE_2D, 0, DXT1, 64, 64, 0, zeros(DXT1, 64, 64))
    assert err(gl) == gl.OUT_OF_MEMORY
    assert t._faces[0][0].width == 4


def test_lost_context_ignores_compressed_uploads():
    gl = Canvas(4, 4).getContext("webgl", renderer=ClearOnlyRenderer())
    ext = gl.getExtension("WEBGL_compressed_texture_s3tc")
    t = tex2d(gl)
    gl.getExtension("WEBGL_lose_context").loseContext()
    assert gl.getError() == gl.CONTEXT_LOST_WEBGL
    assert gl.compressedTexImage2D(gl.TEXTURE_2D, 0, DXT1, 4, 4, 0, zeros(DXT1, 4, 4)) is None
    assert gl.getError() == gl.NO_ERROR and t._faces[0] == {}
    assert gl.getParameter(gl.COMPRESSED_TEXTURE_FORMATS) is None
    assert ext.COMPRESSED_RGB_S3TC_DXT1_EXT == DXT1
