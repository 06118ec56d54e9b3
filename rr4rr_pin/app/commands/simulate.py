"""``rr4rr simulate``: torques, power, ICE and tau3,max of each task, and their weighted means."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from ..options import add_device, add_files, add_task, design_of, device_kind, option_names
from ..output import device_dict, device_line, emit

NAME = "simulate"
HELP = "torques, power, ICE and tau3,max of pick-and-place tasks (a task by options, or a design file's)"


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The options of ``simulate``."""
    from ...tasks.simulate import METHODS

    add_files(p)
    add_task(p)
    add_device(p)
    p.add_argument(
        "--method",
        choices=METHODS,
        default="pinocchio",
        help="dynamics (pinocchio_forces: the device as body forces, the cross-check)",
    )
    p.add_argument("--csv", type=Path, help="write the time series to this CSV file (a task column per task)")
    p.add_argument("--json", action="store_true", help="print JSON")


def run(args: argparse.Namespace) -> int:
    """Simulate every task of the design with its robot and device; --csv kept once the result is printed."""
    from contextlib import nullcontext

    from ...files import check_inputs, staged
    from ...robot.model import Robot
    from ...tasks.runs import simulate_mix, simulate_mix_csv

    check_inputs(args.csv, "--csv", args.params, args.design, args.waypoints)
    design = design_of(args)
    params, mix = design.params(), design.mix
    mix.check(params, args.max_samples, option_names("dt", "max_samples", "T_vert"))  # before tuning
    kind = device_kind(args, design)
    device, tuned = design.device(kind, args.tn), design.tuned_to(kind, args.tn)
    robot = Robot(params)
    with nullcontext() if args.csv is None else staged(args.csv, "--csv") as tmp:
        if tmp is None:
            result = simulate_mix(robot, mix, device, args.method, args.max_samples)
        else:
            result = simulate_mix_csv(
                tmp, robot, mix, device, args.method, args.max_samples, "--csv", atomic=False
            )
        data = result.to_dict() | {"balancing": device_dict(device, tuned, params.m_p)}
        if args.csv is not None:
            data["csv"] = str(args.csv)
        emit(args, data, _lines(result, device, tuned, params.m_p, args))  # then --csv replaced
    return 0


def _lines(
    result: Any, device: Any, tuned: float | None, payload: float, args: argparse.Namespace
) -> list[str]:
    lines = [f"{device_line(device, tuned, payload, args.payload is not None)}, {result.method}"]
    for i, r in enumerate(result.runs):
        t = r.to_dict()
        where = (
            f"C = ({', '.join(f'{c:.4g}' for c in t['centre'])}) m, d = {t['size']:.4g} m"
            if "centre" in t
            else (f"{len(t['waypoints'])} waypoints")
        )
        peaks = t["peaks"]["tau"]
        lines += [
            f"task {i} ({r.spec.label}): {where}, weight {r.share:.4g}",
            f"  cycle time     : {r.summary.duration:.6g} s ({r.summary.samples} samples)",
            f"  ICE (Eq. 48)   : {r.summary.ice:.6g} N^2 m^2 s",
            f"  tau3,max       : {r.summary.tau3_max:.6g} N m",
            "  peak torques   : " + ", ".join(f"{k} {v:.4g}" for k, v in peaks.items()) + " N m",
        ]
    if len(result.runs) > 1:
        means = result.indexes
        lines.append(
            f"weighted mean over {len(result.runs)} tasks: ICE {means['ICE']:.6g} N^2 m^2 s, "
            f"tau3,max {means['tau3_max']:.6g} N m"
        )
    if args.csv is not None:
        lines.append(f"time series: {args.csv}")
    return lines
