"""compressedTexImage2D and compressedTexSubImage2D (WebGL 1.0 section 5.14.8; the
compressed texture extensions: WEBGL_compressed_texture_s3tc, _s3tc_srgb, _etc1, _etc and
EXT_texture_compression_rgtc).

A format is usable once its extension is enabled (else INVALID_ENUM, and
``getParameter(COMPRESSED_TEXTURE_FORMATS)`` lists only enabled formats).  The data must hold
exactly the bytes the format's blocks give for width x height (INVALID_VALUE).  Dimensions
follow each extension: S3TC, S3TC sRGB and RGTC need the implied base level
(``size << level``) to be a multiple of the 4x4 block (INVALID_OPERATION), while ETC1 and
ETC2/EAC take any size.  A sub-image must lie inside the level (INVALID_VALUE), have the
level's format (INVALID_OPERATION), start on a block boundary and be whole blocks unless it
reaches the level's edge (INVALID_OPERATION); ETC1 has no sub-image updates at all
(OES_compressed_ETC1_RGB8_texture: INVALID_OPERATION).

The upload is decoded at once (``pywebgl.webgl.compressed``) and the level keeps the decoded
texels as the storage contract says (``texel_formats.storage_kind``): uint8 RGBA, sRGB bytes
for the sRGB formats, float32 RGBA for signed RGTC and EAC R11/RG11 (filterable without
OES_texture_float_linear).  ``TextureLevel.type`` of a compressed level is
``COMPRESSED_TYPE`` (0: compressed images have no pixel type).  texImage2D, texSubImage2D,
copyTexSubImage2D and generateMipmap refuse compressed levels (api_textures.py)."""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.webgl import compressed as C
from pywebgl.webgl import enums as E
from pywebgl.webgl import validate as V
from pywebgl.webgl.objects import TextureLevel

# Extensions whose compressedTexImage2D needs block-aligned implied base dimensions
# (conformance s3tc-and-rgtc / ext-texture-compression-rgtc: "the width/height of the implied
# base level must be a multiple of the block size").
_ALIGNED_BASE = frozenset(
    {"WEBGL_compressed_texture_s3tc", "WEBGL_compressed_texture_s3tc_srgb",
     "EXT_texture_compression_rgtc", "EXT_texture_compression_bptc"}
)  # fmt: skip
# OES_compressed_ETC1_RGB8_texture: "CompressedTexSubImage2D ... INVALID_OPERATION"
_NO_SUB_IMAGE = frozenset({"WEBGL_compressed_texture_etc1"})


COMPRESSED_TYPE = 0  # TextureLevel.type of a compressed level


def _view_bytes(data: Any, fn: str) -> np.ndarray:
    """An ArrayBufferView's bytes (any element type: the data is raw blocks), not copied:
    they are decoded before the call returns."""
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(memoryview(data).cast("B"), dtype=np.uint8)
    raise TypeError(f"{fn}: data must be an ArrayBufferView")


def _level_bytes(fmt: C.CompressedFormat, width: int, height: int) -> int:
    return width * height * 4 * (4 if fmt.kind == "float32" else 1)


class CompressedTextureAPI:
    def _compressed_target(self: Any, target: int, internalformat: int, fn: str
                           ) -> tuple[int, Any, C.CompressedFormat] | None:  # fmt: skip
        """The image target and its texture, then the format (INVALID_ENUM unless its
        extension is enabled): the first checks of both compressed uploads, in this order."""
        found = self._image_target(target, fn)
        if found is None:
            return None
        fmt = C.FORMATS.get(internalformat)
        if fmt is None or not self._extension_enabled(fmt.extension):
            self._error(E.INVALID_ENUM, f"{fn}: compressed format not enabled")
            return None
        return (*found, fmt)

    def compressedTexImage2D(self: Any, target: int, level: int, internalformat: int,
                             width: int, height: int, border: int, data: Any) -> None:  # fmt: skip
        fn = "compressedTexImage2D"
        raw = _view_bytes(data, fn)
        lvl, ifmt = V.to_int(level), V.to_int(internalformat)
        w, h, b = V.to_int(width), V.to_int(height), V.to_int(border)
        found = self._compressed_target(target, ifmt, fn)
        if found is None:
            return
        t, tex, fmt = found
        if not self._check_level_size(t, lvl, w, h, fn):
            return
        if b != 0:
            self._error(E.INVALID_VALUE, f"{fn}: border must be 0")
            return
        if raw.size != C.byte_length(fmt, w, h):
            self._error(E.INVALID_VALUE, f"{fn}: data size does not match the dimensions")
            return
        if fmt.extension in _ALIGNED_BASE and (
            (w << lvl) % fmt.block_width or (h << lvl) % fmt.block_height
        ):
            self._error(E.INVALID_OPERATION, f"{fn}: base level not a multiple of the block")
            return
        old = tex._level(t, lvl)
        if not self._storage.allows(_level_bytes(fmt, w, h),
                                    int(old.data.nbytes) if old is not None else 0):
            self._error(E.OUT_OF_MEMORY, f"{fn}: out of texture memory")
            return
        texels = C.decode(ifmt, raw, w, h)
        self._flush_renderer()  # deferred draws may sample the old image
        tex._faces[tex._face_index(t)][lvl] = TextureLevel(w, h, ifmt, COMPRESSED_TYPE, texels)

    def compressedTexSubImage2D(self: Any, target: int, level: int, xoffset: int, yoffset: int,
                                width: int, height: int, format: int,  # noqa: A002
                                data: Any) -> None:  # fmt: skip
        fn = "compressedTexSubImage2D"
        raw = _view_bytes(data, fn)
        lvl, x, y = V.to_int(level), V.to_int(xoffset), V.to_int(yoffset)
        w, h, f = V.to_int(width), V.to_int(height), V.to_int(format)
        found = self._compressed_target(target, f, fn)
        if found is None:
            return
        t, tex, fmt = found
        if lvl < 0 or lvl > V.max_level(_max_size(t)):
            self._error(E.INVALID_VALUE, f"{fn}: level")
            return
        if w < 0 or h < 0 or x < 0 or y < 0:
            self._error(E.INVALID_VALUE, f"{fn}: negative offset or size")
            return
        lv = tex._level(t, lvl)
        if lv is None:
            self._error(E.INVALID_OPERATION, f"{fn}: level not defined")
            return
        if x + w > lv.width or y + h > lv.height:
            self._error(E.INVALID_VALUE, f"{fn}: rectangle outside the level")
            return
        if lv.internal_format != f:
            self._error(E.INVALID_OPERATION, f"{fn}: format differs from the level's")
            return
        if fmt.extension in _NO_SUB_IMAGE:
            self._error(E.INVALID_OPERATION, f"{fn}: {fmt.name} has no sub-image updates")
            return
        bw, bh = fmt.block_width, fmt.block_height
        if x % bw or y % bh or (w % bw and x + w != lv.width) or (h % bh and y + h != lv.height):
            self._error(E.INVALID_OPERATION, f"{fn}: rectangle not aligned to the blocks")
            return
        if raw.size != C.byte_length(fmt, w, h):
            self._error(E.INVALID_VALUE, f"{fn}: data size does not match the dimensions")
            return
        texels = C.decode(f, raw, w, h)
        self._flush_renderer()  # written in place: deferred draws must see the old texels
        lv.data[y : y + h, x : x + w] = texels

    def _refuse_compressed(self: Any, level: TextureLevel, fn: str) -> bool:
        """copyTexSubImage2D / generateMipmap on a compressed level: INVALID_OPERATION (ES
        2.0.25 sections 3.7.3 and 3.7.11).  True when refused."""
        if level.internal_format not in C.FORMATS:
            return False
        self._error(E.INVALID_OPERATION, f"{fn}: the level is compressed")
        return True

    def _compressed_formats_enabled(self: Any) -> np.ndarray:
        """getParameter(COMPRESSED_TEXTURE_FORMATS): a Uint32Array of the enabled formats."""
        return np.array(C.enabled_formats(self._extension_enabled), dtype=np.uint32)


def _max_size(target: int) -> int:
    return limits.MAX_TEXTURE_SIZE if target == E.TEXTURE_2D else limits.MAX_CUBE_MAP_TEXTURE_SIZE
