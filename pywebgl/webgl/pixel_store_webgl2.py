"""Client memory layout of a WebGL 2 upload or read (ES 3.0.6 sections 3.7.1-3.7.2 and
4.3.1, table 3.1): UNPACK_ROW_LENGTH, UNPACK_IMAGE_HEIGHT, UNPACK_SKIP_PIXELS / _ROWS /
_IMAGES and UNPACK_ALIGNMENT (PACK_* for readPixels) place each row and image of a
width x height x depth block in a byte array; ``gather`` reads the block out tightly packed,
``scatter`` writes one back."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Layout:
    first: int  # byte offset of the first texel used
    row_stride: int
    image_stride: int
    row_bytes: int  # bytes of one row of the block
    rows: int
    images: int

    @property
    def required(self) -> int:
        """Bytes the client array must hold (the last row needs no padding)."""
        if not self.rows or not self.images or not self.row_bytes:
            return 0
        return (self.first + (self.images - 1) * self.image_stride
                + (self.rows - 1) * self.row_stride + self.row_bytes)


def layout(width: int, height: int, depth: int, bpp: int, *, alignment: int, element: int = 1,
           row_length: int = 0, image_height: int = 0, skip_pixels: int = 0,
           skip_rows: int = 0, skip_images: int = 0) -> Layout:
    """``bpp`` bytes a pixel, ``element`` bytes a component (ES 3.0.6 equation 3.2: rows
    are padded to ``alignment`` unless a component is at least that large)."""
    length = row_length or width
    row_stride = length * bpp
    if element < alignment:
        row_stride = -(-row_stride // alignment) * alignment
    image_stride = (image_height or height) * row_stride
    first = skip_images * image_stride + skip_rows * row_stride + skip_pixels * bpp
    return Layout(first, row_stride, image_stride, width * bpp, height, depth)


def gather(raw: np.ndarray, lay: Layout) -> np.ndarray:
    """The block's bytes, tightly packed: uint8 (images, rows, row_bytes)."""
    out = np.zeros((lay.images, lay.rows, lay.row_bytes), np.uint8)
    if not out.size:
        return out
    starts = (lay.first + np.arange(lay.images)[:, None] * lay.image_stride
              + np.arange(lay.rows)[None, :] * lay.row_stride)
    index = starts[..., None] + np.arange(lay.row_bytes)[None, None, :]
    return raw[index]


def scatter(dest: np.ndarray, block: np.ndarray, lay: Layout) -> None:
    """Write tightly packed (images, rows, row_bytes) bytes into ``dest`` at the layout."""
    if not block.size:
        return
    starts = (lay.first + np.arange(lay.images)[:, None] * lay.image_stride
              + np.arange(lay.rows)[None, :] * lay.row_stride)
    index = starts[..., None] + np.arange(lay.row_bytes)[None, None, :]
    dest[index] = block
