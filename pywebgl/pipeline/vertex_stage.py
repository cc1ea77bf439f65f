"""Stage 2: vertex shading — every unique vertex of a draw in one ``run_vertex`` call."""

from __future__ import annotations

import numpy as np

from pywebgl.glsl import watchdog
from pywebgl.glsl.interface import Sampler
from pywebgl.pipeline.batches import VertexBatch
from pywebgl.pipeline.vertex_fetch import (
    fetch_attributes,
    fetch_instanced,
    instanced_draw,
    unique_vertices,
)
from pywebgl.renderer import DrawCall


def shade_vertices(call: DrawCall, samplers: dict[str, list[Sampler]]) -> VertexBatch:
    """Fetch and shade the vertices ``call`` uses; each vertex once even when indexed often.

    An instanced draw (``DrawCall.instance_count``) shades every (instance, vertex) pair in
    the same single call, instance major; ``VertexBatch.instances`` tells assembly to build
    each instance's primitives from its own rows."""
    vertex_ids, elements = unique_vertices(call.count, call.first, call.indices)
    n = call.count if vertex_ids is None else int(vertex_ids.shape[0])
    instances = max(int(call.instance_count), 1)
    if instanced_draw(call.attributes, instances):
        attrs = {
            loc: fetch_instanced(src, vertex_ids, call.first, n, instances)
            for loc, src in call.attributes.items()
        }
        if instances > 1:
            offsets = np.arange(instances, dtype=np.int64)[:, None] * n
            elements = (elements[None, :] + offsets).reshape(-1)
            n *= instances
    else:
        attrs = fetch_attributes(call.attributes, vertex_ids, call.first, n)
    exe = call.executable
    extra = {}
    wanted = getattr(exe, "vertex_builtins", ())  # GLSL ES 3.00 gl_VertexID / gl_InstanceID
    if wanted:
        extra["builtins"] = vertex_builtins(wanted, vertex_ids, call.first, n, instances)
    with watchdog.shading():  # charged to the draw's time budget (pywebgl/glsl/watchdog.py)
        out = exe.run_vertex(attrs, call.uniforms, samplers, n, **extra)
    position = np.asarray(out.position, dtype=np.float64).reshape(n, 4)
    width = sum(v.components for v in exe.varyings)
    varyings = np.ascontiguousarray(out.varyings, dtype=np.float32).reshape(n, width)
    point_size = None
    if out.point_size is not None:
        point_size = np.broadcast_to(np.asarray(out.point_size, dtype=np.float32), (n,))
    return VertexBatch(position, varyings, point_size, elements, call.draw_id, instances)


def vertex_builtins(wanted: tuple[str, ...], vertex_ids: np.ndarray | None, first: int,
                    n: int, instances: int) -> dict[str, np.ndarray]:
    """int32 gl_VertexID (the index of each shaded vertex: ``first + i`` for drawArrays, the
    element value for drawElements) and gl_InstanceID of the ``n`` shaded rows, which are
    instance major (ES 3.0 sections 2.9.3, 2.10.4)."""
    per = n // max(instances, 1)
    ids = (np.arange(first, first + per, dtype=np.int64) if vertex_ids is None
           else np.asarray(vertex_ids, dtype=np.int64)[:per])
    out: dict[str, np.ndarray] = {}
    if "gl_VertexID" in wanted:
        out["gl_VertexID"] = np.tile(ids, max(instances, 1)).astype(np.int32)
    if "gl_InstanceID" in wanted:
        out["gl_InstanceID"] = np.repeat(np.arange(max(instances, 1), dtype=np.int32), per)
    return out
