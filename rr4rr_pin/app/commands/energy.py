"""``rr4rr energy``: joules per cycle through the drives, losses, motor sizing and selection, a year."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from ..options import add_device, add_files, add_task, count, design_of, device_kind, number, option_names
from ..output import device_dict, device_line, emit

NAME = "energy"
#: The drives used when neither the design file nor --drive gives any.
EXAMPLE_DRIVES = (
    "example (illustrative values; not the design's: a tuned spring is tuned without their rotors)"
)
HELP = "energy per cycle through the drives [J], losses, motor sizing and the choice of a motor"


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The options of ``energy``."""
    from ...drives.drivetrain import JOINTS
    from ...drives.selection import SELECT_BY
    from ...drives.year import MAX_CYCLES, MAX_INTENSITY, MAX_ROBOTS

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
        choices=JOINTS,
        help="choose the motor of this joint from the catalogue: it must pass every task",
    )
    p.add_argument(
        "--select-by",
        choices=SELECT_BY,
        help="size: the smallest motor that passes (default); energy: the one of least joules per cycle",
    )
    p.add_argument(
        "--cycles-per-year",
        type=number("--cycles-per-year", 0.0, MAX_CYCLES, True),
        help="cycles of one robot",
    )
    p.add_argument(
        "--grid-intensity",
        type=number("--grid-intensity", 0.0, MAX_INTENSITY, unit="kg CO2/kWh"),
        help="grid intensity [kg CO2/kWh]",
    )
    p.add_argument(
        "--robots", type=count("--robots", MAX_ROBOTS), default=1, help="robots in the line (default 1)"
    )
    p.add_argument("--json", action="store_true", help="print JSON")


def run(args: argparse.Namespace) -> int:
    """Every task of the design through the drives (and a motor chosen for a joint)."""
    from ...drives.catalogue import candidates, load_catalogue
    from ...drives.drivetrain import JOINTS, example_drivetrain, load_drivetrain
    from ...drives.runs import drive_mix
    from ...drives.selection import select_axis_motor
    from ...drives.summary import JOULES_PER_KWH, year_summary
    from ...drives.year import LineYear
    from ...errors import ParameterError

    if (args.cycles_per_year is None) != (args.grid_intensity is None):
        raise ParameterError("a line's year needs both --cycles-per-year and --grid-intensity")
    if args.catalogue_only and args.catalogue is None:
        raise ParameterError("--catalogue-only needs --catalogue FILE")
    if args.select_by is not None and args.select is None:
        raise ParameterError("--select-by chooses among the motors --select J1..J4 tries: give --select too")
    args.select_by = args.select_by or "size"
    design = design_of(args)
    own = None if args.catalogue is None else load_catalogue(args.catalogue)
    catalogue = candidates(design.catalogue, own, example=not args.catalogue_only)
    if args.drive is not None and design.drives is not None:
        raise ParameterError("--drive and the design file's [drives] both give the drives: give one")
    if args.drive is not None:  # the design's drives for this run: the robot carries their rotors
        design, source = design.with_drives(load_drivetrain(args.drive, catalogue)), str(args.drive)
    elif design.drives is not None:
        source = f"{args.design} [drives]"
    drives = design.drives if design.drives is not None else example_drivetrain()
    if design.drives is None:
        source = EXAMPLE_DRIVES
    design.mix.check(design.params(), args.max_samples, option_names("dt", "max_samples", "T_vert"))
    kind = device_kind(args, design)
    data: dict[str, Any] = {}
    lines: list[str] = []
    if args.select is not None:
        axis = JOINTS.index(args.select)
        mix = design.mix
        fixed = design.device(kind, args.tn)
        choice = select_axis_motor(
            design.robot.params(),
            [spec.sample(design.params(), mix.dt) for spec in mix.tasks],
            (lambda p: design.device(kind, args.tn, params=p))
            if design.drives is not None
            else (lambda p: fixed),
            drives,
            axis,
            catalogue,
            by=args.select_by,
            weights=list(mix.shares),
        )
        drives = drives.with_drive(axis, drives.drives[axis].with_motor(choice.motor))
        source += f", {args.select} motor {choice.motor.name} chosen from {catalogue.name}"
        if design.drives is not None:
            design = design.with_drives(drives)
        data["selection"] = {"joint": args.select, "by": args.select_by, "catalogue": catalogue.name}
        data["selection"]["tasks"] = [spec.label for spec in mix.tasks]  # the order of each "failed" list
        data["selection"] |= choice.to_dict()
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
    head = [
        device_line(device, tuned, params.m_p, args.payload is not None),
        f"drives: {source}, driver {drives.driver.mode}",
    ]
    for i, r in enumerate(result.runs):
        e = r.cycle.energy
        lines += [
            f"task {i} ({r.spec.label}, share {r.share:.4g}): cycle {r.cycle.duration:.6g} s",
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
                f"  {JOINTS[j]} {a.motor:<10}: RMS {a.rms:.4g}/{a.tau_cont:.4g} N m, peak {a.peak:.4g}/"
                f"{a.tau_peak:.4g} N m, speed {a.speed:.4g}/{a.speed_max:.4g} rad/s, "
                f"margins of the ratings {margins}: {verdict}"
            )
    if len(result.runs) > 1:
        lines.append(f"weighted mean from the supply: {result.supply:.6g} J per cycle")
    if args.cycles_per_year is not None:
        year = LineYear(args.cycles_per_year, result.supply, args.grid_intensity, args.robots)
        data["year"] = year_summary(year)
        lines.append(
            f"a line's year: {data['year']['energy'] / JOULES_PER_KWH:.6g} kWh, {year.co2_kg:.6g} kg CO2 "
            f"({args.robots} robot(s), {args.cycles_per_year:g} cycles, {args.grid_intensity:g} kg CO2/kWh)"
        )
    emit(args, data, head + lines)
    return 0


def _joules(values: Any, scale: float) -> str:
    """Joules per joint, rounding noise (below 1e-12 of ``scale``) printed 0 (:func:`.writers.rounded`)."""
    from ...tasks.writers import rounded

    return ", ".join(f"J{j + 1} {v:.4g}" for j, v in enumerate(rounded(values, scale))) + " J"
