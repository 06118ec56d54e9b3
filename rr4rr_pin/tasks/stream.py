"""Long tasks in bounded memory: sample and simulate a task a window at a time (Eq. 48).

:func:`simulate_stream` cuts a task into chunks of about ``chunk_samples``
samples (:func:`chunks`), samples and simulates each chunk with
:func:`~rr4rr_pin.tasks.trajectories.sample_windows` and
:func:`~rr4rr_pin.tasks.simulate.simulate`, and keeps only the running
indexes. Every cut is exact:

* between segments (a move and its stop, or two moves):
  :func:`~rr4rr_pin.tasks.trajectories.sample` samples every segment on its
  own closed interval, so the instant between them appears twice in the whole
  trajectory (left and right limits) and the ICE trapezoid across it has zero
  width;
* inside a segment longer than a chunk: the segment is cut into windows of its
  own grid (:class:`~rr4rr_pin.tasks.trajectories.Window`, the same floats as
  the whole segment's samples) that share their boundary sample, so each
  trapezoid of the segment lies in exactly one window.

The ICE of the task is then the sum of the chunks' ICE and tau3,max their
maximum. Memory is that of one chunk, whatever the number and the length of
the moves.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from ..balancing.base import Balancing
from ..checks import expects, integer
from ..robot.model import Robot
from .simulate import Method, TaskResult, simulate
from .trajectories import MAX_SAMPLES, Move, Window, check_task, sample_windows, segments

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


def chunks(moves: Sequence[Move], dt: float, chunk_samples: int = CHUNK_SAMPLES) -> Iterator[list[Window]]:
    """Consecutive windows of the task's segments, at most ``chunk_samples`` samples a chunk.

    Whole segments are grouped while they fit. A segment of more samples is cut
    into windows of at most ``max(chunk_samples, 2)`` samples
    (:meth:`~rr4rr_pin.tasks.trajectories.Window.split`), each a chunk of its
    own: its windows' times are the segment's own, counted from the same start,
    so a task of long moves is timed exactly as whole.
    """
    group: list[Window] = []
    count = 0
    for segment in segments(moves, dt):
        n = segment.hi - segment.lo
        if n > chunk_samples:
            if group:
                yield group
            yield from ([window] for window in segment.split(chunk_samples))
            group, count = [], 0
            continue
        if group and count + n > chunk_samples:
            yield group
            group, count = [], 0
        group.append(segment)
        count += n
    if group:
        yield group


@expects(robot=Robot, balancing=Balancing)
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

    ``on_chunk(start, result)`` receives each chunk: its samples lie at
    ``start + result.trajectory.t`` in the task, its ``phase`` numbers the
    task's moves. A chunk that continues a segment cut inside (a long move)
    starts with the last sample of the chunk before: the same sample, not a
    jump (:class:`~rr4rr_pin.tasks.writers.TaskCsvWriter` writes it once).

    Args:
        robot: the robot.
        moves: the task.
        balancing: the balancing device.
        dt: time step [s] (see :func:`~rr4rr_pin.tasks.trajectories.sample`).
        method: ``"pinocchio"`` or ``"closed_form"``.
        elbow: IK branch, +1 or -1.
        chunk_samples: samples per chunk (memory is about 1.5 kB per sample of a chunk), >= 1; a
            chunk has at most ``max(chunk_samples, 2)``.
        max_samples: the most samples of the whole task (a time limit, not a memory one).
        on_chunk: called with the chunk's start time [s] and its result (e.g. to write a CSV).

    Raises:
        ParameterError: see :func:`~rr4rr_pin.tasks.trajectories.sample` and :func:`simulate`.
        UnreachableError: see :func:`~rr4rr_pin.tasks.trajectories.sample`.
    """
    integer(chunk_samples, "chunk_samples", 1)
    check_task(robot.params, moves, dt, elbow, max_samples)
    ice, tau3_max, start, samples, count = 0.0, 0.0, 0.0, 0, 0
    tau_peak, power_peak = np.zeros(4), np.zeros(4)
    for group in chunks(moves, dt, chunk_samples):
        tr = sample_windows(robot.params, moves, group, elbow)
        result = simulate(robot, tr, balancing, method)
        if on_chunk is not None:
            on_chunk(start, result)
        ice += result.ice
        tau3_max = max(tau3_max, result.tau3_max)
        tau_peak = np.maximum(tau_peak, np.abs(result.tau).max(axis=0))
        power_peak = np.maximum(power_peak, np.abs(result.power).max(axis=0))
        if group[-1].closes:  # the next chunk starts a segment at the instant this one ends
            start += float(tr.t[-1])
        samples += len(tr.t) - (group[0].lo > 0)  # a continued segment repeats its cut sample
        count += 1
    return TaskSummary(ice, tau3_max, tau_peak, power_peak, samples, start, count)
