"""ChainMotion: samples, waypoints with a motion law, CSV files; the indexes over several actuators."""

from __future__ import annotations

import numpy as np
import pytest

from rr4rr_pin import Robot
from rr4rr_pin.chain.indexes import ice_per_actuator, motion_indexes, peak_per_actuator
from rr4rr_pin.chain.motion import LAWS, ChainMotion
from rr4rr_pin.errors import ParameterError, ShapeError
from rr4rr_pin.tasks.indexes import ice
from rr4rr_pin.tasks.spec import TaskSpec


@pytest.mark.parametrize("name", list(LAWS))
def test_a_law_goes_rest_to_rest_and_its_derivatives_are_its_own(name):
    """s(0) = 0, s(1) = 1, s'(0) = s'(1) = 0; s' and s'' equal central differences of s and s'."""
    tau = np.linspace(0.0, 1.0, 20001)
    s, s1, s2 = LAWS[name](tau)
    assert s[0] == pytest.approx(0.0, abs=1e-15) and s[-1] == pytest.approx(1.0, abs=1e-15)
    assert s1[0] == pytest.approx(0.0, abs=1e-12) and s1[-1] == pytest.approx(0.0, abs=1e-12)
    h = tau[1] - tau[0]
    np.testing.assert_allclose((s[2:] - s[:-2]) / (2 * h), s1[1:-1], atol=1e-7)
    np.testing.assert_allclose((s1[2:] - s1[:-2]) / (2 * h), s2[1:-1], atol=1e-6)


def test_waypoints_rest_at_every_waypoint_and_the_instants_between_segments_appear_twice():
    m = ChainMotion.from_waypoints(
        [[0.0, 1.0], [1.0, 0.5], [1.0, 0.5], [-0.5, 2.0]], [0, 0.5, 0.7, 1.5], dt=1e-3
    )
    assert m.n_actuated == 2 and m.duration == pytest.approx(1.5)
    for at, point in ((0.0, [0.0, 1.0]), (0.5, [1.0, 0.5]), (0.7, [1.0, 0.5]), (1.5, [-0.5, 2.0])):
        rows = np.flatnonzero(np.isclose(m.t, at, atol=1e-12))
        assert len(rows) == (1 if at in (0.0, 1.5) else 2)
        np.testing.assert_allclose(m.theta[rows], np.tile(point, (len(rows), 1)), atol=1e-12)
        np.testing.assert_allclose(m.theta_d[rows], 0.0, atol=1e-12)
    stop = (m.t > 0.5) & (m.t < 0.7)
    np.testing.assert_allclose(m.theta[stop], np.tile([1.0, 0.5], (stop.sum(), 1)), atol=1e-12)
    assert np.diff(m.t).max() <= 1e-3 + 1e-12


def test_a_csv_file_round_trips_exactly(tmp_path):
    m = ChainMotion.from_waypoints([[0.1], [2.0]], [0.0, 0.3], law_name="quintic", dt=1e-2, weight=2.5)
    path = tmp_path / "crank.csv"
    m.to_csv(path, ["crank"])
    back = ChainMotion.from_csv(path, ["crank"], weight=2.5)
    for name in ("t", "theta", "theta_d", "theta_dd"):
        np.testing.assert_array_equal(getattr(back, name), getattr(m, name))
    assert back.weight == 2.5 and back.name == "crank"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("t,crank,crank_d\n0,0,0\n", r"missing columns \['crank_dd'\]"),
        ("t,crank,crank_d,crank_dd\n0,0,0,0\n1,x,0,0\n", r"row 3, column 'crank': 'x' is not a number"),
        ("t,crank,crank_d,crank_dd\n0,0,0,0\n1,0,0,0\n0.5,0,0,0\n", r"row 4, column 't': 0.5 s is before"),
        ("t,crank,crank_d,crank_dd\n0,0,0,0\n1,nan,0,0\n", r"row 3, column 'crank': 'nan' is not a finite"),
        ("t,crank,crank_d,crank_dd\n", r"at least 2 samples \(rows after the header\), got 0"),
        ("", "empty motion file"),
    ],
)
def test_a_bad_csv_file_is_refused_with_the_cell_named(tmp_path, text, message):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ParameterError, match=message):
        ChainMotion.from_csv(path, ["crank"])


def test_bad_motions_are_refused_with_the_parameter_named():
    t = np.linspace(0, 1, 5)
    with pytest.raises(ShapeError, match=r"theta_d must be of shape \(5, 1\)"):
        ChainMotion(t, np.zeros(5), np.zeros(4), np.zeros(5))
    with pytest.raises(ShapeError, match="theta must be finite"):
        ChainMotion(t, np.full(5, np.nan), np.zeros(5), np.zeros(5))
    with pytest.raises(ParameterError, match="weight"):
        ChainMotion(t, np.zeros(5), np.zeros(5), np.zeros(5), weight=0.0)
    with pytest.raises(ParameterError, match="law must be one of"):
        ChainMotion.from_waypoints([[0.0], [1.0]], [0, 1], law_name="sine")
    with pytest.raises(ParameterError, match="times must be finite and increasing"):
        ChainMotion.from_waypoints([[0.0], [1.0]], [1, 1])
    with pytest.raises(ParameterError, match="more than max_samples 100"):
        ChainMotion.from_waypoints([[0.0], [1.0]], [0, 1], dt=1e-3, max_samples=100)


def test_the_indexes_of_the_rr4rr_are_the_case_of_four_actuators():
    """ICE summed over the actuators, each with its own power sign, is the task's ICE of Eq. 48."""
    robot = Robot()
    tr = TaskSpec("S", 0.8, 0.1).sample(robot.params, 1e-3)
    m = ChainMotion(tr.t, tr.theta, tr.theta_d, tr.theta_dd)
    tau = robot.inverse_dynamics(tr.theta, tr.theta_d, tr.theta_dd)
    found = motion_indexes(m, tau)
    assert found["ICE"] == pytest.approx(ice(tr.t, tau, tr.theta_d), rel=1e-14)
    np.testing.assert_allclose(ice_per_actuator(m, tau).sum(), found["ICE"], rtol=1e-14)
    np.testing.assert_array_equal(peak_per_actuator(m, tau), np.abs(tau).max(axis=0))
    with pytest.raises(ShapeError, match=r"tau must be of shape"):
        ice_per_actuator(m, tau[:, :3])
