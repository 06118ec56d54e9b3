r"""The balancing device of the four-bar: interface, WB and EB (Sections 4.1, 4.2, 6).

Every balancing device acts on the four-bar only, through an elastic potential
:math:`V_e(\theta_3)`. Its *elastic moment* :math:`\tau_{3el} = dV_e/d\theta_3`
enters the crank torque with a plus sign (Eqs. 24, 28, 33, 37):

.. math::

    \tau_3 = \dots - m_{eq} g l_3 c_3 + \tau_{3el}(\theta_3)

* :class:`WithoutBalancing` (WB): :math:`V_e = 0`.
* :class:`ExactBalancing` (EB): :math:`\tau_{3el} = m_{eq} g l_3 c_3` at every
  :math:`\theta_3` (indifferent equilibrium), for the robot's current payload
  (a self-regulating device, the paper's ref. [25]).

Each device also gives the spatial forces it puts on the bodies, in the
format of :meth:`rr4rr_pin.Robot.inverse_dynamics` (``fext``): by default a
couple between L2 and L3 about the J3 axis.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from .closed_form import constants
from .errors import ParameterError
from .params import RobotParams


class Balancing(ABC):
    """A balancing device of the four-bar: potential, elastic moment, body forces."""

    label: ClassVar[str]

    @abstractmethod
    def potential(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """Elastic potential energy ``V_e`` [J] at crank angles ``theta3`` [rad]."""

    @abstractmethod
    def torque(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """Elastic moment ``tau_3el = dV_e/dtheta3`` [N m] at ``theta3`` [rad]."""

    @abstractmethod
    def stiffness(self, params: RobotParams, theta3: ArrayLike = 0.0) -> np.ndarray:
        """Slope ``d tau_3el / d theta3`` [N m/rad] at ``theta3`` [rad]."""

    def body_forces(
        self, model: pin.Model, data: pin.Data, params: RobotParams, q_tree: np.ndarray
    ) -> np.ndarray:
        """Spatial forces on the bodies, (N, njoints, 6), for ``Robot.inverse_dynamics(fext=...)``.

        The forces are in each joint's local frame (Pinocchio's ``fext``
        convention). The default is a couple of magnitude ``tau_3el`` between
        L2 and the crank L3 about the J3 axis: ``-tau_3el`` on L3 and
        ``+tau_3el`` on L2 (internal, so they cancel in the total wrench).

        Args:
            model: a Pinocchio model of the robot (the full tree, or one with
                joints locked: forces on locked bodies then act on the universe).
            data: its data (overwritten).
            params: robot parameters (for the elastic moment).
            q_tree: tree configurations of ``model``, (N, nq).
        """
        q = np.atleast_2d(q_tree)
        j3 = model.getJointId("J3")
        axis_child = np.array([0.0, 1.0, 0.0])  # J3 turns about y of its own frame
        axis_parent = model.jointPlacements[j3].rotation @ axis_child
        tau = self.torque(params, q[:, model.idx_qs[j3]])
        out = np.zeros((q.shape[0], model.njoints, 6))
        out[:, j3, 3:] = -tau[:, None] * axis_child
        out[:, model.parents[j3], 3:] = tau[:, None] * axis_parent
        return out


@dataclass(frozen=True)
class WithoutBalancing(Balancing):
    """WB: no balancing device, ``V_e = 0``."""

    label: ClassVar[str] = "WB"

    def potential(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """Zero [J]."""
        return np.zeros_like(np.asarray(theta3, dtype=float))

    def torque(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """Zero [N m]."""
        return np.zeros_like(np.asarray(theta3, dtype=float))

    def stiffness(self, params: RobotParams, theta3: ArrayLike = 0.0) -> np.ndarray:
        """Zero [N m/rad]."""
        return np.zeros_like(np.asarray(theta3, dtype=float))


@dataclass(frozen=True)
class ExactBalancing(Balancing):
    """EB: elastic moment equal to the gravity moment, ``m_eq g l3 cos(theta3)``, Eq. (33)."""

    label: ClassVar[str] = "EB"

    def potential(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``m_eq g l3 sin(theta3)`` [J]: cancels the gravity potential (21)."""
        return gravity_moment(params) * np.sin(np.asarray(theta3, dtype=float))

    def torque(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``m_eq g l3 cos(theta3)`` [N m]."""
        return gravity_moment(params) * np.cos(np.asarray(theta3, dtype=float))

    def stiffness(self, params: RobotParams, theta3: ArrayLike = 0.0) -> np.ndarray:
        """``-m_eq g l3 sin(theta3)`` [N m/rad]: with gravity, zero net stiffness."""
        return -gravity_moment(params) * np.sin(np.asarray(theta3, dtype=float))


#: The balancing cases by their paper label.
LABELS = ("WB", "EB", "TS", "LS")


def gravity_moment(params: RobotParams) -> float:
    """``m_eq g l3`` [N m]: the gravity moment on J3 with the bars horizontal (Eq. 21)."""
    return constants(params).m_eq * params.g * params.l3


def stiffness_for_period(params: RobotParams, Tn: float) -> float:
    """Torsional stiffness [N m/rad] whose linearized natural period is ``Tn`` [s], Eq. (41)."""
    if not (isinstance(Tn, (int, float)) and math.isfinite(Tn) and Tn > 0):
        raise ParameterError(f"Tn must be a finite period > 0 s, got {Tn!r}")
    return constants(params).I_eq * (2.0 * math.pi / Tn) ** 2


def period_for_stiffness(params: RobotParams, k: float) -> float:
    """Linearized natural period [s] of a stiffness ``k`` [N m/rad], Eqs. (41)/(44); inf if k <= 0."""
    return 2.0 * math.pi * math.sqrt(constants(params).I_eq / k) if k > 0 else math.inf


def check_finite(**values: float) -> None:
    """Raise :class:`ParameterError` naming the first value that is not a finite number."""
    for name, value in values.items():
        if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
            raise ParameterError(f"{name} must be a finite number, got {value!r}")
