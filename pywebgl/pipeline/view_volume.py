"""The view volume and depth mapping two extensions change: EXT_clip_control, EXT_depth_clamp.

EXT_clip_control (ARB_clip_control's rules, OpenGL 4.5 sections 13.5 and 13.6.1):

* UPPER_LEFT_EXT: y_d = -y_c / w_c, i.e. the clip y of every vertex is negated before the
  viewport transform (clipping is symmetric in y, so negating it first is the same), and
  the sign of a polygon's window area is negated for facing (14.6.1): the same as
  swapping CW and CCW for ``frontFace``.
* ZERO_TO_ONE_EXT: the view volume is 0 <= z_c <= w_c and z_w = (f - n) z_d + n.  With
  z'_c = 2 z_c - w_c the usual volume -w_c <= z'_c <= w_c and mapping
  ((f - n) / 2) z'_d + (n + f) / 2 give exactly that (float64, where both subtractions are
  exact for float32 shader outputs of similar magnitude).

EXT_depth_clamp (ARB_depth_clamp): no clipping against the near and far planes
(``without_near_far``), and each fragment's window z is clamped to the depth range before
the depth test.  The pipeline already clamps window z to [0, 1]; a narrower depth range is
applied to the depth keys (``clamp_keys``: quantisation is monotone, so clamping the keys is
clamping z), on the layered path.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from pywebgl.pipeline import gl
from pywebgl.pipeline.batches import VertexBatch
from pywebgl.pipeline.framebuffer import quantize_depth
from pywebgl.renderer import FixedFunctionState


def active(state: FixedFunctionState) -> bool:
    """Whether clipControlEXT changed anything from GL's defaults."""
    return state.clip_origin == gl.UPPER_LEFT_EXT or state.clip_depth_mode == gl.ZERO_TO_ONE_EXT


def apply_clip_control(
    vb: VertexBatch, state: FixedFunctionState
) -> tuple[VertexBatch, FixedFunctionState]:
    """The vertex batch and state the default pipeline needs to honour the clip control."""
    if not active(state):
        return vb, state
    pos = np.array(vb.position, np.float64)  # a copy: the tracer may hold the original
    if state.clip_depth_mode == gl.ZERO_TO_ONE_EXT:
        pos[:, 2] *= 2.0
        pos[:, 2] -= pos[:, 3]
    if state.clip_origin == gl.UPPER_LEFT_EXT:
        np.negative(pos[:, 1], out=pos[:, 1])
        state = replace(state, front_face=gl.CW if state.front_face == gl.CCW else gl.CCW)
    return VertexBatch(pos, vb.varyings, vb.point_size, vb.elements, vb.draw_id), state


_NO_PLANE = np.zeros(4)  # P . v = 0 >= 0: every vertex inside


def without_near_far(planes: np.ndarray) -> np.ndarray:
    """``planes`` (near and far first, as clip.clip_planes and clip.VOLUME_PLANES order
    them) with the near and far planes made always-inside, the other rows kept in place."""
    out = np.array(planes, np.float64)
    out[0] = _NO_PLANE
    out[1] = _NO_PLANE
    out.flags.writeable = False
    return out


def needs_key_clamp(state: FixedFunctionState) -> bool:
    """Depth clamping to a depth range narrower than [0, 1] (the pipeline's own clamp)."""
    return state.depth_clamp and state.depth_test and tuple(state.depth_range) != (0.0, 1.0)


def clamp_keys(zq: np.ndarray, state: FixedFunctionState, depth_bits: int) -> np.ndarray:
    """Depth keys of window z clamped to [n, f] (n <= f in WebGL: section 6.12)."""
    n, f = state.depth_range
    lo, hi = quantize_depth(np.array([n, f], np.float64), depth_bits).tolist()
    return np.clip(zq, lo, hi)
