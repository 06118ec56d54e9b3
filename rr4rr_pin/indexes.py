r"""Performance indexes of a task: ICE and the peak torque of J3 (paper Section 9, Eq. 48).

.. math::

    ICE = \sum_{i=1}^4 \int_0^{T_{mot}} \sigma_i(t)\,\tau_i^2(t)\,dt, \qquad
    \sigma_i = \begin{cases} 1 & P_i = \tau_i\dot\theta_i \ge 0 \\ 0 & P_i < 0 \end{cases}

Braking (negative power) costs nothing; holding a torque at rest (stop phases,
:math:`P_i = 0`) counts. The integral is the trapezoidal rule on the samples
of the trajectory, with two refinements that keep it second-order accurate:
instants sampled twice (a torque jump at the end of a move) add nothing, and
on a step where the power changes sign the crossing is located by linear
interpolation and only the positive-power part is integrated.
``tests/test_indexes.py`` shows that halving the step changes ICE by less than
0.1 %.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike


def mechanical_power(tau: ArrayLike, qd: ArrayLike) -> np.ndarray:
    """Power of each actuator ``P_i = tau_i * qd_i`` [W], (N, 4)."""
    return np.asarray(tau, dtype=float) * np.asarray(qd, dtype=float)


def ice_per_actuator(t: ArrayLike, tau: ArrayLike, qd: ArrayLike) -> np.ndarray:
    """The terms of Eq. (48), one per actuator [N^2 m^2 s], (4,).

    Args:
        t: sample times [s], (N,).
        tau: actuator torques [N m], (N, 4).
        qd: joint velocities [rad/s], (N, 4).
    """
    time = np.asarray(t, dtype=float)
    torque = np.asarray(tau, dtype=float)
    power = mechanical_power(torque, qd)
    sigma = power >= 0.0
    h = np.diff(time)[:, None]
    sq = torque**2
    full = 0.5 * h * (sq[:-1] + sq[1:])
    switch = sigma[:-1] != sigma[1:]
    with np.errstate(invalid="ignore", divide="ignore"):
        frac = np.where(switch, power[:-1] / (power[:-1] - power[1:]), 0.0)  # where P crosses 0
    frac = np.clip(np.nan_to_num(frac), 0.0, 1.0)
    crossing = (torque[:-1] + frac * (torque[1:] - torque[:-1])) ** 2
    first = 0.5 * h * frac * (sq[:-1] + crossing)  # the part before the crossing
    second = 0.5 * h * (1 - frac) * (crossing + sq[1:])
    keep = np.where(switch, np.where(sigma[:-1], first, second), np.where(sigma[:-1], full, 0.0))
    return keep.sum(axis=0)


def ice(t: ArrayLike, tau: ArrayLike, qd: ArrayLike) -> float:
    """Integral Control Effort of Eq. (48) [N^2 m^2 s]."""
    return float(ice_per_actuator(t, tau, qd).sum())


def tau3_max(tau: ArrayLike) -> float:
    """Peak absolute torque of the J3 actuator, ``tau_3,max`` [N m]."""
    return float(np.abs(np.asarray(tau, dtype=float)[..., 2]).max())


def percent_of(value: float | np.ndarray, reference: float | np.ndarray) -> float | np.ndarray:
    """``100 value / reference`` [%]: an index as a percentage of another (WB in Figs. 14-17)."""
    return 100.0 * np.asarray(value) / np.asarray(reference)


def change_pct(value: float, reference: float) -> float:
    """Relative change ``100 (value - reference) / reference`` [%] (Fig. 20: natural vs EB)."""
    return 100.0 * (value - reference) / reference
