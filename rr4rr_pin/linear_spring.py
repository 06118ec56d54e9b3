r"""The linear coil spring (LS) between S2 on L2 and S4 on L4, Eqs. (25)-(28), (37)-(39), (42)-(47).

.. math::

    V_{e,ls} = \tfrac12 k_{ls}(\overline{S_2S_4} - l_{und})^2, \qquad
    \overline{S_2S_4} = \sqrt{A + B c_3 + C s_3}

It acts on the bodies as the spring force along S4->S2 applied at S4 on L4,
with its reaction at S2 on L2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from .balancing import Balancing, check_finite, gravity_moment, stiffness_for_period
from .errors import ParameterError
from .params import RobotParams

#: The J3 range a spring is checked against when it is built (the paper robot's).
_PAPER_THETA3_RANGE = RobotParams().theta3_range


@dataclass(frozen=True)
class LinearSpring(Balancing):
    """LS: coil spring between S2 on L2 and S4 on L4, Eqs. (25)-(26).

    Attributes:
        k_ls: stiffness [N/m], > 0.
        l_und: undeformed length [m], >= 0.
        xS2, zS2: S2 from the L4 pivot on L2, horizontal and vertical [m].
        xS4, zS4: S4 in the bar frame of L4, along and across the bar [m].

    Raises:
        ParameterError: a value is NaN, ``k_ls <= 0``, ``l_und < 0``, the
            attachment geometry has ``C <= 0`` (the spring cannot lift the
            arm), or ``l_und`` is so long that the spring is compressed over
            the whole J3 range of the paper robot (checked again against a
            robot's range by :meth:`check_range`).
    """

    k_ls: float
    l_und: float
    xS2: float = RobotParams.xS2
    zS2: float = RobotParams.zS2
    xS4: float = RobotParams.xS4
    zS4: float = RobotParams.zS4
    label: ClassVar[str] = "LS"

    def __post_init__(self) -> None:
        check_finite(k_ls=self.k_ls, l_und=self.l_und, xS2=self.xS2, zS2=self.zS2, xS4=self.xS4, zS4=self.zS4)
        if self.k_ls <= 0:
            raise ParameterError(f"k_ls must be > 0 N/m, got {self.k_ls!r}")
        if self.l_und < 0:
            raise ParameterError(f"l_und must be >= 0 m, got {self.l_und!r}")
        if self.C <= 0:
            raise ParameterError(
                f"attachment points give C = 2 (zS2 xS4 - xS2 zS4) = {self.C:.6g} m^2 <= 0: "
                "the spring cannot lift the arm at theta3 = 0"
            )
        self.check_range(_PAPER_THETA3_RANGE)

    @classmethod
    def at(cls, params: RobotParams, k_ls: float, l_und: float) -> LinearSpring:
        """A spring of stiffness ``k_ls`` [N/m], length ``l_und`` [m], at the attachments of ``params``."""
        return cls(k_ls, l_und, params.xS2, params.zS2, params.xS4, params.zS4)

    @classmethod
    def tuned(
        cls, params: RobotParams, Tn: float, attachment: tuple[float, float, float, float] | None = None
    ) -> LinearSpring:
        r"""The spring with linearized natural period ``Tn`` [s], statically balanced at ``theta3 = 0``.

        With :math:`k_{ts,eq} = I_{eq}(2\pi/T_n)^2` (Eq. 41) and :math:`M = m_{eq} g l_3`,
        Eqs. (46)-(47):

        .. math::

            k_{ls} = \frac{4 l_o^2}{C^2}\left(k_{ts,eq}
                + \frac{M}{C}\left(B + \frac{C^2}{2 l_o^2}\right)\right),
            \qquad l_{und} = l_o - \frac{2 M l_o}{C k_{ls}}

        Args:
            params: robot parameters (masses, and attachments unless given).
            Tn: natural period [s], > 0.
            attachment: ``(xS2, zS2, xS4, zS4)`` [m]; ``None`` takes those of ``params``.

        Raises:
            ParameterError: ``Tn <= 0``, or no spring with ``l_und >= 0`` gives this period.
        """
        geometry = cls._geometry(params, attachment)
        k_eq = stiffness_for_period(params, Tn)
        moment = gravity_moment(params)
        lo, b, c = geometry.l_o, geometry.B, geometry.C
        k_ls = 4 * lo**2 / c**2 * (k_eq + moment / c * (b + c**2 / (2 * lo**2)))
        l_und = lo - 2 * moment * lo / (c * k_ls)
        if k_ls <= 0 or l_und < 0:
            raise ParameterError(
                f"no linear spring at these attachment points gives Tn = {Tn!r} s: "
                f"it would need k_ls = {k_ls:.6g} N/m and l_und = {l_und:.6g} m"
            )
        return cls(k_ls, l_und, geometry.xS2, geometry.zS2, geometry.xS4, geometry.zS4)

    @classmethod
    def from_length_ratio(
        cls, params: RobotParams, ratio: float, attachment: tuple[float, float, float, float] | None = None
    ) -> LinearSpring:
        r"""The spring with ``l_und = ratio * l_o``, statically balanced at ``theta3 = 0`` (Section 5.3).

        Static balance at :math:`\theta_3 = 0` (Eq. 38 as corrected in ``docs/errata.md``):

        .. math::

            l_o - l_{und} = \frac{2 m_{eq} g l_3\, l_o}{C k_{ls}}
            \;\Rightarrow\; k_{ls} = \frac{2 m_{eq} g l_3\, l_o}{C (l_o - l_{und})}

        Args:
            params: robot parameters.
            ratio: ``l_und / l_o`` [-], in [0, 1).
            attachment: ``(xS2, zS2, xS4, zS4)`` [m]; ``None`` takes those of ``params``.
        """
        if not (isinstance(ratio, (int, float)) and 0 <= ratio < 1):
            raise ParameterError(f"ratio = l_und / l_o must be in [0, 1), got {ratio!r}")
        geometry = cls._geometry(params, attachment)
        lo = geometry.l_o
        l_und = ratio * lo
        k_ls = 2 * gravity_moment(params) * lo / (geometry.C * (lo - l_und))
        return cls(k_ls, l_und, geometry.xS2, geometry.zS2, geometry.xS4, geometry.zS4)

    @classmethod
    def _geometry(
        cls, params: RobotParams, attachment: tuple[float, float, float, float] | None
    ) -> LinearSpring:
        """A unit spring carrying only the attachment geometry (for A, B, C, l_o)."""
        points = attachment if attachment is not None else (params.xS2, params.zS2, params.xS4, params.zS4)
        return cls(1.0, 0.0, *points)

    @property
    def A(self) -> float:
        """``A = xS2^2 + zS2^2 + xS4^2 + zS4^2`` [m^2], Eq. (26)."""
        return self.xS2**2 + self.zS2**2 + self.xS4**2 + self.zS4**2

    @property
    def B(self) -> float:
        """``B = -2 (xS2 xS4 + zS2 zS4)`` [m^2], Eq. (26)."""
        return -2.0 * (self.xS2 * self.xS4 + self.zS2 * self.zS4)

    @property
    def C(self) -> float:
        """``C = 2 (zS2 xS4 - xS2 zS4)`` [m^2], Eq. (26)."""
        return 2.0 * (self.zS2 * self.xS4 - self.xS2 * self.zS4)

    @property
    def l_o(self) -> float:
        """Spring length with the bars horizontal, ``l_o = sqrt(A + B)`` [m]."""
        return math.sqrt(self.A + self.B)

    def length(self, theta3: ArrayLike) -> np.ndarray:
        """Spring length ``S2S4 = sqrt(A + B c3 + C s3)`` [m], Eq. (26)."""
        t = np.asarray(theta3, dtype=float)
        return np.sqrt(self.A + self.B * np.cos(t) + self.C * np.sin(t))

    def tension(self, theta3: ArrayLike) -> np.ndarray:
        """Spring force ``k_ls (S2S4 - l_und)`` [N]; positive in tension."""
        return self.k_ls * (self.length(theta3) - self.l_und)

    def potential(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``k_ls (S2S4 - l_und)^2 / 2`` [J], Eq. (25)."""
        return 0.5 * self.k_ls * (self.length(theta3) - self.l_und) ** 2

    def torque(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``tau_3el,ls = k_ls (d - l_und) (C c3 - B s3) / (2 d)`` [N m], Eq. (37) (erratum of Eq. 28)."""
        t = np.asarray(theta3, dtype=float)
        d = self.length(t)
        return self.k_ls * (d - self.l_und) * (self.C * np.cos(t) - self.B * np.sin(t)) / (2.0 * d)

    def stiffness(self, params: RobotParams, theta3: ArrayLike = 0.0) -> np.ndarray:
        r"""Slope of the elastic moment [N m/rad]; Eq. (45) at ``theta3 = 0``.

        With :math:`d = \overline{S_2S_4}`, :math:`u = C c_3 - B s_3 = 2 d\, d'`:

        .. math::

            \frac{d\tau_{3el}}{d\theta_3} = \frac{k_{ls}}{2}\left(\frac{l_{und} u^2}{2 d^3}
            - \left(1 - \frac{l_{und}}{d}\right)(C s_3 + B c_3)\right)
        """
        t = np.asarray(theta3, dtype=float)
        d = self.length(t)
        u = self.C * np.cos(t) - self.B * np.sin(t)
        w = self.C * np.sin(t) + self.B * np.cos(t)
        return 0.5 * self.k_ls * (self.l_und * u**2 / (2 * d**3) - (1 - self.l_und / d) * w)

    def equivalent_stiffness(self) -> float:
        r"""Equivalent torsional stiffness at ``theta3 = 0``, Eq. (45) [N m/rad].

        .. math::

            k_{ls,eq} = \frac{k_{ls}}{2}\left(\frac{C^2 l_{und}}{2 l_o^3} - B\frac{l_o - l_{und}}{l_o}\right)
        """
        lo = self.l_o
        return 0.5 * self.k_ls * (self.C**2 * self.l_und / (2 * lo**3) - self.B * (lo - self.l_und) / lo)

    def check_range(self, theta3_range: tuple[float, float]) -> None:
        """Raise :class:`ParameterError` if the spring is compressed over the whole range [rad]."""
        theta3 = np.linspace(*theta3_range, 201)
        longest = float(self.length(theta3).max())
        if longest <= self.l_und:
            raise ParameterError(
                f"l_und = {self.l_und:.6g} m leaves the spring in compression over the whole J3 range "
                f"(its longest length there is {longest:.6g} m): it cannot lift the arm"
            )

    def body_forces(
        self, model: pin.Model, data: pin.Data, params: RobotParams, q_tree: np.ndarray
    ) -> np.ndarray:
        """The spring force at S4 on L4 (towards S2) and its reaction at S2 on L2, (N, njoints, 6)."""
        q = np.atleast_2d(q_tree)
        s2, s4 = model.getFrameId("S2"), model.getFrameId("S4")
        j2, j4 = model.frames[s2].parentJoint, model.frames[s4].parentJoint
        p2_local = model.frames[s2].placement.translation
        p4_local = model.frames[s4].placement.translation
        out = np.zeros((q.shape[0], model.njoints, 6))
        rot2, rot4 = np.empty((len(q), 3, 3)), np.empty((len(q), 3, 3))
        pos2, pos4 = np.empty((len(q), 3)), np.empty((len(q), 3))
        for i, qi in enumerate(q):
            pin.forwardKinematics(model, data, qi)
            m2, m4 = data.oMi[j2], data.oMi[j4]
            rot2[i], rot4[i], pos2[i], pos4[i] = m2.rotation, m4.rotation, m2.translation, m4.translation
        p2 = pos2 + rot2 @ p2_local  # world positions of S2 and S4 [m]
        p4 = pos4 + rot4 @ p4_local
        d = np.linalg.norm(p2 - p4, axis=1, keepdims=True)
        force = self.k_ls * (d - self.l_und) * (p2 - p4) / d  # on L4 at S4 [N], world axes
        f4 = np.einsum("nji,nj->ni", rot4, force)
        f2 = -np.einsum("nji,nj->ni", rot2, force)
        out[:, j4, :3], out[:, j4, 3:] = f4, np.cross(p4_local, f4)
        out[:, j2, :3], out[:, j2, 3:] = f2, np.cross(p2_local, f2)
        return out
