"""Roots of a scalar function on a grid: bracketed by sign changes, refined by Brent's method.

The accounts of :mod:`rr4rr_pin.paper.resonance_study` and :mod:`rr4rr_pin.paper.section10` look
for the setting (a period, a rise, a gravity) at which the model meets a printed value; the
function may not exist on part of the grid (an unreachable task, an infeasible spring): NaN there.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ..errors import ParameterError, UnreachableError

#: Default tolerance of a root (periods [s], rises [m], gravities [m/s^2]; the tables print 4 digits).
ROOT_XTOL = 1e-5


def _safe(f: Callable[[float], float]) -> Callable[[float], float]:
    """``f`` with NaN where the setting does not exist (an unreachable task, an infeasible spring)."""

    def g(x: float) -> float:
        try:
            return f(x)
        except (ParameterError, UnreachableError):
            return math.nan

    return g


def first_root(f: Callable[[float], float], grid: np.ndarray, xtol: float = ROOT_XTOL) -> float:
    """The first root of ``f`` along ``grid`` (in its order), Brent-refined; NaN when none.

    ``grid`` may run down as well as up; ``f`` is evaluated point by point until it changes sign.
    """
    from scipy.optimize import brentq  # on first use: ~0.6 s to import

    f = _safe(f)
    previous = (float(grid[0]), f(float(grid[0])))
    if previous[1] == 0.0:
        return previous[0]
    for x in grid[1:]:
        here = (float(x), f(float(x)))
        if math.isfinite(previous[1]) and math.isfinite(here[1]) and previous[1] * here[1] <= 0.0:
            if here[1] == 0.0:
                return here[0]
            lo, hi = sorted((previous[0], here[0]))
            return float(brentq(f, lo, hi, xtol=xtol))
        previous = here
    return math.nan


def roots_around(
    f: Callable[[float], float], centre: float, grid: tuple[float, float, float], xtol: float = ROOT_XTOL
) -> list[float]:
    """The nearest root of ``f`` below ``centre`` and the nearest above (NaN where none), on ``grid``."""
    lo, hi, step = grid
    down = np.concatenate([[centre], np.arange(centre - step, lo - 1e-12, -step)])
    up = np.concatenate([[centre], np.arange(centre + step, hi + 1e-12, step)])
    return [first_root(f, down, xtol), first_root(f, up, xtol)]


def nearest_root(
    f: Callable[[float], float], centre: float, grid: tuple[float, float, float], xtol: float = ROOT_XTOL
) -> float:
    """The root of ``f`` nearest ``centre`` (by grid steps, down first), Brent-refined; NaN when none.

    Steps of ``grid`` go down and up from ``centre`` in turn; the first sign change found is refined.
    """
    from scipy.optimize import brentq  # on first use: ~0.6 s to import

    lo, hi, step = grid
    f = _safe(f)
    here = f(centre)
    if here == 0.0:
        return centre
    ends = {-1: (centre, here), 1: (centre, here)}
    for k in range(1, int(round((hi - lo) / step)) + 1):
        for side in (-1, 1):
            x = centre + side * k * step
            if not lo - 1e-12 <= x <= hi + 1e-12:
                continue
            value, (x0, v0) = f(x), ends[side]
            if math.isfinite(value) and math.isfinite(v0) and value * v0 <= 0.0:
                return x if value == 0.0 else float(brentq(f, min(x0, x), max(x0, x), xtol=xtol))
            ends[side] = (x, value)
    return math.nan
