"""The log2 of the level-of-detail computation (``sampler.py`` step 3): ES 2.0.25 equation
3.17 exactly, or SwiftShader's float-bits approximation (Chromium's WebGL, the default).
Shared by the isotropic sampler and anisotropic filtering (``anisotropic.py``)."""

from __future__ import annotations

import numpy as np

__all__ = ["log2_sqrt_exact", "log2_sqrt_swiftshader"]

F32 = np.float32


def log2_sqrt_exact(r2: np.ndarray) -> np.ndarray:
    """``log2(sqrt(r2))`` = ``log2(rho)``, ES 2.0.25 equation 3.17 evaluated exactly."""
    lam = np.log2(r2)
    lam *= F32(0.5)  # log2(sqrt(r)) == log2(r) / 2
    return lam


def log2_sqrt_swiftshader(r2: np.ndarray) -> np.ndarray:
    """``log2(sqrt(r2))`` the way SwiftShader (Chromium's WebGL) approximates it: the float32
    bit pattern of ``r2 * r2`` read as an int32, minus the bits of 1.0 (0x3F800000), times
    2^-25 -- a piecewise-linear log2 (exact at powers of two, linear within each octave) of
    ``rho^4``, divided by 4.  ``r2 == 0`` gives a very negative lambda (magnification), NaN
    stays NaN (treated as magnification), inf gives a large lambda (the last level)."""
    return _swiftshader_lambda(np.multiply(r2, r2, dtype=F32))


def _swiftshader_lambda(r4: np.ndarray) -> np.ndarray:
    """``log2_sqrt_swiftshader`` from ``r4 = float32(r2 * r2)``."""
    # int32 is enough: r4 is a square (+0..+inf, never -0) or NaN, so non-NaN bits are in
    # [0, 0x7F800000] and the difference cannot overflow; NaN lanes are overwritten below.
    bits = r4.view(np.int32) - np.int32(0x3F800000)
    lam = bits.astype(F32)
    lam *= F32(2.0**-25)
    if r4.size and np.isnan(r4.max()):  # max propagates NaN: one pass when there is none
        lam[np.isnan(r4)] = np.nan
    return lam
