"""Motor catalogues: read, written, combined, and the selection of the smallest motor that passes.

:func:`example_catalogue` is the package's small example, whose values are
illustrative (its file says so and :attr:`Catalogue.illustrative` is true);
:func:`load_catalogue` reads the user's own (format in :mod:`rr4rr_pin.drives.files`),
:func:`combine` puts several together (a motor name must not appear twice).
:func:`select_motor` tries the motors in order of continuous torque and returns
the first whose sizing check passes.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..checks import expects, shown, table, text
from ..checks import path as file_path
from ..errors import ParameterError
from .files import read_file
from .motor import Motor

if TYPE_CHECKING:  # the sizing reads drivetrains, which read catalogues
    from .sizing import AxisSizing

EXAMPLE = "example_motors.toml"
#: The keys of a catalogue file and of its ``[catalogue]`` table.
KEYS = ("catalogue", "motor")
HEAD_KEYS = ("name", "illustrative")


@dataclass(frozen=True)
class Catalogue:
    """A list of motors.

    Attributes:
        name: the catalogue's name.
        motors: its motors (a list given is stored as a tuple).
        illustrative: whether the values are illustrative (not a vendor's data).

    Raises:
        ParameterError: no motor, a motor name twice, a value that is not a :class:`Motor`,
            a name that is not a string or ``illustrative`` not a bool.

    """

    name: str
    motors: tuple[Motor, ...]
    illustrative: bool = False

    def __post_init__(self) -> None:
        text(self.name, "catalogue name")
        if not isinstance(self.illustrative, bool):
            raise ParameterError(
                f"catalogue {self.name!r}: illustrative must be true or false, got {shown(self.illustrative)}"
            )
        if isinstance(self.motors, (str, bytes, Mapping)) or not isinstance(self.motors, (list, tuple)):
            raise ParameterError(
                f"catalogue {self.name!r}: motors must be a tuple of Motor, got {shown(self.motors)}"
            )
        object.__setattr__(self, "motors", tuple(self.motors))
        odd = [m for m in self.motors if not isinstance(m, Motor)]
        if odd:
            raise ParameterError(
                f"catalogue {self.name!r}: motors must be Motor objects, got {shown(odd[0])}"
            )
        names = [m.name for m in self.motors]
        twice = sorted({n for n in names if names.count(n) > 1})
        if twice:
            raise ParameterError(f"catalogue {self.name!r}: motor names must be unique, repeated: {twice}")
        if not self.motors:
            raise ParameterError(f"catalogue {self.name!r} holds no motor")

    def __getitem__(self, name: str) -> Motor:
        for m in self.motors:
            if m.name == name:
                return m
        raise ParameterError(f"motor {shown(name)} is not in catalogue {self.name!r}: {self.names}")

    @property
    def names(self) -> list[str]:
        """The names of the motors, in the catalogue's order."""
        return [m.name for m in self.motors]

    def by_size(self) -> list[Motor]:
        """The motors from the smallest continuous torque up."""
        return sorted(self.motors, key=lambda m: m.size)

    def merged(self, other: Catalogue) -> Catalogue:
        """The motors of this catalogue and of ``other`` (see :func:`combine`)."""
        return combine(self, other)

    def to_dict(self) -> dict[str, Any]:
        """The catalogue as a file's tables: ``catalogue`` (name, illustrative) and ``motor`` (a list)."""
        head = {"name": self.name, "illustrative": self.illustrative}
        return {"catalogue": head, "motor": [m.to_dict() for m in self.motors]}

    @classmethod
    def from_dict(cls, data: Any, where: str = "catalogue", default_name: str | None = None) -> Catalogue:
        """A catalogue from a file's tables (as :meth:`to_dict` gives).

        Args:
            data: ``catalogue`` (a table: ``name``, ``illustrative``, both optional) and
                ``motor`` (a list of tables of :class:`Motor` fields).
            where: what the data is, for the messages (the file's path).
            default_name: the name when the data gives none (default: ``where``).

        Raises:
            ParameterError: a structure or a value that is not valid, named with ``where`` and its key.
        """
        fields = table(data, where, KEYS)
        head = table(fields.get("catalogue", {}), f"{where}: [catalogue]", HEAD_KEYS)
        name = default_name if default_name is not None else where
        if "name" in head:
            name = text(head["name"], f"{where}: [catalogue] name")
        illustrative = head.get("illustrative", False)
        if not isinstance(illustrative, bool):
            raise ParameterError(
                f"{where}: [catalogue] illustrative must be true or false, got {shown(illustrative)}"
            )
        rows = fields.get("motor", [])
        if isinstance(rows, (str, bytes, Mapping)) or not isinstance(rows, (list, tuple)):
            raise ParameterError(f"{where}: 'motor' must be a list of [[motor]] tables, got {shown(rows)}")
        motors = tuple(Motor.from_dict(row, f"{where}: [[motor]] {i + 1}") for i, row in enumerate(rows))
        try:
            return cls(name, motors, illustrative)
        except ParameterError as err:
            raise ParameterError(f"{where}: {err}") from None


def combine(*catalogues: Catalogue, name: str | None = None) -> Catalogue:
    """One catalogue of the motors of several, in order; illustrative if any of them is.

    Args:
        catalogues: the catalogues, at least one.
        name: the name of the result (default: the names joined by ``" + "``).

    A motor met twice with the same data (the same catalogue given twice) is taken once.

    Raises:
        ParameterError: no catalogue, or one name for two different motors (named, with both
            catalogues).
    """
    if not catalogues:
        raise ParameterError("combine needs at least one catalogue")
    owner: dict[str, tuple[str, Motor]] = {}
    motors: list[Motor] = []
    names: list[str] = []
    for cat in catalogues:
        if not isinstance(cat, Catalogue):
            raise ParameterError(f"combine takes Catalogue objects, got {shown(cat)}")
        if cat.name not in names:
            names.append(cat.name)
        for motor in cat.motors:
            if motor.name in owner:
                if owner[motor.name][1] == motor:
                    continue
                raise ParameterError(
                    f"motor {motor.name!r} is in catalogue {owner[motor.name][0]!r} and in catalogue "
                    f"{cat.name!r}: rename it, or use only one catalogue"
                )
            owner[motor.name] = (cat.name, motor)
            motors.append(motor)
    return Catalogue(
        name if name is not None else " + ".join(names),
        tuple(motors),
        any(c.illustrative for c in catalogues),
    )


def load_catalogue(path: str | Path) -> Catalogue:
    """Read a catalogue file (``[catalogue]`` and ``[[motor]]`` tables); its name defaults to the stem."""
    return Catalogue.from_dict(
        read_file(path, "motor catalogue"), str(path), file_path(path, "motor catalogue file").stem
    )


@functools.cache
def example_catalogue() -> Catalogue:
    """The package's example catalogue; its values are ILLUSTRATIVE, not any vendor's data."""
    with resources.as_file(resources.files(__package__) / "data" / EXAMPLE) as path:
        return load_catalogue(path)


def lookup_motor(value: Any, catalogue: Catalogue | None, where: str) -> Motor:
    """The motor a drive's ``motor`` entry gives: a name in ``catalogue``, or a table of Motor fields.

    Args:
        value: the entry: a name, a table (:meth:`Motor.from_dict`) or a :class:`Motor`.
        catalogue: where names are looked up (``None``: the example catalogue, ILLUSTRATIVE).
        where: what the entry is, for the messages (``"d.toml: axis J1: motor"``).

    Raises:
        ParameterError: a name not in the catalogue (the known names listed), or neither a name
            nor a table.
    """
    if isinstance(value, Motor):
        return value
    if isinstance(value, Mapping):
        return Motor.from_dict(value, where)
    cat = catalogue if catalogue is not None else example_catalogue()
    if isinstance(value, str):
        if value in cat.names:
            return cat[value]
        raise ParameterError(
            f"{where} {shown(value)} is not in catalogue {cat.name!r}; known motors: {cat.names}"
        )
    raise ParameterError(
        f"{where} must be a motor name in catalogue {cat.name!r} or a table of Motor fields, "
        f"got {shown(value)}"
    )


@expects(catalogue=Catalogue)
def select_motor(
    catalogue: Catalogue, check: Callable[[Motor], AxisSizing], candidates: list[Motor] | None = None
) -> tuple[Motor, AxisSizing]:
    """The smallest motor (by continuous torque) whose sizing check passes.

    Args:
        catalogue: the motors.
        check: the sizing of the axis with a candidate motor (a rotor changes the
            dynamics, so the check re-runs the cycle; see
            :func:`rr4rr_pin.drives.selection.axis_check`).
        candidates: the motors to try (default: all of the catalogue).

    Raises:
        ParameterError: no motor passes; the message gives each one's failed checks.

    """
    tried = []
    for motor in candidates if candidates is not None else catalogue.by_size():
        sizing = check(motor)
        if sizing.passes:
            return motor, sizing
        tried.append(f"{motor.name}: {', '.join(sizing.failed)}")
    raise ParameterError(f"no motor of catalogue {catalogue.name!r} passes: " + "; ".join(tried))


def candidates(*own: Catalogue | None, example: bool = True) -> Catalogue:
    """The motors a selection tries: the example catalogue's (unless ``example=False``) and one's own.

    Args:
        own: the user's catalogues (``None`` for one not given), added to the example's.
        example: whether the example motors are candidates too.

    Raises:
        ParameterError: no catalogue at all, or one name for two different motors.
    """
    parts = ([example_catalogue()] if example else []) + [c for c in own if c is not None]
    if not parts:
        raise ParameterError("no motor catalogue: give one (--catalogue FILE), or keep the example's")
    return parts[0] if len(parts) == 1 else combine(*parts)
