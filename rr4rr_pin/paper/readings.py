r"""Readings of Section 9: what else the paper's Fig. 19 values could mean, each one computed.

Section 9 quotes four resonance values at :math:`T_{vert} = 0.4` s (:data:`QUOTES`) that the model
of this package does not meet (``docs/errata.md``). Each value is

.. math::

    \Delta = 100\,\frac{I_{spring} - I_{EB}}{I_{WB}} \quad [\%\ \text{of WB}],
    \qquad T_n = T_{vert}

with :math:`I` the ICE of Eq. (48) or :math:`\tau_{3,max}`. A :class:`Setting` holds every choice
such a value depends on: the task (rise, size, centre, stops, the law of :math:`\theta_3`, the
elbow), the tuning of the springs (the payload, the linear or the nonlinear period), the model
(Eq. 29 as printed, an LS that can only pull), the index (the gating of Eq. 48) and the
normalization. :func:`quote_value` computes one value for a setting, from the closed form of
Eqs. 29-31 (equal to Pinocchio's to 1e-12 N m, ``tests/test_closed_form.py``); the default
setting gives exactly the design maps' resonance section (``tests/test_readings.py``).

A :class:`Reading` is one interpretation of the paper, a setting built from the paper's robot
(:data:`READINGS`, the rows of the hypothesis table of
:mod:`rr4rr_pin.paper.resonance_study`). Every choice lives here, once.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import cached_property, lru_cache

import numpy as np

from ..balancing.base import Balancing
from ..balancing.exact import ExactBalancing
from ..balancing.linear import LinearSpring
from ..balancing.registry import make_device
from ..robot.closed_form import constants, torques
from ..robot.params import RobotParams
from ..tasks.indexes import ice_integral
from ..tasks.registry import task_kind
from ..tasks.spec import TaskSpec
from ..tasks.trajectories import RISE, Trajectory
from .alternatives import (
    Index,
    Normalization,
    bus_gated,
    eq48,
    j3_only,
    of_eb,
    of_wb,
    of_wb_plus_eb,
    positive_work,
    root_of_eq48,
    strict_power,
    ungated,
    weighted_eq48,
)


@dataclass(frozen=True)
class Setting:
    """Every choice a resonance value depends on; the defaults are this package's reading.

    Attributes:
        params: the robot (``g``, ``m_p``: the task's payload).
        rise: the vertical rise ``h_t`` of the moves [m].
        size: the half side of S, the radius of R [m]; ``None``: the task frame's.
        centre: the centre C [m]; ``None``: the task frame's.
        stop: the stops [s] instead of ``stop_ratio T_vert`` (where the scenario has stops).
        movement_in_one_period: each movement between two stops lasts ``T_vert``: a move lasts
            ``T_vert`` over the kind's moves per stop (the task registry's: one for S, two for R's
            C B_i C, which then lasts ``T_vert``, not ``2 T_vert``).
        sine_theta3: ``theta3(t)`` follows the move's cosine law itself (not ``z(t)``).
        elbow: the IK branch (Eq. 2).
        tuning_payload: the payload the springs are tuned with [kg]; ``None``: the task's.
        nonlinear_period: tune the springs so that the *nonlinear* free period from the task's
            largest ``|theta3|`` is ``T_n`` (not the linearized Eq. 41).
        printed_eq29: tau1 by Eq. (29) as printed (``docs/errata.md``).
        pull_only: an LS that goes slack instead of pushing (a coil spring in tension).
        ice: the index standing for ICE.
        normalization: the percentage of Fig. 19.
        dt: the time step [s].
    """

    params: RobotParams = field(default_factory=RobotParams)
    rise: float = RISE
    size: float | None = None
    centre: tuple[float, float, float] | None = None
    stop: float | None = None
    movement_in_one_period: bool = False
    sine_theta3: bool = False
    elbow: int = 1
    tuning_payload: float | None = None
    nonlinear_period: bool = False
    printed_eq29: bool = False
    pull_only: bool = False
    ice: Index = eq48
    normalization: Normalization = of_wb
    dt: float = 1e-3


def eq29_as_printed_offset(
    params: RobotParams, theta: np.ndarray, theta_d: np.ndarray, theta_dd: np.ndarray
) -> np.ndarray:
    """``tau1`` of Eq. (29) as printed minus the corrected one [N m], (N,).

    ``(kT7/2) s2 s3 (ddth3 - dth3^2)``: the printed ``- s2 s3 dth3^2`` for the missing
    ``- s2 s3 ddth3`` (``docs/errata.md``, Eq. 29).
    """
    k = constants(params)
    return 0.5 * k.kT7 * np.sin(theta[:, 1]) * np.sin(theta[:, 2]) * (theta_dd[:, 2] - theta_d[:, 2] ** 2)


@dataclass(frozen=True)
class Quote:
    """A value Section 9 prints for Fig. 19 at ``T_vert = 0.4`` s.

    Attributes:
        key: its id in :data:`rr4rr_pin.paper.values.PAPER`.
        trajectory: ``"S"`` or ``"R"``.
        stop_ratio: the stops, a fraction of ``T_vert`` [-].
        spring: the spring compared (``"TS"``, ``"LS"``); ``other`` the one the text also names or
            leaves open.
        index: ``"ICE"`` or ``"tau3_max"``.
    """

    key: str
    trajectory: str
    stop_ratio: float
    spring: str
    other: str
    index: str


#: The four quoted values: "-51 % for R without stops, both TS and LS", "-3 % for S with stops",
#: "-37 % for LS without stops" (S; R is the same to 1.4 points), "-0.5 % for R with stops".
QUOTES = (
    Quote("fig19.ice.R.nostop.0.4", "R", 0.0, "TS", "LS", "ICE"),
    Quote("fig19.ice.S.stop.0.4", "S", 0.2, "TS", "LS", "ICE"),
    Quote("fig19.tau3_max.ls.nostop.0.4", "S", 0.0, "LS", "LS", "tau3_max"),
    Quote("fig19.tau3_max.R.stop.0.4", "R", 0.2, "TS", "LS", "tau3_max"),
)
#: The fastest motion of Figs. 14-19, where the values are quoted [s].
QUOTED_T_VERT = 0.4


def task(setting: Setting, trajectory: str, stop_ratio: float, T_vert: float) -> Trajectory:
    """The sampled scenario (a map's task: ``trajectory`` at ``T_vert`` [s], stops) under ``setting``."""
    stop = 0.0 if stop_ratio == 0 else (stop_ratio * T_vert if setting.stop is None else setting.stop)
    spec = TaskSpec(
        trajectory, T_vert, stop, rise=setting.rise, centre=setting.centre, size=setting.size, name=trajectory
    )
    if setting.movement_in_one_period:
        kind = task_kind(trajectory)
        spec = replace(spec, T_vert=T_vert * kind.stops_of(spec) / kind.moves_of(spec))
    tr = spec.sample(setting.params, setting.dt, elbow=setting.elbow)
    return sine_theta3(tr, setting.rise) if setting.sine_theta3 else tr


def sine_theta3(tr: Trajectory, rise: float) -> Trajectory:
    """``tr`` with ``theta3(t)`` on the move's cosine law ``w`` itself, between the same extremes.

    Every move of S and R starts and ends at one height and rises by ``h_t`` in the middle
    (``z = z_a + h_t w``), so ``w = (z - z_a) / h_t``; ``theta3 = theta3_a + (theta3_top -
    theta3_a) w`` with its derivatives ``w_d``, ``w_dd`` from ``z_d``, ``z_dd``.
    """
    theta, theta_d, theta_dd = tr.theta.copy(), tr.theta_d.copy(), tr.theta_dd.copy()
    z, zd, zdd = tr.x[:, 2], tr.xd[:, 2], tr.xdd[:, 2]
    low, top = theta[:, 2].min(), theta[:, 2].max()
    w = (z - z.min()) / rise
    theta[:, 2] = low + (top - low) * w
    theta_d[:, 2] = (top - low) * zd / rise
    theta_dd[:, 2] = (top - low) * zdd / rise
    return replace(tr, theta=theta, theta_d=theta_d, theta_dd=theta_dd)


def tuning_params(setting: Setting) -> RobotParams:
    """The robot the springs are tuned on: the task's, or with ``tuning_payload``."""
    p = setting.params
    return p if setting.tuning_payload is None else p.with_payload(setting.tuning_payload)


def linear_spring_period(setting: Setting, label: str, T_lin: float) -> Balancing:
    """The spring ``label`` whose *linearized* period (Eq. 41) is ``T_lin`` [s] on the tuning robot."""
    return make_device(label, tuning_params(setting), T_lin)


def period_of(setting: Setting, label: str, T_lin: float, amplitude: float) -> float:
    """The natural period [s] the setting gives the spring of linearized period ``T_lin`` [s].

    ``T_lin`` itself, or with ``nonlinear_period`` the period of the nonlinear free vibration
    (Eqs. 35/39) released at rest at ``amplitude`` [rad]:
    :func:`~rr4rr_pin.balancing.natural_motion.nonlinear_period`, equal to the return time of
    :func:`~rr4rr_pin.balancing.natural_motion.free_vibration` to 1e-9.
    """
    if not setting.nonlinear_period:
        return T_lin
    from ..balancing.natural_motion import nonlinear_period

    return nonlinear_period(tuning_params(setting), linear_spring_period(setting, label, T_lin), amplitude)


@lru_cache(maxsize=256)
def linear_period(setting: Setting, label: str, T_n: float, amplitude: float) -> float:
    """The linearized period [s] of the spring the setting tunes to ``T_n`` [s].

    With a nonlinear period rule, ``T_lin <- T_lin T_n / period_of(T_lin)`` from ``T_lin = T_n``:
    the period is nearly proportional to ``T_lin`` (the nonlinearity is a slowly varying factor),
    so a few steps reach ``|period - T_n| < 1e-10 s``; Brent's method on a bracket otherwise.
    """
    if not setting.nonlinear_period:
        return T_n
    T_lin = T_n
    for _ in range(8):
        period = period_of(setting, label, T_lin, amplitude)
        if abs(period - T_n) < 1e-10:
            return T_lin
        T_lin *= T_n / period
    from scipy.optimize import brentq  # on first use

    def gap(x: float) -> float:
        return period_of(setting, label, x, amplitude) - T_n

    return float(brentq(gap, 0.5 * T_n, 1.5 * T_n, xtol=1e-12))


def tuned_spring(setting: Setting, label: str, T_n: float, amplitude: float) -> Balancing:
    """The spring ``label`` tuned to ``T_n`` [s] under ``setting`` (payload, linear or nonlinear period).

    ``amplitude`` [rad] is the release angle of a nonlinear tuning (the task's largest ``|theta3|``).
    """
    return linear_spring_period(setting, label, linear_period(setting, label, T_n, amplitude))


def crank_moment(setting: Setting, spring: Balancing, theta3: np.ndarray) -> np.ndarray:
    """The elastic moment [N m], (N,): an LS that can only pull gives none while it would push."""
    moment = spring.torque(setting.params, theta3)
    if setting.pull_only and isinstance(spring, LinearSpring):
        moment = np.where(spring.tension(theta3) > 0.0, moment, 0.0)
    return moment


@dataclass(frozen=True)
class Scenario:
    """One scenario's WB dynamics under a setting, for any spring after.

    Attributes:
        setting: the setting.
        trajectory: the sampled task.
        tau: WB torques [N m], (N, 4).
    """

    setting: Setting
    trajectory: Trajectory
    tau: np.ndarray

    @property
    def amplitude(self) -> float:
        """The largest ``|theta3|`` of the task [rad]: the release angle of a nonlinear tuning."""
        return float(np.abs(self.trajectory.theta[:, 2]).max())

    def indexes(self, moment: np.ndarray, names: tuple[str, ...] = ("ICE", "tau3_max")) -> dict[str, float]:
        """``{"ICE": ..., "tau3_max": ...}`` (of ``names``) with the elastic ``moment`` [N m] (N,) on tau3."""
        tau3 = self.tau[:, 2] + moment
        out = {}
        if "ICE" in names:
            tau = self.tau.copy()
            tau[:, 2] = tau3
            tr = self.trajectory
            out["ICE"] = self.setting.ice(tr.t, tau, tr.theta_d)
        if "tau3_max" in names:
            out["tau3_max"] = float(np.abs(tau3).max())
        return out

    @cached_property
    def references(self) -> dict[str, dict[str, float]]:
        """The indexes of WB and EB (computed once per scenario)."""
        theta3 = self.trajectory.theta[:, 2]
        return {
            "WB": self.indexes(np.zeros_like(theta3)),
            "EB": self.indexes(ExactBalancing().torque(self.setting.params, theta3)),
        }

    def spring(self, spring: Balancing, names: tuple[str, ...] = ("ICE", "tau3_max")) -> dict[str, float]:
        """The indexes ``names`` with ``spring`` (its moment through :func:`crank_moment`)."""
        return self.indexes(crank_moment(self.setting, spring, self.trajectory.theta[:, 2]), names)

    def gap(self, label: str, index: str, T_lin: float) -> float:
        """``spring - EB`` of ``index``, the spring of linearized period ``T_lin`` [s] (Fig. 18: its sign)."""
        spring = linear_spring_period(self.setting, label, T_lin)
        return self.spring(spring, (index,))[index] - self.references["EB"][index]

    def value(self, label: str, index: str, T_n: float) -> float:
        """The Fig. 19 value of the spring ``label`` tuned to ``T_n`` [s] for ``index``, normalized [%]."""
        runs = self.references | {label: self.spring(tuned_spring(self.setting, label, T_n, self.amplitude))}
        return self.setting.normalization(runs[label][index], runs["EB"][index], runs["WB"][index])


def scenario(setting: Setting, trajectory: str, stop_ratio: float, T_vert: float) -> Scenario:
    """The WB dynamics of a scenario under ``setting``: the closed form of Eqs. 29-31 (Eq. 29 as chosen).

    The task and its torques do not depend on the index or the normalization: settings that
    differ only there share them (memoized per process).
    """
    dynamics = replace(setting, ice=eq48, normalization=of_wb)
    tr, tau = _dynamics(dynamics, trajectory, float(stop_ratio), float(T_vert))
    return Scenario(setting, tr, tau)


@lru_cache(maxsize=64)
def _dynamics(
    setting: Setting, trajectory: str, stop_ratio: float, T_vert: float
) -> tuple[Trajectory, np.ndarray]:
    """The sampled task and its WB torques [N m] (read-only: shared by the settings of one task)."""
    tr = task(setting, trajectory, stop_ratio, T_vert)
    tau = torques(setting.params, tr.theta, tr.theta_d, tr.theta_dd)
    if setting.printed_eq29:
        tau[:, 0] += eq29_as_printed_offset(setting.params, tr.theta, tr.theta_d, tr.theta_dd)
    tau.setflags(write=False)
    return tr, tau


def quote_value(
    setting: Setting, quote: Quote, T_vert: float = QUOTED_T_VERT, T_n: float | None = None, spring: str = ""
) -> float:
    """The quoted value under ``setting`` at ``T_vert`` [s] and ``T_n`` [s] (default ``T_vert``) [%]."""
    run = scenario(setting, quote.trajectory, quote.stop_ratio, T_vert)
    return run.value(spring or quote.spring, quote.index, T_vert if T_n is None else T_n)


def quote_values(setting: Setting, quote: Quote, T_vert: float = QUOTED_T_VERT) -> dict[str, float]:
    """The quoted value at resonance ``T_n = T_vert`` [s] for the quote's spring and the other [%]."""
    run = scenario(setting, quote.trajectory, quote.stop_ratio, T_vert)
    return {
        label: run.value(label, quote.index, T_vert) for label in dict.fromkeys((quote.spring, quote.other))
    }


@dataclass(frozen=True)
class Reading:
    """One interpretation of Section 9, and the setting it stands for.

    Attributes:
        key: a stable id (the key of ``results.json``'s hypothesis table).
        label: what the paper would have done, in words.
        kind: what it changes: ``"package"`` (this package's reading), ``"tuning"``, ``"task"``,
            ``"model"``, ``"index"`` or ``"normalization"``.
        build: the setting for a robot: ``params -> (setting, note)``; the note gives a fitted
            parameter's value ('' for none).
        partial: one of the readings that touch only the normalization of Fig. 19 (and so break
            no other printed number); fitted ones are partial by construction.
    """

    key: str
    label: str
    kind: str
    build: Callable[[RobotParams], tuple[Setting, str]]
    partial: bool = False


def _plain(**changes: object) -> Callable[[RobotParams], tuple[Setting, str]]:
    """A reading that sets fields of :class:`Setting` (no fitted parameter)."""

    def build(params: RobotParams) -> tuple[Setting, str]:
        return Setting(params=params, **changes), ""  # type: ignore[arg-type]

    return build


def _fitted_j12_weight(params: RobotParams) -> tuple[Setting, str]:
    """The J1/J2 weight of ICE at which the R value (first quote) is met; the other values follow.

    The springs change tau3 only, so the J1, J2 and J4 shares ``A`` are one in WB, EB and the spring:
    ``100 (J3_spring - J3_EB) / (c A12 + A4 + J3_WB) = printed`` gives ``c`` in closed form.
    """
    from .values import PAPER

    quote = QUOTES[0]
    run = scenario(Setting(params=params), quote.trajectory, quote.stop_ratio, QUOTED_T_VERT)
    theta3 = run.trajectory.theta[:, 2]
    spring = make_device(quote.spring, params, QUOTED_T_VERT)
    tr = run.trajectory

    def shares(moment: np.ndarray) -> np.ndarray:
        tau = run.tau.copy()
        tau[:, 2] += moment
        return ice_integral(tr.t, tau, tr.theta_d)

    wb = shares(np.zeros_like(theta3))
    eb = shares(ExactBalancing().torque(params, theta3))
    natural = shares(spring.torque(params, theta3))
    target = PAPER[quote.key].value
    weight = (100.0 * (natural[2] - eb[2]) / target - wb[2] - wb[3]) / (wb[0] + wb[1])
    return Setting(params=params, ice=weighted_eq48(weight)), f"fitted weight {weight:.3f}"


#: The plain readings: ``(key, label, kind, changes of Setting, partial)``, this package's first.
_PLAIN: tuple[tuple[str, str, str, dict[str, object], bool], ...] = (
    ("package", "this package: Eq. (48), % of WB, T_n = T_vert by Eq. (41)", "package", {}, False),
    (
        "tuned_empty",
        "springs tuned without payload (m_p = 0 kg), task with 0.5 kg",
        "tuning",
        {"tuning_payload": 0.0},
        False,
    ),
    (
        "tuned_1kg",
        "springs tuned with m_p = 1 kg, task with 0.5 kg",
        "tuning",
        {"tuning_payload": 1.0},
        False,
    ),
    (
        "nonlinear_period",
        "T_n the nonlinear period from the task's largest |theta3|",
        "tuning",
        {"nonlinear_period": True},
        False,
    ),
    ("ice_j3", "ICE over J3 only", "index", {"ice": j3_only}, False),
    (
        "sigma_strict",
        "sigma = 1 only where P > 0 (holding at rest is free)",
        "index",
        {"ice": strict_power},
        False,
    ),
    ("ungated", "no gating: sigma = 1 (braking costs)", "index", {"ice": ungated}, False),
    (
        "bus_gated",
        "one sigma from the sum of the powers (a shared DC bus)",
        "index",
        {"ice": bus_gated},
        False,
    ),
    ("positive_work", "positive mechanical work instead of ICE", "index", {"ice": positive_work}, False),
    ("of_eb", "percentage of EB instead of WB", "normalization", {"normalization": of_eb}, False),
    ("stop_0.2s", "T_stop = 0.2 s instead of 0.2 T_vert", "task", {"stop": 0.2}, False),
    (
        "radial_one_period",
        "R: each C B_i C within one T_vert",
        "task",
        {"movement_in_one_period": True},
        False,
    ),
    ("size_0.1", "square and star of half side / radius 0.1 m", "task", {"size": 0.1}, False),
    ("centre_0.6", "centre C at x = 0.6 m", "task", {"centre": (0.6, 0.0, 0.3)}, False),
    ("sine_theta3", "a sinusoidal theta3(t) law", "task", {"sine_theta3": True}, False),
    ("other_elbow", "the other elbow (Eq. 2, theta2 < 0)", "task", {"elbow": -1}, False),
    ("printed_eq29", "tau1 by Eq. (29) as printed", "model", {"printed_eq29": True}, False),
    ("sqrt_ice", "sqrt(ICE) instead of ICE", "index", {"ice": root_of_eq48}, True),
    (
        "of_wb_plus_eb",
        "divided by WB + EB instead of WB",
        "normalization",
        {"normalization": of_wb_plus_eb},
        True,
    ),
    ("pull_only", "an LS that can only pull (slack instead of pushing)", "model", {"pull_only": True}, False),
)
#: The readings of the hypothesis table, this package's first, the fitted one last.
READINGS: tuple[Reading, ...] = (
    *(Reading(k, label, kind, _plain(**changes), partial) for k, label, kind, changes, partial in _PLAIN),
    Reading(
        "j12_weight",
        "the J1/J2 share of ICE weighted (fitted to the R value)",
        "index",
        _fitted_j12_weight,
        True,
    ),
)
