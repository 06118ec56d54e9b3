"""The paper's experiments, one function each, as run by ``rr4rr reproduce``.

Each study takes the robot (the paper's by default) and returns a
:class:`~rr4rr_pin.results.StudyResult`: entries comparing computed numbers
with printed ones, figures, and validation numbers (residuals, drifts).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from concurrent.futures import Executor
from dataclasses import replace

import numpy as np

from ..balancing import (
    DEVICES,
    SPRINGS,
    Balancing,
    ExactBalancing,
    LinearSpring,
    TorsionalSpring,
    gravity_moment,
    make_device,
)
from ..balancing.natural_motion import FreeResponse, free_vibration, natural_period, period_vs_payload
from ..maps.sweep import sweep
from ..robot.closed_form import torques
from ..robot.model import Robot
from ..robot.params import RobotParams
from ..robot.workspace import rr4rr_workspace, scara_workspace, vertical_section, workspace_volume
from ..tasks.indexes import change_pct
from ..tasks.simulate import TaskResult, simplified_tau3, simulate, simulate_devices
from ..tasks.trajectories import Trajectory, radial_task, sample, square_task
from . import plots
from .drives_study import drives_study
from .plots import COLORS
from .readings import QUOTES
from .resonance_study import resonance_study
from .results import Entry, StudyResult, compared
from .roundings import decimals, derived_note, prints_as
from .section10 import SEC10_PAYLOAD, SEC10_SCHEDULE, SEC10_TN, fig20_account
from .values import PAPER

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
    return TorsionalSpring.balanced(params, ls.equivalent_stiffness()), ls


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
        compared("sec5.T_n", tn, "see docs/errata.md, natural period"),
    ]
    responses: dict[float, dict[str, FreeResponse]] = {}
    drifts, closures = [], []
    for angle in TABLE1_ANGLES:
        theta0 = math.radians(angle)
        runs = {s.label: free_vibration(robot, s, theta0) for s in (ts, ls)}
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
            peak_id, period_id = f"table1.{key}.peak_deg.{a}", f"table1.{key}.period_s.{a}"
            out.entries += [
                compared(peak_id, peak, note if key == "ls" else ""),
                derived_note(compared(f"table1.{key}.peak_pct.{a}", pct, note), peak_id, angle, "peak"),
                compared(period_id, r.period, "see docs/errata.md, natural period"),
            ]
            if angle != 1.0:
                period_entry = compared(f"table1.{key}.period_pct.{a}", period_pct)
                out.entries.append(derived_note(period_entry, period_id, "sec5.T_n", "periods"))
    long_run = free_vibration(robot, ls, math.radians(20.0), periods=10)
    drifts.append(long_run.energy_drift or 0.0)
    out.figures["validation_energy_drift"] = plots.validation_energy(
        long_run, "Energy of the Pinocchio free vibration, LS, 20 deg, 10 periods"
    )
    out.validation["free_vibration_energy_drift_max"] = max(drifts)
    out.validation["free_vibration_closure_residual_max_m"] = max(closures)
    out.figures["fig05_free_vibration"] = plots.fig5_free_vibration(responses)

    payload = np.linspace(0.0, 5.0, 101)
    period = period_vs_payload(p, ls, payload)
    ref = float(period_vs_payload(p, ls, [p.m_p])[0])
    out.entries += [
        compared("fig6.T_n_min_pct", 100 * (period_vs_payload(p, ls, [0.0])[0] / ref - 1)),
        compared(
            "fig6.T_n_max_pct",
            100 * (period_vs_payload(p, ls, [2.0])[0] / ref - 1),
            "at m_p = 2 kg; +27.0 % is reached at m_p = 4.99 kg (docs/errata.md, Fig. 6)",
        ),
        Entry(
            "fig6.payload_for_27pct",
            "payload giving T_n +27.0 % vs 0.5 kg",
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
    from scipy.optimize import brentq  # on first use: ~0.6 s to import

    return float(brentq(lambda m: period_vs_payload(params, spring, [m])[0] / ref - 1 - change, 0.0, 50.0))


def tasks_study(robot: Robot) -> StudyResult:
    """Sections 6-8: trajectories S and R (Figs. 7, 13) and the torques of Figs. 8-11."""
    p = robot.params
    out = StudyResult()
    square = sample(p, square_task(1.0, params=p), label="S")
    radial = sample(p, radial_task(1.0, params=p), label="R")
    stopped = sample(p, square_task(1.0, 0.2, params=p), label="S")
    out.figures["fig07_trajectory_S"] = plots.trajectory_figure(square, "Trajectory S, T_vert = 1 s")
    out.figures["fig13_trajectory_R"] = plots.trajectory_figure(
        radial, "Trajectory R, T_vert = 1 s", ("upper center", "center right")
    )

    def simulated(tr: Trajectory, *groups: dict[str, Balancing]) -> list[dict[str, TaskResult]]:
        """Each group of devices along ``tr``: one RNEA of the robot for all (``simulate_devices``)."""
        runs = iter(simulate_devices(robot, tr, [device for group in groups for device in group.values()]))
        return [{k: next(runs) for k in group} for group in groups]

    def all_devices(tn: float) -> dict[str, Balancing]:
        return {label: make_device(label, p, tn) for label in DEVICES}

    def by_period() -> list[dict[str, Balancing]]:
        """EB, then the springs at each period of Figs. 9, 11."""
        return [{"EB": ExactBalancing()}, *(_springs(p, tn) for tn in FIG12_PERIODS)]

    checked_s, fig8, *fig9, fig10 = simulated(
        square, all_devices(1.0), all_devices(0.7), *by_period(), _springs(p, 0.7)
    )
    (checked_r,) = simulated(radial, all_devices(1.0))
    fig11 = simulated(stopped, *by_period())

    worst = 0.0
    for tr, checked in ((square, checked_s), (radial, checked_r)):
        for a in checked.values():
            b = simulate(robot, tr, a.device, "closed_form")
            worst = max(worst, float(np.abs(a.tau - b.tau).max()))
    out.validation["task_pinocchio_vs_closed_form_max_Nm"] = worst

    out.figures["fig08_torques"] = plots.fig8_torques(fig8, "Trajectory S, T_vert = 1 s, T_n = 0.7 s")
    for k in DEVICES:
        out.entries.append(
            Entry(
                f"fig8.tau3_max.{k}", f"tau3,max, S, T_vert = 1 s, T_n = 0.7 s, {k}", "N m", fig8[k].tau3_max
            )
        )

    for name, stop, tr, (eb_run, *periods) in (("fig09", 0.0, square, fig9), ("fig11", 0.2, stopped, fig11)):
        eb = eb_run["EB"]
        curves = {"EB": (tr.t, eb.tau[:, 2], COLORS["EB"], "-")}
        for tn, style, runs in zip(FIG12_PERIODS, ("--", "-", "-."), periods, strict=True):
            for k, r in runs.items():
                curves[f"{k}, T_n = {tn:g} s"] = (tr.t, r.tau[:, 2], COLORS[k], style)
                out.entries.append(
                    Entry(
                        f"fig{int(name[3:])}.tau3_max.{k}.{tn:g}",
                        f"tau3,max, S, T_stop = {stop:g} s, T_n = {tn:g} s, {k}",
                        "N m",
                        r.tau3_max,
                    )
                )
        out.entries.append(
            Entry(
                f"fig{int(name[3:])}.tau3_max.EB",
                f"tau3,max, S, T_stop = {stop:g} s, EB",
                "N m",
                eb.tau3_max,
            )
        )
        title = f"tau3, trajectory S, T_vert = 1 s, T_stop = {stop:g} s"
        out.figures[f"{name}_tau3_T_stop_{stop:g}"] = plots.tau3_comparison(
            curves, title, "upper center" if stop == 0 else "upper left"
        )

    curves = {}
    for k, run in fig10.items():
        full = run.tau[:, 2]
        simple = simplified_tau3(robot, square, run.device)
        curves[f"{k} complete (Eqs. 24/28)"] = (square.t, full, COLORS[k], "-")
        curves[f"{k} simplified (Eqs. 33/37)"] = (square.t, simple, COLORS[k], "--")
        out.entries.append(
            Entry(
                f"fig10.max_diff.{k}",
                f"max |complete - simplified tau3|, {k}, T_n = 0.7 s",
                "N m",
                float(np.abs(full - simple).max()),
            )
        )
    out.figures["fig10_complete_vs_simplified"] = plots.tau3_comparison(
        curves, "tau3, T_n = 0.7 s, T_vert = 1 s", "upper right"
    )
    return out


def _springs(params: RobotParams, tn: float) -> dict[str, Balancing]:
    """The tuned devices of the registry (TS, LS) at natural period ``tn`` [s]."""
    return {label: make_device(label, params, tn) for label in SPRINGS}


def payload_study(robot: Robot) -> StudyResult:
    """Section 10 and Fig. 20: springs tuned with a 1 kg payload, S with a variable payload."""
    loaded = robot.params.with_payload(SEC10_PAYLOAD)
    ts, ls = TorsionalSpring.tuned(loaded, SEC10_TN), LinearSpring.tuned(loaded, SEC10_TN)
    empty = robot.params.with_payload(0.0)
    tn0 = float(period_vs_payload(empty, ls, [0.0])[0])
    out = StudyResult()
    out.entries += [
        compared("sec10.k_ts", ts.k_ts),
        compared("sec10.theta3n", ts.theta3n),
        compared("sec10.k_ls", ls.k_ls),
        compared("sec10.l_und", ls.l_und),
        compared("sec10.T_n0", tn0),
    ]
    t_mean = 0.5 * (tn0 + SEC10_TN)
    by_phase = [tn0 if m == 0.0 else SEC10_TN for m in SEC10_SCHEDULE]
    for name, t_vert in (("fig20a", t_mean), ("fig20b", by_phase)):
        tr = sample(
            robot.params, square_task(t_vert, payload=list(SEC10_SCHEDULE), params=robot.params), label="S"
        )
        res = {d.label: simulate(robot, tr, d) for d in (ExactBalancing(), ts, ls)}
        eb = res["EB"].tau3_max
        out.entries += [
            _fig20_entry(f"{name}.ts_vs_eb_pct", change_pct(res["TS"].tau3_max, eb)),
            _fig20_entry(f"{name}.ls_vs_eb_pct", change_pct(res["LS"].tau3_max, eb)),
        ]
        if name == "fig20a":
            out.entries += [compared("fig20a.T_vert", t_mean), compared("fig20a.cycle", tr.duration)]
        else:
            out.entries.append(Entry("fig20b.cycle", "cycle time, T_vert by phase", "s", tr.duration))
        curves = {k: (tr.t, r.tau[:, 2], COLORS[k], "-") for k, r in res.items()}
        label = f"T_vert = {t_mean:.4f} s" if name == "fig20a" else "T_vert by phase"
        out.figures[f"{name}_variable_payload"] = plots.tau3_comparison(
            curves, f"tau3, S, variable payload, {label}", "upper left" if name == "fig20a" else "lower left"
        )
    return out


def _fig20_entry(key: str, computed: float) -> Entry:
    """A Fig. 20 percentage, with the computed account of its last digit when it prints otherwise.

    :func:`~rr4rr_pin.paper.section10.fig20_account` computes what the paper's value takes: the
    printed (rounded) springs, the printed T_n0, a finer step, an LS that can only pull, and the
    period that would print it.
    """
    entry = compared(key, computed)
    if entry.ok and prints_as(entry.computed, entry.paper or 0.0):
        return entry
    readings = {a.key: a for a in fig20_account(key)}
    digits = decimals(entry.paper or 0.0)
    springs = readings["printed_springs"]
    period = next(a for a in readings.values() if a.key.endswith("_rounded"))
    parts = [
        f"with the springs at their printed digits (k_ts {PAPER['sec10.k_ts'].value:g}, theta3n "
        f"{PAPER['sec10.theta3n'].value:g}, k_ls {PAPER['sec10.k_ls'].value:g}, l_und "
        f"{PAPER['sec10.l_und'].value:g}) the model gives {springs.value:.{digits + 2}f}"
        + (f", which prints {entry.paper:g}" if prints_as(springs.value, entry.paper or 0.0) else ""),
        f"the printed T_n0 gives {readings['printed_T_n0'].value:.{digits + 2}f}",
        f"a 0.1 ms step {readings['step_0.1ms'].value:.{digits + 2}f}",
        f"an LS that can only pull {readings['pull_only'].value:.{digits + 2}f}",
        f"{period.label.removeprefix('the ')} is {period.setting:.5f} s",
    ]
    explained = prints_as(springs.value, entry.paper or 0.0)
    if entry.ok:
        lead = f"prints {entry.computed:.{digits}f}, not {entry.paper:g}: "
    else:
        lead = "explained by rounding: " if explained else "investigated: "
    note = lead + "; ".join(parts) + " (docs/errata.md, Section 10)"
    return replace(entry, note=note, account="explained" if explained else "investigated")


def maps_study(robot: Robot, executor: Executor | str = "process") -> StudyResult:
    """Section 9: the design maps of Figs. 14-17, thresholds (Fig. 18), resonance sections (Fig. 19)."""
    ds = sweep(robot.params, executor=executor, progress=False)  # type: ignore[arg-type]
    out = StudyResult()
    out.data["sweep"] = ds
    for fig, (traj, stop) in zip(
        (14, 15, 16, 17), (("S", 0.0), ("S", 0.2), ("R", 0.0), ("R", 0.2)), strict=True
    ):
        out.figures[f"fig{fig}_map_{traj}_stop_{stop:g}"] = plots.design_map(ds, traj, stop)
    out.figures["fig18_thresholds"] = plots.fig18_thresholds(ds)
    printed = [(q.trajectory, q.stop_ratio, q.spring, q.index, PAPER[q.key].value) for q in QUOTES]
    out.figures["fig19_resonance"] = plots.fig19_resonance(ds, printed)

    resonance = ds["resonance"].sel(index="tau3_max")
    out.entries += [
        Entry(
            "fig19.ls_minus_eb_tau3_max_worst",
            "largest LS - EB tau3,max at resonance (all T_vert)",
            "% of WB",
            float(resonance.sel(spring="LS").max()),
        ),
        Entry(
            "fig19.ts_minus_eb_tau3_max_worst",
            "largest TS - EB tau3,max at resonance (all T_vert)",
            "% of WB",
            float(resonance.sel(spring="TS").max()),
        ),
    ]
    return out


def springs_beyond_study(robot: Robot, executor: Executor | str = "process") -> StudyResult:
    """Beyond the paper: EB vs springs tuned to T_n = T_vert vs task-optimal springs (ICE)."""
    from ..design.plots import scenarios_figure
    from ..design.result import breaks_text
    from ..design.scenarios import COLUMNS, compare_scenarios

    rows = compare_scenarios(robot, executor=executor)  # type: ignore[arg-type]
    out = StudyResult()
    for row in rows:
        key = f"beyond.{row.trajectory}.stop{row.stop_ratio:g}.T{row.T_vert:g}"
        for column in COLUMNS[1:]:
            note = ""
            if row.breaks.get(column):
                note = "outside the designer's default box: " + breaks_text(row.breaks[column])
            out.entries.append(
                Entry(
                    f"{key}.{column.replace(' ', '_')}",
                    f"{row.objective} of {column}, {row.label}",
                    "% of WB",
                    100.0 * row.values[column] / row.values["WB"],
                    note=note,
                )
            )
    out.figures["beyond_springs_ice"] = scenarios_figure(rows)
    return out


#: The studies ``rr4rr reproduce`` runs, in order, with a short title each.
STUDIES: list[tuple[str, Callable[[Robot], StudyResult]]] = [
    ("Kinematics and workspace (Sections 2-3)", kinematics_study),
    ("Closed form vs Pinocchio (Section 4)", validation_study),
    ("Natural motion (Section 5)", natural_motion_study),
    ("Pick-and-place torques (Sections 6-8)", tasks_study),
    ("Design maps (Section 9)", maps_study),
    ("Fig. 19 at the fastest motion: readings of Section 9", resonance_study),
    ("Variable payload (Section 10)", payload_study),
    ("Drives, joules and the SCARA (beyond the paper)", drives_study),
    ("Beyond the paper: task-optimal springs", springs_beyond_study),
]
