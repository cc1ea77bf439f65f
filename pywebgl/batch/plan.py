"""What a batch renders: the scene, its sweep combinations and the chunks of frames.

A :class:`SceneSpec` is everything a frame source needs to reproduce a scene on any machine
(it is pickled to the workers).  ``--sweep ID=V1,V2`` options multiply into
:class:`Combination` s (the cartesian product, in the order given), each rendered into its own
subfolder named by its settings.  The frames still to render are split into :class:`Chunk` s of
consecutive frames; a worker fast-forwards its chunk's first frame and renders the rest.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from urllib.parse import quote

__all__ = [
    "Chunk",
    "Combination",
    "SceneSpec",
    "chunk_frames",
    "combination_name",
    "default_chunk_size",
    "expand_sweeps",
]

Setting = tuple[str, bool | str]

#: Largest default chunk: bounds the work a failure or Ctrl-C throws away.
MAX_DEFAULT_CHUNK = 50


@dataclass(frozen=True)
class SceneSpec:
    """A scene whose frames 1, 2, ... a :class:`~pywebgl.batch.source.FrameSource` renders.

    ``kind`` selects the frame source (``"lesson"``: a Learning WebGL lesson by ``name``;
    ``"page"``: an HTML page, ``name`` its absolute path, ``size`` the ``--size`` of canvases
    without width/height attributes);
    ``settings`` are applied in order after loading, as ``pywebgl render --set``; each
    ``(code, frames)`` in ``keys`` holds key ``code`` for the first ``frames`` frames.
    ``assets`` is an absolute directory (it must exist at that path on every worker) or None.
    """

    kind: str
    name: str
    dt: int
    settings: tuple[Setting, ...] = ()
    keys: tuple[tuple[int, int], ...] = ()
    assets: str | None = None
    size: tuple[int, int] | None = None

    def to_json(self) -> dict:
        out = {
            "kind": self.kind,
            "name": self.name,
            "dt": self.dt,
            "settings": [[cid, value] for cid, value in self.settings],
            "keys": [[code, frames] for code, frames in self.keys],
            "assets": self.assets,
        }
        if self.size is not None:
            out["size"] = list(self.size)
        return out


@dataclass(frozen=True)
class Combination:
    """One point of a sweep: its folder (``""`` = DIR itself, without ``--sweep``)."""

    name: str
    scene: SceneSpec
    sweep: tuple[Setting, ...] = ()


@dataclass(frozen=True)
class Chunk:
    """Frames ``first`` .. ``last`` (1-based, inclusive) of one combination."""

    combination: str
    scene: SceneSpec
    first: int
    last: int

    @property
    def frames(self) -> range:
        return range(self.first, self.last + 1)

    def __len__(self) -> int:
        return self.last - self.first + 1


def _value_text(value: bool | str) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    return value


def combination_name(sweep: Sequence[Setting]) -> str:
    """``lighting=false,texture=earth``: the folder of one combination.  Characters other
    than letters, digits and ``._-`` are percent-encoded, so every name is one safe path
    component and distinct combinations get distinct names."""
    parts = [f"{quote(cid, safe='')}={quote(_value_text(v), safe='')}" for cid, v in sweep]
    return ",".join(parts)


def expand_sweeps(
    base: SceneSpec, sweeps: Sequence[tuple[str, Sequence[bool | str]]]
) -> list[Combination]:
    """The cartesian product of the sweeps (first sweep varies slowest).  Each combination's
    scene has the base settings followed by its sweep values."""
    if not sweeps:
        return [Combination("", base)]
    ids = [cid for cid, _ in sweeps]
    out = []
    for values in itertools.product(*(vals for _, vals in sweeps)):
        sweep = tuple(zip(ids, values, strict=True))
        scene = replace(base, settings=base.settings + sweep)
        out.append(Combination(combination_name(sweep), scene, sweep))
    return out


def default_chunk_size(frames_to_render: int, workers: int) -> int:
    """About two chunks per worker (each chunk pays one page load and a fast-forward), at most
    ``MAX_DEFAULT_CHUNK`` frames."""
    if frames_to_render <= 0:
        return 1
    per = math.ceil(frames_to_render / (2 * max(workers, 1)))
    return max(1, min(per, MAX_DEFAULT_CHUNK))


def chunk_frames(
    combination: Combination, frames: Iterable[int], size: int
) -> list[Chunk]:
    """Split ``frames`` (1-based, any order) into chunks of at most ``size`` consecutive
    frames; a gap (a frame kept by ``--resume``) always starts a new chunk."""
    if size < 1:
        raise ValueError(f"chunk size must be at least 1, got {size}")
    ordered = sorted(set(frames))
    chunks: list[Chunk] = []
    run: list[int] = []
    for frame in ordered:
        if run and (frame != run[-1] + 1 or len(run) == size):
            chunks.append(Chunk(combination.name, combination.scene, run[0], run[-1]))
            run = []
        run.append(frame)
    if run:
        chunks.append(Chunk(combination.name, combination.scene, run[0], run[-1]))
    return chunks
