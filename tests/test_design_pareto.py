"""Trade-offs and robustness: the ICE vs tau3,max front, executors, payload distributions."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from rr4rr_pin import ParameterError, TorsionalSpring, simulate
from rr4rr_pin.design import TaskMix, TaskSpec, optimize_ts
from rr4rr_pin.design.pareto import non_dominated, pareto_ts
from rr4rr_pin.design.robustness import _affine, _at, payload_samples, robustness

TASK = TaskSpec("S", 0.7, 0.14, 0.5)


@pytest.fixture(scope="module")
def front(robot):
    return pareto_ts(TASK, robot=robot, weights=(1.0, 0.5, 0.0))


def test_the_front_trades_ice_for_peak_torque(front):
    assert np.all(np.diff(front.ice) >= 0) and np.all(np.diff(front.tau3_max) <= 0)
    eb_ice, eb_peak = front.references["EB"]
    assert front.ice[0] < eb_ice and front.tau3_max[-1] < eb_peak


def test_no_grid_point_dominates_a_weighted_optimum(front):
    """A point of the brute-force grid better in both indexes would beat the weighted sum's optimum."""
    for ice, peak in zip(front.ice, front.tau3_max):
        # the local search stops at 1e-9 of the box: a relative 1e-9 margin
        assert not np.any((front.grid_ice < ice * (1 - 1e-9)) & (front.grid_tau3_max < peak * (1 - 1e-9)))


def test_non_dominated():
    a, b = np.array([1.0, 2.0, 3.0, 2.5]), np.array([3.0, 2.0, 1.0, 2.5])
    assert non_dominated(a, b).tolist() == [0, 1, 2]


def test_any_executor_gives_the_same_front_bitwise(robot, front):
    from dask.distributed import Client, LocalCluster

    with ThreadPoolExecutor(2) as pool:
        other = pareto_ts(TASK, robot=robot, weights=(0.5,), executor=pool)
    assert other.ice[0] == front.ice[1] and other.tau3_max[0] == front.tau3_max[1]
    # a dask.distributed cluster through the same dispatch (issue 19: one dispatch for maps and fronts)
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            remote = pareto_ts(TASK, robot=robot, weights=(1.0, 0.5, 0.0), executor=client.get_executor())
    assert remote.ice.tolist() == front.ice.tolist() and remote.tau3_max.tolist() == front.tau3_max.tolist()


def test_the_dynamics_is_affine_in_the_payload(robot):
    """Two runs give every payload: the interpolation equals a direct Pinocchio run at 0.37 kg."""
    light, heavy = _affine(robot, TASK, 1e-3)
    at = _at(light, heavy, 0.37)
    (direct,) = TaskMix((TaskSpec("S", 0.7, 0.14, 0.37),)).dynamics(robot)
    scale = np.abs(direct.base.tau).max()
    assert np.abs(at.base.tau - direct.base.tau).max() < 1e-12 * scale * 10  # rounding of two runs and a sum
    assert np.abs(at.gravity - direct.gravity).max() < 1e-12 * direct.gravity.max()


def test_robustness_over_payloads(robot):
    design = optimize_ts(TASK, "ice", robot=robot)
    samples = payload_samples(0.0, 1.0, 20)
    r = robustness(design.device, TASK, samples, "ice", robot=robot)
    assert r.spring.shape == (20,) and 0.0 <= r.p_beats_eb <= 1.0
    assert r.percentiles["spring"][5.0] <= r.percentiles["spring"][50.0] <= r.percentiles["spring"][95.0]
    i = 7
    direct = simulate(
        robot.with_payload(samples[i]),
        TaskSpec("S", 0.7, 0.14, samples[i]).sample(robot.params),
        design.device,
    )
    assert r.spring[i] == pytest.approx(direct.ice, rel=1e-9)  # affine dynamics + basis vs Pinocchio
    assert r.p_beats_eb == np.mean(r.spring < r.eb)


def test_robustness_refuses_payload_schedules(robot):
    with pytest.raises(ParameterError, match="needs one payload per task"):
        robustness(
            TorsionalSpring.tuned(robot.params, 0.7),
            TaskSpec("S", 0.7, 0.0, (0, 1, 0, 1)),
            [0.5],
            robot=robot,
        )
    with pytest.raises(ParameterError, match="payload range must satisfy"):
        payload_samples(1.0, 0.0)


def test_a_robustness_run_and_a_large_mix_spread_over_executors_give_the_same_bits(robot, monkeypatch):
    """Issue 19: a robustness run and a mix's dynamics through the one dispatch, serial = pool = cluster."""
    from dask.distributed import Client, LocalCluster

    from rr4rr_pin.workers import WORKERS_ENV

    design = optimize_ts(TASK, "ice", robot=robot)
    samples = payload_samples(0.0, 1.5, 60, seed=4)
    serial = robustness(design.device, TASK, samples, "ice", robot=robot)
    monkeypatch.setenv(WORKERS_ENV, "2")
    pooled = robustness(design.device, TASK, samples, "ice", robot=robot, executor="process")
    assert pooled.spring.tolist() == serial.spring.tolist() and pooled.eb.tolist() == serial.eb.tolist()
    tasks = tuple(TaskSpec(tr, tv, 0.2 * tv, 0.5) for tr in ("S", "R") for tv in (0.6, 0.9, 1.2))
    here = TaskMix(tasks).dynamics(robot)
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            remote = robustness(
                design.device, TASK, samples, "ice", robot=robot, executor=client.get_executor()
            )
            spread = TaskMix(tasks).dynamics(robot, client.get_executor())
    assert remote.spring.tolist() == serial.spring.tolist() and remote.p_beats_eb == serial.p_beats_eb
    pooled_mix = TaskMix(tasks).dynamics(robot, "process")
    for a, b, c in zip(here, spread, pooled_mix, strict=True):
        assert np.array_equal(a.base.tau, b.base.tau) and np.array_equal(a.base.tau, c.base.tau)
        assert np.array_equal(a.gravity, b.gravity) and a.spec == c.spec


def test_a_design_whose_mix_dynamics_ran_on_a_pool_is_the_serial_one(robot, monkeypatch):
    from rr4rr_pin.design import design_spring
    from rr4rr_pin.workers import WORKERS_ENV

    tasks = [TaskSpec("S", 0.7, 0.14, 0.5), TaskSpec("R", 0.9, 0.0, 0.5)]
    serial = design_spring(tasks, "ts", robot=robot)
    monkeypatch.setenv(WORKERS_ENV, "2")
    pooled = design_spring(tasks, "ts", robot=robot, executor="process")
    assert pooled.objective == serial.objective and pooled.parameters == serial.parameters
