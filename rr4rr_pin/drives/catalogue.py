"""Motor catalogues and the selection of the smallest motor that passes a cycle.

:func:`example_catalogue` is the package's small example, whose values are
illustrative (its file says so and :attr:`Catalogue.illustrative` is true);
:func:`load_catalogue` reads the user's own (format in :mod:`rr4rr_pin.drives.files`).
:func:`select_motor` tries the motors in order of continuous torque and returns
the first whose sizing check passes.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import ParameterError
from .files import build, read_file
from .motor import Motor

if TYPE_CHECKING:  # the sizing reads drivetrains, which read catalogues
    from .sizing import AxisSizing

EXAMPLE = "example_motors.toml"


@dataclass(frozen=True)
class Catalogue:
    """A list of motors.

    Attributes:
        name: the catalogue's name.
        motors: its motors.
        illustrative: whether the values are illustrative (not a vendor's data).

    """

    name: str
    motors: tuple[Motor, ...]
    illustrative: bool = False

    def __post_init__(self) -> None:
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
        known = [m.name for m in self.motors]
        raise ParameterError(f"motor {name!r} is not in catalogue {self.name!r}: {known}")

    def by_size(self) -> list[Motor]:
        """The motors from the smallest continuous torque up."""
        return sorted(self.motors, key=lambda m: m.size)


def load_catalogue(path: str | Path) -> Catalogue:
    """Read a catalogue file (``[catalogue]`` and ``[[motor]]`` tables)."""
    data = read_file(path, "motor catalogue")
    unknown = sorted(set(data) - {"catalogue", "motor"})
    if unknown:
        raise ParameterError(f"{path}: unknown table(s) {unknown}; valid: ['catalogue', 'motor']")
    head = data.get("catalogue", {})
    rows = data.get("motor", [])
    if not isinstance(rows, list):
        raise ParameterError(f"{path}: 'motor' must be a list of tables ([[motor]])")
    motors = tuple(build(Motor, row, f"{path}: motor {i}") for i, row in enumerate(rows))
    return Catalogue(str(head.get("name", Path(path).stem)), motors, bool(head.get("illustrative", False)))


def example_catalogue() -> Catalogue:
    """The package's example catalogue; its values are ILLUSTRATIVE, not any vendor's data."""
    with resources.as_file(resources.files(__package__) / "data" / EXAMPLE) as path:
        return load_catalogue(path)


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
