"""The plain batches that flow between pipeline stages (one dataclass per hand-off).

Every stage is a function from one batch to the next, so a tracer (the insight tools: a
wireframe of what a draw rasterized, a pixel history) can keep any of them.  Arrays are
lanes first and C-contiguous.  ``draw_id`` comes from the ``DrawCall``; ``prim`` is the index
of the primitive in submission order within that draw (after assembly, before clipping).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


def columns(arrays, dtype=None) -> np.ndarray:
    """``np.stack(arrays, axis=1)`` without its Python overhead (a few us per call adds up
    over many small draws): a C-contiguous (n, len(arrays)) array."""
    first = arrays[0]
    out = np.empty((np.shape(first)[0], len(arrays)), dtype or np.asarray(first).dtype)
    for k, a in enumerate(arrays):
        out[:, k] = a
    return out


KIND_POINT = 1
KIND_LINE = 2
KIND_TRIANGLE = 3


@dataclass
class VertexBatch:
    """Vertex shader results for the unique vertices of one draw (stage 2).

    ``elements[i]`` is the row of the i-th vertex of the draw (drawArrays: ``i``; drawElements:
    the row of ``indices[i]`` after de-duplication).  Clipping appends new rows.
    """

    position: np.ndarray  # (n, 4) float64 clip coordinates
    varyings: np.ndarray  # (n, V) float32 packed block
    point_size: np.ndarray | None  # (n,) float32 when the shader writes gl_PointSize
    elements: np.ndarray  # (count,) int64 rows; (instances * count,) instance major
    draw_id: int = 0
    instances: int = 1  # ANGLE_instanced_arrays: elements holds one run of rows per instance


@dataclass
class PrimitiveBatch:
    """Assembled primitives (stage 3): ``verts`` (p, kind) rows into the VertexBatch."""

    kind: int  # KIND_POINT / KIND_LINE / KIND_TRIANGLE
    verts: np.ndarray  # (p, kind) int64
    prim: np.ndarray  # (p,) int64 primitive index in submission order
    draw_id: int = 0


@dataclass
class WindowVertices:
    """Window-space vertices (stage 5): viewport transform applied, x/y snapped."""

    fx: np.ndarray  # (n,) int64 x in 1/2**setup.SNAP_BITS pixel units
    fy: np.ndarray  # (n,) int64
    x: np.ndarray  # (n,) float64 window x (unsnapped)
    y: np.ndarray  # (n,) float64
    z: np.ndarray  # (n,) float64 window z (depthRange applied)
    inv_w: np.ndarray  # (n,) float64 1/w_clip


@dataclass
class SetupCache:
    """Tables derived from one ``PrimitiveSetup``, each computed on first use by the stage that
    needs it (or filled in by the set-up function that gets it for free) and then reused by
    every chunk of the draw.  A new ``PrimitiveSetup`` (``dataclasses.replace`` included)
    starts with an empty cache."""

    plane_table: np.ndarray | None = None  # (t, 3 planes, 3 c0 cx cy): interpolate._plane_table
    raster: tuple | None = None  # the per-triangle span table: rasterize._raster_table
    front_all_known: bool = False  # front_all below has been worked out
    front_all: bool | None = None  # every primitive front (True) / back (False) / mixed (None)
    flat_z: tuple | None = None  # screen-parallel primitives: interpolate._flat_z
    tables: tuple | None = None  # per-primitive 1/w and varyings: interpolate._tables
    gather: tuple | None = None  # the same as contiguous gather columns: _gather_tables
    # primitive index -> its constant varying components (False: none): _flat_components
    flat_components: dict[int, Any] = field(default_factory=dict)
    # the flat varyings' values per set-up primitive (t, F): interpolate._copy_flat
    flat_rows: np.ndarray | None = None


@dataclass
class FlatVaryings:
    """Flat varying columns of a draw (ES 3.0 section 2.18 "Flatshading"): ``values[p]`` are
    the provoking vertex's bits for assembled primitive ``p`` (before clipping, so clipped
    pieces keep them); a set-up primitive ``prim`` reads row ``prim // per_prim`` (3 for the
    edges of WEBGL_polygon_mode LINE, whose lines are numbered 3 prim + edge)."""

    columns: np.ndarray  # (F,) int64 columns of the packed (n, V) block
    values: np.ndarray  # (P, F) float32 bit patterns, one row per assembled primitive
    per_prim: int = 1


@dataclass
class PrimitiveSetup:
    """Set-up primitives ready to rasterize (stage 5), sorted by ``prim``.

    Triangles are oriented counter-clockwise in window space (y up).  ``planes`` holds, per
    primitive (column), three planes over integer pixel coordinates (px, py):
    value = c0 + cx*px + cy*py evaluated at the pixel centre, for barycentric b1,
    barycentric b2 (b0 = 1 - b1 - b2) and window z (polygon offset included).  Lines use
    b1 = t along the segment, points b1 = b2 = 0.
    """

    kind: int
    verts: np.ndarray  # (t, 3) int64 rows into WindowVertices / VertexBatch varyings
    prim: np.ndarray  # (t,) int64
    front: np.ndarray  # (t,) bool  (gl_FrontFacing; True for points and lines)
    planes: np.ndarray  # (9, t) float64 rows: b1 c0, cx, cy; b2 c0, cx, cy; z c0, cx, cy
    # Triangle edges (kind 3) as integer coefficients of E(X, Y) = a*X + b*Y + c over
    # subpixel coordinates, with the fill-rule bias folded into c (covered iff E >= 0).
    edges: np.ndarray | None = None  # (3 edges, 3 coefficients a b c, t) int64
    bbox: np.ndarray | None = None  # (t, 4) int64 px0, py0, px1, py1 inclusive (clipped)
    # Points (kind 1): window centre and size.
    point_center: np.ndarray | None = None  # (t, 2) float64
    point_size: np.ndarray | None = None  # (t,) float64
    # Lines (kind 2): window endpoints (snapped, float64 pixels).
    line_ends: np.ndarray | None = None  # (t, 4) float64 x0, y0, x1, y1
    draw_id: int = 0
    # GLSL ES 3.00 flat varyings (interpolate.flat_varyings): their packed columns and the
    # provoking vertex's values per assembled primitive, copied into every fragment
    flat: FlatVaryings | None = None
    cache: SetupCache = field(default_factory=SetupCache, init=False, repr=False, compare=False)

    @property
    def count(self) -> int:
        return int(self.prim.shape[0])


@dataclass
class Coverage:
    """Rasterized pixels (stage 6): one row per covered pixel, in primitive order."""

    tri: np.ndarray  # (m,) int64 index into PrimitiveSetup
    px: np.ndarray  # (m,) int64
    py: np.ndarray  # (m,) int64

    @property
    def count(self) -> int:
        return int(self.tri.shape[0])


@dataclass
class FragmentBatch:
    """Fragment shader inputs for a set of lanes (stage 7).

    With ``quads`` the lanes are 2x2 quads (lane 4q+0 = (x, y), +1 = (x+1, y), +2 = (x, y+1),
    +3 = (x+1, y+1), x and y even) and ``covered`` is False on helper lanes.
    """

    tri: np.ndarray  # (m,) int64
    px: np.ndarray  # (m,) int64
    py: np.ndarray  # (m,) int64
    covered: np.ndarray  # (m,) bool
    z: np.ndarray  # (m,) float64 window z (polygon offset included, clamped to [0, 1])
    frag_coord: np.ndarray  # (m, 4) float32
    front_facing: np.ndarray  # (m,) bool
    point_coord: np.ndarray | None  # (m, 2) float32 for points
    varyings: np.ndarray  # (m, V) float32
    quads: bool
    draw_id: int = 0

    @property
    def count(self) -> int:
        return int(self.tri.shape[0])
