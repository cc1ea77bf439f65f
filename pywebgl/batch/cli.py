"""``pywebgl batch``: render frames 1..N of a lesson or of an HTML page (optionally under a
sweep of settings) into DIR, serially or on a dask.distributed cluster, resumable, with MP4/GIF
assembly.

    pywebgl batch LESSON --frames N [--dt MS] [--set ID=VALUE ...] [--key CODE:FRAMES ...]
                  [--sweep ID=V1,V2,... ...] --out DIR [--mp4 OUT.mp4 [--fps F]] [--gif OUT.gif]
                  [--workers K | --scheduler ADDRESS] [--chunk C] [--resume] [-q]
    pywebgl batch PAGE.html --frames N [--size WxH] ...  (the same options but --assets)

Bad arguments exit with status 2, failed frames or a missing extra with 1, Ctrl-C with 130.
"""

from __future__ import annotations

import argparse
import os
import sys
from fractions import Fraction
from typing import Any

__all__ = ["add_parser", "cmd_batch"]

EXTRA_MESSAGE = "'pywebgl batch' needs the batch extra: pip install 'pywebgl[batch]'"


def _fps(text: str) -> Fraction:
    try:
        value = Fraction(text).limit_denominator(1001)
    except (ValueError, ZeroDivisionError):
        raise argparse.ArgumentTypeError(f"expected frames per second, got {text!r}") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text}")
    return value


def add_parser(subparsers: Any) -> None:
    from pywebgl.lessons.cli import non_negative_int, positive_int

    p = subparsers.add_parser(
        "batch",
        help="render many frames (and settings sweeps) of a lesson or page, on a dask cluster",
        description="Render frames 1..N of a lesson into DIR (frame i is pixel-identical to "
        "'pywebgl render LESSON --frames i'), or of an HTML page through the JavaScript "
        "runtime (frame i is pixel-identical to the capture of 'pywebgl js PAGE.html "
        "--scenario S' where S sets the --set values, holds the --key keys and steps i "
        "frames of --dt ms), in parallel with dask.distributed.  A page's chunk runs the "
        "frames before it in full (a page cannot skip drawing); a lesson's only steps state.",
    )
    p.add_argument("lesson", metavar="LESSON|PAGE.html",
                   help="lesson name or number (lesson13, 13), or an HTML WebGL page")
    p.add_argument("--frames", type=positive_int, required=True, metavar="N",
                   help="render frames 1..N")  # fmt: skip
    p.add_argument("--dt", type=non_negative_int, default=16, metavar="MS",
                   help="milliseconds per frame (default 16)")  # fmt: skip
    p.add_argument("--set", action="append", default=[], metavar="ID=VALUE", dest="settings",
                   help="set a page control before the frames, repeatable (for a PAGE.html, "
                   "true/false set a checkbox, other text is typed as the value)")  # fmt: skip
    p.add_argument("--key", action="append", default=[], metavar="CODE:FRAMES", dest="keys",
                   help="hold key CODE for the first FRAMES frames, repeatable")  # fmt: skip
    p.add_argument("--sweep", action="append", default=[], metavar="ID=V1,V2,...",
                   help="render every value of a control (one subfolder per combination of "
                   "all sweeps), repeatable")  # fmt: skip
    p.add_argument("--assets", metavar="DIR",
                   help="lessons only: load the original asset files from DIR (same path on "
                   "every worker)")  # fmt: skip
    p.add_argument("--size", metavar="WxH",
                   help="PAGE.html only: size of canvases without width/height attributes")
    p.add_argument("--out", required=True, metavar="DIR", help="directory for the frames")
    p.add_argument("--mp4", metavar="OUT.mp4", help="also assemble the frames into an MP4")
    p.add_argument("--gif", metavar="OUT.gif", help="also assemble the frames into a GIF")
    p.add_argument("--fps", type=_fps, metavar="F",
                   help="video frame rate (default 1000/dt, i.e. real time)")  # fmt: skip
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=non_negative_int, metavar="K",
                       help="LocalCluster worker processes (default: cores; 0 = in this "
                       "process, serially)")  # fmt: skip
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="submit to a running dask scheduler, e.g. tcp://host:8786")
    p.add_argument("--chunk", type=positive_int, metavar="C",
                   help="frames per task (default: about two tasks per worker, at most 50)")
    p.add_argument("--resume", action="store_true",
                   help="keep the frames DIR/batch.json lists whose files still match")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_batch)


def _error(message: str, status: int) -> int:
    print(f"pywebgl: error: {message}", file=sys.stderr)
    return status


def cmd_batch(args: argparse.Namespace) -> int:
    from pywebgl.batch.run import BatchRun, BatchUsageError, missing_extra

    workers = (os.cpu_count() or 1) if args.workers is None else args.workers
    if missing_extra(dask=args.scheduler is not None or workers > 0, av=args.mp4 is not None):
        return _error(EXTRA_MESSAGE, 1)
    try:
        run = BatchRun.from_args(args, workers)
    except BatchUsageError as exc:
        return _error(str(exc), 2)
    return run.execute(_error)
