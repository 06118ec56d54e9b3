"""The input files of the package: one reader and one writer of TOML and YAML tables.

Every kind of input file (parameters, design files, task mixes, loop
descriptions, drivetrains, catalogues, bounds, waypoints) is read by
:func:`read_table` (or :func:`read_text`): bounded in size and nesting, every
failure a :class:`~rr4rr_pin.errors.ParameterError` that names the file.
:func:`dump_table` writes them back (design files), floats in their shortest
exact form so that a round trip gives the same numbers.
"""

from __future__ import annotations

import math
import re
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .checks import path as file_path
from .errors import ParameterError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

#: Largest input file read (parameters, loop descriptions, task mixes, drives) [bytes]: a few kB each.
MAX_FILE_BYTES = 1_000_000


def read_text(path: str | Path, what: str) -> str:
    """The text of an input file (UTF-8), bounded in size; a :class:`ParameterError` naming it.

    Raises:
        ParameterError: missing, not a regular file, too large or not UTF-8.
    """
    p = file_path(path, f"{what} file")
    if p.is_dir():
        raise ParameterError(f"{what} file {p} is a folder, not a file")
    if not p.is_file():
        raise ParameterError(f"{what} file not found: {p}")
    size = p.stat().st_size
    if size > MAX_FILE_BYTES:
        raise ParameterError(f"{what} file {p} is {size} bytes, above the limit of {MAX_FILE_BYTES}")
    try:
        return p.read_text(encoding="utf-8")
    except UnicodeDecodeError as err:
        raise ParameterError(f"cannot read {p}: not UTF-8 text ({err.reason})") from None


def read_table(path: str | Path, what: str) -> Any:
    """The data of a ``.toml``, ``.yaml`` or ``.yml`` input file (``None`` for an empty YAML).

    The one reader of the package's input files (parameters, design files, loop
    descriptions, task mixes, drivetrains, catalogues, bounds): bounded in size and
    nesting, every failure a :class:`ParameterError` that names the file. YAML is
    read as YAML 1.2 (``012`` is twelve, ``1:30`` a string, booleans only ``true`` and
    ``false``), a key given twice is refused as TOML refuses it, and anchors and aliases
    (``&a``, ``*a``) are refused before anything is built (a few hundred bytes of aliases
    can stand for gigabytes).

    Args:
        path: the file.
        what: what it holds, for messages (``"params"``, ``"task mix"``...).

    Raises:
        ParameterError: missing, a folder, of another type, too large, nested too deeply, with
            a key twice or an alias, or unparsable.
    """
    p = file_path(path, f"{what} file")
    if p.is_dir():
        raise ParameterError(f"{what} file {p} is a folder, not a file")
    if not p.is_file():
        raise ParameterError(f"{what} file not found: {p}")
    suffix = p.suffix.lower()
    if suffix not in (".toml", ".yaml", ".yml"):
        raise ParameterError(f"{what} file must be .toml, .yaml or .yml, got {p.name!r}")
    text = read_text(p, what)
    try:
        if suffix == ".toml":
            return tomllib.loads(text)
        return _load_yaml(text, p)
    except RecursionError:
        raise ParameterError(f"cannot parse {p}: nested too deeply") from None
    except (tomllib.TOMLDecodeError, ValueError) as err:
        raise ParameterError(f"cannot parse {p}: {' '.join(str(err).split())[:300]}") from None
    except Exception as err:
        if type(err).__module__.startswith("ruamel"):
            raise ParameterError(f"cannot parse {p}: {' '.join(str(err).split())[:300]}") from None
        raise


def _yaml() -> Any:
    from ruamel.yaml import YAML

    yaml = YAML(typ="safe", pure=True)  # YAML 1.2, duplicate keys an error
    yaml.allow_duplicate_keys = False
    return yaml


def _load_yaml(text: str, path: Path) -> Any:
    """YAML 1.2 data of ``text``, after a pass over its events that refuses anchors and aliases."""
    from ruamel.yaml.events import AliasEvent, NodeEvent

    yaml = _yaml()
    for event in yaml.parse(text):
        if isinstance(event, AliasEvent) or (isinstance(event, NodeEvent) and event.anchor is not None):
            raise ParameterError(
                f"cannot read {path}: YAML anchors and aliases (&name, *name) are not supported; "
                "write each value out"
            )
    return yaml.load(text)


def dump_table(data: Mapping[str, Any], suffix: str) -> str:
    """``data`` as TOML (``.toml``) or YAML (``.yaml``, ``.yml``): the writer of every input file kind.

    Floats are written in their shortest exact form (``repr``), so :func:`read_table` reads back
    the same floats; a list of tables is written as one ``[[name]]`` table each, an array of
    numbers on one line. Non-finite values are refused (TOML and YAML would write inf and nan).

    Raises:
        ParameterError: another suffix, or a value that is not finite.
    """
    kind = suffix.lower()
    data = _finite(data)
    if kind == ".toml":
        import tomli_w

        top = {k: v for k, v in data.items() if not _is_table(v)}
        parts = [tomli_w.dumps(top)] if top else []
        for key, value in data.items():
            if key == "task" and isinstance(value, list) and _is_table(value):  # one [[task]] table each
                parts += [f"[[task]]\n{tomli_w.dumps(task)}" for task in value]
            elif _is_table(value):
                parts.append(tomli_w.dumps({key: value}))
        return _compact("\n".join(parts))
    if kind in (".yaml", ".yml"):
        import io

        yaml = _yaml()
        yaml.default_flow_style = None
        yaml.width = 100
        yaml.sort_base_mapping_type_on_output = False
        stream = io.StringIO()
        yaml.dump(data, stream)
        return stream.getvalue()
    raise ParameterError(f"a file of tables must be .toml, .yaml or .yml, got {suffix!r}")


#: An array of numbers as tomli_w writes it, one item per line.
_NUMBERS_ARRAY = re.compile(r"\[\n(?:[ ]+[-+0-9.eE]+,\n)+[ ]*\]")


def _is_table(value: Any) -> bool:
    """A table, or a list of tables (TOML writes both after the keys of their parent)."""
    return isinstance(value, Mapping) or (
        isinstance(value, list) and bool(value) and all(isinstance(v, Mapping) for v in value)
    )


def _compact(text: str) -> str:
    """Arrays of numbers on one line (``[0.85, 0.1, 0.3]``), checked to read back the same data."""

    def join(match: re.Match[str]) -> str:
        items = [line.strip().rstrip(",") for line in match.group(0).splitlines()[1:-1]]
        return "[" + ", ".join(items) + "]"

    compact = _NUMBERS_ARRAY.sub(join, text)
    return compact if tomllib.loads(compact) == tomllib.loads(text) else text


def _finite(value: Any) -> Any:
    """``value`` with every float checked finite (TOML and YAML would write inf and nan)."""
    if isinstance(value, Mapping):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        raise ParameterError(f"a design holds a value that is not finite: {value!r}")
    return value
