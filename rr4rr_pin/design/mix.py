"""A task mix: the weighted pick-and-place tasks a spring is chosen for (Sections 6, 8, 10).

A :class:`TaskSpec` is one task: trajectory S, R (Figs. 7, 13) or user
waypoints, its vertical period ``T_vert`` [s], the stop after each move
``T_stop`` [s], a payload [kg] (one value, or one per move: a payload
schedule, Section 10) and a weight [-]. A :class:`TaskMix` is a list of them,
built in Python or read from a TOML/YAML file with one ``[[task]]`` table per
task::

    [[task]]
    trajectory = "S"
    T_vert = 0.55
    T_stop = 0.165
    payload = 0.5
    weight = 1.0

    [[task]]
    waypoints = [[0.8, 0.1, 0.3], [0.6, -0.2, 0.3], [0.7, 0.0, 0.3]]
    T_vert = 0.7
    payload = [0.0, 1.0]      # one per move

:meth:`TaskMix.dynamics` computes the robot dynamics of every task once
(:class:`~rr4rr_pin.maps.cell.BaseDynamics`, without balancing); a candidate
spring then changes only tau3 (:mod:`rr4rr_pin.design.objectives`).
"""

from __future__ import annotations

import math
import threading
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from ..balancing.base import gravity_moment
from ..errors import ParameterError
from ..files import read_table
from ..maps.cell import BaseDynamics
from ..robot.model import Robot
from ..robot.params import RobotParams
from ..tasks.trajectories import Move, Trajectory, radial_task, sample, square_task, waypoint_task

#: The named trajectories of the paper.
NAMED = ("S", "R")
_FIELDS = ("name", "trajectory", "waypoints", "T_vert", "T_stop", "payload", "weight", "rise")


def _number(name: str, value: Any, low: float = 0.0, strict: bool = False) -> float:
    ok = isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)
    if not ok or not math.isfinite(float(value)) or value < low or (strict and value == low):
        bound = f"> {low:g}" if strict else f">= {low:g}"
        raise ParameterError(f"{name} must be a finite number {bound}, got {value!r}")
    return float(value)


@dataclass(frozen=True)
class TaskSpec:
    """One task of a mix.

    Attributes:
        trajectory: ``"S"``, ``"R"`` or ``"waypoints"``.
        T_vert: duration of each move [s], > 0.
        T_stop: stop after each move [s], >= 0.
        payload: payload [kg], one value, or one per move (a schedule); ``None``
            keeps the robot's ``m_p``.
        weight: weight of the task in the mix [-], > 0 (e.g. its share of the cycles).
        waypoints: ``[[x, y, z(, theta)], ...]`` [m, rad] for ``trajectory = "waypoints"``.
        rise: vertical rise of each move ``h_t`` [m] (default: the paper's 0.2 m).
        name: a label for tables.
    """

    trajectory: str = "S"
    T_vert: float = 1.0
    T_stop: float = 0.0
    payload: float | tuple[float, ...] | None = None
    weight: float = 1.0
    waypoints: tuple[tuple[float, ...], ...] | None = None
    rise: float = 0.2
    name: str = ""

    def __post_init__(self) -> None:
        if self.trajectory not in (*NAMED, "waypoints"):
            raise ParameterError(
                f"trajectory must be one of {[*NAMED, 'waypoints']}, got {self.trajectory!r}"
            )
        _number("T_vert", self.T_vert, strict=True)
        _number("T_stop", self.T_stop)
        _number("weight", self.weight, strict=True)
        _number("rise", self.rise)
        if self.trajectory == "waypoints":
            if self.waypoints is None or len(self.waypoints) < 2:
                raise ParameterError("trajectory 'waypoints' needs waypoints: at least 2 points [x, y, z]")
            for i, p in enumerate(self.waypoints):
                if len(p) not in (3, 4):
                    raise ParameterError(f"waypoint {i} must be [x, y, z] or [x, y, z, theta], got {p!r}")
                for v in p:
                    _number(f"waypoint {i}", v, low=-math.inf)
        elif self.waypoints is not None:
            raise ParameterError(f"waypoints are given but trajectory = {self.trajectory!r}: set 'waypoints'")
        if self.payload is not None:
            values = (self.payload,) if isinstance(self.payload, (int, float)) else tuple(self.payload)
            if not values:
                raise ParameterError("payload must be a mass >= 0 kg or one mass per move, got []")
            for v in values:
                _number("payload", v)
            if len(values) > 1 and len(values) != self.n_moves:
                raise ParameterError(
                    f"a payload schedule needs one mass per move ({self.n_moves} for trajectory "
                    f"{self.trajectory}), got {len(values)}"
                )

    @property
    def n_moves(self) -> int:
        """Number of moves (4 for S, 24 for R, points - 1 for waypoints)."""
        if self.trajectory == "S":
            return 4
        if self.trajectory == "R":
            return 24
        return len(self.waypoints or ()) - 1

    @property
    def label(self) -> str:
        """``name``, or ``S T_vert=0.55 T_stop=0.165 m_p=0.5``."""
        if self.name:
            return self.name
        return f"{self.trajectory} T_vert={self.T_vert:g} T_stop={self.T_stop:g} m_p={self.payload}"

    def payloads(self) -> list[float] | float | None:
        """The payload as :mod:`rr4rr_pin.tasks.trajectories` takes it (one per move or one)."""
        if self.payload is None or isinstance(self.payload, (int, float)):
            return self.payload
        values = [float(v) for v in self.payload]
        return values[0] if len(values) == 1 else values

    def moves(self) -> list[Move]:
        """The moves of the task."""
        payload = self.payloads()
        if self.trajectory == "S":
            return square_task(self.T_vert, self.T_stop, payload, rise=self.rise)
        if self.trajectory == "R":
            if isinstance(payload, list):
                moves = radial_task(self.T_vert, self.T_stop, None, rise=self.rise)
                return [replace(m, payload=p) for m, p in zip(moves, payload, strict=True)]
            return radial_task(self.T_vert, self.T_stop, payload, rise=self.rise)
        return waypoint_task(self.waypoints or (), self.T_vert, self.T_stop, payload, self.rise)

    def sample(self, params: RobotParams, dt: float = 1e-3) -> Trajectory:
        """The sampled task [s, rad], see :func:`rr4rr_pin.tasks.trajectories.sample`."""
        return sample(params, self.moves(), dt=dt, label=self.label)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str = "task") -> TaskSpec:
        """A task from a table of a mix file; unknown keys are an error naming them."""
        if not isinstance(data, Mapping):
            raise ParameterError(f"{where} must be a table, got {type(data).__name__}")
        unknown = sorted(set(data) - set(_FIELDS))
        if unknown:
            raise ParameterError(f"{where}: unknown key(s) {unknown}; valid keys: {list(_FIELDS)}")
        values = dict(data)
        if "waypoints" in values:
            values.setdefault("trajectory", "waypoints")
            values["waypoints"] = tuple(tuple(p) for p in values["waypoints"])
        if isinstance(values.get("payload"), list):
            values["payload"] = tuple(values["payload"])
        try:
            return cls(**values)
        except ParameterError as err:
            raise ParameterError(f"{where}: {err}") from None


@dataclass(frozen=True)
class TaskDynamics:
    """The dynamics of one task without balancing, and what a spring needs of it.

    Attributes:
        spec: the task.
        base: the WB dynamics (torques computed with the payload of each sample).
        gravity: the gravity moment ``m_eq g l3`` at each sample's payload [N m], (N,): EB's moment
            is ``gravity * cos(theta3)``.
        params: the robot with the task's largest payload (what a spring must lift).
    """

    spec: TaskSpec
    base: BaseDynamics
    gravity: np.ndarray
    params: RobotParams

    @property
    def weight(self) -> float:
        """The task's weight in the mix [-]."""
        return self.spec.weight


_LOCAL = threading.local()


def robot_for(params: RobotParams) -> Robot:
    """One :class:`Robot` per parameter set and thread (a Pinocchio ``Data`` is not shared by threads).

    Workers of an executor build their robot once and reuse it.
    """
    robots: dict[RobotParams, Robot] = _LOCAL.__dict__.setdefault("robots", {})
    if params not in robots:
        robots[params] = Robot(params)
    return robots[params]


def task_dynamics(robot: Robot, spec: TaskSpec, dt: float = 1e-3) -> TaskDynamics:
    """The WB dynamics of one task through Pinocchio, stretch by stretch of constant payload."""
    tr = spec.sample(robot.params, dt)
    tau = np.empty_like(tr.theta)
    gravity = np.empty(len(tr.t))
    for mass in np.unique(tr.payload):
        rows = tr.payload == mass
        carrying = robot.with_payload(float(mass))
        tau[rows] = carrying.inverse_dynamics(tr.theta[rows], tr.theta_d[rows], tr.theta_dd[rows])
        gravity[rows] = gravity_moment(carrying.params)
    heaviest = robot.params.with_payload(float(tr.payload.max()))
    base = BaseDynamics(heaviest, tr.t, tau, tr.theta_d, tr.theta[:, 2])
    return TaskDynamics(spec, base, gravity, heaviest)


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
        for i, t in enumerate(self.tasks):
            if not isinstance(t, TaskSpec):
                raise ParameterError(f"task {i} must be a TaskSpec, got {type(t).__name__}")
        _number("dt", self.dt, strict=True)

    @classmethod
    def of(cls, tasks: Iterable[TaskSpec | Mapping[str, Any]], dt: float = 1e-3) -> TaskMix:
        """A mix from tasks or their tables (as in a mix file)."""
        specs = tuple(
            t if isinstance(t, TaskSpec) else TaskSpec.from_dict(t, f"task {i}") for i, t in enumerate(tasks)
        )
        return cls(specs, dt)

    @property
    def weights(self) -> np.ndarray:
        """The weights of the tasks [-], (T,)."""
        return np.array([t.weight for t in self.tasks])

    def dynamics(self, robot: Robot) -> tuple[TaskDynamics, ...]:
        """The WB dynamics of every task, computed once per robot."""
        key = robot.params
        if key not in self._cache:
            self._cache[key] = tuple(task_dynamics(robot, t, self.dt) for t in self.tasks)
        return self._cache[key]


def mean_T_vert(dynamics: Sequence[TaskDynamics]) -> float:
    """The weighted mean ``T_vert`` of a mix [s]: the tuning ``T_n = T_vert`` of the reference springs."""
    w = np.array([d.weight for d in dynamics])
    return float(w @ np.array([d.spec.T_vert for d in dynamics]) / w.sum())


def load_mix(path: str | Path) -> TaskMix:
    """Read a task mix from a ``.toml``, ``.yaml`` or ``.yml`` file of ``[[task]]`` tables.

    Top-level keys: ``task`` (the list of tasks) and, optionally, ``dt`` [s].

    Raises:
        ParameterError: a missing or unreadable file, no task, an unknown key or an invalid value
            (the message names the task and the key).
    """
    path = Path(path)
    data = read_table(path, "task mix")
    if not isinstance(data, dict) or not isinstance(data.get("task"), list) or not data["task"]:
        raise ParameterError(f"{path} must hold at least one [[task]] table (a list 'task' in YAML)")
    unknown = sorted(set(data) - {"task", "dt"})
    if unknown:
        raise ParameterError(f"{path}: unknown top-level key(s) {unknown}; valid keys: ['task', 'dt']")
    try:
        return TaskMix.of(data["task"], dt=data.get("dt", 1e-3))
    except ParameterError as err:
        raise ParameterError(f"{path}: {err}") from None


def single(spec: TaskSpec | None = None, **fields: Any) -> TaskMix:
    """A mix of one task (``single(trajectory="S", T_vert=0.55)``)."""
    return TaskMix((spec if spec is not None else TaskSpec(**fields),))


def as_mix(tasks: TaskMix | TaskSpec | Sequence[TaskSpec]) -> TaskMix:
    """A mix from a mix, one task or a list of tasks."""
    if isinstance(tasks, TaskMix):
        return tasks
    if isinstance(tasks, TaskSpec):
        return TaskMix((tasks,))
    return TaskMix(tuple(tasks))
