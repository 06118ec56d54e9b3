"""One task in words: its kind, periods, payload, geometry and weight (Sections 6, 8-10).

A :class:`TaskSpec` says what a pick-and-place task is: a kind of the
registry (:data:`~rr4rr_pin.tasks.registry.TASKS`: the square S, the radial
star R, or waypoints), the vertical period ``T_vert`` [s], the stop after
each move ``T_stop`` [s], the payload [kg] (one value, or one per move: a
schedule, Section 10), the rise ``h_t`` [m], optionally the centre C and size
d of S or R [m], and a weight in a mix [-]. Its moves are built for a robot
(:meth:`TaskSpec.moves`): C and d default to
:func:`~rr4rr_pin.tasks.trajectories.task_frame` of that robot, the one owner
of a task's geometry. It is the ``[[task]]`` table of mix and design files::

    [[task]]
    trajectory = "S"          # S, R or waypoints
    T_vert = 0.55             # [s]
    T_stop = 0.165            # [s]
    payload = 0.5             # [kg], or one per move: [0.0, 1.0, 0.0, 1.0]
    centre = [0.75, 0.0, 0.3] # [m], optional (default: the paper's C scaled to the robot)
    size = 0.2                # [m], optional
    weight = 7                # [-], a share of the cycles once normalized over the mix

    [[task]]
    waypoints = [[0.8, 0.1, 0.3], [0.6, -0.2, 0.3, 0.5]]   # [x, y, z] or [x, y, z, theta] [m, rad]
    T_vert = 0.7
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

from ..checks import real, shown, table, text, vector
from ..errors import ParameterError
from ..robot.params import RobotParams
from ..tables import read_table, read_text
from .registry import TASKS, task_kind
from .trajectories import MAX_ANGLE, MAX_LENGTH, RISE, Move, Trajectory, sample, task_frame

#: The largest duration of a task's move, T_vert [s], and of a stop after it, T_stop [s].
MAX_PERIOD = 100.0
MAX_STOP = 1000.0
#: The largest payload [kg].
MAX_PAYLOAD = 1000.0
#: The largest weight of a task in a mix [-].
MAX_WEIGHT = 1e9
#: The order of a ``[[task]]`` table's keys as :meth:`TaskSpec.to_dict` writes them.
_ORDER: tuple[str, ...] = ("name", "trajectory", "waypoints", "T_vert", "T_stop", "payload", "rise")
_ORDER += ("centre", "size", "weight")


@dataclass(frozen=True)
class TaskSpec:
    """One task (module docstring).

    Attributes:
        trajectory: a kind of :data:`~rr4rr_pin.tasks.registry.TASKS`: ``"S"``, ``"R"`` or
            ``"waypoints"``.
        T_vert: duration of each move [s], > 0.
        T_stop: stop after each move [s], >= 0.
        payload: payload [kg], one value, or one per move (a schedule); ``None`` keeps the robot's
            ``m_p``.
        weight: weight of the task in a mix [-], > 0 (its share once normalized).
        waypoints: ``[[x, y, z(, theta)], ...]`` [m, rad] for ``trajectory = "waypoints"``.
        rise: vertical rise of each move ``h_t`` [m].
        name: a label for tables.
        centre: the centre C of S or R ``(x, y, z)`` [m]; ``None``: the robot's default.
        size: the half side of S, the radius of R [m]; ``None``: the robot's default.

    Raises:
        ParameterError: an unknown kind, a value out of range, waypoints with S or R, a centre with
            waypoints, or a schedule with another number of masses than moves.
    """

    trajectory: str = "S"
    T_vert: float = 1.0
    T_stop: float = 0.0
    payload: float | tuple[float, ...] | None = None
    weight: float = 1.0
    waypoints: tuple[tuple[float, ...], ...] | None = None
    rise: float = RISE
    name: str = ""
    centre: tuple[float, float, float] | None = None
    size: float | None = None

    def __post_init__(self) -> None:
        kind = task_kind(self.trajectory)
        real(self.T_vert, "T_vert", 0.0, MAX_PERIOD, low_open=True, unit="s")
        real(self.T_stop, "T_stop", 0.0, MAX_STOP, unit="s")
        real(self.weight, "weight", 0.0, MAX_WEIGHT, low_open=True)
        real(self.rise, "rise", 0.0, MAX_LENGTH, unit="m")
        if not isinstance(self.name, str) or len(self.name) > 200:
            raise ParameterError(f"name must be a string of at most 200 characters, got {shown(self.name)}")
        if kind.named:
            if self.waypoints is not None:
                raise ParameterError(
                    f"waypoints are given but trajectory = {self.trajectory!r}: set 'waypoints'"
                )
        else:
            self._check_waypoints()
            for key in ("centre", "size"):
                if getattr(self, key) is not None:
                    raise ParameterError(f"{key} places S and R; waypoints are given as points [m]")
        if self.centre is not None:
            vector(self.centre, "centre", 3, -MAX_LENGTH, MAX_LENGTH, unit="m")
        if self.size is not None:
            real(self.size, "size", 0.0, MAX_LENGTH, low_open=True, unit="m")
        if self.payload is not None:
            values = (self.payload,) if not isinstance(self.payload, tuple) else self.payload
            if not values:
                raise ParameterError("payload must be a mass >= 0 kg or one mass per move, got []")
            for v in values:
                real(v, "payload", 0.0, MAX_PAYLOAD, unit="kg")
            if len(values) > 1 and len(values) != self.n_moves:
                raise ParameterError(
                    f"a payload schedule needs one mass per move ({self.n_moves} for trajectory "
                    f"{self.trajectory}), got {len(values)}"
                )

    def _check_waypoints(self) -> None:
        points = self.waypoints
        if points is None or not isinstance(points, tuple) or len(points) < 2:
            raise ParameterError("trajectory 'waypoints' needs waypoints: at least 2 points [x, y, z]")
        for i, p in enumerate(points):
            if not isinstance(p, tuple) or len(p) not in (3, 4):
                raise ParameterError(f"waypoint {i} must be [x, y, z] or [x, y, z, theta], got {shown(p)}")
            for axis, v in zip("xyz", p[:3], strict=False):
                real(v, f"waypoint {i} {axis}", -MAX_LENGTH, MAX_LENGTH, unit="m")
            if len(p) == 4:
                real(p[3], f"waypoint {i} theta (radians, not degrees)", -MAX_ANGLE, MAX_ANGLE, unit="rad")

    @property
    def n_moves(self) -> int:
        """Number of moves (4 for S, 24 for R, points - 1 for waypoints)."""
        return TASKS[self.trajectory].moves_of(self)

    @property
    def duration(self) -> float:
        """Cycle time [s]."""
        return TASKS[self.trajectory].duration(self)

    @property
    def label(self) -> str:
        """``name``, or ``S, T_vert 0.55 s, T_stop 0.165 s`` (and ``, payload 0.5 kg`` when it has one)."""
        if self.name:
            return self.name
        text = f"{self.trajectory}, T_vert {self.T_vert:g} s, T_stop {self.T_stop:g} s"
        if self.payload is None:
            return text
        masses = self.payload if isinstance(self.payload, tuple) else (self.payload,)
        return text + f", payload {'/'.join(f'{m:g}' for m in masses)} kg"

    def payloads(self) -> list[float] | float | None:
        """The payload as :mod:`rr4rr_pin.tasks.trajectories` takes it (one per move or one) [kg]."""
        if self.payload is None or not isinstance(self.payload, tuple):
            return None if self.payload is None else float(self.payload)
        values = [float(v) for v in self.payload]
        return values[0] if len(values) == 1 else values

    def geometry(self, params: RobotParams | None = None) -> tuple[tuple[float, float, float], float] | None:
        """The centre C and size d [m] of S or R on the robot ``params`` (``None`` for waypoints)."""
        if not TASKS[self.trajectory].named:
            return None
        return task_frame(params, self.centre, self.size, self.rise)

    def moves(self, params: RobotParams | None = None) -> list[Move]:
        """The moves of the task for the robot ``params`` (default: the paper's), by its kind."""
        return TASKS[self.trajectory].build(self, params if params is not None else RobotParams())

    def sample(self, params: RobotParams, dt: float = 1e-3, **options: Any) -> Trajectory:
        """The sampled task [s, rad] on the robot ``params`` (see :func:`~.trajectories.sample`)."""
        return sample(params, self.moves(params), dt=dt, label=self.label, **options)

    def to_dict(self) -> dict[str, Any]:
        """The ``[[task]]`` table of the task: its kind and periods, and every field not at its default."""
        defaults = {f.name: f.default for f in fields(self)}
        out: dict[str, Any] = {}
        for name in _ORDER:
            value = getattr(self, name)
            if name == "trajectory" and self.waypoints is not None:
                continue  # implied by the points
            if name in ("trajectory", "T_vert", "T_stop") or value != defaults[name]:
                out[name] = _plain(value)
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str = "task") -> TaskSpec:
        """A task from a ``[[task]]`` table; unknown keys are an error naming them.

        Raises:
            ParameterError: prefixed with ``where`` (e.g. ``"task 2"``).
        """
        values = table(data, where, [f.name for f in fields(cls)])
        try:
            if "waypoints" in values:
                values.setdefault("trajectory", "waypoints")
                values["waypoints"] = _points(values["waypoints"])
            for key in ("payload", "centre"):
                if isinstance(values.get(key), list):
                    values[key] = tuple(values[key])
            if "name" in values:
                text(values["name"], "name")
            return cls(**values)
        except ParameterError as err:
            raise ParameterError(f"{where}: {err}") from None


def _points(value: Any) -> tuple[tuple[Any, ...], ...]:
    if not isinstance(value, (list, tuple)) or not all(isinstance(p, (list, tuple)) for p in value):
        raise ParameterError(
            "waypoints must be a list of points [[x, y, z], ...] [m] (theta [rad] optional), "
            f"got {shown(value)}"
        )
    return tuple(tuple(p) for p in value)


def _plain(value: Any) -> Any:
    """Tuples as lists (for TOML/YAML), the rest as it is."""
    if isinstance(value, tuple):
        return [_plain(v) for v in value]
    return value


def load_waypoints(path: str | Path) -> tuple[tuple[float, ...], ...]:
    """The waypoints of a file: a CSV of rows ``x, y, z[, theta]`` [m, rad], or TOML/YAML ``waypoints``.

    A CSV may have a header line (``x_m,y_m,z_m,theta_rad``) before its first row; lines
    starting with ``#`` are comments. A TOML or YAML file holds ``waypoints = [[x, y, z], ...]``.

    Raises:
        ParameterError: a missing, too large or unreadable file, or rows that are not 3 or 4
            numbers (the message names the file and the row).
    """
    p = Path(path)
    if p.suffix.lower() != ".csv":
        data = table(read_table(p, "waypoints") or {}, str(p), ("waypoints",))
        if "waypoints" not in data:
            raise ParameterError(f"{p} must hold waypoints = [[x, y, z], ...] [m]")
        return _points(data["waypoints"])
    text_ = read_text(p, "waypoints")
    rows: list[tuple[float, ...]] = []
    header = False
    for number, line in enumerate(text_.splitlines(), start=1):
        cells = [c.strip() for c in line.split(",")]
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        try:
            values = tuple(float(c) for c in cells)
        except ValueError:
            if not rows and not header:
                header = True  # a header line, before the first row
                continue
            raise ParameterError(
                f"{p}: line {number} must be 3 or 4 numbers x, y, z[, theta], got {shown(line)}"
            ) from None
        if len(values) not in (3, 4):
            raise ParameterError(
                f"{p}: line {number} must be 3 or 4 numbers x, y, z[, theta], got {shown(line)}"
            )
        rows.append(values)
    return tuple(rows)
