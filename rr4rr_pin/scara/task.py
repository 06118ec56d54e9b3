"""The SCARA on the RR-4R-R's tasks: the same Cartesian motion, its own IK, then the drives.

A :class:`~rr4rr_pin.tasks.trajectories.Trajectory` holds the Cartesian law
``x, xd, xdd`` of the task, which does not depend on the robot; the SCARA's
joint motion follows from :meth:`Scara.ik` (``z`` is the prismatic coordinate).
The payload schedule of the task is kept (each stretch with the SCARA carrying it).

A drive changes the SCARA only by its rotor's reflected inertia (the model's
armature), which Pinocchio's RNEA adds as ``J_r q_ddot`` after the links' own
torques: :class:`ScaraTask` solves the IK and the rotor-free RNEA of a task
once and runs any drivetrain and spring on them with the operations of
:func:`scara_run` (``tests/test_scara.py`` holds the two equal to 1e-12
relative; with Pinocchio 4.1 they are bitwise equal).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..checks import expects
from ..drives.drivetrain import Drivetrain
from ..drives.energy import DriveCycle, drive_cycle
from ..tasks.trajectories import Trajectory
from .model import Scara
from .params import ScaraParams, with_drives
from .spring import VerticalSpring


@dataclass(frozen=True)
class ScaraRun:
    """A task of the SCARA through its drives.

    Attributes:
        q, qd, qdd: joint motion [rad, m], (N, 4).
        tau: joint torques and the J3 force (with the rotors and the spring) [N m, N], (N, 4).
        cycle: the drive cycle.
    """

    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray
    cycle: DriveCycle


@expects(params=ScaraParams, trajectory=Trajectory, drivetrain=Drivetrain)
def scara_run(
    params: ScaraParams,
    trajectory: Trajectory,
    drivetrain: Drivetrain,
    spring: VerticalSpring | None = None,
    elbow: int = 1,
) -> ScaraRun:
    """The SCARA carrying its drives' rotors performs the task; torques, then the drive cycle.

    Args:
        params: the SCARA (its armature is replaced by the drives').
        trajectory: the sampled task (its Cartesian law and payloads are used).
        drivetrain: J1, J2, J4 drives and the ball-screw drive of J3 (:class:`BallScrew`).
        spring: a counterbalance spring on J3, or ``None``.
        elbow: the IK branch.
    """
    sp = with_drives(params, drivetrain)
    tr = trajectory
    q, qd, qdd = Scara(sp).ik(tr.x, tr.xd, tr.xdd, elbow)
    tau = np.empty_like(q)
    for mass in np.unique(tr.payload):
        rows = tr.payload == mass
        tau[rows] = Scara(sp.with_payload(float(mass))).inverse_dynamics(q[rows], qd[rows], qdd[rows], spring)
    return ScaraRun(q, qd, qdd, tau, drive_cycle(tr.t, qd, qdd, tau, drivetrain))


class ScaraTask:
    """A task's joint motion and rotor-free joint torques on the SCARA, once, for every drive and spring.

    :meth:`run` is :func:`scara_run` with the same arguments, through the same
    operations (module docstring).

    Args:
        params: the SCARA (its armature is replaced by each drivetrain's).
        trajectory: the sampled task.
        elbow: the IK branch.
    """

    @expects(params=ScaraParams, trajectory=Trajectory)
    def __init__(self, params: ScaraParams, trajectory: Trajectory, elbow: int = 1) -> None:
        bare = dataclasses.replace(params, armature=(0.0, 0.0, 0.0, 0.0))
        self.params = params
        self.trajectory = tr = trajectory
        self.q, self.qd, self.qdd = Scara(bare).ik(tr.x, tr.xd, tr.xdd, elbow)
        self._stretches: list[tuple[np.ndarray, np.ndarray]] = []
        for mass in np.unique(tr.payload):
            rows = tr.payload == mass
            scara = Scara(bare.with_payload(float(mass)))
            self._stretches.append(
                (rows, scara.inverse_dynamics(self.q[rows], self.qd[rows], self.qdd[rows]))
            )

    @expects(drivetrain=Drivetrain)
    def run(self, drivetrain: Drivetrain, spring: VerticalSpring | None = None) -> ScaraRun:
        """:func:`scara_run` of this SCARA and task with ``drivetrain`` and ``spring``."""
        q, qd, qdd, tr = self.q, self.qd, self.qdd, self.trajectory
        armature = np.asarray(with_drives(self.params, drivetrain).armature, dtype=float)
        tau = np.empty_like(q)
        for rows, bare in self._stretches:
            stretch = bare + armature * qdd[rows]  # what the RNEA of the SCARA carrying the rotors adds
            if spring is not None:
                stretch[:, 2] -= spring.force(q[rows, 2])
            tau[rows] = stretch
        return ScaraRun(q, qd, qdd, tau, drive_cycle(tr.t, qd, qdd, tau, drivetrain))
