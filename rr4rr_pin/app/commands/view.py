"""``rr4rr view``: the robot, its spring and a task in the meshcat browser viewer, or a static page."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from ..options import add_device, add_files, add_task, design_of, device_kind, number, option_names

NAME = "view"
HELP = "the robot, its spring and a task in the meshcat browser viewer (127.0.0.1), or a static HTML page"


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The options of ``view``."""
    add_files(p)
    add_task(p)
    add_device(p, "device drawn")
    p.add_argument(
        "--task",
        default="0",
        help="which task of a design file: its number (from 0) or its name (default the first)",
    )
    p.add_argument("--html", type=Path, help="write a self-contained HTML animation instead of serving")
    p.add_argument(
        "--seconds", type=number("--seconds", 0.0, 1e7, True, "s"), help="serve for this long, then stop"
    )


def run(args: argparse.Namespace) -> int:
    """Draw the design's robot and spring, and animate one of its tasks."""
    from ...files import check_inputs, staged
    from ...robot.model import Robot
    from ...tasks.mix import TaskMix
    from ..output import print_now
    from ..viz import RobotViewer, write_html

    check_inputs(args.html, "--html", args.params, args.design, args.waypoints)
    design = design_of(args)
    params, mix = design.params(), design.mix
    spec = mix.task(args.task)
    one = TaskMix((spec,), mix.dt)
    one.check(params, args.max_samples, option_names("dt", "max_samples", "T_vert"))
    tr = spec.sample(params, mix.dt, max_samples=args.max_samples)
    robot = Robot(params)
    spring = design.device(device_kind(args, design), args.tn)
    if args.html is not None:  # no server at all: the scene is built in this process
        with staged(args.html, "--html") as tmp:  # --html replaced once the line is printed
            write_html(tmp, tr, robot, spring, atomic=False)
            print_now(f"wrote {args.html}")
        return 0
    viewer = RobotViewer(robot, spring)  # served on 127.0.0.1 only
    try:
        viewer.animate(tr)
        print(f"meshcat viewer: {viewer.url} (Ctrl-C to stop)", flush=True)
        print("  playback: Open Controls > Animations (play, pause, reset, time, timeScale)", flush=True)
        deadline = None if args.seconds is None else time.monotonic() + args.seconds
        while deadline is None or time.monotonic() < deadline:
            time.sleep(0.2)
    finally:
        viewer.close()
    return 0
