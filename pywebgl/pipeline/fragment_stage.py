"""Stage 7b: fragment shading — one ``Executable.run_fragment`` call per fragment batch."""

from __future__ import annotations

import numpy as np

from pywebgl.glsl import watchdog
from pywebgl.glsl.interface import Executable, FragmentOutput, Sampler
from pywebgl.pipeline import gl
from pywebgl.pipeline.batches import FragmentBatch
from pywebgl.renderer import TextureSnapshot


def lod_matters(snapshot: TextureSnapshot) -> bool:
    """Whether a texture's result depends on the level of detail (mipmaps or min != mag)."""
    if not snapshot.complete:
        return False
    return snapshot.min_filter in gl.MIPMAP_FILTERS or snapshot.min_filter != snapshot.mag_filter


def needs_quads(exe: Executable, textures: dict[str, list[TextureSnapshot]]) -> bool:
    """2x2 quads with helper lanes only when derivatives can change a result."""
    if exe.uses_derivatives:
        return True
    if exe.uses_implicit_lod:
        return any(s is not None and lod_matters(s) for snaps in textures.values() for s in snaps)
    return False


def shade_fragments(
    exe: Executable,
    batch: FragmentBatch,
    uniforms: dict[str, np.ndarray],
    samplers: dict[str, list[Sampler]],
) -> FragmentOutput:
    """Run the fragment shader over every lane of ``batch`` (helper lanes included), charged
    to the draw's time budget (``pywebgl.glsl.watchdog``; once per shading chunk)."""
    with watchdog.shading():
        out = exe.run_fragment(
            batch.varyings,
            batch.frag_coord,
            batch.front_facing,
            batch.point_coord,
            uniforms,
            samplers,
            batch.quads,
        )
    m = batch.count
    color = np.asarray(out.color, dtype=np.float32)
    if color.shape != (m, 4):
        color = np.broadcast_to(color, (m, 4))
    kept = out.kept
    if not (isinstance(kept, np.ndarray) and kept.dtype == np.bool_ and kept.shape == (m,)):
        kept = np.broadcast_to(np.asarray(kept, dtype=bool), (m,))
    data = out.data
    if data is not None:  # WEBGL_draw_buffers: one (m, 4) float32 array per output
        data = [np.broadcast_to(np.asarray(d, dtype=np.float32), (m, 4)) for d in data]
    depth = out.depth
    if depth is not None:  # EXT_frag_depth
        depth = np.broadcast_to(np.asarray(depth, dtype=np.float32), (m,))
    return FragmentOutput(color, kept, data, depth)
