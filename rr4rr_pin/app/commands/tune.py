"""``rr4rr tune``: the spring parameters for a wanted natural period (Eqs. 34, 41, 46, 47)."""

from __future__ import annotations

import argparse
import math
from typing import Any

from ..options import add_files, add_payload, design_of, number
from ..output import emit

NAME = "tune"
HELP = "spring parameters for a wanted natural period"


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The options of ``tune``."""
    from ...balancing.registry import SPRINGS
    from ...balancing.spec import MAX_PERIOD, MIN_PERIOD

    add_files(p)
    p.add_argument(
        "--tn",
        type=number("--tn", MIN_PERIOD, MAX_PERIOD, unit="s"),
        help="natural period T_n [s] (default: the design file's [spring] T_n, else its tasks' mean T_vert)",
    )
    add_payload(p, "the springs are tuned with it")
    p.add_argument(
        "--spring",
        type=str.lower,
        choices=(*(s.lower() for s in SPRINGS), "both"),
        default="both",
        help="which spring (default both)",
    )
    p.add_argument("--json", action="store_true", help="print JSON")


def run(args: argparse.Namespace) -> int:
    """Tune the springs on the design's robot (with its payload, and rotors if it has drives)."""
    from ...balancing.natural_motion import natural_period, unloaded_period
    from ...balancing.registry import SPRINGS, entry
    from ...errors import ParameterError

    design = design_of(args, task=False)
    params = design.params()
    period = args.tn if args.tn is not None else design.spring.T_n or design.resonance
    if period is None:
        raise ParameterError(
            "give the natural period --tn [s] (or a design file with [[task]] or [spring] T_n)"
        )
    args.tn = period
    data: dict[str, Any] = {"T_n": args.tn, "payload": params.m_p}
    lines = [
        f"springs for T_n = {args.tn:g} s with a payload of {params.m_p:g} kg (static balance at theta3 = 0)"
    ]
    for label in SPRINGS:
        if args.spring not in (label.lower(), "both"):
            continue
        device = design.device(label, args.tn)
        e = entry(label)
        units = dict(e.parameters)
        values = {k: v for k, v in device.to_dict().items() if k != "kind"}
        own = {k: v for k, v in values.items() if k in units}
        block: dict[str, Any] = dict(values)  # the parameters as a [spring] table spells them
        lines.append(f"{e.title} ({label}):")
        for k, v in own.items():
            degrees = f" ({math.degrees(v):.6g} deg)" if units[k] == "rad" else ""
            lines.append(f"  {k:8s}= {v:.6g} {units[k]}{degrees}")
        if e.attached:
            a = device.attachment  # type: ignore[attr-defined]
            block |= {"l_o": a.l_o, "k_ls_eq": device.equivalent_stiffness()}  # type: ignore[attr-defined]
            lines += [
                f"  length with the bars horizontal l_o = {a.l_o:.6g} m, "
                f"k_ls,eq = {block['k_ls_eq']:.6g} N m/rad (Eq. 45)",
                f"  S2 = ({a.xS2:.6g}, {a.zS2:.6g}) m on L2, S4 = ({a.xS4:.6g}, {a.zS4:.6g}) m on L4",
            ]
        block |= {"T_n_check": natural_period(params, device), "T_n0": unloaded_period(params, device)}
        lines.append(f"  T_n without payload = {block['T_n0']:.6g} s")
        data[label.lower()] = block
    emit(args, data, lines)
    return 0
