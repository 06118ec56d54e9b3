"""The drives of J1..J4 and their driver, and the robot that carries their rotors.

:func:`with_drives` is the one place where a drive changes the robot: it
writes the reflected rotor inertias ``n^2 J_m`` into ``RobotParams.armature``,
which the Pinocchio model (``model.armature``), the closed form and ``I_eq``
(so the natural period and the spring tuning, Eq. 41) read. A drivetrain
file (:func:`load_drivetrain`) names motors of a catalogue or gives their
fields; :meth:`Drivetrain.to_dict` writes the same layout with every motor in
full, which :meth:`Drivetrain.from_dict` reads back to an equal drivetrain.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from ..checks import expects, shown, table
from ..errors import ParameterError
from ..robot.params import RobotParams
from .catalogue import Catalogue
from .drive import Drive
from .driver import Driver
from .files import read_file

EXAMPLE_DRIVETRAIN = "example_drivetrain.toml"
#: The joints of the drivetrain, in order (a drive each).
JOINTS = ("J1", "J2", "J3", "J4")
#: The keys of a drivetrain's table (a drivetrain file).
KEYS = ("driver", "axis")


@dataclass(frozen=True)
class Drivetrain:
    """The four drives of J1..J4 and the driver.

    Attributes:
        drives: the drives of J1, J2, J3, J4 (a list given is stored as a tuple).
        driver: the driver (regeneration).

    Raises:
        ParameterError: not 4 :class:`Drive` objects, or a driver of another type.

    """

    drives: tuple[Drive, Drive, Drive, Drive]
    driver: Driver = field(default_factory=Driver)

    def __post_init__(self) -> None:
        drives = self.drives
        if (
            not isinstance(drives, (list, tuple))
            or len(drives) != 4
            or not all(isinstance(d, Drive) for d in drives)
        ):
            raise ParameterError(f"drives must be 4 Drive objects (J1..J4), got {shown(drives)}")
        object.__setattr__(self, "drives", tuple(drives))
        if not isinstance(self.driver, Driver):
            raise ParameterError(f"driver must be a Driver, got {shown(self.driver)}")

    @classmethod
    def from_dict(
        cls, data: Any, catalogue: Catalogue | None = None, where: str = "drivetrain"
    ) -> Drivetrain:
        """A drivetrain from the layout of a drivetrain file (:mod:`rr4rr_pin.drives.files`).

        Args:
            data: ``driver`` (a table, optional) and ``axis`` (4 tables, J1..J4, read by
                :meth:`Drive.from_dict`: ``motor`` a name in ``catalogue`` or a table of Motor fields).
            catalogue: where motors given by name are looked up (default: the example
                catalogue, whose values are illustrative).
            where: what the data is, for the messages (a file's path, ``"[drives]"``).

        Raises:
            ParameterError: a structure or a value that is not valid, named with ``where``
                and the key (``"d.toml: axis J2: friction must be a table, got int"``).
        """
        fields = table(data, where, KEYS)
        if "axis" not in fields:
            raise ParameterError(f"{where}: missing 'axis': 4 [[axis]] tables (J1..J4) are needed")
        axes = fields["axis"]
        if isinstance(axes, (str, bytes, Mapping)) or not isinstance(axes, (list, tuple)) or len(axes) != 4:
            got = f"a list of {len(axes)}" if isinstance(axes, (list, tuple)) else shown(axes)
            raise ParameterError(f"{where}: 'axis' must be 4 [[axis]] tables (J1..J4), got {got}")
        a, b, c, d = (
            Drive.from_dict(axis, catalogue, f"{where}: axis J{i + 1}") for i, axis in enumerate(axes)
        )
        return cls((a, b, c, d), Driver.from_dict(fields.get("driver", {}), f"{where}: driver"))

    def to_dict(self) -> dict[str, Any]:
        """The drivetrain in a drivetrain file's layout, every motor a full table (plain data)."""
        return {"driver": self.driver.to_dict(), "axis": [drive.to_dict() for drive in self.drives]}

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


@expects(params=RobotParams, drivetrain=Drivetrain)
def with_drives(params: RobotParams, drivetrain: Drivetrain) -> RobotParams:
    """The robot ``params`` carrying the rotors of the drives (``armature = n^2 J_m`` per joint)."""
    return params.replace(armature=drivetrain.armature)


def load_drivetrain(path: str | Path, catalogue: Catalogue | None = None) -> Drivetrain:
    """Read a drivetrain file (format in :mod:`rr4rr_pin.drives.files`; :meth:`Drivetrain.from_dict`).

    Args:
        path: the ``.toml``/``.yaml`` file.
        catalogue: where motors given by name are looked up (default: the
            example catalogue, whose values are illustrative).

    Raises:
        ParameterError: the file is missing or unreadable, or its content is not valid
            (the message names the file and the key).

    """
    return Drivetrain.from_dict(read_file(path, "drivetrain"), catalogue, str(path))


def example_drivetrain() -> Drivetrain:
    """The package's example drivetrain of the RR-4R-R (ILLUSTRATIVE values, see its file)."""
    with resources.as_file(resources.files(__package__) / "data" / EXAMPLE_DRIVETRAIN) as path:
        return load_drivetrain(path)
