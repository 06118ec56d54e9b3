"""The optimal torsional spring: the issue's reference numbers, a brute-force check, the bounds."""

import numpy as np
import pytest

from rr4rr_pin import ParameterError, TorsionalSpring, simulate
from rr4rr_pin.design import MixEvaluator, TaskMix, TaskSpec, TSBounds, objective, optimize_ts
from rr4rr_pin.design.search import combine
from rr4rr_pin.design.torsional import coefficients, ts_bases

TASK = TaskSpec("S", 0.55, 0.3 * 0.55, 0.5)


@pytest.fixture(scope="module")
def mix():
    return TaskMix((TASK,))


@pytest.fixture(scope="module")
def design(robot, mix):
    return optimize_ts(mix, "ice", robot=robot)


def test_the_issue_reference_numbers(design):
    """Trajectory S, T_vert = 0.55 s, T_stop = 0.3 T_vert, 0.5 kg, from an independent implementation.

    The issue rounds to the unit: WB 4852, EB 2244, TS tuned 2636, optimal TS 1565. An independent
    implementation may sample and integrate differently; tests/test_indexes.py shows halving the step
    changes ICE by < 0.1 %, so agreement to 0.1 % is what two correct implementations must reach.
    Measured: 4852.17, 2243.49, 2635.51, 1565.30 (every one rounds to the issue's value).
    """
    assert design.references["WB"] == pytest.approx(4852, rel=1e-3)
    assert design.references["EB"] == pytest.approx(2244, rel=1e-3)
    assert design.references["tuned"] == pytest.approx(2636, rel=1e-3)
    assert design.value == pytest.approx(1565, rel=1e-3)
    assert design.vs_eb_pct == pytest.approx(-30.2, abs=0.1)  # "30 % below EB"


def test_the_design_is_the_spring_simulate_sees(robot, design):
    spring = design.device
    assert isinstance(spring, TorsionalSpring)
    result = simulate(robot, TASK.sample(robot.params), spring)
    assert design.value == pytest.approx(result.ice, rel=1e-9)  # basis product vs Pinocchio force elements


def test_no_point_of_a_fine_grid_around_the_optimum_is_better(robot, mix, design):
    """Brute force on the same objective: 81 x 81 points within +-10 % of k_ts and +-0.02 rad of theta3n."""
    dyn = mix.dynamics(robot)
    ev = MixEvaluator(dyn, objective("ice"))
    k, t = design.parameters["k_ts"], design.parameters["theta3n"]
    kk, tt = np.meshgrid(np.linspace(0.9 * k, 1.1 * k, 81), np.linspace(t - 0.02, t + 0.02, 81))
    c = coefficients(np.vstack((kk.ravel(), tt.ravel())))
    values = ev([combine(b, c) for b in ts_bases(dyn)])
    # the local search stops at xatol 1e-9 of the box: it may sit 1e-9 relative above the true minimum
    assert values.min() >= design.value * (1 - 1e-9)


def test_the_global_grid_certifies_the_optimum(design):
    assert design.grid_gap >= 0.0  # no point of the 41 x 81 grid over the whole box is better
    assert design.start >= design.value  # the least-squares start is refined, never worsened
    assert design.active == ()


@pytest.mark.parametrize("goal", ["tau3_max", "ice+tau3_max"])
def test_other_objectives_beat_eb_and_the_tuned_spring(robot, mix, goal):
    d = optimize_ts(mix, goal, robot=robot)
    assert d.value < d.references["EB"] and d.value < d.references["tuned"] and d.grid_gap >= 0.0


def test_active_bounds_are_reported_and_hold(robot, mix):
    d = optimize_ts(mix, "ice", robot=robot, bounds=TSBounds(k_ts=(10.0, 60.0), theta3n=(-1.0, 0.0)))
    assert d.active == ("k_ts <= 60",)
    assert 10.0 <= d.parameters["k_ts"] <= 60.0 and -1.0 <= d.parameters["theta3n"] <= 0.0
    assert d.grid_gap >= 0.0


def test_bad_bounds_are_refused(robot, mix):
    with pytest.raises(
        ParameterError, match=r"k_ts\[0\] must be a finite number in \[0, 1e\+08\] N m/rad, got -1.0"
    ):
        optimize_ts(mix, robot=robot, bounds=TSBounds(k_ts=(-1.0, 10.0)))
    with pytest.raises(ParameterError, match=r"theta3n must be a \(low, high\) pair with low < high"):
        optimize_ts(mix, robot=robot, bounds=TSBounds(theta3n=(1.0, 0.0)))
