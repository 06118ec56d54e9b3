"""The paper's experiments, one function each, as run by ``rr4rr reproduce``.

Each study takes the robot (the paper's by default) and returns a
:class:`~rr4rr_pin.results.StudyResult`: entries comparing computed numbers
with printed ones, figures, and validation numbers (residuals, drifts).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from scipy.optimize import brentq

from . import plots
from .closed_form import torques
from .model import Robot
from .natural_motion import FreeResponse, free_vibration, natural_period, period_vs_payload
from .params import RobotParams
from .results import Entry, StudyResult, compared
from .springs import LinearSpring, TorsionalSpring, gravity_moment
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


#: Release angles of Table 1 and Fig. 5 [deg].
TABLE1_ANGLES = (1.0, 5.0, 20.0)
#: Natural periods of Fig. 12 (and Figs. 9, 11) [s].
FIG12_PERIODS = (0.7, 1.0, 1.6)


def section5_springs(params: RobotParams) -> tuple[TorsionalSpring, LinearSpring]:
    """The springs of Section 5.3: LS with l_und/l_o = 0.6, TS with the same linear stiffness (Eq. 45)."""
    ls = LinearSpring.from_length_ratio(params, 0.6)
    k = ls.equivalent_stiffness()
    return TorsionalSpring(k, -gravity_moment(params) / k), ls


def natural_motion_study(robot: Robot) -> StudyResult:
    """Section 5: the spring tuning of 5.3, Table 1, Figs. 5, 6 and 12."""
    p = robot.params
    out = StudyResult()
    ts, ls = section5_springs(p)
    tn = natural_period(p, ls)
    out.entries += [
        compared("sec5.k_ls", ls.k_ls),
        compared("sec5.k_ts", ts.k_ts, "printed value truncated, not rounded (docs/errata.md)"),
        compared("sec5.theta3n_deg", math.degrees(ts.theta3n)),
        compared("sec5.Tn", tn, "see docs/errata.md, natural period"),
    ]
    responses: dict[float, dict[str, FreeResponse]] = {}
    drifts, closures = [], []
    for angle in TABLE1_ANGLES:
        theta0 = math.radians(angle)
        runs = {s.label: free_vibration(p, s, theta0, robot=robot) for s in (ts, ls)}
        runs["lin"] = free_vibration(p, ts, theta0, model="linear")
        responses[angle] = runs
        a = f"{angle:g}"
        for label in ("TS", "LS"):
            r, key = runs[label], label.lower()
            drifts.append(r.energy_drift or 0.0)
            closures.append(r.closure_residual or 0.0)
            peak, pct = math.degrees(r.peak), 100 * (r.peak / theta0 - 1)
            period_pct = 100 * (r.period / tn - 1)
            note = "see docs/errata.md, Table 1" if angle == 1.0 else ""
            out.entries += [
                compared(f"table1.{key}.peak_deg.{a}", peak, note if key == "ls" else ""),
                compared(f"table1.{key}.peak_pct.{a}", pct, note),
                compared(f"table1.{key}.period_s.{a}", r.period, "see docs/errata.md, natural period"),
            ]
            if angle != 1.0:
                out.entries.append(compared(f"table1.{key}.period_pct.{a}", period_pct))
    out.validation["free_vibration_energy_drift_max"] = max(drifts)
    out.validation["free_vibration_closure_residual_max_m"] = max(closures)
    out.figures["fig05_free_vibration"] = plots.fig5_free_vibration(responses)

    payload = np.linspace(0.0, 5.0, 101)
    period = period_vs_payload(p, ls, payload)
    ref = float(period_vs_payload(p, ls, [p.m_p])[0])
    out.entries += [
        compared("fig6.Tn_min_pct", 100 * (period_vs_payload(p, ls, [0.0])[0] / ref - 1)),
        compared(
            "fig6.Tn_max_pct",
            100 * (period_vs_payload(p, ls, [2.0])[0] / ref - 1),
            "at m_p = 2 kg; +27.0 % is reached at m_p = 4.99 kg (docs/errata.md, Fig. 6)",
        ),
        Entry(
            "fig6.payload_for_27pct",
            "payload giving Tn +27.0 % vs 0.5 kg",
            "kg",
            _payload_for_change(p, ls, ref, 0.27),
        ),
    ]
    out.figures["fig06_period_vs_payload"] = plots.fig6_period_vs_payload(payload, period, p.m_p)

    theta3 = np.linspace(*p.theta3_range, 141)
    moments = {
        t: {
            "TS": TorsionalSpring.tuned(p, t).torque(p, theta3),
            "LS": LinearSpring.tuned(p, t).torque(p, theta3),
        }
        for t in FIG12_PERIODS
    }
    out.figures["fig12_elastic_moments"] = plots.fig12_elastic_moments(
        theta3, gravity_moment(p) * np.cos(theta3), moments
    )
    return out


def _payload_for_change(params: RobotParams, spring: LinearSpring, ref: float, change: float) -> float:
    return float(brentq(lambda m: period_vs_payload(params, spring, [m])[0] / ref - 1 - change, 0.0, 50.0))


def payload_tuning_study(robot: Robot) -> StudyResult:
    """Section 10: springs tuned for Tn = 1 s with a 1 kg payload, and Tn without payload."""
    loaded = robot.params.with_payload(1.0)
    ts, ls = TorsionalSpring.tuned(loaded, 1.0), LinearSpring.tuned(loaded, 1.0)
    empty = robot.params.with_payload(0.0)
    out = StudyResult()
    out.entries += [
        compared("sec10.k_ts", ts.k_ts),
        compared("sec10.theta3n", ts.theta3n),
        compared("sec10.k_ls", ls.k_ls),
        compared("sec10.l_und", ls.l_und),
        compared("sec10.Tn0", float(period_vs_payload(empty, ls, [0.0])[0])),
    ]
    return out


#: The studies ``rr4rr reproduce`` runs, in order, with a short title each.
STUDIES: list[tuple[str, Callable[[Robot], StudyResult]]] = [
    ("Kinematics and workspace (Sections 2-3)", kinematics_study),
    ("Closed form vs Pinocchio (Section 4)", validation_study),
    ("Natural motion (Section 5)", natural_motion_study),
    ("Tuning for a variable payload (Section 10)", payload_tuning_study),
]
