"""The first run after an install: the shared kernels compiled once, half by each of two workers.

``rr4rr reproduce`` runs its studies on a pool of processes (:mod:`rr4rr_pin.workers`). Every study
samples tasks and computes their torques through the compiled kernels (:mod:`rr4rr_pin.jit`); on a
new install numba's cache is empty, and each worker would compile the same kernels side by side
(about 3.3 s for the sampler's, 2.4 s for the dynamics' on this 2-core machine). When
:func:`cold`, the pool's first two tasks are :func:`warm` ``(0)`` and ``(1)``: one worker compiles
the sampler's kernels while the other compiles the dynamics' kernels, they meet at a barrier, and
each then loads the other's from the cache. The studies that follow compute exactly what they
would have (the kernels are the same functions, compiled for the same argument types by running
the same code on a small task); a warm cache skips all of this.
"""

from __future__ import annotations

import threading
from collections.abc import Callable

#: The private kernel modules whose cache decides whether a run is a first one, and their kernels.
KERNEL_MODULES = (
    "rr4rr_pin.tasks._compiled_sampling",
    "rr4rr_pin.robot._compiled",
    "rr4rr_pin.tasks._compiled",
)
#: How long a warm-up waits for the other one [s] before it goes on alone.
BARRIER_TIMEOUT = 120.0


def _cached(dispatcher: object) -> bool:
    """Whether numba's cache holds compiled code of ``dispatcher`` for its current source."""
    try:
        index = dispatcher._cache._cache_file._load_index()  # type: ignore[attr-defined]
    except Exception:  # noqa: BLE001 - a numba without these internals: take the cache as warm
        return True
    return bool(index)


def cold() -> bool:
    """Whether a kernel of :data:`KERNEL_MODULES` has no compiled code in numba's cache (a first run).

    ``False`` without numba, with ``RR4RR_NUMBA=0``, or when the cache cannot be read: nothing to
    warm then.
    """
    import importlib

    from .jit import enabled

    if not enabled():
        return False
    try:
        modules = [importlib.import_module(name) for name in KERNEL_MODULES]
    except ImportError:
        return False
    return not all(_cached(k) for m in modules for k in m.KERNELS.values())


def _sampler() -> None:
    """Compile the sampler's kernels: sample a task of S with stops through them."""
    from .jit import preferred
    from .robot.params import RobotParams
    from .tasks.spec import TaskSpec

    with preferred(True):
        TaskSpec("S", 1.0, 0.2).sample(RobotParams(), 0.01)


def _dynamics() -> None:
    """Compile the dynamics' kernels: the closed form and the crank indexes of TS, LS and EB."""
    from .jit import preferred
    from .robot.closed_form import torques
    from .robot.params import RobotParams
    from .tasks.dynamics import BaseDynamics
    from .tasks.spec import TaskSpec

    p = RobotParams()
    tr = TaskSpec("S", 1.0, 0.2).sample(p, 0.01, use_numba=False)
    with preferred(True):
        base = BaseDynamics(
            p, tr.t, torques(p, tr.theta, tr.theta_d, tr.theta_dd), tr.theta_d, tr.theta[:, 2]
        )
        for label in ("TS", "LS"):
            base.indexes(label, [0.8, 1.0])
            base.indexes(label, [0.9])
        base.indexes("EB", [1.0])


#: The two halves of the shared kernels, one per worker.
WARMUPS: tuple[Callable[[], None], ...] = (_sampler, _dynamics)


def warm(part: int) -> None:
    """In a pool worker: compile half ``part`` of the kernels, then wait for the other half.

    A warm-up that fails (numba missing, a platform it cannot compile for) only costs its time:
    the studies compile or fall back as they would have. The barrier is the pool's
    (:func:`rr4rr_pin.workers.process_pool`); without one, this returns after compiling.
    """
    from .workers import pool_barrier

    try:
        WARMUPS[part]()
    except Exception:  # noqa: BLE001, S110 - a warm-up never fails a run
        pass
    finally:
        barrier = pool_barrier()
        if barrier is not None:
            try:
                barrier.wait(BARRIER_TIMEOUT)
            except threading.BrokenBarrierError:
                pass
