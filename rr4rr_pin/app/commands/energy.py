"""``rr4rr energy``: joules per cycle through the drives, losses, motor sizing and selection, a year."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from ..options import add_device, add_files, add_task, count, design_of, device_kind, number
from ..output import device_dict, device_line, emit

NAME = "energy"
HELP = "energy per cycle through the drives [J], losses, motor sizing and the choice of a motor"


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The options of ``energy``."""
    from ...drives.selection import SELECT_BY

    add_files(p)
    add_task(p)
    add_device(p)
    p.add_argument(
        "--drive",
        type=Path,
        help="drivetrain file, TOML or YAML (default: the design file's, else the example's)",
    )
    p.add_argument(
        "--catalogue",
        type=Path,
        help="motor catalogue added to the example motors (for --drive's motor names and --select)",
    )
    p.add_argument(
        "--catalogue-only", action="store_true", help="use only --catalogue's motors, not the example's"
    )
    p.add_argument(
        "--select",
        choices=("J1", "J2", "J3", "J4"),
        help="choose the motor of this joint from the catalogue: it must pass every task",
    )
    p.add_argument(
        "--select-by",
        choices=SELECT_BY,
        default="size",
        help="size: the smallest motor that passes (default); energy: the one of least joules per cycle",
    )
    p.add_argument(
        "--cycles-per-year", type=number("--cycles-per-year", 0.0, 1e12, True), help="cycles of one robot"
    )
    p.add_argument(
        "--grid-intensity",
        type=number("--grid-intensity", 0.0, 100.0, unit="kg CO2/kWh"),
        help="grid intensity [kg CO2/kWh]",
    )
    p.add_argument(
        "--robots", type=count("--robots", 10**6), default=1, help="robots in the line (default 1)"
    )
    p.add_argument("--json", action="store_true", help="print JSON")


def _catalogue(args: argparse.Namespace) -> Any:
    from ...drives.catalogue import example_catalogue, load_catalogue

    if args.catalogue_only and args.catalogue is None:
        raise ValueError("--catalogue-only needs --catalogue FILE")
    if args.catalogue is None:
        return example_catalogue()
    own = load_catalogue(args.catalogue)
    return own if args.catalogue_only else example_catalogue().merged(own)


def run(args: argparse.Namespace) -> int:
    """Every task of the design through the drives."""
    from ...drives.drivetrain import example_drivetrain, load_drivetrain
    from ...drives.runs import drive_mix
    from ...drives.selection import select_axis_motor
    from ...drives.summary import year_summary
    from ...drives.year import LineYear
    from ...errors import ParameterError

    if (args.cycles_per_year is None) != (args.grid_intensity is None):
        raise ParameterError("a line's year needs both --cycles-per-year and --grid-intensity")
    design = design_of(args)
    catalogue = _catalogue(args)
    if args.drive is not None and design.drives is not None:
        raise ParameterError("--drive and the design file's [drives] both give the drives: give one")
    if args.drive is not None:
        drives, source = load_drivetrain(args.drive, catalogue), str(args.drive)
    elif design.drives is not None:
        drives, source = design.drives, f"{args.design} [drives]"
    else:
        drives, source = example_drivetrain(), "example (illustrative values)"
    design = design.with_drives(drives)  # the robot carries the rotors: I_eq, the tuning see the J3 rotor
    kind = device_kind(args, design)
    data: dict[str, Any] = {}
    lines: list[str] = []
    if args.select is not None:
        axis = int(args.select[1]) - 1
        mix = design.mix
        tasks = [spec.sample(design.params(), mix.dt) for spec in mix.tasks]
        choice = select_axis_motor(
            design.robot.params(),
            tasks,
            lambda p: design.device(kind, args.tn, params=p),
            drives,
            axis,
            catalogue,
            by=args.select_by,
            weights=list(mix.shares),
        )
        drives = drives.with_drive(axis, drives.drives[axis].with_motor(choice.motor))
        design = design.with_drives(drives)
        data["selection"] = {
            "joint": args.select,
            "by": args.select_by,
            "catalogue": catalogue.name,
            "motor": choice.motor.to_dict(),
            "supply": choice.energy,
            "tried": [
                {
                    "motor": t.name,
                    "passes": t.passes,
                    "failed": [list(f) for f in t.failed],
                    "supply": t.energy,
                }
                for t in choice.tried
            ],
        }
        lines.append(
            f"{args.select}: motor {choice.motor.name} chosen from {catalogue.name} by {args.select_by} "
            f"({len(choice.tried)} tried; passes every task, {choice.energy:.6g} J per cycle)"
        )
    params = design.params()
    device, tuned = design.device(kind, args.tn), design.tuned_to(kind, args.tn)
    result = drive_mix(params, design.mix, device, drives)
    data |= {
        "balancing": device_dict(device, tuned, params.m_p),
        "drive": source,
        "driver": drives.driver.mode,
    }
    data |= result.to_dict()
    lines = [
        f"{device_line(device, tuned, params.m_p, args.payload is not None)}",
        f"drives: {source}, driver {drives.driver.mode}",
    ] + lines
    for i, r in enumerate(result.runs):
        e = r.cycle.energy
        lines += [
            f"task {i} ({r.spec.label}, weight {r.share:.4g}): cycle {r.cycle.duration:.6g} s",
            f"  from the supply : {e.supply:.6g} J per cycle (regenerated {e.regenerated:.4g} J, "
            f"dumped {e.dumped:.4g} J)",
            "  copper loss     : " + _joules(e.copper, e.supply),
            "  friction loss   : " + _joules(e.friction, e.supply),
            "  gear loss       : " + _joules(e.gear, e.supply),
        ]
        for j, a in enumerate(r.sizing):
            verdict = "ok" if a.passes else "FAILS " + ",".join(a.failed)
            margins = ", ".join(f"{k} {v:+.0%}" for k, v in a.margins.items())
            lines.append(
                f"  J{j + 1} {a.motor:<10}: RMS {a.rms:.4g}/{a.tau_cont:.4g} N m, peak {a.peak:.4g}/"
                f"{a.tau_peak:.4g} N m, speed {a.speed:.4g}/{a.speed_max:.4g} rad/s, "
                f"margins of the ratings {margins}: {verdict}"
            )
    if len(result.runs) > 1:
        lines.append(f"weighted mean from the supply: {result.supply:.6g} J per cycle")
    if args.cycles_per_year is not None:
        year = LineYear(args.cycles_per_year, result.supply, args.grid_intensity, args.robots)
        data["year"] = year_summary(year)
        lines.append(
            f"a line's year: {year.energy_kwh:.6g} kWh, {year.co2_kg:.6g} kg CO2 "
            f"({args.robots} robot(s), {args.cycles_per_year:g} cycles, {args.grid_intensity:g} kg CO2/kWh)"
        )
    emit(args, data, lines)
    return 0


def _joules(values: Any, scale: float) -> str:
    """Joules per joint; below 1e-12 of ``scale`` is rounding noise, printed 0."""
    return (
        ", ".join(f"J{j + 1} {0.0 if abs(v) < 1e-12 * abs(scale) else v:.4g}" for j, v in enumerate(values))
        + " J"
    )
