"""WB: the four-bar without balancing, ``V_e = 0`` (Section 6)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike

from ..chain.forces import ForceElement
from ..robot.params import RobotParams
from .base import Balancing, as_angles


@dataclass(frozen=True)
class WithoutBalancing(Balancing):
    """WB: no balancing device, ``V_e = 0``."""

    label: ClassVar[str] = "WB"

    def potential(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """Zero [J]."""
        return np.zeros_like(as_angles(theta3))

    def torque(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """Zero [N m]."""
        return np.zeros_like(as_angles(theta3))

    def stiffness(self, params: RobotParams, theta3: ArrayLike = 0.0) -> np.ndarray:
        """Zero [N m/rad]."""
        return np.zeros_like(as_angles(theta3))

    def elements(self, params: RobotParams) -> list[ForceElement]:
        """None."""
        return []

    def moment_basis(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """An empty basis, (N, 0)."""
        return np.zeros((np.size(theta3), 0))

    def moment_coefficients(self, params: RobotParams) -> np.ndarray:
        """No coefficients, (0,)."""
        return np.zeros(0)
