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
    """Simulate every task of the design with its robot and device."""
    from ...files import check_inputs, write_atomic
    from ...robot.model import Robot
    from ...tasks.runs import simulate_mix
    from ...tasks.trajectories import check_reachable, check_step
    from ...tasks.writers import TaskCsvWriter

    check_inputs(args.csv, "--csv", args.params, args.design, args.waypoints)
    design = design_of(args)
    params, mix = design.params(), design.mix
    for spec in mix.tasks:  # the options' sizes are checked before the device is tuned
        moves = spec.moves(params)
        check_step(moves, mix.dt, args.max_samples, option_names("dt", "max_samples", "T_vert"))
        check_reachable(params, moves)
    kind = device_kind(args, design)
    device, tuned = design.device(kind, args.tn), design.tuned_to(kind, args.tn)
    robot = Robot(params)

    def simulate(on_chunk: Any = None) -> Any:
        return simulate_mix(robot, mix, device, args.method, args.max_samples, on_chunk)

    found: list[Any] = []
    if args.csv is None:
        found.append(simulate())
    else:

        def write(path: Path) -> None:
            with open(path, "w", encoding="utf-8") as handle:
                writer = TaskCsvWriter(handle)

                def on_chunk(task: int, start: float, result: Any) -> None:
                    if task != writer.task:
                        writer.start_task(task)
                    writer.chunk(start, result)

                found.append(simulate(on_chunk))
                writer.close()

        write_atomic(args.csv, write, "--csv")
    result = found[0]
    data = result.to_dict() | {"balancing": device_dict(device, tuned, params.m_p)}
    if args.csv is not None:
        data["csv"] = str(args.csv)
    emit(args, data, _lines(result, device, tuned, params.m_p, args))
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
