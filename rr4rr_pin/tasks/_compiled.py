"""numba ports of :mod:`rr4rr_pin.tasks.kernels` (imported lazily by :func:`rr4rr_pin.jit.kernel`)."""

from __future__ import annotations

import numba
import numpy as np

#: Fewer candidates than this run one at a time (a loop over samples); more share each sample's
#: loop (a vector loop over the candidates). The two give the same bits.
VECTOR_MIN = 4


@numba.njit(cache=True, nogil=True)
def _torque(tau3_wb: np.ndarray, basis: np.ndarray, coefficients: np.ndarray, i: int, k: int) -> float:
    moment = 0.0
    for j in range(basis.shape[1]):
        moment += basis[i, j] * coefficients[j, k]
    return tau3_wb[i] + moment


@numba.njit(cache=True, nogil=True, inline="always")
def _crossing(h: float, x0: float, x: float, p0: float, p: float, positive0: bool) -> float:
    """The correction of one step where the power changes sign (Eq. 48, as ``ice_integral``).

    The trapezoid of ``sigma tau^2`` over the step is replaced by the exact integral of its
    positive part up to (or from) the crossing, found by linear interpolation of the power.
    """
    sq = 0.0 if positive0 else x * x  # the sign changes: the later sample is positive if the earlier is not
    sq0 = x0 * x0 if positive0 else 0.0
    frac = p0 / (p0 - p)
    tc = x0 + frac * (x - x0)
    if positive0:
        exact = 0.5 * h * frac * (x0 * x0 + tc * tc)
    else:
        exact = 0.5 * h * (1.0 - frac) * (tc * tc + x * x)
    return exact - 0.5 * h * (sq0 + sq)


@numba.njit(cache=True, nogil=True)
def _ice_by_candidate(
    t: np.ndarray, tau3_wb: np.ndarray, theta_d3: np.ndarray, basis: np.ndarray, coefficients: np.ndarray
) -> np.ndarray:
    """ICE of each candidate, one candidate at a time (fewer than :data:`VECTOR_MIN` candidates)."""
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
        tau0 = p0 = 0.0
        sigma0 = False
        for i in range(n):
            tau = _torque(tau3_wb, basis, coefficients, i, c)
            p = tau * theta_d3[i]
            sigma = p >= 0.0
            sq = tau * tau if sigma else 0.0
            total += weight[i] * sq
            if i > 0 and sigma != sigma0:
                correction += _crossing(t[i] - t[i - 1], tau0, tau, p0, p, sigma0)
            tau0, p0, sigma0 = tau, p, sigma
        out[c] = total + correction
    return out


@numba.njit(cache=True, nogil=True)
def _peak_by_candidate(tau3_wb: np.ndarray, basis: np.ndarray, coefficients: np.ndarray) -> np.ndarray:
    """``max_i |tau3^(k)_i|`` of each candidate, one candidate at a time."""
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


@numba.njit(cache=True, nogil=True)
def _moments(basis: np.ndarray, coefficients: np.ndarray, i: int, out: np.ndarray) -> None:
    """``out[c] = sum_j basis[i, j] * coefficients[j, c]`` for every candidate c (a SIMD loop over c)."""
    k = coefficients.shape[1]
    for c in range(k):
        out[c] = 0.0
    for j in range(basis.shape[1]):
        b = basis[i, j]
        for c in range(k):
            out[c] += b * coefficients[j, c]


@numba.njit(cache=True, nogil=True)
def _crank_general(
    t: np.ndarray, tau3_wb: np.ndarray, theta_d3: np.ndarray, basis: np.ndarray, coefficients: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`crank` for any number of basis columns: this sample's and the last in alternating buffers."""
    n, k = len(t), coefficients.shape[1]
    total, correction, best = np.zeros(k), np.zeros(k), np.zeros(k)
    nan = np.zeros(k, dtype=np.bool_)
    taus = np.zeros((2, k))
    signs = np.zeros((2, k), dtype=np.bool_)
    for i in range(n):
        tau, tau0 = taus[i & 1], taus[1 - (i & 1)]
        sigma, sigma0 = signs[i & 1], signs[1 - (i & 1)]
        weight = 0.0  # the trapezoid weights: half of each neighbouring step
        if i > 0:
            weight += 0.5 * (t[i] - t[i - 1])
        if i < n - 1:
            weight += 0.5 * (t[i + 1] - t[i])
        _moments(basis, coefficients, i, tau)
        wb, speed = tau3_wb[i], theta_d3[i]
        changed = False
        for c in range(k):
            x = wb + tau[c]
            tau[c] = x
            a = abs(x)
            best[c] = a if a > best[c] else best[c]
            nan[c] |= a != a
            s = x * speed >= 0.0
            sigma[c] = s
            total[c] += weight * (x * x if s else 0.0)
            changed |= s != sigma0[c]
        if i > 0 and changed:
            h, speed0 = t[i] - t[i - 1], theta_d3[i - 1]
            for c in range(k):
                if sigma[c] != sigma0[c]:
                    x, x0 = tau[c], tau0[c]
                    correction[c] += _crossing(h, x0, x, x0 * speed0, x * speed, sigma0[c])
    ice = np.empty(k)
    for c in range(k):
        ice[c] = total[c] + correction[c]
        if nan[c]:
            best[c] = np.nan
    return ice, best


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _crank_pair(
    t: np.ndarray, tau3_wb: np.ndarray, theta_d3: np.ndarray, basis: np.ndarray, coefficients: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`crank` for a basis of two columns (every device of the paper): no buffers in the vector loop.

    The moment is ``(0 + b0 c0) + b1 c1`` as in :func:`_torque`, written ``b0 c0 + b1 c1`` (adding
    zero first changes no bit). The per-candidate state is all float, so that the vector loop over
    the candidates compiles to plain vector loads and stores (no packing of booleans):

    - ``best``, the peak so far: ``max`` (a NaN never replaces it) plus ``0.0``, which changes no
      bit (the peak is >= +0) and keeps the compiler from a masked store (slow on some processors);
    - ``magnitude``, a sum of ``|tau|``: NaN exactly where a torque is (its terms are >= 0, so no
      ``inf - inf``), for the NaN peak ``np.max`` gives;
    - ``power``, the last sample's power, whose sign (``>= 0``) is the last ``sigma``.

    The rare samples where a power sign changed (counted in the vector loop) recompute the previous
    torque, with the same operations, only where it did.
    """
    n, k = len(t), coefficients.shape[1]
    c0, c1 = coefficients[0], coefficients[1]
    total, correction, best = np.zeros(k), np.zeros(k), np.zeros(k)
    magnitude, power = np.zeros(k), np.zeros(k)
    for i in range(n):
        weight = 0.0  # the trapezoid weights: half of each neighbouring step
        if i > 0:
            weight += 0.5 * (t[i] - t[i - 1])
        if i < n - 1:
            weight += 0.5 * (t[i + 1] - t[i])
        wb, speed, b0, b1 = tau3_wb[i], theta_d3[i], basis[i, 0], basis[i, 1]
        changes = 0
        for c in range(k):
            x = wb + (b0 * c0[c] + b1 * c1[c])
            a = abs(x)
            best[c] = max(best[c], a) + 0.0
            magnitude[c] += a
            p = x * speed
            s = p >= 0.0
            total[c] += weight * (x * x if s else 0.0)
            changes += s != (power[c] >= 0.0)
            power[c] = p
        if i > 0 and changes:
            h, speed0 = t[i] - t[i - 1], theta_d3[i - 1]
            wb0, a0, a1 = tau3_wb[i - 1], basis[i - 1, 0], basis[i - 1, 1]
            for c in range(k):
                x0 = wb0 + (a0 * c0[c] + a1 * c1[c])
                p0 = x0 * speed0
                s0 = p0 >= 0.0
                if s0 != (power[c] >= 0.0):
                    x = wb + (b0 * c0[c] + b1 * c1[c])
                    correction[c] += _crossing(h, x0, x, p0, x * speed, s0)
    ice = np.empty(k)
    for c in range(k):
        ice[c] = total[c] + correction[c]
        if magnitude[c] != magnitude[c]:
            best[c] = np.nan
    return ice, best


def crank(
    t: np.ndarray, tau3_wb: np.ndarray, theta_d3: np.ndarray, basis: np.ndarray, coefficients: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """ICE (Eq. 48) and ``max_i |tau3|`` of each candidate, in one pass over the samples.

    Samples outside, candidates inside: each sample updates all K candidates in
    one vector loop, and the rare sign changes run a second, scalar loop. Every
    candidate sees the same operations in the same order as the reference, and
    as :func:`_ice_by_candidate` and :func:`_peak_by_candidate`, which fewer than
    :data:`VECTOR_MIN` candidates take. A basis of one column is padded to two
    (a zero column adds an exact zero); more than two take :func:`_crank_general`.

    The choice is made here, in Python (a microsecond a call), so that each compiled
    loop is compiled on its own and only when a caller needs it: one kernel calling
    the others would compile them all again inside it (numba links and optimizes
    its callees into each caller), ~11 s on a first run against ~4 s.
    """
    m, k = coefficients.shape
    if k < VECTOR_MIN:
        return (
            _ice_by_candidate(t, tau3_wb, theta_d3, basis, coefficients),
            _peak_by_candidate(tau3_wb, basis, coefficients),
        )
    if m == 2:
        return _crank_pair(t, tau3_wb, theta_d3, basis, coefficients)  # type: ignore[no-any-return]
    if m < 2:
        padded_basis = np.zeros((len(t), 2))
        padded = np.zeros((2, k))
        padded_basis[:, :m] = basis
        padded[:m] = coefficients
        return _crank_pair(t, tau3_wb, theta_d3, padded_basis, padded)  # type: ignore[no-any-return]
    return _crank_general(t, tau3_wb, theta_d3, basis, coefficients)  # type: ignore[no-any-return]


@numba.njit(cache=True, nogil=True)
def _peak_vector(
    tau3_wb: np.ndarray, basis: np.ndarray, coefficients: np.ndarray
) -> np.ndarray:  # pragma: no cover - compiled; tested through kernels.peak_columns
    """:func:`peak` of :data:`VECTOR_MIN` candidates or more: a vector loop over the candidates."""
    n, k = len(tau3_wb), coefficients.shape[1]
    best, tau = np.zeros(k), np.empty(k)
    nan = np.zeros(k, dtype=np.bool_)
    for i in range(n):
        _moments(basis, coefficients, i, tau)
        wb = tau3_wb[i]
        for c in range(k):
            a = abs(wb + tau[c])
            best[c] = a if a > best[c] else best[c]
            nan[c] |= a != a
    for c in range(k):
        if nan[c]:
            best[c] = np.nan
    return best


def peak(tau3_wb: np.ndarray, basis: np.ndarray, coefficients: np.ndarray) -> np.ndarray:
    """``max_i |tau3^(k)_i|`` of each candidate alone; NaN where a torque is NaN, as ``np.max`` gives."""
    if coefficients.shape[1] < VECTOR_MIN:
        return _peak_by_candidate(tau3_wb, basis, coefficients)  # type: ignore[no-any-return]
    return _peak_vector(tau3_wb, basis, coefficients)  # type: ignore[no-any-return]


def ice(
    t: np.ndarray, tau3_wb: np.ndarray, theta_d3: np.ndarray, basis: np.ndarray, coefficients: np.ndarray
) -> np.ndarray:
    """ICE of each candidate alone: few candidates one at a time, more through :func:`crank`."""
    if coefficients.shape[1] < VECTOR_MIN:
        return _ice_by_candidate(t, tau3_wb, theta_d3, basis, coefficients)  # type: ignore[no-any-return]
    return crank(t, tau3_wb, theta_d3, basis, coefficients)[0]


KERNELS = {"crank": crank, "ice": ice, "peak": peak}
