"""The ``rr4rr`` command line: parses arguments, calls the API, prints.

Commands: ``reproduce`` (the paper, end to end), ``tune`` (spring parameters
for a natural period), ``simulate`` (torques of a task), ``energy`` (joules
per cycle through the drives, motor sizing, a line's year), ``map`` (a design
map to NetCDF), ``design`` (the task-optimal spring for a task mix) and
``view`` (the meshcat viewer). A user error (bad parameter,
unreachable task, missing file) prints one line ``rr4rr: error: ...`` on
stderr and exits with status 2, without a traceback, before anything is
computed or written where that can be known. Ctrl-C exits 130 and SIGTERM
143 (pool workers ended, temporary files removed, the viewer's server
stopped, earlier outputs intact); a closed pipe (``| head``) ends quietly.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import signal
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from .. import __version__
from ..balancing.linear import PAPER_ATTACHMENT
from ..balancing.registry import LABELS, SPRINGS
from ..errors import ParameterError, Rr4rrError
from ..files import write_atomic
from ..maps.sweep import MAX_CELLS
from ..robot.params import RobotParams
from ..tasks.trajectories import MAX_SAMPLES as MAX_TASK_SAMPLES

EXIT_USER_ERROR = 2
EXIT_SIGINT = 128 + signal.SIGINT
EXIT_SIGTERM = 128 + signal.SIGTERM
EXIT_SIGPIPE = 128 + signal.SIGPIPE


class _Terminated(BaseException):
    """SIGTERM, raised in the main thread so that ``finally`` blocks clean up."""


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line and exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USER_ERROR, f"rr4rr: error: {message} (see '{self.prog} --help')\n")


def _shown(text: str) -> str:
    """The user's text for a message, shortened if long (a 400-digit number)."""
    return repr(text) if len(text) <= 40 else repr(text[:20] + "...") + f" ({len(text)} characters)"


def _number(kind: str, low: float, high: float, strict: bool) -> Callable[[str], float]:
    """An argparse type: a finite number in ``(low, high]`` (``strict``) or ``[low, high]``."""
    bound = f"{'(' if strict else '['}{low:g}, {high:g}]"

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{kind} must be a number, got {_shown(text)}") from None
        if not (math.isfinite(value) and low <= value <= high) or (strict and value == low):
            raise argparse.ArgumentTypeError(f"{kind} must be in {bound}, got {_shown(text)}")
        return value

    return parse


def _finite(kind: str) -> Callable[[str], float]:
    """An argparse type: any finite number."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{kind} must be a number, got {_shown(text)}") from None
        if not math.isfinite(value) or abs(value) > MAX_LENGTH:
            raise argparse.ArgumentTypeError(
                f"{kind} must be a finite number in [-{MAX_LENGTH:g}, {MAX_LENGTH:g}], got {_shown(text)}"
            )
        return value

    return parse


def _positive(kind: str, high: float) -> Callable[[str], float]:
    return _number(kind, 0.0, high, strict=True)


def _non_negative(kind: str, high: float) -> Callable[[str], float]:
    return _number(kind, 0.0, high, strict=False)


def _count(kind: str, high: int) -> Callable[[str], int]:
    """An argparse type: an integer in [1, high]."""

    def parse(text: str) -> int:
        try:
            value = int(text) if len(text) < 30 else -1
        except ValueError:
            raise argparse.ArgumentTypeError(f"{kind} must be an integer, got {_shown(text)}") from None
        if not 1 <= value <= high:
            raise argparse.ArgumentTypeError(f"{kind} must be an integer in [1, {high}], got {_shown(text)}")
        return value

    return parse


#: Bounds of the command-line options, in SI units: generous for any robot, small enough for any arithmetic.
MAX_PERIOD = 100.0  # --t-vert, --tn, --min, --max [s]
MAX_STOP = 1000.0  # --t-stop [s]
MAX_PAYLOAD = 1000.0  # --payload [kg]
MAX_DT = 1.0  # --dt [s]; the step must also resolve every move
MAX_LENGTH = 100.0  # --centre, --size [m]


def _config(args: argparse.Namespace) -> Any:
    from .config import Config, load_config

    return load_config(args.params) if args.params is not None else Config()


def _robot_params(args: argparse.Namespace) -> Any:
    params = _config(args).robot
    if getattr(args, "payload", None) is not None:
        params = params.with_payload(args.payload)
    return params


def _device_options(args: argparse.Namespace) -> dict[str, dict[str, Any]]:
    """Factory options per device label from the params file (the spring's attachment)."""
    return {"LS": {"attachment": _config(args).attachment}}


def _emit(args: argparse.Namespace, data: dict[str, Any], lines: Sequence[str]) -> None:
    try:
        text = json.dumps(data, indent=2, allow_nan=False)  # valid JSON: never NaN or Infinity
    except ValueError:
        raise ParameterError("a result is not finite (NaN or inf); check the inputs") from None
    print(text if getattr(args, "json", False) else "\n".join(lines))


def _check_task(args: argparse.Namespace, moves: Sequence[Any]) -> None:
    """The step resolves every move and the task fits ``--max-samples``, before sampling (option names)."""
    from ..tasks.trajectories import MIN_STEPS_PER_MOVE, sample_count

    shortest = min(m.T for m in moves)
    if shortest / args.dt < MIN_STEPS_PER_MOVE:
        raise ParameterError(
            f"--dt {args.dt:g} resolves a move of --t-vert {shortest:g} s in {shortest / args.dt:.3g} steps; "
            f"at least {MIN_STEPS_PER_MOVE} are needed (--dt <= {shortest / MIN_STEPS_PER_MOVE:.3g})"
        )
    count = sample_count(moves, args.dt)
    limit = getattr(args, "max_samples", None)
    if limit is not None and count > limit:
        raise ParameterError(
            f"--t-vert {args.t_vert:g} --t-stop {args.t_stop:g} --dt {args.dt:g} give a task of {count:.3g} "
            f"samples, above --max-samples {limit}; raise --dt or --max-samples"
        )


def _finite_or_none(value: Any) -> float | None:
    """A number for JSON: ``None`` (null) where the map holds NaN (an infeasible tuning)."""
    number = float(value)
    return number if math.isfinite(number) else None


def _check_output(path: Path | None, option: str) -> None:
    """Refuse up front an output that is not a regular file or cannot be written."""
    if path is not None:
        from ..files import check_target

        check_target(path, option)


# ---------------------------------------------------------------------------------------------- commands
def _cmd_reproduce(args: argparse.Namespace) -> int:
    from ..files import OutputFolder
    from ..paper.report import reproduce
    from ..robot.model import Robot

    OutputFolder(args.out, "--out")  # refused before the robot is even built
    if args.params is not None and _config(args).attachment != PAPER_ATTACHMENT:
        raise ParameterError(
            f"--params {args.params}: reproduce runs the paper's studies with the paper's spring "
            "attachment; a [spring] table is used by tune, simulate, energy and map, not by reproduce"
        )
    robot = Robot(_robot_params(args)) if args.params is not None else None
    name = f"the robot of {args.params.name}" if args.params is not None else None
    report = reproduce(
        args.out, progress=False if args.quiet else None, robot=robot, name=name, jobs=args.jobs
    )
    print(f"wrote {report}")
    return 0


def _attachment_json(attachment: Any) -> dict[str, Any]:
    """The spring's attachment points, labelled with their frames (Fig. 4) [m]."""
    return {
        "S2": {"x": attachment.xS2, "z": attachment.zS2, "frame": "L2, from the pivot of L4"},
        "S4": {"x": attachment.xS4, "z": attachment.zS4, "frame": "L4 bar frame (along, across the bar)"},
    }


def _cmd_tune(args: argparse.Namespace) -> int:
    from ..balancing import LinearSpring, TorsionalSpring
    from ..balancing.natural_motion import natural_period, period_vs_payload

    params = _robot_params(args)
    data: dict[str, Any] = {"T_n": args.tn, "payload": params.m_p}
    units: dict[str, str] = {"T_n": "s", "payload": "kg", "T_n_check": "s", "T_n0": "s"}
    lines = [
        f"springs for T_n = {args.tn:g} s with a payload of {params.m_p:g} kg (static balance at theta3 = 0)"
    ]
    if args.spring in ("ts", "both"):
        ts = TorsionalSpring.tuned(params, args.tn)
        t0 = float(period_vs_payload(params.with_payload(0.0), ts, [0.0])[0])
        data["ts"] = {
            "k_ts": ts.k_ts,
            "theta3n": ts.theta3n,
            "T_n_check": natural_period(params, ts),
            "T_n0": t0,
        }
        units |= {"k_ts": "N m/rad", "theta3n": "rad"}
        lines += [
            "torsional spring (TS, Eqs. 41, 34):",
            f"  k_ts    = {ts.k_ts:.6g} N m/rad",
            f"  theta3n = {ts.theta3n:.6g} rad ({math.degrees(ts.theta3n):.6g} deg)",
            f"  T_n without payload = {t0:.6g} s",
        ]
    if args.spring in ("ls", "both"):
        ls = LinearSpring.tuned(params, args.tn, _config(args).attachment)
        t0 = float(period_vs_payload(params.with_payload(0.0), ls, [0.0])[0])
        data["ls"] = {
            "k_ls": ls.k_ls,
            "l_und": ls.l_und,
            "l_o": ls.l_o,
            "k_ls_eq": ls.equivalent_stiffness(),
            "attachment": _attachment_json(ls.attachment),
            "T_n_check": natural_period(params, ls),
            "T_n0": t0,
        }
        units |= {"k_ls": "N/m", "l_und": "m", "l_o": "m", "k_ls_eq": "N m/rad", "attachment": "m"}
        a = ls.attachment
        lines += [
            "linear spring (LS, Eqs. 46, 47):",
            f"  k_ls    = {ls.k_ls:.6g} N/m",
            f"  l_und   = {ls.l_und:.6g} m (length with the bars horizontal l_o = {ls.l_o:.6g} m)",
            f"  k_ls,eq = {ls.equivalent_stiffness():.6g} N m/rad (Eq. 45)",
            f"  S2 = ({a.xS2:.6g}, {a.zS2:.6g}) m on L2, S4 = ({a.xS4:.6g}, {a.zS4:.6g}) m on L4",
            f"  T_n without payload = {t0:.6g} s",
        ]
    data["units"] = units
    _emit(args, data, lines)
    return 0


def _balancing(args: argparse.Namespace, params: Any) -> Any:
    from ..balancing.registry import entry

    device = entry(args.balancing)
    options = _device_options(args).get(args.balancing, {})
    return device.make(params, args.tn if device.tuned else None, **options)


def _moves(args: argparse.Namespace, params: Any) -> list[Any]:
    """The task of the options, its step and size checked, its waypoints reachable."""
    from ..tasks.trajectories import check_reachable, radial_task, square_task

    centre, size = _task_frame(args, params)
    make = square_task if args.trajectory == "S" else radial_task
    moves = make(args.t_vert, args.t_stop, d=size, centre=centre)
    _check_task(args, moves)
    check_reachable(params, moves)
    return moves


def _trajectory(args: argparse.Namespace, params: Any) -> Any:
    from ..tasks.trajectories import sample

    moves = _moves(args, params)
    limit = getattr(args, "max_samples", None) or MAX_TASK_SAMPLES
    return sample(params, moves, dt=args.dt, label=args.trajectory, max_samples=limit)


def _task_frame(args: argparse.Namespace, params: Any) -> tuple[tuple[float, float, float], float]:
    """``--centre`` and ``--size``, or the paper's C and d scaled to the robot (``task_frame``)."""
    from ..tasks.trajectories import task_frame

    centre, size = task_frame(params)
    if args.centre is not None:
        centre = tuple(args.centre)
    return centre, args.size if args.size is not None else size


def _rounded(values: np.ndarray, scale: float) -> list[float]:
    """Values below 1e-12 of ``scale`` are rounding noise (e.g. tau4 with no rotation): print 0."""
    return [0.0 if abs(v) < 1e-12 * scale else float(v) for v in values]


#: Columns of the ``simulate --csv`` file: name with its unit, and the format.
CSV_COLUMNS = (
    [("t_s", "%.17g"), ("phase", "%d"), ("moving", "%d"), ("left_limit", "%d")]
    + [(f"{c}_m", "%.17g") for c in "xyz"]
    + [(f"theta{j}_rad", "%.17g") for j in range(1, 5)]
    + [(f"tau{j}_Nm", "%.17g") for j in range(1, 5)]
    + [(f"P{j}_W", "%.17g") for j in range(1, 5)]
    + [("payload_kg", "%.17g")]
)


class _CsvWriter:
    """The time series of a task, chunk by chunk; ``left_limit`` marks the first of two equal instants.

    At the end of a move the acceleration (and the torque) jumps: that instant is
    sampled with its left limit (``left_limit = 1``, the end of the move) and its
    right limit (``left_limit = 0``, the next segment). Rows with ``left_limit = 0``
    have strictly increasing time. A chunk's last row is held until the next chunk
    shows whether its instant repeats.
    """

    def __init__(self, handle: Any) -> None:
        self.handle, self.phase0, self.pending = handle, 0, None
        handle.write(",".join(name for name, _ in CSV_COLUMNS) + "\n")

    def chunk(self, start: float, result: Any) -> None:
        tr = result.trajectory
        rows = np.column_stack(
            (start + tr.t, self.phase0 + tr.phase, tr.moving, np.zeros(len(tr.t)), tr.x[:, :3], tr.theta,
             result.tau, result.power, tr.payload)
        )  # fmt: skip
        self.phase0 += int(tr.phase.max()) + 1
        if self.pending is not None:
            self.pending[3] = float(self.pending[0] == rows[0, 0])
            self._write(self.pending[None])
        rows[:-1, 3] = np.diff(rows[:, 0]) == 0.0
        self._write(rows[:-1])
        self.pending = rows[-1].copy()

    def close(self) -> None:
        if self.pending is not None:
            self._write(self.pending[None])

    def _write(self, rows: np.ndarray) -> None:
        np.savetxt(self.handle, rows, delimiter=",", fmt=[f for _, f in CSV_COLUMNS])


def _cmd_simulate(args: argparse.Namespace) -> int:
    from ..robot.model import Robot
    from ..tasks.stream import simulate_stream

    _check_output(args.csv, "--csv")
    params = _robot_params(args)
    moves = _moves(args, params)  # the task's options are checked before the device is tuned
    device = _balancing(args, params)
    robot = Robot(params)
    centre, size = _task_frame(args, params)

    def run(csv: Path | None) -> Any:  # chunk by chunk: memory stays bounded on any task length
        if csv is None:
            return simulate_stream(robot, moves, device, args.dt, args.method, max_samples=args.max_samples)
        with open(csv, "w", encoding="utf-8") as handle:
            writer = _CsvWriter(handle)
            summary = simulate_stream(
                robot,
                moves,
                device,
                args.dt,
                args.method,
                max_samples=args.max_samples,
                on_chunk=writer.chunk,
            )
            writer.close()
            return summary

    found: list[Any] = []
    if args.csv is None:
        found.append(run(None))
    else:
        write_atomic(args.csv, lambda p: found.append(run(p)), "--csv")
    summary = found[0]
    peaks, power = summary.tau_peak, summary.power_peak
    peaks_r, power_r = _rounded(peaks, peaks.max()), _rounded(power, power.max())
    tuned = args.balancing in SPRINGS
    data: dict[str, Any] = {
        "task": {
            "trajectory": args.trajectory,
            "T_vert": args.t_vert,
            "T_stop": args.t_stop,
            "centre": list(centre),
            "size": size,
            "payload": params.m_p,
            "cycle": summary.duration,
            "samples": summary.samples,
            "dt": args.dt,
        },
        "balancing": {"label": args.balancing, "T_n": args.tn if tuned else None, "tuned_with_payload": None},
        "method": args.method,
        "indexes": {"ICE": summary.ice, "tau3_max": summary.tau3_max},
        "peaks": {
            "tau": {f"tau{j + 1}": v for j, v in enumerate(peaks_r)},
            "power": {f"P{j + 1}": v for j, v in enumerate(power_r)},
        },
        "units": {
            "T_vert": "s", "T_stop": "s", "centre": "m", "size": "m", "payload": "kg", "cycle": "s",
            "dt": "s", "T_n": "s", "ICE": "N^2 m^2 s", "tau3_max": "N m", "tau": "N m", "power": "W",
        },
    }  # fmt: skip
    lines = [
        f"trajectory {args.trajectory}, T_vert = {args.t_vert:g} s, T_stop = {args.t_stop:g} s, "
        f"C = ({', '.join(f'{c:.4g}' for c in centre)}) m, d = {size:.4g} m, {args.balancing}"
        + (f" (T_n = {args.tn:g} s)" if tuned else ""),
    ]
    if tuned:
        data["balancing"]["tuned_with_payload"] = params.m_p
        retuned = " (--payload retunes it)" if args.payload is not None else ""
        lines.append(f"  spring         : tuned for T_n with the payload m_p = {params.m_p:g} kg{retuned}")
    lines += [
        f"  cycle time     : {summary.duration:.6g} s ({summary.samples} samples, {args.method})",
        f"  ICE (Eq. 48)   : {summary.ice:.6g} N^2 m^2 s",
        f"  tau3,max       : {summary.tau3_max:.6g} N m",
        "  peak torques   : " + ", ".join(f"tau{j + 1} {v:.4g}" for j, v in enumerate(peaks_r)) + " N m",
    ]
    if args.csv is not None:
        lines.append(f"  time series    : {args.csv}")
        data["csv"] = str(args.csv)
    _emit(args, data, lines)
    return 0


def _cmd_energy(args: argparse.Namespace) -> int:
    from ..drives import drive_task, load_catalogue, load_drivetrain, size_axes, with_drives
    from ..drives.drivetrain import example_drivetrain
    from ..drives.year import LineYear

    catalogue = load_catalogue(args.catalogue) if args.catalogue is not None else None
    drives = load_drivetrain(args.drive, catalogue) if args.drive is not None else example_drivetrain()
    params = with_drives(_robot_params(args), drives)
    device = _balancing(args, params)  # tuned on the robot carrying the rotors (I_eq with J3's)
    tr = _trajectory(args, params)
    cycle = drive_task(params, tr, device, drives).cycle
    e = cycle.energy
    sizing = size_axes(cycle, drives)
    data: dict[str, Any] = {
        "trajectory": args.trajectory,
        "t_vert": args.t_vert,
        "t_stop": args.t_stop,
        "balancing": args.balancing,
        "T_n": args.tn,
        "drive": str(args.drive) if args.drive is not None else "example (illustrative values)",
        "driver": drives.driver.mode,
        "cycle_s": cycle.duration,
        "supply_J": e.supply,
        "regenerated_J": e.regenerated,
        "dumped_J": e.dumped,
        "copper_J": e.copper.tolist(),
        "friction_J": e.friction.tolist(),
        "gear_J": e.gear.tolist(),
        "positive_work_J": e.positive_work.tolist(),
        "axes": [dataclasses.asdict(a) | {"passes": a.passes} for a in sizing],
    }
    lines = [
        f"trajectory {args.trajectory}, T_vert = {args.t_vert:g} s, T_stop = {args.t_stop:g} s, "
        f"{args.balancing}"
        + (f" (T_n = {args.tn:g} s)" if args.balancing in SPRINGS else "")
        + f", drives: {data['drive']}, driver {drives.driver.mode}",
        f"  cycle time      : {cycle.duration:.6g} s",
        f"  from the supply : {e.supply:.6g} J per cycle (regenerated {e.regenerated:.4g} J, "
        f"dumped {e.dumped:.4g} J)",
        "  copper loss     : " + ", ".join(f"J{j + 1} {v:.4g}" for j, v in enumerate(e.copper)) + " J",
        "  friction loss   : " + ", ".join(f"J{j + 1} {v:.4g}" for j, v in enumerate(e.friction)) + " J",
        "  gear loss       : " + ", ".join(f"J{j + 1} {v:.4g}" for j, v in enumerate(e.gear)) + " J",
    ]
    for j, a in enumerate(sizing):
        verdict = "ok" if a.passes else "FAILS " + ",".join(a.failed)
        lines.append(
            f"  J{j + 1} {a.motor:<10}: RMS {a.rms:.4g}/{a.tau_cont:.4g} N m, peak {a.peak:.4g}/"
            f"{a.tau_peak:.4g} N m, speed {a.speed:.4g}/{a.speed_max:.4g} rad/s, "
            f"margins " + ", ".join(f"{k} {v:+.0%}" for k, v in a.margins.items()) + f": {verdict}"
        )
    if (args.cycles_per_year is None) != (args.grid_intensity is None):
        raise Rr4rrError("a line's year needs both --cycles-per-year and --grid-intensity")
    if args.cycles_per_year is not None:
        year = LineYear(args.cycles_per_year, e.supply, args.grid_intensity, args.robots)
        data["year"] = {"kWh": year.energy_kwh, "kg_CO2": year.co2_kg, "robots": args.robots}
        lines.append(
            f"  a line's year   : {year.energy_kwh:.6g} kWh, {year.co2_kg:.6g} kg CO2 "
            f"({args.robots} robot(s), {args.cycles_per_year:g} cycles, {args.grid_intensity:g} kg/kWh)"
        )
    _emit(args, data, lines)
    return 0


def _cmd_map(args: argparse.Namespace) -> int:
    from ..maps.sweep import MAX_GRID_POINTS, check_map_step, grid_from_step, infeasible_summary, save, sweep

    _check_output(args.out, "--out")
    if len(set(args.trajectory)) != len(args.trajectory):
        raise ParameterError(f"--trajectory lists a trajectory twice: {' '.join(args.trajectory)}")
    if len(set(args.stop_ratio)) != len(args.stop_ratio):
        raise ParameterError(f"--stop-ratio lists a ratio twice: {' '.join(map(str, args.stop_ratio))}")
    if args.min >= args.max:
        raise ParameterError(f"--min {args.min:g} must be below --max {args.max:g}")
    points = (args.max - args.min) / args.step + 1
    cells = points**2 * len(args.trajectory) * len(args.stop_ratio)
    if points > MAX_GRID_POINTS or cells > args.max_cells:
        raise ParameterError(
            f"--step {args.step:g} from --min {args.min:g} to --max {args.max:g} gives {points:.3g} periods "
            f"per axis, {cells:.3g} map cells, above --max-cells {args.max_cells}"
            + (f" (and above {MAX_GRID_POINTS} points per axis)" if points > MAX_GRID_POINTS else "")
        )
    grid = grid_from_step(args.step, args.min, args.max)
    try:
        check_map_step(args.trajectory, args.stop_ratio, grid, args.dt)
    except ParameterError as err:
        raise ParameterError(f"--dt {args.dt:g} with periods {args.min:g} to {args.max:g} s: {err}") from None
    params = _robot_params(args)
    t0 = time.perf_counter()
    ds = sweep(
        params,
        T_n=grid,
        T_vert=grid,
        trajectories=args.trajectory,
        stop_ratios=args.stop_ratio,
        dt=args.dt,
        method=args.method,
        executor="serial" if args.serial else "process",
        progress=False if args.json else None,
        options=_device_options(args),
        max_cells=args.max_cells,
    )
    write_atomic(args.out, lambda p: save(ds, p), "--out")
    res = ds["resonance"].sel(T_vert=grid[0])
    seconds = time.perf_counter() - t0
    by_scenario = [
        (
            str(tr),
            f"{sr:g}",
            str(sp),
            str(ix),
            _finite_or_none(res.sel(trajectory=tr, stop_ratio=sr, spring=sp, index=ix)),
        )  # null where the tuning does not exist (NaN in the map)
        for tr in res["trajectory"].values
        for sr in res["stop_ratio"].values
        for sp in res["spring"].values
        for ix in res["index"].values
    ]
    nested: dict[str, Any] = {}
    for tr, sr, sp, ix, value in by_scenario:
        nested.setdefault(tr, {}).setdefault(sr, {}).setdefault(sp, {})[ix] = value
    infeasible = infeasible_summary(ds)
    data = {
        "out": str(args.out),
        "seconds": seconds,
        "grid": grid.tolist(),
        "resonance_at_fastest": {"T_vert": float(grid[0]), "spring_minus_EB": nested},
        "infeasible": [{"balancing": b, "T_n_count": n, "reason": why} for b, n, why in infeasible],
        "units": {
            "seconds": "s",
            "grid": "s",
            "T_vert": "s",
            "spring_minus_EB": "% of WB, by trajectory, stop ratio (of T_vert), spring, index",
        },
    }
    lines = [f"wrote {args.out}: {len(grid)} x {len(grid)} map in {seconds:.1f} s"]
    for label, count, why in infeasible:
        lines.append(f"  {label}: {count} of {len(grid)} T_n infeasible (NaN in the map): {why}")
    lines += [f"  at T_vert = {grid[0]:g} s, spring - EB [% of WB]:"]
    lines += [
        f"    {tr}, stop {sr} T_vert, {sp} {ix:8s} " + ("infeasible" if v is None else f"{v:8.2f}")
        for tr, sr, sp, ix, v in by_scenario
    ]
    _emit(args, data, lines)
    return 0


def _cmd_design(args: argparse.Namespace) -> int:
    from ..design.api import design_spring, load_bounds
    from ..design.mix import load_mix
    from ..robot.model import Robot

    mix = load_mix(args.tasks)
    bounds = None
    if args.bounds is not None:
        ts_bounds, ls_bounds = load_bounds(args.bounds)
        bounds = ts_bounds if args.spring == "ts" else ls_bounds
    design = design_spring(
        mix,
        args.spring,
        args.objective,
        robot=Robot(_robot_params(args)),
        bounds=bounds,
        material=args.material,
        progress=not (args.quiet or args.json),
    )
    ref = design.references
    lines = [
        f"optimal {design.device.label} for {len(mix.tasks)} task(s), objective {design.objective}:",
        f"  {design.objective} = {design.value:.6g} {design.unit} (WB {ref['WB']:.6g}, EB {ref['EB']:.6g}, "
        f"tuned to T_n = T_vert {ref['tuned']:.6g}; {design.vs_eb_pct:+.1f} % vs EB)",
        *(f"  {name:8s} = {value:.6g}" for name, value in design.parameters.items()),
        f"  active constraints: {', '.join(design.active) or 'none'}",
        f"  check: best of the grid/other starts {design.grid_best:.6g} (gap {design.grid_gap:+.2e})",
    ]
    coil = design.extra.get("coil")
    if coil is not None:
        c = coil["spring"]
        lines.append(
            f"  coil spring ({c['material']}): d = {c['d'] * 1e3:.3g} mm, D = {c['D'] * 1e3:.3g} mm, "
            f"N_a = {c['N_a']:.3g}, L0 = {c['free_length'] * 1e3:.4g} mm, mass {c['mass']:.3g} kg, "
            + ("feasible" if coil["feasible"] else "infeasible: " + "; ".join(c["reasons"]))
        )
    _emit(args, design.to_dict(), lines)
    return 0


def _cmd_view(args: argparse.Namespace) -> int:
    from ..robot.model import Robot
    from .viz import RobotViewer, write_html

    _check_output(args.html, "--html")
    params = _robot_params(args)
    tr = _trajectory(args, params)
    robot = Robot(params)
    spring = _balancing(args, params)
    if args.html is not None:  # no server at all: the scene is built in this process
        write_html(args.html, tr, robot, spring)
        print(f"wrote {args.html}")
        return 0
    host = "0.0.0.0" if args.listen_all else "127.0.0.1"
    if args.listen_all:
        print("rr4rr: warning: --listen-all serves the viewer to the whole network", file=sys.stderr)
    viewer = RobotViewer(robot, spring, web_host=host)
    try:
        viewer.animate(tr)
        print(f"meshcat viewer: {viewer.url} (Ctrl-C to stop)", flush=True)
        print("  playback: Open Controls > Animations (play, pause, reset, time, timeScale)", flush=True)
        deadline = None if args.seconds is None else time.monotonic() + args.seconds
        while deadline is None or time.monotonic() < deadline:
            time.sleep(0.2)
    except KeyboardInterrupt:
        pass
    finally:
        viewer.close()
    return 0


# ---------------------------------------------------------------------------------------------- parser
def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``rr4rr`` with all its subcommands."""
    parser = _Parser(
        prog="rr4rr",
        description="Dynamics and natural motion of the RR-4R-R robot (Bruzzone, Verotti, Fanghella).",
    )
    parser.add_argument("--version", action="version", version=f"rr4rr_pin {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=_Parser)

    def add(name: str, help_text: str, func: Callable[[argparse.Namespace], int]) -> argparse.ArgumentParser:
        p = sub.add_parser(name, help=help_text, description=help_text)
        p.add_argument(
            "--params", type=Path, help="robot parameters, a TOML or YAML file (default: the paper's)"
        )
        p.set_defaults(func=func)
        return p

    def task_options(p: argparse.ArgumentParser) -> None:
        p.add_argument(
            "--trajectory", choices=("S", "R"), default="S", help="square S or radial R (default S)"
        )
        p.add_argument(
            "--t-vert", type=_positive("--t-vert", MAX_PERIOD), default=1.0, help="vertical period T_vert [s]"
        )
        p.add_argument(
            "--t-stop", type=_non_negative("--t-stop", MAX_STOP), default=0.0, help="stop after each move [s]"
        )
        p.add_argument(
            "--tn",
            type=_number("--tn", 1e-3, MAX_PERIOD, strict=False),
            help="natural period T_n of TS/LS [s] (default: T_vert)",
        )
        p.add_argument(
            "--payload",
            type=_non_negative("--payload", MAX_PAYLOAD),
            help=f"payload m_p [kg] (default: m_p of --params, else the paper's {RobotParams().m_p:g} kg); "
            "a spring (TS, LS) is tuned with it, so a new payload retunes the spring",
        )
        p.add_argument(
            "--dt",
            type=_number("--dt", 1e-6, MAX_DT, strict=False),
            default=1e-3,
            help="time step [s] (default 1e-3; at least 20 steps per move)",
        )
        p.add_argument(
            "--max-samples",
            type=_count("--max-samples", 10**9),
            default=MAX_TASK_SAMPLES,
            help=f"refuse a task of more samples (default {MAX_TASK_SAMPLES}; about 1.5 kB each)",
        )
        p.add_argument(
            "--centre",
            nargs=3,
            type=_finite("--centre"),
            metavar=("X", "Y", "Z"),
            help="centre C of the task [m] (default: the paper's C scaled to the robot's reach l1 + l3)",
        )
        p.add_argument(
            "--size",
            type=_positive("--size", MAX_LENGTH),
            help="half side d of the square, radius of R [m] (default: the paper's d scaled likewise)",
        )

    rep = add(
        "reproduce",
        "regenerate every result of the paper (figures, results.json, report.html)",
        _cmd_reproduce,
    )
    rep.add_argument("--out", type=Path, default=Path("results"), help="output folder (default: results/)")
    rep.add_argument("--quiet", action="store_true", help="no progress bar")
    rep.add_argument(
        "--jobs",
        type=_count("--jobs", 1024),
        help="studies run side by side in this many processes (default: RR4RR_WORKERS, else the cores)",
    )

    tune = add("tune", "spring parameters for a wanted natural period", _cmd_tune)
    tune.add_argument(
        "--tn",
        type=_number("--tn", 1e-3, MAX_PERIOD, strict=False),
        required=True,
        help="natural period T_n [s]",
    )
    tune.add_argument(
        "--payload",
        type=_non_negative("--payload", MAX_PAYLOAD),
        help=f"payload m_p [kg] the springs are tuned with (default: m_p of --params, else the paper's "
        f"{RobotParams().m_p:g} kg)",
    )
    tune.add_argument(
        "--spring", choices=("ts", "ls", "both"), default="both", help="which spring (default both)"
    )
    tune.add_argument("--json", action="store_true", help="print JSON")

    sim = add("simulate", "torques, power, ICE and tau3,max of a pick-and-place task", _cmd_simulate)
    task_options(sim)
    sim.add_argument("--balancing", choices=LABELS, default="LS", help="balancing device (default LS)")
    sim.add_argument(
        "--method",
        choices=("pinocchio", "pinocchio_forces", "closed_form"),
        default="pinocchio",
        help="dynamics (pinocchio_forces: the device as body forces, the cross-check)",
    )
    sim.add_argument("--csv", type=Path, help="write the time series to this CSV file")
    sim.add_argument("--json", action="store_true", help="print JSON")

    en = add("energy", "energy per cycle through the drives [J], losses and motor sizing", _cmd_energy)
    task_options(en)
    en.add_argument("--balancing", choices=LABELS, default="LS", help="balancing device (default LS)")
    en.add_argument("--drive", type=Path, help="drivetrain file, TOML or YAML (default: the example's)")
    en.add_argument("--catalogue", type=Path, help="motor catalogue for the drive file's motor names")
    en.add_argument(
        "--cycles-per-year", type=_positive("--cycles-per-year", 1e12), help="cycles of one robot"
    )
    en.add_argument(
        "--grid-intensity", type=_non_negative("--grid-intensity", 100.0), help="grid intensity [kg CO2/kWh]"
    )
    en.add_argument(
        "--robots", type=_count("--robots", 10**6), default=1, help="robots in the line (default 1)"
    )
    en.add_argument("--json", action="store_true", help="print JSON")

    mp = add("map", "a (T_n, T_vert) design map of ICE and tau3,max, to NetCDF", _cmd_map)
    mp.add_argument(
        "--out", type=Path, default=Path("design_map.nc"), help="NetCDF file (default design_map.nc)"
    )
    mp.add_argument(
        "--step", type=_positive("--step", MAX_PERIOD), default=0.05, help="grid step [s] (default 0.05)"
    )
    mp.add_argument(
        "--min", type=_positive("--min", MAX_PERIOD), default=0.4, help="smallest period [s] (default 0.4)"
    )
    mp.add_argument(
        "--max", type=_positive("--max", MAX_PERIOD), default=2.2, help="largest period [s] (default 2.2)"
    )
    mp.add_argument("--trajectory", nargs="+", choices=("S", "R"), default=["S", "R"], help="trajectories")
    mp.add_argument(
        "--stop-ratio",
        nargs="+",
        type=_non_negative("--stop-ratio", 10.0),
        default=[0.0, 0.2],
        help="stops as fractions of T_vert (default 0 0.2)",
    )
    mp.add_argument(
        "--dt",
        type=_number("--dt", 1e-6, MAX_DT, strict=False),
        default=1e-3,
        help="time step [s] (default 1e-3)",
    )
    mp.add_argument(
        "--max-cells",
        type=_count("--max-cells", 10**9),
        default=MAX_CELLS,
        help=f"refuse a map of more cells, T_n x T_vert x trajectories x stop ratios (default {MAX_CELLS})",
    )
    mp.add_argument(
        "--method",
        choices=("pinocchio", "closed_form"),
        default="closed_form",
        help="dynamics: the compiled closed form (default) or Pinocchio, the referee (equal to 1e-9)",
    )
    mp.add_argument("--serial", action="store_true", help="run in this process (no process pool)")
    mp.add_argument("--json", action="store_true", help="print JSON")

    des = add("design", "the task-optimal spring (TS or LS and its attachment) for a task mix", _cmd_design)
    des.add_argument("--tasks", type=Path, required=True, help="task mix, a TOML or YAML file of [[task]]")
    des.add_argument("--spring", choices=("ts", "ls"), default="ts", help="torsional or linear (default ts)")
    des.add_argument(
        "--objective",
        default="ice",
        help="ice, tau3max, ice+tau3_max or any registered metric (default ice)",
    )
    des.add_argument("--bounds", type=Path, help="design bounds, a TOML or YAML file with [ts] / [ls] tables")
    des.add_argument(
        "--material",
        choices=("music_wire", "hard_drawn", "stainless_302", "chrome_silicon"),
        default="music_wire",
        help="wire of the LS coil spring sized for the design (default music_wire)",
    )
    des.add_argument("--quiet", action="store_true", help="no progress bar")
    des.add_argument("--json", action="store_true", help="print JSON")

    view = add("view", "the robot and a task in the meshcat browser viewer", _cmd_view)
    task_options(view)
    view.add_argument("--balancing", choices=LABELS, default="LS", help="device drawn (default LS)")
    view.add_argument("--html", type=Path, help="write a self-contained HTML animation instead of serving")
    view.add_argument("--seconds", type=_positive("--seconds", 1e7), help="serve for this long, then stop")
    view.add_argument(
        "--listen-all",
        action="store_true",
        help="serve the viewer on every network interface (default: 127.0.0.1 only; a warning is printed)",
    )
    return parser


def _raise_terminated(signum: int, frame: Any) -> NoReturn:
    raise _Terminated


def _quiet_stdout() -> None:
    """After a closed pipe: point stdout at /dev/null so the interpreter's final flush is silent."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):  # pragma: no cover - stdout without a descriptor
        pass


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``rr4rr`` console script; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if getattr(args, "tn", None) is None and getattr(args, "balancing", "WB") in SPRINGS:
        args.tn = args.t_vert  # resonance by default
    previous = None
    if threading_main():
        previous = signal.signal(signal.SIGTERM, _raise_terminated)
    try:
        return int(args.func(args))
    except (Rr4rrError, ValueError, OSError) as err:
        if isinstance(err, BrokenPipeError):
            _quiet_stdout()
            return EXIT_SIGPIPE
        print(f"rr4rr: error: {' '.join(str(err).split())}", file=sys.stderr)
        return EXIT_USER_ERROR
    except MemoryError:
        print("rr4rr: error: out of memory; ask for less (--max-samples, --max-cells)", file=sys.stderr)
        return EXIT_USER_ERROR
    except KeyboardInterrupt:
        return _interrupted("interrupted", EXIT_SIGINT, argv is None)
    except _Terminated:
        return _interrupted("terminated", EXIT_SIGTERM, argv is None)
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def _interrupted(what: str, status: int, leave_now: bool) -> int:
    """Report an interrupt; from the command line, end the process at once.

    Every cleanup of the package has run in its ``finally`` blocks by now (workers
    terminated, temporary files removed, servers stopped). The interpreter's own exit
    would then join the process pool's manager thread, which can deadlock once its
    workers were terminated (CPython 3.11), so the command ends with ``os._exit``.
    Called in-process (``main(argv)``), it returns the status.
    """
    print(f"rr4rr: {what}", file=sys.stderr)
    if not leave_now:
        return status
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # pragma: no cover - a closed stream
            pass
    os._exit(status)


def threading_main() -> bool:
    """Whether this is the main thread (only it may set signal handlers)."""
    import threading

    return threading.current_thread() is threading.main_thread()


if __name__ == "__main__":
    sys.exit(main())
