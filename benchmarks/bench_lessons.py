"""Benchmark the Learning WebGL lesson scenes at 500x500, on pywebgl and on Mesa (not a test).

    python3 benchmarks/bench_lessons.py [--frames N] [--warmup W] [--scenes NAME ...]
                                        [--assets DIR] [--no-mesa] [--drivers llvmpipe softpipe]
                                        [--lp-threads T ...] [--save-dir DIR]

Every scene runs the lesson's own page code (``pywebgl.lessons.lessonNN.Page`` under
:class:`pywebgl.lessons.host.LessonHost`, 16 ms per frame on the host's fake clock); each
frame is one animation-frame step followed by a full
``gl.readPixels(0, 0, 500, 500, RGBA, UNSIGNED_BYTE)``.  Scenes: ``lessonNN`` (1-16) and
``layers`` (``benchmarks/scene_layers.py``: ten textured full-canvas quads, depth-tested, back
to front), ``blend`` (``scene_blend_layers.py``: four full-canvas textured quads, alpha-blended:
fill-bound) and ``drawcalls`` (``scene_tiny_quads.py``: 1,000 draws of a 2x2-pixel quad:
draw-call-bound).  Warm-up frames are excluded; the figures are medians over ``--frames`` frames.

Per scene and backend it prints frames per second and ms per frame (median wall clock), the
median CPU time of the process per frame (steadier when other processes share the CPU),
fragment counts and ns per shaded fragment.  pywebgl's counts come from the software
renderer's ``stats`` (``fragments_shaded``: fragment-shader lanes, including the helper lanes
of 2x2 quads where derivatives are needed; ``fragments_rasterized``: fragments covered before
the early-depth resolve).  Mesa's count is GL_FRAGMENT_SHADER_INVOCATIONS
(ARB_pipeline_statistics_query) measured on the last warm-up frame.

With moderngl and Mesa's EGL driver available, each Mesa driver (llvmpipe, softpipe) runs the
same scenes in a subprocess (the Gallium driver is chosen per process by GALLIUM_DRIVER),
through ``benchmarks/mgl_backend.py``: the unmodified lesson code drawing on a Mesa context.
The run goes scene by scene - pywebgl, then a worker per driver for that scene - so the two
sides of a ratio are measured close together in time.
The table shows pywebgl's fps as a ratio to each driver's, and "match": the fraction of pixels
of the last frame within 4/255 of pywebgl's in every channel (both PNGs are saved in
``--save-dir``).  Without moderngl/Mesa a line says the comparison was skipped and why.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

# One core, like the Mesa drivers it is compared with (llvmpipe runs with LP_NUM_THREADS=0):
# NumPy's BLAS would otherwise spread the large matrix products of some vertex shaders
# (lesson 16's laptop) over every core.  Must be set before NumPy loads its BLAS.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
for p in (str(ROOT), str(HERE)):
    if p not in sys.path:
        sys.path.insert(0, p)

W = H = 500
DT_MS = 16
DEFAULT_SCENES = ["lesson13", "layers", "blend", "drawcalls", "lesson09", "lesson01", "lesson07",
                  "lesson11"]  # fmt: skip
#: Benchmark pages beside the lessons: scene name -> module in benchmarks/
EXTRA_SCENES = {"layers": "scene_layers", "blend": "scene_blend_layers",
                "drawcalls": "scene_tiny_quads"}  # fmt: skip
MESA_DRIVERS = ("llvmpipe", "softpipe")
DESCRIPTIONS = {
    "lesson01": "triangle + square, flat white",
    "lesson07": "textured crate, directional + ambient lighting per vertex",
    "lesson09": "50 stars with twinkle on: 100 small blended draws",
    "lesson11": "textured moon sphere, per-vertex lighting",
    "lesson13": "moon + crate, per-fragment lighting",
    "layers": "10 textured full-screen quads, depth test, back to front",
    "blend": "fill-bound: 4 textured full-screen quads, alpha-blended, no depth test",
    "drawcalls": "draw-call-bound: 1,000 draws of a blended 2x2-pixel quad",
}


# --------------------------------------------------------------------------------------------
# Scenes
# --------------------------------------------------------------------------------------------


#: Page controls set before the scene starts.  Lesson 9 with "twinkle" draws every star twice
#: (a random-colour copy, then the star): the "100 small blended draws" scene.
SCENE_CONTROLS: dict[str, dict[str, bool | str]] = {"lesson09": {"twinkle": True}}


def scene_module(name: str) -> Any:
    """The lesson-shaped module a scene name stands for."""
    if name in EXTRA_SCENES:
        import importlib

        return importlib.import_module(EXTRA_SCENES[name])
    from pywebgl.lessons import get_lesson

    return get_lesson(name)


def scene_description(name: str) -> str:
    text = DESCRIPTIONS.get(name) or getattr(scene_module(name), "TITLE", name)
    if name in ("lesson01", "lesson02"):
        text += " (draws once on load: each frame calls its drawScene)"
    settings = SCENE_CONTROLS.get(name)
    if settings:
        text += " [" + ", ".join(f"{k}={v}" for k, v in settings.items()) + "]"
    return text


ALL_SCENES = [f"lesson{k:02d}" for k in range(1, 17)] + list(EXTRA_SCENES)


def check_scene_name(name: str) -> str:
    if name in EXTRA_SCENES or name == "all":
        return name
    digits = name.removeprefix("lesson")
    if digits.isdigit() and 1 <= int(digits) <= 16:
        return f"lesson{int(digits):02d}"
    raise argparse.ArgumentTypeError(
        f"unknown scene {name!r} (lesson1..lesson16, {', '.join(EXTRA_SCENES)}, or all)"
    )


@dataclass
class SceneResult:
    scene: str
    backend: str
    wall_ms: list[float] = field(default_factory=list)
    cpu_ms: list[float] = field(default_factory=list)
    shaded: float | None = None  # fragments per frame (mean over the timed frames)
    rasterized: float | None = None
    fragments_note: str = ""
    host_ms: float | None = None  # pywebgl only: the same frames with no rasterization
    image: str = ""  # PNG of the last frame
    error: str = ""
    gl_error: int = 0  # gl.getError() after the last frame (0 = NO_ERROR)

    @property
    def ms(self) -> float:
        return statistics.median(self.wall_ms) if self.wall_ms else float("nan")

    @property
    def cpu(self) -> float:
        return statistics.median(self.cpu_ms) if self.cpu_ms else float("nan")

    @property
    def fps(self) -> float:
        return 1000.0 / self.ms if self.wall_ms else float("nan")

    def to_json(self) -> dict[str, Any]:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


def _host(name: str, canvas: Any, assets: str | None) -> Any:
    from pywebgl.lessons.host import FORCED_REFERENCE_ATTRIBUTES, LessonHost

    # The reference renders' context: preserveDrawingBuffer (so readPixels after the frame
    # sees it, as in the frame callback) and no antialiasing.
    host = LessonHost(scene_module(name), assets=assets, canvas=canvas,
                      context_attributes=FORCED_REFERENCE_ATTRIBUTES)  # fmt: skip
    for control, value in SCENE_CONTROLS.get(name, {}).items():
        host.set_control(control, value)
    return host


def _save_png(frame_bottom_up: np.ndarray, path: Path) -> str:
    from PIL import Image

    from pywebgl import atomic

    path.parent.mkdir(parents=True, exist_ok=True)
    atomic.save_image(Image.fromarray(np.ascontiguousarray(frame_bottom_up[::-1]), "RGBA"), path)
    return str(path)


def run_scene(name: str, backend: str, canvas: Any, args: argparse.Namespace,
              count_fragments: Any = None) -> SceneResult:  # fmt: skip
    """Start the page, run warm-up then timed frames, each ending with a full readPixels."""
    res = SceneResult(name, backend)
    host = _host(name, canvas, args.assets)
    host.start()
    gl = host.gl
    frame, buf = _frame_function(host)
    start = time.perf_counter()
    for i in range(args.warmup):
        if count_fragments is not None and i == args.warmup - 1:
            res.shaded = count_fragments(gl, frame)
        else:
            frame()
    # ... then redraws of that same frame (the page's drawScene, no clock step, so every
    # backend's last frame shows the same moment) for at least --warmup-ms: right after
    # another process ran (the previous scene's Mesa worker) this machine runs slower for a
    # while (caches, TLBs, clocks)
    while (time.perf_counter() - start) * 1e3 < getattr(args, "warmup_ms", 0):
        host.page.drawScene()
        gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, buf)
    stats = getattr(getattr(gl, "renderer", None), "stats", None)
    before = dict(stats) if isinstance(stats, dict) else None
    for _ in range(args.frames):
        c0, t0 = time.process_time(), time.perf_counter()
        frame()
        t1, c1 = time.perf_counter(), time.process_time()
        res.wall_ms.append((t1 - t0) * 1e3)
        res.cpu_ms.append((c1 - c0) * 1e3)
    if before is not None and "fragments_shaded" in stats:
        res.shaded = (stats["fragments_shaded"] - before["fragments_shaded"]) / args.frames
        res.rasterized = (stats["fragments_rasterized"] - before["fragments_rasterized"]) / (
            args.frames
        )
        res.fragments_note = "pipeline counter"
    elif count_fragments is None and res.shaded is None:
        # No counter exposed: estimate as the pixels of the last frame not equal to pixel (0, 0)
        # (the clear colour in every lesson scene), i.e. covered pixels, overdraw not counted.
        covered = np.any(buf != buf[0, 0], axis=-1).sum()
        res.shaded = float(covered)
        res.fragments_note = "estimate: covered pixels"
    elif res.shaded is not None:
        res.fragments_note = "GL_FRAGMENT_SHADER_INVOCATIONS"
    res.gl_error = int(gl.getError())
    res.image = _save_png(buf, Path(args.save_dir) / f"{name}-{backend}.png")
    host.close()
    return res


def _frame_function(host: Any) -> tuple[Any, np.ndarray]:
    """One benchmark frame: an animation-frame step, then readPixels of the whole canvas.

    Lessons 1 and 2 draw once on load and request no animation frames; for them the frame
    calls the page's own ``drawScene()`` instead, so every frame renders the scene."""
    gl = host.gl
    buf = np.empty((H, W, 4), np.uint8)
    redraw = host.pending_frames == 0

    def frame() -> None:
        host.step(DT_MS)
        if redraw:
            host.page.drawScene()
        gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, buf)

    return frame, buf


def host_only_ms(name: str, args: argparse.Namespace) -> float:
    """Median ms of the same frames with pywebgl's NullRenderer: the lesson's Python, the
    WebGL API's validation and the readPixels copy, without any rasterization."""
    from pywebgl import Canvas
    from pywebgl.lessons.host import FORCED_REFERENCE_ATTRIBUTES, NullRenderer

    canvas = Canvas(W, H)
    # getContext returns this same context to the page later (one context per canvas)
    canvas.getContext("webgl", FORCED_REFERENCE_ATTRIBUTES, renderer=NullRenderer())
    host = _host(name, canvas, args.assets)
    host.start()
    frame, _ = _frame_function(host)
    times = []
    for i in range(args.warmup + args.frames):
        t0 = time.perf_counter()
        frame()
        if i >= args.warmup:
            times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times)


def run_pywebgl(args: argparse.Namespace, scenes: list[str]) -> list[SceneResult]:
    from pywebgl import Canvas

    out = []
    for name in scenes:
        try:
            res = run_scene(name, "pywebgl", Canvas(W, H), args)
            res.host_ms = host_only_ms(name, args)
        except Exception as exc:  # noqa: BLE001 - report and go on with the other scenes
            res = SceneResult(name, "pywebgl", error=f"{type(exc).__name__}: {exc}")
        out.append(res)
        _progress(res)
    return out


def _progress(res: SceneResult) -> None:
    if res.error:
        print(f"  {res.scene:9} {res.backend:9} failed: {res.error}", file=sys.stderr)
    else:
        print(f"  {res.scene:9} {res.backend:9} {res.ms:9.2f} ms/frame", file=sys.stderr)


# --------------------------------------------------------------------------------------------
# Mesa (one subprocess per driver)
# --------------------------------------------------------------------------------------------


def _count_invocations(gl: Any, frame: Any) -> float | None:
    n = gl.count_fragment_invocations(frame)
    return None if n is None else float(n)


def mesa_worker(args: argparse.Namespace) -> int:
    """``--worker DRIVER``: run the scenes on Mesa, print one JSON document on stdout."""
    from mgl_backend import MesaUnavailable, create_mesa_canvas

    label = args.label or args.worker
    doc: dict[str, Any] = {"driver": label, "results": []}
    try:
        probe = create_mesa_canvas(W, H)
    except MesaUnavailable as exc:
        doc["skipped"] = str(exc)
        print(json.dumps(doc))
        return 0
    doc["renderer"] = probe.renderer
    if args.worker == "llvmpipe":
        doc["lp_threads"] = int(os.environ.get("LP_NUM_THREADS", "0") or 0)
    doc["version"] = probe.getContext("webgl").getParameter(0x1F02)
    if args.worker not in doc["renderer"]:
        doc["skipped"] = f"asked for {args.worker} but Mesa gave {doc['renderer']!r}"
        print(json.dumps(doc))
        return 0
    alive = [probe]  # contexts are never released mid-run (no GC of a context in use)
    for name in args.scenes:
        try:
            # a fresh context per scene, as a page load gets; creating it makes it current
            alive.append(create_mesa_canvas(W, H))
            res = run_scene(name, label, alive[-1], args,
                            count_fragments=_count_invocations)  # fmt: skip
        except Exception as exc:  # noqa: BLE001
            res = SceneResult(name, label, error=f"{type(exc).__name__}: {exc}")
        _progress(res)
        doc["results"].append(res.to_json())
    print(json.dumps(doc))
    return 0


def mesa_label(driver: str, lp_threads: int) -> str:
    """The table's name for a Mesa run: ``llvmpipe`` for LP_NUM_THREADS=0 (rasterizing in the
    calling thread: one core, like pywebgl), ``lp-Nthr`` for N rasterizer threads."""
    return f"lp-{lp_threads}thr" if driver == "llvmpipe" and lp_threads > 0 else driver


def mesa_runs(args: argparse.Namespace) -> list[tuple[str, str, int]]:
    """(label, driver, LP_NUM_THREADS) of each Mesa worker: llvmpipe once per --lp-threads."""
    out = []
    for driver in args.drivers:
        for t in (args.lp_threads if driver == "llvmpipe" else [0]):
            out.append((mesa_label(driver, t), driver, t))
    return out


def run_mesa(driver: str, args: argparse.Namespace, scenes: list[str],
             lp_threads: int | None = None) -> dict[str, Any]:  # fmt: skip
    """One worker process running ``scenes`` on ``driver`` (llvmpipe with ``lp_threads``
    rasterizer threads, default the first of ``args.lp_threads``)."""
    if lp_threads is None:
        lp_threads = args.lp_threads if isinstance(args.lp_threads, int) else args.lp_threads[0]
    label = mesa_label(driver, lp_threads)
    env = dict(os.environ)
    env.update(LIBGL_ALWAYS_SOFTWARE="1", GALLIUM_DRIVER=driver)
    if driver == "llvmpipe":
        env["LP_NUM_THREADS"] = str(lp_threads)
    cmd = [sys.executable, str(Path(__file__).resolve()), "--worker", driver, "--label", label,
           "--frames", str(args.frames), "--warmup", str(args.warmup),
           "--warmup-ms", str(getattr(args, "warmup_ms", 0)),
           "--save-dir", args.save_dir, "--scenes", *scenes]  # fmt: skip
    if args.assets:
        cmd += ["--assets", args.assets]
    try:
        proc = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, text=True, timeout=1800)
    except subprocess.TimeoutExpired:
        return {"driver": label, "skipped": "timed out after 30 minutes", "results": []}
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
    if proc.returncode != 0 or not lines:
        return {"driver": label, "results": [],
                "skipped": f"worker exited with status {proc.returncode}"}  # fmt: skip
    return json.loads(lines[-1])


def mesa_available() -> str | None:
    """None if moderngl imports, else the reason the comparison is skipped."""
    try:
        import moderngl  # noqa: F401
    except ImportError as exc:
        return (f"moderngl is not installed ({exc}); install it with "
                "pip install '.[bench]' and Mesa's EGL driver (Debian: libegl1 libegl-mesa0 "
                "libgl1-mesa-dri)")  # fmt: skip
    return None


# --------------------------------------------------------------------------------------------
# Report
# --------------------------------------------------------------------------------------------


def match_fraction(a_png: str, b_png: str) -> float:
    from PIL import Image

    a = np.asarray(Image.open(a_png).convert("RGBA"), np.int16)
    b = np.asarray(Image.open(b_png).convert("RGBA"), np.int16)
    if a.shape != b.shape:
        return 0.0
    return float((np.abs(a - b).max(axis=-1) <= 4).mean())


def _fmt_count(n: float | None) -> str:
    if n is None:
        return "-"
    return f"{n / 1e3:.0f}k" if n >= 1e4 else f"{n:.0f}"


def machine_line() -> str:
    load = os.getloadavg()
    cpus = os.cpu_count() or 1
    model = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return (f"machine: {cpus} CPUs ({model or 'unknown'}), load average "
            f"{load[0]:.1f} {load[1]:.1f} {load[2]:.1f} -- other processes share the CPU, "
            "so wall-clock figures vary with load; cpu ms is steadier")  # fmt: skip


def _row(text: str) -> None:
    print(text.rstrip())


def pipeline_line() -> str:
    """Whether the software renderer runs its compiled (Numba) kernels."""
    from pywebgl.pipeline import compiled

    if compiled.available():
        import numba

        return f"compiled kernels (Numba {numba.__version__}); PYWEBGL_COMPILED=0 for NumPy only"
    return "NumPy only (no Numba, or PYWEBGL_COMPILED=0)"


def print_report(args: argparse.Namespace, ours: list[SceneResult],
                 mesa: list[dict[str, Any]]) -> None:  # fmt: skip
    rounds = f" x {args.rounds} rounds (pooled)" if args.rounds > 1 else ""
    print(f"pywebgl lesson benchmark: {W}x{H}, median of {args.frames} frames{rounds} after "
          f"{args.warmup} warm-up (and >= {args.warmup_ms:g} ms), each frame = one animation "
          "frame + full readPixels")  # fmt: skip
    print(f"assets: {args.assets or 'built-in (generated)'}")
    print(machine_line())
    print(f"pywebgl pipeline: {pipeline_line()}")
    drivers: dict[str, dict[str, SceneResult]] = {}
    for doc in mesa:
        if doc.get("skipped"):
            print(f"Mesa {doc['driver']}: comparison skipped: {doc['skipped']}")
            continue
        threads = doc.get("lp_threads")
        extra = f", LP_NUM_THREADS={threads}" if threads is not None else ""
        print(f"Mesa {doc['driver']}: {doc.get('renderer')}, {doc.get('version')}{extra}")
        drivers[doc["driver"]] = {r["scene"]: SceneResult(**r) for r in doc["results"]}
    if args.mesa_skip_reason:
        print(f"Mesa comparison skipped: {args.mesa_skip_reason}")
    print("scenes:")
    for name in args.scenes:
        print(f"  {name:9} {scene_description(name)}")
    print()
    head = (f"{'scene':9} {'backend':9} {'fps':>8} {'ms/frame':>9} {'cpu ms':>8} "
            f"{'shaded':>7} {'raster':>7} {'ns/frag':>8} {'host ms':>8} "
            f"{'pywebgl/x':>10} {'cpu x':>7} {'match':>8}")  # fmt: skip
    print(head)
    print("-" * len(head))
    for r in ours:
        if r.error:
            print(f"{r.scene:9} {'pywebgl':9} FAILED: {r.error}")
            continue
        ns = r.ms * 1e6 / r.shaded if r.shaded else float("nan")
        note = "" if r.fragments_note == "pipeline counter" else f"  ({r.fragments_note})"
        note += f"  (getError 0x{r.gl_error:04x})" if r.gl_error else ""
        host = f"{r.host_ms:8.2f}" if r.host_ms is not None else f"{'-':>8}"
        _row(f"{r.scene:9} {'pywebgl':9} {r.fps:8.2f} {r.ms:9.2f} {r.cpu:8.2f} "
              f"{_fmt_count(r.shaded):>7} {_fmt_count(r.rasterized):>7} {ns:8.1f} {host} "
              f"{'':>10} {'':>7} {'':>8}{note}")  # fmt: skip
        for driver, results in drivers.items():
            m = results.get(r.scene)
            if m is None:
                continue
            if m.error:
                print(f"{'':9} {driver:9} FAILED: {m.error}")
                continue
            ns_m = m.ms * 1e6 / m.shaded if m.shaded else float("nan")
            ratio = r.fps / m.fps
            cpu_ratio = m.cpu / r.cpu if r.cpu > 0 else float("nan")
            match = match_fraction(r.image, m.image) if r.image and m.image else float("nan")
            _row(f"{'':9} {driver:9} {m.fps:8.2f} {m.ms:9.2f} {m.cpu:8.2f} "
                  f"{_fmt_count(m.shaded):>7} {'':>7} {ns_m:8.1f} {'':>8} "
                  f"{ratio:9.3f}x {cpu_ratio:6.3f}x {match:8.2%}"
                  + (f"  (getError 0x{m.gl_error:04x})" if m.gl_error else ""))  # fmt: skip
    print()
    print("shaded: fragment-shader lanes per frame (pywebgl: renderer stats, incl. 2x2 helper "
          "lanes; Mesa: GL_FRAGMENT_SHADER_INVOCATIONS); raster: pywebgl fragments covered "
          "before early-depth; ns/frag = ms/frame / shaded; host ms: the same pywebgl frames "
          "with rasterization switched off (lesson Python + API + readPixels copy); "
          "pywebgl/x: pywebgl fps / that driver's fps; cpu x: the same ratio from cpu ms; "
          "match: last-frame pixels within 4/255 "
          f"of pywebgl's (PNGs in {args.save_dir})")  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--frames", type=int, default=30, help="timed frames per scene (default 30)")
    ap.add_argument("--warmup", type=int, default=3, help="untimed frames first (default 3)")
    ap.add_argument("--warmup-ms", type=float, default=300.0, metavar="MS",
                    help="then untimed redraws for at least MS ms (default 300)")
    ap.add_argument("--rounds", type=int, default=2, metavar="R",
                    help="repeat the comparison R times (each round scene by scene), "
                    "pooling the frame times (steadier on a busy machine; default 2)")
    ap.add_argument("--scenes", nargs="+", type=check_scene_name, default=DEFAULT_SCENES,
                    metavar="NAME", help="lessonNN (1-16) and/or layers, blend, "
                    "drawcalls, or all (the 16 lessons and those three); default: "
                    + " ".join(DEFAULT_SCENES))  # fmt: skip
    ap.add_argument("--assets", metavar="DIR",
                    help="load the original lesson assets from DIR (default: built-in)")
    ap.add_argument("--no-mesa", action="store_true", help="skip the Mesa comparison")
    ap.add_argument("--drivers", nargs="+", choices=MESA_DRIVERS, default=list(MESA_DRIVERS))
    ap.add_argument("--lp-threads", type=int, nargs="+", default=[0, 2], metavar="T",
                    help="LP_NUM_THREADS for llvmpipe, one llvmpipe run per value (default 0 2: "
                    "0 rasterizes in the calling thread, one core like pywebgl; 2 = two "
                    "rasterizer threads)")  # fmt: skip
    ap.add_argument("--save-dir", default="/tmp/pywebgl-bench", metavar="DIR",
                    help="where the last frame of each scene/backend is saved as PNG")
    ap.add_argument("--worker", choices=MESA_DRIVERS, help=argparse.SUPPRESS)
    ap.add_argument("--label", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if "all" in args.scenes:
        args.scenes = list(dict.fromkeys(ALL_SCENES + [n for n in args.scenes if n != "all"]))
    if any(t < 0 for t in args.lp_threads):
        ap.error("--lp-threads: LP_NUM_THREADS values must be 0 or more")
    if args.frames < 1 or args.warmup < 1 or args.rounds < 1:
        ap.error("--frames, --warmup and --rounds must be at least 1")
    if args.assets and not Path(args.assets).is_dir():
        ap.error(f"--assets {args.assets}: not a directory")
    if args.worker:
        return mesa_worker(args)
    args.mesa_skip_reason = "--no-mesa given" if args.no_mesa else mesa_available()
    print(f"pywebgl: {len(args.scenes)} scenes x {args.warmup}+{args.frames} frames",
          file=sys.stderr)  # fmt: skip
    # Scene by scene, pywebgl then each Mesa driver (a fresh worker process per scene): the
    # renderers of one scene run minutes apart at most, so a slow spell of this shared
    # machine disturbs both sides of a ratio, not one.
    ours: dict[str, SceneResult] = {}
    mesa: dict[str, dict[str, Any]] = {}
    for rnd in range(args.rounds):
        if args.rounds > 1:
            print(f"round {rnd + 1} of {args.rounds}", file=sys.stderr)
        for name in args.scenes:
            (res,) = run_pywebgl(args, [name])
            ours[name] = merge_rounds([ours[name]], [res])[0] if name in ours else res
            if args.mesa_skip_reason:
                continue
            for label, driver, threads in mesa_runs(args):
                mesa[label] = add_mesa_results(mesa.get(label),
                                               run_mesa(driver, args, [name], threads))
    labels = [run[0] for run in mesa_runs(args)]
    print_report(args, [ours[n] for n in args.scenes], [mesa[k] for k in labels if k in mesa])
    return 0


def merge_rounds(before: list[SceneResult], new: list[SceneResult]) -> list[SceneResult]:
    """Pool the frame times of another round into each scene's result (``--rounds``): the
    medians are then over every frame of every round, so one round disturbed by other load on
    the machine moves them little.  The other fields come from the latest round."""
    if not before:
        return new
    for old, res in zip(before, new, strict=True):
        if not (old.error or res.error):
            res.wall_ms = old.wall_ms + res.wall_ms
            res.cpu_ms = old.cpu_ms + res.cpu_ms
    return new


def add_mesa_results(before: dict[str, Any] | None, new: dict[str, Any]) -> dict[str, Any]:
    """One Mesa driver's JSON document with another worker's results added: a new scene is
    appended, a scene seen before (another round) gets its frame times pooled as in
    ``merge_rounds``.  A worker that skipped (no Mesa) replaces nothing it cannot add to."""
    if before is None or before.get("skipped"):
        return new
    if new.get("skipped"):
        return before
    old = {r["scene"]: r for r in before["results"]}
    for r in new["results"]:
        o = old.get(r["scene"])
        if o is None:
            before["results"].append(r)
        elif o.get("error") or r.get("error"):
            before["results"][before["results"].index(o)] = r
        else:
            r["wall_ms"] = o["wall_ms"] + r["wall_ms"]
            r["cpu_ms"] = o["cpu_ms"] + r["cpu_ms"]
            before["results"][before["results"].index(o)] = r
    return before


if __name__ == "__main__":
    sys.exit(main())
