"""``rr4rr view``: the robot, its spring and a task in the meshcat browser viewer, or a static page."""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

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
    p.add_argument(
        "--chain",
        type=Path,
        help="draw any closed chain instead: its loop sidecar (.loop.toml, naming the URDF)",
    )
    p.add_argument(
        "--motion",
        type=Path,
        action="append",
        help="a chain's motion to animate, a CSV of t, j, j_d, j_dd per joint",
    )
    p.add_argument(
        "--elements",
        type=Path,
        help="a chain design file (from rr4rr design --chain ... --save): its chain, springs, first motion",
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

    if args.chain is not None or args.elements is not None or args.motion:
        return _view_chain(args)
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
    return _serve(viewer, args, lambda: viewer.animate(tr))


def _view_chain(args: argparse.Namespace) -> int:
    """``--chain`` / ``--elements`` / ``--motion``: a closed chain, its springs and a motion."""
    from ...chain.closed_chain import ClosedChain
    from ...chain.motion import ChainMotion
    from ...design.chain_design import ChainDesign, chain_design_of
    from ...errors import ParameterError
    from ...files import check_inputs, staged
    from ..chain_viewer import ChainViewer
    from ..output import print_now

    rr4rr_only = {"--params": args.params, "--design": args.design, "--waypoints": args.waypoints}
    given = [name for name, value in rr4rr_only.items() if value is not None]
    if given:
        raise ParameterError(
            f"{', '.join(given)} describe the RR-4R-R: a chain is drawn from --chain/--elements"
        )
    check_inputs(args.html, "--html", args.chain, args.elements, *(args.motion or []))
    elements: tuple = ()
    if args.elements is not None:
        spec: ChainDesign = chain_design_of(args.elements, args.chain, args.motion)
        chain = spec.load_chain()
        motion = spec.load_motions(chain)[0]
        elements = spec.elements
    elif args.chain is not None:
        chain = ClosedChain.from_files(loops=args.chain)
        motion = None
        if args.motion:
            motion = ChainMotion.from_csv(args.motion[0], list(chain.description.actuated))
            motion.check(chain.n_actuated, f"chain {args.chain}")
    else:
        raise ParameterError("--motion needs --chain FILE.loop.toml (or --elements FILE)")

    def play() -> None:
        if motion is not None:
            viewer.animate_motion(motion.t, motion.theta)

    if args.html is not None:
        with staged(args.html, "--html") as tmp:
            viewer = ChainViewer(chain, elements=elements, serve=False)
            play()
            tmp.write_text(viewer.static_html(), encoding="utf-8")
            print_now(f"wrote {args.html}")
        return 0
    viewer = ChainViewer(chain, elements=elements)  # served on 127.0.0.1 only
    return _serve(viewer, args, play)


def _serve(viewer: Any, args: argparse.Namespace, play: Any) -> int:
    """Animate, print the viewer's address and serve until Ctrl-C (or ``--seconds``)."""
    try:
        play()
        print(f"meshcat viewer: {viewer.url} (Ctrl-C to stop)", flush=True)
        print("  playback: Open Controls > Animations (play, pause, reset, time, timeScale)", flush=True)
        deadline = None if args.seconds is None else time.monotonic() + args.seconds
        while deadline is None or time.monotonic() < deadline:
            time.sleep(0.2)
    finally:
        viewer.close()
    return 0
