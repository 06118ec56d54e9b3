"""rr4rr_pin: dynamics and natural motion of the RR-4R-R robot on Pinocchio.

Reference: L. Bruzzone, M. Verotti, P. Fanghella, "Dynamic model and
performance assessment of the natural motion of a SCARA-like manipulator in
pick-and-place tasks". Corrections to printed equations: ``docs/errata.md``.
"""

from importlib.metadata import PackageNotFoundError, version

from .closed_form import DynamicConstants, constants, gravity_torque, tau3_simplified, torques
from .errors import JointLimitError, ParameterError, Rr4rrError, ShapeError, UnreachableError
from .indexes import change_pct, ice, ice_per_actuator, mechanical_power, percent_of, tau3_max
from .kinematics import (
    NearSingularWarning,
    check_joint_limits,
    fk,
    ik,
    jacobian,
    jacobian_derivative,
    vertical_range,
)
from .model import Robot
from .natural_motion import (
    FreeResponse,
    LockedFourBar,
    free_vibration,
    natural_period,
    period_vs_payload,
    static_equilibrium,
)
from .params import RobotParams
from .springs import Balancing, ExactBalancing, LinearSpring, TorsionalSpring, WithoutBalancing
from .tasks import TaskResult, simplified_tau3, simulate
from .trajectories import Move, Trajectory, radial_task, sample, square_task, waypoint_task
from .urdf import urdf_text, write_urdf
from .workspace import Workspace, rr4rr_workspace, scara_workspace, vertical_section, workspace_volume

try:
    __version__ = version("rr4rr_pin")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0+unknown"

__all__ = [
    "Balancing",
    "DynamicConstants",
    "ExactBalancing",
    "FreeResponse",
    "LinearSpring",
    "LockedFourBar",
    "Move",
    "TaskResult",
    "TorsionalSpring",
    "Trajectory",
    "WithoutBalancing",
    "change_pct",
    "free_vibration",
    "ice",
    "ice_per_actuator",
    "jacobian_derivative",
    "mechanical_power",
    "natural_period",
    "percent_of",
    "period_vs_payload",
    "radial_task",
    "sample",
    "simplified_tau3",
    "simulate",
    "square_task",
    "static_equilibrium",
    "tau3_max",
    "waypoint_task",
    "JointLimitError",
    "NearSingularWarning",
    "ParameterError",
    "Robot",
    "RobotParams",
    "Rr4rrError",
    "ShapeError",
    "UnreachableError",
    "Workspace",
    "__version__",
    "check_joint_limits",
    "constants",
    "fk",
    "gravity_torque",
    "ik",
    "jacobian",
    "rr4rr_workspace",
    "scara_workspace",
    "tau3_simplified",
    "torques",
    "urdf_text",
    "vertical_range",
    "vertical_section",
    "workspace_volume",
    "write_urdf",
]
