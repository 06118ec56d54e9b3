"""``rr4rr design``: the task-optimal spring (TS, or LS and its attachment) for a task mix, and its file."""

from __future__ import annotations

import argparse
import math
import shlex
from contextlib import nullcontext
from pathlib import Path
from typing import Any

from ..options import add_files, add_limit, option_names
from ..output import emit

NAME = "design"
HELP = (
    "the task-optimal spring (TS or LS and its attachment) for a task mix, or the springs of any closed "
    "chain (--chain / --elements); --save writes the design file"
)


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The options of ``design``."""
    from ...design.api import DESIGNERS
    from ...design.elements import OBJECTIVES
    from ...design.materials import MATERIALS
    from ...tasks.metrics import METRICS
    from ...tasks.mix import MAX_MIX_SAMPLES, MAX_TASKS

    add_files(p)
    p.add_argument("--tasks", type=Path, help="task mix, a TOML or YAML file of [[task]] (or --design FILE)")
    p.add_argument(
        "--spring",
        type=str.lower,
        choices=[k.lower() for k in DESIGNERS],
        help="torsional or linear (default ts; either case)",
    )
    p.add_argument(
        "--objective",
        help=f"one of {', '.join(sorted(METRICS))}, or a weighted sum such as 0.7*ice+0.3*tau3_max "
        f"(default ice); of a chain: one of {', '.join(OBJECTIVES)}",
    )
    p.add_argument(
        "--chain",
        type=Path,
        help="design the springs of any closed chain: its loop sidecar (.loop.toml, naming the URDF)",
    )
    p.add_argument(
        "--motion",
        type=Path,
        action="append",
        help="a motion of the chain's actuated joints, a CSV of t, j, j_d, j_dd per joint (repeatable)",
    )
    p.add_argument(
        "--elements",
        type=Path,
        help="a chain design file: [[element]] tables with their [element.free] boxes (and optionally "
        "chain, [[motion]], objective), e.g. from rr4rr design --chain ... --save",
    )
    p.add_argument("--bounds", type=Path, help="design bounds, a TOML or YAML file with [ts] / [ls] tables")
    p.add_argument(
        "--material",
        choices=tuple(MATERIALS),
        default="music_wire",
        help="wire of the LS coil spring sized for the design (default music_wire)",
    )
    p.add_argument("--save", type=Path, help="write the design file (robot, spring, tasks, drives) here")
    add_limit(p, "--max-tasks", MAX_TASKS, 10**6, "refuse a mix of more tasks")
    add_limit(
        p,
        "--max-samples",
        MAX_MIX_SAMPLES,
        10**10,
        "refuse a mix of more samples, its tasks together, ~100 B each",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="print JSON")


def run(args: argparse.Namespace) -> int:
    """Design the spring of the mix on the design's robot; print it; write the design file."""
    from ...design.api import design_spring, load_bounds
    from ...errors import ParameterError
    from ...files import check_inputs, staged
    from ...robot.model import Robot
    from ...tasks.mix import load_mix
    from ..options import load_files

    if args.chain is not None or args.elements is not None or args.motion:
        return _run_chain(args)
    args.spring = args.spring or "ts"
    args.objective = args.objective or "ice"
    target = check_inputs(args.save, "--save", args.params, args.design, args.tasks, args.bounds)
    design = load_files(args)
    if args.tasks is not None:
        if design.tasks:
            raise ParameterError(f"--tasks and the design file {args.design} both give tasks: give one")
        mix = load_mix(args.tasks)
        design = design.with_tasks(mix.tasks, mix.dt)
    mix = design.mix
    mix.check_size(
        design.params(), args.max_tasks, args.max_samples, option_names("max_tasks", "max_samples")
    )
    mix.check(design.params(), names=option_names("dt", "T_vert"))  # every task's step and reach, named
    bounds = None
    if args.bounds is not None:
        ts_bounds, ls_bounds = load_bounds(args.bounds)  # both tables checked, whichever is designed
        bounds = ts_bounds if args.spring == "ts" else ls_bounds
    result = design_spring(
        mix,
        args.spring,
        args.objective,
        robot=Robot(design.params()),
        bounds=bounds,
        material=args.material,
        progress=not (args.quiet or args.json),
        attachment=design.spring.attachment,
    )
    data = result.to_dict()
    lines = _lines(result, mix)
    with nullcontext() if args.save is None else staged(args.save, "--save") as tmp:
        if tmp is not None:  # the design file replaces --save once the result is printed
            command = "rr4rr " + " ".join(shlex.quote(a) for a in getattr(args, "argv", []))
            design.with_spring(result.device).save(tmp, f"made by: {command}", "--save", atomic=False)
            data["saved"] = str(target)
            lines.append(f"wrote {args.save} (rr4rr simulate/energy/view --design {args.save})")
        emit(args, data, lines, result.units())
    return 0


def _run_chain(args: argparse.Namespace) -> int:
    """``--chain`` / ``--elements`` / ``--motion``: the springs of a closed chain; print; write the file."""
    from ...design.chain_design import ChainDesign, chain_design_of
    from ...errors import ParameterError
    from ...files import check_inputs, staged

    rr4rr_only = {
        "--params": args.params,
        "--design": args.design,
        "--tasks": args.tasks,
        "--bounds": args.bounds,
        "--spring": args.spring,
    }
    given = [name for name, value in rr4rr_only.items() if value is not None]
    if given:
        raise ParameterError(
            f"{', '.join(given)}: options of the RR-4R-R's design; a chain's design takes --chain, --motion "
            "and --elements"
        )
    if args.elements is None:
        given_chain = " and ".join(n for n, v in (("--chain", args.chain), ("--motion", args.motion)) if v)
        raise ParameterError(f"{given_chain}: a chain's design needs --elements FILE, its [[element]] tables")
    target = check_inputs(args.save, "--save", args.chain, args.elements, *(args.motion or []))
    spec: ChainDesign = chain_design_of(args.elements, args.chain, args.motion, args.objective)
    result = spec.design()
    data = result.to_dict()
    lines = chain_lines(result, spec)
    with nullcontext() if args.save is None else staged(args.save, "--save") as tmp:
        if tmp is not None:
            spec.with_elements(result.elements).relocated(Path(args.save).resolve().parent).save(tmp)
            data["saved"] = str(target)
            lines.append(
                f"wrote {args.save} (the optimum, its boxes kept: rr4rr design --elements {args.save})"
            )
        emit(args, data, lines, result.units())
    return 0


def chain_lines(result: Any, spec: Any) -> list[str]:
    """The text of a chain design: the elements with units, the objective and its references, the check."""
    from ...design.elements import OBJECTIVES, describe, units_of_actuators

    unit, ref, cert = result.unit, result.references, result.certificate
    lines = [
        f"optimal elements of {spec.chain} for {len(spec.motions)} motion(s), objective {result.objective} "
        f"({OBJECTIVES[result.objective][1]}):",
        f"  {result.objective} = {result.value:.6g} {unit}, {result.vs_without_pct:+.1f} % vs without them "
        f"({ref['without']:.6g} {unit}; as given {ref['given']:.6g} {unit})",
    ]
    for i, element in enumerate(result.elements):
        where = ", ".join(f"{k} {v}" for k, v in describe(element).items())
        lines.append(f"  element {i}: {where}")
    for name, value in result.parameters.items():
        u = result.parameter_units[name]
        shown = (
            "(" + ", ".join(f"{v:.6g}" for v in value) + ")" if isinstance(value, list) else f"{value:.6g}"
        )
        lines.append(f"    {name:28s} = {shown} {u}")
    for a, name in enumerate(result.actuated):
        one = [result.actuator_units[a]]
        largest = ""
        if len(spec.motions) > 1:
            largest = f" (the mean of the motions'; the largest {result.metrics['tau_peak'][a]:.6g} {one[0]})"
        lines.append(
            f"  {name}: ICE {result.metrics['ICE'][a]:.6g} {units_of_actuators(one, 'ICE')}, peak "
            f"{result.metrics['tau_max'][a]:.6g} {one[0]}{largest}"
        )
    lines += [
        f"  active bounds: {', '.join(result.active) or 'none'}",
        f"  check: the minimum over the coefficients there is >= its bound {cert['bound']:.6g} {unit} "
        f"(gap {cert['bound_gap']:.1e}); {cert['method']}: best {cert['grid_best']:.6g} {unit} on "
        f"{cert['grid_points']} points (relative gap {cert['grid_gap']:+.2e}: >= 0, nothing better found)",
        *(f"  note: {note}" for note in result.notes),
    ]
    return lines


def _lines(result: Any, mix: Any) -> list[str]:
    from ...design.result import breaks_text
    from ...tasks.mix import resonant_period
    from ...units import unit as unit_of

    ref, unit = result.references, result.unit
    shares = ", ".join(f"{s:.3g}" for s in mix.shares)
    if len(mix.tasks) > 8:
        shares = f"{min(mix.shares):.3g} to {max(mix.shares):.3g}"
    period = f"T_n = {resonant_period(mix.tasks):.4g} s (resonance, the tasks' mean T_vert)"
    tuned = "no tuning exists" if math.isnan(ref["tuned"]) else f"{ref['tuned']:.6g} {unit}"
    if result.reference_breaks.get("tuned"):
        tuned += f", outside the box: {breaks_text(result.reference_breaks['tuned'])}"
    from ...tasks.metrics import METRICS

    what = "; ".join(f"{n}: {METRICS[n].title}" for n in result.metrics if n in METRICS)
    lines = [
        f"optimal {result.device.label} for {len(mix.tasks)} task(s) (shares {shares}), objective "
        f"{result.objective}, the weighted mean over the tasks ({what}):",
        f"  {result.objective} = {result.value:.6g} {unit}, {result.vs_eb_pct:+.1f} % vs EB "
        f"(WB {ref['WB']:.6g} {unit}, EB {ref['EB']:.6g} {unit}, "
        f"{result.device.label} tuned to {period}: {tuned})",
        *(f"  {name:8s} = {value:.6g} {unit_of(name)}" for name, value in result.parameters.items()),
        f"  active constraints: {', '.join(result.active) or 'none'}",
        *(f"  note: {note}" for note in result.notes),
        f"  check: best of the grid/other starts {result.grid_best:.6g} {unit} "
        f"(relative gap {result.grid_gap:+.2e}: >= 0, nothing better found)",
    ]
    coil = result.extra.get("coil")
    if coil is not None:
        c = coil["spring"]
        lines.append(
            f"  coil spring ({c['material']}): d = {c['d'] * 1e3:.3g} mm, D = {c['D'] * 1e3:.3g} mm, "
            f"N_a = {c['N_a']:.3g}, L0 = {c['free_length'] * 1e3:.4g} mm, mass {c['mass']:.3g} kg, "
            + ("feasible" if coil["feasible"] else "infeasible: " + "; ".join(c["reasons"]))
        )
    return lines
