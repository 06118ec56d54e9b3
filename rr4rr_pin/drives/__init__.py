"""Drives: motors, gears, friction, drivers; the energy of a cycle in joules and motor sizing.

The paper measures energy by ICE (Eq. 48), independent of motors. This
subpackage turns the joint torques of a task into motor torques, electrical
power and the energy drawn from the supply, with an exact energy balance,
and checks motors against a cycle or a task mix. Every drive class writes
and reads its plain-data form (``to_dict`` / ``from_dict``, an exact round
trip); :mod:`~rr4rr_pin.drives.summary` gives a cycle's results as JSON-ready data.
"""

from .catalogue import Catalogue, combine, example_catalogue, load_catalogue, select_motor
from .chain import chain_cycle
from .drive import Drive
from .driver import MODES, Driver
from .drivetrain import Drivetrain, example_drivetrain, load_drivetrain, with_drives
from .energy import CycleEnergy, DriveCycle, axes_cycle, drive_cycle
from .friction import Friction
from .metrics import copper_metric, register_drive_metrics, supply_metric
from .motor import Motor
from .natural import DampedResponse, damped_vibration, sustain_natural_motion
from .selection import MotorChoice, axis_check, select_axis_motor
from .sizing import AxisSizing, size_axes
from .summary import cycle_summary, summary_units, year_summary
from .task import DriveTask, drive_task
from .year import LineYear, cycles_per_year

__all__ = [
    "MODES",
    "AxisSizing",
    "Catalogue",
    "CycleEnergy",
    "DampedResponse",
    "Drive",
    "DriveCycle",
    "DriveTask",
    "Driver",
    "Drivetrain",
    "Friction",
    "LineYear",
    "Motor",
    "MotorChoice",
    "axes_cycle",
    "axis_check",
    "chain_cycle",
    "combine",
    "copper_metric",
    "cycle_summary",
    "cycles_per_year",
    "damped_vibration",
    "drive_cycle",
    "drive_task",
    "example_catalogue",
    "example_drivetrain",
    "load_catalogue",
    "load_drivetrain",
    "register_drive_metrics",
    "select_axis_motor",
    "select_motor",
    "size_axes",
    "summary_units",
    "supply_metric",
    "sustain_natural_motion",
    "with_drives",
    "year_summary",
]
