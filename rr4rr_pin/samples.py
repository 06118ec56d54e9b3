"""Helpers for arrays of samples: a single sample (k,) or N samples (N, k)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .checks import shown
from .errors import ShapeError


def as_samples(value: ArrayLike, name: str, width: int = 4) -> tuple[np.ndarray, bool]:
    """Return ``value`` as a float array of shape (N, width) and whether it was one sample.

    Raises:
        ShapeError: if the shape is neither (width,) nor (N, width), or a value is not finite.

    """
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ShapeError(
            f"{name} must be numbers of shape ({width},) or (N, {width}), got {shown(value)}"
        ) from None
    single = arr.ndim == 1
    if single:
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != width:
        raise ShapeError(f"{name} must have shape ({width},) or (N, {width}), got {np.shape(value)}")
    if not np.all(np.isfinite(arr)):
        bad = int(np.argwhere(~np.isfinite(arr))[0, 0])
        raise ShapeError(f"{name} must be finite; sample {bad} is {arr[bad].tolist()}")
    return arr, single


def unbatch(arr: np.ndarray, single: bool) -> np.ndarray:
    """Undo :func:`as_samples`: drop the sample axis if the input was one sample."""
    return arr[0] if single else arr


def same_shape(value: ArrayLike, name: str, like: np.ndarray) -> np.ndarray:
    """``value`` as samples of exactly the shape of ``like`` (N, k); a :class:`ShapeError` naming it."""
    arr, _ = as_samples(value, name, like.shape[1])
    if arr.shape != like.shape:
        raise ShapeError(f"{name} must have the shape of theta {like.shape}, got {np.shape(value)}")
    return arr
