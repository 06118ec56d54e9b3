"""numba ports of the LS designer's inner steps (imported lazily by :func:`rr4rr_pin.jit.kernel`).

References: :func:`rr4rr_pin.design.search.quadratic` on the basis of
:meth:`rr4rr_pin.balancing.Attachment.basis_of`, and :func:`rr4rr_pin.design.linear.qp_2d`;
``tests/test_design_kernels.py`` checks both against them to 1e-12 relative.
"""

from __future__ import annotations

import numba
import numpy as np

#: Reassociation only (the sums vectorize; every product, quotient and root stays IEEE-exact).
_SUMS = {"reassoc", "nsz"}


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=_SUMS)
def ls_quadratic(
    A: float, B: float, C: float, c3: np.ndarray, s3: np.ndarray, w: np.ndarray, tau3: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover - compiled; tested through LSTerms.quadratic
    """``(G, h)`` of the integral of tau3^2 over the samples, basis ``[u/2, -u/(2 d)]`` built on the fly."""
    g11 = g12 = g22 = h1 = h2 = 0.0
    for i in range(len(c3)):
        u = C * c3[i] - B * s3[i]
        b1 = 0.5 * u
        b2 = -0.5 * u / np.sqrt(A + B * c3[i] + C * s3[i])
        wi = w[i]
        g11 += wi * b1 * b1
        g12 += wi * b1 * b2
        g22 += wi * b2 * b2
        h1 += wi * b1 * tau3[i]
        h2 += wi * b2 * tau3[i]
    G = np.empty((2, 2))
    G[0, 0], G[0, 1], G[1, 0], G[1, 1] = g11, g12, g12, g22
    h = np.empty(2)
    h[0], h[1] = h1, h2
    return G, h


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=_SUMS)
def ls_gradient(
    A: float,
    B: float,
    C: float,
    dA: np.ndarray,
    dB: np.ndarray,
    dC: np.ndarray,
    c3: np.ndarray,
    s3: np.ndarray,
    w: np.ndarray,
    tau3: np.ndarray,
    c1: float,
    c2: float,
) -> np.ndarray:  # pragma: no cover - compiled; tested through LSTerms.gradient
    """d/da of ``sum w (tau3 + b . c)^2`` at fixed ``c``, (4,): the sums of :meth:`LSTerms.gradient`."""
    s_uc = s_us = s_d0 = s_dc = s_ds = 0.0
    for i in range(len(c3)):
        ci, si = c3[i], s3[i]
        u = C * ci - B * si
        d = np.sqrt(A + B * ci + C * si)
        slope = c1 - c2 / d
        res = w[i] * (tau3[i] + 0.5 * u * slope)
        k = res * slope
        s_uc += k * ci
        s_us += k * si
        e = res * u * c2 / (d * d * d)
        s_d0 += e
        s_dc += e * ci
        s_ds += e * si
    out = np.empty(4)
    for j in range(4):
        out[j] = (dC[j] * s_uc - dB[j] * s_us) + 0.5 * (dA[j] * s_d0 + dB[j] * s_dc + dC[j] * s_ds)
    return out


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _value(G: np.ndarray, h: np.ndarray, c0: float, c1: float) -> float:  # pragma: no cover - compiled
    """``c^T G c + 2 h^T c``."""
    quadratic = (c0 * G[0, 0] + c1 * G[1, 0]) * c0 + (c0 * G[0, 1] + c1 * G[1, 1]) * c1
    return quadratic + 2.0 * (h[0] * c0 + h[1] * c1)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _feasible(M: np.ndarray, r: np.ndarray, c0: float, c1: float) -> bool:  # pragma: no cover - compiled
    """``M c - r >= -1e-9 (1 + |r|)`` row by row."""
    for k in range(len(r)):
        if not (M[k, 0] * c0 + M[k, 1] * c1 - r[k] >= -1e-9 * (1.0 + abs(r[k]))):
            return False
    return True


@numba.njit(cache=True, nogil=True, error_model="numpy")
def qp_2d(
    G: np.ndarray, h: np.ndarray, M: np.ndarray, r: np.ndarray, free: np.ndarray
) -> tuple[bool, np.ndarray]:  # pragma: no cover - compiled; tested through linear.solve_qp
    """The active-set enumeration of :func:`rr4rr_pin.design.linear.qp_2d`, candidates in its order.

    ``free`` is the unconstrained minimum, numpy's ``lstsq(G, -h)`` computed by the caller: numba's
    own ``lstsq`` (a general LAPACK binding) took 9 s to compile, the rest of the kernel 0.3 s.
    Returns ``(found, c)``; ``found`` is ``False`` when no candidate is feasible.
    """
    best = np.zeros(2)
    value = np.inf
    found = False
    c0, c1 = free[0], free[1]
    if _feasible(M, r, c0, c1):
        v = _value(G, h, c0, c1)
        if v < value:
            best[0], best[1], value, found = c0, c1, v, True
    m = len(r)
    for i in range(m):  # min on the line M_i c = r_i: c = p + s n
        n0, n1 = -M[i, 1], M[i, 0]
        mm = M[i, 0] * M[i, 0] + M[i, 1] * M[i, 1]
        p0, p1 = M[i, 0] * r[i] / mm, M[i, 1] * r[i] / mm
        curvature = (n0 * G[0, 0] + n1 * G[1, 0]) * n0 + (n0 * G[0, 1] + n1 * G[1, 1]) * n1
        if curvature > 0:
            slope = n0 * (G[0, 0] * p0 + G[0, 1] * p1 + h[0]) + n1 * (G[1, 0] * p0 + G[1, 1] * p1 + h[1])
            c0, c1 = p0 - n0 * slope / curvature, p1 - n1 * slope / curvature
            if _feasible(M, r, c0, c1):
                v = _value(G, h, c0, c1)
                if v < value:
                    best[0], best[1], value, found = c0, c1, v, True
    for i in range(m):  # the vertices, pairs in the order of itertools.combinations
        for j in range(i + 1, m):
            det = M[i, 0] * M[j, 1] - M[i, 1] * M[j, 0]
            if abs(det) > 1e-14:
                c0 = (r[i] * M[j, 1] - M[i, 1] * r[j]) / det
                c1 = (M[i, 0] * r[j] - r[i] * M[j, 0]) / det
                if _feasible(M, r, c0, c1):
                    v = _value(G, h, c0, c1)
                    if v < value:
                        best[0], best[1], value, found = c0, c1, v, True
    return found, best


KERNELS = {"ls_quadratic": ls_quadratic, "ls_gradient": ls_gradient, "qp_2d": qp_2d}
