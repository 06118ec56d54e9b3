import numpy as np
import pinocchio as pin
import pytest
from conftest import random_states
from hypothesis import given, settings
from hypothesis import strategies as st

from rr4rr_pin import RobotParams, constants, gravity_torque, tau3_simplified, torques
from rr4rr_pin.robot.closed_form import COMPILED_MIN

TOL = 1e-9  # N m; observed ~3e-14: both sides are exact, only round-off differs


def test_constants_of_the_paper_robot():
    k = constants(RobotParams())
    # Eq. (21): m5 + m6 + m3 lG3/l3 + m4 lG4/l3 = 4 + 2 + 1 + 1
    assert k.m_eq == pytest.approx(8.0, abs=1e-14)
    # Eq. (17): 2*2*0.25^2 + 6*0.5^2 + 2*0.0417
    assert k.I_eq == pytest.approx(1.8334, abs=1e-14)
    # Eq. (20): 2*0.5*(2*0.25*2 + 6*0.5)
    assert k.kT7 == pytest.approx(4.0, abs=1e-14)


def closed_chain_mass_matrix(robot, theta):
    q = robot.tree_state(theta)[0]
    s = robot.selection_matrix()
    return s.T @ pin.crba(robot.model, robot.data, q) @ s


def test_kinetic_energy_eq13_against_pinocchio(robot):
    """The mass matrix of Eq. (13) equals S^T M S of the Pinocchio tree."""
    k = constants(robot.params)
    for theta in random_states(robot.params, 20, seed=5)[0]:
        c2, s2, c3, s3 = np.cos(theta[1]), np.sin(theta[1]), np.cos(theta[2]), np.sin(theta[2])
        h = k.kT5 * c3**2 + k.kT6 * s3**2
        m = np.array(
            [
                [
                    k.kT1 + k.kT2 + k.kT3 + h + k.kT7 * c2 * c3,
                    k.kT2 + k.kT3 + h + k.kT7 * c2 * c3 / 2,
                    -k.kT7 * s2 * s3 / 2,
                    k.kT3,
                ],
                [k.kT2 + k.kT3 + h + k.kT7 * c2 * c3 / 2, k.kT2 + k.kT3 + h, 0.0, k.kT3],
                [-k.kT7 * s2 * s3 / 2, 0.0, k.kT4, 0.0],
                [k.kT3, k.kT3, 0.0, k.kT3],
            ]
        )
        assert np.abs(closed_chain_mass_matrix(robot, theta) - m).max() < 1e-13


@settings(max_examples=1000, deadline=None)
@given(st.data())
def test_closed_form_equals_pinocchio_on_random_states(robot, data):
    lo, hi = np.array(robot.params.joint_ranges).T
    q = np.array([data.draw(st.floats(float(a), float(b))) for a, b in zip(lo, hi)])
    qd = np.array(data.draw(st.lists(st.floats(-5, 5), min_size=4, max_size=4)))
    qdd = np.array(data.draw(st.lists(st.floats(-50, 50), min_size=4, max_size=4)))
    assert np.abs(torques(robot.params, q, qd, qdd) - robot.inverse_dynamics(q, qd, qdd)).max() < TOL


def test_closed_form_equals_pinocchio_batched(robot):
    q, qd, qdd = random_states(robot.params, 2000, seed=21)
    assert np.abs(torques(robot.params, q, qd, qdd) - robot.inverse_dynamics(q, qd, qdd)).max() < TOL


def test_closed_form_equals_pinocchio_for_random_robots(random_robot):
    q, qd, qdd = random_states(random_robot.params, 1000, seed=22)
    diff = torques(random_robot.params, q, qd, qdd) - random_robot.inverse_dynamics(q, qd, qdd)
    assert np.abs(diff).max() < TOL


def printed_tau1(params, q, qd, qdd):
    """Eq. (29) exactly as printed, for the erratum test."""
    k = constants(params)
    _, t2, t3, _ = q.T
    d1, d2, d3, _ = qd.T
    a1, a2, _, a4 = qdd.T
    s2, c2, s3, c3 = np.sin(t2), np.cos(t2), np.sin(t3), np.cos(t3)
    return (
        (k.kT1 + k.kT2 + k.kT3) * a1
        + (k.kT2 + k.kT3) * a2
        + k.kT3 * a4
        + (k.kT5 * c3**2 + k.kT6 * s3**2) * (a1 + a2)
        + 2 * (k.kT6 - k.kT5) * s3 * c3 * d3 * (d1 + d2)
        + 0.5
        * k.kT7
        * (
            c2 * c3 * (2 * a1 + a2)
            - (s2 * c3 * d2 + c2 * s3 * d3) * (2 * d1 + d2)
            - (c2 * s3 * d2 + s2 * c3 * d3) * d3
            - s2 * s3 * d3**2
        )
    )


def test_printed_eq29_disagrees_with_pinocchio_by_the_erratum_term(robot):
    """docs/errata.md, Eq. (29): the last term is -s2 s3 theta3_dd, not -s2 s3 theta3_d^2."""
    q, qd, qdd = random_states(robot.params, 500, seed=23)
    tau_pin = robot.inverse_dynamics(q, qd, qdd)[:, 0]
    printed = printed_tau1(robot.params, q, qd, qdd)
    k = constants(robot.params)
    term = 0.5 * k.kT7 * np.sin(q[:, 1]) * np.sin(q[:, 2])
    assert np.abs(printed - tau_pin).max() > 1.0  # the printed form is wrong by N m
    assert np.abs(printed - term * (qdd[:, 2] - qd[:, 2] ** 2) - tau_pin).max() < TOL


def test_simplified_tau3_is_the_full_one_with_j1_j2_still(robot):
    q, qd, qdd = random_states(robot.params, 200, seed=24)
    qd[:, :2] = qdd[:, :2] = 0.0
    full = torques(robot.params, q, qd, qdd)[:, 2]
    assert np.abs(tau3_simplified(robot.params, q[:, 2], qdd[:, 2]) - full).max() < 1e-12


def test_gravity_torque_is_pinocchio_static_torque(robot):
    q = random_states(robot.params, 50, seed=25)[0]
    zero = np.zeros_like(q)
    static = robot.inverse_dynamics(q, zero, zero)
    assert np.abs(static[:, [0, 1, 3]]).max() < 1e-12
    assert np.abs(static[:, 2] + gravity_torque(robot.params, q[:, 2])).max() < 1e-12


@pytest.mark.parametrize("n", [1, COMPILED_MIN - 1, COMPILED_MIN, 3000])
def test_compiled_closed_form_equals_numpy(robot, n):
    q, qd, qdd = random_states(robot.params, n, seed=70 + n)
    elastic = np.random.default_rng(n).normal(scale=30.0, size=n)
    ref = torques(robot.params, q, qd, qdd, elastic, use_numba=False)
    # the same expressions (torque_terms) compiled: only sin/cos of libm vs numpy may differ, by an ulp
    for use_numba in (True, None):
        assert (
            np.abs(torques(robot.params, q, qd, qdd, elastic, use_numba=use_numba) - ref).max()
            <= 1e-12 * np.abs(ref).max()
        )
    scalar = torques(robot.params, q, qd, qdd, 2.5, use_numba=True)
    assert (
        np.abs(scalar - torques(robot.params, q, qd, qdd, 2.5, use_numba=False)).max()
        <= 1e-12 * np.abs(ref).max()
    )
    assert torques(robot.params, q[0], qd[0], qdd[0], use_numba=True).shape == (4,)
