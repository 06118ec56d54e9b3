r"""The linear coil spring (LS) between S2 on L2 and S4 on L4, Eqs. (25)-(28), (37)-(39), (42)-(47).

.. math::

    V_{e,ls} = \tfrac12 k_{ls}(\overline{S_2S_4} - l_{und})^2, \qquad
    \overline{S_2S_4} = \sqrt{A + B c_3 + C s_3}

The attachment points belong to the spring (:class:`Attachment`), and every
path reads them there: the closed form through ``A, B, C`` (Eq. 26), the
Pinocchio model through a :class:`~rr4rr_pin.chain.forces.PointToPointSpring`
whose ends are S2 (offset from the frame ``pivot24`` of L2) and S4 (offset
from the body frame of L4). The spring pulls S4 towards S2 when in tension.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike

from ..chain.forces import ForceElement, PointToPointSpring
from ..checks import expects, real
from ..errors import ParameterError
from ..robot.closed_form import constants
from ..robot.params import RobotParams
from ..robot.urdf import S2_FRAME, S4_FRAME
from .base import Balancing, as_angles, check_finite, gravity_moment, stiffness_for_period

#: Samples of the J3 range on which a spring is checked against a robot.
RANGE_SAMPLES = 201
#: Largest |coordinate| of an attachment point [m]: a spring on a robot of any size.
MAX_COORDINATE = 10.0
#: Largest coil stiffness [N/m] and undeformed length [m]: beyond any spring that can be made.
MAX_K_LS = 1e10
MAX_L_UND = 100.0


@dataclass(frozen=True)
class Attachment:
    """Where the coil spring is attached (Fig. 4, Eq. 26).

    Attributes:
        xS2, zS2: S2 on L2, from the pivot of L4, horizontal and vertical [m].
        xS4, zS4: S4 on L4, in the bar frame (along and across the bar) [m].
    """

    xS2: float = 0.0667
    zS2: float = 0.360
    xS4: float = 0.350
    zS4: float = 0.050

    def __post_init__(self) -> None:
        for name in ("xS2", "zS2", "xS4", "zS4"):
            real(getattr(self, name), name, -MAX_COORDINATE, MAX_COORDINATE, unit="m")
        if self.C <= 0:
            raise ParameterError(
                f"attachment {self} gives C = 2 (zS2 xS4 - xS2 zS4) = {self.C:.6g} m^2 <= 0: "
                "the spring cannot lift the arm at theta3 = 0"
            )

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
        t = as_angles(theta3)
        return np.sqrt(self.A + self.B * np.cos(t) + self.C * np.sin(t))

    def basis_of(self, c3: np.ndarray, s3: np.ndarray) -> np.ndarray:
        """The LS moment basis ``[u / 2, -u / (2 d)]`` from ``cos, sin`` of theta3, (N, 2) (Eq. 37).

        ``u = C c3 - B s3``, ``d = sqrt(A + B c3 + C s3)``: :meth:`LinearSpring.moment_basis` for a
        caller that holds the cosines and sines of its angles (the designer, for many attachments).
        """
        u = self.C * c3 - self.B * s3
        return np.column_stack((0.5 * u, -0.5 * u / np.sqrt(self.A + self.B * c3 + self.C * s3)))

    def to_dict(self) -> dict[str, float]:
        """The coordinates by name [m] (the ``[spring]`` table writes them flat)."""
        return {"xS2": self.xS2, "zS2": self.zS2, "xS4": self.xS4, "zS4": self.zS4}

    def scaled(self, horizontal: float, vertical: float) -> Attachment:
        """Re-anchored by scaling: x by ``horizontal``, z by ``vertical`` [-] (e.g. l3'/l3, l2'/l2)."""
        check_finite(horizontal=horizontal, vertical=vertical)
        return Attachment(
            self.xS2 * horizontal, self.zS2 * vertical, self.xS4 * horizontal, self.zS4 * vertical
        )

    def check_fits(self, params: RobotParams) -> None:
        """Raise :class:`ParameterError` if S4 is off the bar L4 or S2 below the base of the robot."""
        if not 0.0 <= self.xS4 <= params.l3:
            raise ParameterError(
                f"attachment xS4 = {self.xS4:.6g} m does not fit the robot: S4 must lie on L4, "
                f"in [0, l3] = [0, {params.l3:.6g}] m "
                "(move it: xS4 in the [spring] table, or Attachment.scaled)"
            )
        if params.l0 - params.l2 + self.zS2 < 0.0:
            raise ParameterError(
                f"attachment zS2 = {self.zS2:.6g} m does not fit the robot: S2 would lie below the base "
                f"(the pivot of L4 is l0 - l2 = {params.l0 - params.l2:.6g} m above it)"
            )


#: The attachment of Section 5.3.
PAPER_ATTACHMENT = Attachment()


class _Tuning:
    """Eqs. (46)-(47) at one attachment and robot: ``k_ts,eq -> (k_ls, l_und)``, written once.

    The factors that do not depend on the period are computed once, each as the whole expression
    computes it (the same bits): :meth:`LinearSpring.tuned` and :meth:`LinearSpring.tuner` call it.
    """

    def __init__(self, params: RobotParams, attachment: Attachment):
        moment = gravity_moment(params)
        lo, b, c = attachment.l_o, attachment.B, attachment.C
        self.inertia = constants(params).I_eq
        self.lo, self.c = lo, c
        self.scale = 4 * lo**2 / c**2
        self.shift = moment / c * (b + c**2 / (2 * lo**2))
        self.lift = 2 * moment * lo

    def __call__(self, k_eq: float) -> tuple[float, float]:
        """``(k_ls [N/m], l_und [m])`` for the equivalent torsional stiffness ``k_eq`` [N m/rad]."""
        k_ls = self.scale * (k_eq + self.shift)
        return k_ls, self.lo - self.lift / (self.c * k_ls)


@dataclass(frozen=True)
class LinearSpring(Balancing):
    """LS: coil spring between S2 on L2 and S4 on L4, Eqs. (25)-(26).

    Attributes:
        k_ls: stiffness [N/m], > 0.
        l_und: undeformed length [m], >= 0.
        attachment: the attachment points (the one owner of ``xS2 .. zS4``).

    Raises:
        ParameterError: a value is NaN, ``k_ls <= 0`` or ``l_und < 0``.
    """

    k_ls: float
    l_und: float
    attachment: Attachment = field(default=PAPER_ATTACHMENT)
    label: ClassVar[str] = "LS"

    def __post_init__(self) -> None:
        real(self.k_ls, "k_ls", 0.0, MAX_K_LS, low_open=True, unit="N/m")
        real(self.l_und, "l_und", 0.0, MAX_L_UND, unit="m")
        if not isinstance(self.attachment, Attachment):
            raise ParameterError(f"attachment must be an Attachment, got {self.attachment!r}")

    @classmethod
    @expects(params=RobotParams, attachment=Attachment)
    def tuned(
        cls, params: RobotParams, T_n: float, attachment: Attachment = PAPER_ATTACHMENT
    ) -> LinearSpring:
        r"""The spring with linearized natural period ``T_n`` [s], statically balanced at ``theta3 = 0``.

        With :math:`k_{ts,eq} = I_{eq}(2\pi/T_n)^2` (Eq. 41) and :math:`M = m_{eq} g l_3`,
        Eqs. (46)-(47):

        .. math::

            k_{ls} = \frac{4 l_o^2}{C^2}\left(k_{ts,eq}
                + \frac{M}{C}\left(B + \frac{C^2}{2 l_o^2}\right)\right),
            \qquad l_{und} = l_o - \frac{2 M l_o}{C k_{ls}}

        Args:
            params: robot parameters.
            T_n: natural period [s], > 0.
            attachment: where the spring is attached (default: Section 5.3).

        Raises:
            ParameterError: ``T_n <= 0``, or no spring with ``l_und >= 0`` gives this period.
        """
        k_ls, l_und = _Tuning(params, attachment)(stiffness_for_period(params, T_n))
        if not (k_ls > 0 and l_und >= 0):
            raise ParameterError(
                f"no linear spring at these attachment points gives T_n = {T_n!r} s: "
                f"it would need k_ls = {k_ls:.6g} N/m and l_und = {l_und:.6g} m"
            )
        return cls(k_ls, l_und, attachment)

    @classmethod
    @expects(params=RobotParams, attachment=Attachment)
    def tuner(
        cls, params: RobotParams, attachment: Attachment = PAPER_ATTACHMENT
    ) -> Callable[[float], np.ndarray | None]:
        """``T_n -> tuned(params, T_n, attachment).moment_coefficients(params)`` (2, 1), without the device.

        A root search's many periods: the arithmetic of :meth:`tuned` (the same bits), its checks
        and :meth:`check_fits` reduced to comparisons (the spring's lengths over the J3 range are
        the attachment's, computed once). ``None`` for a period that a check might refuse (the
        caller tunes that one the full way, for its reason).
        """
        tuning = _Tuning(params, attachment)
        try:
            attachment.check_fits(params)
        except ParameterError:
            return lambda T_n: None
        d = attachment.length(np.linspace(*params.theta3_range, RANGE_SAMPLES))
        longest = float(d.max()) if d.min() > 0.0 else -math.inf

        def coefficients(T_n: float) -> np.ndarray | None:
            if not (isinstance(T_n, float) and 0.0 < T_n < math.inf):
                return None
            k_eq = tuning.inertia * (2.0 * math.pi / T_n) ** 2  # stiffness_for_period's
            if not 0.0 < k_eq < math.inf:
                return None
            k_ls, l_und = tuning(k_eq)
            if not (0.0 < k_ls <= MAX_K_LS and 0.0 <= l_und <= MAX_L_UND and l_und < longest):
                return None
            return np.array([[k_ls], [k_ls * l_und]])  # moment_coefficients'

        return coefficients

    @classmethod
    @expects(params=RobotParams, attachment=Attachment)
    def from_length_ratio(
        cls, params: RobotParams, ratio: float, attachment: Attachment = PAPER_ATTACHMENT
    ) -> LinearSpring:
        r"""The spring with ``l_und = ratio * l_o``, statically balanced at ``theta3 = 0`` (Section 5.3).

        Static balance at :math:`\theta_3 = 0` (Eq. 38 as corrected in ``docs/errata.md``):

        .. math::

            l_o - l_{und} = \frac{2 m_{eq} g l_3\, l_o}{C k_{ls}}
            \;\Rightarrow\; k_{ls} = \frac{2 m_{eq} g l_3\, l_o}{C (l_o - l_{und})}

        Args:
            params: robot parameters.
            ratio: ``l_und / l_o`` [-], in [0, 1).
            attachment: where the spring is attached (default: Section 5.3).
        """
        check_finite(ratio=ratio)
        if not 0 <= ratio < 1:
            raise ParameterError(f"ratio = l_und / l_o must be in [0, 1), got {ratio!r}")
        lo = attachment.l_o
        l_und = ratio * lo
        k_ls = 2 * gravity_moment(params) * lo / (attachment.C * (lo - l_und))
        return cls(k_ls, l_und, attachment)

    @property
    def name(self) -> str:
        """``LS (k_ls = ..., l_und = ...)``."""
        return f"LS (k_ls = {self.k_ls:.4g} N/m, l_und = {self.l_und:.4g} m)"

    @property
    def A(self) -> float:
        """``A`` of the attachment [m^2], Eq. (26)."""
        return self.attachment.A

    @property
    def B(self) -> float:
        """``B`` of the attachment [m^2], Eq. (26)."""
        return self.attachment.B

    @property
    def C(self) -> float:
        """``C`` of the attachment [m^2], Eq. (26)."""
        return self.attachment.C

    @property
    def l_o(self) -> float:
        """Spring length with the bars horizontal [m]."""
        return self.attachment.l_o

    def length(self, theta3: ArrayLike) -> np.ndarray:
        """Spring length ``S2S4`` [m], Eq. (26)."""
        return self.attachment.length(theta3)

    def tension(self, theta3: ArrayLike) -> np.ndarray:
        """Spring force ``k_ls (S2S4 - l_und)`` [N]; positive in tension."""
        return self.k_ls * (self.length(theta3) - self.l_und)

    def potential(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``k_ls (S2S4 - l_und)^2 / 2`` [J], Eq. (25)."""
        return 0.5 * self.k_ls * (self.length(theta3) - self.l_und) ** 2

    def torque(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``tau_3el,ls = k_ls (d - l_und) (C c3 - B s3) / (2 d)`` [N m], Eq. (37) (erratum of Eq. 28)."""
        t = as_angles(theta3)
        d = self.length(t)
        return self.k_ls * (d - self.l_und) * (self.C * np.cos(t) - self.B * np.sin(t)) / (2.0 * d)

    def stiffness(self, params: RobotParams, theta3: ArrayLike = 0.0) -> np.ndarray:
        r"""Slope of the elastic moment [N m/rad]; Eq. (45) at ``theta3 = 0``.

        With :math:`d = \overline{S_2S_4}`, :math:`u = C c_3 - B s_3 = 2 d\, d'`:

        .. math::

            \frac{d\tau_{3el}}{d\theta_3} = \frac{k_{ls}}{2}\left(\frac{l_{und} u^2}{2 d^3}
            - \left(1 - \frac{l_{und}}{d}\right)(C s_3 + B c_3)\right)
        """
        t = as_angles(theta3)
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

    def check_fits(self, params: RobotParams) -> None:
        """The attachment fits the robot, and the spring can lift the arm somewhere in its J3 range.

        Raises:
            ParameterError: S4 off L4, S2 below the base, the two ends meeting, or the
                spring compressed over the whole J3 range of ``params``.
        """
        self.attachment.check_fits(params)
        theta3 = np.linspace(*params.theta3_range, RANGE_SAMPLES)
        d = self.length(theta3)
        if d.min() <= 0.0:
            raise ParameterError(f"the ends of {self.name} meet inside the J3 range of the robot")
        if d.max() <= self.l_und:
            raise ParameterError(
                f"l_und = {self.l_und:.6g} m leaves {self.name} in compression over the whole J3 range "
                f"of the robot (its longest length there is {d.max():.6g} m): it cannot lift the arm"
            )

    def elements(self, params: RobotParams) -> list[ForceElement]:
        """A two-point spring from S2 (on L2, from ``pivot24``) to S4 (on L4)."""
        a = self.attachment
        return [
            PointToPointSpring(
                S2_FRAME, S4_FRAME, self.k_ls, self.l_und, (a.xS2, 0.0, a.zS2), (a.xS4, 0.0, a.zS4)
            )
        ]

    def moment_basis(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """``[u / 2, -u / (2 d)]`` with ``u = C c3 - B s3``, ``d = S2S4``, (N, 2)."""
        t = np.ravel(as_angles(theta3))
        return self.attachment.basis_of(np.cos(t), np.sin(t))

    def moment_coefficients(self, params: RobotParams) -> np.ndarray:
        """``[k_ls, k_ls l_und]``."""
        return np.array([self.k_ls, self.k_ls * self.l_und])
