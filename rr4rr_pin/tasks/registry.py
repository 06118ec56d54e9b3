"""The kinds of task, declared once: every choice list, map axis and file reads this registry.

``TASKS`` maps a kind's name to its :class:`TaskKind`: the square S (Fig. 7),
the radial star R (Fig. 13) and a user's waypoints. A kind knows how many
moves a task of it has, and builds its moves for a given robot
(:meth:`TaskKind.build`, the geometry from
:func:`~rr4rr_pin.tasks.trajectories.task_frame`): so ``"S"`` is one square
for a robot in Python, in every command, in mix files and design files. The
CLI's ``--trajectory`` choices and the design maps' ``trajectory`` axis read
:data:`NAMED` (the kinds fixed by ``T_vert``, ``T_stop`` and the robot).
Adding a kind is one entry here.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..checks import lookup, shown
from ..errors import ParameterError
from ..robot.params import RobotParams
from .trajectories import RADIAL_DIRECTIONS, Move, radial_task, square_task, waypoint_task

if TYPE_CHECKING:
    from .spec import TaskSpec


def _square(spec: TaskSpec, params: RobotParams) -> list[Move]:
    return square_task(
        spec.T_vert, spec.T_stop, spec.payloads(), spec.size, spec.centre, spec.rise, params=params
    )


def _radial(spec: TaskSpec, params: RobotParams) -> list[Move]:
    return radial_task(
        spec.T_vert, spec.T_stop, spec.payloads(), spec.size, spec.centre, spec.rise, params=params
    )


def _waypoints(spec: TaskSpec, params: RobotParams) -> list[Move]:
    return waypoint_task(spec.waypoints or (), spec.T_vert, spec.T_stop, spec.payloads(), spec.rise)


@dataclass(frozen=True)
class TaskKind:
    """One kind of task of the registry.

    Attributes:
        name: the key of :data:`TASKS` (``"S"``), as files and commands write it.
        title: what it is, in words.
        figure: where the paper shows it (``"Fig. 7"``; empty for a user's kind).
        named: whether a task of this kind is fixed by ``T_vert``, ``T_stop`` and the robot (S, R:
            a design map's scenario); ``False`` for a kind that needs its points (waypoints).
        builder: ``(spec, params) -> moves``.
        moves_of: ``(spec) -> number of moves``.
        stops_of: ``(spec) -> number of stops`` per cycle (the moves a stop follows).
    """

    name: str
    title: str
    figure: str
    named: bool
    builder: Callable[[TaskSpec, RobotParams], list[Move]]
    moves_of: Callable[[TaskSpec], int]
    stops_of: Callable[[TaskSpec], int]

    def build(self, spec: TaskSpec, params: RobotParams) -> list[Move]:
        """The moves of ``spec`` for the robot ``params`` (geometry from :func:`task_frame`)."""
        return self.builder(spec, params)

    def duration(self, spec: TaskSpec) -> float:
        """The cycle time of a task of this kind [s]: ``moves T_vert + stops T_stop``."""
        return self.moves_of(spec) * spec.T_vert + self.stops_of(spec) * spec.T_stop


def _points(spec: TaskSpec) -> int:
    return len(spec.waypoints or ()) - 1


TASKS: dict[str, TaskKind] = {
    k.name: k
    for k in (
        TaskKind("S", "square A1 A2 A3 A4 A1", "Fig. 7", True, _square, lambda s: 4, lambda s: 4),
        TaskKind(
            "R",
            f"radial star C B_i C in {RADIAL_DIRECTIONS} directions",
            "Fig. 13",
            True,
            _radial,
            lambda s: 2 * RADIAL_DIRECTIONS,
            lambda s: RADIAL_DIRECTIONS,
        ),
        TaskKind("waypoints", "a user's waypoints", "", False, _waypoints, _points, _points),
    )
}

#: The names of every kind of task, in order.
KINDS = tuple(TASKS)
#: The kinds fixed by T_vert, T_stop and the robot (the CLI's ``--trajectory``, a map's axis).
NAMED = tuple(name for name, kind in TASKS.items() if kind.named)


def task_kind(name: str) -> TaskKind:
    """The registry entry of ``name``; a :class:`ParameterError` listing the valid names."""
    return lookup(TASKS, name, "trajectory")


def check_named(names: Sequence[str], what: str = "trajectories") -> tuple[str, ...]:
    """Refuse a list of kinds that is empty, repeats one, or holds one that is not :data:`NAMED`.

    Raises:
        ParameterError: naming the value and the valid names.
    """
    if isinstance(names, str) or not len(names):
        raise ParameterError(f"{what} must be a non-empty list of {list(NAMED)}, got {shown(names)}")
    for name in names:
        if name not in NAMED:
            raise ParameterError(f"trajectory must be one of {list(NAMED)}, got {shown(name)}")
    if len(set(names)) != len(names):
        raise ParameterError(f"{what} must be distinct, got {list(names)}")
    return tuple(names)
