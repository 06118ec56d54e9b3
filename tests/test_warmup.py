"""The first run's warm-up (rr4rr_pin.warmup): two halves cover every kernel; a run stays the same."""

import multiprocessing
import subprocess
import sys

import pytest

from rr4rr_pin import warmup, workers

COLD = "from rr4rr_pin.warmup import cold; print(cold())"


def _python(code, cache):
    env = {"NUMBA_CACHE_DIR": str(cache), "PATH": "/usr/bin:/bin"}
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300)


def test_the_two_halves_compile_every_kernel_a_first_run_checks(tmp_path):
    """An empty cache is cold; after warm(0) and warm(1) (in one process, no barrier) it is warm."""
    assert _python(COLD, tmp_path).stdout.strip() == "True"
    run = _python("from rr4rr_pin.warmup import warm; warm(0); warm(1)", tmp_path)
    assert run.returncode == 0, run.stderr
    assert _python(COLD, tmp_path).stdout.strip() == "False"


def test_a_failing_warm_up_still_meets_the_other_at_the_barrier(monkeypatch):
    def broken():
        raise RuntimeError("no compiler here")

    monkeypatch.setattr(warmup, "WARMUPS", (broken,))
    monkeypatch.setattr(workers, "_BARRIER", multiprocessing.Barrier(1))
    warmup.warm(0)  # returns: the error is the warm-up's only, the barrier is passed
    monkeypatch.setattr(workers, "_BARRIER", None)
    warmup.warm(0)


def test_without_numba_nothing_is_cold(monkeypatch):
    monkeypatch.setenv("RR4RR_NUMBA", "0")
    assert warmup.cold() is False


@pytest.mark.parametrize("jobs", [2])
def test_a_first_run_computes_what_a_warm_one_does(monkeypatch, jobs):
    """The warm-up tasks go first on the pool; the studies' results are those of the serial run."""
    from rr4rr_pin import Robot
    from rr4rr_pin.paper import report
    from rr4rr_pin.paper.studies import payload_study, validation_study

    studies = [("Closed form", validation_study), ("Payload", payload_study)]
    monkeypatch.setattr(report, "cold", lambda: True)
    pooled = report.run_rendered(Robot(), studies, progress=False, jobs=jobs)
    serial = report.run_rendered(Robot(), studies, progress=False, jobs=1)
    for (_, a, _), (_, b, _) in zip(pooled, serial, strict=True):
        assert [e.to_dict() for e in a.entries] == [e.to_dict() for e in b.entries]
        assert a.validation == b.validation and a.figures.keys() == b.figures.keys()
