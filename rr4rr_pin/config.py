"""Robot parameters from a TOML or YAML file, validated field by field.

The file holds :class:`~rr4rr_pin.RobotParams` fields by name, in SI units
(angles in radians), either at the top level or under a ``[robot]`` table;
fields not given keep the paper's values::

    # my_robot.toml
    [robot]
    l3 = 0.6
    m_p = 1.0
    theta3_range = [-0.6, 0.6]
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

from .errors import ParameterError
from .params import RobotParams

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib


def load_params(path: str | Path) -> RobotParams:
    """Read robot parameters from a ``.toml``, ``.yaml`` or ``.yml`` file.

    Raises:
        ParameterError: the file is missing, unreadable, of another type, or
            holds an unknown field or an invalid value (the message names it).
    """
    path = Path(path)
    if not path.is_file():
        raise ParameterError(f"params file not found: {path}")
    suffix = path.suffix.lower()
    try:
        if suffix == ".toml":
            data: Any = tomllib.loads(path.read_text())
        elif suffix in (".yaml", ".yml"):
            import yaml

            data = yaml.safe_load(path.read_text())
        else:
            raise ParameterError(f"params file must be .toml, .yaml or .yml, got {path.name!r}")
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as err:
        raise ParameterError(f"cannot parse {path}: {err}") from None
    except Exception as err:
        if type(err).__module__.startswith("yaml"):
            raise ParameterError(f"cannot parse {path}: {err}") from None
        raise
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ParameterError(f"{path} must hold a table of RobotParams fields, got {type(data).__name__}")
    if "robot" in data and isinstance(data["robot"], dict):
        data = data["robot"]
    try:
        return RobotParams.from_dict(data)
    except ParameterError as err:
        raise ParameterError(f"{path}: {err}") from None
    except TypeError as err:
        raise ParameterError(f"{path}: {err}") from None
