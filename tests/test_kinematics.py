import math
import warnings

import numpy as np
import pytest
from conftest import random_states

from rr4rr_pin import JointLimitError, NearSingularWarning, ShapeError, UnreachableError, fk, ik, jacobian


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def test_square_centre_of_section_6(robot):
    theta = robot.ik([0.707, 0.0, 0.3, 0.0])
    assert math.degrees(theta[2]) == pytest.approx(11.537, abs=5e-4)  # paper prints 3 decimals


@pytest.mark.parametrize("elbow", [1, -1])
def test_fk_ik_round_trip_over_the_workspace(robot, elbow):
    theta, _, _ = random_states(robot.params, 2000, seed=elbow + 5)
    theta[:, 1] = elbow * np.abs(theta[:, 1])
    x = robot.fk(theta)
    back = robot.ik(x, elbow=elbow, check_limits=False)
    assert np.abs(robot.fk(back) - x)[:, :3].max() < 1e-12
    assert np.abs(wrap(robot.fk(back)[:, 3] - x[:, 3])).max() < 1e-12
    assert np.abs(wrap(back - theta)).max() < 1e-9  # the solution itself (conditioning ~1/sin(theta2))


def test_both_elbows_have_opposite_theta2(robot):
    x = [0.6, 0.3, 0.35, 0.2]
    up, down = robot.ik(x, elbow=1), robot.ik(x, elbow=-1)
    assert up[1] == pytest.approx(-down[1], abs=1e-14)
    assert up[2] == down[2]
    assert np.abs(robot.fk(up) - robot.fk(down)).max() < 1e-12


def test_fk_matches_pinocchio(robot):
    theta, _, _ = random_states(robot.params, 300, seed=8)
    ours, theirs = robot.fk(theta), robot.fk_pinocchio(theta)
    assert np.abs(ours[:, :3] - theirs[:, :3]).max() < 1e-14
    assert np.abs(wrap(ours[:, 3] - theirs[:, 3])).max() < 1e-14


def test_jacobian_matches_pinocchio_and_finite_differences(robot):
    theta, _, _ = random_states(robot.params, 100, seed=9)
    jac = robot.jacobian(theta)
    assert np.abs(jac - robot.jacobian_pinocchio(theta)).max() < 1e-14
    h = 1e-6
    fd = np.stack([(robot.fk(theta + h * e) - robot.fk(theta - h * e)) / (2 * h) for e in np.eye(4)], axis=-1)
    assert np.abs(jac - fd).max() < 1e-8  # round-off eps*|x|/h with |theta| up to ~10 rad: ~1e-9


def test_single_sample_and_batch_agree(robot):
    theta, _, _ = random_states(robot.params, 3, seed=4)
    assert np.array_equal(robot.fk(theta)[1], robot.fk(theta[1]))
    assert np.array_equal(robot.jacobian(theta)[2], robot.jacobian(theta[2]))


def test_outside_the_vertical_reach(robot):
    with pytest.raises(
        UnreachableError,
        match=r"z = 1.1 m \(sample 0\) is outside the vertical reach of the bars \[-0.1, 0.9\] m by 0.2 m",
    ):
        robot.ik([0.7, 0.0, 1.1, 0.0])


def test_outside_the_horizontal_reach(robot):
    with pytest.raises(
        UnreachableError,
        match=r"horizontal distance 1.2 m from J1, outside the annulus \[0, 1\] m reachable at z = 0.4 m by 0.2 m",
    ):
        robot.ik([[0.7, 0.0, 0.4, 0.0], [1.2, 0.0, 0.4, 0.0]])


def test_outside_a_joint_range(robot):
    # z = 0.1 m needs theta3 = asin(0.6) = 36.87 deg > 35 deg
    with pytest.raises(
        JointLimitError,
        match=r"theta3 = 36.8699 deg \(sample 0\) is outside its range \[-35, 35\] deg by 1.8699 deg",
    ):
        robot.ik([0.7, 0.0, 0.1, 0.0])
    # behind the robot: theta1 would be about 180 deg
    with pytest.raises(JointLimitError, match=r"theta1 = .* is outside its range \[-110, 110\] deg"):
        robot.ik([-0.8, 0.0, 0.4, 0.0])


def test_singular_extended_arm_stays_finite_and_warns(robot):
    with pytest.warns(NearSingularWarning, match="extended-arm singularity"):
        theta = robot.ik([1.0, 0.0, 0.4, 0.0])
    assert np.all(np.isfinite(theta)) and abs(theta[1]) < 1e-6
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        robot.ik([0.9, 0.0, 0.4, 0.0])  # well inside: no warning


def test_bad_shapes_and_values(robot):
    with pytest.raises(ShapeError, match=r"theta must have shape \(4,\) or \(N, 4\), got \(3,\)"):
        fk(robot.params, [0, 0, 0])
    with pytest.raises(ShapeError, match=r"x must be finite; sample 0 is \[nan, 0.0, 0.4, 0.0\]"):
        ik(robot.params, [np.nan, 0, 0.4, 0])
    with pytest.raises(ValueError, match=r"elbow must be \+1 or -1, got 0"):
        ik(robot.params, [0.7, 0, 0.4, 0], elbow=0)
    assert jacobian(robot.params, np.zeros(4)).shape == (4, 4)
