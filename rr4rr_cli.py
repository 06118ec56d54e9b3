"""The ``rr4rr`` console script: Ctrl-C and SIGTERM covered from its first line.

A console script imports the module of its entry point before it calls it,
and importing :mod:`rr4rr_pin.app.cli` first imports the package. This module
lies outside the package and imports nothing of it until its handlers are in
place: a Ctrl-C or a SIGTERM while Python imports ``rr4rr_pin`` ends the
command with the line it ends with later, ``rr4rr: interrupted`` (status 130)
or ``rr4rr: terminated`` (143), and no traceback. Nothing has started by then
that needs cleaning up (no worker, no file), so the process ends at once.
:func:`rr4rr_pin.app.cli.main` then sets its own handlers for the run (an
interrupt there runs the package's cleanups) and gives these back when it
returns, for the interpreter's exit.

Only the interpreter's own start-up (``site``, before this module is
imported) is left to the signals' default actions, which no module can
change: the shell reports 130 or 143 there too. Once the command has ended,
a signal while the interpreter exits is ignored: the command's status stands.
"""

from __future__ import annotations

import os
import signal
import sys

_LINES: dict[int, str] = {signal.SIGINT: "interrupted", signal.SIGTERM: "terminated"}


def _leave(signum: int, frame: object) -> None:
    """End the process now: one line, then exit status 128 + the signal's number."""
    for other in _LINES:  # a second signal while leaving changes nothing
        signal.signal(other, signal.SIG_IGN)
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except Exception:  # closed, or interrupted mid-write: the line goes out all the same
            pass
    try:
        os.write(2, f"rr4rr: {_LINES[signum]}\n".encode())
    except OSError:  # no stderr
        pass
    os._exit(128 + signum)


def main() -> int:
    """Run ``rr4rr`` on ``sys.argv``, Ctrl-C and SIGTERM covered from the first import; the exit status."""
    for signum in _LINES:
        if signal.getsignal(signum) is not signal.SIG_IGN:  # ``rr4rr ... &`` in a script: stays ignored
            signal.signal(signum, _leave)
    try:
        from rr4rr_pin.app.cli import main as run

        return run()
    finally:
        _ended()


def _ended() -> None:
    """The command has ended: a Ctrl-C or SIGTERM while the interpreter exits is ignored.

    Python gives the signals back their default actions as it finalizes (a SIGTERM there would
    end a finished command with no line and status -15); ignored, the command's status stands.
    """
    for signum in _LINES:
        signal.signal(signum, signal.SIG_IGN)


if __name__ == "__main__":
    sys.exit(main())
