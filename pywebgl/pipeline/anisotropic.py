"""Anisotropic texture filtering (EXT_texture_filter_anisotropic, section 3.8.x of its spec),
vectorised over lanes: the footprint's extent along screen x and y,

    Px = sqrt(dudx^2 + dvdx^2),  Py = sqrt(dudy^2 + dvdy^2)   (u, v in level-0 texels)
    N = min(ceil(Pmax / Pmin), TEXTURE_MAX_ANISOTROPY_EXT),  lambda' = log2(Pmax / N)

and the result is the mean of N ordinary (isotropic) lookups at level of detail lambda'
(plus the shader's bias), spaced along the major axis at ``coord + d * (i / (N + 1) - 1/2)``
for i = 1..N, with d the coordinate derivative along the axis of Pmax.  The extension lets
implementations choose N and the taps freely ("the formula is just an example"); this is the
example it gives.  Cube maps take the same taps in direction space (d the direction's
derivative), the extents from the face coordinates.  The compiled sampler never serves a
texture with TEXTURE_MAX_ANISOTROPY_EXT > 1 (``TextureSampler.compiled``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from pywebgl.pipeline.sampler import TextureSampler

F32 = np.float32


def anisotropy_taps(
    sampler: TextureSampler, derivs: tuple[np.ndarray, ...], bias: np.ndarray | None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per lane: N (int32, 1..max), lambda' (float32, bias included) and whether the major
    axis is screen x (bool)."""
    tx = sampler.texels
    sx, tx_, sy, ty = derivs
    px = np.sqrt(np.square(sx * tx.w0) + np.square(tx_ * tx.h0))
    py = np.sqrt(np.square(sy * tx.w0) + np.square(ty * tx.h0))
    major_x = px >= py
    pmax = np.where(major_x, px, py)
    pmin = np.where(major_x, py, px)
    limit = F32(sampler.max_anisotropy)
    ratio = np.ceil(pmax / pmin)  # x / 0 -> inf (limit), 0 / 0 -> NaN (one tap)
    count = np.where(np.isnan(ratio), F32(1.0), np.fmin(np.fmax(ratio, F32(1.0)), limit))
    count = np.floor(count).astype(np.int32)
    lam = np.log2(pmax / count.astype(F32)).astype(F32)
    if bias is not None:
        lam += np.asarray(bias, dtype=F32)
    return count, lam, major_x


def sample_anisotropic(
    sampler: TextureSampler,
    coords: np.ndarray,
    ddx: np.ndarray,
    ddy: np.ndarray,
    derivs: tuple[np.ndarray, ...],
    bias: np.ndarray | None,
) -> np.ndarray:
    """(n, 4) float32: the mean of each lane's N taps along its major axis (module docstring).
    ``ddx`` / ``ddy`` are the per-lane derivatives of ``coords``; ``derivs`` those of the
    (face) coordinates the extents are measured in."""
    n = coords.shape[0]
    count, lam, major_x = anisotropy_taps(sampler, derivs, bias)
    axis = np.where(major_x[:, None], ddx, ddy).astype(F32)
    out = np.zeros((n, 4), dtype=F32)
    nf = count.astype(F32)
    for i in range(1, int(count.max()) + 1):
        lanes = np.flatnonzero(count >= i)
        frac = F32(i) / (nf[lanes] + F32(1.0)) - F32(0.5)
        tap = coords[lanes] + axis[lanes] * frac[:, None]
        out[lanes] += sampler._sample(tap, lanes.size, lam[lanes], None, None, None)
    out /= nf[:, None]
    return out
