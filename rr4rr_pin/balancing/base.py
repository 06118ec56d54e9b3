r"""The balancing device of the four-bar: the interface, and the tuning relations (Sections 4-6).

Every balancing device acts on the four-bar only, through an elastic potential
:math:`V_e(\theta_3)`. Its *elastic moment* :math:`\tau_{3el} = dV_e/d\theta_3`
enters the crank torque with a plus sign (Eqs. 24, 28, 33, 37):

.. math::

    \tau_3 = \dots - m_{eq} g l_3 c_3 + \tau_{3el}(\theta_3)

A device gives the same quantity to both paths, from its own fields alone:

* the closed form reads :meth:`Balancing.torque`, :meth:`~Balancing.potential`,
  :meth:`~Balancing.stiffness`;
* the Pinocchio path reads :meth:`Balancing.elements`: force elements attached
  to the frames of the robot's model (:mod:`rr4rr_pin.chain.forces`);
* the design maps read :meth:`~Balancing.moment_basis` and
  :meth:`~Balancing.moment_coefficients`, with
  ``torque = moment_basis @ moment_coefficients`` exactly.

:meth:`Balancing.check_fits` refuses a device whose geometry does not fit the
robot it is used on, naming both.
"""

from __future__ import annotations

import dataclasses
import math
from abc import ABC, abstractmethod
from typing import Any, ClassVar

import numpy as np
from numpy.typing import ArrayLike

from ..chain.forces import ForceElement
from ..checks import is_real, real, shown
from ..errors import ParameterError
from ..robot.closed_form import constants
from ..robot.params import RobotParams


class Balancing(ABC):
    """A balancing device of the four-bar: potential, elastic moment, body forces, basis."""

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

    @abstractmethod
    def elements(self, params: RobotParams) -> list[ForceElement]:
        """The force elements the device puts on the Pinocchio model of the robot ``params``."""

    @abstractmethod
    def moment_basis(self, params: RobotParams, theta3: ArrayLike) -> np.ndarray:
        """Time series the elastic moment is a linear combination of, (N, m)."""

    @abstractmethod
    def moment_coefficients(self, params: RobotParams) -> np.ndarray:
        """Coefficients (m,) with ``torque = moment_basis @ moment_coefficients``."""

    def check_fits(self, params: RobotParams) -> None:  # noqa: B027 - most devices fit every robot
        """Raise :class:`ParameterError` if the device does not fit the robot ``params`` (names both)."""

    @property
    def name(self) -> str:
        """The device's label with its parameters, for legends and logs."""
        return self.label

    def to_dict(self) -> dict[str, Any]:
        """The ``[spring]`` table of the device: ``kind`` (its label) and its fields, SI units.

        A field that is itself an object with ``to_dict`` (the LS attachment) is written flat;
        :class:`~rr4rr_pin.balancing.spec.SpringSpec` reads the table back to an equal device.
        """
        out: dict[str, Any] = {"kind": self.label}
        for f in dataclasses.fields(self):  # type: ignore[arg-type]
            value = getattr(self, f.name)
            if hasattr(value, "to_dict"):
                out.update(value.to_dict())
            else:
                out[f.name] = value
        return out


def gravity_moment(params: RobotParams) -> float:
    """``m_eq g l3`` [N m]: the gravity moment on J3 with the bars horizontal (Eq. 21)."""
    return constants(params).m_eq * params.g * params.l3


def check_period(T_n: object, name: str = "T_n") -> float:
    """``T_n`` as a float, or a :class:`ParameterError` naming it: a finite period > 0 s."""
    if not is_real(T_n) or float(T_n) <= 0:  # type: ignore[arg-type]
        raise ParameterError(f"{name} must be a finite period > 0 s, got {shown(T_n)}")
    return float(T_n)  # type: ignore[arg-type]


def stiffness_for_period(params: RobotParams, T_n: float) -> float:
    """Torsional stiffness [N m/rad] whose linearized natural period is ``T_n`` [s], Eq. (41)."""
    period = check_period(T_n)
    try:
        k = constants(params).I_eq * (2.0 * math.pi / period) ** 2
    except OverflowError:
        k = math.inf
    if not (math.isfinite(k) and k > 0):
        raise ParameterError(
            f"T_n = {period!r} s needs a stiffness of {k!r} N m/rad: out of any physical range; "
            "choose a period of the order of the task's (0.1 to 10 s)"
        )
    return k


def period_for_stiffness(params: RobotParams, k: float) -> float:
    """Linearized natural period [s] of a stiffness ``k`` [N m/rad], Eqs. (41)/(44); inf if k <= 0."""
    return 2.0 * math.pi * math.sqrt(constants(params).I_eq / k) if k > 0 else math.inf


def check_finite(**values: float) -> None:
    """Raise :class:`ParameterError` naming the first value that is not a finite number."""
    for name, value in values.items():
        real(value, name)


def as_angles(theta3: ArrayLike) -> np.ndarray:
    """Crank angles as a float array [rad]."""
    return np.asarray(theta3, dtype=float)
