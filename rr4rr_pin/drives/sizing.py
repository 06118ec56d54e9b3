r"""Motor sizing of a cycle: RMS, peak and speed against the motor's ratings, with margins.

For each axis the check compares

* the RMS motor torque :math:`\sqrt{\frac1T\int\tau_m^2}` with the continuous torque,
* the peak :math:`|\tau_m|` with the peak torque,
* the peak :math:`|\omega_m|` with the maximum speed,
* every operating point :math:`(\omega_m, \tau_m)` with the envelope
  :meth:`~rr4rr_pin.drives.motor.Motor.max_torque_at` (peak, speed and voltage limits).

A margin is ``rating / required - 1``: 0.25 means 25 % of headroom, a negative
margin a failed check. The RMS check assumes the cycle repeats back to back
(the stops are part of the cycle).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..checks import expects
from .drivetrain import Drivetrain
from .energy import DriveCycle

CHECKS = ("rms", "peak", "speed", "envelope")


@dataclass(frozen=True)
class AxisSizing:
    """The sizing of one axis.

    Attributes:
        motor: the motor's name.
        rms: RMS motor torque [N m]; ``tau_cont`` [N m] its rating.
        peak: peak |tau_m| [N m]; ``tau_peak`` its rating.
        speed: peak |omega_m| [rad/s]; ``speed_max`` its rating.
        outside: number of operating points outside the envelope.
        margins: ``rating / required - 1`` for ``rms``, ``peak``, ``speed``
            (``inf`` when nothing is required).

    """

    motor: str
    rms: float
    tau_cont: float
    peak: float
    tau_peak: float
    speed: float
    speed_max: float
    outside: int
    margins: dict[str, float]

    @property
    def passes(self) -> bool:
        """Every margin >= 0 and no operating point outside the envelope."""
        return self.outside == 0 and all(m >= 0.0 for m in self.margins.values())

    @property
    def failed(self) -> list[str]:
        """The checks that fail (names from :data:`CHECKS`)."""
        bad = [k for k, m in self.margins.items() if m < 0.0]
        return bad + (["envelope"] if self.outside else [])


def _margin(rating: float, required: float) -> float:
    return float(rating / required - 1.0) if required > 0.0 else float("inf")


@expects(cycle=DriveCycle, drivetrain=Drivetrain)
def size_axes(cycle: DriveCycle, drivetrain: Drivetrain) -> list[AxisSizing]:
    """The sizing check of each axis J1..J4 of a drive cycle (module docstring)."""
    out = []
    rms, peak, speed = cycle.rms_torque, cycle.peak_torque, cycle.peak_speed
    for i, drive in enumerate(drivetrain.drives):
        m = drive.motor
        limit = m.max_torque_at(cycle.motor_speed[:, i])
        # 1e-12 relative: an operating point exactly on the envelope is inside.
        outside = int(np.count_nonzero(np.abs(cycle.motor_torque[:, i]) > limit * (1.0 + 1e-12)))
        margins = {
            "rms": _margin(m.tau_cont, rms[i]),
            "peak": _margin(m.tau_peak, peak[i]),
            "speed": _margin(m.speed_max, speed[i]),
        }
        out.append(
            AxisSizing(
                m.name,
                float(rms[i]),
                m.tau_cont,
                float(peak[i]),
                m.tau_peak,
                float(speed[i]),
                m.speed_max,
                outside,
                margins,
            )
        )
    return out
