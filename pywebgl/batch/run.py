"""One ``pywebgl batch`` run: check the options, keep what ``--resume`` may keep, hand the
remaining frames to an executor in chunks, write each finished frame and the manifest, then
assemble the videos.  ``cli.py`` parses; this module decides and reports."""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

from pywebgl import atomic
from pywebgl.batch.executors import DaskExecutor, ExecutorError, SerialExecutor
from pywebgl.batch.manifest import (
    Manifest,
    ManifestError,
    frame_file,
    frame_matches,
    load_records,
)
from pywebgl.batch.plan import (
    Chunk,
    Combination,
    SceneSpec,
    chunk_frames,
    default_chunk_size,
    expand_sweeps,
)
from pywebgl.batch.task import ChunkResult, FrameError, close_idle, keep_idle
from pywebgl.lessons.cli import UsageError, parse_keys, parse_settings

__all__ = ["BatchRun", "BatchUsageError", "missing_extra"]

ErrorFn = Callable[[str, int], int]


class BatchUsageError(Exception):
    """A bad command-line argument (exit status 2)."""


def missing_extra(*, dask: bool, av: bool) -> bool:
    """Whether a dependency of the ``batch`` extra this run needs is not installed."""
    try:
        if dask:
            import distributed  # noqa: F401
        if av:
            import av as _av  # noqa: F401
    except ImportError:
        return True
    return False


def _parse_sweep(lesson: object, item: str) -> tuple[str, list[bool | str]]:
    cid, sep, raw = item.partition("=")
    if not sep or not cid or not raw:
        raise BatchUsageError(f"--sweep expects ID=V1,V2,..., got {item!r}")
    try:
        values = [v for _, v in parse_settings(lesson, [f"{cid}={v}" for v in raw.split(",")])]
    except UsageError as exc:
        raise BatchUsageError(str(exc).replace("--set", "--sweep")) from None
    if len(set(values)) != len(values):
        raise BatchUsageError(f"--sweep {cid}: a value is listed twice")
    return cid, values


def is_page_argument(text: str) -> bool:
    """Whether ``pywebgl batch``'s first argument names an HTML page (else a lesson)."""
    return text.lower().endswith((".html", ".htm")) or Path(text).is_file()


def _page_value(raw: str) -> bool | str:
    word = raw.strip().lower()
    return word == "true" if word in ("true", "false") else raw


def _lesson_scene(args: argparse.Namespace) -> tuple:
    from pywebgl.lessons import get_lesson

    try:
        lesson = get_lesson(args.lesson)
    except KeyError:
        raise BatchUsageError(
            f"no lesson {args.lesson!r} (run 'pywebgl lessons' for the list, or give a "
            f"PAGE.html)"
        ) from None
    if args.size is not None:
        raise BatchUsageError("--size applies to a PAGE.html only (a lesson has its own size)")
    try:
        settings = parse_settings(lesson, args.settings)
    except UsageError as exc:
        raise BatchUsageError(str(exc)) from None
    sweeps = [_parse_sweep(lesson, item) for item in args.sweep]
    return "lesson", f"lesson{lesson.NUMBER:02d}", settings, sweeps, None


def _page_scene(args: argparse.Namespace) -> tuple:
    """A page's scene: its absolute path; ``--set``/``--sweep`` values become FORMAT.md ``set``
    actions (``true``/``false``: a checkbox's ``checked``; other text: the control's value)."""
    from pywebgl.pages.cli import _Usage, parse_size

    page = Path(args.lesson)
    if not page.is_file():
        raise BatchUsageError(f"no such page {args.lesson!r}")
    if args.assets is not None:
        raise BatchUsageError("--assets does not apply to a page (the page loads its own files)")
    try:
        size = parse_size(args.size) if args.size is not None else None
    except _Usage as exc:
        raise BatchUsageError(str(exc)) from None
    settings: list[tuple[str, bool | str]] = []
    for item in args.settings:
        cid, sep, raw = item.partition("=")
        if not sep or not cid:
            raise BatchUsageError(f"--set expects ID=VALUE, got {item!r}")
        settings.append((cid, _page_value(raw)))
    sweeps = []
    for item in args.sweep:
        cid, sep, raw = item.partition("=")
        if not sep or not cid or not raw:
            raise BatchUsageError(f"--sweep expects ID=V1,V2,..., got {item!r}")
        values = [_page_value(v) for v in raw.split(",")]
        if len(set(values)) != len(values):
            raise BatchUsageError(f"--sweep {cid}: a value is listed twice")
        sweeps.append((cid, values))
    return "page", str(page.resolve()), settings, sweeps, size


def _canonical_command(args: argparse.Namespace, lesson: str) -> list[str]:
    cmd = ["pywebgl", "batch", lesson, "--frames", str(args.frames), "--dt", str(args.dt)]
    for flag, values in (("--set", args.settings), ("--key", args.keys), ("--sweep", args.sweep)):
        for value in values:
            cmd += [flag, value]
    for flag in ("assets", "size", "out", "mp4", "gif", "fps", "workers", "scheduler", "chunk"):
        value = getattr(args, flag)
        if value is not None:
            cmd += [f"--{flag}", str(value)]
    return cmd + (["--resume"] if args.resume else [])


class _Progress:
    """``rendering [#####.....] 12/30 frames`` on stderr, redrawn in place on a terminal
    (elsewhere only the last line is written)."""

    def __init__(self, total: int, enabled: bool) -> None:
        self.total, self.enabled, self.tty = total, enabled, sys.stderr.isatty()

    def update(self, done: int) -> None:
        if not self.enabled or self.total == 0 or (not self.tty and done != self.total):
            return
        filled = 30 * done // self.total
        sys.stderr.write(f"\rrendering [{'#' * filled}{'.' * (30 - filled)}] "
                         f"{done}/{self.total} frames")  # fmt: skip
        if done == self.total:
            sys.stderr.write("\n")
        sys.stderr.flush()


@dataclass
class BatchRun:
    lesson: str
    base: SceneSpec
    combinations: list[Combination]
    frames: int
    out: Path
    workers: int
    scheduler: str | None
    chunk: int | None
    resume: bool
    mp4: Path | None
    gif: Path | None
    fps: Fraction | None
    quiet: bool
    command: list[str]
    failures: list[str] = field(default_factory=list)
    _manifest: Manifest = field(init=False, repr=False)
    _rendered: int = field(init=False, default=0)
    _progress: _Progress = field(init=False, repr=False)

    @classmethod
    def from_args(cls, args: argparse.Namespace, workers: int) -> BatchRun:
        if is_page_argument(args.lesson):
            kind, name, settings, sweeps, size = _page_scene(args)
        else:
            kind, name, settings, sweeps, size = _lesson_scene(args)
        try:
            keys = parse_keys(args.keys)
        except UsageError as exc:
            raise BatchUsageError(str(exc)) from None
        swept = [cid for cid, _ in sweeps]
        if len(set(swept)) != len(swept):
            raise BatchUsageError("--sweep: each control may be swept once")
        both = sorted(set(swept) & {cid for cid, _ in settings})
        if both:
            raise BatchUsageError(f"control {both[0]!r} is both --set and --sweep")
        assets = None
        if args.assets is not None:
            if not Path(args.assets).is_dir():
                raise BatchUsageError(f"--assets {args.assets!r} is not a directory")
            assets = str(Path(args.assets).resolve())
        out = Path(args.out)
        if out.exists() and not out.is_dir():
            raise BatchUsageError(f"--out {args.out!r} exists and is not a directory")
        for video in (args.mp4, args.gif):
            if video is not None and not Path(video).resolve().parent.is_dir():
                raise BatchUsageError(f"cannot write {video!r}: no such directory")
        if args.fps is not None and args.mp4 is None and args.gif is None:
            raise BatchUsageError("--fps needs --mp4 or --gif")
        base = SceneSpec(kind, name, args.dt, tuple(settings), tuple(keys), assets, size)
        return cls(
            lesson=name, base=base, combinations=expand_sweeps(base, sweeps),
            frames=args.frames, out=out, workers=workers, scheduler=args.scheduler,
            chunk=args.chunk, resume=args.resume,
            mp4=None if args.mp4 is None else Path(args.mp4),
            gif=None if args.gif is None else Path(args.gif),
            fps=args.fps, quiet=args.quiet, command=_canonical_command(args, name),
        )  # fmt: skip

    # -- the run -------------------------------------------------------------------------------
    def execute(self, error: ErrorFn) -> int:
        """Render what is missing, write it, report; the exit status."""
        try:
            return self._execute(error)
        finally:
            close_idle()  # in-process sources (a page's Node session) end with the run

    def _execute(self, error: ErrorFn) -> int:
        from pywebgl import __version__

        try:
            for combination in self.combinations:
                (self.out / combination.name).mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            return error(f"cannot create --out {str(self.out)!r}: {exc}", 1)
        self._remove_stale_temporaries()
        self._manifest = Manifest(
            self.command, __version__, self.base, self.frames, self.combinations
        )
        if self.resume:
            try:
                self._keep_matching(self._manifest)
            except ManifestError as exc:
                return error(str(exc), 2)
        kept = len(self._manifest.records)
        total = self.frames * len(self.combinations)
        self._rendered = 0
        self._progress = _Progress(total, not self.quiet)
        executor: SerialExecutor | DaskExecutor = SerialExecutor()
        if kept < total and (self.scheduler is not None or self.workers > 0):
            executor = DaskExecutor(workers=self.workers, address=self.scheduler)
        started = ready = time.perf_counter()
        try:
            if kept < total:
                failed = self._preflight(error, serial=isinstance(executor, SerialExecutor))
                if failed is not None:
                    return failed
            with executor:
                ready = time.perf_counter()
                size = self.chunk or self._default_chunk(total - kept, executor.workers)
                chunks = [
                    chunk
                    for c in self.combinations
                    for chunk in chunk_frames(c, self._missing(c), size)
                ]
                self._progress.update(kept)
                executor.run(chunks, __version__, self._on_done)
            self._manifest.write(self.out)
        except ExecutorError as exc:
            return error(str(exc), 1)
        except KeyboardInterrupt:
            self._manifest.write(self.out)
            return error(
                f"interrupted: {len(self._manifest.records)} of {total} frames are written and "
                f"listed in {self.out / 'batch.json'}; run the same command with --resume to "
                f"finish", 130
            )  # fmt: skip
        except OSError as exc:
            return error(f"cannot write {self.out / 'batch.json'}: {exc}", 1)
        if self.failures:
            for failure in self.failures:
                error(failure, 1)
            return error(
                f"{len(self.failures)} chunk(s) failed; {len(self._manifest.records)} of {total} "
                f"frames are written (run again with --resume to render the rest)", 1
            )  # fmt: skip
        print(self._summary(executor, kept, total, ready - started, time.perf_counter() - ready))
        try:
            return self._assemble(error)
        except KeyboardInterrupt:
            return error("interrupted while assembling the video; the frames are all written", 130)

    def _default_chunk(self, frames_to_render: int, workers: int) -> int:
        """A page's fast-forward runs every frame before the chunk in full (page_source.py),
        so splitting one combination across workers repeats its frames: a page's
        combinations are rendered whole, one task each (parallel across a --sweep)."""
        if self.base.kind == "page":
            return self.frames
        return default_chunk_size(frames_to_render, workers)

    def _missing(self, combination: Combination) -> list[int]:
        records = self._manifest.records
        return [f for f in range(1, self.frames + 1) if (combination.name, f) not in records]

    def _on_done(self, chunk: Chunk, result: ChunkResult | FrameError) -> None:
        """A chunk came back: write its frames (those before a failure too), list them."""
        outputs = result.frames if isinstance(result, ChunkResult) else result.done
        for output in outputs:
            path = self.out / frame_file(chunk.combination, output.frame)
            try:
                atomic.write_bytes(path, output.png)
            except OSError as exc:
                where = f" ({chunk.combination})" if chunk.combination else ""
                self.failures.append(f"frame {output.frame}{where}: cannot write: {exc}")
                break
            self._manifest.add(chunk.combination, output.frame, output.sha256)
            self._rendered += 1
        else:
            if isinstance(result, FrameError):
                self.failures.append(str(result))
        self._manifest.write(self.out)
        self._progress.update(len(self._manifest.records))

    def _summary(
        self, executor: SerialExecutor | DaskExecutor, kept: int, total: int,
        startup: float, seconds: float,
    ) -> str:  # fmt: skip
        if isinstance(executor, SerialExecutor):
            where = "in this process"
        else:
            where = f"on {executor.workers} worker{'s' * (executor.workers != 1)}"
        rendered = self._rendered
        rate = f", {rendered / seconds:.1f} frames/s" if rendered and seconds > 0 else ""
        if isinstance(executor, DaskExecutor):
            rate += f"; {startup:.1f} s to start or reach the cluster"
        return (f"{total} frames in {self.out} ({kept} kept, {rendered} rendered {where} in "
                f"{seconds:.1f} s{rate})")  # fmt: skip

    def _preflight(self, error: ErrorFn, serial: bool) -> int | None:
        """Load the page once here, so a missing asset or a failing script is one clear error
        before any cluster starts (in-process, the loaded page is then reused)."""
        from pywebgl.batch.source import open_source
        from pywebgl.lessons.assets import AssetError
        from pywebgl.lessons.host import LessonScriptError
        from pywebgl.pages.node import NodeSetupError
        from pywebgl.pages.session import PageSessionError

        scene = self.combinations[0].scene
        try:
            source = open_source(scene)
        except (AssetError, NodeSetupError) as exc:
            return error(str(exc), 1)
        except (LessonScriptError, ValueError) as exc:
            return error(f"the lesson page failed: {exc}", 1)
        except PageSessionError as exc:
            return error(f"the page failed: {exc}", 1)
        page_errors = getattr(source, "page_errors", [])
        if page_errors:
            print(f"pywebgl: warning: the page reported {len(page_errors)} error(s) while "
                  f"loading (above)", file=sys.stderr)  # fmt: skip
        if serial:
            keep_idle(scene, source)
        else:
            source.close()
        return None

    def _keep_matching(self, manifest: Manifest) -> None:
        names = {c.name for c in self.combinations}
        records = load_records(self.out, self.base, self.combinations)
        for (combo, frame), sha in records.items():
            if combo in names and 1 <= frame <= self.frames:
                if frame_matches(self.out, combo, frame, sha):
                    manifest.add(combo, frame, sha)

    def _remove_stale_temporaries(self) -> None:
        """Temporary files a killed run left (``pywebgl.atomic``'s ``.NAME.XXXX.tmp``)."""
        for combination in self.combinations:
            folder = self.out / combination.name
            for stale in (*folder.glob(".frame-*.tmp"), *folder.glob(".batch.json.*.tmp")):
                stale.unlink(missing_ok=True)

    def _video_path(self, path: Path, combination: Combination) -> Path:
        if not combination.name:
            return path
        return path.with_name(f"{path.stem}-{combination.name}{path.suffix}")

    def _assemble(self, error: ErrorFn) -> int:
        from pywebgl.batch.video import write_gif, write_mp4

        dt = self.base.dt
        fps = self.fps or (Fraction(1000, dt) if dt > 0 else Fraction(30))
        for combination in self.combinations:
            files = [self.out / frame_file(combination.name, f) for f in range(1, self.frames + 1)]
            try:
                if self.mp4 is not None:
                    path = self._video_path(self.mp4, combination)
                    write_mp4(files, path, fps)
                    print(path)
                if self.gif is not None:
                    path = self._video_path(self.gif, combination)
                    duration = round(1000 / self.fps) if self.fps else max(dt, 20)
                    write_gif(files, path, duration)
                    print(path)
            except Exception as exc:  # PyAV/Pillow/OS errors: the frames stay, report the video
                return error(f"cannot assemble {combination.name or 'the frames'}: "
                             f"{type(exc).__name__}: {exc}", 1)  # fmt: skip
        return 0
