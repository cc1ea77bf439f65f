"""``unpackColorSpace`` (WebGL 1.0 section 5.14.8, "unpackColorSpace"): a TexImageSource's
pixels, in sRGB, converted to the context's unpack colour space as they are uploaded.

Display P3 shares sRGB's transfer function and white point (D65); only the primaries differ,
so the conversion is: decode the sRGB curve, multiply by the linear sRGB -> Display P3
matrix (both from their primaries through CIE XYZ), encode the curve again, round.  Named
colours then land where the conformance suite's ``namedColorInColorSpace`` puts them
(sRGB red (255, 0, 0) -> P3 (234, 51, 35)).
"""

from __future__ import annotations

import numpy as np

COLOR_SPACES = ("srgb", "display-p3")


def _rgb_to_xyz(primaries: list[tuple[float, float]], white: tuple[float, float]) -> np.ndarray:
    # the columns are the primaries' XYZ, scaled so that (1, 1, 1) is the white point
    xyz = np.array([[x / y, 1.0, (1 - x - y) / y] for x, y in primaries]).T
    wx, wy = white
    scale = np.linalg.solve(xyz, np.array([wx / wy, 1.0, (1 - wx - wy) / wy]))
    return xyz * scale


_D65 = (0.3127, 0.3290)
_SRGB = _rgb_to_xyz([(0.64, 0.33), (0.30, 0.60), (0.15, 0.06)], _D65)
_P3 = _rgb_to_xyz([(0.680, 0.320), (0.265, 0.690), (0.150, 0.060)], _D65)
SRGB_TO_P3 = np.linalg.solve(_P3, _SRGB)

_levels = np.arange(256) / 255.0
_DECODE = np.where(_levels <= 0.04045, _levels / 12.92, ((_levels + 0.055) / 1.055) ** 2.4)


def _encode(linear: np.ndarray) -> np.ndarray:
    linear = np.clip(linear, 0.0, 1.0)
    curve = np.where(linear <= 0.0031308, linear * 12.92, 1.055 * linear ** (1 / 2.4) - 0.055)
    return np.rint(curve * 255.0).astype(np.uint8)


def convert_from_srgb(rgba: np.ndarray, color_space: str) -> np.ndarray:
    """``(h, w, 4)`` uint8 sRGB pixels in ``color_space`` (alpha unchanged); ``srgb`` or an
    unknown name gives them back as they are."""
    if color_space != "display-p3":
        return rgba
    out = np.array(rgba, dtype=np.uint8, copy=True)
    linear = _DECODE[out[..., :3]]
    out[..., :3] = _encode(linear @ SRGB_TO_P3.T)
    return out
