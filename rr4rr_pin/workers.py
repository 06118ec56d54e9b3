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
from collections.abc import Callable, Sequence
from concurrent.futures import Executor, Future, ProcessPoolExecutor, as_completed
from typing import Any, Literal, TypeVar

from threadpoolctl import threadpool_limits

from .errors import ParameterError

T = TypeVar("T")
#: Where :func:`dispatch` runs its calls: here, on a pool of its own, or on any executor.
ExecutorLike = Executor | Literal["serial", "process"]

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


def dispatch(
    fn: Callable[..., T],
    calls: Sequence[tuple[Any, ...]],
    executor: ExecutorLike = "serial",
    first_here: bool = False,
    progress: bool | None = False,
    desc: str = "rr4rr",
    unit: str = "task",
) -> list[T]:
    """``[fn(*args) for args in calls]``, in the order of ``calls``, on ``executor``: the one dispatch.

    The design maps' cells, the designer's scenarios and the Pareto fronts all go through here, so
    a serial run, a process pool and a cluster give the same list (``fn`` is deterministic: the same
    bits, ``tests/test_workers.py``) and stop alike:

    * ``"serial"``: here, one call after another;
    * ``"process"``: a pool of :func:`worker_count` processes of its own (one worker: here). On an
      error, Ctrl-C or SIGTERM its workers are ended at once (:func:`stop_pool`), not after their
      calls; with ``first_here`` the first call runs here before the workers fork, so they start
      with its modules and compiled kernels loaded;
    * any ``concurrent.futures.Executor`` (a ``ProcessPoolExecutor``, a ``ThreadPoolExecutor``, a
      ``dask.distributed`` client's ``get_executor()``): its workers, which belong to its owner;
      on an error the calls not yet started are cancelled.

    Args:
        fn: a function of the arguments of one call (picklable for a process pool or a cluster).
        calls: the arguments of each call.
        executor: where to run them.
        first_here: with a pool of its own, run ``calls[0]`` in this process first.
        progress: a progress bar (``None``: only on a terminal).
        desc: the bar's label.
        unit: what one call is, for the bar.

    Raises:
        ParameterError: an ``executor`` that is none of these.
        Exception: the first error of a call (the remaining calls cancelled).
    """
    from tqdm.auto import tqdm  # the bar, on first use

    if not (executor in ("serial", "process") or isinstance(executor, Executor)):
        raise ParameterError(
            f"executor must be 'process', 'serial' or a concurrent.futures.Executor, got {executor!r}"
        )
    own = executor == "process" and worker_count() > 1 and len(calls) > 1
    hide = None if progress is None else not progress
    results: dict[int, T] = {}
    if not own and not isinstance(executor, Executor):
        with tqdm(total=len(calls), desc=desc, unit=unit, disable=hide) as bar:
            for i, args in enumerate(calls):
                results[i] = fn(*args)
                bar.update()
        return [results[i] for i in range(len(calls))]
    start = 0
    if own and first_here:
        results[0] = fn(*calls[0])
        start = 1
    pool: Executor = process_pool() if own else executor  # type: ignore[assignment]
    futures: dict[Future[T], int] = {}
    bar = None
    try:
        futures = {pool.submit(fn, *calls[i]): i for i in range(start, len(calls))}
        # the bar after the submits: the workers fork before its monitor thread starts
        bar = tqdm(total=len(calls), initial=start, desc=desc, unit=unit, disable=hide)
        for future in as_completed(futures):
            results[futures[future]] = future.result()
            bar.update()
    except BaseException:  # an error, Ctrl-C or SIGTERM: nothing more is started
        if own and isinstance(pool, ProcessPoolExecutor):
            stop_pool(pool)
            own = False
        for future in futures:
            future.cancel()
        raise
    finally:
        if bar is not None:
            bar.close()
        if own:
            pool.shutdown(cancel_futures=True)
    return [results[i] for i in range(len(calls))]
