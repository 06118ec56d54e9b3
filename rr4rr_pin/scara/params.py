"""The conventional SCARA of the paper's Section 3 comparison, with the RR-4R-R's links.

Section 3 compares the RR-4R-R with a SCARA having the same L0 and L1, a
forearm as long as the bars L3, L4 (``l3``), the same J1, J2 ranges and the
vertical stroke of the RR-4R-R. The paper gives the SCARA no masses; this
model takes every number it shares with the RR-4R-R from its
:class:`~rr4rr_pin.RobotParams` (one owner) and states the rest:

* L1 is the RR-4R-R's L1 (``m1``, ``IG1``, ``lG1``, ``l1``); the J2 housing at
  the elbow is its L2 (``m2``, ``IG2``);
* the forearm is one bar like L3 (``m3``, COM ``lG3``, vertical moment
  ``IP3zz``) of length ``l3`` (the RR-4R-R has two bars, L3 and L4);
* the tip housing at the end of the forearm is its L5 (``m5``, ``IG5``): it holds
  the J4 motor, the ball-screw nut and **the J3 motor**, which therefore moves
  horizontally with the forearm and never vertically;
* the vertical quill (ball-screw spline shaft) of mass ``m_quill`` and vertical
  moment ``I_quill`` (SCARA-only assumptions) moves with the end effector and
  turns with J4; the end effector and payload are the RR-4R-R's ``m6``, ``IG6``;
* the prismatic coordinate is ``q3 = z - (l0 - l5)``, so the stroke
  ``|q3| <= l3 sin(35 deg)`` covers the RR-4R-R's heights.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from ..checks import real, vector
from ..drives.drivetrain import Drivetrain
from ..robot.params import RobotParams


@dataclass(frozen=True)
class ScaraParams:
    """A SCARA built on the links of an RR-4R-R (module docstring).

    Attributes:
        robot: the RR-4R-R whose links and payload the SCARA shares.
        m_quill: mass of the vertical quill [kg] (assumption).
        I_quill: its moment of inertia about the vertical axis [kg m^2] (assumption).
        armature: reflected rotor inertias of J1..J4 [kg m^2, kg m^2, kg, kg m^2]
            (:func:`with_drives`; the robot's own ``armature`` is not read).

    Gravity is the robot's ``g``.
    """

    robot: RobotParams = field(default_factory=RobotParams)
    m_quill: float = 0.5
    I_quill: float = 1.0e-4
    armature: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        real(self.m_quill, "m_quill", 0.0, low_open=True, unit="kg")
        real(self.I_quill, "I_quill", 0.0, low_open=True, unit="kg m^2")
        vector(self.armature, "armature", 4, 0.0, unit="kg m^2 (J3: kg)")

    @property
    def stroke(self) -> tuple[float, float]:
        """Range of the prismatic coordinate ``q3`` [m]: the RR-4R-R's heights."""
        lo, hi = self.robot.theta3_range
        return (-self.robot.l3 * math.sin(hi), -self.robot.l3 * math.sin(lo))

    @property
    def z_offset(self) -> float:
        """End-effector height at ``q3 = 0``, ``l0 - l5`` [m]."""
        return self.robot.l0 - self.robot.l5

    @property
    def vertical_mass(self) -> float:
        """Mass moving with the prismatic joint, ``m_quill + m6`` [kg]."""
        return self.m_quill + self.robot.m6

    def with_payload(self, m_p: float) -> ScaraParams:
        """The same SCARA carrying payload ``m_p`` [kg]."""
        return dataclasses.replace(self, robot=self.robot.with_payload(m_p))


def with_drives(sp: ScaraParams, drivetrain: Drivetrain) -> ScaraParams:
    """The SCARA carrying the rotors of its drives (``armature = n^2 (J_m + J_input)`` per joint)."""
    return dataclasses.replace(sp, armature=drivetrain.armature)
