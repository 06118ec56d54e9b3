"""The process pools rr4rr starts: how many workers, how they start, how they stop.

One owner of the worker count: :func:`worker_count` reads the environment
variable ``RR4RR_WORKERS`` (a positive integer; default: the cores this
process may run on). Every pool the package starts itself (a design map's
cells, the designer's scenarios, the studies of ``rr4rr reproduce``) takes its
size from here, and a worker of such a pool sees ``RR4RR_WORKERS=1``: a study
that runs a map inside a pool worker runs it in that worker, so nested pools
never oversubscribe the cores. A pool of one worker is no pool: callers run
in their own process, the same computation.
"""

from __future__ import annotations

import os
import signal
from concurrent.futures import ProcessPoolExecutor
from typing import Any

from threadpoolctl import threadpool_limits

from .errors import ParameterError

#: The environment variable that caps the processes rr4rr starts.
WORKERS_ENV = "RR4RR_WORKERS"
#: A barrier shared by the workers of this process's pool (:func:`process_pool`), or ``None``.
_BARRIER: Any = None


def worker_count() -> int:
    """The most worker processes a pool of the package starts (``RR4RR_WORKERS``, else the cores).

    Raises:
        ParameterError: ``RR4RR_WORKERS`` that is not an integer >= 1.
    """
    text = os.environ.get(WORKERS_ENV)
    if text is None or text.strip() == "":
        try:
            return max(1, len(os.sched_getaffinity(0)))
        except AttributeError:  # not on Linux
            return os.cpu_count() or 1
    try:
        count = int(text)
    except ValueError:
        count = 0
    if count < 1:
        raise ParameterError(f"{WORKERS_ENV} must be an integer >= 1, got {text!r}")
    return count


def single_threaded_blas() -> None:
    """Limit BLAS to one thread in this process (a pool worker's initializer).

    The products of a map cell are thin ((N, 4) by (4, k)); threaded by
    OpenBLAS while other processes hold the cores they run up to 60x slower;
    on one thread these are never slower.
    """
    threadpool_limits(1, user_api="blas")


def worker_init(barrier: Any = None) -> None:
    """In a pool worker: Ctrl-C to the parent, SIGTERM ends it, BLAS on one thread, no nested pool.

    A forked worker inherits the parent's handlers (the CLI turns SIGTERM into an
    exception); restoring the default makes a terminated worker end without a traceback.
    ``barrier``: the pool's barrier (:func:`pool_barrier`), handed over as the worker starts (the
    only way a process shares one).
    """
    global _BARRIER
    _BARRIER = barrier
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    os.environ[WORKERS_ENV] = "1"
    single_threaded_blas()


def process_pool(max_workers: int | None = None, barrier: Any = None) -> ProcessPoolExecutor:
    """A pool of ``max_workers`` processes (default :func:`worker_count`), started by :func:`worker_init`.

    ``barrier``: a ``multiprocessing.Barrier`` its workers share (:func:`pool_barrier`), e.g. for the
    first run's warm-up (:mod:`rr4rr_pin.warmup`).
    """
    return ProcessPoolExecutor(
        max_workers=max_workers or worker_count(), initializer=worker_init, initargs=(barrier,)
    )


def pool_barrier() -> Any:
    """The barrier of the pool this worker belongs to (:func:`process_pool`), or ``None``."""
    return _BARRIER


def stop_pool(pool: ProcessPoolExecutor) -> None:
    """Cancel the pending tasks of a process pool and terminate its workers (they may be mid-task)."""
    terminate = getattr(pool, "terminate_workers", None)  # Python >= 3.14
    if terminate is not None:
        terminate()
        return
    processes = list(getattr(pool, "_processes", None) or {})
    workers = [pool._processes[pid] for pid in processes] if processes else []  # type: ignore[attr-defined]
    pool.shutdown(wait=False, cancel_futures=True)
    for worker in workers:
        worker.terminate()
    for worker in workers:
        worker.join(timeout=5)
        if worker.is_alive():  # pragma: no cover - a worker that ignores SIGTERM
            worker.kill()
            worker.join(timeout=5)
