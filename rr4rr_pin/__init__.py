"""rr4rr_pin: dynamics and natural motion of the RR-4R-R robot on Pinocchio.

Reference: L. Bruzzone, M. Verotti, P. Fanghella, "Dynamic model and
performance assessment of the natural motion of a SCARA-like manipulator in
pick-and-place tasks". Corrections to printed equations: ``docs/errata.md``.
"""

from importlib.metadata import PackageNotFoundError, version

from .closed_form import DynamicConstants, constants, gravity_torque, tau3_simplified, torques
from .errors import JointLimitError, ParameterError, Rr4rrError, ShapeError, UnreachableError
from .kinematics import NearSingularWarning, check_joint_limits, fk, ik, jacobian, vertical_range
from .model import Robot
from .params import RobotParams
from .urdf import urdf_text, write_urdf
from .workspace import Workspace, rr4rr_workspace, scara_workspace, vertical_section, workspace_volume

try:
    __version__ = version("rr4rr_pin")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0+unknown"

__all__ = [
    "DynamicConstants",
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
