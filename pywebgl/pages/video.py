"""Video files as a ``<video>`` element shows them: metadata and RGBA frames, by PyAV.

PyAV (the optional ``video`` extra, ``pip install 'pywebgl[video]'``; its wheels bundle FFmpeg)
demuxes and decodes; this module turns that into what the Node side's ``HTMLVideoElement``
needs (``node/lib/page/video.js``, over the bridge: ``pywebgl/bridge/videos.py``):

* :class:`VideoInfo` -- the natural size (``videoWidth``/``videoHeight``: the coded size
  stretched by the sample aspect ratio, then turned by the rotation the container records),
  the duration and the presentation time of every frame, in seconds;
* :meth:`VideoDecoder.frame` -- frame ``i`` as a ``(height, width, 4)`` ``uint8`` array: rows
  top-down, straight alpha (opaque unless the stream carries an alpha plane: VP8/VP9 in WebM
  with ``ALPHA_MODE=1``, decoded by libvpx, which reads the alpha side data FFmpeg's own VP8
  decoder drops).

Frames are decoded forward from the last one decoded, or from the keyframe before the wanted
one after a seek back (or far ahead); converted frames stay in a cache bounded in bytes, so a
looping short video is decoded once.  ``python3 -m pywebgl.pages.video FILE`` prints the info
as JSON.
"""

from __future__ import annotations

import json
import sys
from collections import OrderedDict
from collections.abc import Iterator
from dataclasses import asdict, dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np

INSTALL_HINT = "pip install 'pywebgl[video]'"
CACHE_BYTES = 256 << 20  # converted frames kept per file
MAX_PIXELS = 8192 * 8192  # a natural size past this (MAX_TEXTURE_SIZE squared) is refused
SEEK_AHEAD = 48  # frames decoded forward before a seek to the wanted frame's keyframe is cheaper


class VideoError(Exception):
    """A file that cannot be played: missing, not a video, or PyAV not installed."""


def missing_decoder() -> str | None:
    """Why videos cannot be decoded here (the pip extra to install), or None when they can."""
    try:
        import av  # noqa: F401
    except ImportError:
        return f"video decoding needs PyAV: {INSTALL_HINT}"
    return None


@dataclass
class VideoInfo:
    """What a media element knows once it has the metadata (HTML "HAVE_METADATA")."""

    width: int
    height: int
    duration: float
    times: list[float] = field(default_factory=list)
    alpha: bool = False
    codec: str = ""

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


def _natural_size(width: int, height: int, sar: Fraction | None, rotation: int) -> tuple[int, int]:
    # Non-square samples widen (or heighten) the picture to its display aspect ratio, as
    # browsers size the natural video (the larger dimension grows; never shrunk).
    if sar is not None and sar > 0 and sar != 1:
        if sar > 1:
            width = max(1, round(width * sar))
        else:
            height = max(1, round(height / sar))
    if rotation % 180:
        width, height = height, width
    return width, height


class VideoDecoder:
    """One open video file (see the module doc)."""

    def __init__(self, path: str, cache_bytes: int = CACHE_BYTES) -> None:
        reason = missing_decoder()
        if reason is not None:
            raise VideoError(reason)
        import av

        self._av = av
        try:
            self._container = av.open(str(path))
        except (OSError, av.error.FFmpegError) as exc:
            raise VideoError(f"cannot open {path}: {exc}") from None
        if not self._container.streams.video:
            self._container.close()
            raise VideoError(f"{path}: no video stream")
        self._stream = self._container.streams.video[0]
        self._path = str(path)
        self._cache: OrderedDict[int, np.ndarray] = OrderedDict()
        self._cache_bytes = int(cache_bytes)
        self._frames: Iterator[Any] | None = None
        self._next = 0  # index of the frame the running decode yields next
        try:
            self.info = self._read_info()
        except VideoError:
            self.close()
            raise
        except (av.error.FFmpegError, ValueError) as exc:
            self.close()
            raise VideoError(f"{path}: {exc}") from None

    # -- metadata -------------------------------------------------------------------------
    def _read_info(self) -> VideoInfo:
        stream = self._stream
        tb = stream.time_base or Fraction(1, 1000)
        pts = sorted({p.pts for p in self._container.demux(stream) if p.pts is not None and p.size})
        if not pts:
            raise VideoError(f"{self._path}: the video stream has no frames")
        self._pts = pts
        self._index = {p: i for i, p in enumerate(pts)}
        times = [float(p * tb) for p in pts]
        name = stream.codec_context.name
        alpha = name in ("vp8", "vp9") and str(stream.metadata.get("ALPHA_MODE", "")) == "1"
        self._codec = self._make_codec(name, alpha)
        self._alpha = alpha
        # the first frame tells the rotation (FFmpeg exports the container's display matrix
        # as frame side data) and the coded size
        first = self._decode_from(0)
        frame = next(first, None)
        if frame is None:
            raise VideoError(f"{self._path}: no frame could be decoded")
        self._rotation = int(round(getattr(frame, "rotation", 0) or 0)) % 360
        sar = stream.sample_aspect_ratio or getattr(frame, "sample_aspect_ratio", None)
        self._size = _natural_size(frame.width, frame.height, sar, self._rotation)
        if self._size[0] * self._size[1] > MAX_PIXELS:
            raise VideoError(f"{self._path}: {self._size[0]}x{self._size[1]} is too large")
        self._frames, self._next = first, 1
        self._remember(0, self._convert(frame))
        duration = None
        if self._container.duration:
            duration = self._container.duration / 1_000_000
        elif stream.duration:
            duration = float(stream.duration * tb)
        if not duration or duration < times[-1]:
            step = times[-1] - times[-2] if len(times) > 1 else 1 / float(stream.average_rate or 25)
            duration = times[-1] + step
        return VideoInfo(self._size[0], self._size[1], float(duration), times, alpha, name)

    def _make_codec(self, name: str, alpha: bool) -> Any:
        if alpha:
            # libvpx merges the alpha plane that WebM stores as block side data
            codec = self._av.CodecContext.create("libvpx" if name == "vp8" else "libvpx-vp9", "r")
        else:
            codec = self._stream.codec_context
            codec.thread_type = "AUTO"
        return codec

    # -- decoding -------------------------------------------------------------------------
    def _decode_from(self, index: int) -> Iterator[Any]:
        """Decoded frames from the keyframe at or before frame ``index``."""
        self._container.seek(self._pts[index], stream=self._stream, backward=True)
        self._codec.flush_buffers()
        return self._generate()

    def _generate(self) -> Iterator[Any]:
        for packet in self._container.demux(self._stream):
            yield from self._codec.decode(packet if packet.size else None)

    def _position(self, frame: Any, fallback: int) -> int:
        if frame.pts is not None and frame.pts in self._index:
            return self._index[frame.pts]
        return fallback

    def frame(self, index: int) -> np.ndarray:
        """Frame ``index`` (0-based, presentation order) as RGBA rows top-down."""
        index = min(max(int(index), 0), len(self._pts) - 1)
        cached = self._cache.get(index)
        if cached is not None:
            self._cache.move_to_end(index)
            return cached
        if self._frames is None or index < self._next or index - self._next > SEEK_AHEAD:
            self._frames, self._next = self._decode_from(index), -1
        last = None
        for frame in self._frames:
            position = self._position(frame, self._next if self._next >= 0 else index)
            self._next = position + 1
            if position < index:
                continue
            last = frame
            break
        if last is None:  # the stream ended before it: show the last frame decoded anywhere
            self._frames = None
            if self._cache:
                return next(reversed(self._cache.values()))
            raise VideoError(f"{self._path}: frame {index} could not be decoded")
        return self._remember(index, self._convert(last))

    def _convert(self, frame: Any) -> np.ndarray:
        width, height = self._size
        if self._rotation % 180:
            width, height = height, width
        rgba = frame.to_ndarray(format="rgba", width=width, height=height)
        if not self._alpha:
            rgba[..., 3] = 255
        # the display matrix turns the picture counter-clockwise by `rotation` degrees
        turns = (self._rotation // 90) % 4
        if turns:
            rgba = np.rot90(rgba, k=turns)
        return np.ascontiguousarray(rgba, dtype=np.uint8)

    def _remember(self, index: int, rgba: np.ndarray) -> np.ndarray:
        self._cache[index] = rgba
        total = sum(a.nbytes for a in self._cache.values())
        while total > self._cache_bytes and len(self._cache) > 1:
            _, dropped = self._cache.popitem(last=False)
            total -= dropped.nbytes
        return rgba

    def close(self) -> None:
        self._cache.clear()
        self._frames = None
        try:
            self._container.close()
        except Exception:  # noqa: BLE001 - closing a broken file must not raise
            pass


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        print("usage: python3 -m pywebgl.pages.video FILE", file=sys.stderr)
        return 2
    try:
        decoder = VideoDecoder(args[0])
    except VideoError as exc:
        print(f"pywebgl: error: {exc}", file=sys.stderr)
        return 1
    info = decoder.info.as_dict()
    decoder.close()
    print(json.dumps(info))
    return 0


if __name__ == "__main__":
    sys.exit(main())
