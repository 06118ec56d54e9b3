r"""Time integrals of sampled powers: trapezoid, and the positive part of a piecewise-linear power.

Every energy of a cycle is integrated with the same rule, the trapezoid on the
samples (an instant sampled twice, a jump, adds nothing), so the energy
balance of :mod:`rr4rr_pin.drives.energy` holds to rounding. The positive and
negative parts of a power are integrated on its piecewise-linear interpolant,
with the zero crossing of a step located exactly:

.. math::

    \int_{t_k}^{t_{k+1}} P^+ = \begin{cases}
        \tfrac h2 (P_k^+ + P_{k+1}^+) & P_k P_{k+1} \ge 0 \\
        \tfrac h2 \max(P_k, P_{k+1})^2 / |P_k - P_{k+1}| & P_k P_{k+1} < 0
    \end{cases}

so that :math:`\int P^+ - \int P^- = \int P` exactly.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike


def trapezoid(t: ArrayLike, values: ArrayLike) -> np.ndarray:
    """Trapezoid integral over time of every column of ``values`` (N, ...) at times ``t`` (N,) [s]."""
    time = np.asarray(t, dtype=float)
    v = np.asarray(values, dtype=float)
    h = np.diff(time).reshape((-1,) + (1,) * (v.ndim - 1))
    return np.asarray((0.5 * h * (v[:-1] + v[1:])).sum(axis=0))


def positive_part(t: ArrayLike, power: ArrayLike) -> np.ndarray:
    """Integral of ``max(P, 0)`` of a piecewise-linear power (module docstring) [J], per column."""
    time = np.asarray(t, dtype=float)
    p = np.asarray(power, dtype=float)
    h = np.diff(time).reshape((-1,) + (1,) * (p.ndim - 1))
    p0, p1 = p[:-1], p[1:]
    same = p0 * p1 >= 0.0
    gap = np.where(same, 1.0, np.abs(p0 - p1))
    crossing = 0.5 * h * np.maximum(p0, p1) ** 2 / gap
    plain = 0.5 * h * (np.maximum(p0, 0.0) + np.maximum(p1, 0.0))
    return np.asarray(np.where(same, plain, crossing).sum(axis=0))


def negative_part(t: ArrayLike, power: ArrayLike) -> np.ndarray:
    """Integral of ``max(-P, 0)`` [J], per column (see :func:`positive_part`)."""
    return positive_part(t, -np.asarray(power, dtype=float))
