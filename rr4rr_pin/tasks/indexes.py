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

from ..checks import array, real
from ..errors import ShapeError


def mechanical_power(tau: ArrayLike, theta_d: ArrayLike) -> np.ndarray:
    """Power of each actuator ``P_i = tau_i * theta_d_i`` [W], (N, 4)."""
    return np.asarray(tau, dtype=float) * np.asarray(theta_d, dtype=float)


def ice_integral(t: ArrayLike, tau: ArrayLike, theta_d: ArrayLike) -> np.ndarray:
    """The integral of ``sigma tau^2`` over time for every column of ``tau`` [N^2 m^2 s].

    Args:
        t: sample times [s], (N,); an instant may appear twice (a jump).
        tau: torques [N m], (N, ...) (e.g. (N, 4) actuators, or (N, K) candidate springs).
        theta_d: joint velocities [rad/s], broadcastable to ``tau``.

    Returns:
        One integral per column, shape ``tau.shape[1:]``; NaN where a column has a NaN (a
        candidate that does not exist, as in a design map); the times must be finite.
    """
    time = array(t, "t", "s")
    torque = array(tau, "tau", "N m", finite=False)
    power = torque * array(theta_d, "theta_d", "rad/s", finite=False)
    sigma = power >= 0.0
    step = np.diff(time)
    weight = np.zeros(len(time))  # trapezoid weights: sum of the half steps around each sample
    weight[:-1] += 0.5 * step
    weight[1:] += 0.5 * step
    counted = np.where(sigma, torque * torque, 0.0)
    total = np.asarray(np.einsum("n,n...->...", weight, counted))  # einsum's own loop: deterministic
    switch = np.nonzero(sigma[:-1] ^ sigma[1:])  # steps on which the power changes sign: few
    if switch[0].size:
        h = step[switch[0]]
        p0, p1 = power[:-1][switch], power[1:][switch]
        t0, t1 = torque[:-1][switch], torque[1:][switch]
        frac = p0 / (p0 - p1)  # where P crosses 0 (p0 != p1: their signs differ)
        tc = t0 + frac * (t1 - t0)
        exact = np.where(
            sigma[:-1][switch], 0.5 * h * frac * (t0**2 + tc**2), 0.5 * h * (1 - frac) * (tc**2 + t1**2)
        )
        naive = 0.5 * h * (counted[:-1][switch] + counted[1:][switch])
        if torque.ndim == 1:
            total = total + (exact - naive).sum()
        else:
            np.add.at(total, switch[1:], exact - naive)
    return total


def ice(t: ArrayLike, tau: ArrayLike, theta_d: ArrayLike) -> float:
    """Integral Control Effort of Eq. (48) [N^2 m^2 s]: the sum over actuators of :func:`ice_integral`.

    Args:
        t: sample times [s], (N,).
        tau: actuator torques [N m], (N, 4).
        theta_d: joint velocities [rad/s], (N, 4).

    Raises:
        ShapeError: a torque or a velocity that is not a finite number.
    """
    return float(ice_integral(t, array(tau, "tau", "N m"), array(theta_d, "theta_d", "rad/s")).sum())


def tau3_max(tau: ArrayLike) -> float:
    """Peak absolute torque of the J3 actuator, ``tau_3,max`` [N m]."""
    torque = array(tau, "tau", "N m")
    if torque.ndim < 1 or torque.shape[-1] < 3 or torque.size == 0:
        raise ShapeError(
            f"tau must have the torques of J1..J4 along its last axis, (N, 4), got {torque.shape}"
        )
    return float(np.abs(torque[..., 2]).max())


def percent_of(value: float | np.ndarray, reference: float | np.ndarray) -> float | np.ndarray:
    """``100 value / reference`` [%]: an index as a percentage of another (WB in Figs. 14-17)."""
    return 100.0 * array(value, "value") / array(reference, "reference")


def change_pct(value: float, reference: float) -> float:
    """Relative change ``100 (value - reference) / reference`` [%] (Fig. 20: natural vs EB)."""
    return 100.0 * (real(value, "value") - real(reference, "reference")) / real(reference, "reference")
