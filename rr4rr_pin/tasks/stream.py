"""Long tasks in bounded memory: sample and simulate a task a few moves at a time (Eq. 48).

:func:`simulate_stream` cuts a task at move boundaries into chunks of about
``chunk_samples`` samples, samples and simulates each chunk with
:func:`~rr4rr_pin.tasks.trajectories.sample` and
:func:`~rr4rr_pin.tasks.simulate.simulate`, and keeps only the running
indexes. A cut is exact: :func:`sample` samples every segment on its own
closed interval, so the instant between two moves appears twice in the whole
trajectory (left and right limits) and the ICE trapezoid across it has zero
width; the ICE of the task is the sum of the chunks' ICE and tau3,max their
maximum. Memory is that of one chunk (a move is the smallest chunk), whatever
the number of moves.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from ..balancing.base import Balancing
from ..checks import integer
from ..errors import ParameterError
from ..robot.model import Robot
from .simulate import Method, TaskResult, simulate
from .trajectories import MAX_SAMPLES, Move, check_step, sample, sample_count

#: Samples per chunk by default: about 150 MB of working memory.
CHUNK_SAMPLES = 100_000


@dataclass(frozen=True)
class TaskSummary:
    """The indexes of a task simulated chunk by chunk.

    Attributes:
        ice: Integral Control Effort, Eq. (48) [N^2 m^2 s].
        tau3_max: peak |tau3| [N m].
        tau_peak: peak |tau_i| of each actuator [N m], (4,).
        power_peak: peak |P_i| of each actuator [W], (4,).
        samples: number of samples.
        duration: cycle time [s].
        chunks: number of chunks.
    """

    ice: float
    tau3_max: float
    tau_peak: np.ndarray
    power_peak: np.ndarray
    samples: int
    duration: float
    chunks: int

    @property
    def indexes(self) -> dict[str, float]:
        """``{"ICE": ..., "tau3_max": ...}`` by their metrics' names (:data:`rr4rr_pin.tasks.METRICS`)."""
        return {"ICE": self.ice, "tau3_max": self.tau3_max}


def chunks(moves: Sequence[Move], dt: float, chunk_samples: int = CHUNK_SAMPLES) -> Iterator[list[Move]]:
    """Consecutive groups of whole moves of about ``chunk_samples`` samples (at least one move each)."""
    group: list[Move] = []
    count = 0.0
    for move in moves:
        n = sample_count([move], dt)
        if group and count + n > chunk_samples:
            yield group
            group, count = [], 0.0
        group.append(move)
        count += n
    if group:
        yield group


def simulate_stream(
    robot: Robot,
    moves: Sequence[Move],
    balancing: Balancing,
    dt: float = 1e-3,
    method: Method = "pinocchio",
    elbow: int = 1,
    chunk_samples: int = CHUNK_SAMPLES,
    max_samples: int = MAX_SAMPLES,
    on_chunk: Callable[[float, TaskResult], None] | None = None,
) -> TaskSummary:
    """Simulate a task chunk by chunk; the same numbers as :func:`simulate` on the whole task.

    Args:
        robot: the robot.
        moves: the task.
        balancing: the balancing device.
        dt: time step [s] (see :func:`~rr4rr_pin.tasks.trajectories.sample`).
        method: ``"pinocchio"`` or ``"closed_form"``.
        elbow: IK branch, +1 or -1.
        chunk_samples: samples per chunk (memory is about 1.5 kB per sample of a chunk).
        max_samples: the most samples of the whole task (a time limit, not a memory one).
        on_chunk: called with the chunk's start time [s] and its result (e.g. to write a CSV).

    Raises:
        ParameterError: see :func:`~rr4rr_pin.tasks.trajectories.check_step` and :func:`simulate`.
    """
    if not moves:
        raise ParameterError("a task needs at least one move")
    integer(chunk_samples, "chunk_samples", 1)
    check_step(moves, dt, max_samples)
    ice, tau3_max, start, samples, count = 0.0, 0.0, 0.0, 0, 0
    tau_peak, power_peak = np.zeros(4), np.zeros(4)
    for group in chunks(moves, dt, chunk_samples):
        tr = sample(robot.params, group, dt, elbow, max_samples=max_samples)
        result = simulate(robot, tr, balancing, method)
        if on_chunk is not None:
            on_chunk(start, result)
        ice += result.ice
        tau3_max = max(tau3_max, result.tau3_max)
        tau_peak = np.maximum(tau_peak, np.abs(result.tau).max(axis=0))
        power_peak = np.maximum(power_peak, np.abs(result.power).max(axis=0))
        start += tr.duration
        samples += len(tr.t)
        count += 1
    return TaskSummary(ice, tau3_max, tau_peak, power_peak, samples, start, count)
