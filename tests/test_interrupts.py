"""Signals and servers: SIGINT/SIGTERM end workers and servers cleanly; the viewer listens on loopback only."""

import os
import signal
import subprocess
import sys
import time

import psutil
import pytest

from rr4rr_pin.files import MANIFEST, TEMP_PREFIX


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
    (out / MANIFEST).write_text('{"written_by": "rr4rr_pin", "files": ["results.json"]}')
    (out / "results.json").write_text("[]")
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


def test_listen_all_is_deliberate_and_warned(monkeypatch, capsys):
    # not started for real: a test must not open a port to the network of a shared machine
    from rr4rr_pin.app import meshcat_server
    from rr4rr_pin.app.cli import main

    hosts = []

    def fake_start(web_host="127.0.0.1"):
        hosts.append(web_host)
        raise OSError("not started in tests")

    monkeypatch.setattr(meshcat_server, "start", fake_start)
    assert main(["view", "--seconds", "1"]) == 2
    assert main(["view", "--seconds", "1", "--listen-all"]) == 2
    assert hosts == ["127.0.0.1", "0.0.0.0"]
    err = capsys.readouterr().err
    assert err.count("--listen-all serves the viewer to the whole network") == 1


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
