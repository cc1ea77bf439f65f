"""`pywebgl conformance`: run the Khronos WebGL conformance suite on pywebgl and score it."""

from __future__ import annotations

import argparse
import signal
import sys
import time
from pathlib import Path
from typing import Any, TextIO

from pywebgl.conformance.results import PageResult, read_results
from pywebgl.conformance.runner import REPO, RunnerUnavailable, run_pages
from pywebgl.conformance.summary import format_table, score
from pywebgl.conformance.testlist import Selection, SuiteListError, list_pages

DEFAULT_SUITE = REPO.parent / "shared" / "khronos-webgl" / "tests"
EXPECTATIONS = REPO / "conformance" / "expectations"


def _positive_int(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {value}")
    return value


def _positive_float(text: str) -> float:
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be more than 0, not {text}")
    return value


def add_parser(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "conformance",
        help="run the Khronos WebGL conformance suite on pywebgl, scored against Chromium",
        description="Run the Khronos WebGL conformance pages on pywebgl, one fresh Node/jsdom "
                    "window and bridge per page, and print a score per directory against "
                    "Chromium's baseline.",
    )
    p.add_argument("--suite", type=Path, default=DEFAULT_SUITE, metavar="DIR",
                   help="the suite's tests/ folder (default ../shared/khronos-webgl/tests)")
    p.add_argument("--version", default="1.0.4", help="WebGL suite version (default 1.0.4)")
    p.add_argument("--min-version", help="only pages whose --min-version is at least this")
    p.add_argument("--max-version", help="only pages whose --max-version is at most this")
    p.add_argument("--fast", action="store_true", help="skip pages the lists mark --slow")
    p.add_argument("--only", nargs="+", action="extend", default=[], metavar="PATH-PREFIX",
                   help="run only pages whose path starts with one of these")
    p.add_argument("--jobs", type=_positive_int, default=2, metavar="N",
                   help="pages run at once (default 2)")
    p.add_argument("--timeout", type=_positive_float, default=120.0, metavar="S",
                   help="seconds a page may run before it counts as hung (default 120)")
    p.add_argument("--json", type=Path, metavar="FILE", help="write one JSON line per page")
    p.add_argument("--baseline", type=Path, metavar="FILE",
                   help="results to compare with (default: Chromium's, conformance/expectations/)")
    p.add_argument("--list", action="store_true", help="print the selected pages and exit")
    p.add_argument("--per-page", action="store_true",
                   help="a row per page in the score table (default: a row per directory)")
    p.add_argument("--score", type=Path, metavar="FILE",
                   help="run nothing: score the results a --json FILE of an earlier run holds "
                        "(--only and --per-page apply)")
    p.set_defaults(func=run)


def _error(message: str, status: int = 2) -> int:
    print(f"pywebgl: error: {message}", file=sys.stderr)
    return status


class Progress:
    """One stderr line, rewritten as pages finish; silent when stderr is not a terminal."""

    def __init__(self, total: int, stream: TextIO = sys.stderr) -> None:
        self.total = total
        self.done = 0
        self.passed = 0
        self.failed = 0
        self.stream = stream
        self.active = stream.isatty()
        self.started = time.monotonic()

    def update(self, result: PageResult) -> None:
        self.done += 1
        self.passed += result.pass_
        self.failed += result.fail
        if not self.active:
            return
        width = 24
        filled = width * self.done // max(1, self.total)
        line = (f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} pages"
                f"  {self.passed} passed {self.failed} failed"
                f"  {time.monotonic() - self.started:.0f} s  {result.path[-40:]}")
        self.stream.write(line[:160].ljust(160))
        self.stream.flush()

    def close(self) -> None:
        if self.active:
            self.stream.write("\r" + " " * 160 + "\r")
            self.stream.flush()


def run(args: argparse.Namespace) -> int:
    if args.score is not None:
        return _score_file(args)
    suite: Path = args.suite
    if not (suite / "00_test_list.txt").is_file():
        return _error(f"no Khronos WebGL suite at {suite} (pass --suite DIR: the suite's tests/)")
    selection = Selection(args.version, args.min_version, args.max_version, args.fast)
    try:
        pages = list_pages(suite, selection)
    except SuiteListError as exc:
        return _error(str(exc))
    if args.only:
        prefixes = [prefix.lstrip("./") for prefix in args.only]
        pages = [page for page in pages if any(page.startswith(p) for p in prefixes)]
        if not pages:
            return _error(f"no {args.version} page starts with {' or '.join(args.only)}")
    if args.list:
        print("\n".join(pages))
        return 0
    baseline_file = args.baseline or EXPECTATIONS / f"chromium-{args.version}.jsonl"
    baseline = None
    if baseline_file.is_file():
        baseline = read_results(baseline_file)
    elif args.baseline:
        return _error(f"no baseline file {args.baseline}")
    json_out = None
    if args.json:
        try:
            json_out = open(args.json, "w", encoding="utf-8")  # noqa: SIM115 - closed below
        except OSError as exc:
            return _error(f"cannot write {args.json}: {exc.strerror}")

    progress = Progress(len(pages))

    def on_result(result: PageResult) -> None:
        progress.update(result)
        if json_out is not None:
            json_out.write(result.to_json() + "\n")
            json_out.flush()

    def interrupted(signum: int, frame: object) -> None:
        raise KeyboardInterrupt

    started = time.monotonic()
    previous = signal.signal(signal.SIGTERM, interrupted)
    try:
        results = run_pages(suite, pages, jobs=args.jobs, timeout=args.timeout,
                            on_result=on_result)
    except RunnerUnavailable as exc:
        return _error(str(exc), 1)
    except KeyboardInterrupt:
        progress.close()
        done = f"; the {progress.done} finished pages are in {args.json}" if args.json else ""
        return _error(f"interrupted after {progress.done} of {len(pages)} pages{done}", 130)
    finally:
        signal.signal(signal.SIGTERM, previous)
        progress.close()
        if json_out is not None:
            json_out.close()
    if json_out is not None:  # rewrite in test-list order (lines were streamed as pages ended)
        with open(args.json, "w", encoding="utf-8") as handle:
            handle.writelines(result.to_json() + "\n" for result in results)
    groups, total = score(results, baseline, depth=0 if args.per_page else 2)
    print(format_table(groups, total, "page" if args.per_page else "directory"))
    print(f"{len(results)} pages in {time.monotonic() - started:.0f} s with {args.jobs} job(s)"
          + ("" if baseline else f"; no baseline at {baseline_file}"))
    return 0


def _score_file(args: argparse.Namespace) -> int:
    """``--score FILE``: the table for the results of an earlier ``--json`` run."""
    try:
        results = list(read_results(args.score).values())
    except OSError as exc:
        return _error(f"cannot read {args.score}: {exc.strerror}")
    except (ValueError, KeyError, TypeError) as exc:
        return _error(f"{args.score} is not a results file ({type(exc).__name__}: {exc})")
    if args.only:
        prefixes = [prefix.lstrip("./") for prefix in args.only]
        results = [r for r in results if any(r.path.startswith(p) for p in prefixes)]
    baseline_file = args.baseline or EXPECTATIONS / f"chromium-{args.version}.jsonl"
    baseline = read_results(baseline_file) if baseline_file.is_file() else None
    groups, total = score(results, baseline, depth=0 if args.per_page else 2)
    print(format_table(groups, total, "page" if args.per_page else "directory"))
    return 0
