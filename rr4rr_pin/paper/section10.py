"""Section 10 (Fig. 20) under any reading, and the account of its LS peak of Fig. 20b.

:func:`fig20` computes the four printed peak changes of Fig. 20 [% of EB] through the closed form
of Eqs. 29-31 under a :class:`~rr4rr_pin.paper.readings.Setting` (the springs tuned to
``T_n = 1 s`` with 1 kg, the unloaded phases of Fig. 20b at ``T_n0``); with the default setting it
equals the Pinocchio numbers of :func:`rr4rr_pin.paper.studies.payload_study` to 1e-9
(``tests/test_section10.py``). :func:`fig20b_account` then asks what would print the paper's
-66.6 % for LS: a shorter ``T_n0``, the printed (rounded) inputs, a finer step, an LS that can
only pull.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import partial

import numpy as np

from ..balancing.base import Balancing, gravity_moment
from ..balancing.linear import LinearSpring
from ..balancing.natural_motion import unloaded_period
from ..balancing.torsional import TorsionalSpring
from ..robot.closed_form import torques
from ..robot.params import RobotParams
from ..tasks.indexes import change_pct
from ..tasks.trajectories import sample, square_task
from .readings import Setting, crank_moment, scenario, sine_theta3, tuned_spring
from .roots import nearest_root
from .roundings import half_digit
from .values import PAPER

#: Section 10: tuning payload [kg], natural period [s] and the payload of each phase of S [kg].
SEC10_PAYLOAD, SEC10_TN, SEC10_SCHEDULE = 1.0, 1.0, (0.0, 1.0, 0.0, 1.0)


def section10_springs(setting: Setting) -> dict[str, Balancing]:
    """TS and LS tuned to ``T_n = 1 s`` with 1 kg under the setting's period rule (Section 10)."""
    loaded = replace(setting, params=setting.params.with_payload(SEC10_PAYLOAD), tuning_payload=None)
    amplitude = release_angle(setting)
    return {label: tuned_spring(loaded, label, SEC10_TN, amplitude) for label in ("TS", "LS")}


def release_angle(setting: Setting) -> float:
    """The release angle of a nonlinear tuning for Section 10 [rad]: the largest |theta3| of S at 1 s."""
    return scenario(setting, "S", 0.0, SEC10_TN).amplitude


def fig20(
    setting: Setting,
    springs: dict[str, Balancing] | None = None,
    T_n0: float | None = None,
    T_vert_a: float | None = None,
    figures: tuple[str, ...] = ("fig20a", "fig20b"),
) -> dict[str, float]:
    """Fig. 20's four peak changes vs EB [%] under the setting (Section 10: S, payload 0 / 1 kg by phase).

    Args:
        setting: the task, model and period rule (its payload fields are Section 10's own).
        springs: the TS and LS instead of :func:`section10_springs`.
        T_n0: the period of Fig. 20b's phases without payload [s] instead of the LS's unloaded
            period (Eq. 41 without payload, the printed 0.9340 s).
        T_vert_a: the period of Fig. 20a [s] instead of the mean of ``T_n0`` and 1 s.
        figures: which of the two to compute.
    """
    p = setting.params
    tuned = springs or section10_springs(setting)
    tn0 = unloaded_period(p.with_payload(SEC10_PAYLOAD), tuned["LS"])
    periods: dict[str, float | list[float]] = {
        "fig20a": 0.5 * (tn0 + SEC10_TN) if T_vert_a is None else T_vert_a,
        "fig20b": [(tn0 if T_n0 is None else T_n0) if m == 0.0 else SEC10_TN for m in SEC10_SCHEDULE],
    }
    out = {}
    for name in figures:
        t_vert = periods[name]
        moves = square_task(
            t_vert,
            payload=list(SEC10_SCHEDULE),
            d=setting.size,
            centre=setting.centre,
            rise=setting.rise,
            params=p,
        )
        tr = sample(p, moves, setting.dt, elbow=setting.elbow)
        tr = sine_theta3(tr, setting.rise) if setting.sine_theta3 else tr
        theta3 = tr.theta[:, 2]
        tau3, eb = np.empty(len(tr.t)), np.empty(len(tr.t))
        for mass in np.unique(tr.payload):
            rows = tr.payload == mass
            carrying = p.with_payload(float(mass))
            tau3[rows] = torques(carrying, tr.theta[rows], tr.theta_d[rows], tr.theta_dd[rows])[:, 2]
            eb[rows] = gravity_moment(carrying) * np.cos(theta3[rows])
        peak_eb = float(np.abs(tau3 + eb).max())
        for label, spring in tuned.items():
            peak = float(np.abs(tau3 + crank_moment(setting, spring, theta3)).max())
            out[f"{name}.{label.lower()}_vs_eb_pct"] = change_pct(peak, peak_eb)
    return out


def _offset(f: Callable[[float], float], target: float, x: float) -> float:
    return f(x) - target


def printed_springs(params: RobotParams) -> dict[str, Balancing]:
    """Section 10's TS and LS with the parameters as printed (k_ts, theta3n, k_ls, l_und, rounded)."""
    return {
        "TS": TorsionalSpring(PAPER["sec10.k_ts"].value, PAPER["sec10.theta3n"].value),
        "LS": LinearSpring(PAPER["sec10.k_ls"].value, PAPER["sec10.l_und"].value),
    }


@dataclass(frozen=True)
class Account:
    """What would print a value: one reading of it and the value it gives.

    Attributes:
        key: a stable id.
        label: the reading in words.
        value: the value it gives (the unit of the printed one).
        setting: the reading's parameter, when it has one (its unit in ``unit``), else NaN.
        unit: the unit of ``setting``.
    """

    key: str
    label: str
    value: float
    setting: float = math.nan
    unit: str = ""


def fig20_account(key: str, setting: Setting | None = None) -> list[Account]:
    """The readings of a Fig. 20 percentage ``key`` (``fig20a.*`` or ``fig20b.*``) [%].

    This package's value, the printed T_n0 (0.9340 s) and springs (their printed digits), a step of
    0.1 ms, an LS that can only pull; and the period that would print the paper's value, by
    Brent's method: ``T_n0`` of Fig. 20b's unloaded phases, or ``T_vert`` of Fig. 20a (the
    period where the value crosses the printed one, and where it crosses the half digit toward
    ours: the least change that prints it).
    """
    s = setting or Setting()
    printed = PAPER[key].value
    figure = (key.split(".")[0],)
    tn0 = unloaded_period(s.params.with_payload(SEC10_PAYLOAD), section10_springs(s)["LS"])
    accounts = [
        Account("package", "this package", fig20(s, figures=figure)[key]),
        Account(
            "printed_T_n0",
            "T_n0 as printed (0.9340 s)",
            fig20(s, T_n0=PAPER["sec10.T_n0"].value, figures=figure)[key],
        ),
        Account(
            "printed_springs",
            "springs at their printed digits",
            fig20(s, printed_springs(s.params), figures=figure)[key],
        ),
        Account("step_0.1ms", "time step 0.1 ms", fig20(replace(s, dt=1e-4), figures=figure)[key]),
        Account(
            "pull_only", "an LS that can only pull", fig20(replace(s, pull_only=True), figures=figure)[key]
        ),
    ]
    ours = accounts[0].value
    edge = printed + math.copysign(half_digit(printed), ours - printed)
    if key.startswith("fig20b"):
        name, centre, what = "T_n0", tn0, "T_n0 of the unloaded phases"

        def at(x: float) -> float:
            return fig20(s, T_n0=x, figures=figure)[key]
    else:
        name, centre, what = "T_vert", 0.5 * (tn0 + SEC10_TN), "T_vert of Fig. 20a"

        def at(x: float) -> float:
            return fig20(s, T_vert_a=x, figures=figure)[key]

    for target, tag, words in ((printed, "", "gives"), (edge, "_rounded", "first prints")):
        x = nearest_root(partial(_offset, at, target), centre, (centre - 0.02, centre + 0.02, 5e-4), 1e-6)
        accounts.append(Account(f"{name}{tag}", f"the {what} that {words} {printed:g}", target, x, "s"))
    return accounts
