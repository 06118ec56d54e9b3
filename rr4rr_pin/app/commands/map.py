"""``rr4rr map``: a (T_n, T_vert) design map of ICE and tau3,max over the scenarios, to NetCDF (Sec. 9)."""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import TYPE_CHECKING

from ..options import add_files, add_limit, design_of, number
from ..output import emit

if TYPE_CHECKING:
    import numpy as np
    import xarray as xr

NAME = "map"
HELP = "a (T_n, T_vert) design map of ICE and tau3,max, to NetCDF"


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The options of ``map``."""
    from ...maps.cell import METHODS, TRAJECTORIES
    from ...maps.grid import MAX_CELLS, MAX_PERIOD, MAX_STOP_RATIO
    from ...tasks.mix import MAX_DT, MIN_DT

    add_files(p)
    p.add_argument(
        "--out", type=Path, default=Path("design_map.nc"), help="NetCDF file (default design_map.nc)"
    )
    p.add_argument(
        "--step",
        type=number("--step", 0.0, MAX_PERIOD, True, "s"),
        default=0.05,
        help="grid step [s] (default 0.05)",
    )
    p.add_argument(
        "--min",
        type=number("--min", 0.0, MAX_PERIOD, True, "s"),
        default=0.4,
        help="smallest period [s] (default 0.4)",
    )
    p.add_argument(
        "--max",
        type=number("--max", 0.0, MAX_PERIOD, True, "s"),
        default=2.2,
        help="largest period [s] (default 2.2)",
    )
    p.add_argument(
        "--trajectory", nargs="+", choices=TRAJECTORIES, default=list(TRAJECTORIES), help="trajectories"
    )
    p.add_argument(
        "--stop-ratio",
        nargs="+",
        type=number("--stop-ratio", 0.0, MAX_STOP_RATIO),
        default=[0.0, 0.2],
        help="stops as fractions of T_vert (default 0 0.2)",
    )
    p.add_argument(
        "--dt",
        type=number("--dt", MIN_DT, MAX_DT, unit="s"),
        default=1e-3,
        help="time step [s] (default 1e-3)",
    )
    add_limit(
        p,
        "--max-cells",
        MAX_CELLS,
        10**9,
        "refuse a map of more cells, T_n x T_vert x trajectories x stop ratios",
    )
    p.add_argument(
        "--method",
        choices=METHODS,
        default="closed_form",
        help="dynamics: the compiled closed form (default) or Pinocchio, the referee (equal to 1e-9)",
    )
    p.add_argument("--serial", action="store_true", help="run in this process (no process pool)")
    p.add_argument("--json", action="store_true", help="print JSON")


def run(args: argparse.Namespace) -> int:
    """Sweep the design's robot over the grid and write the map (once its summary is printed)."""
    from ...errors import ParameterError
    from ...files import check_inputs, staged
    from ...maps.grid import check_map_step, check_scenarios, map_grid
    from ...maps.sweep import save, sweep
    from ..options import option_names

    check_inputs(args.out, "--out", args.params, args.design)
    check_scenarios(
        args.trajectory, args.stop_ratio, {"trajectories": "--trajectory", "stop_ratios": "--stop-ratio"}
    )
    scenarios = len(args.trajectory) * len(args.stop_ratio)
    names = option_names("step", "max_cells") | {"low": "--min", "high": "--max"}
    grid = map_grid(args.step, args.min, args.max, scenarios, args.max_cells, names)
    try:
        check_map_step(args.trajectory, args.stop_ratio, grid, args.dt)
    except ParameterError as err:
        raise ParameterError(f"--dt {args.dt:g} with periods {args.min:g} to {args.max:g} s: {err}") from None
    design = design_of(args, task=False)
    t0 = time.perf_counter()
    ds = sweep(
        design.params(),
        T_n=grid,
        T_vert=grid,
        trajectories=args.trajectory,
        stop_ratios=args.stop_ratio,
        dt=args.dt,
        method=args.method,
        executor="serial" if args.serial else "process",
        progress=False if args.json else None,
        options={"LS": {"attachment": design.spring.attachment}},
        max_cells=args.max_cells,
    )
    with staged(args.out, "--out") as tmp:  # the map replaces --out only once the summary is out
        save(ds, tmp)
        seconds = time.perf_counter() - t0
        _print(args, ds, grid, seconds)
    return 0


def _print(args: argparse.Namespace, ds: xr.Dataset, grid: np.ndarray, seconds: float) -> None:
    """Print the map's summary: infeasible cells and the resonance at the fastest T_vert."""
    from ...maps.sweep import infeasible_summary, resonance_dict, resonance_rows

    infeasible = infeasible_summary(ds)
    data = {
        "out": str(args.out),
        "seconds": seconds,
        "grid": grid.tolist(),
        "resonance_at_fastest": {
            "T_vert": float(grid[0]),
            "spring_minus_EB": resonance_dict(ds, float(grid[0])),
        },
        "infeasible": [{"balancing": b, "T_n_count": n, "reason": why} for b, n, why in infeasible],
    }
    lines = [f"wrote {args.out}: {len(grid)} x {len(grid)} map in {seconds:.1f} s"]
    for label, n, why in infeasible:
        lines.append(f"  {label}: {n} of {len(grid)} T_n infeasible (NaN in the map): {why}")
    lines += [f"  at T_vert = {grid[0]:g} s, spring - EB [percentage points of WB]:"]
    lines += [
        f"    {tr}, stop {sr:g} T_vert, {sp} {ix:8s} " + ("infeasible" if v is None else f"{v:8.2f}")
        for tr, sr, sp, ix, v in resonance_rows(ds, float(grid[0]))
    ]
    emit(args, data, lines)
