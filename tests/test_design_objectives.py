"""Objectives over a task mix: names, weighted means, pluggable metrics, and the same numbers as simulate."""

import numpy as np
import pytest

from rr4rr_pin import ExactBalancing, LinearSpring, ParameterError, TorsionalSpring, simulate
from rr4rr_pin.design import MixEvaluator, TaskMix, TaskSpec, objective
from rr4rr_pin.tasks.metrics import METRICS, Metric, register_metric

TASK = TaskSpec("S", 0.55, 0.165, 0.5)


@pytest.fixture(scope="module")
def dynamics(robot):
    return TaskMix((TASK, TaskSpec("R", 0.7, 0.14, 1.0, weight=3.0))).dynamics(robot)


def test_objective_names():
    assert objective("ice").terms == (("ICE", 1.0),)
    assert objective("tau3max").terms == (("tau3_max", 1.0),)
    assert objective("ice+tau3_max").terms == (("ICE", 0.5), ("tau3_max", 0.5))
    assert objective("0.7*ICE+0.3*tau3_max").name == "0.7*ICE+0.3*tau3_max"
    with pytest.raises(ParameterError, match=r"objective must name metrics among .*'ice'.*got 'energy'"):
        objective("energy")
    with pytest.raises(ParameterError, match="weight of 'ICE' must be > 0"):
        objective("-1*ice")


@pytest.mark.parametrize("device", [TorsionalSpring.tuned, LinearSpring.tuned])
def test_the_mix_objective_is_the_weighted_mean_of_simulate(robot, dynamics, device):
    """One spring on two tasks (weights 1 and 3: shares 1/4, 3/4): the evaluator equals Pinocchio."""
    spring = device(robot.params, 0.6)
    ev = MixEvaluator(dynamics, objective("ice"))
    value = ev.of_device(lambda i, d: spring.torque(d.params, d.base.theta3))
    reference = 0.0
    for d, share in zip(dynamics, (0.25, 0.75)):
        reference += share * simulate(robot, d.spec.sample(robot.params), spring).ice
    assert value == pytest.approx(reference, rel=1e-9)  # closed-form moment vs Pinocchio force elements


def test_the_eb_reference_is_exact_balancing_of_each_payload(robot, dynamics):
    ev = MixEvaluator(dynamics, objective("tau3_max"))
    reference = sum(
        share
        * simulate(robot.with_payload(d.spec.payload), d.spec.sample(robot.params), ExactBalancing()).tau3_max
        for d, share in zip(dynamics, (0.25, 0.75))
    )
    assert ev.reference("EB") == pytest.approx(reference, rel=1e-9)  # two paths, see above


def test_a_weighted_sum_is_in_fractions_of_wb(dynamics):
    ev = MixEvaluator(dynamics, objective("ice+tau3_max"))
    assert ev.reference("WB") == pytest.approx(1.0, rel=1e-14)  # WB over WB, rounding only
    ice, peak = (MixEvaluator(dynamics, objective(n)) for n in ("ice", "tau3_max"))
    expected = 0.5 * ice.reference("EB") / ice.reference("WB") + 0.5 * peak.reference("EB") / peak.reference(
        "WB"
    )
    assert ev.reference("EB") == pytest.approx(expected, rel=1e-14)


@pytest.fixture
def rms_metric():
    m = register_metric(
        Metric("tau3_rms_test", "N m", "rms tau3", lambda t, tau, qd, tau3: np.sqrt(np.mean(tau3**2, axis=0)))
    )
    yield m
    METRICS.pop(m.name)


def test_a_metric_registered_later_plugs_in(dynamics, rms_metric):
    ev = MixEvaluator(dynamics, objective("tau3_rms_test"))
    zero = [np.zeros((len(d.base.t), 1)) for d in dynamics]
    expected = sum(s * np.sqrt(np.mean(d.base.tau[:, 2] ** 2)) for d, s in zip(dynamics, (0.25, 0.75)))
    assert ev(zero)[0] == pytest.approx(expected, rel=1e-14)  # the same sums in another order
