"""The ``rr4rr`` command line: the commands of :mod:`rr4rr_pin.app.commands`, errors and signals.

Commands: ``reproduce`` (the paper, end to end, and the report of a design
file), ``tune`` (spring parameters for a natural period), ``simulate``
(torques of tasks), ``energy`` (joules per cycle through the drives, motor
sizing and selection, a line's year), ``map`` (a design map to NetCDF),
``design`` (the task-optimal spring for a task mix, and its design file) and
``view`` (the meshcat viewer). Each command is one module (parse, call the
library, print); only the command that runs is imported. A user error (bad
parameter, unreachable task, missing file) prints one line ``rr4rr: error:
...`` on stderr and exits with status 2, without a traceback, before anything
is computed or written where that can be known. Ctrl-C exits 130 and SIGTERM
143 (pool workers ended, temporary files removed, the viewer's server
stopped, earlier outputs intact); a closed pipe (``| head``) ends quietly.
"""

from __future__ import annotations

import argparse
import importlib
import os
import signal
import sys
from collections.abc import Sequence
from types import ModuleType
from typing import Any, NoReturn

from .commands import COMMANDS
from .options import EXIT_USER_ERROR, Parser

EXIT_SIGINT = 128 + signal.SIGINT
EXIT_SIGTERM = 128 + signal.SIGTERM
EXIT_SIGPIPE = 128 + signal.SIGPIPE


class _Terminated(BaseException):
    """SIGTERM, raised in the main thread so that ``finally`` blocks clean up."""


def command(name: str) -> ModuleType:
    """The module of command ``name`` (:data:`~rr4rr_pin.app.commands.COMMANDS`)."""
    return importlib.import_module(f"{__package__}.commands.{name}")


def _chosen(argv: Sequence[str]) -> str | None:
    """The command named on the command line (the first word that is not an option)."""
    return next((a for a in argv if not a.startswith("-")), None)


def build_parser(argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    """The argument parser of ``rr4rr``; the options of the command in ``argv`` (every one if ``None``)."""
    from .. import __version__

    parser = Parser(
        prog="rr4rr",
        description="Dynamics and natural motion of the RR-4R-R robot (Bruzzone, Verotti, Fanghella).",
    )
    parser.add_argument("--version", action="version", version=f"rr4rr_pin {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser)
    chosen = None if argv is None else _chosen(argv)
    for name in COMMANDS:
        module = command(name)
        p = sub.add_parser(name, help=module.HELP, description=module.HELP)
        if argv is None or name == chosen:
            module.add_arguments(p)
        p.set_defaults(run=module.run)
    return parser


def _raise_terminated(signum: int, frame: Any) -> NoReturn:
    raise _Terminated


def _quiet_stdout() -> None:
    """After a closed pipe: point stdout at /dev/null so the interpreter's final flush is silent."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):  # pragma: no cover - stdout without a descriptor
        pass


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``rr4rr`` console script; returns the exit status."""
    from ..errors import Rr4rrError

    words = list(sys.argv[1:] if argv is None else argv)
    args = build_parser(words).parse_args(words)
    args.argv = words  # the command as given (a design file records what made it)
    previous = None
    if threading_main():
        previous = signal.signal(signal.SIGTERM, _raise_terminated)
    try:
        return int(args.run(args))
    except (Rr4rrError, ValueError, OSError) as err:
        if isinstance(err, BrokenPipeError):
            _quiet_stdout()
            return EXIT_SIGPIPE
        print(f"rr4rr: error: {' '.join(str(err).split())}", file=sys.stderr)
        return EXIT_USER_ERROR
    except MemoryError:
        print("rr4rr: error: out of memory; ask for less (--max-samples, --max-cells)", file=sys.stderr)
        return EXIT_USER_ERROR
    except KeyboardInterrupt:
        return _interrupted("interrupted", EXIT_SIGINT, argv is None)
    except _Terminated:
        return _interrupted("terminated", EXIT_SIGTERM, argv is None)
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def _interrupted(what: str, status: int, leave_now: bool) -> int:
    """Report an interrupt; from the command line, end the process at once.

    Every cleanup of the package has run in its ``finally`` blocks by now (workers
    terminated, temporary files removed, servers stopped). The interpreter's own exit
    would then join the process pool's manager thread, which can deadlock once its
    workers were terminated (CPython 3.11), so the command ends with ``os._exit``.
    Called in-process (``main(argv)``), it returns the status.
    """
    print(f"rr4rr: {what}", file=sys.stderr)
    if not leave_now:
        return status
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # pragma: no cover - a closed stream
            pass
    os._exit(status)


def threading_main() -> bool:
    """Whether this is the main thread (only it may set signal handlers)."""
    import threading

    return threading.current_thread() is threading.main_thread()


if __name__ == "__main__":
    sys.exit(main())
