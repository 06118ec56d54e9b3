"""Signals and servers: SIGINT/SIGTERM end workers and servers cleanly; the viewer listens on loopback only."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest

from rr4rr_pin.app import cli, signals
from rr4rr_pin.files import MANIFEST, MANIFEST_FORMAT, TEMP_PREFIX, file_record


def _deliverable_signals():
    """In the child: Ctrl-C and SIGTERM as a terminal gives them. A test run may leave them ignored or
    blocked (libraries' threads block signals), and both survive fork and exec."""
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT, signal.SIGTERM})
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def start(*args, cwd=None):
    return subprocess.Popen(
        [sys.executable, "-m", "rr4rr_pin.app.cli", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=cwd,
        preexec_fn=_deliverable_signals,
    )


def wait_for_children(proc, count, timeout=240):  # generous: the suite may share 2 cores
    parent = psutil.Process(proc.pid)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        kids = parent.children(recursive=True)
        if len(kids) >= count:
            return kids
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.1)
    raise AssertionError(f"no {count} child processes after {timeout} s")


def gone(processes, timeout=20):
    _, alive = psutil.wait_procs(processes, timeout=timeout)
    return not alive


@pytest.mark.parametrize("sig, status", [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_map_interrupted_ends_its_workers_and_keeps_the_old_map(tmp_path, sig, status):
    old = tmp_path / "design_map.nc"
    old.write_text("previous map")
    # a 145 x 145 map of both trajectories: several seconds of work, still running when the signal comes
    run = start("map", "--step", "0.0125", "--out", str(old), cwd=tmp_path)
    try:
        workers = wait_for_children(run, 1)
        time.sleep(0.5)  # the pool is computing
        run.send_signal(sig)
        out, err = run.communicate(timeout=60)
    finally:
        run.kill()
    assert run.returncode == status, err
    assert "Traceback" not in err and err.strip().splitlines()[-1] in (
        "rr4rr: terminated",
        "rr4rr: interrupted",
    )
    assert gone(workers), "pool workers outlived the command"
    assert old.read_text() == "previous map"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["design_map.nc"]  # no temporary left


def test_reproduce_terminated_leaves_previous_outputs_intact(tmp_path):
    out = tmp_path / "results"
    out.mkdir()
    (out / "results.json").write_text("[]")
    files = {"results.json": file_record(out / "results.json")}
    (out / MANIFEST).write_text(
        json.dumps({"written_by": "rr4rr_pin", "format": MANIFEST_FORMAT, "files": files})
    )
    run = start("reproduce", "--out", str(out), "--quiet")
    try:
        kids = wait_for_children(run, 1)  # the first map study starts its pool
        run.send_signal(signal.SIGTERM)
        _, err = run.communicate(timeout=60)
    finally:
        run.kill()
    assert run.returncode == 143 and "Traceback" not in err, err
    assert gone(kids)
    assert (out / "results.json").read_text() == "[]"
    assert not [p for p in tmp_path.rglob("*") if p.name.startswith(TEMP_PREFIX)]


def listening(pids):
    found = []
    for conn in psutil.net_connections(kind="inet"):
        if conn.status == psutil.CONN_LISTEN and conn.pid in pids:
            found.append(conn.laddr.ip)
    return found


def test_viewer_listens_on_loopback_only_and_stops_its_server():
    run = start("view", "--seconds", "60")
    try:
        line = ""
        deadline = time.monotonic() + 90
        while time.monotonic() < deadline and "meshcat viewer:" not in line:
            line = run.stdout.readline()
        assert "http://127.0.0.1:" in line, line
        server = psutil.Process(run.pid).children(recursive=True)
        addresses = listening({p.pid for p in server} | {run.pid})
        assert len(addresses) >= 2  # the web page and the ZMQ socket
        assert set(addresses) <= {"127.0.0.1", "::1"}, addresses
        run.send_signal(signal.SIGTERM)
        _, err = run.communicate(timeout=30)
    finally:
        run.kill()
    assert run.returncode == 143 and "Traceback" not in err, err
    assert gone(server), "the meshcat server outlived the viewer"


def test_the_viewer_cannot_be_opened_to_the_network(monkeypatch, capsys):
    # not started for real: the server's command line is read instead
    from rr4rr_pin.app import meshcat_server
    from rr4rr_pin.app.cli import main

    started = []

    def fake_popen(command, **kwargs):
        started.append(command)
        raise OSError("not started in tests")

    monkeypatch.setattr(meshcat_server.subprocess, "Popen", fake_popen)
    assert main(["view", "--seconds", "1"]) == 2
    assert started == [[sys.executable, "-u", "-m", "rr4rr_pin.app.meshcat_server"]]  # no address to give
    with pytest.raises(SystemExit) as refused:  # the option does not exist
        main(["view", "--seconds", "1", "--listen-all"])
    assert refused.value.code == 2
    assert "unrecognized arguments: --listen-all" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        meshcat_server.main(["--web-host", "0.0.0.0"])


def test_static_html_starts_no_server(tmp_path):
    run = start("view", "--html", str(tmp_path / "robot.html"))
    seen = set()
    while run.poll() is None:
        try:
            for kid in psutil.Process(run.pid).children(recursive=True):
                seen.add(kid.pid)
        except psutil.NoSuchProcess:
            break
        time.sleep(0.05)
    out, err = run.communicate()
    assert run.returncode == 0, err
    assert not seen and "http" not in out
    assert (tmp_path / "robot.html").stat().st_size > 100_000


def test_closed_pipe_ends_quietly():
    read, write = os.pipe()
    os.close(read)  # the reader is gone before anything is printed (``| head`` that exited)
    run = subprocess.run(
        [sys.executable, "-m", "rr4rr_pin.app.cli", "tune", "--tn", "1.0", "--json"],
        stdout=write,
        stderr=subprocess.PIPE,
        text=True,
        timeout=120,
    )
    os.close(write)
    assert run.stderr == "" and run.returncode == 141


# --- every moment of a run: start-up, compiled kernels, the pool starting (issue 22, cause E) -------------

#: How rr4rr is started: the console script next to this interpreter, as a user runs it, and the module.
ENTRIES = {
    "console": [str(Path(sys.executable).with_name("rr4rr"))],
    "module": [sys.executable, "-m", "rr4rr_pin.app.cli"],
}
ENDS = {signal.SIGINT: (130, "rr4rr: interrupted"), signal.SIGTERM: (143, "rr4rr: terminated")}
SIGNALS = pytest.mark.parametrize("sig", list(ENDS), ids=lambda s: s.name)


def assert_handled():
    """In a command run in-process: its handlers are in place (a signal raised now cannot end pytest)."""
    assert signals._CATCHING and all(callable(signal.getsignal(s)) for s in ENDS)


def launch(entry, *args, cwd=None, env=None):
    """rr4rr in a process group of its own (a shell's job), so that every process it starts is found."""
    return subprocess.Popen(
        [*ENTRIES[entry], *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=cwd,
        env=env,
        preexec_fn=_deliverable_signals,
        start_new_session=True,
    )


def group(pgid):
    """The live processes of process group ``pgid`` (a zombie has ended), read from /proc."""
    pids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()  # after the command's name: state, ppid, pgrp
        except (OSError, IndexError):  # ended meanwhile
            continue
        if int(fields[2]) == pgid and fields[0] not in "ZX":
            pids.append(int(stat.parent.name))
    return pids


def group_ended(pgid, timeout=20):
    deadline = time.monotonic() + timeout
    while group(pgid):
        if time.monotonic() > deadline:
            return False
        time.sleep(0.05)
    return True


def end(run):
    """After a test: nothing of the group left, whatever happened."""
    if group(run.pid):
        try:
            os.killpg(run.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    run.communicate()


def catches_sigterm(pid):
    """Whether process ``pid`` has a handler for SIGTERM (the caught-signals mask of /proc/PID/status)."""
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False
    mask = next(int(line.split()[1], 16) for line in status.splitlines() if line.startswith("SigCgt:"))
    return bool(mask >> (signal.SIGTERM - 1) & 1)


def wait_for_handlers(run, timeout=60):
    """Until rr4rr's first handler is set, or it has ended.

    Before the first line of rr4rr runs (the interpreter's own start-up and ``site``), the signals' default
    actions apply, which no module can change (the shell reports 130 or 143 there too, and for SIGINT the
    interpreter prints its own traceback). The console script sets its handlers ~30 ms after the exec, before
    it imports rr4rr_pin; ``python -m rr4rr_pin.app.cli`` when ``main`` starts, after the package's import.
    """
    deadline = time.monotonic() + timeout
    while not catches_sigterm(run.pid) and run.poll() is None:
        assert time.monotonic() < deadline, "rr4rr set no SIGTERM handler"
        time.sleep(0.002)


def assert_ended_by(run, err, sig, when=""):
    status, line = ENDS[sig]
    assert (run.returncode, err.splitlines()) == (status, [line]), f"{when}{err}"


MOMENTS = (0.02, 0.05, 0.1, 0.2, 0.4)  # [s] after Popen: the interpreter, the imports, the parser's build


@SIGNALS
@pytest.mark.parametrize("entry", list(ENTRIES))
@pytest.mark.parametrize("argv", [["simulate"], ["map", "--out", "m.nc"]], ids=["simulate", "map"])
def test_a_signal_during_start_up_ends_with_one_line_and_no_process(tmp_path, argv, entry, sig):
    whole = None  # what the command prints when nothing stops it
    for moment in MOMENTS:
        run = launch(entry, *argv, cwd=tmp_path)
        try:
            time.sleep(moment)
            wait_for_handlers(run)
            finished = run.poll() is not None  # only then may it have ended its own way
            run.send_signal(sig)
            out, err = run.communicate(timeout=120)
        finally:
            end(run)
        if not finished and run.returncode == 0 and argv == ["simulate"]:
            # a quick command may have ended before the signal came (in the interpreter's exit, where
            # it is ignored): then it printed all of its output, as a run that nothing stops
            if whole is None:
                whole = subprocess.run([*ENTRIES[entry], *argv], capture_output=True, text=True, cwd=tmp_path)
            finished = (out, err) == (whole.stdout, "")
        if finished:
            assert run.returncode in (0, 2) and "Traceback" not in err, (moment, err)
        else:
            assert_ended_by(run, err, sig, f"{moment} s after the start: ")
        assert group_ended(run.pid), f"a process of rr4rr outlived it ({moment} s)"
        assert not list(tmp_path.iterdir())  # no map, no temporary file


def signal_on_import(entry, module, sig, words=("simulate",), cwd=None):
    """``rr4rr simulate`` (or ``words``) started from ``entry``, sent ``sig`` by itself when ``module`` is imported."""
    code = f"""
import os, sys

class SignalOnImport:
    def find_spec(self, name, path=None, target=None):
        if name == {module!r}:
            os.kill(os.getpid(), {int(sig)})
        return None

sys.meta_path.insert(0, SignalOnImport())
sys.argv = ["rr4rr", *{list(words)!r}]
from {entry} import main
sys.exit(main())
"""
    return subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=120,
        preexec_fn=_deliverable_signals,
        cwd=cwd,
    )


#: A command that loads numba while it runs: a small map (one task of ``simulate`` samples in numpy).
SMALL_MAP = ("map", "--serial", "--min", "0.8", "--max", "0.9", "--trajectory", "S", "--stop-ratio", "0")


@SIGNALS
@pytest.mark.parametrize(
    "entry, module",
    [
        ("rr4rr_cli", "rr4rr_pin"),  # the package, before rr4rr_pin.app.cli.main runs: the entry's handlers
        ("rr4rr_cli", "rr4rr_pin.app.commands.simulate"),  # building the parser, in main
        ("rr4rr_pin.app.cli", "rr4rr_pin.app.commands.simulate"),  # the same from python -m rr4rr_pin.app.cli
        ("rr4rr_cli", "numba"),  # the run: the compiled kernels load
    ],
)
def test_a_signal_while_a_module_is_imported_ends_with_one_line(tmp_path, entry, module, sig):
    words = SMALL_MAP if module == "numba" else ("simulate",)
    run = signal_on_import(entry, module, sig, words, cwd=tmp_path)
    assert_ended_by(run, run.stderr, sig)
    assert not list(tmp_path.iterdir())  # no map, no temporary file


@SIGNALS
def test_a_signal_in_the_compiled_kernels_ends_with_one_line(tmp_path, sig):
    # a serial map runs its cells through the numba kernels in this process for minutes
    run = launch("console", "map", "--serial", "--step", "0.0125", "--out", "m.nc", cwd=tmp_path)
    try:
        deadline = time.monotonic() + 240
        while "llvmlite" not in Path(f"/proc/{run.pid}/maps").read_text():  # numba is loaded
            assert run.poll() is None and time.monotonic() < deadline, run.communicate()
            time.sleep(0.02)
        time.sleep(1.0)  # compiled or loaded from the cache, and computing
        run.send_signal(sig)
        _, err = run.communicate(timeout=60)
    finally:
        end(run)
    assert_ended_by(run, err, sig)
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize(
    "sig, to_group",
    [(signal.SIGTERM, False), (signal.SIGINT, False), (signal.SIGINT, True)],
    ids=["SIGTERM", "SIGINT", "Ctrl-C to the group"],  # a terminal's Ctrl-C reaches the workers too
)
def test_a_signal_as_the_pool_starts_leaves_no_process(tmp_path, sig, to_group):
    # the moment a worker forks: a handler's exception in a hook of os.fork is swallowed by Python, and a
    # worker not yet initialized had the command's handlers (its traceback on SIGTERM)
    env = os.environ | {"RR4RR_WORKERS": "2"}
    run = launch("console", "map", "--step", "0.0125", "--out", "m.nc", cwd=tmp_path, env=env)
    try:
        deadline = time.monotonic() + 240
        while len(group(run.pid)) < 2:  # the first worker is forked: the pool is starting
            assert run.poll() is None and time.monotonic() < deadline, run.communicate()
            time.sleep(0.005)
        if to_group:
            os.killpg(run.pid, sig)
        else:
            run.send_signal(sig)
        _, err = run.communicate(timeout=60)
    finally:
        end(run)
    assert_ended_by(run, err, sig)
    assert group_ended(run.pid), "a pool worker outlived the command"
    assert not list(tmp_path.iterdir())


FORKS_THEN_SIGNALLED = """
import os, signal, sys, time
from rr4rr_pin.app import cli
from rr4rr_pin.app.commands import tune

def run(args):
    if os.fork() == 0:  # a child no pool registered: a worker forked as the interrupt came
        print("child:", signal.getsignal(signal.SIGINT).name, signal.getsignal(signal.SIGTERM).name, flush=True)
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1), os.dup2(null, 2)  # the test reads the command's output to its end
        time.sleep(600)
        os._exit(0)
    time.sleep(0.5)
    signal.raise_signal({sig})
    time.sleep(600)

tune.run = run
sys.argv = ["rr4rr", "tune", "--tn", "1.0"]
sys.exit(cli.main())
"""


@SIGNALS
def test_a_child_forked_during_a_command_has_a_workers_signals_and_ends_with_it(sig):
    run = subprocess.Popen(
        [sys.executable, "-c", FORKS_THEN_SIGNALLED.format(sig=int(sig))],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=_deliverable_signals,
        start_new_session=True,
    )
    try:
        out, err = run.communicate(timeout=60)
    finally:
        end(run)
    assert_ended_by(run, err, sig)
    assert out == "child: SIG_IGN SIG_DFL\n"  # Ctrl-C is the command's, SIGTERM ends it
    assert group_ended(run.pid), "the child outlived the command"


def _system_error(cause):
    """What CPython raises when compiled code returns while a signal handler's exception is set."""
    try:
        raise cause
    except BaseException as err:
        try:
            raise SystemError(
                "CPUDispatcher(<function torques>) returned a result with an exception set"
            ) from err
        except SystemError as wrapped:
            return wrapped


def test_interruption_looks_behind_a_system_error():
    assert signals.interruption(KeyboardInterrupt()) == ("interrupted", 130)
    assert signals.interruption(signals.Terminated()) == ("terminated", 143)
    assert signals.interruption(_system_error(KeyboardInterrupt())) == ("interrupted", 130)
    assert signals.interruption(_system_error(signals.Terminated())) == ("terminated", 143)
    only_context = SystemError("error return without exception set")
    only_context.__context__ = signals.Terminated()
    assert signals.interruption(only_context) == ("terminated", 143)
    assert signals.interruption(_system_error(_system_error(KeyboardInterrupt()))) == ("interrupted", 130)
    # a real SystemError, or an ordinary error, is no interrupt
    assert signals.interruption(SystemError("bad argument to internal function")) is None
    assert signals.interruption(_system_error(ValueError("x"))) is None
    behind_an_error = ValueError("x")
    behind_an_error.__cause__ = KeyboardInterrupt()
    assert signals.interruption(behind_an_error) is None
    init = ImportError("initialization failed")  # an extension module's init, interrupted (scipy's HiGHS)
    init.__cause__ = signals.Terminated()
    assert signals.interruption(init) == ("terminated", 143)
    assert signals.interruption(ImportError("No module named 'pinocchio'")) is None
    looped = SystemError("a")
    looped.__context__ = SystemError("b")
    looped.__context__.__context__ = looped
    assert signals.interruption(looped) is None


@pytest.mark.parametrize(
    "cause, status, line", [(KeyboardInterrupt, 130, "interrupted"), (signals.Terminated, 143, "terminated")]
)
def test_a_system_error_from_a_kernel_is_an_interrupt(monkeypatch, capsys, cause, status, line):
    from rr4rr_pin.app.commands import tune

    def interrupted_in_a_kernel(args):
        raise _system_error(cause())

    monkeypatch.setattr(tune, "run", interrupted_in_a_kernel)
    assert cli.main(["tune", "--tn", "1.0"]) == status  # in-process: the status is returned
    assert capsys.readouterr().err == f"rr4rr: {line}\n"


@SIGNALS
def test_an_interrupted_extension_import_is_an_interrupt(monkeypatch, capsys, sig):
    """A signal while an extension module initializes surfaces as ImportError: still one line and 130/143."""
    from rr4rr_pin.app.commands import tune

    cause = KeyboardInterrupt if sig == signal.SIGINT else signals.Terminated

    def interrupted_in_an_import(args):
        try:
            raise cause
        except BaseException as err:
            raise ImportError("initialization failed") from err

    monkeypatch.setattr(tune, "run", interrupted_in_an_import)
    status, line = ENDS[sig]
    assert cli.main(["tune", "--tn", "1.0"]) == status
    assert capsys.readouterr().err == f"{line}\n"


def test_a_plain_system_error_is_not_swallowed(monkeypatch):
    from rr4rr_pin.app.commands import tune

    def broken(args):
        raise SystemError("bad argument to internal function")

    monkeypatch.setattr(tune, "run", broken)
    with pytest.raises(SystemError, match="bad argument"):
        cli.main(["tune", "--tn", "1.0"])


@SIGNALS
def test_the_handlers_are_set_before_the_parser_is_built_and_given_back(monkeypatch, capsys, sig):
    before = {s: signal.getsignal(s) for s in ENDS}
    command = cli.command

    def signalled(name):  # importing a command's module (numpy, Pinocchio, ...) when the signal comes
        assert_handled()  # else SIGTERM ends pytest
        signal.raise_signal(sig)
        return command(name)

    monkeypatch.setattr(cli, "command", signalled)
    assert cli.main(["tune", "--tn", "1.0"]) == ENDS[sig][0]
    assert capsys.readouterr().err == ENDS[sig][1] + "\n"
    assert {s: signal.getsignal(s) for s in ENDS} == before


def test_an_ignored_interrupt_stays_ignored(monkeypatch):
    from rr4rr_pin.app.commands import tune

    seen = []
    monkeypatch.setattr(tune, "run", lambda args: seen.append(signal.getsignal(signal.SIGINT)) or 0)
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)  # ``rr4rr map &`` in a script
    try:
        assert cli.main(["tune", "--tn", "1.0"]) == 0
        assert seen == [signal.SIG_IGN] and signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, previous)


@SIGNALS
def test_an_interrupt_python_swallows_is_raised_again(monkeypatch, capsys, sig):
    """A handler's exception in a ``__del__`` (or a hook of ``os.fork``) is "ignored" by Python: not lost."""
    from rr4rr_pin.app.commands import tune

    class SignalledWhileCollected:
        def __del__(self):
            signal.raise_signal(sig)  # the handler raises here, where Python cannot propagate it

    def run(args):
        assert_handled()  # else SIGTERM ends pytest
        SignalledWhileCollected()
        time.sleep(30)  # raised again here, 10 ms later
        return 0

    monkeypatch.setattr(tune, "run", run)
    started = time.monotonic()
    assert cli.main(["tune", "--tn", "1.0"]) == ENDS[sig][0]
    assert time.monotonic() - started < 20
    assert capsys.readouterr().err == ENDS[sig][1] + "\n"  # and no "Exception ignored in"
    assert signal.getsignal(signal.SIGALRM) is signal.SIG_DFL


@SIGNALS
def test_a_second_signal_does_not_cut_the_cleanups_short(monkeypatch, capsys, sig):
    from rr4rr_pin.app.commands import tune

    cleaned = []

    def run(args):
        assert_handled()  # else SIGTERM ends pytest
        try:
            signal.raise_signal(sig)
        finally:  # a pool's workers being ended, a temporary file removed: the user presses Ctrl-C again
            signal.raise_signal(signal.SIGINT)
            signal.raise_signal(signal.SIGTERM)
            cleaned.append(True)
        return 0

    monkeypatch.setattr(tune, "run", run)
    assert cli.main(["tune", "--tn", "1.0"]) == ENDS[sig][0]
    assert cleaned == [True]
    assert capsys.readouterr().err == ENDS[sig][1] + "\n"


@SIGNALS
def test_an_interrupt_a_bare_except_swallows_is_raised_again(monkeypatch, capsys, sig):
    """Cython's memoryview set-up (``try: ... except: pass``, numpy.random at import) swallows any exception.

    A SIGTERM that lands there was lost (the map ran on and exited 0, about 1 run in 100 at
    0.6-0.9 s); it is raised again until the command ends.
    """
    from rr4rr_pin.app.commands import tune

    def run(args):
        assert_handled()  # else SIGTERM ends pytest
        try:
            signal.raise_signal(sig)
        except:  # noqa: E722 - what the swallowing code does
            pass
        time.sleep(30)  # raised again here, 10 ms later
        return 0

    monkeypatch.setattr(tune, "run", run)
    started = time.monotonic()
    assert cli.main(["tune", "--tn", "1.0"]) == ENDS[sig][0]
    assert time.monotonic() - started < 20
    assert capsys.readouterr().err == ENDS[sig][1] + "\n"
    assert signal.getsignal(signal.SIGALRM) is signal.SIG_DFL
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)  # no repetition left behind


def test_the_repetition_leaves_a_long_cleanup_alone(monkeypatch, capsys):
    """While an interrupt is being handled (a pool joined, files removed), it is not raised again."""
    from rr4rr_pin.app.commands import tune

    steps = []

    def run(args):
        try:
            signal.raise_signal(signal.SIGINT)
        finally:
            for _ in range(20):  # 0.2 s: twenty repetitions would fall here
                time.sleep(0.01)
                steps.append(1)
        return 0

    monkeypatch.setattr(tune, "run", run)
    assert cli.main(["tune", "--tn", "1.0"]) == 130
    assert len(steps) == 20 and capsys.readouterr().err == "rr4rr: interrupted\n"


@pytest.mark.parametrize("wrapper", [w.__name__ for w in signals.WRAPPERS])
def test_main_ends_every_wrapper_of_an_interrupt_with_one_line(monkeypatch, capsys, wrapper):
    from rr4rr_pin.app.commands import tune

    kind = next(w for w in signals.WRAPPERS if w.__name__ == wrapper)

    def wrapped(args):
        try:
            raise signals.Terminated
        except BaseException as err:
            raise kind("wrapped by compiled code") from err

    monkeypatch.setattr(tune, "run", wrapped)
    assert cli.main(["tune", "--tn", "1.0"]) == 143
    assert capsys.readouterr().err == "rr4rr: terminated\n"


@SIGNALS
def test_a_signal_once_the_command_has_ended_leaves_its_status(tmp_path, sig):
    # the interpreter's exit (atexit, then finalization, where Python resets the handlers): the command
    # has printed and ended; a signal there must neither kill it (status -15) nor turn 0 into 130 or 143
    code = f"""
import atexit, os, sys
atexit.register(lambda: os.kill(os.getpid(), {int(sig)}))
sys.argv = ["rr4rr", "tune", "--tn", "1"]
from rr4rr_cli import main
sys.exit(main())
"""
    run = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
        preexec_fn=_deliverable_signals,
    )
    assert (run.returncode, run.stderr) == (0, ""), run.stderr
    assert "k_ts" in run.stdout or "TS" in run.stdout, run.stdout


def test_a_signal_in_a_child_forked_before_its_handlers_were_reset_is_a_worker_s():
    """The race of a fork: the command's handler runs in the child (before ``_forked``) as a worker's."""
    code = """
import os, signal, sys
from rr4rr_pin.app import signals
catching = signals.Signals()
catching.pid = -1  # as in a child forked a moment ago
handler = signal.getsignal(signal.SIGINT)
handler(signal.SIGINT, None)  # left to the command: nothing happens, nothing is raised
print("SIGINT ignored", flush=True)
signal.getsignal(signal.SIGTERM)(signal.SIGTERM, None)  # the child ends at once, no traceback
print("not reached")
"""
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert run.returncode == signals.EXIT_SIGTERM and run.stdout == "SIGINT ignored\n" and run.stderr == ""
