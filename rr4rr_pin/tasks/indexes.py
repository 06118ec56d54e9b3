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


def ice_gradient(
    t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray, dtau: np.ndarray
) -> tuple[float, np.ndarray]:
    r"""One column's :func:`ice_integral` and its exact gradient in parameters ``p`` of the torque.

    With :math:`\partial\tau_n/\partial p = D_n` (``dtau`` (N, m)), the derivative of the same
    discrete rule: trapezoids of :math:`\sigma\tau^2` (:math:`2 w_n \sigma_n \tau_n D_n`) and, on the
    steps where the power changes sign, the derivative of the interpolated part (the crossing
    fraction :math:`f = P_0/(P_0 - P_1)` moves with the torques). Exact where no power is exactly
    zero at a sample (the rule is piecewise smooth); ``tests/test_indexes.py`` holds it equal to
    central differences.

    Args:
        t: sample times [s], (N,).
        tau: torques [N m], (N,).
        theta_d: velocities [rad/s], (N,).
        dtau: the torques' derivatives in the parameters, (N, m).

    Returns:
        ``(ICE [N^2 m^2 s], gradient (m,))``.
    """
    time, torque, speed = (np.asarray(x, dtype=float) for x in (t, tau, theta_d))
    d = np.asarray(dtau, dtype=float)
    power = torque * speed
    sigma = power >= 0.0
    step = np.diff(time)
    weight = np.zeros(len(time))
    weight[:-1] += 0.5 * step
    weight[1:] += 0.5 * step
    counted = np.where(sigma, torque, 0.0)
    value = float(np.einsum("n,n,n->", weight, counted, torque))
    grad = 2.0 * np.einsum("n,n,nm->m", weight, counted, d)
    switch = np.flatnonzero(sigma[:-1] ^ sigma[1:])
    if switch.size:
        j, k = switch, switch + 1
        h, p0, p1, t0, t1 = step[j], power[j], power[k], torque[j], torque[k]
        d0, d1 = d[j], d[k]
        frac = p0 / (p0 - p1)
        tc = t0 + frac * (t1 - t0)
        dp0, dp1 = speed[j, None] * d0, speed[k, None] * d1
        dfrac = (p0[:, None] * dp1 - p1[:, None] * dp0) / ((p0 - p1) ** 2)[:, None]
        dtc = d0 + dfrac * (t1 - t0)[:, None] + frac[:, None] * (d1 - d0)
        first = sigma[j]  # the power is >= 0 at the step's start: the part before the crossing counts
        exact = np.where(first, 0.5 * h * frac * (t0**2 + tc**2), 0.5 * h * (1 - frac) * (tc**2 + t1**2))
        dexact = np.where(
            first[:, None],
            0.5
            * h[:, None]
            * (dfrac * (t0**2 + tc**2)[:, None] + frac[:, None] * 2 * (t0[:, None] * d0 + tc[:, None] * dtc)),
            0.5
            * h[:, None]
            * (
                -dfrac * (tc**2 + t1**2)[:, None]
                + (1 - frac)[:, None] * 2 * (tc[:, None] * dtc + t1[:, None] * d1)
            ),
        )
        naive = 0.5 * h * (np.where(sigma[j], t0**2, 0.0) + np.where(sigma[k], t1**2, 0.0))
        dnaive = h[:, None] * (
            np.where(sigma[j], t0, 0.0)[:, None] * d0 + np.where(sigma[k], t1, 0.0)[:, None] * d1
        )
        value += float((exact - naive).sum())
        grad += (dexact - dnaive).sum(axis=0)
    return value, grad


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
