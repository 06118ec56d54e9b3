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

:func:`simulate_devices` simulates several devices on one trajectory: on the
default path the device does not enter the RNEA, so :math:`\tau^{WB}` is
computed once and each device only adds its elastic moment, with the same
results, bit for bit, as one :func:`simulate` per device (the other methods
run one inverse dynamics per device, as :func:`simulate` does).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from ..balancing.base import Balancing
from ..checks import expects, instance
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
    return _simulate(robot, trajectory, (balancing,), method)[0]


@expects(robot=Robot, trajectory=Trajectory)
def simulate_devices(
    robot: Robot, trajectory: Trajectory, devices: Sequence[Balancing], method: Method = "pinocchio"
) -> list[TaskResult]:
    """:func:`simulate` of each device along one trajectory, the robot's inverse dynamics shared.

    With ``"pinocchio"`` the RNEA of the unbalanced robot runs once per stretch of
    constant payload, and each device adds its elastic moment on tau3: the results
    are those of ``[simulate(robot, trajectory, d, method) for d in devices]``, bit
    for bit, for a fraction of the cost. ``"pinocchio_forces"`` (the device is on the
    model) and ``"closed_form"`` (the device's moment enters the closed form) have
    nothing to share and run one inverse dynamics per device.

    Args:
        robot: the robot (its payload is replaced by the trajectory's).
        trajectory: the sampled task.
        devices: the balancing devices (each checked to fit the robot).
        method: as in :func:`simulate`.

    Returns:
        One :class:`TaskResult` per device, in the order of ``devices``.

    Raises:
        ArgumentError: a device that is not a :class:`~rr4rr_pin.balancing.base.Balancing`.
        ParameterError: as :func:`simulate`, for the first device that fails (before any
            inverse dynamics when a device does not fit).
    """
    devices = tuple(devices)
    for i, device in enumerate(devices):
        instance(device, Balancing, f"devices[{i}]", "simulate_devices")
    return _simulate(robot, trajectory, devices, method)


def _simulate(
    robot: Robot, trajectory: Trajectory, devices: Sequence[Balancing], method: str
) -> list[TaskResult]:
    """:func:`simulate_devices` without the argument checks: the computation of :func:`simulate`."""
    if method not in METHODS:
        raise ParameterError(f"method must be one of {METHODS}, got {method!r}")
    tr = trajectory
    masses = np.unique(tr.payload)
    stretches: list[tuple[slice | np.ndarray, Robot]] = []
    for mass in masses:
        rows: slice | np.ndarray = slice(None) if len(masses) == 1 else tr.payload == mass  # one: no copies
        carrying = robot.with_payload(float(mass))
        for device in devices:
            device.check_fits(carrying.params)
        stretches.append((rows, carrying))
    wb = np.empty_like(tr.theta)
    if method == "pinocchio" and devices:  # the robot without the device: shared by all of them
        for rows, carrying in stretches:
            wb[rows] = carrying.inverse_dynamics(tr.theta[rows], tr.theta_d[rows], tr.theta_dd[rows])
    results = []
    for n, device in enumerate(devices, 1):
        # the last device (the only one of simulate) takes the WB torques themselves: no copy
        tau = (wb if n == len(devices) else wb.copy()) if method == "pinocchio" else np.empty_like(tr.theta)
        for rows, carrying in stretches:
            theta, theta_d, theta_dd = tr.theta[rows], tr.theta_d[rows], tr.theta_dd[rows]
            if method == "pinocchio":
                tau[rows, 2] += device.torque(carrying.params, theta[:, 2])
            elif method == "pinocchio_forces":
                tau[rows] = carrying.inverse_dynamics(theta, theta_d, theta_dd, balancing=device)
            else:
                p = carrying.params
                tau[rows] = torques(p, theta, theta_d, theta_dd, device.torque(p, theta[:, 2]))
        results.append(task_result(tr, device, tau, method))
    return results


def task_result(tr: Trajectory, device: Balancing, tau: np.ndarray, method: str) -> TaskResult:
    """The :class:`TaskResult` of torques ``tau`` [N m], (N, 4), refused if they overflowed.

    Power, ICE (Eq. 48) and tau3,max computed from ``tau``; ``method`` names how it was found.
    """
    if not np.all(np.isfinite(tau)):
        bad = int(np.argwhere(~np.isfinite(tau))[0, 0])
        raise ParameterError(
            f"the torques are not finite (overflow) at t = {tr.t[bad]:.6g} s with payload "
            f"{tr.payload[bad]!r} kg and {device.label}: the inputs are out of any physical range"
        )
    return TaskResult(
        tr,
        device,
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
