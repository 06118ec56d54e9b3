import math

import numpy as np
import pytest

from rr4rr_pin import ParameterError, RobotParams
from rr4rr_pin.balancing import Attachment, ExactBalancing, LinearSpring, TorsionalSpring, WithoutBalancing
from rr4rr_pin.balancing.natural_motion import (
    LockedFourBar,
    free_vibration,
    natural_period,
    period_vs_payload,
    static_equilibrium,
)

P = RobotParams()
LS = LinearSpring.from_length_ratio(P, 0.6)
TS = TorsionalSpring(LS.equivalent_stiffness(), -0.72)


def test_linear_period_is_eq41_with_the_eq45_stiffness():
    k = LS.equivalent_stiffness()
    i_eq = 1.8334  # Eq. (17) with the Section 6 values
    assert natural_period(P, LS) == pytest.approx(2 * math.pi * math.sqrt(i_eq / k), rel=1e-12)


@pytest.mark.parametrize("spring", [TS, LS], ids=["TS", "LS"])
@pytest.mark.parametrize("angle", [1.0, 20.0])
def test_three_models_agree(robot, spring, angle):
    theta0 = math.radians(angle)
    pin_run = free_vibration(robot, spring, theta0)
    ode_run = free_vibration(P, spring, theta0, model="nonlinear")
    lin_run = free_vibration(P, spring, theta0, model="linear")
    assert np.abs(pin_run.theta3 - ode_run.theta3).max() < 1e-9  # two integrations at rtol 1e-10
    assert pin_run.period == pytest.approx(ode_run.period, abs=1e-9)
    # the linear model: the same within the nonlinearity, O(amplitude^2) in the period
    assert lin_run.period == pytest.approx(natural_period(P, spring), abs=1e-12)
    assert abs(pin_run.period / lin_run.period - 1) < (1e-4 if angle == 1.0 else 0.02)


def test_pinocchio_free_vibration_conserves_energy_and_keeps_the_loop_closed(robot):
    run = free_vibration(robot, LS, math.radians(20), periods=10)
    assert run.energy_drift < 1e-8
    assert run.closure_residual < 1e-9
    assert len(run.turning_times) >= 19


def test_locked_four_bar_holds_j1_j2_j4(robot):
    bar = LockedFourBar(robot, LS, held=(0.3, -0.5, 1.0))
    assert bar.chain.model.nq == 3  # J3 and the two passive pivots
    # with J1, J2 held the crank sees I_eq and the simplified Eq. (39)
    from rr4rr_pin import constants

    theta, rate = 0.2, 0.7
    expected = (constants(P).m_eq * P.g * P.l3 * math.cos(theta) - LS.torque(P, theta)) / constants(P).I_eq
    assert bar.acceleration(theta, rate) == pytest.approx(expected, abs=1e-10)


def test_static_equilibrium():
    assert static_equilibrium(P, LinearSpring.tuned(P, 1.0)) == pytest.approx(0.0, abs=1e-14)
    heavier = P.with_payload(1.5)
    theta_e = static_equilibrium(heavier, TorsionalSpring.tuned(P, 1.0))
    assert theta_e > 0  # a heavier payload sinks the arm
    with pytest.raises(ParameterError, match="exact balancing"):
        static_equilibrium(P, ExactBalancing())
    with pytest.raises(ParameterError, match="WB has no static equilibrium in the J3 range"):
        natural_period(P, WithoutBalancing())


def test_period_grows_with_payload():
    periods = period_vs_payload(P, LS, [0.0, 0.5, 1.0, 2.0])
    assert np.all(np.diff(periods) > 0)
    assert periods[1] == pytest.approx(natural_period(P, LS), rel=1e-12)


def test_bad_release_angle():
    with pytest.raises(ParameterError, match=r"theta3_0 = 40 deg is outside the J3 range \[-35, 35\] deg"):
        free_vibration(P, LS, math.radians(40), model="nonlinear")
    with pytest.raises(
        ParameterError, match=r"model must be one of \('pinocchio', 'nonlinear', 'linear'\), got 'euler'"
    ):
        free_vibration(P, LS, 0.1, model="euler")


@pytest.mark.parametrize("spring", [TS, LS], ids=["TS", "LS"])
def test_pinocchio_linearization_gives_the_closed_form_period(robot, spring):
    """Eq. (41) from the Pinocchio model alone: static torque root, its slope, CRBA inertia."""
    assert LockedFourBar(robot, spring).natural_period() == pytest.approx(
        natural_period(P, spring), rel=1e-10
    )


def test_free_vibration_refuses_endless_runs():
    for bad in (math.nan, math.inf, 0.0, -1.0, 1e9):
        with pytest.raises(ParameterError, match="periods must be a finite number in"):
            free_vibration(P, LS, 0.1, periods=bad, model="nonlinear")


@pytest.mark.parametrize(
    ("attachment", "tn"),
    [
        ((0.118, 0.089, 0.152, 0.053), 0.5),  # a 0.05 m spring: strongly nonlinear, the FD step matters
        ((0.0, 0.5, 0.00390625, -0.125), 1.0),  # k_ls ~ 1e10 N/m, a second equilibrium within a grid cell
        ((0.0, 0.5, 0.03125, -0.125), 2.0),  # two roots in the first +-0.05 rad bracket
    ],
)
def test_natural_period_of_degenerate_springs(robot, attachment, tn):
    """Corner cases found by the property tests: the tuned period, on both paths."""
    spring = LinearSpring.tuned(P, tn, Attachment(*attachment))
    assert natural_period(P, spring) == pytest.approx(tn, rel=1e-9)  # the tuning's own root at theta3 = 0
    # the Pinocchio path: its 6th-order difference on a k_ls ~ 1e10 N/m spring loses ~1e-10 to round-off
    assert LockedFourBar(robot, spring).natural_period() == pytest.approx(tn, rel=1e-9)


@pytest.mark.parametrize("deg", [1.0, 5.0, 11.5, 20.0, -15.0])
def test_the_nonlinear_period_by_quadrature_is_the_free_vibration_s(deg):
    """The energy quadrature equals the integrated return time (Eqs. 35/39) for TS, LS and a stiff TS."""
    from rr4rr_pin.balancing.natural_motion import nonlinear_period

    p = RobotParams()
    theta0 = math.radians(deg)
    for spring in (
        TorsionalSpring.tuned(p, 0.4),
        LinearSpring.tuned(p, 1.0),
        LinearSpring.from_length_ratio(p, 0.6),
    ):
        ode = free_vibration(p, spring, theta0, periods=1.3, model="nonlinear", samples=2).period
        assert nonlinear_period(p, spring, theta0) == pytest.approx(ode, rel=1e-9)
    with pytest.raises(ParameterError, match="static equilibrium"):
        nonlinear_period(p, TorsionalSpring.tuned(p, 1.0), 0.0)
