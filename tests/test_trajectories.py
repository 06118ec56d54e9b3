import math

import numpy as np
import pytest

from rr4rr_pin import ParameterError, RobotParams, UnreachableError
from rr4rr_pin.robot.kinematics import fk
from rr4rr_pin.tasks.trajectories import Move, radial_task, sample, square_task, waypoint_task

P = RobotParams()


@pytest.fixture(scope="module")
def square():
    return sample(P, square_task(1.0), dt=1e-3)


def test_square_passes_through_the_vertices(square):
    xc, yc, zc = 0.707, 0.0, 0.300
    d = 0.2
    vertices = [(xc + d, yc + d), (xc - d, yc + d), (xc - d, yc - d), (xc + d, yc - d), (xc + d, yc + d)]
    for k, (x, y) in enumerate(vertices):
        at = np.nonzero(np.abs(square.t - k) < 1e-12)[0]
        assert len(at) == (1 if k in (0, 4) else 2)  # inner vertices: left and right limits
        assert np.allclose(square.x[at, :3], [x, y, zc], atol=1e-14)
        assert np.abs(square.xd[at]).max() < 1e-12  # at rest at every vertex
    assert square.duration == pytest.approx(4.0, abs=1e-12)
    assert square.x[:, 2].max() == pytest.approx(zc + 0.2, abs=1e-9)
    assert np.abs(square.x[:, 3]).max() == 0.0  # constant orientation theta = 0


def test_each_move_is_a_parabola_in_a_vertical_plane(square):
    rows = square.phase == 0  # A1 -> A2: x moves, y constant
    x, y, z = square.x[rows, :3].T
    assert np.ptp(y) < 1e-14
    u = (x[0] - x) / (x[0] - x[-1])
    assert np.abs(z - (0.3 + 0.2 * 4 * u * (1 - u))).max() < 1e-12


def test_mean_height_is_the_horizontal_bars(square):
    """z oscillates around l0 - l5 = 0.4 m, i.e. theta3 around 0 (Fig. 7d)."""
    assert square.x[:, 2].mean() == pytest.approx(P.l0 - P.l5, abs=1e-3)
    assert math.degrees(square.theta[:, 2].max()) == pytest.approx(11.537, abs=1e-3)


def test_joint_derivatives_match_finite_differences_of_the_samples():
    tr = sample(P, square_task(1.0), dt=1e-4)
    h = tr.dt
    inner = np.arange(1, len(tr.t) - 1)
    inner = inner[(tr.phase[inner - 1] == tr.phase[inner + 1]) & tr.moving[inner + 1] & tr.moving[inner - 1]]
    qd_fd = (tr.theta[inner + 1] - tr.theta[inner - 1]) / (2 * h)
    qdd_fd = (tr.theta[inner + 1] - 2 * tr.theta[inner] + tr.theta[inner - 1]) / h**2
    # truncation h^2/6 |q'''| ~ 1e-7 for qd, h^2/12 |q''''| ~ 1e-6 for qdd; round-off eps |q| / h^2 ~ 1e-8
    assert np.abs(tr.theta_d[inner] - qd_fd).max() < 1e-6
    assert np.abs(tr.theta_dd[inner] - qdd_fd).max() < 1e-4


def test_fk_of_the_joint_trajectory_is_the_cartesian_one(square):
    from rr4rr_pin import fk, jacobian

    assert np.abs(fk(P, square.theta)[:, :3] - square.x[:, :3]).max() < 1e-12
    assert (
        np.abs(np.einsum("nij,nj->ni", jacobian(P, square.theta), square.theta_d) - square.xd).max() < 1e-12
    )


def test_stop_phases_hold_still():
    tr = sample(P, square_task(1.0, T_stop=0.2), dt=1e-3)
    assert tr.duration == pytest.approx(4.8, abs=1e-12)
    stopped = ~tr.moving
    assert stopped.sum() == pytest.approx(4 * 200, abs=4)
    assert np.abs(tr.theta_d[stopped]).max() < 1e-12 and np.abs(tr.theta_dd[stopped]).max() == 0.0


def test_radial_trajectory():
    moves = radial_task(1.0, T_stop=0.2)
    assert len(moves) == 24
    tr = sample(P, moves, dt=1e-3)
    assert tr.duration == pytest.approx(12 * 2.2, abs=1e-9)
    far = np.linalg.norm(tr.x[:, :2] - [0.707, 0.0], axis=1)
    assert far.max() == pytest.approx(0.2, abs=1e-12)
    # back at C after every C B_i C, where the stops are
    assert np.abs(tr.x[~tr.moving, :2] - [0.707, 0.0]).max() < 1e-12
    directions = {round(math.degrees(math.atan2(m.end[1], m.end[0] - 0.707))) % 360 for m in moves[::2]}
    assert directions == set(range(0, 360, 30))


def test_payload_and_period_per_move():
    tr = sample(P, square_task([0.934, 1.0, 0.934, 1.0], payload=[0, 1, 0, 1]), dt=1e-3)
    assert tr.duration == pytest.approx(3.868, abs=1e-12)
    for k, mass in enumerate([0, 1, 0, 1]):
        assert np.all(tr.payload[tr.phase == k] == mass)


def test_payload_changes_only_at_rest(square):
    changed = square.with_payload_schedule([1.0, 2.0], [1.0, 0.0])
    assert changed.payload[500] == P.m_p and changed.payload[1500] == 1.0 and changed.payload[2500] == 0.0
    with pytest.raises(
        ParameterError, match=r"payload change at t = 0.5 s: the end effector moves at .* m/s there"
    ):
        square.with_payload_schedule([0.5], [1.0])


def test_unreachable_waypoint_is_named_before_computing():
    with pytest.raises(UnreachableError, match=r"waypoint 2 \[1.5, 0.0, 0.3\] is unreachable"):
        sample(P, waypoint_task([[0.7, 0.0, 0.3], [0.8, 0.1, 0.3], [1.5, 0.0, 0.3]]))
    with pytest.raises(UnreachableError, match=r"the top of move 0 .* is unreachable"):
        sample(P, waypoint_task([[0.7, 0.0, 0.3], [0.8, 0.1, 0.3]], rise=0.5))


def test_user_waypoints_follow_the_same_law():
    tr = sample(
        P,
        waypoint_task([[0.6, -0.2, 0.35], [0.8, 0.2, 0.35], [0.6, 0.3, 0.3]], T_vert=[0.8, 1.2], T_stop=0.1),
    )
    assert tr.duration == pytest.approx(2.2, abs=1e-12)
    assert np.abs(tr.xd[[0, -1]]).max() < 1e-12


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: Move((0.7, 0, 0.3, 0), (0.8, 0, 0.3, 0), T=0.0), "T must be a finite number > 0 s, got 0.0"),
        (
            lambda: Move((0.7, 0, 0.3, 0), (0.8, 0, 0.3, 0), T=1.0, stop=-1.0),
            "stop must be a finite number >= 0 s",
        ),
        (lambda: square_task([1.0, 1.0]), "T_vert needs 1 or 4 values, got 2"),
        (lambda: sample(P, square_task(1.0), dt=0.0), "dt must be a finite number > 0 s, got 0.0"),
        (lambda: waypoint_task([[0.7, 0, 0.3]]), "a task needs at least 2 waypoints, got 1"),
    ],
)
def test_bad_task_parameters(make, message):
    with pytest.raises(ParameterError) as err:
        make()
    assert message in str(err.value)


def test_task_frame_is_the_papers_for_the_paper_robot_and_fits_another():
    from rr4rr_pin.tasks.trajectories import CENTRE, SQUARE_HALF_SIDE, task_frame

    assert task_frame(RobotParams()) == (CENTRE, SQUARE_HALF_SIDE)  # exactly: scale 1, shift 0
    long = RobotParams(l3=0.8)
    centre, d = task_frame(long)
    assert centre[0] == pytest.approx(CENTRE[0] * 1.3, rel=1e-15) and d == pytest.approx(0.26, rel=1e-15)
    with pytest.raises(UnreachableError):  # the paper's C is out of this robot's reach (the bug)
        sample(long, square_task(1.0))
    for make in (square_task, radial_task):
        tr = sample(long, make(1.0, d=d, centre=centre), dt=1e-2)
        assert np.allclose(fk(long, tr.theta), tr.x, atol=1e-9)  # IK round trip on the whole path
