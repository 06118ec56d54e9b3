r"""An electric motor: torque constant, winding resistance, rotor inertia and ratings.

The motor is the permanent-magnet machine of a servo axis, described in SI
units at its shaft. In SI units the back-EMF constant equals the torque
constant, so the current and the electrical power at the terminals are

.. math::

    i = \tau_m / k_t, \qquad P_e = \tau_m \omega_m + R\,i^2
      = \tau_m \omega_m + \frac{R}{k_t^2}\tau_m^2

(the inverter and the iron losses are left out). The ratings bound the
operating points: the continuous torque (thermal, compared with the RMS torque
of a cycle), the peak torque, the maximum speed and, when a supply voltage is
given, the voltage limit :math:`k_t\omega_m + R\,|i| \le U`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..checks import real, text
from ..errors import ParameterError
from .files import build, plain

#: The physical range of each field [low, high] (SI): the smallest servo to the largest torque motor made,
#: with a wide margin; beyond them a number is a unit mistake (mN m/A as N m/A, rpm as rad/s), not a motor.
RANGES = {
    "k_t": (1e-4, 1e3),
    "R": (0.0, 1e4),
    "J_m": (0.0, 1e2),
    "tau_cont": (1e-4, 1e6),
    "tau_peak": (1e-4, 1e6),
    "speed_max": (1e-2, 1e5),
    "voltage": (1.0, 1e5),
}

#: The unit of each field of a motor (messages, and the JSON of a motor: :mod:`rr4rr_pin.units`).
UNITS = {
    "k_t": "N m/A",
    "R": "ohm",
    "J_m": "kg m^2",
    "tau_cont": "N m",
    "tau_peak": "N m",
    "speed_max": "rad/s",
    "voltage": "V",
}


@dataclass(frozen=True)
class Motor:
    """A servo motor, values at its shaft.

    Attributes:
        k_t: torque constant [N m/A] (equal to the back-EMF constant [V s/rad]).
        R: winding resistance, phase to phase equivalent [ohm].
        J_m: rotor inertia [kg m^2].
        tau_cont: continuous (stall) torque [N m].
        tau_peak: peak torque [N m], at least ``tau_cont``.
        speed_max: maximum speed [rad/s].
        voltage: supply voltage of the voltage limit [V]; ``None``: no voltage limit.
        name: its name in a catalogue.

    The numbers are stored as Python floats (an ``int`` or a numpy scalar given is converted).

    Raises:
        ParameterError: a value that is not a finite number > 0 (``R`` and ``J_m``: >= 0),
            ``tau_peak < tau_cont``, or a name that is not a non-empty string.

    """

    k_t: float
    R: float
    J_m: float
    tau_cont: float
    tau_peak: float
    speed_max: float
    voltage: float | None = None
    name: str = "motor"

    def __post_init__(self) -> None:
        text(self.name, "name")
        for field, (low, high) in RANGES.items():
            value = getattr(self, field)
            if field != "voltage" or value is not None:
                object.__setattr__(self, field, real(value, field, low, high, unit=UNITS[field]))
        if self.tau_peak < self.tau_cont:
            raise ParameterError(
                f"tau_peak must be >= tau_cont = {self.tau_cont!r} N m, got {self.tau_peak!r} ({self.name})"
            )

    @classmethod
    def from_dict(cls, data: Any, where: str = "motor") -> Motor:
        """A motor from a table of its fields (as :meth:`to_dict` gives).

        Args:
            data: the table: ``k_t``, ``R``, ``J_m``, ``tau_cont``, ``tau_peak``, ``speed_max``
                (required), ``voltage`` and ``name`` (optional), SI units.
            where: what the table is, for the messages.

        Raises:
            ParameterError: not a table, an unknown or missing field, or an invalid value.
        """
        return build(cls, data, where)

    def to_dict(self) -> dict[str, Any]:
        """The motor as a full table of its fields: its name, then floats (no ``voltage`` if ``None``)."""
        return {"name": self.name} | plain(self)

    @property
    def copper_coefficient(self) -> float:
        """``R / k_t^2`` [W/(N m)^2]: copper loss per squared torque."""
        return self.R / self.k_t**2

    def max_torque_at(self, speed: ArrayLike) -> np.ndarray:
        """Largest |torque| [N m] the motor gives at ``speed`` [rad/s], any shape: the envelope.

        ``tau_peak`` up to ``speed_max`` and 0 beyond; with a voltage ``U`` also
        at most ``k_t (U - k_t |omega|) / R`` (the voltage limit, motoring).
        """
        w = np.abs(np.asarray(speed, dtype=float))
        limit = np.where(w <= self.speed_max, self.tau_peak, 0.0)
        if self.voltage is not None:
            emf = self.voltage - self.k_t * w
            if self.R > 0.0:
                limit = np.minimum(limit, np.maximum(0.0, self.k_t * emf / self.R))
            else:
                limit = np.where(emf >= 0.0, limit, 0.0)
        return limit

    @property
    def size(self) -> float:
        """The order in which a catalogue is tried: the continuous torque [N m]."""
        return self.tau_cont

    def __str__(self) -> str:
        return (
            f"{self.name}: k_t {self.k_t:g} N m/A, R {self.R:g} ohm, J_m {self.J_m:g} kg m^2, "
            f"{self.tau_cont:g}/{self.tau_peak:g} N m, {self.speed_max * 30 / math.pi:g} rpm"
        )
