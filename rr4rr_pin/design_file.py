"""The design file: one robot, its spring, its tasks and its drives, read by every command.

A design file is TOML (or YAML) with up to four tables, all in SI units with
angles in radians; each table is read by the module that owns it::

    format = "rr4rr-design 1"

    [robot]                   # rr4rr_pin.robot.spec: a base, fields, stretch / bars rules
    m_p = 1.2
    [robot.bars]
    length = 0.6
    width = 0.03
    height = 0.04
    material = "aluminium"

    [spring]                  # rr4rr_pin.balancing.spec: kind and parameters, or kind and T_n
    kind = "TS"
    k_ts = 41.7
    theta3n = -0.71

    dt = 0.001                # the sampling step of the tasks [s]
    [[task]]                  # rr4rr_pin.tasks.spec: one table per task
    trajectory = "S"
    T_vert = 0.55
    T_stop = 0.165
    weight = 7

    [drives]                  # rr4rr_pin.drives: a drivetrain inline, or file = "drives.toml"
    file = "drives.toml"      # paths relative to this file
    catalogue = "motors.toml" # motors by name: the example catalogue plus this one

``rr4rr design --save FILE`` writes a complete one; ``simulate``, ``energy``,
``view``, ``tune``, ``map`` and ``reproduce`` read it with ``--design FILE``.
A parameters file (``--params``) is a design file with only ``[robot]`` and
``[spring]``; a mix file (``--tasks``) one with only ``[[task]]`` and ``dt``.
:meth:`DesignFile.save` then :func:`load_design` gives an equal design, bit
for bit (floats are written with their shortest exact form).
"""

from __future__ import annotations

import dataclasses
import datetime
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from . import __version__
from .balancing.base import Balancing
from .balancing.linear import Attachment
from .balancing.registry import entry
from .balancing.spec import ATTACHMENT_KEYS, SpringSpec
from .checks import path as file_path
from .checks import real, shown, table
from .drives.catalogue import Catalogue, candidates, load_catalogue
from .drives.drivetrain import Drivetrain, load_drivetrain, with_drives
from .errors import ParameterError
from .files import write_text
from .robot.params import FIELD_NAMES, RobotParams
from .robot.spec import RobotSpec
from .tables import dump_table, read_table
from .tasks.mix import MAX_DT, MIN_DT, TaskMix, resonant_period
from .tasks.spec import TaskSpec

#: The ``format`` a design file declares (optional on reading).
FORMAT = "rr4rr-design 1"
#: The tables of a design file, in the order they are written.
TABLES = ("robot", "spring", "dt", "task", "drives")
#: The keys of a ``[drives]`` table besides an inline drivetrain's.
DRIVES_KEYS = ("file", "catalogue", "driver", "axis")


@dataclass(frozen=True)
class DesignFile:
    """What a design file holds (module docstring).

    Attributes:
        robot: the robot (:class:`~rr4rr_pin.robot.spec.RobotSpec`).
        spring: the balancing device (:class:`~rr4rr_pin.balancing.spec.SpringSpec`; no kind: a
            command's ``--balancing`` chooses it).
        tasks: the tasks, possibly none (a parameters file).
        dt: the sampling step of the tasks [s].
        drives: the drivetrain, or ``None`` (commands that need one take the example's).
        catalogue: the user's own motors (``[drives] catalogue``): the drives name them, and a
            motor selection tries them beside the example's.
        source: the file it was read from (not compared).
    """

    robot: RobotSpec = field(default_factory=RobotSpec)
    spring: SpringSpec = field(default_factory=SpringSpec)
    tasks: tuple[TaskSpec, ...] = ()
    dt: float = 1e-3
    drives: Drivetrain | None = None
    catalogue: Catalogue | None = None
    source: str = field(default="", compare=False)

    def __post_init__(self) -> None:
        for name, cls in (("robot", RobotSpec), ("spring", SpringSpec)):
            if not isinstance(getattr(self, name), cls):
                raise ParameterError(f"{name} must be a {cls.__name__}, got {shown(getattr(self, name))}")
        if self.drives is not None and not isinstance(self.drives, Drivetrain):
            raise ParameterError(f"drives must be a Drivetrain or None, got {shown(self.drives)}")
        if self.catalogue is not None and not isinstance(self.catalogue, Catalogue):
            raise ParameterError(f"catalogue must be a Catalogue or None, got {shown(self.catalogue)}")
        if self.tasks:
            TaskMix(tuple(self.tasks), self.dt)  # the tasks' and the step's checks
        else:
            real(self.dt, "dt", MIN_DT, MAX_DT, unit="s")

    # ------------------------------------------------------------------ what the commands need
    def params(self) -> RobotParams:
        """The robot, carrying the rotors of :attr:`drives` if there are drives (``armature``)."""
        p = self.robot.params()
        return with_drives(p, self.drives) if self.drives is not None else p

    @property
    def mix(self) -> TaskMix:
        """The tasks as a mix (their shares, the step).

        Raises:
            ParameterError: the file has no task.
        """
        if not self.tasks:
            where = f" {self.source}" if self.source else ""
            raise ParameterError(f"the design{where} has no [[task]]: add one, or give a task by options")
        return TaskMix(tuple(self.tasks), self.dt)

    @property
    def resonance(self) -> float | None:
        """The natural period a tuned device is tuned to by default [s]: resonance, ``T_n = T_vert``.

        The tasks' weighted mean ``T_vert`` (:func:`~rr4rr_pin.tasks.mix.resonant_period`);
        ``None`` without tasks. The file's own spring may give its ``T_n`` instead.
        """
        return resonant_period(self.tasks) if self.tasks else None

    def _choose(self, kind: str | None, T_n: float | None) -> tuple[SpringSpec, float | None]:
        """The spring table a device comes from, and the period it is tuned to (``None``: not tuned)."""
        spec = self.spring if kind is None else self.spring.replaced(kind)
        if kind is None and spec.given:
            if T_n is not None:
                raise ParameterError(
                    f"the design's {spec.kind} is given by its parameters {dict(spec.values)}; T_n retunes "
                    "a spring: choose the device too (--balancing TS or LS)"
                )
            return spec, None
        if spec.kind is None or not entry(spec.kind).tuned:
            if T_n is not None and spec.kind is not None:
                raise ParameterError(
                    f"T_n = {T_n:g} s tunes a spring; {spec.kind} ({entry(spec.kind).title}) is not tuned"
                )
            return spec, None
        period = T_n if T_n is not None else (spec.T_n if spec.T_n is not None else self.resonance)
        if period is None:
            raise ParameterError(
                f"{spec.kind} is tuned to a natural period: give T_n (--tn), or tasks to tune it to T_vert"
            )
        return dataclasses.replace(spec, T_n=period), period

    def tuned_to(self, kind: str | None = None, T_n: float | None = None) -> float | None:
        """The natural period [s] the device of :meth:`device` is tuned to; ``None`` if it is not tuned."""
        return self._choose(kind, T_n)[1]

    def device(
        self, kind: str | None = None, T_n: float | None = None, params: RobotParams | None = None
    ) -> Balancing:
        """The balancing device on the robot (:meth:`params`, or ``params``).

        Args:
            kind: a device that replaces the file's (``--balancing``): it keeps the LS
                attachment and is tuned (to ``T_n``, else :attr:`resonance`) if it is a tuned device.
            T_n: the period [s] to tune the device to, instead of the file spring's ``T_n`` or
                :attr:`resonance`.
            params: the robot to tune on (default :meth:`params`; a motor selection passes the
                robot with a candidate's rotor).

        Raises:
            ParameterError: no device anywhere, ``T_n`` for a spring given by its parameters, a
                tuned device with no period, or a tuning that does not exist.
        """
        spec, period = self._choose(kind, T_n)
        return spec.device(params if params is not None else self.params(), period)

    def with_spring(self, device: Balancing | SpringSpec) -> DesignFile:
        """The design with another spring: a table, or a device written by its parameters.

        A device without an attachment (TS, EB, WB) keeps the file's LS attachment.
        """
        spec = device if isinstance(device, SpringSpec) else self.spring.with_device(device)
        return dataclasses.replace(self, spring=spec)

    def with_tasks(self, tasks: Iterable[TaskSpec], dt: float | None = None) -> DesignFile:
        """The design with other tasks (and step [s])."""
        return dataclasses.replace(self, tasks=tuple(tasks), dt=self.dt if dt is None else dt)

    def with_robot(self, robot: RobotSpec) -> DesignFile:
        """The design with another robot."""
        return dataclasses.replace(self, robot=robot)

    def with_drives(self, drives: Drivetrain | None) -> DesignFile:
        """The design with another drivetrain (``None``: none)."""
        return dataclasses.replace(self, drives=drives)

    # ------------------------------------------------------------------ files
    def to_dict(self) -> dict[str, Any]:
        """The file's tables (:func:`design_from_dict` reads them back to an equal design)."""
        out: dict[str, Any] = {"format": FORMAT}
        robot, spring = self.robot.to_dict(), self.spring.to_dict()
        if robot:
            out["robot"] = robot
        if spring:
            out["spring"] = spring
        if self.tasks:
            out["dt"] = self.dt
            out["task"] = [t.to_dict() for t in self.tasks]
        if self.drives is not None or self.catalogue is not None:
            out["drives"] = {} if self.drives is None else self.drives.to_dict()
            if self.catalogue is not None:  # the motors whole: the file needs no other file
                c = self.catalogue
                out["drives"]["catalogue"] = {"name": c.name, "illustrative": c.illustrative}
                out["drives"]["catalogue"]["motor"] = [m.to_dict() for m in c.motors]
        return out

    def save(self, path: str | Path, comment: str = "", what: str = "--save", *, atomic: bool = True) -> Path:
        """Write the design to ``path`` (``.toml``, ``.yaml`` or ``.yml``), atomically [path].

        Args:
            path: the file to write (absent or a regular file).
            comment: a line for the header (e.g. the command that made it).
            what: how to name the file in an error.
            atomic: ``False`` writes ``path`` in place: a temporary of :func:`rr4rr_pin.files.staged`
                that the caller commits (the CLI, once it has printed).

        Raises:
            ParameterError: another suffix.
            OutputError: the target may not be written.
        """
        target = Path(path)
        date = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
        header = [f"rr4rr design file, written by rr4rr_pin {__version__} on {date}"]
        header += [comment] if comment else []
        header += [
            "SI units (m, kg, s, N, rad); rr4rr simulate, energy, view, tune, map, reproduce --design FILE"
        ]
        head = "".join(f"# {line}\n" for line in header)
        text = head + dump_table(self.to_dict(), target.suffix)
        if not atomic:
            target.write_text(text, encoding="utf-8")
            return target
        return write_text(target, text, what)


def _drives(data: Any, folder: Path, where: str) -> tuple[Drivetrain | None, Catalogue | None]:
    """The drivetrain of a ``[drives]`` table (a file, or inline) and its own motor catalogue.

    ``catalogue`` is a path to a catalogue file, or a table (``name``, ``illustrative``, and a
    ``motor`` list) as :meth:`DesignFile.to_dict` writes it; the drives may name its motors and
    the example catalogue's.
    """
    values = table(data, where, DRIVES_KEYS)
    own: Catalogue | None = None
    if "catalogue" in values:
        given = values.pop("catalogue")
        if isinstance(given, Mapping):
            head = {k: given[k] for k in ("name", "illustrative") if k in given}
            body = {k: v for k, v in given.items() if k not in head}
            own = Catalogue.from_dict({"catalogue": head, **body}, f"{where} catalogue")
        else:
            own = load_catalogue(_path(given, folder, f"{where} catalogue"))
    names = candidates(own)
    if "file" in values:
        if set(values) - {"file"}:
            raise ParameterError(
                f"{where}: give file = ... or an inline drivetrain ([drives.driver], [[drives.axis]]), "
                "not both"
            )
        return load_drivetrain(_path(values["file"], folder, f"{where} file"), names), own
    if not values:
        return None, own
    return Drivetrain.from_dict(values, names, where), own


def _path(value: Any, folder: Path, what: str) -> Path:
    if not isinstance(value, str) or not value:
        raise ParameterError(f"{what} must be a path (a string), got {shown(value)}")
    path = Path(value)
    return path if path.is_absolute() else folder / path


def design_from_dict(
    data: Any, folder: str | Path = ".", where: str = "design", tables: Sequence[str] = TABLES
) -> DesignFile:
    """A design from the tables of a design file.

    Args:
        data: the file's data (a mapping; ``None``: an empty file).
        folder: where relative paths (drive files, catalogues) are found [path].
        where: what to call the file in messages.
        tables: the tables this file may hold (``("robot", "spring")`` for a parameters file).

    Raises:
        ParameterError: an unknown or unexpected table, or an invalid value (named with its table).
    """
    values = table({} if data is None else data, where)
    fields_at_top = [k for k in values if k in FIELD_NAMES]
    if fields_at_top:  # a parameters file of the first releases: RobotParams fields at the top level
        if "robot" in values:
            raise ParameterError(
                f"{where}: top-level keys {sorted(fields_at_top)} beside a [robot] table are ambiguous; "
                "put every robot field in [robot]"
            )
        values = {k: v for k, v in values.items() if k not in fields_at_top} | {
            "robot": {k: values[k] for k in fields_at_top}
        }
    allowed = ("format", *tables)
    unknown = sorted(set(values) - set(TABLES) - {"format"})
    if unknown:
        raise ParameterError(f"{where}: unknown key(s) {unknown}; valid keys: {list(('format', *TABLES))}")
    unexpected = sorted(set(values) - set(allowed))
    if unexpected:
        raise ParameterError(
            f"{where}: this file may hold {list(tables)}, not {unexpected} (give a design file as --design)"
        )
    if "format" in values and values["format"] != FORMAT:
        raise ParameterError(f"{where}: format must be {FORMAT!r}, got {shown(values['format'])}")
    robot_table = values.get("robot")
    misplaced = sorted(set(robot_table) & set(ATTACHMENT_KEYS)) if isinstance(robot_table, Mapping) else []
    if misplaced:
        raise ParameterError(
            f"{where}: {misplaced} describe the spring, not the robot: put them in a [spring] table"
        )
    robot = RobotSpec.from_dict(values.get("robot", {}), f"{where}: [robot]")
    spring = _spring(values.get("spring", {}), where)
    if spring.kind == "LS":  # a clear message now, not at the first command that uses it
        try:
            spring.attachment.check_fits(robot.params())
        except ParameterError as err:
            raise ParameterError(f"{where}: [spring]: {err}") from None
    tasks: tuple[TaskSpec, ...] = ()
    dt = 1e-3
    if "task" in values:
        mix = TaskMix.from_dict({k: values[k] for k in ("task", "dt") if k in values}, where)
        tasks, dt = mix.tasks, mix.dt
    elif "dt" in values:
        try:
            dt = real(values["dt"], "dt", MIN_DT, MAX_DT, unit="s")
        except ParameterError as err:
            raise ParameterError(f"{where}: {err}") from None
    try:
        drives, own = (
            _drives(values["drives"], Path(folder), f"{where}: [drives]")
            if "drives" in values
            else (None, None)
        )
        return DesignFile(robot, spring, tasks, dt, drives, own, where)
    except ParameterError as err:
        message = str(err)
        raise ParameterError(message if message.startswith(where) else f"{where}: {message}") from None


def _spring(data: Any, where: str) -> SpringSpec:
    return SpringSpec.from_dict(data, f"{where}: [spring]")


def load_design(path: str | Path, tables: Sequence[str] = TABLES, what: str = "design") -> DesignFile:
    """Read a design file (``.toml``, ``.yaml`` or ``.yml``), see :func:`design_from_dict`.

    Args:
        path: the file.
        tables: the tables it may hold.
        what: what it is, for messages (``"params"``, ``"design"``).

    Raises:
        ParameterError: a missing, unreadable or invalid file (the message names it).
    """
    p = file_path(path, f"{what} file")
    return design_from_dict(read_table(p, what), p.parent, str(p), tables)


@dataclass(frozen=True)
class Config:
    """What a parameters file holds: the robot and where the coil spring is attached.

    Attributes:
        robot: the robot.
        attachment: where the coil spring is attached (Fig. 4).
    """

    robot: RobotParams = field(default_factory=RobotParams)
    attachment: Attachment = field(default_factory=Attachment)


def load_config(path: str | Path) -> Config:
    """The robot and the spring attachment of a parameters file (``[robot]``, ``[spring]``).

    Raises:
        ParameterError: a missing or invalid file, or one with other tables (the message names it).
    """
    design = load_design(path, ("robot", "spring"), "params")
    return Config(design.params(), design.spring.attachment)


def load_params(path: str | Path) -> RobotParams:
    """The robot of a parameters or design file (see :func:`load_config`)."""
    return load_design(path, TABLES, "params").params()
