"""Motor catalogues and drivetrains from TOML or YAML files, validated field by field.

A catalogue file holds a ``[catalogue]`` table (``name``, ``illustrative``)
and a list of ``[[motor]]`` tables of :class:`~rr4rr_pin.drives.Motor` fields
in SI units (``data/example_motors.toml`` is an example). A drivetrain file
holds a ``[driver]`` table (``mode``, ``efficiency``) and four ``[[axis]]``
tables, J1..J4 in order: ``motor`` (a name in the catalogue, or a table of
Motor fields), ``gear_ratio``, ``gear_efficiency`` and a ``friction`` table
(``coulomb``, ``viscous``, ``stribeck``, ``stribeck_speed``)::

    [driver]
    mode = "dc_bus"
    efficiency = 0.0

    [[axis]]
    motor = "SV-1.3"
    gear_ratio = 50.0
    gear_efficiency = 0.8
    friction = { coulomb = 0.5, viscous = 0.05 }
    # ... J2, J3, J4
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

from ..errors import ParameterError
from ..files import read_table


def read_file(path: str | Path, what: str) -> dict[str, Any]:
    """The mapping in a ``.toml``, ``.yaml`` or ``.yml`` file; a :class:`ParameterError` naming it."""
    p = Path(path)
    data = read_table(p, what)
    if not isinstance(data, dict):
        raise ParameterError(f"{what} file {p} must hold a mapping, got {type(data).__name__}")
    return data


def build(cls: Any, data: Any, where: str) -> Any:
    """``cls(**data)`` for a dataclass, with unknown or missing fields named in the error."""
    if not isinstance(data, dict):
        raise ParameterError(f"{where} must be a table of {cls.__name__} fields, got {data!r}")
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - names)
    if unknown:
        raise ParameterError(f"{where}: unknown field(s) {unknown}; valid fields: {sorted(names)}")
    try:
        return cls(**data)
    except TypeError as err:
        raise ParameterError(f"{where}: {err}") from None
    except ParameterError as err:
        raise ParameterError(f"{where}: {err}") from None
