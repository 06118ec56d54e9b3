"""A balancing device on every task of a mix: each task's indexes, and their weighted means (Eq. 48).

:func:`simulate_mix` simulates each task of a
:class:`~rr4rr_pin.tasks.mix.TaskMix` with one robot and one device, chunk by
chunk (:func:`~rr4rr_pin.tasks.stream.simulate_stream`: memory bounded by a
chunk, whatever the task), and returns a :class:`MixRun`: per task its
:class:`~rr4rr_pin.tasks.stream.TaskSummary` and share of the cycles, and the
means of ICE and tau3,max weighted by the shares. They are the numbers the
spring designer optimizes (:class:`~rr4rr_pin.design.objectives.MixEvaluator`):
``tests/test_design_file.py`` holds a design's objective equal to the mean of
``simulate_mix`` to 1e-9.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..balancing.base import Balancing
from ..checks import expects
from ..files import write_atomic
from ..robot.model import Robot
from .mix import TaskMix
from .simulate import Method, TaskResult
from .spec import TaskSpec
from .stream import TaskSummary, simulate_stream
from .trajectories import MAX_SAMPLES
from .writers import TaskCsvWriter, summary_dict

#: The indexes of a run, as :class:`~rr4rr_pin.tasks.stream.TaskSummary` holds them.
INDEXES = ("ICE", "tau3_max")


@dataclass(frozen=True)
class TaskRun:
    """One task of a mix, simulated.

    Attributes:
        spec: the task.
        share: its share of the cycles [-] (its weight normalized over the mix).
        summary: its indexes.
        payload: the payload it carries [kg], one per move (the robot's ``m_p`` where the task
            gives none).
        geometry: its centre and size on the robot ``((x, y, z), d)`` [m], ``None`` for waypoints.
    """

    spec: TaskSpec
    share: float
    summary: TaskSummary
    payload: tuple[float, ...]
    geometry: tuple[tuple[float, float, float], float] | None

    def to_dict(self) -> dict[str, Any]:
        """The task and its indexes, JSON-ready in SI units (their ``units``: :mod:`rr4rr_pin.units`)."""
        s = self.spec
        out: dict[str, Any] = {
            "name": s.label,
            "trajectory": s.trajectory,
            "weight": s.weight,
            "share": self.share,
        }
        out |= {"T_vert": s.T_vert, "T_stop": s.T_stop, "rise": s.rise}
        out["payload"] = self.payload[0] if len(set(self.payload)) == 1 else list(self.payload)
        if self.geometry is not None:
            out |= {"centre": list(self.geometry[0]), "size": self.geometry[1]}
        else:
            out["waypoints"] = [list(p) for p in s.waypoints or ()]
        return out | summary_dict(self.summary)


@dataclass(frozen=True)
class MixRun:
    """A device on every task of a mix (module docstring).

    Attributes:
        runs: one per task, in the mix's order.
        device: the balancing device.
        method: the dynamics (``"pinocchio"``, ``"pinocchio_forces"``, ``"closed_form"``).
        dt: the sampling step [s].
    """

    runs: tuple[TaskRun, ...]
    device: Balancing
    method: str
    dt: float

    def mean(self, index: str) -> float:
        """The weighted mean of ``"ICE"`` [N^2 m^2 s] or ``"tau3_max"`` [N m] over the tasks."""
        return float(sum(r.share * r.summary.indexes[index] for r in self.runs))

    @property
    def indexes(self) -> dict[str, float]:
        """``{"ICE": ..., "tau3_max": ...}``: the weighted means."""
        return {name: self.mean(name) for name in INDEXES}

    def to_dict(self) -> dict[str, Any]:
        """``tasks`` (each :meth:`TaskRun.to_dict`), the weighted-mean ``indexes``, ``method``, ``dt``."""
        return {
            "tasks": [r.to_dict() for r in self.runs],
            "indexes": self.indexes,
            "method": self.method,
            "dt": self.dt,
        }


@expects(robot=Robot, mix=TaskMix, device=Balancing)
def simulate_mix(
    robot: Robot,
    mix: TaskMix,
    device: Balancing,
    method: Method = "pinocchio",
    max_samples: int = MAX_SAMPLES,
    on_chunk: Callable[[int, float, TaskResult], None] | None = None,
) -> MixRun:
    """Simulate ``device`` on every task of ``mix`` (module docstring).

    Args:
        robot: the robot (a task without payload carries its ``m_p``).
        mix: the tasks and the step.
        device: the balancing device, the same on every task.
        method: the dynamics, see :func:`~rr4rr_pin.tasks.simulate.simulate`.
        max_samples: the most samples of one task.
        on_chunk: called with the task's number, the chunk's start [s] and its result (a CSV writer).

    Raises:
        ParameterError: see :func:`~rr4rr_pin.tasks.stream.simulate_stream`.
    """
    runs = []
    for i, (spec, share) in enumerate(zip(mix.tasks, mix.shares, strict=True)):
        moves = spec.moves(robot.params)
        hook = None if on_chunk is None else (lambda start, result, i=i: on_chunk(i, start, result))
        summary = simulate_stream(
            robot, moves, device, mix.dt, method, max_samples=max_samples, on_chunk=hook
        )
        payload = tuple(robot.params.m_p if m.payload is None else m.payload for m in moves)
        runs.append(TaskRun(spec, float(share), summary, payload, spec.geometry(robot.params)))
    return MixRun(tuple(runs), device, method, mix.dt)


@expects(robot=Robot, mix=TaskMix, device=Balancing)
def simulate_mix_csv(
    path: str | Path,
    robot: Robot,
    mix: TaskMix,
    device: Balancing,
    method: Method = "pinocchio",
    max_samples: int = MAX_SAMPLES,
    what: str = "CSV",
    *,
    atomic: bool = True,
) -> MixRun:
    """:func:`simulate_mix`, writing every task's time series to the CSV ``path`` as it goes [path].

    One file, a ``task`` column numbering the tasks (:class:`~rr4rr_pin.tasks.writers.TaskCsvWriter`),
    written chunk by chunk (bounded memory) and atomically: the file appears whole, or not at all.
    With ``atomic=False``, ``path`` is written in place: a temporary of
    :func:`rr4rr_pin.files.staged` that the caller commits (the CLI, once it has printed).
    """
    found: list[MixRun] = []

    def write(tmp: Path) -> None:
        with open(tmp, "w", encoding="utf-8") as handle:
            writer = TaskCsvWriter(handle)

            def on_chunk(task: int, start: float, result: TaskResult) -> None:
                if task != writer.task:
                    writer.start_task(task)
                writer.chunk(start, result)

            found.append(simulate_mix(robot, mix, device, method, max_samples, on_chunk))
            writer.close()

    if atomic:
        write_atomic(path, write, what)
    else:
        write(Path(path))
    return found[0]
