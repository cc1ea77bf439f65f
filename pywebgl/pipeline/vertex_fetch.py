"""Stage 1: vertex fetch (OpenGL ES 2.0.25 section 2.8).

Turns each ``AttributeSource`` of a draw into a float32 (n, 4) array for the vertices the
draw needs.  Sizes 1-3 are widened with the spec's (0, 0, 0, 1) defaults; a disabled array
supplies the current generic attribute value to every vertex.

Fixed-point to float conversion of normalized integer data follows ES 2.0.25 table 2.7:

* unsigned b bits: ``c / (2**b - 1)``
* signed b bits: ``(2c + 1) / (2**b - 1)`` (the ES 2.0 formula; ES 3.0 and later switched to
  ``max(c / (2**(b-1) - 1), -1)``).  Non-normalized integers convert directly.
"""

from __future__ import annotations

import numpy as np

from pywebgl.pipeline import gl
from pywebgl.renderer import AttributeSource

# type enum -> (little-endian dtype, bytes per component, bits, signed)
_TYPES: dict[int, tuple[str, int, int, bool]] = {
    gl.BYTE: ("i1", 1, 8, True),
    gl.UNSIGNED_BYTE: ("u1", 1, 8, False),
    gl.SHORT: ("<i2", 2, 16, True),
    gl.UNSIGNED_SHORT: ("<u2", 2, 16, False),
    gl.FLOAT: ("<f4", 4, 32, True),
}

_DEFAULTS = np.array([0.0, 0.0, 0.0, 1.0], np.float32)


def unique_vertices(
    count: int, first: int, indices: np.ndarray | None
) -> tuple[np.ndarray | None, np.ndarray]:
    """Which vertices to fetch and shade, and each draw vertex's row among them.

    drawArrays needs vertices ``first .. first+count-1`` in order (returns ``None`` for that
    contiguous range); drawElements shades each distinct index once.
    """
    if indices is None:
        return None, np.arange(count, dtype=np.int64)
    idx = np.asarray(indices, dtype=np.int64)[:count]
    uniq, rows = np.unique(idx, return_inverse=True)
    return uniq, rows.astype(np.int64, copy=False).reshape(-1)


def fetch_attribute(
    source: AttributeSource, vertex_ids: np.ndarray | None, first: int, n: int
) -> np.ndarray:
    """Float32 (n, 4) values of one attribute for vertices ``vertex_ids`` (or first..first+n)."""
    out = np.empty((n, 4), dtype=np.float32)
    if not source.enabled or source.data is None:
        out[:] = np.asarray(source.constant, dtype=np.float32).reshape(4)
        return out
    dtype, nbytes, bits, signed = _TYPES.get(source.type, _TYPES[gl.FLOAT])
    size = int(source.size)
    stride = int(source.stride) or size * nbytes  # stride 0: tightly packed
    data = np.asarray(source.data, dtype=np.uint8).reshape(-1)
    raw = None
    if vertex_ids is None and n > 0:
        start = int(source.offset) + first * stride
        if start >= 0 and start + (n - 1) * stride + size * nbytes <= data.nbytes:
            raw = np.ndarray(
                (n, size), dtype=dtype, buffer=data, offset=start, strides=(stride, nbytes)
            )
    elif vertex_ids is not None and n > 0:  # rows of a strided view of the whole buffer
        start = int(source.offset)
        rows = (data.nbytes - start - size * nbytes) // stride + 1 if start >= 0 else 0
        if rows > 0 and 0 <= int(vertex_ids.min()) and int(vertex_ids.max()) < rows:
            view = np.ndarray(
                (rows, size), dtype=dtype, buffer=data, offset=start, strides=(stride, nbytes)
            )
            raw = view.take(vertex_ids, axis=0)
    if raw is None:
        ids = np.arange(first, first + n, dtype=np.int64) if vertex_ids is None else vertex_ids
        offs = (int(source.offset) + ids * stride)[:, None] + np.arange(size * nbytes)
        ok = (offs >= 0) & (offs < data.nbytes)  # the API validates; never read out of range
        raw_bytes = np.where(ok, np.take(data, np.clip(offs, 0, max(data.nbytes - 1, 0))), 0)
        raw = np.ascontiguousarray(raw_bytes.astype(np.uint8)).view(dtype).reshape(n, size)
    if source.normalized and source.type != gl.FLOAT:
        vals = raw.astype(np.float32)
        denom = np.float32(2**bits - 1)
        vals = (2.0 * vals + 1.0) / denom if signed else vals / denom
    else:  # the assignment converts exactly as astype(float32) does
        vals = raw
    out[:, :size] = vals
    if size < 4:
        out[:, size:] = _DEFAULTS[size:]  # (0, 0, 0, 1) for the missing components
    return out


def fetch_instanced(
    source: AttributeSource, vertex_ids: np.ndarray | None, first: int, n: int, instances: int
) -> np.ndarray:
    """Float32 (instances * n, 4) values of one attribute for every (instance, vertex) lane,
    instance major (ANGLE_instanced_arrays): a per-vertex array repeats its n values for each
    instance; an array of divisor d gives all lanes of instance i its element i // d (the
    elements are fetched once each and spread over the lanes)."""
    d = int(source.divisor) if source.enabled and source.data is not None else 0
    if d == 0:
        per_vertex = fetch_attribute(source, vertex_ids, first, n)
        return per_vertex if instances == 1 else np.tile(per_vertex, (instances, 1))
    elements = fetch_attribute(source, None, 0, (instances - 1) // d + 1)
    per_instance = elements.take(np.arange(instances, dtype=np.int64) // d, axis=0)
    return np.repeat(per_instance, n, axis=0)


def fetch_attributes(
    attributes: dict[int, AttributeSource],
    vertex_ids: np.ndarray | None,
    first: int,
    n: int,
) -> dict[int, np.ndarray]:
    """All attribute locations of a draw -> float32 (n, 4)."""
    return {loc: fetch_attribute(src, vertex_ids, first, n) for loc, src in attributes.items()}


def instanced_draw(attributes: dict[int, AttributeSource], instances: int) -> bool:
    """Whether a draw needs the instanced fetch: more than one instance, or an array with a
    divisor (which a plain draw reads at element 0 for every vertex)."""
    return instances != 1 or any(
        src.enabled and src.data is not None and src.divisor for src in attributes.values()
    )
