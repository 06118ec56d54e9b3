"""The paper's experiments, one function each, as run by ``rr4rr reproduce``.

Each study takes the robot (the paper's by default) and returns a
:class:`~rr4rr_pin.results.StudyResult`: entries comparing computed numbers
with printed ones, figures, and validation numbers (residuals, drifts).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from . import plots
from .closed_form import torques
from .model import Robot
from .results import Entry, StudyResult, compared
from .workspace import rr4rr_workspace, scara_workspace, vertical_section, workspace_volume

#: Number of random states of the closed-form vs Pinocchio validation.
VALIDATION_SAMPLES = 5000


def kinematics_study(robot: Robot) -> StudyResult:
    """Section 2-3: the square centre's joint angles and the workspaces of Fig. 3."""
    p = robot.params
    out = StudyResult()
    centre = robot.ik([0.707, 0.0, 0.300, 0.0])
    mid = robot.ik([0.707, 0.0, p.l0 - p.l5, 0.0])
    note = (
        "the paper's theta1C, theta2C are those of C at the mid-stroke height z = l0 - l5 "
        f"(computed there: {math.degrees(mid[0]):.3f}, {math.degrees(mid[1]):.3f} deg); see docs/errata.md"
    )
    out.entries += [
        compared("sec6.theta1C_deg", math.degrees(centre[0]), note),
        compared("sec6.theta2C_deg", math.degrees(centre[1]), note),
        compared("sec6.theta3C_deg", math.degrees(centre[2])),
    ]
    plan = [rr4rr_workspace(p), scara_workspace(p)]
    section = [vertical_section(p, "rr4rr"), vertical_section(p, "scara")]
    volumes = {r: workspace_volume(p, r) for r in ("rr4rr", "scara")}
    out.entries += [
        Entry("sec3.area.rr4rr", "plan area reachable over the whole stroke, RR-4R-R", "m^2", plan[0].area),
        Entry("sec3.area.scara", "plan area, SCARA", "m^2", plan[1].area),
        Entry("sec3.volume.rr4rr", "workspace volume, RR-4R-R", "m^3", volumes["rr4rr"]),
        Entry("sec3.volume.scara", "workspace volume, SCARA with the same stroke", "m^3", volumes["scara"]),
        Entry(
            "sec3.volume_ratio",
            "RR-4R-R / SCARA workspace volume ('slightly smaller')",
            "-",
            volumes["rr4rr"] / volumes["scara"],
        ),
    ]
    out.figures["fig03_workspace"] = plots.fig3_workspace(plan, section)
    return out


def validation_study(robot: Robot, n: int = VALIDATION_SAMPLES, seed: int = 0) -> StudyResult:
    """Closed form (Eqs. 24, 29-31, errata applied) vs Pinocchio RNEA + loop projection."""
    rng = np.random.default_rng(seed)
    lo, hi = np.array(robot.params.joint_ranges).T
    q = rng.uniform(lo, hi, size=(n, 4))
    qd, qdd = rng.normal(scale=2.0, size=(n, 4)), rng.normal(scale=10.0, size=(n, 4))
    diff = torques(robot.params, q, qd, qdd) - robot.inverse_dynamics(q, qd, qdd)
    out = StudyResult()
    out.validation["closed_form_vs_pinocchio_max_Nm"] = float(np.abs(diff).max())
    out.validation["closed_form_vs_pinocchio_samples"] = float(n)
    out.figures["validation_closed_form"] = plots.validation_residuals(
        {f"tau{j + 1}": diff[:, j] for j in range(4)}
    )
    return out


#: The studies ``rr4rr reproduce`` runs, in order, with a short title each.
STUDIES: list[tuple[str, Callable[[Robot], StudyResult]]] = [
    ("Kinematics and workspace (Sections 2-3)", kinematics_study),
    ("Closed form vs Pinocchio (Section 4)", validation_study),
]
