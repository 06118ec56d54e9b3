import math

import numpy as np
import pytest
from conftest import random_states

from rr4rr_pin import ParameterError, RobotParams, tau3_simplified, torques
from rr4rr_pin.balancing import (
    PAPER_ATTACHMENT,
    Attachment,
    ExactBalancing,
    LinearSpring,
    TorsionalSpring,
    WithoutBalancing,
    gravity_moment,
    period_for_stiffness,
    stiffness_for_period,
)

P = RobotParams()
TS = TorsionalSpring.tuned(P, 0.8)
LS = LinearSpring.tuned(P, 0.8)
ALL = [WithoutBalancing(), ExactBalancing(), TS, LS]
THETA3 = np.linspace(*P.theta3_range, 57)


@pytest.mark.parametrize("device", ALL, ids=lambda d: d.label)
def test_torque_and_stiffness_are_derivatives(device):
    h = 1e-6  # central differences: truncation ~h^2 |V'''| ~ 1e-10, round-off ~ eps |V| / h ~ 1e-9
    fd = (device.potential(P, THETA3 + h) - device.potential(P, THETA3 - h)) / (2 * h)
    assert np.abs(device.torque(P, THETA3) - fd).max() < 1e-7
    fd2 = (device.torque(P, THETA3 + h) - device.torque(P, THETA3 - h)) / (2 * h)
    assert np.abs(device.stiffness(P, THETA3) - fd2).max() < 1e-6


def test_linear_spring_torque_is_the_derivative_of_its_potential():
    """Erratum of Eq. (28): the elastic term is (C c3 - B s3), without a factor theta3."""
    h = 1e-6
    fd = (LS.potential(P, THETA3 + h) - LS.potential(P, THETA3 - h)) / (2 * h)
    d = LS.length(THETA3)
    eq37 = LS.k_ls * (d - LS.l_und) / (2 * d) * (LS.C * np.cos(THETA3) - LS.B * np.sin(THETA3))
    printed28 = LS.k_ls * (d - LS.l_und) / (2 * d) * (LS.C * np.cos(THETA3) - LS.B * np.sin(THETA3) * THETA3)
    assert np.abs(eq37 - fd).max() < 1e-7 and np.abs(LS.torque(P, THETA3) - eq37).max() < 1e-12
    assert np.abs(printed28 - fd).max() > 1.0


def test_printed_eq38_does_not_give_the_papers_stiffness():
    """Erratum of Eq. (38): only the form with the factor l_o gives k_ls = 799.7 N/m (Section 5.3)."""
    lo, c = PAPER_ATTACHMENT.l_o, PAPER_ATTACHMENT.C
    printed = 2 * gravity_moment(P) / (c * 0.4 * lo)
    corrected = LinearSpring.from_length_ratio(P, 0.6).k_ls
    assert corrected == pytest.approx(799.7, abs=0.05)
    assert printed == pytest.approx(1904.4, abs=0.05)


def test_geometry_of_eq26():
    """A, B, C of Eq. (26) and the length as the distance of the two attachment points."""
    a = LS.attachment
    assert LS.A == pytest.approx(a.xS2**2 + a.zS2**2 + a.xS4**2 + a.zS4**2, abs=1e-15)
    t = 0.3
    s4 = np.array([a.xS4 * math.cos(t) + a.zS4 * math.sin(t), -a.xS4 * math.sin(t) + a.zS4 * math.cos(t)])
    assert LS.length(t) == pytest.approx(np.linalg.norm(np.array([a.xS2, a.zS2]) - s4), abs=1e-15)
    assert LS.l_o == pytest.approx(LS.length(0.0), abs=1e-15)


@pytest.mark.parametrize("tn", [0.4, 0.7, 1.0, 1.6, 2.2])
def test_tuned_springs_balance_at_zero_and_have_the_period(tn):
    for spring in (TorsionalSpring.tuned(P, tn), LinearSpring.tuned(P, tn)):
        assert spring.torque(P, 0.0) == pytest.approx(gravity_moment(P), abs=1e-11)
        assert period_for_stiffness(P, float(spring.stiffness(P, 0.0))) == pytest.approx(tn, abs=1e-12)
    ls = LinearSpring.tuned(P, tn)
    assert ls.equivalent_stiffness() == pytest.approx(stiffness_for_period(P, tn), rel=1e-12)


@pytest.mark.parametrize("device", ALL, ids=lambda d: d.label)
def test_pinocchio_with_spring_forces_equals_closed_form(robot, device):
    """Eqs. (24)/(28): the spring as external body forces in Pinocchio vs the closed form."""
    q, qd, qdd = random_states(P, 1000, seed=41)
    fext = robot.balancing_forces(device, q)
    tau_pin = robot.inverse_dynamics(q, qd, qdd, fext=fext)
    tau_cf = torques(P, q, qd, qdd, device.torque(P, q[:, 2]))
    assert np.abs(tau_pin - tau_cf).max() < 1e-9
    q2, qd2, qdd2 = q.copy(), qd.copy(), qdd.copy()
    qd2[:, :2] = qdd2[:, :2] = 0.0  # J1, J2 at rest: the simplified Eqs. (33)/(37)
    tau = robot.inverse_dynamics(q2, qd2, qdd2, fext=fext)[:, 2]
    simple = tau3_simplified(P, q2[:, 2], qdd2[:, 2], device.torque(P, q2[:, 2]))
    assert np.abs(tau - simple).max() < 1e-9


def test_spring_forces_are_internal(robot):
    """The spring and the couples load L2 with the reaction: the total wrench on the robot is zero."""
    import pinocchio as pin

    q = robot.tree_state(random_states(P, 1, seed=42)[0])[0]
    for device in ALL[1:]:
        f = robot.balancing_forces(device, robot.actuated_coordinates(q))[0]
        pin.forwardKinematics(robot.model, robot.data, q[0])
        total = sum(
            (robot.data.oMi[j].act(pin.Force(f[j])) for j in range(1, robot.model.njoints)), pin.Force.Zero()
        )
        assert np.abs(total.vector).max() < 1e-12


def test_forward_dynamics_with_springs_inverts_inverse_dynamics(robot):
    q, qd, qdd = random_states(P, 30, seed=43)
    for device in ALL:
        tau = robot.inverse_dynamics(q, qd, qdd, fext=robot.balancing_forces(device, q))
        assert np.abs(robot.forward_dynamics(q, qd, tau, balancing=device) - qdd).max() < 1e-9


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: TorsionalSpring(0.0, -0.5), "k_ts must be a finite number in (0, 1e+09] N m/rad, got 0.0"),
        (
            lambda: TorsionalSpring(50.0, float("nan")),
            "theta3n must be a finite number in [-1e+07, 1e+07] rad, got nan",
        ),
        (lambda: LinearSpring(-1.0, 0.2), "k_ls must be a finite number in (0, 1e+10] N/m, got -1.0"),
        (lambda: LinearSpring(800.0, -0.1), "l_und must be a finite number in [0, 100] m, got -0.1"),
        (
            lambda: LinearSpring(800.0, 0.2, Attachment(xS2=0.4, zS2=0.05, xS4=0.05, zS4=0.3)),
            "C = 2 (zS2 xS4 - xS2 zS4) = -0.235 m^2 <= 0",
        ),
        (
            lambda: LinearSpring(800.0, 0.7).check_fits(P),
            "l_und = 0.7 m leaves LS (k_ls = 800 N/m, l_und = 0.7 m) in compression over the whole J3 range",
        ),
        (
            lambda: LinearSpring(800.0, 0.2, Attachment(xS4=0.6)).check_fits(P),
            "attachment xS4 = 0.6 m does not fit the robot: S4 must lie on L4, in [0, l3] = [0, 0.5] m",
        ),
        (lambda: LinearSpring(float("inf"), 0.2), "k_ls must be a finite number in (0, 1e+10] N/m, got inf"),
        (lambda: TorsionalSpring.tuned(P, 0.0), "T_n must be a finite period > 0 s, got 0.0"),
        (lambda: LinearSpring.from_length_ratio(P, 1.0), r"ratio = l_und / l_o must be in [0, 1), got 1.0"),
    ],
)
def test_bad_spring_parameters(make, message):
    with pytest.raises(ParameterError) as err:
        make()
    assert message in str(err.value)


def test_no_spring_for_too_long_a_period():
    with pytest.raises(
        ParameterError, match="no linear spring at these attachment points gives T_n = 20.0 s"
    ):
        LinearSpring.tuned(P, 20.0)


def test_tension_is_the_body_force_pinocchio_gets(robot):
    """The two-point force on L4 has the magnitude k_ls (S2S4 - l_und) of Eq. (25), at the spring's own S2, S4."""
    theta = random_states(P, 20, seed=44)[0]
    forces = robot.balancing_forces(LS, theta)
    j4 = robot.model.getJointId("P24")
    assert np.abs(np.linalg.norm(forces[:, j4, :3], axis=1) - np.abs(LS.tension(theta[:, 2]))).max() < 1e-10


def test_the_attachment_has_one_owner(robot):
    """A spring at other attachment points: Pinocchio reads the spring's points, as the closed form does."""
    other = LinearSpring.tuned(P, 1.0, Attachment(0.08, 0.33, 0.30, 0.04))
    q, qd, qdd = random_states(P, 200, seed=45)
    tau_pin = robot.inverse_dynamics(q, qd, qdd, balancing=other)
    tau_cf = torques(P, q, qd, qdd, other.torque(P, q[:, 2]))
    assert np.abs(tau_pin - tau_cf).max() < 1e-9
    (element,) = robot.balancing_elements(other)
    a, b = element.endpoints(robot.model, robot.data, robot.tree_state(q)[0])
    assert np.abs(np.linalg.norm(a - b, axis=1) - other.length(q[:, 2])).max() < 1e-14


def test_moment_basis_times_coefficients_is_the_torque():
    for device in ALL:
        basis = device.moment_basis(P, THETA3)
        assert np.abs(basis @ device.moment_coefficients(P) - device.torque(P, THETA3)).max() < 1e-12


def test_reanchored_attachment_fits_a_longer_robot():
    longer = P.replace(l3=0.8)
    scaled = PAPER_ATTACHMENT.scaled(0.8 / 0.5, 1.0)
    scaled.check_fits(longer)
    assert scaled.xS4 == pytest.approx(0.56)
