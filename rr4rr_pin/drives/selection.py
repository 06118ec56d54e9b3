r"""Motor selection for an axis of the RR-4R-R over a task mix: the rotor changes the dynamics.

A candidate motor's rotor adds ``n^2 J_m`` to the axis (and to ``I_eq`` on
J3, which retunes a spring designed for a natural period), so every candidate
re-runs every task (on its rotor-free dynamics, solved once): :func:`axis_check`
builds that check for one task, and :func:`select_axis_motor` tries the
catalogue over one task or several. A candidate passes if its sizing check
(:mod:`rr4rr_pin.drives.sizing`) passes on every task; among those that pass
it takes

* ``by="size"``: the smallest (by continuous torque, the catalogue's order);
* ``by="energy"``: the one of least weighted-mean supply energy per cycle,

.. math::

    \bar E = \sum_k w_k E_{supply,k}, \qquad \sum_k w_k = 1

(ties: the smaller motor), with :math:`w_k` the shares of the tasks in the mix.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from ..balancing.base import Balancing
from ..checks import choice, integer, shown, vector
from ..errors import ParameterError
from ..robot.params import RobotParams
from ..tasks.trajectories import Trajectory
from .catalogue import Catalogue
from .drivetrain import Drivetrain, with_drives
from .motor import Motor
from .sizing import AxisSizing, size_axes
from .task import LinkDynamics

#: A balancing device for a robot carrying its drives (e.g. ``lambda p: LinearSpring.tuned(p, 1.0)``).
DeviceFactory = Callable[[RobotParams], Balancing]
#: The criteria of :func:`select_axis_motor`.
SELECT_BY = ("size", "energy")


class Tried(NamedTuple):
    """One candidate of a selection.

    Attributes:
        name: the motor's name.
        passes: whether it passes on every task.
        failed: the failed checks on each task (an empty tuple where it passes).
        energy: weighted-mean supply energy per cycle [J]; ``None`` for a motor that fails.
    """

    name: str
    passes: bool
    failed: tuple[tuple[str, ...], ...]
    energy: float | None


@dataclass(frozen=True)
class MotorChoice:
    """The motor selected for an axis, and what was tried.

    Attributes:
        motor: the chosen motor.
        sizing: its sizing on each task, in the order of the tasks.
        energy: its weighted-mean supply energy per cycle [J] (of the whole robot).
        tried: the candidates tried, in the catalogue's order of size.

    For the callers of the one-task selection, ``motor, sizing = choice`` unpacks
    the motor and, with one task, its :class:`AxisSizing` (with several, the tuple).
    """

    motor: Motor
    sizing: tuple[AxisSizing, ...]
    energy: float
    tried: tuple[Tried, ...]

    def __iter__(self) -> Iterator[Any]:
        yield self.motor
        yield self.sizing[0] if len(self.sizing) == 1 else self.sizing

    def to_dict(self) -> dict[str, Any]:
        """The choice as plain data: ``motor`` (its fields), ``supply`` [J per cycle], ``tried``.

        ``tried`` lists every candidate: ``motor`` (its name), ``passes``, ``failed`` (the checks
        it fails on each task) and ``supply`` [J per cycle, ``None`` where it fails).
        """
        return {
            "motor": self.motor.to_dict(),
            "supply": self.energy,
            "tried": [
                {
                    "motor": t.name,
                    "passes": t.passes,
                    "failed": [list(f) for f in t.failed],
                    "supply": t.energy,
                }
                for t in self.tried
            ],
        }


def _axis_run(
    params: RobotParams, trajectory: Trajectory, device: DeviceFactory, drivetrain: Drivetrain, axis: int
) -> Callable[[Motor], tuple[AxisSizing, float]]:
    """The sizing of joint ``axis`` and the supply energy per cycle [J] with a candidate motor.

    The task's rotor-free dynamics are solved at the first candidate and shared by the
    others (:class:`~rr4rr_pin.drives.task.LinkDynamics`: :func:`drive_task`'s operations).
    """
    integer(axis, "axis", 0, 3)
    shared: list[LinkDynamics] = []

    def run(motor: Motor) -> tuple[AxisSizing, float]:
        if not shared:
            shared.append(LinkDynamics(params, trajectory))
        candidate = drivetrain.with_drive(axis, drivetrain.drives[axis].with_motor(motor))
        task = shared[0].drive_task(device(with_drives(params, candidate)), candidate)
        return size_axes(task.cycle, candidate)[axis], task.cycle.energy.supply

    return run


def axis_check(
    params: RobotParams, trajectory: Trajectory, device: DeviceFactory, drivetrain: Drivetrain, axis: int
) -> Callable[[Motor], AxisSizing]:
    """The sizing of joint ``axis`` (0..3) on the task with a candidate motor in its drive.

    Args:
        params: the robot.
        trajectory: the sampled task.
        device: builds the balancing device on the robot with the candidate's rotors.
        drivetrain: the other drives, and the gear and friction of this axis.
        axis: the joint, 0..3 for J1..J4.

    """
    run = _axis_run(params, trajectory, device, drivetrain, axis)
    return lambda motor: run(motor)[0]


def _tasks(trajectories: Trajectory | Sequence[Trajectory]) -> list[Trajectory]:
    if isinstance(trajectories, Trajectory):
        return [trajectories]
    tasks = list(trajectories) if isinstance(trajectories, (list, tuple)) else []
    if not tasks or not all(isinstance(t, Trajectory) for t in tasks):
        raise ParameterError(
            f"trajectories must be a Trajectory or a non-empty list of them, got {shown(trajectories)}"
        )
    return tasks


def _shares(weights: Sequence[float] | None, n: int) -> list[float]:
    if weights is None:
        return [1.0 / n] * n
    given = weights.tolist() if hasattr(weights, "tolist") else weights  # a numpy array too
    w = vector(list(given) if isinstance(given, tuple) else given, "weights", n, 0.0)
    total = sum(w)
    if total <= 0.0:
        raise ParameterError(f"weights must not all be 0, got {shown(weights)}")
    return [v / total for v in w]


def _failures(tried: Sequence[Tried], labels: Sequence[str]) -> str:
    def one(t: Tried) -> str:
        if len(labels) == 1:
            return f"{t.name}: {', '.join(t.failed[0]) or 'ok'}"
        parts = (f"{label} {', '.join(f) or 'ok'}" for label, f in zip(labels, t.failed, strict=True))
        return f"{t.name}: " + " | ".join(parts)

    return "; ".join(one(t) for t in tried)


def select_axis_motor(
    params: RobotParams,
    trajectories: Trajectory | Sequence[Trajectory],
    device: DeviceFactory,
    drivetrain: Drivetrain,
    axis: int,
    catalogue: Catalogue,
    by: str = "size",
    weights: Sequence[float] | None = None,
) -> MotorChoice:
    """The motor of ``catalogue`` for joint ``axis`` that passes on every task (module docstring).

    Args:
        params: the robot.
        trajectories: the sampled task, or the tasks of a mix.
        device: builds the balancing device on the robot with a candidate's rotors.
        drivetrain: the other drives, and the gear and friction of this axis.
        axis: the joint, 0..3 for J1..J4.
        catalogue: the candidate motors.
        by: ``"size"`` (the smallest that passes) or ``"energy"`` (the least weighted-mean
            supply energy per cycle among those that pass; ties: the smaller).
        weights: the shares of the tasks [-], >= 0, normalized (default: equal).

    Returns:
        The :class:`MotorChoice`; ``motor, sizing = select_axis_motor(...)`` still unpacks.

    Raises:
        ParameterError: an invalid argument, or no motor passes on every task (the message
            gives each motor's failed checks per task).
    """
    tasks = _tasks(trajectories)
    shares = _shares(weights, len(tasks))
    choice(by, "by", SELECT_BY)
    runs = [_axis_run(params, task, device, drivetrain, axis) for task in tasks]
    tried: list[Tried] = []
    passing: list[tuple[Motor, tuple[AxisSizing, ...], float]] = []
    for motor in catalogue.by_size():
        results = [run(motor) for run in runs]
        sizing = tuple(s for s, _ in results)
        passes = all(s.passes for s in sizing)
        energy = sum(w * e for w, (_, e) in zip(shares, results, strict=True)) if passes else None
        tried.append(Tried(motor.name, passes, tuple(tuple(s.failed) for s in sizing), energy))
        if energy is not None:
            passing.append((motor, sizing, energy))
            if by == "size":
                break
    if not passing:
        labels = [f"task {k + 1}" + (f" ({t.label})" if t.label else "") for k, t in enumerate(tasks)]
        raise ParameterError(
            f"no motor of catalogue {catalogue.name!r} passes on J{axis + 1}"
            + (f" over {len(tasks)} tasks" if len(tasks) > 1 else "")
            + ": "
            + _failures(tried, labels)
        )
    best = min(passing, key=lambda c: (c[2], c[0].size)) if by == "energy" else passing[0]
    return MotorChoice(best[0], best[1], best[2], tuple(tried))
