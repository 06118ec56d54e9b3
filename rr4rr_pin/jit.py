"""Optional compiled kernels (numba): one switch, imported lazily.

The compiled kernels live in private modules that import numba at their top
(``tasks/_compiled.py``, ``tasks/_compiled_sampling.py``, ``robot/_compiled.py``); :func:`kernel` imports them
on first use, so ``import rr4rr_pin`` stays free of numba's start-up cost.
Without numba (or with the environment variable ``RR4RR_NUMBA=0``) every
caller runs its numpy path, the same computation (tested equal to 1e-12).
"""

from __future__ import annotations

import importlib
import os
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from typing import Any

_LOADED: dict[str, dict[str, Callable[..., Any]] | None] = {}

#: Samples below which the compiled sampling stages cost more than they save: numba's start-up in a
#: process (~0.8 s: its import, its registries, the cached kernels) against ~0.45 us saved per sample
#: (``benchmarks/bench_goals.py``); the numpy stages give the same bits (``tests/test_sampling.py``).
STARTUP_SAMPLES = 2_000_000

#: No :func:`preferred` block encloses the call.
_UNSET = "unset"
_PREFERRED: ContextVar[bool | None | str] = ContextVar("rr4rr_use_numba", default=_UNSET)


def enabled() -> bool:
    """Whether compiled kernels may be used (``RR4RR_NUMBA`` is not ``"0"``)."""
    return os.environ.get("RR4RR_NUMBA", "1") != "0"


def worth_compiling(samples: float) -> bool | None:
    """``use_numba`` for ``samples`` samples: ``None`` from :data:`STARTUP_SAMPLES` on, else ``False``."""
    return None if samples >= STARTUP_SAMPLES else False


def choice(samples: float) -> bool | None:
    """``use_numba`` for ``samples`` samples: a :func:`preferred` block's, else :func:`worth_compiling`.

    The sampler's (:func:`~rr4rr_pin.tasks.trajectories.sample`): a command that samples a task or
    a few (``rr4rr simulate``, ``energy``, ``view``) never imports numba, while a job that runs
    compiled kernels anyway (a design map's cells) says so for its samples too.
    """
    preferred = _PREFERRED.get()
    return worth_compiling(samples) if isinstance(preferred, str) else preferred


@contextmanager
def preferred(use_numba: bool | None) -> Iterator[None]:
    """Within the block, a kernel asked with ``use_numba=None`` takes ``use_numba`` (``None``: either).

    A caller that knows its whole job (the TS designer: evaluations x samples) chooses once for
    all its kernels, so that one job never mixes the compiled and the numpy paths.
    """
    token = _PREFERRED.set(use_numba)
    try:
        yield
    finally:
        _PREFERRED.reset(token)


def kernel(module: str, name: str, use_numba: bool | None = None) -> Callable[..., Any] | None:
    """The compiled kernel ``name`` of the private module ``module``, or ``None`` for the numpy path.

    Args:
        module: the absolute name of a module defining ``KERNELS: dict[str, Callable]``.
        name: the kernel's key.
        use_numba: ``True`` requires the compiled kernel, ``False`` refuses it, ``None`` takes the
            choice of an enclosing :func:`preferred` block, else the kernel when numba is installed and
            :func:`enabled`.

    Raises:
        ImportError: ``use_numba=True`` and numba cannot be imported.
    """
    if use_numba is None:
        preferred = _PREFERRED.get()
        use_numba = None if isinstance(preferred, str) else preferred
    if use_numba is False or (use_numba is None and not enabled()):
        return None
    if module not in _LOADED:
        try:
            _LOADED[module] = importlib.import_module(module).KERNELS
        except ImportError:  # numba missing or unusable on this platform
            _LOADED[module] = None
    kernels = _LOADED[module]
    if kernels is None:
        if use_numba:
            raise ImportError("the compiled kernels need numba: pip install numba")
        return None
    return kernels[name]
