"""Ctrl-C and SIGTERM while a command runs: one line, status 130 or 143, every cleanup run.

:class:`Signals` holds the command's handlers from the first line of
:func:`rr4rr_pin.app.cli.main` to its last: Ctrl-C raises ``KeyboardInterrupt``
and SIGTERM :class:`Terminated` in the main thread, so that the package's
``finally`` blocks end pool workers, remove temporary files and stop the viewer's
server. :func:`interruption` reads what an exception says of an interrupt, through
the ``SystemError`` or ``ImportError`` compiled code can wrap it in. A process forked while a
command runs (a pool's worker) gets a worker's signals and ends with the command.
"""

from __future__ import annotations

import os
import signal
import sys
from collections.abc import Callable
from typing import Any

EXIT_SIGINT = 128 + signal.SIGINT
EXIT_SIGTERM = 128 + signal.SIGTERM


class Terminated(BaseException):
    """SIGTERM, raised in the main thread so that ``finally`` blocks clean up."""


#: The exceptions compiled code wraps an interrupt in: ``SystemError`` (a numba kernel, a C
#: function returning with the handler's exception set) and ``ImportError`` (an extension
#: module's initialization interrupted: pybind11's "initialization failed", scipy's HiGHS).
WRAPPERS: tuple[type[BaseException], ...] = (SystemError, ImportError)


def interruption(err: BaseException) -> tuple[str, int] | None:
    """What an exception says of an interrupt: its one line and exit status, ``None`` if none.

    Ctrl-C is ``("interrupted", 130)``, SIGTERM ``("terminated", 143)``. A signal handler
    that raises while compiled code (a numba kernel, a C extension) calls back into
    Python can surface as ``SystemError: ... returned a result with an exception set``,
    and one during an extension module's initialization as ``ImportError: initialization
    failed`` (:data:`WRAPPERS`), whose ``__cause__`` (or ``__context__``) is the interrupt:
    it is looked for there. A wrapper with no interrupt behind it is a bug or a broken
    install, and gives ``None``; so does any other exception, whatever its cause.

    Args:
        err: the exception that ended a command.
    """
    found: BaseException | None = err
    seen: set[int] = set()  # a chain may loop
    while found is not None and id(found) not in seen:
        if isinstance(found, KeyboardInterrupt):
            return "interrupted", EXIT_SIGINT
        if isinstance(found, Terminated):
            return "terminated", EXIT_SIGTERM
        if not isinstance(found, WRAPPERS):
            return None
        seen.add(id(found))
        found = found.__cause__ or found.__context__
    return None


#: Every how long an interrupt is raised again until the command ends [s]: one that code
#: swallowed (a bare ``except:``, a ``__del__``, a hook of ``os.fork``) is raised anew.
RETRY = 0.01


def _ending() -> bool:
    """Whether the exception being handled here is an interrupt (its cleanups are running)."""
    handled = sys.exc_info()[1]
    return handled is not None and interruption(handled) is not None


class Signals:
    """The command's handlers of Ctrl-C and SIGTERM, from the first line of :func:`main` to its last.

    Ctrl-C raises ``KeyboardInterrupt`` and SIGTERM :class:`Terminated` in the main
    thread, so that the package's ``finally`` blocks clean up. Some code swallows any
    exception: Cython's memoryview set-up in a module's initialization (``try: ...
    except: pass``, numpy.random and scipy at import), a hook of ``os.fork`` as a pool
    starts a worker, a ``__del__`` or a weakref callback ("Exception ignored in ...").
    So an interrupt, once raised, is raised again every :data:`RETRY` (SIGALRM) until the
    command ends, except while it is being handled (its cleanups run undisturbed; so does
    a second Ctrl-C's). A process forked meanwhile does not inherit the handlers, and
    ends with the command (:func:`_forked`).

    Only the main thread may set handlers (elsewhere nothing changes), and a signal the
    command was started with ignored (``rr4rr map &`` in a script) stays ignored.
    """

    def __init__(self) -> None:
        self.previous: dict[int, Any] = {}  # the handlers before, by signal
        self.pending: type[BaseException] | None = None  # the interrupt raised, until the command ends
        self.unraisablehook = sys.unraisablehook
        self.pid = os.getpid()
        if not threading_main():
            return
        for signum, kind in ((signal.SIGINT, KeyboardInterrupt), (signal.SIGTERM, Terminated)):
            if signal.getsignal(signum) is not signal.SIG_IGN:
                self.previous[signum] = signal.signal(signum, self._raiser(kind)) or signal.SIG_DFL  # None: C
        sys.unraisablehook = self._swallowed
        _CATCHING.append(self)

    def _raiser(self, kind: type[BaseException]) -> Callable[[int, Any], None]:
        """The handler of a signal: ``kind`` raised now and again, unless an interrupt is being handled."""

        def handler(signum: int, frame: Any) -> None:
            if os.getpid() != self.pid:  # a child forked a moment ago, before _forked gave it its own
                _as_a_worker(signum)
                return
            if _ending():  # a second Ctrl-C does not cut short the first one's cleanups
                return
            self.pending = kind
            self._repeat()
            raise kind

        return handler

    def _repeat(self) -> None:
        """Raise :attr:`pending` again every :data:`RETRY` (SIGALRM) until the command ends."""
        if signal.SIGALRM not in self.previous:
            self.previous[signal.SIGALRM] = signal.signal(signal.SIGALRM, self._again) or signal.SIG_DFL
        signal.setitimer(signal.ITIMER_REAL, RETRY, RETRY)

    def _again(self, signum: int, frame: Any) -> None:
        """SIGALRM: the pending interrupt raised again, if no code is handling it (it was swallowed)."""
        if self.pending is not None and not _ending() and os.getpid() == self.pid:
            raise self.pending

    def _swallowed(self, unraisable: Any) -> None:
        """``sys.unraisablehook``: an interrupt left to its repetition; the rest to the hook before."""
        exc = unraisable.exc_value
        interrupt = None if exc is None else interruption(exc)
        if interrupt is None or not threading_main():
            self.unraisablehook(unraisable)
            return
        self.pending = self.pending or (KeyboardInterrupt if interrupt[1] == EXIT_SIGINT else Terminated)
        self._repeat()

    def _stop(self) -> None:
        """No repetition any more."""
        self.pending = None
        if signal.SIGALRM in self.previous:
            signal.setitimer(signal.ITIMER_REAL, 0)

    def leave(self) -> None:
        """The command ends now: no repetition, and a further Ctrl-C or SIGTERM is ignored."""
        self._stop()
        for signum in self.previous:
            signal.signal(signum, signal.SIG_IGN)

    def restore(self) -> None:
        """Give back the handlers and the ``sys.unraisablehook`` in place before."""
        if self not in _CATCHING:
            return
        _CATCHING.remove(self)
        self._stop()
        for signum, handler in self.previous.items():
            signal.signal(signum, handler)
        sys.unraisablehook = self.unraisablehook


_CATCHING: list[Signals] = []  # the handlers of the commands running in this process


def _forked() -> None:
    """In a child forked while a command runs (a pool's worker): a worker's signals, ending with the command.

    The command's handlers would raise its exceptions in the child (a traceback of the
    worker on SIGTERM before its initializer ran): here SIGTERM ends the child and
    Ctrl-C is left to the command, as :func:`~rr4rr_pin.workers.worker_init` then sets.
    And the child ends when the command's process does: an interrupt that comes as a
    pool forks a worker leaves a child its pool never registered, which nothing else
    would end (it would wait for tasks forever).
    """
    if not _CATCHING:
        return
    parent = _CATCHING[0].pid
    while _CATCHING:
        catching = _CATCHING.pop()
        sys.unraisablehook = catching.unraisablehook
        for signum, action in ((signal.SIGINT, signal.SIG_IGN), (signal.SIGTERM, signal.SIG_DFL)):
            if signum in catching.previous:
                signal.signal(signum, action)
        if signal.SIGALRM in catching.previous:
            signal.signal(signal.SIGALRM, catching.previous[signal.SIGALRM])
    _end_with(parent)


def _as_a_worker(signum: int) -> None:
    """A signal in a child forked while a command runs, before :func:`_forked` ran: as a worker's.

    Ctrl-C is left to the command (ignored here), SIGTERM ends the child at once, without a
    traceback (the handler would otherwise raise the command's exception inside the fork's hook:
    "Exception ignored in _forked").
    """
    if signum == signal.SIGTERM:
        os._exit(EXIT_SIGTERM)


def _end_with(parent: int) -> None:
    """Have Linux send SIGTERM to this child when ``parent`` ends (strictly: the thread that forked it)."""
    if not sys.platform.startswith("linux"):  # pragma: no cover
        return
    import ctypes

    try:
        ctypes.CDLL(None).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):  # pragma: no cover - no libc
        return
    if os.getppid() != parent:  # it ended before the request
        os._exit(EXIT_SIGTERM)


if hasattr(os, "register_at_fork"):  # not on Windows
    os.register_at_fork(after_in_child=_forked)


def threading_main() -> bool:
    """Whether this is the main thread (only it may set signal handlers)."""
    import threading

    return threading.current_thread() is threading.main_thread()
