"""Video files decode to what a ``<video>`` shows (pywebgl/pages/video.py, the bridge's
``-15`` operation): natural size, frame times, RGBA frames in any order, alpha, and clear
errors.  The videos are made here with PyAV; without it (the ``video`` extra) the decoding
tests skip and the refusal names the extra."""

from __future__ import annotations

import json
import sys
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from pywebgl.bridge.videos import Videos
from pywebgl.bridge.wire import Pixels
from pywebgl.pages import video
from pywebgl.webgl.color_spaces import convert_from_srgb

RED, BLUE, GREEN = (255, 0, 0), (0, 0, 255), (0, 255, 0)
# lossy codecs at a high bit rate on flat colour blocks: a few levels off at most
TOLERANCE = 8


def left_colour(k: int) -> tuple[int, int, int]:
    return RED if k % 2 == 0 else BLUE


def make_video(path: Path, codec: str, pix_fmt: str, frames: int = 6, size=(32, 16),
               sar: Fraction | None = None, alpha: bool = False) -> Path:
    """Frame k: the left half red (k even) or blue (k odd), the right half green (transparent
    with `alpha`), at 10 frames per second."""
    av = pytest.importorskip("av", reason="needs PyAV: pip install 'pywebgl[video]'")
    w, h = size
    options = {"auto-alt-ref": "0"} if alpha else {}
    with av.open(str(path), "w") as container:
        stream = container.add_stream(codec, rate=10, options=options)
        stream.width, stream.height, stream.pix_fmt = w, h, pix_fmt
        stream.bit_rate = 2_000_000
        if sar is not None:
            stream.codec_context.sample_aspect_ratio = sar
        if alpha:
            stream.metadata["ALPHA_MODE"] = "1"
        for k in range(frames):
            rgba = np.zeros((h, w, 4), np.uint8)
            rgba[:, : w // 2] = (*left_colour(k), 255)
            rgba[:, w // 2 :] = (*GREEN, 0 if alpha else 255)
            frame = av.VideoFrame.from_ndarray(rgba, format="rgba").reformat(format=pix_fmt)
            frame.pts = k
            for packet in stream.encode(frame):
                container.mux(packet)
        for packet in stream.encode():
            container.mux(packet)
    return path


def assert_colour(pixel: np.ndarray, rgb: tuple[int, int, int], alpha: int = 255) -> None:
    assert np.abs(pixel[:3].astype(int) - rgb).max() <= TOLERANCE, (pixel, rgb)
    assert pixel[3] == alpha


@pytest.fixture(scope="module")
def webm(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return make_video(tmp_path_factory.mktemp("video") / "six.webm", "libvpx", "yuv420p")


def test_metadata_gives_the_size_the_duration_and_every_frame_time(webm: Path) -> None:
    decoder = video.VideoDecoder(str(webm))
    info = decoder.info
    assert (info.width, info.height, info.codec, info.alpha) == (32, 16, "vp8", False)
    assert info.times == pytest.approx([0.0, 0.1, 0.2, 0.3, 0.4, 0.5])
    assert info.duration == pytest.approx(0.6)
    decoder.close()


def test_frames_decode_in_any_order_top_down_and_opaque(webm: Path) -> None:
    decoder = video.VideoDecoder(str(webm), cache_bytes=1)  # no cache: every frame decoded
    for k in [0, 5, 1, 4, 2, 3, 0]:  # forward, back (a seek), forward again
        frame = decoder.frame(k)
        assert frame.shape == (16, 32, 4) and frame.dtype == np.uint8
        assert_colour(frame[8, 4], left_colour(k))
        assert_colour(frame[8, 28], GREEN)
    assert_colour(decoder.frame(99)[8, 4], left_colour(5))  # clamped to the last frame
    decoder.close()


def test_non_square_samples_widen_the_natural_size(tmp_path: Path) -> None:
    path = make_video(tmp_path / "wide.mp4", "libx264", "yuv420p", frames=2, sar=Fraction(2, 1))
    decoder = video.VideoDecoder(str(path))
    assert (decoder.info.width, decoder.info.height) == (64, 16)
    frame = decoder.frame(1)
    assert frame.shape == (16, 64, 4)
    assert_colour(frame[8, 8], BLUE)
    assert_colour(frame[8, 56], GREEN)
    decoder.close()


def test_vp8_alpha_is_kept_straight(tmp_path: Path) -> None:
    path = make_video(tmp_path / "alpha.webm", "libvpx", "yuva420p", frames=2, alpha=True)
    decoder = video.VideoDecoder(str(path))
    assert decoder.info.alpha
    frame = decoder.frame(0)
    assert_colour(frame[8, 4], RED, alpha=255)
    assert frame[8, 28, 3] == 0
    decoder.close()


def test_files_that_do_not_play_raise_video_error(tmp_path: Path) -> None:
    pytest.importorskip("av", reason="needs PyAV: pip install 'pywebgl[video]'")
    with pytest.raises(video.VideoError, match="cannot open"):
        video.VideoDecoder(str(tmp_path / "missing.mp4"))
    not_video = tmp_path / "text.webm"
    not_video.write_text("not a video")
    with pytest.raises(video.VideoError):
        video.VideoDecoder(str(not_video))


def test_without_pyav_the_reason_names_the_extra(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setitem(sys.modules, "av", None)  # `import av` raises ImportError
    assert "pip install 'pywebgl[video]'" in (video.missing_decoder() or "")
    with pytest.raises(video.VideoError, match=r"pywebgl\[video\]"):
        video.VideoDecoder(str(tmp_path / "any.mp4"))
    assert Videos().handle("support", None) == {"ok": False, "reason": video.missing_decoder()}


def test_the_bridge_operation_opens_reads_frames_and_closes(webm: Path) -> None:
    videos = Videos()
    assert videos.handle("support", None) == {"ok": True, "reason": ""}
    info = videos.handle("open", str(webm))
    assert info["width"] == 32 and len(info["times"]) == 6
    pixels = videos.handle("frame", [info["id"], 3])
    assert isinstance(pixels, Pixels) and pixels.meta == {"w": 32, "h": 16}
    assert_colour(pixels.data[8, 4], BLUE)
    assert "error" in videos.handle("open", str(webm.with_name("nope.webm")))
    assert videos.handle("close", info["id"]) is None
    assert "error" in videos.handle("frame", [info["id"], 0])


def test_elements_opening_the_same_file_share_one_decoder(webm: Path) -> None:
    videos = Videos()
    first = videos.handle("open", str(webm))
    second = videos.handle("open", str(webm))
    assert first["id"] != second["id"]
    assert videos._open[first["id"]][1] is videos._open[second["id"]][1]
    videos.handle("close", first["id"])
    assert_colour(videos.handle("frame", [second["id"], 1]).data[8, 4], BLUE)  # still open
    videos.handle("close", second["id"])
    assert videos._files == {}


def test_the_command_prints_the_info_or_one_error_line(webm: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert video.main([str(webm)]) == 0
    assert json.loads(capsys.readouterr().out)["times"] == pytest.approx([0.0, 0.1, 0.2, 0.3, 0.4, 0.5])
    assert video.main([str(webm.with_name("nope.webm"))]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("pywebgl: error: cannot open")


def test_display_p3_unpacking_moves_named_colours_where_the_suite_expects() -> None:
    # conformance js/webgl-test-utils.js namedColorInColorSpace: the sRGB primaries in P3
    rgba = np.array([[[255, 0, 0, 255], [0, 255, 0, 128], [255, 255, 255, 0]]], np.uint8)
    p3 = convert_from_srgb(rgba, "display-p3")
    assert p3.tolist() == [[[234, 51, 35, 255], [117, 251, 76, 128], [255, 255, 255, 0]]]
    assert convert_from_srgb(rgba, "srgb") is rgba
