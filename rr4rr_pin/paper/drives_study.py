"""The drives study of ``rr4rr reproduce``: joules per cycle, energy thresholds, SCARA vs RR-4R-R.

Beyond the paper (which measures energy with ICE, Eq. 48, on purpose): the
example drivetrain (ILLUSTRATIVE values) turns the tasks into joules; the
report lists every assumption of the SCARA comparison as an entry.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..balancing.exact import ExactBalancing
from ..balancing.torsional import TorsionalSpring
from ..balancing.without import WithoutBalancing
from ..drives.drivetrain import example_drivetrain, with_drives
from ..drives.integrals import trapezoid
from ..drives.task import DriveTask, LinkDynamics
from ..maps.sweep import sweep
from ..robot.model import Robot
from ..scara.compare import EXAMPLE_SCREW, assumptions, comparisons, screw_sensitivity, task_of
from ..scara.params import ScaraParams
from . import drive_plots
from .results import Entry, StudyResult

#: The T_vert grid of the SCARA comparison [s] (small: the study stays cheap).
COMPARISON_T_VERT = (0.4, 0.8, 1.2)
#: Screw leads [m] and efficiencies [-] of the sensitivity figure.
LEADS = (0.01, 0.02, 0.03, 0.04)
EFFICIENCIES = (0.7, 0.8, 0.9)


def _tau_squared(run: DriveTask) -> float:
    """``int sum_i tau_i^2 dt`` [N^2 m^2 s]: copper losses with one R/k_t^2 on every joint torque."""
    return float(trapezoid(run.result.trajectory.t, run.result.tau**2).sum())


def _advantage(robot: Robot, figures: dict[str, Any] | None = None) -> list[Entry]:
    """TS minus EB at T_vert = 0.4 s with stops, T_n = T_vert, in points of WB: ICE, copper, positive work.

    With ``figures``, the J3 operating points of the runs against the motor's envelope are added to it.
    """
    dt = example_drivetrain()
    p = with_drives(robot.params, dt)
    task = LinkDynamics(p, task_of(p, "S", 0.4, 0.2, 1e-3))  # one task, three devices on the same drives
    runs = {
        label: task.drive_task(device, dt)
        for label, device in (
            ("WB", WithoutBalancing()),
            ("EB", ExactBalancing()),
            ("TS", TorsionalSpring.tuned(p, 0.4)),
        )
    }
    if figures is not None:
        cycles = {label: run.cycle for label, run in runs.items()}
        figures["drives_j3_operating_points"] = drive_plots.operating_points(cycles, dt, 2)
    out = []
    for key, what, value in (
        ("ice", "ICE (Eq. 48)", lambda r: r.result.ice),
        ("tau_squared", "integral of the sum of tau^2 (equal R/k_t^2 at the joints)", _tau_squared),
        ("copper", "copper loss of the motors", lambda r: r.cycle.energy.copper.sum()),
        ("positive_work", "positive mechanical work per axis", lambda r: r.cycle.energy.positive_work.sum()),
        ("supply", "energy from the supply", lambda r: r.cycle.energy.supply),
    ):
        pct = {k: 100.0 * value(r) / value(runs["WB"]) for k, r in runs.items()}
        out.append(
            Entry(
                f"drives.S.stop.0.4.ts_minus_eb.{key}",
                f"TS - EB, {what}, S with stops, T_vert = T_n = 0.4 s",
                "% of WB",
                pct["TS"] - pct["EB"],
                note="example drivetrain (illustrative values); negative: TS better",
            )
        )
    return out


def drives_study(robot: Robot) -> StudyResult:
    """Joules per cycle (example drives), Fig. 18 for E_cu and E_bus, the SCARA on the same task."""
    out = StudyResult()
    out.entries += _advantage(robot, out.figures)
    p = with_drives(robot.params, example_drivetrain())
    ds = sweep(
        p,
        T_n=np.round(np.arange(0.4, 1.61, 0.2), 10),
        T_vert=COMPARISON_T_VERT,
        trajectories=["S"],
        stop_ratios=[0.2],
        dt=2e-3,
        executor="serial",
        progress=False,
        indexes=["ICE", "E_cu", "E_bus"],
    )
    out.figures["drives_energy_thresholds"] = drive_plots.energy_thresholds(ds, ("ICE", "E_cu", "E_bus"))
    sp = ScaraParams(robot.params)
    both = comparisons(COMPARISON_T_VERT, robot.params, sp, dt=2e-3, criteria=("smallest", "energy"))
    for criterion, what in (("smallest", "smallest passing"), ("energy", "least-energy passing")):
        comparison = both[criterion]
        title = f"SCARA vs RR-4R-R, J3: {what} motor (illustrative)"
        out.figures[f"drives_scara_vs_rr4rr_{criterion}"] = drive_plots.energy_vs_t_vert(comparison, title)
        for label, values in comparison.supply.items():
            for tv, value, motor in zip(COMPARISON_T_VERT, values, comparison.motors[label], strict=True):
                out.entries.append(
                    Entry(
                        f"drives.energy.{criterion}.{label.replace(' ', '_')}.{tv:g}",
                        f"{label}: energy per cycle, S with stops, T_vert = {tv:g} s",
                        "J",
                        float(value),
                        note=f"J3 motor {motor} ({what}); illustrative drives",
                    )
                )
    energy = screw_sensitivity(LEADS, EFFICIENCIES, T_vert=0.8, scara=sp, dt=2e-3)
    out.figures["drives_screw_sensitivity"] = drive_plots.screw_sensitivity(LEADS, EFFICIENCIES, energy)
    out.figures["drives_scara_assumptions"] = drive_plots.assumptions_table(assumptions(sp, EXAMPLE_SCREW))
    return out
