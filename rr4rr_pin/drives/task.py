"""A task through the drives: the robot carrying the rotors, its torques, then the drive cycle.

The robot is rebuilt with the drives' rotors (:func:`~rr4rr_pin.drives.with_drives`),
so the joint torques carry the reflected rotor inertias; a balancing device
tuned for a natural period should be tuned on the same robot
(``LinearSpring.tuned(with_drives(params, drivetrain), T_n)``), whose ``I_eq``
includes the J3 rotor.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..balancing.base import Balancing
from ..checks import expects
from ..robot.model import Robot
from ..robot.params import RobotParams
from ..tasks.simulate import Method, TaskResult, simulate
from ..tasks.trajectories import Trajectory
from .drivetrain import Drivetrain, with_drives
from .energy import DriveCycle, drive_cycle


@dataclass(frozen=True)
class DriveTask:
    """A task simulated through the drives.

    Attributes:
        result: the robot's task result (joint torques with the rotors' armature).
        cycle: the drive cycle (motor torques, powers, energies).
        drivetrain: the drives used.

    """

    result: TaskResult
    cycle: DriveCycle
    drivetrain: Drivetrain


@expects(params=(RobotParams, Robot), trajectory=Trajectory, balancing=Balancing, drivetrain=Drivetrain)
def drive_task(
    params: RobotParams | Robot,
    trajectory: Trajectory,
    balancing: Balancing,
    drivetrain: Drivetrain,
    method: Method = "pinocchio",
) -> DriveTask:
    """Simulate a task on the robot carrying the drives' rotors, then through the drives.

    Args:
        params: the robot (its ``armature`` is replaced by the drives').
        trajectory: the sampled task.
        balancing: the balancing device.
        drivetrain: the drives and driver.
        method: ``"pinocchio"`` or ``"closed_form"``.

    """
    base = params.params if isinstance(params, Robot) else params
    robot = Robot(with_drives(base, drivetrain))
    result = simulate(robot, trajectory, balancing, method)
    tr = trajectory
    return DriveTask(result, drive_cycle(tr.t, tr.theta_d, tr.theta_dd, result.tau, drivetrain), drivetrain)
