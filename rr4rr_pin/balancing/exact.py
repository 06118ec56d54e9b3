r"""EB: exact balancing, an elastic moment equal to the gravity moment (Sections 4.1, 6; Eq. 33).

.. math::

    \tau_{3el} = m_{eq} g l_3 c_3, \qquad V_e = m_{eq} g l_3 s_3

for the robot's current payload, at every :math:`\theta_3` (indifferent
equilibrium; a self-regulating device, the paper's ref. [25]). On the
Pinocchio model it is a couple between L2 and the crank L3 about J3.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike

from ..chain.forces import ForceElement, JointCouple
from ..robot.params import RobotParams
from .base import Balancing, as_angles, gravity_moment


@dataclass(frozen=True)
class ExactBalancing(Balancing):
    """EB: elastic moment equal to the gravity moment, ``m_eq g l3 cos(theta3)``, Eq. (33)."""

    label: ClassVar[str] = "EB"

    def potential(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``m_eq g l3 sin(theta3)`` [J]: cancels the gravity potential (21)."""
        return gravity_moment(params) * np.sin(as_angles(theta3))

    def torque(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``m_eq g l3 cos(theta3)`` [N m]."""
        return gravity_moment(params) * np.cos(as_angles(theta3))

    def stiffness(self, params: RobotParams, theta3: ArrayLike = 0.0) -> np.ndarray:
        """``-m_eq g l3 sin(theta3)`` [N m/rad]: with gravity, zero net stiffness."""
        return -gravity_moment(params) * np.sin(as_angles(theta3))

    def elements(self, params: RobotParams) -> list[ForceElement]:
        """A couple ``m_eq g l3 cos(theta3)`` between L2 and L3 about J3."""
        moment = gravity_moment(params)
        return [JointCouple("J3", lambda t: moment * np.cos(t), lambda t: moment * np.sin(t))]

    def moment_basis(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``[m_eq g l3 cos(theta3)]``, (N, 1)."""
        return self.torque(params, np.ravel(theta3))[:, None]

    def moment_coefficients(self, params: RobotParams) -> np.ndarray:
        """``[1]``."""
        return np.ones(1)
