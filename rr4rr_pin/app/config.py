"""Robot and spring parameters from a TOML or YAML file, validated field by field.

The file holds :class:`~rr4rr_pin.RobotParams` fields by name, in SI units
(angles in radians), either at the top level or under a ``[robot]`` table
(not both); fields not given keep the paper's values. The attachment of the
coil spring belongs to the spring, in a ``[spring]`` table
(:class:`~rr4rr_pin.balancing.Attachment`)::

    # my_robot.toml
    [robot]
    l3 = 0.6
    m_p = 1.0
    theta3_range = [-0.6, 0.6]

    [spring]
    xS2 = 0.08
    zS2 = 0.33
    xS4 = 0.42
    zS4 = 0.05
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..balancing.linear import PAPER_ATTACHMENT, Attachment
from ..errors import ParameterError
from ..files import read_table
from ..robot.params import RobotParams

_SPRING_FIELDS = tuple(f.name for f in dataclasses.fields(Attachment))


@dataclass(frozen=True)
class Config:
    """What a parameters file holds.

    Attributes:
        robot: the robot.
        attachment: where the coil spring is attached.
    """

    robot: RobotParams = field(default_factory=RobotParams)
    attachment: Attachment = PAPER_ATTACHMENT


def _read(path: Path) -> Any:
    return read_table(path, "params")


def load_config(path: str | Path) -> Config:
    """Read a robot (and spring attachment) from a ``.toml``, ``.yaml`` or ``.yml`` file.

    Raises:
        ParameterError: the file is missing, unreadable, of another type,
            ambiguous (top-level fields and a ``[robot]`` table), or holds an
            unknown field or an invalid value (the message names it).
    """
    path = Path(path)
    data = _read(path)
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ParameterError(f"{path} must hold a table of RobotParams fields, got {type(data).__name__}")
    data = dict(data)
    spring = data.pop("spring", {})
    if "robot" in data:
        robot = data.pop("robot")
        if data:
            raise ParameterError(
                f"{path}: top-level keys {sorted(data)} beside a [robot] table are ambiguous; "
                "put every robot field in [robot]"
            )
        data = robot
    if not isinstance(data, dict) or not isinstance(spring, dict):
        raise ParameterError(f"{path}: [robot] and [spring] must be tables")
    misplaced = sorted(set(data) & set(_SPRING_FIELDS))
    if misplaced:
        raise ParameterError(
            f"{path}: {misplaced} describe the spring, not the robot: put them in a [spring] table"
        )
    unknown = sorted(set(spring) - set(_SPRING_FIELDS))
    if unknown:
        raise ParameterError(
            f"{path}: unknown [spring] field(s) {unknown}; valid fields: {list(_SPRING_FIELDS)}"
        )
    try:
        robot_params = RobotParams.from_dict(data)
        attachment = dataclasses.replace(PAPER_ATTACHMENT, **spring)
    except (ParameterError, TypeError) as err:
        raise ParameterError(f"{path}: {err}") from None
    return Config(robot_params, attachment)


def load_params(path: str | Path) -> RobotParams:
    """The robot parameters of a file (see :func:`load_config`)."""
    return load_config(path).robot
