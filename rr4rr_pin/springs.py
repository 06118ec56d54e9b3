r"""The four balancing cases of the paper: WB, EB, TS, LS (Sections 4.1, 4.2, 5, 6).

Every balancing device acts on the four-bar only, through an elastic potential
:math:`V_e(\theta_3)`. Its *elastic moment* :math:`\tau_{3el} = dV_e/d\theta_3`
enters the crank torque with a plus sign (Eqs. 24, 28, 33, 37):

.. math::

    \tau_3 = \dots - m_{eq} g l_3 c_3 + \tau_{3el}(\theta_3)

* :class:`WithoutBalancing` (WB): :math:`V_e = 0`.
* :class:`ExactBalancing` (EB): :math:`\tau_{3el} = m_{eq} g l_3 c_3` at every
  :math:`\theta_3` (indifferent equilibrium), for the robot's current payload
  (a self-regulating device, the paper's ref. [25]).
* :class:`TorsionalSpring` (TS, Eq. 22): :math:`V_e = \tfrac12 k_{ts}(\theta_3 - \theta_{3n})^2`.
* :class:`LinearSpring` (LS, Eqs. 25-26): a coil spring between S2 on L2 and S4 on
  L4, :math:`V_e = \tfrac12 k_{ls}(\overline{S_2S_4} - l_{und})^2` with
  :math:`\overline{S_2S_4} = \sqrt{A + B c_3 + C s_3}`.

Each device also gives the spatial forces it puts on the bodies, in the
format of :meth:`rr4rr_pin.Robot.inverse_dynamics` (``fext``): a couple
between L2 and L3 about the J3 axis for WB/EB/TS, and for LS the spring force
along S4->S2 applied at S4 on L4 with its reaction at S2 on L2.

Tuning for a wanted natural period is in :mod:`rr4rr_pin.tuning`.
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
        _check_finite(k_ts=self.k_ts, theta3n=self.theta3n)
        if self.k_ts <= 0:
            raise ParameterError(f"k_ts must be > 0 N m/rad, got {self.k_ts!r}")

    @classmethod
    def tuned(cls, params: RobotParams, Tn: float) -> TorsionalSpring:
        r"""The spring with linearized natural period ``Tn`` [s], statically balanced at ``theta3 = 0``.

        Eq. (41) gives the stiffness and Eq. (34) the preload:

        .. math::

            k_{ts} = I_{eq}\left(\frac{2\pi}{T_n}\right)^2, \qquad \theta_{3n} = -\frac{m_{eq} g l_3}{k_{ts}}
        """
        k_ts = stiffness_for_period(params, Tn)
        return cls(k_ts, -gravity_moment(params) / k_ts)

    @classmethod
    def balanced(cls, params: RobotParams, k_ts: float) -> TorsionalSpring:
        """A spring of stiffness ``k_ts`` [N m/rad] preloaded to balance at ``theta3 = 0`` (Eq. 34)."""
        if not (isinstance(k_ts, (int, float)) and math.isfinite(k_ts) and k_ts > 0):
            raise ParameterError(f"k_ts must be > 0 N m/rad, got {k_ts!r}")
        return cls(float(k_ts), -gravity_moment(params) / k_ts)

    def potential(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``k_ts (theta3 - theta3n)^2 / 2`` [J]."""
        return 0.5 * self.k_ts * (np.asarray(theta3, dtype=float) - self.theta3n) ** 2

    def torque(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``tau_3el,ts = k_ts (theta3 - theta3n)`` [N m], Eq. (33)."""
        return self.k_ts * (np.asarray(theta3, dtype=float) - self.theta3n)

    def stiffness(self, params: RobotParams, theta3: ArrayLike = 0.0) -> np.ndarray:
        """``k_ts`` [N m/rad] at every angle."""
        return np.full_like(np.asarray(theta3, dtype=float), self.k_ts)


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
        _check_finite(
            k_ls=self.k_ls, l_und=self.l_und, xS2=self.xS2, zS2=self.zS2, xS4=self.xS4, zS4=self.zS4
        )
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


_PAPER_THETA3_RANGE = RobotParams().theta3_range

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


def _check_finite(**values: float) -> None:
    for name, value in values.items():
        if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
            raise ParameterError(f"{name} must be a finite number, got {value!r}")
