r"""A counterbalance spring on the SCARA's vertical axis.

A linear spring pushing the quill up with the force

.. math::

    F_s(q_3) = F_0 - k\,q_3

(:math:`F_0` at mid-stroke :math:`q_3 = 0`, potential
:math:`V = \tfrac12 k q_3^2 - F_0 q_3`). With :math:`F_0 = m_v g` it balances
gravity at mid-stroke; :math:`k = 0` is an ideal constant-force counterbalance
(exact balancing), and :math:`k = M (2\pi / T_n)^2` with :math:`M` the vertical
mass plus the reflected inertia of the J3 drive gives the vertical natural
period :math:`T_n`, the SCARA's counterpart of the RR-4R-R's natural balancing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..balancing.base import check_period
from ..checks import real
from .params import ScaraParams


@dataclass(frozen=True)
class VerticalSpring:
    """A counterbalance spring on J3 of the SCARA.

    Attributes:
        k: stiffness [N/m] (>= 0).
        F0: upward force at ``q3 = 0`` [N].
    """

    k: float = 0.0
    F0: float = 0.0

    def __post_init__(self) -> None:
        real(self.k, "k", 0.0, unit="N/m")
        real(self.F0, "F0", unit="N")

    @classmethod
    def counterbalance(cls, sp: ScaraParams) -> VerticalSpring:
        """The ideal constant-force counterbalance of the vertical mass, ``F0 = m_v g``, ``k = 0``."""
        return cls(0.0, sp.vertical_mass * sp.robot.g)

    @classmethod
    def tuned(cls, sp: ScaraParams, T_n: float) -> VerticalSpring:
        """Gravity balanced at mid-stroke and the vertical natural period ``T_n`` [s] (with J3's rotor)."""
        mass = sp.vertical_mass + sp.armature[2]
        return cls(mass * (2.0 * math.pi / check_period(T_n)) ** 2, sp.vertical_mass * sp.robot.g)

    def force(self, q3: ArrayLike) -> np.ndarray:
        """Upward force on the quill ``F_s`` [N] at ``q3`` [m]."""
        return self.F0 - self.k * np.asarray(q3, dtype=float)

    def potential(self, q3: ArrayLike) -> np.ndarray:
        """Elastic potential ``V`` [J] at ``q3`` [m] (zero at mid-stroke)."""
        q = np.asarray(q3, dtype=float)
        return 0.5 * self.k * q**2 - self.F0 * q
