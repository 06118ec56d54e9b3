"""Actuator torques, power and indexes of a robot performing a task (Sections 6-10).

:func:`simulate` runs the inverse dynamics along a sampled
:class:`~rr4rr_pin.trajectories.Trajectory` with a balancing device: through
Pinocchio (the default; RNEA on the tree, the spring as external body forces,
projection on the closed loop) or through the closed form of Section 4 (the
cross-check). A payload that changes along the task is handled by evaluating
each stretch of constant payload with the robot carrying it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from .closed_form import tau3_simplified, torques
from .indexes import ice, mechanical_power, tau3_max
from .model import Robot
from .springs import Balancing
from .trajectories import Trajectory

Method = Literal["pinocchio", "closed_form"]


@dataclass(frozen=True)
class TaskResult:
    """Torques of a task with one balancing device.

    Attributes:
        trajectory: the task.
        balancing: the device's label (WB, EB, TS, LS).
        tau: actuator torques [N m], (N, 4).
        power: mechanical power of each actuator [W], (N, 4).
        ice: Integral Control Effort, Eq. (48) [N^2 m^2 s].
        tau3_max: peak |tau3| [N m].
    """

    trajectory: Trajectory
    balancing: str
    tau: np.ndarray
    power: np.ndarray
    ice: float
    tau3_max: float


def simulate(
    robot: Robot, trajectory: Trajectory, balancing: Balancing, method: Method = "pinocchio"
) -> TaskResult:
    """Actuator torques along a trajectory with a balancing device.

    Args:
        robot: the robot (its payload is replaced by the trajectory's).
        trajectory: the sampled task.
        balancing: WB, EB, TS or LS.
        method: ``"pinocchio"`` or ``"closed_form"``.
    """
    tr = trajectory
    tau = np.empty_like(tr.q)
    for mass in np.unique(tr.payload):
        rows = tr.payload == mass
        carrying = robot.with_payload(float(mass))
        q, qd, qdd = tr.q[rows], tr.qd[rows], tr.qdd[rows]
        if method == "pinocchio":
            fext = carrying.balancing_forces(balancing, q)
            tau[rows] = carrying.inverse_dynamics(q, qd, qdd, fext=fext)
        elif method == "closed_form":
            p = carrying.params
            tau[rows] = torques(p, q, qd, qdd, balancing.torque(p, q[:, 2]))
        else:
            raise ValueError(f"method must be 'pinocchio' or 'closed_form', got {method!r}")
    return TaskResult(
        tr, balancing.label, tau, mechanical_power(tau, tr.qd), ice(tr.t, tau, tr.qd), tau3_max(tau)
    )


def simplified_tau3(robot: Robot, trajectory: Trajectory, balancing: Balancing) -> np.ndarray:
    """tau3 of the simplified Eqs. (33)/(37), the inertial effects of J1, J2 left out (Fig. 10) [N m]."""
    tr = trajectory
    out = np.empty(len(tr.t))
    for mass in np.unique(tr.payload):
        rows = tr.payload == mass
        p = robot.with_payload(float(mass)).params
        theta3 = tr.q[rows, 2]
        out[rows] = tau3_simplified(p, theta3, tr.qdd[rows, 2], balancing.torque(p, theta3))
    return out
