"""numba ports of the stages of :mod:`rr4rr_pin.tasks.sampling` (loaded lazily by :mod:`rr4rr_pin.jit`).

The terms are not copied: ``angle_terms``, ``inverse_terms``, ``solve_terms``,
``jdot_terms`` and ``wrap_terms`` are compiled as they are written there, and
run on one sample at a time; the stages around them make the numpy stages'
checks per sample, without branches (the worst excess and a sum that is NaN
when a value is not finite, read once at the end).
"""

from __future__ import annotations

import numba
import numpy as np

from ..robot.kinematics import BOUNDARY_SLACK, LIMIT_TOL, SINGULAR_SIN
from .sampling import angle_terms, inverse_terms, jdot_terms, solve_terms, wrap_terms

_angles = numba.njit(cache=True, nogil=True)(angle_terms)
_inverse = numba.njit(cache=True, nogil=True)(inverse_terms)
_solve = numba.njit(cache=True, nogil=True)(solve_terms)
_jdot = numba.njit(cache=True, nogil=True)(jdot_terms)
_wrap_terms = numba.njit(cache=True, nogil=True)(wrap_terms)
_TURN = 2.0 * np.pi


@numba.njit(cache=True, nogil=True)
def _wrap(t1: float, t2: float, orient: float, lo: float, hi: float) -> tuple[float, float]:
    """``wrap_terms``, without its divisions where they change nothing.

    For ``0 < t1 + pi < 2 pi`` the remainder ``fmod(t1 + pi, 2 pi)`` is ``t1 + pi``
    exactly, and for ``lo <= theta4 <= hi`` both turn counts are at most 0: the
    results are those of ``wrap_terms`` (up to the sign of a zero).
    """
    shifted = t1 + np.pi
    if 0.0 < shifted < _TURN:
        q1 = shifted - np.pi
        q4 = orient - q1 - t2
        if lo <= q4 <= hi:
            return q1, q4
    return _wrap_terms(t1, t2, orient, lo, hi)


@numba.njit(cache=True, nogil=True)
def cartesian(
    c: np.ndarray,
    start: np.ndarray,
    delta: np.ndarray,
    rise: np.ndarray,
    table: np.ndarray,
    rows: np.ndarray,
    phase: np.ndarray,
    x: np.ndarray,
    xd: np.ndarray,
    xdd: np.ndarray,
) -> bool:  # pragma: no cover - compiled
    """Into ``x, xd, xdd`` (N, 4); whether they are finite."""
    nan_if_not_finite = 0.0
    for i in range(len(rows)):
        r, k = rows[i], phase[i]
        u, ud, udd = table[r, 0], table[r, 1], table[r, 2]
        for j in range(4):
            x[i, j] = start[k, j] + delta[k, j] * u
            xd[i, j] = delta[k, j] * ud
            xdd[i, j] = delta[k, j] * udd
        x[i, 2] += rise[k] * table[r, 3]
        xd[i, 2] += rise[k] * table[r, 4]
        xdd[i, 2] += rise[k] * table[r, 5]
        total = 0.0  # one addition per sample into the running check, not a chain of twelve
        for j in range(4):
            total += x[i, j] + xd[i, j] + xdd[i, j]
        nan_if_not_finite += total * 0.0
    return nan_if_not_finite == 0.0


@numba.njit(cache=True, nogil=True)
def elbow(
    c: np.ndarray,
    x: np.ndarray,
    at: np.ndarray,
    c3: np.ndarray,
    c2: np.ndarray,
    s2: np.ndarray,
    yb: np.ndarray,
    xb: np.ndarray,
) -> bool:  # pragma: no cover - compiled
    """Into ``c2, s2``: ``cos, sin`` of ``theta2``, and the legs ``rho s2, l1 + rho c2``; whether valid."""
    l1, l3, l1sq, sign = c[0], c[1], c[2], c[4]
    worst, least = 0.0, np.inf
    for i in range(len(at)):
        rho = l3 * c3[at[i]]
        px, py = x[i, 0], x[i, 1]
        cos2 = (px * px + py * py - l1sq - rho * rho) / (2.0 * l1 * rho)
        worst = max(worst, abs(cos2))
        cos2 = min(max(cos2, -1.0), 1.0)
        sin2 = sign * np.sqrt(1.0 - cos2 * cos2)
        least = min(least, abs(sin2))
        c2[i], s2[i], yb[i], xb[i] = cos2, sin2, rho * sin2, l1 + rho * cos2
    return not worst > 1.0 + BOUNDARY_SLACK and not least < SINGULAR_SIN


@numba.njit(cache=True, nogil=True)
def joints(
    c: np.ndarray,
    x: np.ndarray,
    xd: np.ndarray,
    xdd: np.ndarray,
    at: np.ndarray,
    s3: np.ndarray,
    t3: np.ndarray,
    c3: np.ndarray,
    c2: np.ndarray,
    s2: np.ndarray,
    yb: np.ndarray,
    xb: np.ndarray,
    t1: np.ndarray,
    t2: np.ndarray,
    theta: np.ndarray,
    theta_d: np.ndarray,
    theta_dd: np.ndarray,
) -> bool:  # pragma: no cover - compiled
    """Into ``theta`` (wrapped), ``theta_d``, ``theta_dd`` (N, 4); whether finite and in the joint limits."""
    l1, l3 = c[0], c[1]
    lo1, hi1, lo2, hi2, lo3, hi3, lo4, hi4 = c[5], c[6], c[7], c[8], c[9], c[10], c[11], c[12]
    nan_if_not_finite = 0.0
    worst = 0.0
    for i in range(len(t1)):
        h = at[i]
        sin3, cos3, q2, q3 = s3[h], c3[h], t2[i], t3[h]
        q1, q4 = _wrap(t1[i], q2, x[i, 3], lo4, hi4)
        theta[i, 0], theta[i, 1], theta[i, 2], theta[i, 3] = q1, q2, q3, q4
        excess = max(  # a tree, then one max per sample into the running worst
            max(max(lo1 - q1, q1 - hi1), max(lo2 - q2, q2 - hi2)),
            max(max(lo3 - q3, q3 - hi3), max(lo4 - q4, q4 - hi4)),
        )
        worst = max(worst, excess)
        c1, s1, c12, s12 = _angles(x[i, 0], x[i, 1], xb[i], yb[i], c2[i], s2[i])
        inverse = _inverse(l1, l3, c1, s1, c12, s12, s2[i], sin3, cos3)
        d1, d2, d3, d4 = _solve(inverse, (xd[i, 0], xd[i, 1], xd[i, 2], xd[i, 3]))
        jx, jy, jz = _jdot(l1, l3, c1, s1, c12, s12, sin3, cos3, d1, d2, d3)
        a1, a2, a3, a4 = _solve(inverse, (xdd[i, 0] - jx, xdd[i, 1] - jy, xdd[i, 2] - jz, xdd[i, 3]))
        theta_d[i, 0], theta_d[i, 1], theta_d[i, 2], theta_d[i, 3] = d1, d2, d3, d4
        theta_dd[i, 0], theta_dd[i, 1], theta_dd[i, 2], theta_dd[i, 3] = a1, a2, a3, a4
        nan_if_not_finite += (q1 + q4 + q2 + d1 + d2 + d3 + d4 + a1 + a2 + a3 + a4) * 0.0
    return nan_if_not_finite == 0.0 and not worst > LIMIT_TOL


@numba.njit(cache=True, nogil=True)
def rows(segments: np.ndarray) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover - compiled
    """The row of the law and of the heights of every sample (``sample_rows``)."""
    law = np.empty(segments[:, 0].sum(), dtype=np.int64)
    height = np.empty_like(law)
    i = 0
    for s in range(segments.shape[0]):
        n, first, level, step = segments[s, 0], segments[s, 1], segments[s, 2], segments[s, 3]
        for j in range(n):
            law[i] = first + j * step
            height[i] = level + j * step
            i += 1
    return law, height


KERNELS = {"cartesian": cartesian, "elbow": elbow, "joints": joints, "rows": rows}
