"""``pywebgl batch PAGE.html``: frames of an HTML page run through the JavaScript runtime.

Frame ``i`` must be pixel-identical to the capture of ``pywebgl js PAGE --scenario S`` with
``S = scenario_for_frame(scene, i)`` (the --set values, the held keys, i frames of dt), and
the hashes must not depend on the executor or the chunking.  The fixture page needs only
Node; the two original lesson pages need ../shared (skipped without it) and, for the
LocalCluster, the batch extra.

Bridge processes run with ``PYWEBGL_COMPILED=0``, as in tests/js: the NumPy path gives the
same pixels as the compiled kernels and spares each process the Numba start-up.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pywebgl.batch.page_source import scenario_for_frame
from pywebgl.batch.plan import SceneSpec
from tests.batch.batch_helpers import hashes, pixel_hash, pixels, run

ROOT = Path(__file__).resolve().parents[2]
FIXTURE = ROOT / "node" / "test" / "fixtures" / "triangle.html"
LESSON_PAGES = Path(os.environ.get("PYWEBGL_SHARED", ROOT.parent / "shared")) / "webgl-lessons"

pytestmark = [
    pytest.mark.skipif(shutil.which("node") is None, reason="needs Node.js (`node` on PATH)"),
    pytest.mark.skipif(
        not (ROOT / "node" / "node_modules" / "jsdom").is_dir(),
        reason="needs node/node_modules (run `cd node && npm ci`)",
    ),
]


@pytest.fixture(autouse=True)
def _quick_bridge(monkeypatch) -> None:
    monkeypatch.setenv("PYWEBGL_COMPILED", "0")  # inherited by Node, its bridge, dask workers


def lesson_page(number: int) -> Path:
    page = LESSON_PAGES / f"lesson{number:02d}" / "index.html"
    if not page.is_file():
        pytest.skip(f"needs the original lesson pages in ../shared (not found at {page})")
    return page


def js_capture(page: Path, actions: list[dict], tmp: Path) -> np.ndarray:
    """The capture ``pywebgl js PAGE --scenario`` writes for ``actions`` (one capture)."""
    tmp.mkdir(parents=True, exist_ok=True)
    scenario = tmp / "scenario.json"
    scenario.write_text(json.dumps(actions))
    done = subprocess.run(
        [sys.executable, "-m", "pywebgl", "js", str(page), "--scenario", str(scenario),
         "--out", str(tmp)],
        cwd=ROOT, capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    (written,) = done.stdout.split()
    return pixels(Path(written))


def test_the_scenario_of_frame_i_sets_holds_keys_and_steps_i_frames() -> None:
    scene = SceneSpec("page", "/p.html", 20, (("lighting", False), ("ambientR", "0.5")), ((38, 2),))
    assert scenario_for_frame(scene, 4) == [
        {"do": "set", "id": "lighting", "prop": "checked", "value": False},
        {"do": "set", "id": "ambientR", "prop": "value", "value": "0.5"},
        {"do": "keydown", "keyCode": 38, "key": ""},
        {"do": "frames", "count": 2, "dt": 20},
        {"do": "keyup", "keyCode": 38, "key": ""},
        {"do": "frames", "count": 2, "dt": 20},
        {"do": "capture", "tag": "frame-000004"},
    ]
    # a key held for more frames than are run is never released
    assert scenario_for_frame(SceneSpec("page", "/p.html", 16, (), ((32, 5),)), 1) == [
        {"do": "keydown", "keyCode": 32, "key": ""},
        {"do": "frames", "count": 1, "dt": 16},
        {"do": "capture", "tag": "frame-000001"},
    ]


def test_frame_i_is_pixel_identical_to_pywebgl_js(tmp_path: Path, capsys) -> None:
    out_dir = tmp_path / "batch"
    argv = ["batch", str(FIXTURE), "--frames", "3", "--dt", "100", "--set", "textured=true",
            "--key", "32:2", "--workers", "0", "--chunk", "2", "--out", str(out_dir), "-q"]
    status, out, err = run(capsys, *argv)
    assert status == 0, err
    got = hashes(out_dir)
    assert sorted(got) == [("", 1), ("", 2), ("", 3)]
    assert len(set(got.values())) == 3  # the triangle moves with the fake clock
    scene = SceneSpec("page", str(FIXTURE), 100, (("textured", True),), ((32, 2),))
    for frame in (1, 3):
        expected = js_capture(FIXTURE, scenario_for_frame(scene, frame), tmp_path / f"js{frame}")
        path = out_dir / f"frame-{frame:06d}.png"
        np.testing.assert_array_equal(pixels(path), expected)
        assert pixel_hash(path) == got[("", frame)]


def test_resume_renders_the_missing_frames_of_a_page(tmp_path: Path, capsys) -> None:
    argv = ["batch", str(FIXTURE), "--frames", "3", "--dt", "50", "--workers", "0",
            "--out", str(tmp_path), "-q"]  # fmt: skip
    assert run(capsys, *argv)[0] == 0
    first = hashes(tmp_path)
    (tmp_path / "frame-000002.png").unlink()
    status, out, err = run(capsys, *argv, "--resume")
    assert status == 0, err
    assert "(2 kept, 1 rendered" in out
    assert hashes(tmp_path) == first


@pytest.mark.parametrize(
    ("argv", "status", "message"),
    [
        (["nothing-here.html"], 2, "no such page 'nothing-here.html'"),
        ([str(FIXTURE), "--assets", "."], 2, "--assets does not apply to a page"),
        ([str(FIXTURE), "--size", "0x5"], 2, "--size expects WxH"),
        (["lesson05", "--size", "64x64"], 2, "--size applies to a PAGE.html only"),
        ([str(FIXTURE), "--sweep", "textured=true,TRUE"], 2, "--sweep textured: a value is listed twice"),
        ([str(FIXTURE), "--set", "nosuch=1"], 1,
         'the page failed: set: the page has no element with id "nosuch"'),
    ],
)  # fmt: skip
def test_page_mistakes_are_one_line(tmp_path: Path, capsys, argv, status, message) -> None:
    got, out, err = run(capsys, "batch", *argv, "--frames", "2", "--workers", "0",
                        "--out", str(tmp_path / "out"), "-q")  # fmt: skip
    assert got == status
    assert f"pywebgl: error: {message}" in err
    assert "Traceback" not in err
    assert not (tmp_path / "out" / "batch.json").exists()


@pytest.mark.parametrize(
    ("number", "options", "frames"),
    [
        (5, [], 4),  # an <img> texture, loaded before the first frame
        (7, ["--key", "38:2", "--sweep", "lighting=true,false"], 3),  # keys and a checkbox
    ],
)
def test_lesson_pages_hash_the_same_on_a_local_cluster(
    tmp_path: Path, capsys, number: int, options: list[str], frames: int
) -> None:
    pytest.importorskip("distributed", reason="needs the batch extra: pip install 'pywebgl[batch]'")
    page = lesson_page(number)
    argv = ["batch", str(page), "--frames", str(frames), *options, "-q"]
    serial, cluster = tmp_path / "serial", tmp_path / "cluster"
    status, _, err = run(capsys, *argv, "--workers", "0", "--out", str(serial))
    assert status == 0, err
    status, out, err = run(capsys, *argv, "--workers", "2", "--chunk", "2", "--out", str(cluster))
    assert status == 0, err
    assert "rendered on 2 workers" in out
    got = hashes(cluster)
    assert len(got) == frames * (2 if "--sweep" in options else 1)
    assert got == hashes(serial)
    for (combo, frame), sha in got.items():
        assert pixel_hash(cluster / combo / f"frame-{frame:06d}.png") == sha
    # the last frame (fast-forwarded to on the cluster) is what `pywebgl js` captures
    combo = "lighting=false" if "--sweep" in options else ""
    settings = (("lighting", False),) if combo else ()
    keys = ((38, 2),) if "--key" in options else ()
    scene = SceneSpec("page", str(page.resolve()), 16, settings, keys)
    expected = js_capture(page, scenario_for_frame(scene, frames), tmp_path / "js")
    np.testing.assert_array_equal(pixels(cluster / combo / f"frame-{frames:06d}.png"), expected)


def test_a_page_session_reports_errors_and_goes_on(tmp_path: Path) -> None:
    from pywebgl.pages.session import PageSession, PageSessionError

    with pytest.raises(PageSessionError, match="no such file"):
        PageSession(tmp_path / "missing.html")
    with PageSession(FIXTURE) as session:
        assert session.page_errors == []
        with pytest.raises(PageSessionError, match='unknown action "jump"'):
            session.run({"do": "jump"})
        assert session.run({"do": "frames", "count": 2, "dt": 250}) == 1_000_500
        shot = session.capture()
        assert shot.shape == (64, 64, 4) and shot.dtype == np.uint8
        assert shot[0, 0].tolist() == [51, 51, 51, 255]  # the clear colour, rows top-down
        assert shot[12, 32].tolist() == [51, 51, 51, 255]  # the apex moved right by 0.5
    with pytest.raises(PageSessionError, match="closed"):
        session.capture()
