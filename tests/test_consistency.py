r"""Pinocchio and the closed form agree on every quantity, whoever owns it (property tests).

Every physical quantity has one owner: the robot's fields live in
:class:`~rr4rr_pin.RobotParams` (``g`` included: it sets ``model.gravity``),
the coil spring's attachment points in :class:`~rr4rr_pin.Attachment`, owned by
:class:`~rr4rr_pin.LinearSpring`. A value copied to a second owner (a gravity
hard-coded in the model, attachment points stored in the robot too) goes
unnoticed on the paper robot, where the copies agree; it shows as soon as the
value changes. So these tests change the values, with ``hypothesis``:

1. random attachment points of the linear spring;
2. random gravity, the Moon's among it;
3. every field of :class:`RobotParams`, perturbed one at a time (a factor on
   the value, or on each bound of a range);

and on each input, with every device of the registry (WB, EB, TS and LS tuned
to a random ``T_n``), they compare the two paths:

(a) inverse dynamics on random states: ``Robot.inverse_dynamics`` (RNEA with the
    device's force elements, projected on the loop) vs ``closed_form.torques``;
(b) a square task: ``simulate`` through Pinocchio vs ``method="closed_form"``
    (torques, ICE and ``tau3_max``) on one shared sampling;
(c) the linearized natural period: ``natural_period`` (Eqs. 41/44) vs
    ``LockedFourBar.natural_period`` (Pinocchio alone);
(d) the free-vibration period: ``free_vibration`` with the Pinocchio model vs
    the nonlinear closed-form ODE (Eqs. 35/39).

WB and EB have no natural motion, so (c) and (d) are for TS and LS.

**Relative error.** Everything is compared at :data:`REL` = 1e-9 relative:

* a torque sample (a row ``tau`` of 4 actuator torques) by
  ``max_i |tau_i - tau_i^cf| <= REL * max(1 N m, max_i |tau_i^cf|)``: relative to
  the largest torque of the sample, so an actuator whose torque nearly
  cancels (``tau4`` with ``theta1_dd + theta2_dd + theta4_dd ~ 0``, ``tau3`` with EB) is
  judged on the scale of the others; the 1 N m floor keeps a sample of
  all-zero torques (EB at rest) from asking for 1e-9 of nothing;
* ICE, a period: ``|a - b| <= REL * |b|`` (both are > 0);
* ``tau3_max``: ``|a - b| <= REL * max(1 N m, b)``.

Both paths of (a) and (b) are exact formulations evaluated in double
precision: the worst observed differences are 8e-15 (a) and 1.5e-13 (b), so
1e-9 leaves four orders of margin, and it is still far below what a stale copy
of a field costs (the smallest perturbation drawn moves the torques by 1.4e-6,
and every one is checked to move them by more than 1e-8). (c) and (d) involve
numerics of their own, accurate to ~1e-11 (observed 3e-12 and 3e-14; see
:func:`check_natural_period`, :func:`check_free_vibration`).

**Fields the closed form ignores** are named (:data:`IGNORED_BY_CLOSED_FORM`,
:data:`IGNORED_BY_EQUATIONS_OF_MOTION`): for them the paths must still agree,
and the closed form's output must not change at all when only that field
changes. For every other field the perturbation must change the torques by
more than the tolerance, so that the agreement means something.
"""

from __future__ import annotations

import dataclasses
import functools

import numpy as np
import pytest
from conftest import random_states
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

from rr4rr_pin import (
    Attachment,
    Balancing,
    LockedFourBar,
    ParameterError,
    Robot,
    RobotParams,
    TaskResult,
    Trajectory,
    UnreachableError,
    free_vibration,
    make_device,
    natural_period,
    sample,
    simulate,
    square_task,
    torques,
)
from rr4rr_pin.balancing import DEVICES, SPRINGS, gravity_moment

#: Relative agreement of the two paths (module docstring: how it is measured, why 1e-9).
REL = 1e-9
#: Torque floor [N m] of the relative measure: torques of this robot are 1-100 N m.
TORQUE_FLOOR = 1.0
#: A field perturbation must move the closed-form torques by this many tolerances, or
#: a path that ignored the field would pass unnoticed.
VISIBLE = 10.0

#: Fields that no closed-form output (torques, task, natural motion) reads: ``l2``
#: only sets the height of S2 above the base (a fit check of the spring, which is
#: attached relative to the pivot of L4) and the drawing, the parallelogram's
#: dynamics not depending on the pivots' spacing; the J1, J2, J4 ranges are
#: limits of the IK (reachability of a task), not dynamics.
IGNORED_BY_CLOSED_FORM = frozenset({"l2", "theta1_range", "theta2_range", "theta4_range"})
#: Fields that the equations of motion (29)-(31) do not read, beyond the above:
#: ``l0`` and ``l5`` place the end effector vertically (Eq. 1, so the task's IK)
#: and add a constant to the gravity potential; ``theta3_range`` bounds the crank
#: (IK, the equilibrium search and the spring's fit), not its dynamics.
IGNORED_BY_EQUATIONS_OF_MOTION = IGNORED_BY_CLOSED_FORM | {"l0", "l5", "theta3_range"}
#: Every field of the robot, perturbed one at a time.
FIELDS = tuple(f.name for f in dataclasses.fields(RobotParams))

P = RobotParams()
#: Time step of the tasks [s]: coarse, the two paths sample identically.
DT = 5e-3
#: Random states per example of (a).
N_STATES = 8
#: Options of both free vibrations: tight DOP853 tolerances, and 1.2 linearized
#: periods so that the first full period (the second turning point) is reached.
FREE = {"periods": 1.2, "rtol": 1e-12, "atol": 1e-14}

periods = st.floats(0.5, 2.0)  # T_n [s] of the tuned springs: the paper's range (its LS ends at 2.33 s)
seeds = st.integers(0, 2**32 - 1)  # of random_states
#: Factors of a field perturbation [-], and the smallest relative change drawn: 0.5 %, so that
#: a perturbation moves the torques visibly (checked, :data:`VISIBLE`).
FACTORS, MIN_CHANGE = (0.7, 1.4), 5e-3
gravities = st.floats(0.5, 20.0)  # [m/s^2]
MOON = 1.62  # [m/s^2]
tasks = st.tuples(st.floats(0.4, 1.2), st.floats(0.0, 0.3))  # (T_vert, T_stop) [s]
#: Random attachments are kept within reach of the paper's (C = 0.245 m^2, l_o = 0.42 m):
#: C >= 0.05 m^2 and l_o >= 0.2 m. Beyond, the tuned spring degenerates, into a stiff, nearly
#: undeformed rod (small C: k_ls up to 1e10 N/m against the paper's 1e3 N/m) or a very short,
#: very nonlinear one (small l_o), and the Pinocchio-only period of (c) meets limits of its
#: numerics, not of ownership (the corner cases found here are regression tests in
#: tests/test_natural_motion.py: a 0.05 m spring, two equilibria within one grid cell, two in
#: the first bracket). Inside, the worst of 4000 random and corner attachments is 4e-11.
C_MIN, LO_MIN = 0.05, 0.2
#: Half-width [rad] around theta3 = 0 in which a tuned spring's equilibrium must be the only
#: one: ``LockedFourBar.natural_period`` brackets its root in +-0.05 rad around the closed
#: form's, and ``static_equilibrium`` searches a grid of step 1.7e-3 rad.
ISOLATION = 0.1
release = st.floats(0.02, 0.4)  # |theta3_0| [rad]: clear of rest, within the paper's J3 range


@st.composite
def attachments(draw: st.DrawFn) -> Attachment:
    """Attachment points that fit the paper robot (0 <= xS4 <= l3), C >= C_MIN and l_o >= LO_MIN."""
    xS2 = draw(st.floats(-0.15, 0.15))
    zS2 = draw(st.floats(-0.2, 0.6))
    xS4 = draw(st.floats(0.0, P.l3))
    zS4 = draw(st.floats(-0.15, 0.15))
    try:
        attachment = Attachment(xS2, zS2, xS4, zS4)
    except ParameterError:  # C <= 0: the spring cannot lift the arm
        assume(False)
        raise
    assume(attachment.C >= C_MIN and attachment.l_o >= LO_MIN)
    return attachment


def _valid(field: str, value: object) -> bool:
    try:
        P.replace(**{field: value})
    except ParameterError:
        return False
    return True


@functools.cache
def factor_window(field: str) -> tuple[float, float]:
    """The factors in :data:`FACTORS` that keep the paper robot valid when only ``field`` is scaled.

    Every constraint of :class:`RobotParams` on one field is an interval (a COM on its link,
    a principal moment below the sum of the other two), so the valid factors are an interval
    around 1, found by bisection: the bars' moments ``IP3yy .. IP4zz`` of the paper, thin rods
    with ``I_yy ~ I_zz``, move by 1.5 % at most: a factor drawn in [0.7, 1.4] would almost
    always be rejected.
    """
    value = getattr(P, field)
    ends = []
    for end in FACTORS:
        inside, outside = 1.0, end
        if _valid(field, value * end):
            inside = end
        else:
            for _ in range(60):
                mid = 0.5 * (inside + outside)
                inside, outside = (mid, outside) if _valid(field, value * mid) else (inside, mid)
        ends.append(inside)
    return ends[0], ends[1]


@st.composite
def perturbed(draw: st.DrawFn, field: str) -> RobotParams:
    """The paper robot with ``field`` scaled by a factor (each bound of a range by its own)."""
    value = getattr(P, field)
    if field == "armature":  # the paper's rotors are massless (zeros): draw reflected inertias instead
        new = tuple(draw(st.floats(0.0, 0.05)) for _ in range(4))  # [kg m^2], up to ~3 % of I_eq
        assume(max(new) >= 1e-3)
        return P.replace(armature=new)
    if isinstance(value, tuple):  # a range: scale each bound
        factors = st.floats(*FACTORS)
        new = (value[0] * draw(factors), value[1] * draw(factors))
    else:
        lo, hi = factor_window(field)
        new = value * draw(st.floats(lo, hi).filter(lambda f: abs(f - 1.0) >= MIN_CHANGE))
    try:
        return P.replace(**{field: new})
    except ParameterError:  # e.g. a COM off its link, a principal moment above the sum of the others
        assume(False)
        raise


@functools.lru_cache(maxsize=256)
def robot_of(params: RobotParams) -> Robot:
    """The Pinocchio model of ``params``, built once."""
    return Robot(params)


def device(label: str, params: RobotParams, T_n: float, **options: object) -> Balancing:
    """The registry's device for ``params``, tuned to ``T_n``; assumed away if it does not exist or fit."""
    try:
        made = make_device(label, params, T_n, **options)
        made.check_fits(params)
    except ParameterError:  # no tuned spring with l_und >= 0, or one that does not fit this robot
        assume(False)
        raise
    if label in SPRINGS:  # the natural motion of (c), (d) is about one isolated equilibrium
        theta3 = np.linspace(-ISOLATION, ISOLATION, 2001)
        net = made.torque(params, theta3) - gravity_moment(params) * np.cos(theta3)
        assume(np.count_nonzero(np.diff(net > 0)) == 1)
    return made


def task(params: RobotParams, T_vert: float, T_stop: float) -> Trajectory:
    """The square task S of the paper, sampled at :data:`DT`; assumed away if out of reach."""
    try:
        return sample(params, square_task(T_vert, T_stop), dt=DT)
    except UnreachableError:  # a perturbed robot (e.g. a shorter l1) may not reach the paper's square
        assume(False)
        raise


def torque_error(tau: np.ndarray, reference: np.ndarray) -> float:
    """Worst sample of ``max_i |tau_i - ref_i| / max(1 N m, max_i |ref_i|)`` [-]."""
    ref = np.atleast_2d(reference)
    diff = np.abs(np.atleast_2d(tau) - ref).max(axis=1)
    return float((diff / np.maximum(TORQUE_FLOOR, np.abs(ref).max(axis=1))).max())


# ---------------------------------------------------------------------------- the four properties
def check_inverse_dynamics(robot: Robot, balancing: Balancing, seed: int) -> np.ndarray:
    """(a): Pinocchio's inverse dynamics equal the closed form on random states; returns the closed form."""
    p = robot.params
    theta, theta_d, theta_dd = random_states(p, N_STATES, seed)
    tau_pin = robot.inverse_dynamics(theta, theta_d, theta_dd, balancing=balancing)
    tau_cf = torques(p, theta, theta_d, theta_dd, balancing.torque(p, theta[:, 2]))
    err = torque_error(tau_pin, tau_cf)
    assert err <= REL, f"{balancing.name}: inverse dynamics differ by {err:.3g} (relative)"
    return tau_cf


def check_task(robot: Robot, balancing: Balancing, trajectory: Trajectory) -> TaskResult:
    """(b): the task through Pinocchio equals the closed form (torques, ICE, tau3_max); returns the latter."""
    pin_run = simulate(robot, trajectory, balancing)
    cf_run = simulate(robot, trajectory, balancing, method="closed_form")
    err = torque_error(pin_run.tau, cf_run.tau)
    assert err <= REL, f"{balancing.name}: task torques differ by {err:.3g} (relative)"
    assert cf_run.ice > 0
    assert abs(pin_run.ice - cf_run.ice) <= REL * cf_run.ice, (balancing.name, pin_run.ice, cf_run.ice)
    scale = max(TORQUE_FLOOR, cf_run.tau3_max)
    assert abs(pin_run.tau3_max - cf_run.tau3_max) <= REL * scale, (
        balancing.name,
        pin_run.tau3_max,
        cf_run.tau3_max,
    )
    return cf_run


def check_natural_period(robot: Robot, spring: Balancing, T_n: float) -> float:
    """(c): Eqs. (41)/(44) equal the Pinocchio-only linearization; returns the closed form [s].

    ``LockedFourBar.natural_period`` differentiates the static torque by a 6th-order
    difference of step 1e-2 rad: on the springs drawn here (:data:`C_MIN`) its
    truncation stays below 4e-11 of the stiffness, so 1e-9 judges the paths, not the
    difference formula. A tuned spring's period is also its ``T_n`` (Eqs. 41, 46-47
    evaluated from the same owners).
    """
    T_cf = natural_period(robot.params, spring)
    T_pin = LockedFourBar(robot, spring).natural_period()
    assert abs(T_pin - T_cf) <= REL * T_cf, (spring.name, T_pin, T_cf)
    assert abs(T_cf - T_n) <= REL * T_n, (spring.name, T_cf, T_n)
    return T_cf


def check_free_vibration(robot: Robot, spring: Balancing, theta3_0: float) -> float:
    """(d): the free-vibration period of the Pinocchio model equals the nonlinear ODE's; returns the latter [s].

    Both integrate with DOP853 at rtol 1e-12 (:data:`FREE`): over one period each
    is accurate to ~1e-11 relative, so 1e-9 judges the models, not the integrators.
    """
    ode = free_vibration(robot, spring, theta3_0, model="nonlinear", **FREE)
    assume(len(ode.turning_times) >= 2)  # a very nonlinear spring: the period is beyond 1.2 T_n
    run = free_vibration(robot, spring, theta3_0, model="pinocchio", **FREE)
    assert len(run.turning_times) >= 2, (spring.name, run.turning_times, ode.turning_times)
    assert abs(run.period - ode.period) <= REL * ode.period, (spring.name, run.period, ode.period)
    return ode.period


def check_no_natural_motion(params: RobotParams) -> None:
    """WB and EB have no natural period: (c) and (d) do not apply, and say so."""
    for label in ("WB", "EB"):
        with pytest.raises(ParameterError):
            natural_period(params, DEVICES[label].make(params))


def check_all(params: RobotParams, T_n: float, seed: int, T_vert: float, T_stop: float) -> dict[str, tuple]:
    """(a), (b) with every device and (c) with the springs; the closed-form outputs, by device."""
    robot = robot_of(params)
    trajectory = task(params, T_vert, T_stop)
    devices = {label: device(label, params, T_n) for label in DEVICES}
    out: dict[str, tuple] = {}
    for label, balancing in devices.items():
        tau = check_inverse_dynamics(robot, balancing, seed)
        run = check_task(robot, balancing, trajectory)
        period = check_natural_period(robot, balancing, T_n) if label in SPRINGS else None
        out[label] = (tau, run.tau, run.ice, run.tau3_max, period)
    check_no_natural_motion(params)
    return out


# ---------------------------------------------------------------------------- (1) attachment points
@settings(max_examples=40, deadline=None, derandomize=True)
@given(attachment=attachments(), T_n=periods, seed=seeds, times=tasks)
def test_attachment_points_are_read_from_the_spring_by_both_paths(attachment, T_n, seed, times):
    robot = robot_of(P)
    spring = device("LS", P, T_n, attachment=attachment)
    check_inverse_dynamics(robot, spring, seed)
    check_task(robot, spring, task(P, *times))
    check_natural_period(robot, spring, T_n)


@settings(max_examples=6, deadline=None, derandomize=True)
@given(attachment=attachments(), T_n=periods, theta3_0=release, sign=st.sampled_from((-1.0, 1.0)))
def test_free_vibration_with_random_attachment_points(attachment, T_n, theta3_0, sign):
    check_free_vibration(robot_of(P), device("LS", P, T_n, attachment=attachment), sign * theta3_0)


# ---------------------------------------------------------------------------- (2) gravity
@settings(max_examples=25, deadline=None, derandomize=True)
@example(g=MOON, T_n=1.0, seed=0, times=(1.0, 0.0))
@given(g=gravities, T_n=periods, seed=seeds, times=tasks)
def test_gravity_is_read_from_the_params_by_both_paths(g, T_n, seed, times):
    check_all(P.replace(g=g), T_n, seed, *times)


@settings(max_examples=4, deadline=None, derandomize=True)
@example(g=MOON, T_n=1.0, theta3_0=0.3)
@given(g=gravities, T_n=periods, theta3_0=release)
def test_free_vibration_under_any_gravity(g, T_n, theta3_0):
    p = P.replace(g=g)
    for label in SPRINGS:
        check_free_vibration(robot_of(p), device(label, p, T_n), theta3_0)


# ---------------------------------------------------------------------------- (3) every field
def test_the_ignored_fields_are_fields():
    assert IGNORED_BY_EQUATIONS_OF_MOTION <= set(FIELDS)


@pytest.mark.parametrize("field", FIELDS)
@settings(max_examples=4, deadline=None, derandomize=True)
@given(data=st.data(), T_n=periods, seed=seeds, times=tasks)
def test_every_field_is_read_by_both_paths(field, data, T_n, seed, times):
    p = data.draw(perturbed(field), label="params")
    mine = check_all(p, T_n, seed, *times)
    if field in IGNORED_BY_CLOSED_FORM:  # not a bit of any closed-form output moves
        paper = closed_form_outputs(P, T_n, seed, times, states_of=p)
        for label in DEVICES:
            tau, task_tau, *indexes = mine[label]
            np.testing.assert_array_equal(tau, paper[label][0])
            np.testing.assert_array_equal(task_tau, paper[label][1])
            assert tuple(indexes) == paper[label][2:], (label, indexes, paper[label][2:])
    elif field in IGNORED_BY_EQUATIONS_OF_MOTION:  # the torques at given states do not move
        paper = closed_form_outputs(P, T_n, seed, states_of=p)
        for label in DEVICES:
            np.testing.assert_array_equal(mine[label][0], paper[label][0])
    else:  # the perturbation is visible to the comparison: a path ignoring it would fail (a)
        paper = closed_form_outputs(P, T_n, seed, states_of=p)
        change = torque_error(mine["WB"][0], paper["WB"][0])
        assert change > VISIBLE * REL, f"perturbing {field} moved the torques by only {change:.3g}"


def closed_form_outputs(
    params: RobotParams,
    T_n: float,
    seed: int,
    times: tuple[float, float] | None = None,
    states_of: RobotParams | None = None,
) -> dict[str, tuple]:
    """The closed-form outputs of :func:`check_all` for ``params``, by device, with no Pinocchio.

    The states are those :func:`check_all` drew for the robot ``states_of`` (their
    range depends on the joint ranges); without ``times``, only the torques at them.
    """
    theta, theta_d, theta_dd = random_states(states_of or params, N_STATES, seed)
    out: dict[str, tuple] = {}
    for label in DEVICES:
        balancing = device(label, params, T_n)
        tau = torques(params, theta, theta_d, theta_dd, balancing.torque(params, theta[:, 2]))
        if times is None:
            out[label] = (tau,)
            continue
        run = simulate(robot_of(params), task(params, *times), balancing, method="closed_form")
        period = natural_period(params, balancing) if label in SPRINGS else None
        out[label] = (tau, run.tau, run.ice, run.tau3_max, period)
    return out


@pytest.mark.parametrize("field", FIELDS)
@settings(max_examples=1, deadline=None, derandomize=True)
@given(data=st.data(), T_n=periods, theta3_0=release)
def test_every_field_in_the_free_vibration(field, data, T_n, theta3_0):
    """(d) with LS, whose elastic moment is nonlinear (TS is in the gravity test)."""
    p = data.draw(perturbed(field), label="params")
    period = check_free_vibration(robot_of(p), device("LS", p, T_n), theta3_0)
    if field in IGNORED_BY_CLOSED_FORM:
        paper = free_vibration(P, device("LS", P, T_n), theta3_0, model="nonlinear", **FREE)
        assert period == paper.period, (period, paper.period)
