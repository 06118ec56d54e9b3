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
143 with one line, ``rr4rr: interrupted`` or ``rr4rr: terminated`` (pool
workers ended, temporary files removed, the viewer's server stopped, earlier
outputs intact), at any moment: while the command's module is imported, while
it runs, inside a compiled kernel; the console script's entry, ``rr4rr_cli``
(outside the package), covers the imports before :func:`main`. A closed pipe
(``| head``) ends quietly.
"""

from __future__ import annotations

import argparse
import importlib
import os
import signal
import sys
from collections.abc import Sequence
from types import ModuleType

from ..errors import Rr4rrError
from .commands import COMMANDS
from .options import EXIT_USER_ERROR, Parser
from .output import drop_stdout
from .signals import EXIT_SIGINT, EXIT_SIGTERM, Signals, Terminated, interruption

__all__ = ["EXIT_SIGINT", "EXIT_SIGPIPE", "EXIT_SIGTERM", "build_parser", "command", "interruption", "main"]

EXIT_SIGPIPE = 128 + signal.SIGPIPE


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


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``rr4rr`` command (``argv`` ``None``: ``sys.argv``); returns the exit status.

    The signal handlers are set first: a Ctrl-C or a SIGTERM while the command's module
    is imported (numpy, Pinocchio, ...), while the options are parsed or while the
    command runs, compiled kernels included, ends it with one line and 130 or 143
    (:func:`~rr4rr_pin.app.signals.interruption`). The handlers in place before are put back at the end; the
    console script's (``rr4rr_cli``) cover the imports before this function runs.

    Args:
        argv: the words after ``rr4rr``; ``None`` is the command line of this process,
            which an interrupt then ends at once (:func:`_interrupted`).
    """
    handlers = Signals()
    args = None
    try:
        words = list(sys.argv[1:] if argv is None else argv)
        args = build_parser(words).parse_args(words)
        args.argv = words  # the command as given (a design file records what made it)
        return int(args.run(args))
    except (KeyboardInterrupt, Terminated, SystemError, ImportError) as err:  # signals.WRAPPERS
        interrupt = interruption(err)
        if interrupt is None:
            raise
        if argv is None:
            handlers.leave()
        return _interrupted(*interrupt, argv is None)
    except (Rr4rrError, ValueError, OSError) as err:
        if isinstance(err, BrokenPipeError):
            drop_stdout()
            return EXIT_SIGPIPE
        print(f"rr4rr: error: {' '.join(str(err).split())}", file=sys.stderr)
        return EXIT_USER_ERROR
    except MemoryError:
        print(f"rr4rr: error: out of memory; ask for less{_limits(args)}", file=sys.stderr)
        return EXIT_USER_ERROR
    finally:
        handlers.restore()


def _limits(args: argparse.Namespace | None) -> str:
    """The options that bound the command's work (``--max-...``), as ``" (--max-a, --max-b)"``; or ``""``."""
    given = vars(args) if args is not None else {}
    names = sorted("--" + key.replace("_", "-") for key in given if key.startswith("max_"))
    return f" ({', '.join(names)})" if names else ""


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


if __name__ == "__main__":
    try:
        status = main()
    finally:  # ended: a signal while the interpreter exits is ignored, as the console script does
        for _signum in (signal.SIGINT, signal.SIGTERM):
            signal.signal(_signum, signal.SIG_IGN)
    sys.exit(status)
