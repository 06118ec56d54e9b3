"""The drives of J1..J4 and their driver, and the robot that carries their rotors.

:func:`with_drives` is the one place where a drive changes the robot: it
writes the reflected rotor inertias ``n^2 J_m`` into ``RobotParams.armature``,
which the Pinocchio model (``model.armature``), the closed form and ``I_eq``
(so the natural period and the spring tuning, Eq. 41) read. A drivetrain
file (:func:`load_drivetrain`) names motors of a catalogue.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

from ..errors import ParameterError
from ..robot.params import RobotParams
from .catalogue import Catalogue, example_catalogue
from .drive import Drive
from .driver import Driver
from .files import build, read_file
from .friction import Friction
from .motor import Motor

EXAMPLE_DRIVETRAIN = "example_drivetrain.toml"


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


def load_drivetrain(path: str | Path, catalogue: Catalogue | None = None) -> Drivetrain:
    """Read a drivetrain file (format in :mod:`rr4rr_pin.drives.files`).

    Args:
        path: the ``.toml``/``.yaml`` file.
        catalogue: where motors given by name are looked up (default: the
            example catalogue, whose values are illustrative).

    """
    data = read_file(path, "drivetrain")
    unknown = sorted(set(data) - {"driver", "axis"})
    if unknown:
        raise ParameterError(f"{path}: unknown table(s) {unknown}; valid: ['axis', 'driver']")
    axes = data.get("axis", [])
    if not isinstance(axes, list) or len(axes) != 4:
        raise ParameterError(f"{path}: needs 4 [[axis]] tables (J1..J4), got {axes!r}")
    names = catalogue if catalogue is not None else example_catalogue()
    drives = []
    for i, axis in enumerate(axes):
        where = f"{path}: axis J{i + 1}"
        if not isinstance(axis, dict):
            raise ParameterError(f"{where} must be a table, got {axis!r}")
        fields = dict(axis)
        motor = fields.pop("motor", None)
        if isinstance(motor, str):
            fields["motor"] = names[motor]
        else:
            fields["motor"] = build(Motor, motor, f"{where}: motor")
        fields["friction"] = build(Friction, fields.get("friction", {}), f"{where}: friction")
        drives.append(build(Drive, fields, where))
    driver = build(Driver, data.get("driver", {}), f"{path}: driver")
    return Drivetrain((drives[0], drives[1], drives[2], drives[3]), driver)


def example_drivetrain() -> Drivetrain:
    """The package's example drivetrain of the RR-4R-R (ILLUSTRATIVE values, see its file)."""
    with resources.as_file(resources.files(__package__) / "data" / EXAMPLE_DRIVETRAIN) as path:
        return load_drivetrain(path)
