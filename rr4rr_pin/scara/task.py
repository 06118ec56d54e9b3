"""The SCARA on the RR-4R-R's tasks: the same Cartesian motion, its own IK, then the drives.

A :class:`~rr4rr_pin.tasks.trajectories.Trajectory` holds the Cartesian law
``x, xd, xdd`` of the task, which does not depend on the robot; the SCARA's
joint motion follows from :meth:`Scara.ik` (``z`` is the prismatic coordinate).
The payload schedule of the task is kept (each stretch with the SCARA carrying it).
"""

from __future__ import annotations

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
