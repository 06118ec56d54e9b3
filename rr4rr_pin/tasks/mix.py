"""A task mix: weighted pick-and-place tasks, read from a file or built in Python (Sections 6, 8, 10).

A :class:`TaskMix` is a tuple of :class:`~rr4rr_pin.tasks.spec.TaskSpec` and
the sampling step ``dt`` [s], read from a TOML/YAML file of ``[[task]]``
tables (a mix file, or the tasks of a design file)::

    dt = 0.001

    [[task]]
    trajectory = "S"
    T_vert = 0.55
    T_stop = 0.165
    payload = 0.5
    weight = 7

    [[task]]
    waypoints = [[0.8, 0.1, 0.3], [0.6, -0.2, 0.3], [0.7, 0.0, 0.3]]
    T_vert = 0.7
    payload = [0.0, 1.0]      # one per move
    weight = 3

The weights are shares once normalized (:attr:`TaskMix.shares`): a mix's
indexes and objectives are means weighted by them, so the mix above is 70 %
of the cycles on S. :meth:`TaskMix.dynamics` computes the robot dynamics of
every task once (:class:`~rr4rr_pin.tasks.dynamics.TaskDynamics`, without
balancing); a candidate spring then changes only tau3.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..checks import path as file_path
from ..checks import real, shown, table
from ..errors import ArgumentError, ParameterError, UnreachableError
from ..robot.model import Robot, shared_robot
from ..robot.params import RobotParams
from ..tables import read_table
from ..workers import ExecutorLike, dispatch
from .dynamics import TaskDynamics, task_dynamics
from .spec import TaskSpec
from .trajectories import MAX_SAMPLES, check_reachable, check_step, sample_count

#: Keys of a mix file: its tasks and the sampling step [s].
MIX_KEYS = ("task", "dt")
#: The range of the sampling step [s] (each move must also get MIN_STEPS_PER_MOVE steps).
MIN_DT, MAX_DT = 1e-6, 1.0
#: The most tasks of a mix, and samples of all its tasks together, unless the caller raises them.
MAX_TASKS = 1000
MAX_MIX_SAMPLES = 5_000_000


def resonant_period(tasks: Sequence[TaskSpec]) -> float:
    """The natural period a spring is tuned to by default for tasks: their weighted mean ``T_vert`` [s].

    The one owner of the default ``T_n = T_vert`` (resonance, Section 9) of every command
    and of the designer's "tuned" reference; one task gives its own ``T_vert``.
    """
    if not tasks:
        raise ParameterError("resonant_period needs at least one task")
    w = np.array([t.weight for t in tasks], dtype=float)
    return float(w @ np.array([t.T_vert for t in tasks]) / w.sum())


@dataclass(frozen=True)
class TaskMix:
    """A weighted list of tasks.

    Attributes:
        tasks: the tasks, at least one.
        dt: the sampling step of every task [s].
    """

    tasks: tuple[TaskSpec, ...]
    dt: float = 1e-3
    _cache: dict[Any, tuple[TaskDynamics, ...]] = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        if not self.tasks:
            raise ParameterError("a task mix needs at least one task")
        if not isinstance(self.tasks, tuple):
            raise ParameterError(f"tasks must be a tuple of TaskSpec, got {type(self.tasks).__name__}")
        for i, t in enumerate(self.tasks):
            if not isinstance(t, TaskSpec):
                raise ParameterError(f"task {i} must be a TaskSpec, got {type(t).__name__}")
        real(self.dt, "dt", MIN_DT, MAX_DT, unit="s")
        names = [t.name for t in self.tasks if t.name]
        twice = sorted({n for n in names if names.count(n) > 1})
        if twice:
            raise ParameterError(
                f"task names must be distinct (a task is chosen by its name), repeated: {twice}"
            )

    @classmethod
    def of(cls, tasks: Iterable[TaskSpec | Mapping[str, Any]], dt: float = 1e-3) -> TaskMix:
        """A mix from tasks or their tables (as in a mix file)."""
        specs = tuple(
            t if isinstance(t, TaskSpec) else TaskSpec.from_dict(t, f"task {i}") for i, t in enumerate(tasks)
        )
        return cls(specs, dt)

    @property
    def weights(self) -> np.ndarray:
        """The weights of the tasks as given [-], (T,)."""
        return np.array([t.weight for t in self.tasks])

    def check(
        self, params: RobotParams, max_samples: int = MAX_SAMPLES, names: Mapping[str, str] | None = None
    ) -> None:
        """Every task's step, size and reach on the robot ``params``, before anything is computed.

        Args:
            params: the robot.
            max_samples: the most samples of one task.
            names: how to call ``dt``, ``max_samples``, ``T_vert`` in messages (the options).

        Raises:
            ParameterError, UnreachableError: the message names the task (its number and label).
        """
        for i, spec in enumerate(self.tasks):
            moves = spec.moves(params)
            try:
                check_step(moves, self.dt, max_samples, names)
                check_reachable(params, moves)
            except (ParameterError, UnreachableError) as err:
                raise type(err)(f"task {i} ({spec.label}): {err}") from None

    def check_size(
        self,
        params: RobotParams,
        max_tasks: int = MAX_TASKS,
        max_samples: int = MAX_MIX_SAMPLES,
        names: Mapping[str, str] | None = None,
    ) -> None:
        """Refuse a mix too large to compute in bounded memory, before anything is sampled.

        Args:
            params: the robot (the moves of S and R are placed for it).
            max_tasks: the most tasks.
            max_samples: the most samples of all the tasks together at the step ``dt`` (the
                designer keeps every task's dynamics, about 100 B per sample, and samples one
                task at a time, about 1.5 kB per sample).
            names: what to call ``max_tasks`` and ``max_samples`` in a message (the options).

        Raises:
            ParameterError: naming the count, the limit and what to raise.
        """
        n = {k: dict(names or {}).get(k, k) for k in ("max_tasks", "max_samples")}
        if len(self.tasks) > max_tasks:
            raise ParameterError(
                f"the mix has {len(self.tasks)} tasks, above {n['max_tasks']} = {max_tasks}; "
                f"raise {n['max_tasks']}"
            )
        total = sum(sample_count(spec.moves(params), self.dt) for spec in self.tasks)
        if total > max_samples:
            raise ParameterError(
                f"the mix's {len(self.tasks)} tasks have {total:.3g} samples at dt = {self.dt:g} s, above "
                f"{n['max_samples']} = {max_samples}; raise {n['max_samples']} or the step dt"
            )

    def task(self, which: int | str) -> TaskSpec:
        """A task by its number (from 0; a string of digits too) or its name (:attr:`TaskSpec.label`).

        Raises:
            ParameterError: no such task (the message lists the numbers and names).
        """
        labels = [t.label for t in self.tasks]
        if isinstance(which, str) and which.isdigit() and which.isascii():
            which = int(which)
        if isinstance(which, int) and not isinstance(which, bool) and 0 <= which < len(self.tasks):
            return self.tasks[which]
        if isinstance(which, str) and which in labels:
            return self.tasks[labels.index(which)]
        raise ParameterError(
            f"task {shown(which)} is not in the mix: give a number 0..{len(self.tasks) - 1} "
            f"or a name of {labels}"
        )

    @property
    def shares(self) -> np.ndarray:
        """The weights normalized to a sum of 1 [-], (T,): each task's share of the cycles.

        A mix's objective and indexes are means weighted by these shares, so a 7:3 mix
        and a 0.7:0.3 mix are the same mix.
        """
        w = self.weights
        return w / w.sum()

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str = "task mix") -> TaskMix:
        """A mix from the ``task`` list (``[[task]]`` tables) and ``dt`` [s] of a mix or design file.

        Raises:
            ParameterError: no task, or an invalid one (the message names the task and the key).
        """
        values = table(data, where, MIX_KEYS)
        tasks = values.get("task")
        if not isinstance(tasks, list) or not tasks:
            raise ParameterError(
                f"{where} must hold at least one [[task]] table (a list 'task' in YAML), got {shown(tasks)}"
            )
        try:
            return cls.of(tasks, dt=values.get("dt", 1e-3))
        except ParameterError as err:
            raise ParameterError(f"{where}: {err}") from None

    def to_dict(self) -> dict[str, Any]:
        """The ``task`` list and ``dt`` of a mix file (:meth:`from_dict` gives the same mix back)."""
        return {"dt": self.dt, "task": [t.to_dict() for t in self.tasks]}

    def dynamics(self, robot: Robot, executor: ExecutorLike = "serial") -> tuple[TaskDynamics, ...]:
        """The WB dynamics of every task, computed once per robot.

        ``executor``: where the tasks' Pinocchio runs go (:func:`~rr4rr_pin.workers.dispatch`: a
        process pool, a ``dask.distributed`` client's executor): a large mix spreads over them, one
        task per call, with the same result. A :class:`Robot` subclass (a robot of its own URDF,
        which its parameters do not rebuild) runs here.
        """
        key = robot.params
        if key not in self._cache:
            if executor != "serial" and type(robot) is Robot and len(self.tasks) > 1:
                calls = [(robot.params, t, self.dt) for t in self.tasks]
                self._cache[key] = tuple(dispatch(_dynamics_of, calls, executor, unit="task"))
            else:
                self._cache[key] = tuple(task_dynamics(robot, t, self.dt) for t in self.tasks)
        return self._cache[key]


def _dynamics_of(params: RobotParams, spec: TaskSpec, dt: float) -> TaskDynamics:
    """One task's dynamics on the robot of ``params`` (a call of :meth:`TaskMix.dynamics`'s dispatch)."""
    return task_dynamics(shared_robot(params), spec, dt)


def load_mix(path: str | Path) -> TaskMix:
    """Read a task mix from a ``.toml``, ``.yaml`` or ``.yml`` file of ``[[task]]`` tables.

    Top-level keys: ``task`` (the list of tasks) and, optionally, ``dt`` [s].

    Raises:
        ParameterError: a missing or unreadable file, no task, an unknown key or an invalid value
            (the message names the task and the key).
    """
    path = file_path(path, "task mix file")
    data = read_table(path, "task mix")
    return TaskMix.from_dict(data if data is not None else {}, str(path))


def single(spec: TaskSpec | None = None, **fields: Any) -> TaskMix:
    """A mix of one task (``single(trajectory="S", T_vert=0.55)``)."""
    return TaskMix((spec if spec is not None else TaskSpec(**fields),))


def as_mix(tasks: TaskMix | TaskSpec | Sequence[TaskSpec]) -> TaskMix:
    """A mix from a mix, one task or a list of tasks."""
    if isinstance(tasks, TaskMix):
        return tasks
    if isinstance(tasks, TaskSpec):
        return TaskMix((tasks,))
    if isinstance(tasks, (str, bytes)) or not isinstance(tasks, Iterable):
        raise ArgumentError(f"tasks must be a TaskMix, a TaskSpec or a list of them, got {shown(tasks)}")
    return TaskMix(tuple(tasks))
