r"""Shared numerics of the spring optimizers: least squares in a moment basis, bounded local search.

A device's elastic moment is linear in its coefficients, ``m_i = B_i c``
(:meth:`~rr4rr_pin.balancing.base.Balancing.moment_basis`). The integral of
the squared crank torque over a mix is then a quadratic in ``c``:

.. math::

    Q(c) = \sum_i w_i \int (\tau_{3,i}^{WB} + B_i c)^2 dt = c^T G c + 2 h^T c + q

(trapezoidal rule on the samples of each task, jumps weigh nothing), so its
minimum is one 2 x 2 solve: the convex start of every optimizer.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import wraps
from typing import Any, TypeVar

import numpy as np
from threadpoolctl import threadpool_limits

from ..tasks.dynamics import TaskDynamics, shares

F = TypeVar("F", bound=Callable[..., Any])


def one_blas_thread(search: F) -> F:
    """Run ``search`` with BLAS on one thread (a decorator of the optimizers).

    The optimizers' own linear algebra is tiny (SLSQP, L-BFGS-B on 2 to 6 variables): threaded by
    OpenBLAS while other processes hold the cores it runs several times slower
    (``benchmarks/bench_design.py``), and the path of a search would depend on the caller's BLAS
    threads (rounding); on one thread it is the same on any machine setting.
    """

    @wraps(search)
    def run(*args: Any, **kwargs: Any) -> Any:
        with threadpool_limits(1, user_api="blas"):
            return search(*args, **kwargs)

    return run  # type: ignore[return-value]


def trapezoid_weights(t: np.ndarray) -> np.ndarray:
    """Weights ``w`` with ``sum(w f) =`` the trapezoidal integral of samples ``f`` over ``t`` [s], (N,)."""
    step = np.diff(t)
    w = np.zeros(len(t))
    w[:-1] += 0.5 * step
    w[1:] += 0.5 * step
    return w


def combine(basis: np.ndarray, c: np.ndarray) -> np.ndarray:
    """``basis @ c`` for c (m,) or (m, K), as an explicit sum (the same bits on any thread count)."""
    c2 = c.reshape(basis.shape[1], -1)
    out = np.zeros((basis.shape[0], c2.shape[1]))
    for j in range(basis.shape[1]):
        out += basis[:, j : j + 1] * c2[j]
    return out


def quadratic(
    dynamics: Sequence[TaskDynamics], bases: Sequence[np.ndarray]
) -> tuple[np.ndarray, np.ndarray, float]:
    """``(G, h, q)`` of the integral of tau3^2, its mean over the mix (module docstring) [N^2 m^2 s]."""
    m = bases[0].shape[1]
    G, h = np.zeros((m, m)), np.zeros(m)
    for d, b, share in zip(dynamics, bases, shares(dynamics), strict=True):
        w = trapezoid_weights(d.base.t) * share
        tau = d.base.tau[:, 2]
        G += np.einsum("n,ni,nj->ij", w, b, b)  # einsum's own loops, no BLAS: the same bits anywhere
        h += np.einsum("n,ni,n->i", w, b, tau)
    return G, h, square_integral(dynamics)


def square_integral(dynamics: Sequence[TaskDynamics]) -> float:
    """``q`` of :func:`quadratic`: the integral of the WB tau3^2 over the mix [N^2 m^2 s]."""
    q = 0.0
    for d, share in zip(dynamics, shares(dynamics), strict=True):
        w = trapezoid_weights(d.base.t) * share
        q += float(np.einsum("n,n,n->", w, d.base.tau[:, 2], d.base.tau[:, 2]))
    return q


def least_squares(dynamics: Sequence[TaskDynamics], bases: Sequence[np.ndarray]) -> np.ndarray:
    """The coefficients minimizing the integral of tau3^2 over the mix, ``-G^-1 h``."""
    G, h, _ = quadratic(dynamics, bases)
    return np.asarray(np.linalg.lstsq(G, -h, rcond=None)[0])


def local_search(
    f: Callable[[np.ndarray], float],
    x0: np.ndarray,
    low: np.ndarray,
    high: np.ndarray,
    xtol: float = 1e-9,
    ftol: float = 1e-12,
    polish_iterations: int = 2000,
) -> tuple[np.ndarray, float, int]:
    """Minimize ``f`` over the box [low, high] from ``x0``: L-BFGS-B, then a Nelder-Mead polish.

    The variables are scaled to [0, 1] (the box), so the tolerances are relative to the box.
    L-BFGS-B (finite-difference gradients) is quick on the smooth ICE; Nelder-Mead copes with
    non-smooth objectives such as a peak torque; ``ftol`` is Nelder-Mead's absolute tolerance on ``f``
    (an ``f`` that is itself the result of a solve needs one above its noise), ``polish_iterations``
    its most steps. Returns
    ``(x, f(x), evaluations)``.
    """
    span = high - low

    def g(z: np.ndarray) -> float:
        return f(low + span * np.clip(z, 0.0, 1.0))

    z0 = np.clip((x0 - low) / span, 0.0, 1.0)
    unit = [(0.0, 1.0)] * len(z0)
    from scipy.optimize import minimize  # on first use: ~0.7 s to import

    a = minimize(g, z0, method="L-BFGS-B", bounds=unit, options={"ftol": 1e-14, "gtol": 1e-10})
    b = minimize(
        g,
        np.clip(a.x, 0.0, 1.0),
        method="Nelder-Mead",
        bounds=unit,
        options={
            "xatol": xtol,
            "fatol": ftol,
            "maxiter": polish_iterations,
            "initial_simplex": _simplex(a.x, 0.02),
        },
    )
    z = b.x if b.fun <= a.fun else a.x
    z = np.clip(z, 0.0, 1.0)
    return low + span * z, float(min(a.fun, b.fun)), int(a.nfev + b.nfev)


def _simplex(z: np.ndarray, size: float) -> np.ndarray:
    """A small simplex around ``z`` inside the unit box."""
    pts = [np.array(z, dtype=float)]
    for i in range(len(z)):
        p = np.array(z, dtype=float)
        p[i] = p[i] + size if p[i] + size <= 1.0 else p[i] - size
        pts.append(p)
    return np.array(pts)
