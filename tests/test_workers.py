"""The process pools of the package: one worker count, no nested pools, one worker is no pool."""

import importlib
import os
import subprocess
import sys

import pytest

from rr4rr_pin import ParameterError, RobotParams, workers
from rr4rr_pin.workers import WORKERS_ENV, process_pool, worker_count

sweep_module = importlib.import_module("rr4rr_pin.maps.sweep")  # the module, not the function


def _env():
    return os.environ.get(WORKERS_ENV)


@pytest.mark.parametrize("text, count", [("1", 1), ("3", 3), (" 2 ", 2)])
def test_the_count_comes_from_the_environment(monkeypatch, text, count):
    monkeypatch.setenv(WORKERS_ENV, text)
    assert worker_count() == count


def test_without_the_variable_the_count_is_the_cores(monkeypatch):
    monkeypatch.delenv(WORKERS_ENV, raising=False)
    assert worker_count() == len(os.sched_getaffinity(0))


@pytest.mark.parametrize("text", ["0", "-2", "two", "1.5"])
def test_a_bad_count_names_the_variable(monkeypatch, text):
    monkeypatch.setenv(WORKERS_ENV, text)
    with pytest.raises(ParameterError, match=f"{WORKERS_ENV} must be an integer >= 1, got '{text}'"):
        worker_count()


def test_a_worker_starts_no_pool_of_its_own(monkeypatch):
    monkeypatch.setenv(WORKERS_ENV, "2")
    with process_pool(1) as pool:
        assert pool.submit(_env).result() == "1"
    assert os.environ[WORKERS_ENV] == "2"  # the parent's setting is untouched


def test_one_worker_maps_in_this_process(monkeypatch):
    monkeypatch.setenv(WORKERS_ENV, "1")

    def no_pool(*args, **kwargs):
        raise AssertionError("a pool was started")

    monkeypatch.setattr(workers, "process_pool", no_pool)  # the one dispatch starts every pool
    ds = sweep_module.sweep(
        RobotParams(), T_n=[0.6, 0.9], T_vert=[0.7, 1.0], stop_ratios=[0.0], progress=False
    )
    assert ds["value"].notnull().any()


def test_the_command_line_refuses_a_bad_count(tmp_path):
    env = dict(os.environ, **{WORKERS_ENV: "many"})
    run = subprocess.run(
        [sys.executable, "-m", "rr4rr_pin.app.cli", "map", "--out", str(tmp_path / "m.nc"), "--step", "0.9"],
        capture_output=True,
        text=True,
        env=env,
    )
    assert run.returncode == 2, run.stderr
    assert run.stderr.strip() == f"rr4rr: error: {WORKERS_ENV} must be an integer >= 1, got 'many'"
    assert "Traceback" not in run.stderr and not (tmp_path / "m.nc").exists()
    assert workers.WORKERS_ENV == WORKERS_ENV


def _square_and_pid(x, fail=False):
    if fail:
        raise ValueError(f"call {x} failed")
    return x * x, os.getpid()


def test_dispatch_keeps_the_order_on_every_executor(monkeypatch):
    """Serial, its own process pool, a thread pool and a dask cluster: the same list, in call order."""
    from concurrent.futures import ThreadPoolExecutor

    from dask.distributed import Client, LocalCluster

    from rr4rr_pin.workers import dispatch

    calls = [(x,) for x in range(7)]
    expected = [x * x for x in range(7)]
    here = dispatch(_square_and_pid, calls, "serial")
    assert [v for v, _ in here] == expected and {pid for _, pid in here} == {os.getpid()}
    monkeypatch.setenv(WORKERS_ENV, "2")
    pooled = dispatch(_square_and_pid, calls, "process", first_here=True)
    assert [v for v, _ in pooled] == expected
    assert pooled[0][1] == os.getpid() and all(pid != os.getpid() for _, pid in pooled[1:])
    with ThreadPoolExecutor(3) as pool:
        assert [v for v, _ in dispatch(_square_and_pid, calls, pool)] == expected
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            assert [v for v, _ in dispatch(_square_and_pid, calls, client.get_executor())] == expected
    monkeypatch.setenv(WORKERS_ENV, "1")  # one worker is no pool
    assert {pid for _, pid in dispatch(_square_and_pid, calls, "process")} == {os.getpid()}


def test_dispatch_raises_the_first_error_and_ends_its_own_workers(monkeypatch):
    import psutil

    from rr4rr_pin.workers import dispatch

    monkeypatch.setenv(WORKERS_ENV, "2")
    calls = [(x, x == 3) for x in range(6)]
    with pytest.raises(ValueError, match="call 3 failed"):
        dispatch(_square_and_pid, calls, "process")
    assert not [
        p for p in psutil.Process().children(recursive=True) if p.is_running() and p.status() != "zombie"
    ]
    with pytest.raises(ValueError, match="call 3 failed"):
        dispatch(_square_and_pid, calls, "serial")
    with pytest.raises(
        ParameterError, match="executor must be 'process', 'serial' or a concurrent.futures.Executor"
    ):
        dispatch(_square_and_pid, calls, "cluster")
