r"""The ball screw of the SCARA's vertical axis, as a drive of the prismatic joint.

A screw of lead :math:`p` [m/rev] turns :math:`2\pi/p` radians per metre of
stroke, so it is a gear of ratio :math:`n = 2\pi/p` [rad/m] between the motor
torque and the axial force: :math:`\tau_m = F p / (2\pi\eta)` when the motor
drives the load, :math:`F p\,\eta_b/(2\pi)` when the load back-drives it. The
screw's inertia turns with the motor (:attr:`Drive.input_inertia`) and is
seen at the quill as the mass :math:`(2\pi/p)^2 (J_m + J_s)`.

Assumption (stated in the report): the J3 motor sits on the forearm tip,
coaxial with the screw (no belt), driving the screw, the nut fixed to the
quill; its mass is in the tip housing and never moves vertically.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..checks import real
from ..drives.drive import Drive
from ..drives.friction import Friction
from ..drives.motor import Motor


@dataclass(frozen=True)
class BallScrew:
    """A ball screw and the friction of the vertical axis (guide and spline).

    Attributes:
        lead: lead ``p`` [m/rev].
        efficiency: forward efficiency ``eta`` in (0, 1].
        screw_inertia: inertia of the screw about its axis ``J_s`` [kg m^2].
        friction: friction of the vertical axis [N, N s/m].
        backdrive_efficiency: back-drive efficiency ``eta_b``; ``None``: ``2 - 1/eta``
            (the textbook estimate for a ball screw; clipped at 0).
    """

    lead: float
    efficiency: float
    screw_inertia: float
    friction: Friction = field(default_factory=Friction)
    backdrive_efficiency: float | None = None

    def __post_init__(self) -> None:
        real(self.lead, "lead", 0.0, low_open=True, unit="m/rev")
        real(self.efficiency, "efficiency", 0.0, 1.0, low_open=True)
        real(self.screw_inertia, "screw_inertia", 0.0, unit="kg m^2")
        if self.backdrive_efficiency is not None:
            real(self.backdrive_efficiency, "backdrive_efficiency", 0.0, 1.0)

    @property
    def ratio(self) -> float:
        """``2 pi / p`` [rad/m]."""
        return 2.0 * math.pi / self.lead

    @property
    def back_efficiency(self) -> float:
        """The back-drive efficiency used [-]."""
        if self.backdrive_efficiency is not None:
            return self.backdrive_efficiency
        return max(0.0, 2.0 - 1.0 / self.efficiency)

    def drive(self, motor: Motor) -> Drive:
        """The drive of the prismatic joint J3 with ``motor`` on the screw."""
        return Drive(
            motor,
            gear_ratio=self.ratio,
            gear_efficiency=self.efficiency,
            friction=self.friction,
            input_inertia=self.screw_inertia,
            backdrive_efficiency=self.back_efficiency,
        )
