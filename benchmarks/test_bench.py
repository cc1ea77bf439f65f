"""Checks of the lesson benchmark and its Mesa adapter: ``python3 -m pytest -q benchmarks``."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

import bench_lessons  # noqa: E402
from mgl_backend import translate_glsl  # noqa: E402

FS = """
  #ifdef GL_ES
  precision highp float;
  #endif
  precision mediump float;
  varying vec2 vTextureCoord;
  uniform sampler2D uSampler;
  uniform float texture;
  void main(void) {
    gl_FragColor = texture2D(uSampler, vTextureCoord) * texture;
  }
"""

VS = """#version 100
  attribute vec3 aVertexPosition;
  varying vec2 vTextureCoord;
  void main(void) { vTextureCoord = aVertexPosition.xy; gl_Position = vec4(aVertexPosition, 1.0); }
"""


def test_translate_fragment_shader() -> None:
    out = translate_glsl(FS, "fragment")
    assert out.startswith("#version 330 core\nout vec4 pywebgl_FragColor;\n")
    assert "precision" not in out
    assert re.search(r"\bin vec2 vTextureCoord;", out)
    assert "texture(uSampler, vTextureCoord) * pywebgl_texture" in out
    assert not re.search(r"\bgl_FragColor", out) and "varying" not in out


def test_translate_vertex_shader() -> None:
    out = translate_glsl(VS, "vertex")
    assert out.startswith("#version 330 core\n") and "#version 100" not in out
    assert "in vec3 aVertexPosition;" in out and "out vec2 vTextureCoord;" in out
    assert "pywebgl_FragColor" not in out


def test_scene_names() -> None:
    assert bench_lessons.check_scene_name("9") == "lesson09"
    assert bench_lessons.check_scene_name("lesson13") == "lesson13"
    assert bench_lessons.check_scene_name("layers") == "layers"
    with pytest.raises(Exception, match="unknown scene"):
        bench_lessons.check_scene_name("lesson17")


def test_run_without_mesa(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    rc = bench_lessons.main(["--frames", "1", "--warmup", "1", "--scenes", "lesson01",
                             "--no-mesa", "--save-dir", str(tmp_path)])  # fmt: skip
    out = capsys.readouterr().out
    assert rc == 0
    assert "Mesa comparison skipped: --no-mesa given" in out
    row = next(line for line in out.splitlines() if line.startswith("lesson01  pywebgl"))
    fps, ms = (float(v) for v in row.split()[2:4])
    assert fps > 0 and ms == pytest.approx(1000 / fps, rel=1e-2)
    assert (tmp_path / "lesson01-pywebgl.png").is_file()


def test_mesa_matches_pywebgl(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    reason = bench_lessons.mesa_available()
    if reason:
        pytest.skip(reason)
    bench_lessons.main(["--frames", "1", "--warmup", "1", "--scenes", "lesson05",
                        "--drivers", "llvmpipe", "--save-dir", str(tmp_path)])  # fmt: skip
    out = capsys.readouterr().out
    if "llvmpipe: comparison skipped" in out:
        pytest.skip(out)
    row = next(line for line in out.splitlines() if line.strip().startswith("llvmpipe "))
    match = float(row.split()[-1].rstrip("%")) / 100
    assert match >= 0.99, row


def test_every_lesson_runs_on_llvmpipe(tmp_path: Path) -> None:
    """The adapter runs all 16 lessons and the layers page without a GL error."""
    reason = bench_lessons.mesa_available()
    if reason:
        pytest.skip(reason)
    ns = bench_lessons.argparse.Namespace(
        frames=1, warmup=1, assets=None, save_dir=str(tmp_path), lp_threads=0,
        scenes=[f"lesson{n:02d}" for n in range(1, 17)] + ["layers"],
    )  # fmt: skip
    doc = bench_lessons.run_mesa("llvmpipe", ns, ns.scenes)
    if doc.get("skipped"):
        pytest.skip(doc["skipped"])
    assert [r["scene"] for r in doc["results"]] == ns.scenes
    for r in doc["results"]:
        assert r["error"] == "" and r["gl_error"] == 0, r
        assert (tmp_path / f"{r['scene']}-llvmpipe.png").is_file()


def test_rounds_pool_frame_times():
    a = [bench_lessons.SceneResult("lesson01", "pywebgl", wall_ms=[1.0, 2.0], cpu_ms=[1.0, 2.0])]
    b = [bench_lessons.SceneResult("lesson01", "pywebgl", wall_ms=[9.0], cpu_ms=[9.0])]
    merged = bench_lessons.merge_rounds(a, b)
    assert merged[0].wall_ms == [1.0, 2.0, 9.0] and merged[0].ms == 2.0
    def doc(wall: float, cpu: float) -> dict:
        return {"driver": "softpipe", "results": [{"scene": "lesson01", "wall_ms": [wall],
                                                    "cpu_ms": [cpu]}]}  # fmt: skip

    doc_a, doc_b = doc(3.0, 3.0), doc(5.0, 4.0)
    out = bench_lessons.add_mesa_results(doc_a, doc_b)
    assert out["results"][0]["wall_ms"] == [3.0, 5.0] and out["results"][0]["cpu_ms"] == [3.0, 4.0]
    # scene by scene: another scene's worker appends; a skipped worker adds nothing
    other = {"driver": "softpipe", "results": [{"scene": "lesson02", "wall_ms": [7.0],
                                                "cpu_ms": [7.0]}]}  # fmt: skip
    out = bench_lessons.add_mesa_results(out, other)
    assert [r["scene"] for r in out["results"]] == ["lesson01", "lesson02"]
    assert bench_lessons.add_mesa_results(out, {"driver": "softpipe", "skipped": "x"}) is out
    assert bench_lessons.add_mesa_results(None, other) is other


def test_extra_scene_names_and_llvmpipe_runs() -> None:
    assert bench_lessons.check_scene_name("blend") == "blend"
    assert bench_lessons.check_scene_name("drawcalls") == "drawcalls"
    ns = bench_lessons.argparse.Namespace(drivers=["llvmpipe", "softpipe"], lp_threads=[0, 2])
    assert bench_lessons.mesa_runs(ns) == [("llvmpipe", "llvmpipe", 0),
                                           ("lp-2thr", "llvmpipe", 2),
                                           ("softpipe", "softpipe", 0)]  # fmt: skip


def test_tiny_quads_draw_their_colours() -> None:
    """Each of the draw-call scene's draws lands its own 2x2 quad: quad k=1 (column 1, row 0)
    has colour (1/7, 1/5, 1/3) at alpha 0.75 added to black, in 8-bit unorm."""
    from scene_tiny_quads import QuadScene

    from pywebgl import Canvas

    gl = Canvas(500, 500).getContext("webgl", {"antialias": False,
                                               "preserveDrawingBuffer": True})  # fmt: skip
    scene = QuadScene(gl)
    scene.bind()
    scene.draw_quads(3)
    buf = np.zeros((500, 500, 4), np.uint8)
    gl.readPixels(0, 0, 500, 500, gl.RGBA, gl.UNSIGNED_BYTE, buf)
    assert gl.getError() == gl.NO_ERROR
    lit = np.argwhere(buf[..., 3] > 0)
    assert len(lit) == 3 * 4  # three quads of 2x2 pixels
    # quad 1's lower-left pixel: x = (-0.98 + 0.049 + 1) * 250, y = (-0.98 + 1) * 250
    x, y = int((-0.98 + 0.049 + 1) * 250 + 0.5), int(0.02 * 250 + 0.5)
    want = np.round(np.array([1 / 7, 1 / 5, 1 / 3, 0.75]) * 0.75 * 255)  # SRC_ALPHA, ONE
    assert np.abs(buf[y, x].astype(int) - want).max() <= 1, (buf[y, x], want)
