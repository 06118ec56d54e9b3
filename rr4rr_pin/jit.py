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
from collections.abc import Callable
from typing import Any

_LOADED: dict[str, dict[str, Callable[..., Any]] | None] = {}


def enabled() -> bool:
    """Whether compiled kernels may be used (``RR4RR_NUMBA`` is not ``"0"``)."""
    return os.environ.get("RR4RR_NUMBA", "1") != "0"


def kernel(module: str, name: str, use_numba: bool | None = None) -> Callable[..., Any] | None:
    """The compiled kernel ``name`` of the private module ``module``, or ``None`` for the numpy path.

    Args:
        module: the absolute name of a module defining ``KERNELS: dict[str, Callable]``.
        name: the kernel's key.
        use_numba: ``True`` requires the compiled kernel, ``False`` refuses it, ``None`` takes it when
            numba is installed and :func:`enabled`.

    Raises:
        ImportError: ``use_numba=True`` and numba cannot be imported.
    """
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
