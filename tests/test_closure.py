import numpy as np
import pytest
from conftest import random_states


@pytest.fixture(scope="module")
def closed(robot):
    q, qd, _ = random_states(robot.params, 20, seed=3)
    return robot.closed_configuration(q), q, qd


def test_newton_closes_a_perturbed_loop(robot):
    """Passive angles start far off; the constraint alone brings them back."""
    theta, _, _ = random_states(robot.params, 50, seed=1)
    rng = np.random.default_rng(2)
    guess = np.zeros((50, robot.model.nq))
    guess[:, robot.actuated_v] = theta
    guess[:, robot.passive_v] = rng.uniform(-0.4, 0.4, size=(50, 2))
    assert np.abs(robot.closure_residual(guess)).max() > 1e-2
    q = robot.closed_configuration(theta, guess=guess)
    assert np.linalg.norm(robot.closure_residual(q), axis=1).max() < 1e-12
    # the solution is the parallelogram (coupler vertical, bars parallel): a check, not an input
    p35, p24 = q[:, robot.passive_v].T
    assert np.abs(p35 + theta[:, 2]).max() < 1e-12
    assert np.abs(p24 - theta[:, 2]).max() < 1e-12


def test_jacobian_matches_finite_differences(robot, closed):
    q, _, _ = closed
    h = 1e-6
    for qi in q[:5]:
        jac = robot.closure.jacobian(qi)
        fd = np.empty_like(jac)
        for k in range(robot.model.nv):
            dq = np.zeros(robot.model.nv)
            dq[k] = h
            plus = robot.closure.residual(qi + dq)
            minus = robot.closure.residual(qi - dq)
            fd[:, k] = (plus - minus) / (2 * h)
        assert np.abs(jac - fd).max() < 1e-8  # central differences: O(h^2) ~ 1e-12, round-off ~ 1e-10


def test_jacobian_matches_pinocchio_constraint_jacobian(robot, closed):
    for qi in closed[0]:
        mine = robot.closure.jacobian(qi)
        theirs = robot.closure.pinocchio_jacobian(qi)
        assert np.abs(mine - theirs).max() < 1e-13


def test_point_closure_of_a_planar_loop_has_rank_two(robot, closed):
    for qi in closed[0]:
        sv = np.linalg.svd(robot.closure.jacobian(qi), compute_uv=False)
        assert sv[1] > 1e-2 and sv[2] < 1e-14


def test_drift_matches_finite_differences(robot, closed):
    q, theta, theta_d = closed
    h = 1e-6
    for qi, thd in zip(q[:5], theta_d[:5]):
        v = robot.selection_matrix() @ thd
        jplus = robot.closure.jacobian(qi + h * v)
        jminus = robot.closure.jacobian(qi - h * v)
        fd = (jplus - jminus) @ v / (2 * h)
        gamma = robot.closure.drift(qi, v)
        assert np.abs(gamma - fd).max() < 1e-7


def test_selection_matrix_spans_loop_motions(robot, closed):
    for qi in closed[0]:
        s = robot.selection_matrix(qi)
        assert np.abs(robot.closure.jacobian(qi) @ s).max() < 1e-14
        assert np.abs(s - robot.selection_matrix()).max() < 1e-12  # the verified affine map (pinv round-off)
