"""Who chooses the compiled kernels (``rr4rr_pin/jit.py``): by the size of a job, or once for a whole job."""

import numpy as np
import pytest

from rr4rr_pin import Robot, RobotParams, TaskSpec, jit
from rr4rr_pin.design.torsional import optimize_ts
from rr4rr_pin.tasks.trajectories import radial_task, sample, square_task

P = RobotParams()


def test_the_size_of_a_sampling_job_chooses_unless_a_block_does():
    assert jit.choice(10) is False and jit.choice(jit.STARTUP_SAMPLES) is None
    with jit.preferred(None):
        assert jit.choice(10) is None
        with jit.preferred(False):
            assert jit.choice(jit.STARTUP_SAMPLES) is False
            assert jit.kernel("rr4rr_pin.tasks._compiled", "crank") is None
        assert jit.choice(10) is None
    assert jit.choice(10) is False


def test_an_explicit_choice_wins_over_the_block():
    with jit.preferred(False):
        assert callable(jit.kernel("rr4rr_pin.tasks._compiled", "crank", use_numba=True))


@pytest.mark.parametrize("task", [square_task(1.0, 0.2), radial_task(0.55, 0.0)], ids=["S", "R"])
def test_a_small_task_sampled_by_numpy_is_the_compiled_sampling(task):
    numpy_path, compiled = sample(P, task), sample(P, task, use_numba=True)
    for name in ("t", "x", "xd", "xdd", "theta", "theta_d", "theta_dd"):
        a, b = getattr(numpy_path, name), getattr(compiled, name)
        scale = np.maximum(np.abs(b).max(axis=0), 1.0) if b.ndim > 1 else max(np.abs(b).max(), 1.0)
        assert np.all(np.abs(a - b) <= 1e-12 * scale), name


def test_a_ts_design_is_the_same_on_either_kernels():
    """The TS designer chooses once for its search (a one-task mix: numpy); the compiled search agrees."""
    spec = TaskSpec("S", 0.55, 0.11)
    robot = Robot()
    small = optimize_ts(spec, robot=robot)  # one task: below the work that repays numba
    with jit.preferred(True):
        compiled = optimize_ts(spec, robot=robot)
    assert small.value == pytest.approx(compiled.value, rel=1e-9)
    assert small.device.k_ts == pytest.approx(compiled.device.k_ts, rel=1e-6)
    assert small.device.theta3n == pytest.approx(compiled.device.theta3n, rel=1e-6, abs=1e-9)
