"""The command line's options: argparse types on the package's one checker, shared option groups.

Every number an option takes is parsed here (ASCII digits only) and checked
by :func:`rr4rr_pin.checks.real`, so a bad value is one line naming the
option, the value and the valid range. The option groups (the robot and
design files, a task, a device) are declared once and added by the commands
that take them; :func:`design_of` turns them into the one
:class:`~rr4rr_pin.design_file.DesignFile` every command then works on.
"""

from __future__ import annotations

import argparse
import re
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

from ..checks import real, shown

if TYPE_CHECKING:
    from ..design_file import DesignFile

EXIT_USER_ERROR = 2

#: The default step of a task [s]. The options' bounds are their quantities' own, read from their owners
#: (``tasks.spec``, ``tasks.mix``, ``balancing.spec``) when a command's parser is built.
DEFAULT_DT = 1e-3

#: A number as an option writes it: ASCII digits only (an Arabic-Indic one is not 1), inf and nan named.
_NUMBER = re.compile(r"[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?|[+-]?(inf|infinity|nan)", re.I)
#: The options that describe a task (a design file's [[task]] tables replace them).
TASK_OPTIONS = ("trajectory", "t_vert", "t_stop", "centre", "size", "waypoints")


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line and exit status 2."""

    def error(self, message: str) -> NoReturn:
        """One line on stderr, exit status 2."""
        self.exit(EXIT_USER_ERROR, f"rr4rr: error: {message} (see '{self.prog} --help')\n")


def number(
    option: str, low: float, high: float, low_open: bool = False, unit: str = ""
) -> Callable[[str], float]:
    """An argparse type: a finite number in ``[low, high]`` (``(low, high]`` with ``low_open``)."""

    def parse(text: str) -> float:
        if not _NUMBER.fullmatch(text.strip()):
            raise argparse.ArgumentTypeError(f"{option} must be a number, got {shown(text)}")
        try:
            return real(float(text), option, low, high, low_open=low_open, unit=unit)
        except ValueError as err:  # a ParameterError, its message naming the option and the range
            head, got, _ = str(err).rpartition(", got ")
            raise argparse.ArgumentTypeError(f"{head}{got}{shown(text)}") from None

    return parse


def count(option: str, high: int) -> Callable[[str], int]:
    """An argparse type: an integer in [1, high]."""

    def parse(text: str) -> int:
        if not re.fullmatch(r"\+?[0-9]{1,30}", text.strip()):
            raise argparse.ArgumentTypeError(f"{option} must be an integer in [1, {high}], got {shown(text)}")
        value = int(text)
        if not 1 <= value <= high:
            raise argparse.ArgumentTypeError(f"{option} must be an integer in [1, {high}], got {shown(text)}")
        return value

    return parse


def add_limit(p: argparse.ArgumentParser, option: str, default: int, high: int, what: str) -> None:
    """An option bounding a command's work: ``option`` an integer in [1, ``high``], ``default`` if not given.

    Args:
        p: the command's parser.
        option: the option, ``"--max-..."`` (its value is ``args.max_...``, which
            :func:`~rr4rr_pin.app.cli.main` names when memory runs out).
        default: the value when the option is not given.
        high: the largest value accepted.
        what: the help's text before the default, e.g. ``"refuse a map of more cells"``.
    """
    p.add_argument(option, type=count(option, high), default=default, help=f"{what} (default {default})")


def add_files(p: argparse.ArgumentParser, design: bool = True) -> None:
    """``--params`` (a robot and spring file) and ``--design`` (a design file)."""
    p.add_argument(
        "--params",
        type=Path,
        help="robot parameters, a TOML or YAML file of [robot] and [spring] (default: the paper's)",
    )
    if design:
        p.add_argument(
            "--design",
            type=Path,
            help="a design file (TOML or YAML: [robot], [spring], [[task]], [drives]), "
            "e.g. from rr4rr design --save",
        )


def add_payload(p: argparse.ArgumentParser, note: str) -> None:
    """``--payload``: the robot's ``m_p`` [kg], replacing the robot file's."""
    from ..tasks.spec import MAX_PAYLOAD

    p.add_argument(
        "--payload",
        type=number("--payload", 0.0, MAX_PAYLOAD, unit="kg"),
        help=f"payload m_p [kg] (default: m_p of the robot file, else the paper's 0.5 kg); {note}",
    )


def add_task(p: argparse.ArgumentParser) -> None:
    """The options of one task (S, R or waypoints) and of its sampling."""
    from ..tasks.mix import MAX_DT, MIN_DT
    from ..tasks.registry import NAMED
    from ..tasks.spec import MAX_PERIOD, MAX_STOP
    from ..tasks.trajectories import MAX_LENGTH, MAX_SAMPLES

    p.add_argument("--trajectory", choices=NAMED, help="square S or radial R (default S)")
    p.add_argument(
        "--waypoints", type=Path, help="a task through these waypoints: CSV x,y,z[,theta] [m, rad]"
    )
    p.add_argument(
        "--t-vert",
        type=number("--t-vert", 0.0, MAX_PERIOD, True, "s"),
        help="vertical period T_vert [s] (default 1)",
    )
    p.add_argument(
        "--t-stop",
        type=number("--t-stop", 0.0, MAX_STOP, unit="s"),
        help="stop after each move [s] (default 0)",
    )
    add_payload(p, "a spring (TS, LS) is tuned with it, so a new payload retunes the spring")
    p.add_argument(
        "--dt",
        type=number("--dt", MIN_DT, MAX_DT, unit="s"),
        help=f"time step [s] (default: the design file's, else {DEFAULT_DT:g}; at least 20 steps per move)",
    )
    add_limit(p, "--max-samples", MAX_SAMPLES, 10**9, "refuse a task of more samples, about 1.5 kB each")
    p.add_argument(
        "--centre",
        nargs=3,
        type=number("--centre", -MAX_LENGTH, MAX_LENGTH, unit="m"),
        metavar=("X", "Y", "Z"),
        help="centre C of S or R [m] (default: the paper's C scaled to the robot's reach l1 + l3)",
    )
    p.add_argument(
        "--size",
        type=number("--size", 0.0, MAX_LENGTH, True, "m"),
        help="half side d of the square, radius of R [m] (default: the paper's d scaled likewise)",
    )


def add_device(p: argparse.ArgumentParser, what: str = "balancing device") -> None:
    """``--balancing`` (a device of the registry) and ``--tn`` (its natural period)."""
    from ..balancing.registry import LABELS
    from ..balancing.spec import MAX_PERIOD, MIN_PERIOD

    p.add_argument(
        "--balancing",
        type=str.upper,
        choices=LABELS,
        help=f"{what} (default: the design file's spring, else LS)",
    )
    p.add_argument(
        "--tn",
        type=number("--tn", MIN_PERIOD, MAX_PERIOD, unit="s"),
        help="natural period T_n a TS or LS is tuned to [s] (default: T_vert, the tasks' weighted mean)",
    )


def _given(args: argparse.Namespace, names: tuple[str, ...]) -> list[str]:
    return [f"--{n.replace('_', '-')}" for n in names if getattr(args, n, None) is not None]


def load_files(args: argparse.Namespace) -> DesignFile:
    """The design of ``--design`` or ``--params`` (not both), else the paper's robot and nothing more."""
    from ..design_file import DesignFile, load_design

    design_path, params_path = getattr(args, "design", None), getattr(args, "params", None)
    if design_path is not None and params_path is not None:
        raise _error("--params and --design both give the robot: give one (a design file holds [robot] too)")
    if design_path is not None:
        return load_design(design_path, what="design")
    if params_path is not None:
        return load_design(params_path, ("robot", "spring"), "params")
    return DesignFile()


def design_of(args: argparse.Namespace, task: bool = True) -> DesignFile:
    """The design a command works on: the file's, with the options' payload, task and step.

    A task given by options is refused beside a design file's own tasks (one or the other).
    """
    from ..tasks.spec import TaskSpec, load_waypoints

    design = load_files(args)
    if getattr(args, "payload", None) is not None:
        design = design.with_robot(design.robot.with_fields(m_p=args.payload))
    if not task:
        return design
    given = _given(args, TASK_OPTIONS)
    if design.tasks and given:
        raise _error(
            f"{' '.join(given)} {'describes' if len(given) == 1 else 'describe'} a task, and the design file "
            f"{args.design} has its own [[task]] tables: give one or the other"
        )
    dt = args.dt if args.dt is not None else design.dt
    if design.tasks:
        return design.with_tasks(design.tasks, dt)
    if args.waypoints is not None:
        for option in ("trajectory", "centre", "size"):
            if getattr(args, option) is not None:
                raise _error(f"--waypoints gives the task's points; --{option} places S and R, not waypoints")
        spec = TaskSpec(
            "waypoints",
            args.t_vert if args.t_vert is not None else 1.0,
            args.t_stop or 0.0,
            waypoints=load_waypoints(args.waypoints),
        )
    else:
        spec = TaskSpec(
            args.trajectory or "S",
            args.t_vert if args.t_vert is not None else 1.0,
            args.t_stop or 0.0,
            centre=None if args.centre is None else tuple(args.centre),
            size=args.size,
        )
    return design.with_tasks([spec], dt)


def device_kind(args: argparse.Namespace, design: DesignFile) -> str | None:
    """The ``--balancing`` device, ``None`` for the design's own spring, else the default LS."""
    if getattr(args, "balancing", None) is not None:
        return str(args.balancing)
    return None if design.spring.kind is not None else "LS"


def _error(message: str) -> Exception:
    from ..errors import ParameterError

    return ParameterError(message)


def option_names(*names: str) -> dict[str, str]:
    """The library's argument names as options: ``{"dt": "--dt", "max_samples": "--max-samples"}``."""
    return {n: f"--{n.replace('_', '-').lower()}" for n in names}


def plain(value: Any) -> Any:
    """A path as its text, the rest as it is (for JSON)."""
    return str(value) if isinstance(value, Path) else value
