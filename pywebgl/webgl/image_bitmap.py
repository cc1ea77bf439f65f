"""ImageBitmap sources: pixels already oriented and (un)premultiplied when the bitmap was made.

WebGL 1.0 section 5.14.8 (texImage2D, texSubImage2D): for an ImageBitmap source the
UNPACK_FLIP_Y_WEBGL, UNPACK_PREMULTIPLY_ALPHA_WEBGL and UNPACK_COLORSPACE_CONVERSION_WEBGL
pixel-store parameters are ignored; the bitmap's own imageOrientation / premultiplyAlpha
options (HTML createImageBitmap) decided both. An upload from one therefore runs with those
three parameters at their defaults and the caller's pixel store left as it was.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any, TypeVar

import numpy as np

from pywebgl.webgl import enums as E


class ImageBitmap:
    """RGBA8 pixels, row 0 the top row, stored exactly as they are to reach the texture."""

    def __init__(self, rgba: np.ndarray) -> None:
        arr = np.ascontiguousarray(rgba, dtype=np.uint8)
        if arr.ndim != 3 or arr.shape[2] != 4:
            raise TypeError("ImageBitmap pixels must be an (h, w, 4) uint8 array")
        self._rgba = arr

    @property
    def width(self) -> int:
        return int(self._rgba.shape[1])

    @property
    def height(self) -> int:
        return int(self._rgba.shape[0])

    def to_array(self) -> np.ndarray:
        return self._rgba


@contextmanager
def unpack_as_given(ctx: Any) -> Iterator[None]:
    """The context's pixel store with flip, premultiply and colour conversion off, meanwhile."""
    saved = ctx._pixel_store
    ctx._pixel_store = dataclasses.replace(
        saved, unpack_flip_y=False, unpack_premultiply_alpha=False,
        unpack_colorspace_conversion=E.NONE,
    )
    try:
        yield
    finally:
        ctx._pixel_store = saved


F = TypeVar("F", bound=Callable[..., Any])


def bitmap_sources_as_given(method: F) -> F:
    """Wrap a tex(Sub)Image upload whose last argument may be an ImageBitmap."""

    @functools.wraps(method)
    def upload(self: Any, *args: Any) -> Any:
        if args and isinstance(args[-1], ImageBitmap):
            with unpack_as_given(self):
                return method(self, *args)
        return method(self, *args)

    return upload  # type: ignore[return-value]
