"""Every task of a mix through the drives: joules per cycle, sizing, their weighted means.

:func:`drive_mix` runs :func:`~rr4rr_pin.drives.task.drive_task` on each task
of a :class:`~rr4rr_pin.tasks.mix.TaskMix` with one robot, one device and one
drivetrain. A :class:`DriveMixRun` holds each task's drive cycle and sizing
and the supply energy per cycle weighted by the tasks' shares [J]; an axis
passes the mix when it passes on every task.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..balancing.base import Balancing
from ..checks import expects
from ..robot.params import RobotParams
from ..tasks.mix import TaskMix
from ..tasks.simulate import Method
from ..tasks.spec import TaskSpec
from .drivetrain import Drivetrain
from .energy import DriveCycle
from .sizing import AxisSizing, size_axes
from .summary import cycle_summary
from .task import drive_task


@dataclass(frozen=True)
class DriveRun:
    """One task of a mix through the drives.

    Attributes:
        spec: the task.
        share: its share of the cycles [-].
        cycle: the drive cycle (torques, powers, energies).
        sizing: one :class:`~rr4rr_pin.drives.sizing.AxisSizing` per joint J1..J4.
    """

    spec: TaskSpec
    share: float
    cycle: DriveCycle
    sizing: tuple[AxisSizing, ...]


@dataclass(frozen=True)
class DriveMixRun:
    """A device and a drivetrain on every task of a mix (module docstring).

    Attributes:
        runs: one per task, in the mix's order.
        device: the balancing device.
        drivetrain: the drives and driver.
    """

    runs: tuple[DriveRun, ...]
    device: Balancing
    drivetrain: Drivetrain

    @property
    def supply(self) -> float:
        """The supply energy per cycle, weighted by the tasks' shares [J]."""
        return float(sum(r.share * r.cycle.energy.supply for r in self.runs))

    @property
    def passes(self) -> tuple[bool, bool, bool, bool]:
        """Whether each axis J1..J4 passes its sizing checks on every task."""
        a, b, c, d = (all(r.sizing[j].passes for r in self.runs) for j in range(4))
        return (a, b, c, d)

    def to_dict(self) -> dict[str, Any]:
        """``tasks`` (each with its :func:`.summary.cycle_summary`), the mean ``supply``, ``passes``."""
        tasks = [
            {"name": r.spec.label, "trajectory": r.spec.trajectory, "weight": r.spec.weight, "share": r.share}
            | {"T_vert": r.spec.T_vert, "T_stop": r.spec.T_stop}
            | cycle_summary(r.cycle, r.sizing, self.drivetrain)
            for r in self.runs
        ]
        return {"tasks": tasks, "supply": self.supply, "passes": list(self.passes)}


@expects(params=RobotParams, mix=TaskMix, device=Balancing, drivetrain=Drivetrain)
def drive_mix(
    params: RobotParams, mix: TaskMix, device: Balancing, drivetrain: Drivetrain, method: Method = "pinocchio"
) -> DriveMixRun:
    """Every task of ``mix`` on the robot carrying the drives' rotors, then through the drives.

    Args:
        params: the robot (its ``armature`` is replaced by the drives').
        mix: the tasks and the step.
        device: the balancing device (tune it on ``with_drives(params, drivetrain)``).
        drivetrain: the drives and driver.
        method: ``"pinocchio"`` or ``"closed_form"``.
    """
    runs = []
    for spec, share in zip(mix.tasks, mix.shares, strict=True):
        run = drive_task(params, spec.sample(params, mix.dt), device, drivetrain, method)
        runs.append(DriveRun(spec, float(share), run.cycle, tuple(size_axes(run.cycle, drivetrain))))
    return DriveMixRun(tuple(runs), device, drivetrain)
