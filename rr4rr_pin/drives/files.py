"""Motor catalogues and drivetrains from TOML or YAML files, validated field by field.

A catalogue file holds a ``[catalogue]`` table (``name``, ``illustrative``)
and a list of ``[[motor]]`` tables of :class:`~rr4rr_pin.drives.Motor` fields
in SI units (``data/example_motors.toml`` is an example). A drivetrain file
holds a ``[driver]`` table (``mode``, ``efficiency``) and four ``[[axis]]``
tables, J1..J4 in order: ``motor`` (a name in the catalogue, or a table of
Motor fields), ``gear_ratio``, ``gear_efficiency``, ``input_inertia``,
``backdrive_efficiency`` and a ``friction`` table (``coulomb``, ``viscous``,
``stribeck``, ``stribeck_speed``)::

    [driver]
    mode = "dc_bus"
    efficiency = 0.0

    [[axis]]
    motor = "SV-1.3"
    gear_ratio = 50.0
    gear_efficiency = 0.8
    friction = { coulomb = 0.5, viscous = 0.05 }
    # ... J2, J3, J4

Every class of the drives reads its table with ``from_dict`` and writes it
with ``to_dict`` (plain floats, strings and nested tables, ``None`` left out),
so that writing then reading gives an equal object, bit for bit. The file
itself is read by the package's one reader, :func:`rr4rr_pin.tables.read_table`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any, TypeVar

from ..checks import path as file_path
from ..checks import table
from ..errors import ParameterError
from ..tables import read_table

T = TypeVar("T")


def read_file(path: str | Path, what: str) -> dict[str, Any]:
    """The mapping in a ``.toml``, ``.yaml`` or ``.yml`` file; a :class:`ParameterError` naming it."""
    p = file_path(path, f"{what} file")
    data = read_table(p, what)
    if not isinstance(data, dict):
        raise ParameterError(f"{what} file {p} must hold a mapping, got {type(data).__name__}")
    return data


def required_fields(cls: type) -> list[str]:
    """The fields of a dataclass that have no default (a table must give them)."""
    return [
        f.name
        for f in dataclasses.fields(cls)
        if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
    ]


def build(
    cls: type[T], data: Any, where: str, parts: Mapping[str, Callable[[Any, str], Any]] | None = None
) -> T:
    """``cls(**data)`` for a dataclass, every failure a :class:`ParameterError` that starts with ``where``.

    Args:
        cls: the dataclass; its ``__post_init__`` validates the values.
        data: its table (a mapping of field names).
        where: what the table is, for the messages (``"d.toml: axis J2: friction"``).
        parts: for a field that is itself a table, how to build it from its value and its ``where``.

    Raises:
        ParameterError: not a table, an unknown key (the valid ones listed), a missing
            required field (named), or a value the dataclass refuses.
    """
    names = [f.name for f in dataclasses.fields(cls)]  # type: ignore[arg-type]
    fields = table(data, where, names)
    missing = [name for name in required_fields(cls) if name not in fields]
    if missing:
        raise ParameterError(f"{where}: missing field(s) {missing}; required: {required_fields(cls)}")
    for key, part in (parts or {}).items():
        if key in fields:
            fields[key] = part(fields[key], f"{where}: {key}")
    try:
        return cls(**fields)
    except ParameterError as err:
        raise ParameterError(f"{where}: {err}") from None


def plain(obj: Any) -> dict[str, Any]:
    """The fields of a dataclass of numbers and strings as a dict, ``None`` left out."""
    return {f.name: getattr(obj, f.name) for f in dataclasses.fields(obj) if getattr(obj, f.name) is not None}
