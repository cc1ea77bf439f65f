"""Per-stage dumps of a recorded frame, from ``SoftwareRenderer.tracer``.

Record with ``InsightRenderer(capture_stages=True)`` (``install(gl, capture_stages=True)``):
each ``DrawEvent.stages`` then holds the draw's "vertices" (``VertexBatch``), "primitives"
and "clipped" (``PrimitiveBatch``), "setup" (``PrimitiveSetup``) and fragment counts.
:func:`write_dump` saves them as ``stages.npz`` (arrays named ``draw<ID>_<what>``) and
``summary.json`` (one readable entry per event).

Per draw the arrays are those of :func:`pywebgl.insight.stages.stage_arrays`, plus
``coverage`` (h, w) int32 -- fragments rasterized per pixel (rows bottom-up), by replay.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from pywebgl import atomic
from pywebgl.insight import names
from pywebgl.insight.recorder import ClearEvent, InsightRenderer
from pywebgl.insight.replay import Replayer
from pywebgl.insight.stages import stage_arrays
from pywebgl.insight.views import coverage

__all__ = ["summary", "write_dump"]


def _range(a: np.ndarray) -> list[list[float]] | None:
    if a.size == 0:
        return None
    finite = np.where(np.isfinite(a), a, np.nan)
    return [
        np.nanmin(finite, axis=0).round(6).tolist(),
        np.nanmax(finite, axis=0).round(6).tolist(),
    ]


def summary(
    recorder: InsightRenderer, coverages: dict[int, np.ndarray] | None = None
) -> dict[str, Any]:
    """A JSON-ready description of the frame log (one entry per event)."""
    events = []
    for event in recorder.events:
        t = event.target
        base = {"index": event.index, "target": f"{t.width}x{t.height}",
                "default_framebuffer": bool(t.is_default)}  # fmt: skip
        if isinstance(event, ClearEvent):
            r = event.request
            base["event"] = "clear"
            base["color"] = None if r.color is None else [float(c) for c in r.color]
            base["depth"] = r.depth
            base["stencil"] = r.stencil
            base["scissor"] = list(r.scissor.box) if r.scissor.enabled else None
            events.append(base)
            continue
        call, st = event.call, event.stages
        arrays = stage_arrays(event)
        entry: dict[str, Any] = {
            **base,
            "event": "draw",
            "draw_id": call.draw_id,
            "mode": names.mode(call.mode),
            "program": event.program,
            "count": call.count,
            "instances": call.instance_count,
            "indexed": call.indices is not None,
            "varyings": [
                {"name": s.name, "type": s.type_name, "components": s.components}
                for s in getattr(call.executable, "varyings", []) or []
            ],
            "state": {
                "viewport": list(call.state.viewport),
                "depth_test": names.func(call.state.depth_func) if call.state.depth_test else "off",
                "blend": call.state.blend,
                "cull_face": call.state.cull_face_enabled,
            },  # fmt: skip
        }
        if "clip_position" in arrays:
            n = arrays["clip_position"].shape[0]
            entry["vertices_shaded"] = n
            entry["clip_position_range"] = _range(arrays["clip_position"])
            entry["window_position_range"] = _range(arrays["window_position"])
            if "clipped" in arrays:
                entry["vertices_created_by_clipping"] = int(
                    np.unique(arrays["clipped"][arrays["clipped"] >= n]).size
                )
        for key, name in (("primitives", "primitives_assembled"),
                          ("clipped", "primitives_after_clipping"),
                          ("setup_ids", "primitives_after_culling")):  # fmt: skip
            if key in arrays:
                entry[name] = int(arrays[key].shape[0])
        if "fragments_shaded" in st:
            entry["fragments_shaded"] = st["fragments_shaded"]  # early depth: only winners
            entry["fragments_kept"] = st.get("lanes_kept", 0)
        if coverages is not None and call.draw_id in coverages:
            cov = coverages[call.draw_id]
            entry["fragments_rasterized"] = int(cov.sum())
            entry["pixels_covered"] = int(np.count_nonzero(cov))
        events.append(entry)
    return {"events": events, "draws": len(recorder.draws), "clears": len(recorder.events)
            - len(recorder.draws)}  # fmt: skip


def write_dump(
    recorder: InsightRenderer, directory: str | Path, *, with_coverage: bool = True
) -> tuple[Path, Path]:
    """Write ``stages.npz`` and ``summary.json`` into ``directory`` (created); returns both
    paths."""
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    arrays: dict[str, np.ndarray] = {}
    coverages: dict[int, np.ndarray] = {}
    replayer = Replayer() if with_coverage else None
    for event in recorder.draws:
        for key, value in stage_arrays(event).items():
            arrays[f"draw{event.draw_id}_{key}"] = value
        if replayer is not None:
            cov = coverages[event.draw_id] = coverage(event, replayer)
            arrays[f"draw{event.draw_id}_coverage"] = cov
    npz = out / "stages.npz"
    atomic.savez_compressed(npz, **arrays)
    js = out / "summary.json"
    atomic.write_text(js, json.dumps(summary(recorder, coverages), indent=2) + "\n")
    return npz, js
