"""The ``rr4rr`` command line: parses arguments, calls the API, prints.

A user error (bad parameter, unreachable task, missing file) prints one line
``rr4rr: error: ...`` on stderr and exits with status 2, without a traceback.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from . import __version__
from .errors import Rr4rrError


def _cmd_reproduce(args: argparse.Namespace) -> int:
    from .report import reproduce

    report = reproduce(args.out, progress=None if not args.quiet else False)
    print(f"wrote {report}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``rr4rr`` with all its subcommands."""
    parser = argparse.ArgumentParser(
        prog="rr4rr",
        description="Dynamics and natural motion of the RR-4R-R robot (Bruzzone, Verotti, Fanghella).",
    )
    parser.add_argument("--version", action="version", version=f"rr4rr_pin {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    rep = sub.add_parser(
        "reproduce",
        help="regenerate every result of the paper",
        description="Regenerate the paper's results: figures, results.json and report.html.",
    )
    rep.add_argument("--out", type=Path, default=Path("results"), help="output folder (default: results/)")
    rep.add_argument("--quiet", action="store_true", help="no progress bar")
    rep.set_defaults(func=_cmd_reproduce)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``rr4rr`` console script; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except (Rr4rrError, ValueError, OSError) as err:
        print(f"rr4rr: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
