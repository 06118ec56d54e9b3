r"""Actuator torques, power and indexes of a robot performing a task (Sections 6-10).

:func:`simulate` runs the inverse dynamics along a sampled
:class:`~rr4rr_pin.tasks.trajectories.Trajectory` with a balancing device:
through Pinocchio or through the closed form of Section 4 (the cross-check).

The Pinocchio path (``"pinocchio"``, the default) runs the batched RNEA of the
unbalanced robot and adds the device's elastic moment on the crank torque,

.. math::

    \tau = \tau^{WB}(\theta, \dot\theta, \ddot\theta) + \tau_{3el}(\theta_3)\,e_3,

which is exact by virtual work: the device's potential depends on
:math:`\theta_3` alone, so its generalized force on the closed chain is
:math:`-dV_e/d\theta_3` on J3 and nothing else. ``"pinocchio_forces"`` puts the
device on the model as body forces (springs between frames, couples on
joints) instead: the cross-check of the device's geometry, equal to 1e-12
relative in ``tests/test_simulate.py``.

A payload that changes along the task is handled by evaluating each stretch
of constant payload with the robot carrying it (and the device checked to fit
it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from ..balancing.base import Balancing
from ..checks import expects
from ..errors import ParameterError
from ..robot.closed_form import tau3_simplified, torques
from ..robot.model import Robot
from .indexes import ice, mechanical_power, tau3_max
from .trajectories import Trajectory

Method = Literal["pinocchio", "pinocchio_forces", "closed_form"]
METHODS = ("pinocchio", "pinocchio_forces", "closed_form")


@dataclass(frozen=True)
class TaskResult:
    """Torques of a task with one balancing device.

    Attributes:
        trajectory: the task.
        device: the balancing device that produced the torques.
        tau: actuator torques [N m], (N, 4).
        power: mechanical power of each actuator [W], (N, 4).
        ice: Integral Control Effort, Eq. (48) [N^2 m^2 s].
        tau3_max: peak |tau3| [N m].
        method: ``"pinocchio"``, ``"pinocchio_forces"`` or ``"closed_form"``.
    """

    trajectory: Trajectory
    device: Balancing
    tau: np.ndarray
    power: np.ndarray
    ice: float
    tau3_max: float
    method: str = "pinocchio"

    @property
    def label(self) -> str:
        """The device's label (WB, EB, TS, LS)."""
        return self.device.label


@expects(robot=Robot, trajectory=Trajectory, balancing=Balancing)
def simulate(
    robot: Robot, trajectory: Trajectory, balancing: Balancing, method: Method = "pinocchio"
) -> TaskResult:
    """Actuator torques along a trajectory with a balancing device.

    Args:
        robot: the robot (its payload is replaced by the trajectory's).
        trajectory: the sampled task.
        balancing: a balancing device (checked to fit the robot).
        method: ``"pinocchio"`` (WB dynamics by RNEA plus the elastic moment on
            tau3, by virtual work), ``"pinocchio_forces"`` (the device as body
            forces on the model) or ``"closed_form"``.

    Raises:
        ParameterError: an unknown method, a device that does not fit the robot, or
            torques that overflow (never a result with NaN or inf inside).
    """
    if method not in METHODS:
        raise ParameterError(f"method must be one of {METHODS}, got {method!r}")
    tr = trajectory
    tau = np.empty_like(tr.theta)
    masses = np.unique(tr.payload)
    for mass in masses:
        rows: slice | np.ndarray = slice(None) if len(masses) == 1 else tr.payload == mass  # one: no copies
        carrying = robot.with_payload(float(mass))
        balancing.check_fits(carrying.params)
        theta, theta_d, theta_dd = tr.theta[rows], tr.theta_d[rows], tr.theta_dd[rows]
        if method == "pinocchio":
            tau[rows] = carrying.inverse_dynamics(theta, theta_d, theta_dd)
            tau[rows, 2] += balancing.torque(carrying.params, theta[:, 2])
        elif method == "pinocchio_forces":
            tau[rows] = carrying.inverse_dynamics(theta, theta_d, theta_dd, balancing=balancing)
        else:
            p = carrying.params
            tau[rows] = torques(p, theta, theta_d, theta_dd, balancing.torque(p, theta[:, 2]))
    if not np.all(np.isfinite(tau)):
        bad = int(np.argwhere(~np.isfinite(tau))[0, 0])
        raise ParameterError(
            f"the torques are not finite (overflow) at t = {tr.t[bad]:.6g} s with payload "
            f"{tr.payload[bad]!r} kg and {balancing.label}: the inputs are out of any physical range"
        )
    return TaskResult(
        tr,
        balancing,
        tau,
        mechanical_power(tau, tr.theta_d),
        ice(tr.t, tau, tr.theta_d),
        tau3_max(tau),
        method,
    )


@expects(robot=Robot, trajectory=Trajectory, balancing=Balancing)
def simplified_tau3(robot: Robot, trajectory: Trajectory, balancing: Balancing) -> np.ndarray:
    """tau3 of the simplified Eqs. (33)/(37), the inertial effects of J1, J2 left out (Fig. 10) [N m]."""
    tr = trajectory
    out = np.empty(len(tr.t))
    for mass in np.unique(tr.payload):
        rows = tr.payload == mass
        p = robot.with_payload(float(mass)).params
        theta3 = tr.theta[rows, 2]
        out[rows] = tau3_simplified(p, theta3, tr.theta_dd[rows, 2], balancing.torque(p, theta3))
    return out
