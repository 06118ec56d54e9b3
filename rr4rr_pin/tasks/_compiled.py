"""numba ports of :mod:`rr4rr_pin.tasks.kernels` (imported lazily by :func:`rr4rr_pin.jit.kernel`)."""

from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True, nogil=True)
def _torque(tau3_wb: np.ndarray, basis: np.ndarray, coefficients: np.ndarray, i: int, k: int) -> float:
    moment = 0.0
    for j in range(basis.shape[1]):
        moment += basis[i, j] * coefficients[j, k]
    return tau3_wb[i] + moment


@numba.njit(cache=True, nogil=True)
def ice(
    t: np.ndarray, tau3_wb: np.ndarray, theta_d3: np.ndarray, basis: np.ndarray, coefficients: np.ndarray
) -> np.ndarray:  # pragma: no cover - compiled; tested through kernels.ice_columns
    """ICE of each candidate: trapezoids of sigma tau^2, the sign-change steps integrated exactly."""
    n, k = len(t), coefficients.shape[1]
    weight = np.zeros(n)
    for i in range(n - 1):
        half = 0.5 * (t[i + 1] - t[i])
        weight[i] += half
        weight[i + 1] += half
    out = np.empty(k)
    for c in range(k):
        total = 0.0
        correction = 0.0
        tau0 = p0 = sq0 = 0.0
        sigma0 = False
        for i in range(n):
            tau = _torque(tau3_wb, basis, coefficients, i, c)
            p = tau * theta_d3[i]
            sigma = p >= 0.0
            sq = tau * tau if sigma else 0.0
            total += weight[i] * sq
            if i > 0 and sigma != sigma0:
                h = t[i] - t[i - 1]
                frac = p0 / (p0 - p)
                tc = tau0 + frac * (tau - tau0)
                if sigma0:
                    exact = 0.5 * h * frac * (tau0 * tau0 + tc * tc)
                else:
                    exact = 0.5 * h * (1.0 - frac) * (tc * tc + tau * tau)
                correction += exact - 0.5 * h * (sq0 + sq)
            tau0, p0, sq0, sigma0 = tau, p, sq, sigma
        out[c] = total + correction
    return out


@numba.njit(cache=True, nogil=True)
def peak(
    tau3_wb: np.ndarray, basis: np.ndarray, coefficients: np.ndarray
) -> np.ndarray:  # pragma: no cover - compiled; tested through kernels.peak_columns
    """``max_i |tau3^(k)_i|`` of each candidate."""
    n, k = len(tau3_wb), coefficients.shape[1]
    out = np.empty(k)
    for c in range(k):
        best = 0.0
        for i in range(n):
            a = abs(_torque(tau3_wb, basis, coefficients, i, c))
            if a > best or a != a:  # NaN propagates, as np.max does
                best = a
                if a != a:
                    break
        out[c] = best
    return out


KERNELS = {"ice": ice, "peak": peak}
