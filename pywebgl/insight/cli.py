"""``pywebgl inspect``: look inside one frame of a lesson.

    pywebgl inspect lessonNN [--frames N] [--dt MS] [--set ID=VALUE ...] [--assets DIR]
                             [--pixel X,Y | --pixel-top X,Y] [--json]
                             [--depth out.png [--depth-mode raw|stretch|linear]
                              [--near N --far F]] [--stencil out.png]
                             [--overdraw out.png] [--wireframe out.png] [--dump DIR]
                             [--offscreen]

The lesson runs as ``pywebgl render`` runs it (onload tick, asset loading, ``--set``, then
``--frames`` animation frames of ``--dt`` ms) with an :class:`InsightRenderer` recording; the
frame inspected is the last one that cleared or drew anything (lessons 1 and 2 draw only in
their onload handler).  Without any option the frame log is listed.  ``--pixel X,Y`` takes
window coordinates (origin bottom-left, y up, as GL); ``--pixel-top X,Y`` image coordinates
(origin top-left, as in the PNG ``pywebgl render`` writes).  Bad arguments raise
:class:`~pywebgl.errors.UsageError` (status 2; ``pywebgl.cli.main`` prints the one line).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from pywebgl.errors import CommandError, UsageError
from pywebgl.lessons.cli import check_assets_dir, check_output_file, load_lesson, non_negative_int

__all__ = ["add_parser", "cmd_inspect"]


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"must be a positive number, got {text}")
    return value


def _pixel(text: str) -> tuple[int, int]:
    parts = text.replace(" ", "").split(",")
    try:
        if len(parts) != 2:
            raise ValueError
        x, y = int(parts[0]), int(parts[1])
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected X,Y (two whole numbers), got {text!r}"
        ) from None
    if x < 0 or y < 0:
        raise argparse.ArgumentTypeError(f"pixel coordinates must not be negative, got {text!r}")
    return x, y


def add_parser(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "inspect",
        help="look inside a lesson's frame: pixel history, depth, overdraw, stage dumps",
        description="Record one frame of a Learning WebGL lesson and explain it.",
    )
    p.add_argument("lesson", help="lesson name or number: lesson13, 13")
    p.add_argument("--frames", type=non_negative_int, default=1, metavar="N",
                   help="animation frames to step after loading (default 1)")  # fmt: skip
    p.add_argument("--dt", type=non_negative_int, default=16, metavar="MS",
                   help="milliseconds per frame (default 16)")  # fmt: skip
    p.add_argument("--set", action="append", default=[], metavar="ID=VALUE", dest="settings",
                   help="set a page control before the frames, repeatable")  # fmt: skip
    p.add_argument("--assets", metavar="DIR", help="load the original asset files from DIR")
    where = p.add_mutually_exclusive_group()
    where.add_argument(
        "--pixel",
        type=_pixel,
        metavar="X,Y",
        help="pixel history at window coordinates (origin bottom-left)",
    )
    where.add_argument(
        "--pixel-top",
        type=_pixel,
        metavar="X,Y",
        help="pixel history at image coordinates (origin top-left)",
    )
    p.add_argument(
        "--all",
        action="store_true",
        help="with --pixel: also list draws that did not touch the pixel",
    )
    p.add_argument("--json", action="store_true", help="print the pixel history as JSON")
    p.add_argument("--depth", metavar="OUT.png", help="write the depth buffer as an image")
    p.add_argument("--depth-mode", choices=("raw", "stretch", "linear"), default="stretch",
                   help="raw window z, stretched to the drawn range (default), or linear "
                   "eye distance between --near and --far")  # fmt: skip
    p.add_argument(
        "--near",
        type=_positive_float,
        default=0.1,
        help="near plane for --depth-mode linear (default 0.1, the lessons')",
    )
    p.add_argument(
        "--far",
        type=_positive_float,
        default=100.0,
        help="far plane for --depth-mode linear (default 100)",
    )
    p.add_argument("--stencil", metavar="OUT.png", help="write the stencil buffer as an image")
    p.add_argument(
        "--overdraw",
        metavar="OUT.png",
        help="write a heat map of fragments per pixel over the frame",
    )
    p.add_argument(
        "--wireframe",
        metavar="OUT.png",
        help="write the edges of every primitive (one colour per draw) over the frame",
    )
    p.add_argument(
        "--offscreen",
        action="store_true",
        help="inspect the last framebuffer object drawn to instead of the canvas",
    )
    p.add_argument(
        "--dump", metavar="DIR", help="write per-stage dumps (stages.npz, summary.json) into DIR"
    )
    p.set_defaults(func=cmd_inspect)


def cmd_inspect(args: argparse.Namespace) -> int:
    from pywebgl.lessons.assets import AssetError
    from pywebgl.lessons.cli import parse_settings
    from pywebgl.lessons.host import FORCED_REFERENCE_ATTRIBUTES, LessonHost, LessonScriptError

    lesson = load_lesson(args.lesson)
    settings = parse_settings(lesson, args.settings)
    check_assets_dir(args.assets)
    check_output_file(args.depth, "--depth")
    check_output_file(args.stencil, "--stencil")
    check_output_file(args.overdraw, "--overdraw")
    check_output_file(args.wireframe, "--wireframe")
    if args.dump is not None and Path(args.dump).exists() and not Path(args.dump).is_dir():
        raise UsageError(f"--dump {args.dump!r} exists and is not a directory")
    if args.depth_mode == "linear" and not args.near < args.far:
        raise UsageError(f"--near must be less than --far (got {args.near}, {args.far})")

    from pywebgl.insight.recorder import InsightRenderer

    try:
        host = LessonHost(
            lesson, assets=args.assets, context_attributes=FORCED_REFERENCE_ATTRIBUTES
        )
        stages = args.dump is not None or args.wireframe is not None
        recorder = InsightRenderer(capture_stages=stages)
        # The lessons call getContext("experimental-webgl") without attributes; creating the
        # context first, with the host's forced attributes, puts the recorder in from the
        # onload tick on (lessons 1 and 2 draw only there).
        gl = host.canvas.getContext("webgl", dict(FORCED_REFERENCE_ATTRIBUTES), renderer=recorder)
        recorder.context = gl
        host.start()
        for cid, value in settings:
            host.set_control(cid, value)
        for frame in range(args.frames):
            last = frame == args.frames - 1
            if last:
                recorder.begin_frame()
            host.step(args.dt, render=last)
        host.close()
    except AssetError as exc:
        raise CommandError(str(exc)) from exc
    except LessonScriptError as exc:
        raise CommandError(f"the lesson page failed: {exc}") from exc

    if not recorder.events:
        raise CommandError("the lesson cleared and drew nothing")
    return _report(args, recorder, gl)


def _report(args: argparse.Namespace, recorder: Any, gl: Any) -> int:
    import numpy as np

    from pywebgl.insight import views
    from pywebgl.insight.history import default_target, pixel_history

    target = default_target(recorder)
    assert target is not None
    if args.offscreen:
        offscreen = [e.target for e in recorder.events if not e.target.is_default]
        if not offscreen:
            raise UsageError("--offscreen: the frame drew into no framebuffer object")
        target = offscreen[-1]
    did = False
    pixel = args.pixel
    if args.pixel_top is not None:
        px, py = args.pixel_top
        pixel = (px, target.height - 1 - py)
    if pixel is not None:
        x, y = pixel
        if x >= target.width or y >= target.height:
            given = args.pixel_top if args.pixel_top is not None else args.pixel
            raise UsageError(
                f"pixel {given[0]},{given[1]} is outside the {target.width}x{target.height} "
                + ("framebuffer" if args.offscreen else "canvas")
            )
        history = pixel_history(recorder, x, y, target, include_untouched=args.all)
        if args.json:
            from pywebgl.insight.report import history_to_json

            print(json.dumps(history_to_json(history), indent=2))
        else:
            print(history.format())
        did = True
    if args.depth is not None:
        if target.depth is None:
            raise UsageError("the canvas has no depth buffer (context attribute depth: false)")
        image = views.depth_image(target.depth, args.depth_mode, near=args.near, far=args.far)
        views.save_png(image, args.depth)
        print(args.depth)
        did = True
    if args.stencil is not None:
        if target.stencil is None:
            raise UsageError("the canvas has no stencil buffer (context attribute stencil: false)")
        views.save_png(views.stencil_image(target.stencil), args.stencil)
        print(args.stencil)
        did = True
    if args.overdraw is not None:
        counts = views.overdraw(recorder, target)
        views.save_png(views.heat_image(counts), args.overdraw)
        print(f"{args.overdraw} (max {int(counts.max())} fragments on one pixel, "
              f"{int(counts.sum())} in all)")  # fmt: skip
        did = True
    if args.wireframe is not None:
        frame = None
        if target.color is not None:  # the frame, darkened, top-down
            frame = (target.color[::-1, :, :3].astype(np.uint16) * 2 // 5).astype(np.uint8)
        views.save_png(views.wireframe(recorder, target, background=frame), args.wireframe)
        print(args.wireframe)
        did = True
    if args.dump is not None:
        from pywebgl.insight.dumps import write_dump

        npz, js = write_dump(recorder, args.dump)
        print(npz)
        print(js)
        did = True
    if not did:
        print(format_log(recorder))
    return 0


def format_log(recorder: Any) -> str:
    """One line per recorded event."""
    from pywebgl.insight import names
    from pywebgl.insight.recorder import ClearEvent

    lines = [f"{len(recorder.events)} events ({len(recorder.draws)} draws) in the frame:"]
    for e in recorder.events:
        t = e.target
        where = "canvas" if t.is_default else f"framebuffer {t.width}x{t.height}"
        if isinstance(e, ClearEvent):
            r = e.request
            parts = [n for n, v in (("color", r.color), ("depth", r.depth),
                                    ("stencil", r.stencil)) if v is not None]  # fmt: skip
            lines.append(f"  {e.index:3d}  clear {'+'.join(parts)} ({where})")
        else:
            c = e.call
            kind = "drawElements" if c.indices is not None else "drawArrays"
            inst = f" x {c.instance_count} instances" if c.instance_count != 1 else ""
            lines.append(
                f"  {e.index:3d}  draw {c.draw_id}: {kind} {names.mode(c.mode)} count {c.count}"
                f"{inst}  {e.program}  ({where})"
            )
    return "\n".join(lines)
