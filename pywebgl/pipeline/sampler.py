"""Texture sampling: the ``Sampler`` protocol of ``pywebgl.glsl.interface`` over a
``TextureSnapshot`` (OpenGL ES 2.0.25 sections 3.7.6-3.7.9), vectorised over lanes.

Steps of ``TextureSampler.sample`` (one NumPy pass per step, never a loop over lanes):

1. Incomplete texture (``snapshot.complete`` False, WebGL NPOT rules folded in) -> (0, 0, 0, 1).
2. Cube maps: pick the face by the major axis of the direction and compute
   ``s = (sc / |ma| + 1) / 2``, ``t = (tc / |ma| + 1) / 2`` per table 3.21 (ties prefer X over Y
   over Z); the texture's wrap modes are not used for cube maps.  NEAREST reads the face with
   CLAMP_TO_EDGE.  LINEAR is seamless, as in SwiftShader (Chromium's WebGL; Vulkan "cube map
   edge handling"): the 2x2 footprint is not clamped, a tap beyond a face edge reads the
   adjacent face's texel that continues the row (exact integer geometry, ``_cube_seam``), a tap
   beyond a corner the mean of the three texels meeting there, rounded to 8 bits.  ES 2.0.25
   3.7.5 then filters the selected face as a 2D image, which read literally clamps at its
   edges (``SEAMLESS_CUBE = False``); browsers are our oracle, so seamless is the default.
   Differential scene tex_cube: identical to Chromium but for +-1 on ~1% of the LINEAR half
   (face interiors too: face-coordinate precision).
3. Level of detail (3.7.7), only when it can change the result (mipmapped min filter, or min
   filter != mag filter): ``lambda = lod`` (explicit, or 0 for vertex shaders) or
   ``log2(rho)`` with ``rho^2 = max(ux^2 + vx^2, uy^2 + vy^2)`` from the screen-space
   derivatives (u = s * width, v = t * height of level 0), plus the shader ``bias``.
   The derivatives are whatever the caller passes; the GLSL runtime passes coarse ones, one
   value per 2x2 quad (lane 1 - lane 0, lane 2 - lane 0, lane 0 the quad's bottom-left pixel),
   as SwiftShader does -- through ``sample_quads``, one row per quad, so that rho and lambda
   are evaluated once per quad (the same values as per lane).  ``log2(rho)`` follows
   SwiftShader's approximation, not equation 3.17 literally, because real browsers
   (Chromium = ANGLE on SwiftShader) are our oracle:
   ``lambda = (bits(float32(rho^2 * rho^2)) - 0x3F800000) * 2^-25``, the float32 bit pattern
   read as an integer being a piecewise-linear log2 (exact at powers of two), here of rho^4,
   divided by 4 (``log2_sqrt_swiftshader``).  ES 2.0.25 3.7.7 calls equations 3.17 / 3.18 the
   ideal and lets an implementation approximate rho by a continuous, monotonic f bounded by
   the per-axis derivatives; this lambda is ``log2(f)`` with rho * 2^-0.0215 <= f <= rho (the
   chord lies below log2), which can dip up to 1.5% under 3.7.7's lower bound when one
   derivative dominates -- a deviation we accept to match the browsers.  Set
   ``LOD_MODEL = "spec"`` for the exact ``log2`` (``log2_sqrt_exact``).  This reproduces
   Chromium on the differential scenes ``tex_lod_ramp`` (exactly) and ``tex_mip_*``.
   For cube maps the derivatives of the face coordinates come from the quotient rule applied to
   the lane's own face (``ds = (dsc - s' * d|ma|) / (2 |ma|)``, s' = sc/|ma|); a quad whose lanes
   straddle two faces therefore uses each lane's face -- an approximation the spec permits
   (3.7.7 lets implementations approximate rho).
4. Magnification when ``lambda <= c``; NaN lambda counts as magnification.  ES 2.0.25 3.7.9
   sets c = 0.5 for mag LINEAR with min NEAREST_MIPMAP_NEAREST / NEAREST_MIPMAP_LINEAR, else 0;
   SwiftShader (Vulkan semantics: magnified iff lambda <= 0) uses c = 0 always, and so do we
   unless ``LOD_MODEL == "spec"``.  With c = 0, lanes with 0 < lambda <= 0.5 minify (level 0
   read with the min filter) instead of magnifying.  Minification
   with a mipmap filter: ``*_MIPMAP_NEAREST`` uses level ``d = ceil(lambda + 1/2) - 1`` (0 for
   lambda <= 1/2) clamped to the last level q; ``*_MIPMAP_LINEAR`` blends levels
   ``floor(lambda)`` and ``floor(lambda) + 1`` with weight ``frac(lambda)`` (both q when
   lambda >= q) (3.7.8).
5. Per level: wrap (3.7.6; REPEAT keeps ``frac(s)``, CLAMP_TO_EDGE clamps to
   ``[1/2N, 1 - 1/2N]``, MIRRORED_REPEAT mirrors then clamps like CLAMP_TO_EDGE), then NEAREST
   ``i = floor(u)`` or LINEAR with ``i0 = floor(u - 1/2)``, ``i1 = i0 + 1``,
   ``alpha = frac(u - 1/2)`` (texel centres at +0.5; REPEAT takes ``i mod w``), weights
   ``(1-a)(1-b), a(1-b), (1-a)b, ab``.
6. Texel fetch: all levels (and faces) of the texture form one flat ``uint32`` array (a
   zero-copy view for a single-level 2D texture), so lanes at different levels are fetched in
   the same pass: one ``np.take`` per filter tap, converted to float32 / 255 only for the
   fetched texels.  Lanes are split into at most two groups (magnified / minified) and only
   when the two filters differ; ``*_MIPMAP_LINEAR`` runs a second pass for the upper level.
   With ``compiled`` (Numba, ``compiled_sampler.py``), steps 5-6 of 2D textures and the
   ``*_MIPMAP_LINEAR`` blend run as one loop over the lanes instead, with bit-identical
   results (the NumPy code here stays the definition); cube maps always take NumPy.

NaN or infinite coordinates never raise: the clamps use ``fmin``/``fmax``, which map NaN to the
bound, so such lanes read an edge texel.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

from pywebgl.pipeline import compiled as compiled_kernels
from pywebgl.pipeline.anisotropic import sample_anisotropic
from pywebgl.pipeline.gl import (  # the pipeline's enum table (it never imports the API layer)
    CLAMP_TO_EDGE,
    LINEAR,
    LINEAR_MIPMAP_LINEAR,
    LINEAR_MIPMAP_NEAREST,
    MIRROR_CLAMP_TO_EDGE_EXT,
    MIRRORED_REPEAT,
    NEAREST_MIPMAP_LINEAR,
    NEAREST_MIPMAP_NEAREST,
    REPEAT,
    TEXTURE_CUBE_MAP,
)
from pywebgl.pipeline.lod import _swiftshader_lambda, log2_sqrt_exact, log2_sqrt_swiftshader
from pywebgl.pipeline.texels import Texels
from pywebgl.renderer import TextureSnapshot

if TYPE_CHECKING:
    from pywebgl.pipeline.compiled_sampler import Filter2D

__all__ = [
    "LOD_MODEL",
    "BlackSampler",
    "TextureSampler",
    "log2_sqrt_exact",
    "log2_sqrt_swiftshader",
    "make_samplers",
]


_MIPMAP_FILTERS = (
    NEAREST_MIPMAP_NEAREST,
    LINEAR_MIPMAP_NEAREST,
    NEAREST_MIPMAP_LINEAR,
    LINEAR_MIPMAP_LINEAR,
)

F32 = np.float32

# Level-of-detail model (see the module docstring, step 3-4): "swiftshader" (default) follows
# Chromium's WebGL -- piecewise-linear log2 and the magnification switch at c = 0 always --,
# "spec" evaluates ES 2.0.25 equation 3.17 exactly and uses c = 0.5 where 3.7.9 asks for it.
# Read when a sampler is built / samples, so tests may set it around a draw.
LOD_MODEL: str = "swiftshader"
_INV255 = F32(1.0 / 255.0)


def _black(n: int) -> np.ndarray:
    out = np.zeros((n, 4), dtype=F32)
    out[:, 3] = 1.0
    return out


class BlackSampler:
    """Samples (0, 0, 0, 1) everywhere: unbound units and incomplete textures."""

    def sample(
        self,
        coords: np.ndarray,
        *,
        lod: np.ndarray | None = None,
        ddx: np.ndarray | None = None,
        ddy: np.ndarray | None = None,
        bias: np.ndarray | None = None,
    ) -> np.ndarray:
        return _black(int(np.shape(coords)[0]) if np.ndim(coords) else 1)


def _valid_levels(snapshot: TextureSnapshot, faces: int) -> int:
    """Number of usable levels (0 if the image data cannot be sampled at all)."""
    if len(snapshot.levels) != faces:
        return 0
    count = min(len(f) for f in snapshot.levels)
    usable = 0
    for level in range(count):
        shapes = {np.shape(snapshot.levels[f][level]) for f in range(faces)}
        if len(shapes) != 1:
            break
        shape = shapes.pop()
        depth = len(shape) == 2  # "depth" storage: (h, w)
        if not (depth or (len(shape) == 3 and shape[2] == 4)) or shape[0] < 1 or shape[1] < 1:
            break
        usable += 1
    return usable


class TextureSampler:
    """``Sampler`` over one texture unit binding (see the module docstring for the rules).

    ``compiled``: filter 2D textures with the Numba kernels of ``compiled_sampler.py``
    (bit-identical; None: when ``pywebgl.pipeline.compiled.available()``, False: NumPy)."""

    def __init__(self, snapshot: TextureSnapshot, compiled: bool | None = None) -> None:
        self.snapshot = snapshot
        self.cube = snapshot.target == TEXTURE_CUBE_MAP
        self.faces = 6 if self.cube else 1
        self.min_filter = snapshot.min_filter
        self.mag_filter = snapshot.mag_filter
        self.mipmapped = snapshot.min_filter in _MIPMAP_FILTERS
        if self.cube:
            self.wrap_s = self.wrap_t = CLAMP_TO_EDGE
        else:
            self.wrap_s, self.wrap_t = snapshot.wrap_s, snapshot.wrap_t
        usable = _valid_levels(snapshot, self.faces) if snapshot.complete else 0
        self.complete = usable > 0
        self.num_levels = (usable if self.mipmapped else 1) if self.complete else 0
        # EXT_texture_filter_anisotropic (anisotropic.py): > 1 takes up to that many taps
        self.max_anisotropy = float(getattr(snapshot, "max_anisotropy", 1.0))
        self.anisotropic = self.max_anisotropy > 1.0
        # Whether lambda can change the result at all (else: level 0 with the common filter).
        self.needs_lambda = (
            self.mipmapped or self.min_filter != self.mag_filter or self.anisotropic
        )
        self.c = (
            0.5
            if LOD_MODEL == "spec"
            and self.mag_filter == LINEAR
            and self.min_filter in (NEAREST_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR)
            else 0.0
        )
        self.min_linear = self.min_filter in (LINEAR, LINEAR_MIPMAP_NEAREST, LINEAR_MIPMAP_LINEAR)
        self.mag_linear = self.mag_filter == LINEAR
        self._tex: Texels | None = None  # built on first use (a draw may never sample it)
        if compiled is None:
            compiled = compiled_kernels.available()
        elif compiled and not self.cube:  # asked for explicitly: ImportError without Numba
            from pywebgl.pipeline.compiled_sampler import build

            build()
        # the compiled filter covers 2D RGBA8 textures with the core wrap modes and isotropic
        # filtering; everything else (cube maps, float / sRGB / depth storage, anisotropy,
        # MIRROR_CLAMP_TO_EDGE_EXT) is filtered here in NumPy.  Built on first use.
        self.compiled = (
            bool(compiled)
            and not self.cube
            and getattr(snapshot, "storage", "rgba8") == "rgba8"
            and not self.anisotropic
            and MIRROR_CLAMP_TO_EDGE_EXT not in (self.wrap_s, self.wrap_t)
        )
        self._fast: Filter2D | None = None

    @property
    def fast(self) -> Filter2D:
        """The ``compiled_sampler.Filter2D`` of this texture (``compiled`` 2D samplers)."""
        if self._fast is None:
            from pywebgl.pipeline.compiled_sampler import Filter2D

            self._fast = Filter2D(self.texels, self.wrap_s, self.wrap_t)
        return self._fast

    @property
    def texels(self) -> Texels:
        if self._tex is None:
            self._tex = Texels(self.snapshot, self.faces, self.num_levels)
        return self._tex

    # --- protocol ---------------------------------------------------------------------

    def sample(
        self,
        coords: np.ndarray,
        *,
        lod: np.ndarray | None = None,
        ddx: np.ndarray | None = None,
        ddy: np.ndarray | None = None,
        bias: np.ndarray | None = None,
    ) -> np.ndarray:
        coords = np.asarray(coords, dtype=F32)
        n = int(coords.shape[0]) if coords.ndim else 1
        if not self.complete or n == 0:
            return _black(n)
        coords = coords.reshape(n, -1)
        with np.errstate(all="ignore"):
            return self._sample(coords, n, lod, ddx, ddy, bias)

    def sample_quads(
        self,
        coords: np.ndarray,
        ddx: np.ndarray,
        ddy: np.ndarray,
        *,
        bias: np.ndarray | None = None,
    ) -> np.ndarray:
        """``sample`` with coarse derivatives given once per 2x2 quad: row q of ``ddx`` /
        ``ddy`` (shape (n/4, N)) is the derivative of lanes 4q..4q+3.  The same results as
        ``sample`` with each row repeated for its four lanes (the lanes' float32 operations
        would be identical), with the level of detail evaluated once per quad.  Cube maps
        take the per-lane path: their face derivatives depend on each lane's face."""
        coords = np.asarray(coords, dtype=F32)
        n = int(coords.shape[0]) if coords.ndim else 1
        if not self.complete or n == 0:
            return _black(n)
        if not self.needs_lambda:  # the derivatives cannot matter
            return self.sample(coords, bias=bias)
        ddx = np.asarray(ddx, dtype=F32)
        ddy = np.asarray(ddy, dtype=F32)
        if self.cube or self.anisotropic or ddx.shape[0] * 4 != n or ddy.shape[0] * 4 != n:
            return self.sample(coords, ddx=ddx.repeat(4, axis=0), ddy=ddy.repeat(4, axis=0),
                               bias=bias)  # fmt: skip
        coords = coords.reshape(n, -1)
        with np.errstate(all="ignore"):
            return self._sample(coords, n, None, ddx, ddy, bias, quad=True)

    # --- implementation ---------------------------------------------------------------

    def _sample(
        self,
        coords: np.ndarray,
        n: int,
        lod: np.ndarray | None,
        ddx: np.ndarray | None,
        ddy: np.ndarray | None,
        bias: np.ndarray | None,
        quad: bool = False,
    ) -> np.ndarray:
        """``quad``: ddx / ddy hold one row per 2x2 quad (``sample_quads``, 2D only)."""
        want_derivs = self.needs_lambda and lod is None and ddx is not None and ddy is not None
        if want_derivs:
            rows = n // 4 if quad else n
            ddx = np.asarray(ddx, dtype=F32).reshape(rows, -1)
            ddy = np.asarray(ddy, dtype=F32).reshape(rows, -1)
        derivs = None
        if self.cube:
            face, s, t, derivs = _cube_face(coords, ddx if want_derivs else None, ddy)
        else:
            face = None
            s, t = coords[:, 0], coords[:, 1]
            if want_derivs:
                derivs = (ddx[:, 0], ddx[:, 1], ddy[:, 0], ddy[:, 1])
        if self.anisotropic and derivs is not None and not quad and not self.cube:
            return sample_anisotropic(self, coords, ddx, ddy, derivs, bias)

        if not self.needs_lambda:
            return self._filter(0, self.mag_linear, s, t, face)

        if (
            lod is None
            and bias is None
            and derivs is not None
            and self.c == 0.0
            and LOD_MODEL != "spec"
        ):
            # SwiftShader's lambda is positive iff the bits of float32 rho^4 exceed those of
            # 1.0, i.e. iff rho^4 > 1 (NaN false either way): test that first, and compute
            # lambda only when some lane minifies.
            r4 = self._rho2(derivs)
            np.multiply(r4, r4, out=r4)
            minify = r4 > F32(1.0)
            if not minify.any():
                return self._filter(0, self.mag_linear, s, t, face)
            lam = _swiftshader_lambda(r4)
            if quad and (self.min_linear == self.mag_linear or minify.all()):
                # one filter for all lanes: the level is selected per quad, and spread to
                # the lanes only where it varies (the same element-wise operations)
                return self._minify(lam, minify, s, t, face, self.min_linear, quads=True)
            if quad:
                lam, minify = _spread_quads(lam), _spread_quads(minify)
        elif quad:  # lambda per quad, then per lane: the bias is the lane's own
            lam = _spread_quads(self._lambda(n // 4, None, derivs, None))
            if bias is not None:
                lam += np.asarray(bias, dtype=F32)
            minify = lam > self.c
        else:
            lam = self._lambda(n, lod, derivs, bias)
            minify = lam > self.c  # NaN -> magnification
        if self.min_linear == self.mag_linear or not minify.any() or minify.all():
            return self._minify(lam, minify, s, t, face, self.min_linear)
        # Different filters for magnified and minified lanes: two groups.
        out = np.empty((n, 4), dtype=F32)
        mag_idx = np.flatnonzero(~minify)
        min_idx = np.flatnonzero(minify)
        out[mag_idx] = self._filter(0, self.mag_linear, s[mag_idx], t[mag_idx], _sub(face, mag_idx))
        out[min_idx] = self._minify(
            lam[min_idx], None, s[min_idx], t[min_idx], _sub(face, min_idx), self.min_linear
        )
        return out

    def _minify(
        self,
        lam: np.ndarray,
        minify: np.ndarray | None,
        s: np.ndarray,
        t: np.ndarray,
        face: np.ndarray | None,
        linear: bool,
        quads: bool = False,
    ) -> np.ndarray:
        """Lanes that all use one filter; ``minify`` None means every lane minifies, else
        magnified lanes (False) read level 0 (3.7.8 level selection for the others).
        ``quads``: ``lam`` and ``minify`` hold one value per 2x2 quad (lanes 4q..4q+3)."""
        if minify is not None and not minify.any():
            return self._filter(0, self.mag_linear, s, t, face)
        if not self.mipmapped:
            return self._filter(0, linear, s, t, face)
        lanes = _spread_quads if quads else _same
        q = self.num_levels - 1
        if self.min_filter in (NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST):
            d = np.ceil(lam + F32(0.5))
            d -= F32(1.0)
            np.fmax(d, F32(0.0), out=d)
            np.fmin(d, F32(q), out=d)
            level = d.astype(np.int32)
            if minify is not None:
                level[~minify] = 0
            if self.compiled and face is None:  # per-quad levels as they are
                return self.fast.filter(_uniform_level(level), linear, s, t, 2 if quads else 0)
            return self._filter(_uniform_level(level, lanes), linear, s, t, face)
        lc = np.fmax(lam, F32(0.0))
        np.fmin(lc, F32(q), out=lc)
        d1 = np.floor(lc)
        frac = lc - d1
        level_a = d1.astype(np.int32)
        if minify is not None:
            level_a[~minify] = 0
            frac[~minify] = 0
        level_b = np.minimum(level_a + 1, q)
        if self.compiled and face is None:  # both levels and the blend in one pass
            return self.fast.blend(level_a, level_b, frac, linear, s, t, 2 if quads else 0)
        out = self._filter(_uniform_level(level_a, lanes), linear, s, t, face)
        blend = frac > 0
        if not blend.any():
            return out
        if blend.all():
            other = self._filter(_uniform_level(level_b, lanes), linear, s, t, face)
        else:
            idx = np.flatnonzero(lanes(blend))
            other = np.zeros_like(out)
            other[idx] = self._filter(lanes(level_b)[idx], linear, s[idx], t[idx], _sub(face, idx))
        # out = out * (1 - frac) + other * frac, as out + (other - out) * frac
        other -= out
        flat = other.reshape(-1)
        flat *= _per_channel(lanes(frac))  # flat 1-D (see _filter)
        out += other
        return out

    def _rho2(self, derivs: tuple[np.ndarray, ...]) -> np.ndarray:
        """rho^2 = max(ux^2 + vx^2, uy^2 + vy^2), evaluated in place (float32)."""
        tx = self.texels
        w, h = tx.w0, tx.h0
        sx, tx, sy, ty = derivs
        rx = np.multiply(sx, w)
        rx *= rx
        vx = np.multiply(tx, h)
        vx *= vx
        rx += vx
        ry = np.multiply(sy, w)
        ry *= ry
        np.multiply(ty, h, out=vx)
        vx *= vx
        ry += vx
        np.fmax(rx, ry, out=rx)
        return rx

    def _lambda(
        self,
        n: int,
        lod: np.ndarray | None,
        derivs: tuple[np.ndarray, ...] | None,
        bias: np.ndarray | None,
    ) -> np.ndarray:
        if lod is not None:
            lam = np.array(np.broadcast_to(np.asarray(lod, dtype=F32), (n,)), dtype=F32)
        elif derivs is not None:
            rx = self._rho2(derivs)
            lam = log2_sqrt_exact(rx) if LOD_MODEL == "spec" else log2_sqrt_swiftshader(rx)
        else:
            lam = np.zeros(n, dtype=F32)
        if bias is not None:
            lam += np.asarray(bias, dtype=F32)
        return lam

    def _filter(
        self,
        level: int | np.ndarray,
        linear: bool,
        s: np.ndarray,
        t: np.ndarray,
        face: np.ndarray | None,
    ) -> np.ndarray:
        """Filter lanes at one level each (an int for all lanes, or an int32 array per lane):
        (m, 4) float32 RGBA in [0, 1]."""
        if self.compiled and face is None:
            return self.fast.filter(level, linear, s, t)
        tx = self.texels
        if linear and face is not None and SEAMLESS_CUBE:
            return self._filter_cube_linear(level, s, t, face)
        if isinstance(level, np.ndarray):
            w = tx.w.take(level)  # take: far cheaper than fancy indexing on int32 levels
            h = tx.h.take(level)
            base = tx.offset.take(level)
            wf, hf = w.astype(F32), h.astype(F32)
            if face is not None:
                base = base + face * (w * h)
        else:
            w, h = int(tx.w[level]), int(tx.h[level])
            wf, hf = F32(w), F32(h)
            off = int(tx.offset[level])
            base = None if face is None else face * (w * h) + off
            if base is None and off:
                base = off
        s = _wrap_coord(s, self.wrap_s, wf)
        t = _wrap_coord(t, self.wrap_t, hf)
        tex = tx.texels
        if not linear:
            s *= wf
            t *= hf
            idx = _index(np.floor(s, out=s), self.wrap_s, w, tx.pot_w)
            j = _index(np.floor(t, out=t), self.wrap_t, h, tx.pot_h)
            j *= w
            idx += j
            if base is not None:
                idx += base
            texel = _fetch(tex, idx).astype(F32)  # exact; a same-type multiply is faster
            if not tx.is_float:
                texel *= _INV255
            return texel
        u = s
        u *= wf
        u -= F32(0.5)
        v = t
        v *= hf
        v -= F32(0.5)
        fu = np.floor(u)
        fv = np.floor(v)
        alpha = u - fu
        beta = v - fv
        i0, i1 = _index_pair(fu, self.wrap_s, w, tx.pot_w)
        j0, j1 = _index_pair(fv, self.wrap_t, h, tx.pot_h)
        j0 *= w
        j1 *= w
        if base is not None:
            j0 += base
            j1 += base
        one = F32(1.0)
        a1 = one - alpha
        b1 = one - beta
        if not tx.is_float:
            a1 *= _INV255
            alpha *= _INV255
        # weights (1-a)(1-b), a(1-b), (1-a)b, ab (each a float32 product, as listed)
        return _weighted_taps(
            tex,
            (j0 + i0, j0 + i1, j1 + i0, j1 + i1),
            ((a1, b1), (alpha, b1), (a1, beta), (alpha, beta)),
        )

    def _filter_cube_linear(
        self, level: int | np.ndarray, s: np.ndarray, t: np.ndarray, face: np.ndarray
    ) -> np.ndarray:
        """Seamless LINEAR on cube faces (module docstring, step 2): the 2x2 footprint of
        step 5 without clamping; taps beyond a face edge come from the adjacent face
        (``_cube_seam``), a tap beyond a corner is the mean of the three texels meeting
        there."""
        tx = self.texels
        if isinstance(level, np.ndarray):
            n = tx.w.take(level)
            base = tx.offset.take(level) + face * (n * n)
        else:
            n = int(tx.w[level])
            base = face * (n * n) + int(tx.offset[level])
        nf = n.astype(F32) if isinstance(n, np.ndarray) else F32(n)
        one = F32(1.0)
        zero = F32(0.0)
        # s, t are in [0, 1] for finite directions; NaN -> 0 (fmax), like the other paths
        u = np.fmin(np.fmax(s, zero), one)
        u *= nf
        u -= F32(0.5)
        v = np.fmin(np.fmax(t, zero), one)
        v *= nf
        v -= F32(0.5)
        fu = np.floor(u)
        fv = np.floor(v)
        alpha = u - fu
        beta = v - fv
        i0 = fu.astype(np.int32)  # in [-1, n - 1]
        j0 = fv.astype(np.int32)
        i1 = i0 + 1  # in [0, n]
        j1 = j0 + 1
        a1 = one - alpha
        b1 = one - beta
        if not tx.is_float:
            a1 *= _INV255
            alpha *= _INV255
        w00 = a1 * b1
        w10 = alpha * b1
        a1 *= beta
        alpha *= beta
        tex = tx.texels
        m = s.shape[0]
        out = np.zeros(4 * m, dtype=F32)
        tmp = np.empty(4 * m, dtype=F32)
        for i, j, wk in ((i0, j0, w00), (i1, j0, w10), (i0, j1, a1), (i1, j1, alpha)):
            texel = _cube_taps(tex, face, i, j, n, base)
            np.multiply(texel, _per_channel(wk), out=tmp)
            out += tmp
        return out.reshape(m, 4)


# Seamless LINEAR cube map filtering (as SwiftShader); False clamps each face to its edges.
SEAMLESS_CUBE: bool = True

# Per face (+X, -X, +Y, -Y, +Z, -Z) of table 3.21: axis (0 x, 1 y, 2 z) and sign of the major
# axis, and of the directions that s and t follow (sc = S_SIGN * r[S_AXIS], same for t).
_MA_AXIS = np.array([0, 0, 1, 1, 2, 2], dtype=np.int32)
_MA_SIGN = np.array([1, -1, 1, -1, 1, -1], dtype=np.int32)
_S_AXIS = np.array([2, 2, 0, 0, 0, 0], dtype=np.int32)
_S_SIGN = np.array([-1, 1, 1, 1, 1, -1], dtype=np.int32)
_T_AXIS = np.array([1, 1, 2, 2, 1, 1], dtype=np.int32)
_T_SIGN = np.array([-1, -1, 1, -1, -1, -1], dtype=np.int32)


def _cube_seam(
    face: np.ndarray, i: np.ndarray, j: np.ndarray, n: int | np.ndarray, out_i: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The texel of the adjacent face that continues texel ``(i, j)`` of ``face``, where
    exactly one of i (``out_i``) or j is -1 or n.  Exact integer geometry: the texel centre
    in half-texel units, ``r = n * ma + (2i + 1 - n) * s_dir + (2j + 1 - n) * t_dir``, has its
    largest component (n + 1) on the crossed axis, which selects the new face; on it
    ``index = floor((c / (n + 1) + 1) / 2 * n)`` for the face coordinate c (table 3.21)."""
    m = face.shape[0]
    rows = np.arange(m)
    r = np.empty((m, 3), dtype=np.int64)
    a = 2 * i.astype(np.int64) + 1 - n
    b = 2 * j.astype(np.int64) + 1 - n
    r[rows, _MA_AXIS[face]] = _MA_SIGN[face] * np.asarray(n, dtype=np.int64)
    r[rows, _S_AXIS[face]] = _S_SIGN[face] * a
    r[rows, _T_AXIS[face]] = _T_SIGN[face] * b
    axis = np.where(out_i, _S_AXIS[face], _T_AXIS[face])
    nface = 2 * axis + (r[rows, axis] < 0)
    sc = _S_SIGN[nface] * r[rows, _S_AXIS[nface]]
    tc = _T_SIGN[nface] * r[rows, _T_AXIS[nface]]
    n1 = np.asarray(n, dtype=np.int64) + 1
    ni = ((sc + n1) * (n1 - 1)) // (2 * n1)
    nj = ((tc + n1) * (n1 - 1)) // (2 * n1)
    return nface.astype(np.int32), ni.astype(np.int32), nj.astype(np.int32)


def _cube_taps(
    tex: np.ndarray,
    face: np.ndarray,
    i: np.ndarray,
    j: np.ndarray,
    n: int | np.ndarray,
    base: np.ndarray,
) -> np.ndarray:
    """Flat (4m,) float32 texel values (0..255) of tap ``(i, j)`` per lane, i, j in [-1, n]:
    inside the face as is, across an edge from the adjacent face, beyond a corner the mean
    of the face's corner texel and the two edge-adjacent ones (Vulkan "cube map edge
    handling", which SwiftShader implements with per-face borders)."""
    size = n * n
    level_base = base - face * size  # offset of the level's first face
    ic = np.clip(i, 0, np.asarray(n) - 1)
    jc = np.clip(j, 0, np.asarray(n) - 1)
    out_i = ic != i
    out_j = jc != j
    idx = base + jc * n + ic
    texel = _values(np.take(tex, idx)).astype(F32)
    seam = np.flatnonzero(out_i | out_j)
    if seam.size == 0:
        return texel
    texel = texel.reshape(-1, 4)
    nsz = _sub_n(n, seam)
    lb = level_base[seam]
    f, oi, oj = face[seam], out_i[seam], out_j[seam]
    edge = oi != oj
    # one coordinate outside: the adjacent face's texel
    e = np.flatnonzero(edge)
    if e.size:
        ne = _sub_n(nsz, e)
        nf, ni, nj = _cube_seam(f[e], i[seam][e], j[seam][e], ne, oi[e])
        idx_e = lb[e] + nf * (ne * ne) + nj * ne + ni
        texel[seam[e]] = _values(np.take(tex, idx_e)).reshape(-1, 4)
    # both outside: mean of the corner texel (already fetched) and its two neighbours
    c = np.flatnonzero(~edge)
    if c.size:
        nc = _sub_n(nsz, c)
        fc, icc, jcc = f[c], ic[seam][c], jc[seam][c]
        acc = texel[seam[c]].copy()
        for ii, jj, oo in ((i[seam][c], jcc, True), (icc, j[seam][c], False)):
            nf, ni, nj = _cube_seam(fc, ii, jj, nc, np.full(c.size, oo))
            acc += _values(np.take(tex, lb[c] + nf * (nc * nc) + nj * nc + ni)).reshape(-1, 4)
        texel[seam[c]] = _corner_mean(acc) if tex.dtype == np.uint32 else acc / F32(3.0)
    return texel.reshape(-1)


def _corner_mean(total: np.ndarray) -> np.ndarray:
    """Mean of three texels (sum given, float32 0..765), rounded to the texel format: SwiftShader
    stores it in the face's border texel (RGBA8).  Never a tie (k / 3 has no half)."""
    return np.rint(total / F32(3.0))


def _sub_n(n: int | np.ndarray, idx: np.ndarray) -> int | np.ndarray:
    return n[idx] if isinstance(n, np.ndarray) else n


def _uniform_level(level: np.ndarray, lanes=None) -> int | np.ndarray:
    """An int when every lane uses the same level (the cheaper scalar path); else the
    levels, through ``lanes`` (per-quad values -> per lane) when given."""
    lo = int(level.min())
    if lo == int(level.max()):
        return lo
    return level if lanes is None else lanes(level)


def _same(a: np.ndarray) -> np.ndarray:
    return a


def _values(taken: np.ndarray) -> np.ndarray:
    """Fetched texels (``Texels.texels`` elements) as their flat (4m,) channel values: bytes
    of RGBA8 storage (0..255), or float32 of the converted storages (``texels.py``)."""
    return taken.view(np.uint8 if taken.dtype == np.uint32 else F32)


def _fetch(tex: np.ndarray, idx: np.ndarray) -> np.ndarray:
    return _values(tex.take(idx)).reshape(-1, 4)


def _weighted_taps(tex: np.ndarray, idxs: tuple, weights: tuple) -> np.ndarray:
    """``sum_k texel(idxs[k]) * w_k`` over the taps in order, (m, 4) float32, where
    ``w_k = weights[k][0] * weights[k][1]`` (float32 product).

    Flat 1-D loops only: the lane weights are spread per channel (``_per_channel``) and
    multiplied with the flat (4m,) uint8 texels; a (m, 4) * (m, 1) broadcast runs an inner
    loop of length 4 and costs ~3x as much.  The float32 operations equal
    ``texel * w[:, None]`` summed in order.
    """
    m = weights[0][0].shape[0]
    # uint8 -> float32 is exact, so converting before the float32 multiply gives the same
    # products as a mixed-type multiply, and a same-type inner loop is ~1.5x faster.
    out = _values(tex.take(idxs[0])).astype(F32)  # (the method: no Python wrapper)
    out *= _per_channel(*weights[0])
    tmp = np.empty_like(out)
    for idx, (wa, wb) in zip(idxs[1:], weights[1:], strict=True):
        tmp[...] = _values(tex.take(idx))
        tmp *= _per_channel(wa, wb)
        out += tmp
    return out.reshape(m, 4)


def _spread_quads(a: np.ndarray) -> np.ndarray:
    """Per-quad values (q,) -> per-lane (4q,): lanes 4i..4i+3 get ``a[i]``."""
    r = np.empty((a.shape[0], 4), dtype=a.dtype)
    for j in range(4):
        r[:, j] = a
    return r.reshape(-1)


def _per_channel(a: np.ndarray, b: np.ndarray | None = None) -> np.ndarray:
    """Flat (4m,) ``a * b`` (or ``a``) with each lane's value repeated for its 4 channels:
    the product is written into one strided column and copied into the other three
    (cheaper than ``np.repeat``)."""
    r = np.empty((a.shape[0], 4), dtype=F32)
    c0 = r[:, 0]
    if b is None:
        c0[...] = a
    else:
        np.multiply(a, b, out=c0)
    r[:, 1] = c0
    r[:, 2] = c0
    r[:, 3] = c0
    return r.reshape(-1)


def _sub(a: np.ndarray | None, idx: np.ndarray | None) -> np.ndarray | None:
    if a is None or idx is None:
        return a
    return a[idx]


def _wrap_coord(s: np.ndarray, mode: int, size: np.float32 | np.ndarray) -> np.ndarray:
    """ES 2.0.25 3.7.6 applied to the coordinate; the result is finite and in [0, 1]."""
    if mode == REPEAT:
        r = np.floor(s)
        np.subtract(s, r, out=r)
        return np.fmax(r, F32(0.0), out=r)  # NaN / inf -> 0
    if mode == MIRRORED_REPEAT:
        m = s - F32(2.0) * np.floor(s * F32(0.5))  # in [0, 2]
        m -= F32(1.0)
        s = F32(1.0) - np.abs(m)
    elif mode == MIRROR_CLAMP_TO_EDGE_EXT:
        # EXT_texture_mirror_clamp_to_edge: mirror once about 0, then clamp to the edge
        # texels (|u| then CLAMP_TO_EDGE equals the spec's mirror(floor(u)) on the indices)
        s = np.abs(s)
    lo = F32(0.5) / size
    r = np.fmax(s, lo)
    return np.fmin(r, F32(1.0) - lo, out=r)


def _index_pair(
    f: np.ndarray, mode: int, size: int | np.ndarray, pot: bool
) -> tuple[np.ndarray, np.ndarray]:
    """``_index(f)`` and ``_index(f + 1)`` (the LINEAR footprint): ``f`` is a small integral
    float (a floored wrapped coordinate times the size), so ``int(f + 1) == int(f) + 1``."""
    i0 = f.astype(np.int32)
    i1 = i0 + 1
    return _wrap_index(i0, mode, size, pot), _wrap_index(i1, mode, size, pot)


def _wrap_index(i: np.ndarray, mode: int, size: int | np.ndarray, pot: bool) -> np.ndarray:
    """``_index`` on an int32 index (in place)."""
    if mode == REPEAT:
        # WebGL only lets power-of-two textures REPEAT, where the modulo is a bit mask.
        if pot:
            return np.bitwise_and(i, size - 1, out=i)
        return np.mod(i, size, out=i)
    np.maximum(i, 0, out=i)
    return np.minimum(i, size - 1, out=i)


def _index(f: np.ndarray, mode: int, size: int | np.ndarray, pot: bool) -> np.ndarray:
    """Integer texel index from a floored coordinate, wrapped (REPEAT) or clamped."""
    return _wrap_index(f.astype(np.int32), mode, size, pot)


def _cube_face(
    r: np.ndarray, ddx: np.ndarray | None, ddy: np.ndarray | None
) -> tuple[np.ndarray, np.ndarray, np.ndarray, tuple[np.ndarray, ...] | None]:
    """Face index (+X, -X, +Y, -Y, +Z, -Z = 0..5), s, t and face-space derivatives
    (ES 2.0.25 table 3.21)."""
    rx, ry, rz = r[:, 0], r[:, 1], r[:, 2]
    ax, ay, az = np.abs(rx), np.abs(ry), np.abs(rz)
    # Ties between major axes go as SwiftShader breaks them (the spec leaves them open):
    # |x| == |y| -> Y, |y| == |z| -> Z, |x| == |z| -> X.
    xm = (ax > ay) & (ax >= az)
    ym = ~xm & (ay > az)
    px, py, pz = rx >= 0, ry >= 0, rz >= 0
    face = np.where(xm, np.where(px, 0, 1), np.where(ym, np.where(py, 2, 3), np.where(pz, 4, 5)))
    face = face.astype(np.int32)
    # Signs such that sc = sgn_sc * (component), tc = sgn_tc * (component):
    #   +X: sc=-rz tc=-ry | -X: sc=+rz tc=-ry | +Y: sc=+rx tc=+rz | -Y: sc=+rx tc=-rz
    #   +Z: sc=+rx tc=-ry | -Z: sc=-rx tc=-ry
    sgn_sc = np.choose(face, [F32(-1), F32(1), F32(1), F32(1), F32(1), F32(-1)])
    sgn_tc = np.choose(face, [F32(-1), F32(-1), F32(1), F32(-1), F32(-1), F32(-1)])

    def pick(v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        vx, vy, vz = v[:, 0], v[:, 1], v[:, 2]
        sc = np.where(xm, vz, vx) * sgn_sc
        tc = np.where(ym, vz, vy) * sgn_tc
        ma = np.where(xm, vx, np.where(ym, vy, vz))
        return sc, tc, ma

    sc, tc, ma = pick(r)
    am = np.abs(ma)
    s_ = sc / am
    t_ = tc / am
    s = (s_ + F32(1.0)) * F32(0.5)
    t = (t_ + F32(1.0)) * F32(0.5)
    derivs = None
    if ddx is not None and ddy is not None:
        sgn_ma = np.where(ma < 0, F32(-1.0), F32(1.0))
        half_inv = F32(0.5) / am
        out = []
        for d in (np.asarray(ddx, dtype=F32), np.asarray(ddy, dtype=F32)):
            dsc, dtc, dma = pick(d)
            dam = dma * sgn_ma
            out.append((dsc - s_ * dam) * half_inv)
            out.append((dtc - t_ * dam) * half_inv)
        derivs = (out[0], out[1], out[2], out[3])  # dsdx, dtdx, dsdy, dtdy
    return face, s, t, derivs


def make_samplers(
    textures: Mapping[str, list[TextureSnapshot | None]],
    compiled: bool | None = None,
) -> dict[str, list[TextureSampler | BlackSampler]]:
    """``DrawCall.textures`` -> the ``samplers`` mapping the kernels take (None -> black);
    ``compiled`` as for ``TextureSampler``."""
    black = BlackSampler()
    return {
        name: [black if snap is None else TextureSampler(snap, compiled) for snap in snaps]
        for name, snaps in textures.items()
    }
