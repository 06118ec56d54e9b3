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

import numpy as np
from numpy.typing import ArrayLike

from ..errors import ParameterError
from ._checks import check_number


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

    Raises:
        ParameterError: a value that is not finite and positive, or ``tau_peak < tau_cont``.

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
        for field in ("k_t", "tau_cont", "tau_peak", "speed_max"):
            check_number(field, getattr(self, field))
        check_number("R", self.R, strict=False)
        check_number("J_m", self.J_m, strict=False)
        if self.voltage is not None:
            check_number("voltage", self.voltage)
        if self.tau_peak < self.tau_cont:
            raise ParameterError(
                f"tau_peak must be >= tau_cont = {self.tau_cont!r} N m, got {self.tau_peak!r} ({self.name})"
            )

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
