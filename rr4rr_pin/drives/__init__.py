"""Drives: motors, gears, friction, drivers; the energy of a cycle in joules and motor sizing.

The paper measures energy by ICE (Eq. 48), independent of motors. This
subpackage turns the joint torques of a task into motor torques, electrical
power and the energy drawn from the supply, with an exact energy balance,
and checks motors against a cycle.
"""

from .drive import Drive
from .driver import MODES, Driver
from .drivetrain import Drivetrain, with_drives
from .energy import CycleEnergy, DriveCycle, drive_cycle
from .friction import Friction
from .motor import Motor
from .sizing import AxisSizing, size_axes
from .task import DriveTask, drive_task

__all__ = [
    "MODES",
    "AxisSizing",
    "CycleEnergy",
    "Drive",
    "DriveCycle",
    "DriveTask",
    "Driver",
    "Drivetrain",
    "Friction",
    "Motor",
    "drive_cycle",
    "drive_task",
    "size_axes",
    "with_drives",
]
