"""A task through the drives: the robot carrying the rotors, its torques, then the drive cycle.

The robot is rebuilt with the drives' rotors (:func:`~rr4rr_pin.drives.with_drives`),
so the joint torques carry the reflected rotor inertias; a balancing device
tuned for a natural period should be tuned on the same robot
(``LinearSpring.tuned(with_drives(params, drivetrain), T_n)``), whose ``I_eq``
includes the J3 rotor.

A drive changes the robot only by that armature, which Pinocchio's RNEA adds
to the tree torques as ``J_r a`` after the links' own: :class:`LinkDynamics`
computes a task's tree state and rotor-free tree torques once, and then runs
any drivetrain and device on them with the very operations of
:func:`drive_task` (``tests/test_drive_energy.py`` holds the two equal to
1e-12 relative; with Pinocchio 4.1 they are bitwise equal).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..balancing.base import Balancing
from ..checks import expects
from ..robot.model import Robot
from ..robot.params import RobotParams
from ..robot.urdf import ACTUATED_JOINTS
from ..tasks.simulate import Method, TaskResult, simulate, task_result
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


@dataclass(frozen=True)
class _Stretch:
    """The rows of one payload of a task: their tree accelerations, rotor-free tree torques, projection."""

    mass: float
    rows: slice | np.ndarray
    theta3: np.ndarray
    a: np.ndarray
    tau_tree: np.ndarray
    selection: np.ndarray


class LinkDynamics:
    """A task's link dynamics (the robot without rotors), once, for every drivetrain and device.

    :meth:`drive_task` is :func:`drive_task` (``method="pinocchio"``) on the same robot
    and task, through the same operations: per payload stretch, the tree torques of
    the robot carrying the drives' rotors are the rotor-free ones plus ``J_r a`` on
    the actuated joints (what Pinocchio's RNEA adds to them), projected by the same
    selection matrix, plus the device's moment on tau3; then the drive cycle. A
    chain without a verified affine map, or torques that are not finite, take the
    reference path itself.

    Args:
        params: the robot (its ``armature`` is replaced by each drivetrain's).
        trajectory: the sampled task.
    """

    @expects(params=(RobotParams, Robot), trajectory=Trajectory)
    def __init__(self, params: RobotParams | Robot, trajectory: Trajectory) -> None:
        base = params.params if isinstance(params, Robot) else params
        self.params = base
        self.trajectory = trajectory
        bare = params if isinstance(params, Robot) and not any(base.armature) else None
        robot = bare if bare is not None else Robot(base.replace(armature=(0.0, 0.0, 0.0, 0.0)))
        model = robot.model
        self._actuated = np.array([model.joints[model.getJointId(n)].idx_v for n in ACTUATED_JOINTS])
        self._nv = model.nv
        self._stretches: list[_Stretch] | None = []
        tr = trajectory
        masses = np.unique(tr.payload)
        for mass in masses:
            rows: slice | np.ndarray = slice(None) if len(masses) == 1 else tr.payload == mass
            carrying = robot.with_payload(float(mass))
            if carrying.affine_map is None:  # the projection is per sample: the reference path
                self._stretches = None
                return
            theta = tr.theta[rows]
            q, v, a = (
                np.atleast_2d(x) for x in carrying.tree_state(theta, tr.theta_d[rows], tr.theta_dd[rows])
            )
            tau_tree = carrying.tree_torques(q, v, a)
            selection = carrying.selection_matrix()
            self._stretches.append(_Stretch(float(mass), rows, theta[:, 2], a, tau_tree, selection))

    @expects(balancing=Balancing, drivetrain=Drivetrain)
    def simulate(self, balancing: Balancing, drivetrain: Drivetrain) -> TaskResult:
        """:func:`~rr4rr_pin.tasks.simulate.simulate` of the robot carrying the drives' rotors."""
        tr = self.trajectory
        params = with_drives(self.params, drivetrain)
        if self._stretches is None:
            return simulate(Robot(params), tr, balancing)
        armature = np.zeros(self._nv)  # the model's armature: J_r on J1..J4, 0 on the passive joints
        armature[self._actuated] = drivetrain.armature
        tau = np.empty_like(tr.theta)
        for stretch in self._stretches:
            carrying = params if stretch.mass == params.m_p else params.with_payload(stretch.mass)
            balancing.check_fits(carrying)
            tau[stretch.rows] = (stretch.tau_tree + armature * stretch.a) @ stretch.selection
            tau[stretch.rows, 2] += balancing.torque(carrying, stretch.theta3)
        if not np.all(np.isfinite(tau)):  # the reference raises its own message
            return simulate(Robot(params), tr, balancing)
        return task_result(tr, balancing, tau, "pinocchio")

    @expects(balancing=Balancing, drivetrain=Drivetrain)
    def drive_task(self, balancing: Balancing, drivetrain: Drivetrain) -> DriveTask:
        """:func:`drive_task` of this robot and task with ``balancing`` and ``drivetrain``."""
        tr = self.trajectory
        result = self.simulate(balancing, drivetrain)
        cycle = drive_cycle(tr.t, tr.theta_d, tr.theta_dd, result.tau, drivetrain)
        return DriveTask(result, cycle, drivetrain)
