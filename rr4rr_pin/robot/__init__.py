"""The RR-4R-R: parameters, URDF, Pinocchio model, closed-form kinematics and dynamics, workspace."""

from .closed_form import DynamicConstants, constants, gravity_torque, tau3_simplified, torques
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
from .params import RobotParams
from .urdf import loop_description, urdf_text, write_urdf
from .workspace import Workspace, rr4rr_workspace, scara_workspace, vertical_section, workspace_volume

__all__ = [
    "DynamicConstants",
    "NearSingularWarning",
    "Robot",
    "RobotParams",
    "Workspace",
    "check_joint_limits",
    "constants",
    "fk",
    "gravity_torque",
    "ik",
    "jacobian",
    "jacobian_derivative",
    "loop_description",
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
