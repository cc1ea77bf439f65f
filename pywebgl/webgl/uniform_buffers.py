"""Uniform blocks at draw time (ES 3.0.6 section 2.12.6.4, WebGL 2.0 sections 5.22-5.23):
each active block of the program in use reads the buffer bound with
``bindBufferBase/Range(UNIFORM_BUFFER, binding, ...)`` at the binding its
``uniformBlockBinding`` chose (0 by default), decoded per the std140 offsets into the
``uniforms`` the kernels read (``"Block.member"``, ``"Block[i].member"``).

A draw is INVALID_OPERATION (and draws nothing) when a block has no buffer at its binding,
when the buffer (or the bound range, clipped to the buffer) holds fewer bytes than
UNIFORM_BLOCK_DATA_SIZE, or when that buffer is also bound to a binding of the current
transform feedback object (WebGL 2.0 section 5.x: a buffer may not be read by a draw and be
a transform feedback target; active or not, as Chromium checks it and as
``transform_feedback.py`` does for vertex buffers).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl.glsl.interface import BASIC_TYPES
from pywebgl.webgl import enums as E


def decode_member(words: np.ndarray, m: Any) -> np.ndarray:
    """One member's value in the ``uniforms`` layout, (S, *shape), from the block's 32-bit
    words: element s at ``offset + s * array_stride``; matrices column by column
    ``matrix_stride`` apart, or row by row for ``row_major`` (std140 rules 5-8)."""
    _, shape, dtype = BASIC_TYPES[m.type_name]
    elems = (m.offset + np.arange(m.array_size) * m.array_stride) // 4  # (S,)
    if len(shape) == 2:  # (C, R): word of [c, r]
        c = np.arange(shape[0])[:, None]
        r = np.arange(shape[1])[None, :]
        step = m.matrix_stride // 4
        local = r * step + c if m.row_major else c * step + r
    else:
        local = np.arange(int(np.prod(shape)) if shape else 1).reshape(shape)
    raw = words[elems.reshape((-1,) + (1,) * len(shape)) + local]
    if m.type_name.startswith(("bool", "bvec")):
        return (raw != 0).astype(np.int32)  # any non-zero word is true
    return raw.view(np.dtype(dtype)).copy()


class UniformBufferDrawAPI:
    def _prepare_draw(self: Any, fn: str, count: int, state: tuple | None = None) -> tuple | None:
        prepared = super()._prepare_draw(fn, count, state)  # type: ignore[misc]
        if prepared is None or count == 0:
            return prepared
        link, values, target, textures = prepared
        blocks = getattr(link, "active_blocks", None)
        if not blocks:
            return prepared
        decoded = self._uniform_block_values(blocks, fn)
        if decoded is None:
            return None
        return link, {**values, **decoded}, target, textures

    def _uniform_block_values(self: Any, blocks: list, fn: str) -> dict | None:
        bindings = getattr(self._program.current, "_block_bindings", {})
        points = self._buffers2.uniform_bindings
        out: dict[str, np.ndarray] = {}
        for block in blocks:
            point = points[bindings.get(block.name, 0)]
            buf = point.buffer
            if buf is None:
                self._error(E.INVALID_OPERATION, f"{fn}: uniform block '{block.name}' has no "
                            "buffer bound at its binding")
                return None
            data = buf._data
            start = point.offset
            avail = max(data.size - start, 0)
            if point.size:
                avail = min(avail, point.size)
            if avail < block.data_size:
                self._error(E.INVALID_OPERATION, f"{fn}: the buffer of uniform block "
                            f"'{block.name}' holds {avail} bytes, fewer than its "
                            f"UNIFORM_BLOCK_DATA_SIZE {block.data_size}")
                return None
            if any(p.buffer is buf for p in self._transform_feedback._bindings):
                self._error(E.INVALID_OPERATION, f"{fn}: the buffer of uniform block "
                            f"'{block.name}' is bound for transform feedback")
                return None
            words = np.frombuffer(data[start:start + block.data_size].tobytes(), "<u4")
            for key, member in block.members:
                out[key] = decode_member(words, member)
        return out
