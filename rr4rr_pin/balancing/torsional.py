r"""The torsional spring (TS) of the four-bar, Eqs. (22), (33), (34), (41).

.. math::

    V_{e,ts} = \tfrac12 k_{ts}(\theta_3 - \theta_{3n})^2, \qquad
    \tau_{3el,ts} = k_{ts}(\theta_3 - \theta_{3n})

It acts as a couple between L2 and the crank L3 about J3 (several springs on
the joints of the four-bar add up to one equivalent stiffness).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike

from ..chain.forces import ForceElement, joint_spring
from ..checks import expects, real
from ..robot.closed_form import constants
from ..robot.params import RobotParams
from .base import Balancing, as_angles, gravity_moment, stiffness_for_period

#: Largest torsional stiffness [N m/rad] and |preload| [rad]: beyond any spring that can be made.
MAX_K_TS = 1e9
MAX_THETA3N = 1e7  # a very soft spring tuned to balance is preloaded many turns


@dataclass(frozen=True)
class TorsionalSpring(Balancing):
    """TS: linear torsional spring on a joint of the four-bar, Eq. (22).

    Attributes:
        k_ts: stiffness [N m/rad], > 0.
        theta3n: preload angle at which the spring is undeformed [rad].
    """

    k_ts: float
    theta3n: float
    label: ClassVar[str] = "TS"

    def __post_init__(self) -> None:
        real(self.k_ts, "k_ts", 0.0, MAX_K_TS, low_open=True, unit="N m/rad")
        real(self.theta3n, "theta3n", -MAX_THETA3N, MAX_THETA3N, unit="rad")

    @classmethod
    @expects(params=RobotParams)
    def tuned(cls, params: RobotParams, T_n: float) -> TorsionalSpring:
        r"""The spring with linearized natural period ``T_n`` [s], statically balanced at ``theta3 = 0``.

        Eq. (41) gives the stiffness and Eq. (34) the preload:

        .. math::

            k_{ts} = I_{eq}\left(\frac{2\pi}{T_n}\right)^2, \qquad \theta_{3n} = -\frac{m_{eq} g l_3}{k_{ts}}
        """
        return cls.balanced(params, stiffness_for_period(params, T_n))

    @classmethod
    @expects(params=RobotParams)
    def balanced(cls, params: RobotParams, k_ts: float) -> TorsionalSpring:
        """A spring of stiffness ``k_ts`` [N m/rad] preloaded to balance at ``theta3 = 0`` (Eq. 34)."""
        k = real(k_ts, "k_ts", 0.0, MAX_K_TS, low_open=True, unit="N m/rad")
        return cls(k, -gravity_moment(params) / k)

    @classmethod
    @expects(params=RobotParams)
    def tuner(cls, params: RobotParams) -> Callable[[float], np.ndarray | None]:
        """``T_n -> tuned(params, T_n).moment_coefficients(params)`` as a column (2, 1), without the device.

        A root search's many periods: the arithmetic of :meth:`tuned` (the same bits), none of its
        objects or checks. ``None`` for a period that a check of :meth:`tuned` might refuse (the caller
        tunes that one the full way, for its reason).
        """
        inertia, moment = constants(params).I_eq, gravity_moment(params)

        def coefficients(T_n: float) -> np.ndarray | None:
            if not (isinstance(T_n, float) and 0.0 < T_n < math.inf):
                return None
            k = inertia * (2.0 * math.pi / T_n) ** 2  # stiffness_for_period's
            if not 0.0 < k <= MAX_K_TS:
                return None
            theta3n = -moment / k  # balanced's
            if not abs(theta3n) <= MAX_THETA3N:
                return None
            return np.array([[k], [-k * theta3n]])  # moment_coefficients'

        return coefficients

    @property
    def name(self) -> str:
        """``TS (k_ts = ..., theta3n = ...)``."""
        return f"TS (k_ts = {self.k_ts:.4g} N m/rad, theta3n = {self.theta3n:.4g} rad)"

    def potential(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``k_ts (theta3 - theta3n)^2 / 2`` [J]."""
        return 0.5 * self.k_ts * (as_angles(theta3) - self.theta3n) ** 2

    def torque(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``tau_3el,ts = k_ts (theta3 - theta3n)`` [N m], Eq. (33)."""
        return self.k_ts * (as_angles(theta3) - self.theta3n)

    def stiffness(self, params: RobotParams, theta3: ArrayLike = 0.0) -> np.ndarray:
        """``k_ts`` [N m/rad] at every angle."""
        return np.full_like(as_angles(theta3), self.k_ts)

    def elements(self, params: RobotParams) -> list[ForceElement]:
        """A torsional spring on J3: a couple between L2 and L3."""
        return [joint_spring("J3", self.k_ts, self.theta3n)]

    def moment_basis(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``[theta3, 1]``, (N, 2)."""
        t = np.ravel(as_angles(theta3))
        return np.column_stack((t, np.ones_like(t)))

    def moment_coefficients(self, params: RobotParams) -> np.ndarray:
        """``[k_ts, -k_ts theta3n]``."""
        return np.array([self.k_ts, -self.k_ts * self.theta3n])
