"""A texture's usable levels as one flat texel array: what both the NumPy filters
(``sampler``) and the compiled ones (``compiled_sampler``) fetch from.

``rgba8`` storage (``pywebgl.renderer.TEXTURE_STORAGE``) stays bytes: one uint32 per texel,
converted to float only for the fetched texels.  The other storages are converted once, when
the sampler is built, into one complex128 (16-byte) element per texel holding float32 RGBA,
already in the form filtering needs: sRGB decoded to linear (EXT_sRGB: the conversion happens
before filtering), depth spread to (d, d, d, 1) (WEBGL_depth_texture / OES_depth_texture: a
luminance value), float values as stored.  ``take`` on either array fetches whole texels.
"""

from __future__ import annotations

import numpy as np

from pywebgl.renderer import TextureSnapshot

__all__ = ["SRGB_TO_LINEAR", "Texels", "texel_floats"]


def _srgb_table() -> np.ndarray:
    """sRGB byte -> linear float32 (EXT_sRGB equation 3.24 / sRGB IEC 61966-2-1)."""
    c = np.arange(256, dtype=np.float64) / 255.0
    lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    return lin.astype(np.float32)


SRGB_TO_LINEAR: np.ndarray = _srgb_table()


def texel_floats(img: np.ndarray, storage: str) -> np.ndarray:
    """One level image of ``storage`` -> float32 (h, w, 4) RGBA as the filters read it."""
    if storage == "depth":
        d = np.asarray(img, dtype=np.float32)
        out = np.empty(d.shape[:2] + (4,), dtype=np.float32)
        out[..., 0] = d
        out[..., 1] = d
        out[..., 2] = d
        out[..., 3] = 1.0
        return out
    if storage == "srgb8":
        b = np.asarray(img, dtype=np.uint8)
        out = SRGB_TO_LINEAR[b]
        out[..., 3] = b[..., 3] * np.float32(1.0 / 255.0)  # alpha is linear
        return out
    return np.ascontiguousarray(img, dtype=np.float32)


class Texels:
    """Every usable level (all faces of a level consecutive) in one flat array -- uint32
    (RGBA8 bytes) for ``rgba8`` storage, complex128 (float32 RGBA) otherwise (``is_float``) --
    with per-level width, height and first-texel offset, so that lanes at different levels
    are fetched in one vectorised pass."""

    def __init__(self, snapshot: TextureSnapshot, faces: int, levels: int) -> None:
        storage = getattr(snapshot, "storage", "rgba8")
        self.is_float = storage != "rgba8"
        flats: list[np.ndarray] = []
        w, h, off = [], [], []
        total = 0
        for level in range(levels):
            img0 = snapshot.levels[0][level]
            h.append(int(img0.shape[0]))
            w.append(int(img0.shape[1]))
            off.append(total)
            for f in range(faces):
                img = snapshot.levels[f][level]
                if self.is_float:
                    flat = texel_floats(img, storage).reshape(-1).view(np.uint8)
                    flat = np.ascontiguousarray(flat)
                else:
                    flat = np.ascontiguousarray(img, dtype=np.uint8).reshape(-1)
                flats.append(flat)
                total += flat.size // (16 if self.is_float else 4)
        flat = flats[0] if len(flats) == 1 else np.concatenate(flats)
        self.texels = flat.view(np.complex128 if self.is_float else np.uint32)
        self.w = np.array(w, dtype=np.int32)
        self.h = np.array(h, dtype=np.int32)
        self.offset = np.array(off, dtype=np.int32)
        self.w0, self.h0 = np.float32(w[0]), np.float32(h[0])  # level 0 size (lambda)
        self.pot_w = all(x & (x - 1) == 0 for x in w)
        self.pot_h = all(x & (x - 1) == 0 for x in h)
