"""Anisotropic texture filtering (EXT_texture_filter_anisotropic), vectorised over lanes.

The extension leaves the method to the implementation ("the formula is just an example");
browsers are our oracle, so this follows Chromium's (ANGLE on SwiftShader, SamplerCore's
``computeLod`` and ``sampleAniso``), with the footprint in level-0 texels
(u = s * width, v = t * height) from the lookup's derivatives:

    Px^2 = dudx^2 + dvdx^2,  Py^2 = dudy^2 + dvdy^2,  Pmax^2 = max(Px^2, Py^2)
    det = |dudx * dvdy - dudy * dvdx|            (the footprint's area)
    A = min(Pmax^2 / det, TEXTURE_MAX_ANISOTROPY_EXT)   (= Pmax / Pmin for orthogonal axes)
    lambda = log2(sqrt(Pmax^2 / A^2)) + bias     (SwiftShader's float-bits log2, sampler.py)
    N = round(A) taps at coord + d * ((i + 1/2) / N - 1/2), i = 0 .. N - 1, averaged,

d the coordinate derivative along the major axis (screen x when Px^2 >= Py^2).  Each tap is
bilinear at level of detail lambda with the texture's mipmap mode (SwiftShader filters every
tap linearly once anisotropy is on, whatever TEXTURE_MIN/MAG_FILTER say), so a footprint
that is not anisotropic (N = 1) is one bilinear lookup.  As in SwiftShader, only 2D textures
filter anisotropically (cube maps and explicit-LOD lookups filter as usual).  The compiled
sampler never serves a texture with TEXTURE_MAX_ANISOTROPY_EXT > 1
(``TextureSampler.compiled``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from pywebgl.pipeline.lod import log2_sqrt_swiftshader

if TYPE_CHECKING:
    from pywebgl.pipeline.sampler import TextureSampler

F32 = np.float32


def anisotropy_taps(
    sampler: TextureSampler, derivs: tuple[np.ndarray, ...], bias: np.ndarray | None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per lane: N (int32, 1..max), lambda (float32, bias included) and whether the major
    axis is screen x (bool)."""
    tx = sampler.texels
    sx, tx_, sy, ty = derivs
    dudx, dvdx = sx * tx.w0, tx_ * tx.h0
    dudy, dvdy = sy * tx.w0, ty * tx.h0
    px2 = dudx * dudx + dvdx * dvdx
    py2 = dudy * dudy + dvdy * dvdy
    major_x = px2 >= py2
    pmax2 = np.where(major_x, px2, py2)
    det = np.abs(dudx * dvdy - dudy * dvdx)
    with np.errstate(divide="ignore", invalid="ignore"):
        aniso = pmax2 / det  # det 0: inf (the limit); 0 / 0: NaN (one tap)
    limit = F32(min(sampler.max_anisotropy, 16.0))
    aniso = np.where(np.isnan(aniso), F32(1.0), np.fmin(np.fmax(aniso, F32(1.0)), limit))
    aniso = aniso.astype(F32)
    lam = log2_sqrt_swiftshader((pmax2 / (aniso * aniso)).astype(F32))
    if bias is not None:
        lam += np.asarray(bias, dtype=F32)
    count = np.rint(aniso).astype(np.int32)  # round half to even, as SwiftShader's RoundInt
    return np.maximum(count, 1), lam, major_x


def sample_anisotropic(
    sampler: TextureSampler,
    coords: np.ndarray,
    ddx: np.ndarray,
    ddy: np.ndarray,
    derivs: tuple[np.ndarray, ...],
    bias: np.ndarray | None,
) -> np.ndarray:
    """(n, 4) float32: the mean of each lane's N bilinear taps along its major axis (module
    docstring).  ``ddx`` / ``ddy`` are the per-lane derivatives of the 2D ``coords``."""
    n = coords.shape[0]
    count, lam, major_x = anisotropy_taps(sampler, derivs, bias)
    axis = np.where(major_x[:, None], ddx[:, :2], ddy[:, :2]).astype(F32)
    out = np.zeros((n, 4), dtype=F32)
    nf = count.astype(F32)
    for i in range(int(count.max()) if n else 0):
        lanes = np.flatnonzero(count > i)
        frac = (F32(i) + F32(0.5)) / nf[lanes] - F32(0.5)
        s = coords[lanes, 0] + axis[lanes, 0] * frac
        t = coords[lanes, 1] + axis[lanes, 1] * frac
        # lambda <= 0 reads level 0 (the clamps of _minify), always bilinear
        out[lanes] += sampler._minify(lam[lanes], None, s, t, None, True)
    out /= nf[:, None]
    return out
