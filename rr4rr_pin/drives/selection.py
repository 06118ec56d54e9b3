"""Motor selection for an axis of the RR-4R-R on a task: the rotor changes the dynamics.

A candidate motor's rotor adds ``n^2 J_m`` to the axis (and to ``I_eq`` on
J3, which retunes a spring designed for a natural period), so every candidate
re-runs the task: :func:`axis_check` builds that check, and
:func:`~rr4rr_pin.drives.catalogue.select_motor` tries the catalogue with it.
"""

from __future__ import annotations

from collections.abc import Callable

from ..balancing.base import Balancing
from ..robot.params import RobotParams
from ..tasks.trajectories import Trajectory
from .catalogue import Catalogue, select_motor
from .drivetrain import Drivetrain, with_drives
from .motor import Motor
from .sizing import AxisSizing, size_axes
from .task import drive_task

#: A balancing device for a robot carrying its drives (e.g. ``lambda p: LinearSpring.tuned(p, 1.0)``).
DeviceFactory = Callable[[RobotParams], Balancing]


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

    def check(motor: Motor) -> AxisSizing:
        candidate = drivetrain.with_drive(axis, drivetrain.drives[axis].with_motor(motor))
        run = drive_task(params, trajectory, device(with_drives(params, candidate)), candidate)
        return size_axes(run.cycle, candidate)[axis]

    return check


def select_axis_motor(
    params: RobotParams,
    trajectory: Trajectory,
    device: DeviceFactory,
    drivetrain: Drivetrain,
    axis: int,
    catalogue: Catalogue,
) -> tuple[Motor, AxisSizing]:
    """The smallest motor of ``catalogue`` that passes on joint ``axis`` (see :func:`axis_check`)."""
    return select_motor(catalogue, axis_check(params, trajectory, device, drivetrain, axis))
