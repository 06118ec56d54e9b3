"""The drives of J1..J4 and their driver, and the robot that carries their rotors.

:func:`with_drives` is the one place where a drive changes the robot: it
writes the reflected rotor inertias ``n^2 J_m`` into ``RobotParams.armature``,
which the Pinocchio model (``model.armature``), the closed form and ``I_eq``
(so the natural period and the spring tuning, Eq. 41) read.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

from ..errors import ParameterError
from ..robot.params import RobotParams
from .drive import Drive
from .driver import Driver


@dataclass(frozen=True)
class Drivetrain:
    """The four drives of J1..J4 and the driver.

    Attributes:
        drives: the drives of J1, J2, J3, J4.
        driver: the driver (regeneration).

    """

    drives: tuple[Drive, Drive, Drive, Drive]
    driver: Driver = field(default_factory=Driver)

    def __post_init__(self) -> None:
        if len(self.drives) != 4 or not all(isinstance(d, Drive) for d in self.drives):
            raise ParameterError(f"drives must be 4 Drive objects (J1..J4), got {self.drives!r}")

    @property
    def armature(self) -> tuple[float, float, float, float]:
        """Reflected rotor inertias of J1..J4 [kg m^2]."""
        a, b, c, d = (drive.reflected_inertia for drive in self.drives)
        return (a, b, c, d)

    def with_drive(self, axis: int, drive: Drive) -> Drivetrain:
        """The same drivetrain with the drive of joint ``axis`` (0..3) replaced."""
        if axis not in range(4):
            raise ParameterError(f"axis must be 0..3 (J1..J4), got {axis!r}")
        drives = list(self.drives)
        drives[axis] = drive
        return dataclasses.replace(self, drives=(drives[0], drives[1], drives[2], drives[3]))

    def with_driver(self, driver: Driver) -> Drivetrain:
        """The same drives with another driver."""
        return dataclasses.replace(self, driver=driver)


def with_drives(params: RobotParams, drivetrain: Drivetrain) -> RobotParams:
    """The robot ``params`` carrying the rotors of the drives (``armature = n^2 J_m`` per joint)."""
    return params.replace(armature=drivetrain.armature)
