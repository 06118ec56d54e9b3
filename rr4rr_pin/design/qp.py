r"""A small dense convex quadratic program, solved exactly by the primal active-set method.

.. math::

    \min_x \tfrac12 x^T H x + g^T x \quad \text{s.t.} \quad A x \le b

with :math:`H` symmetric positive semi-definite and a few variables (the
coefficients of a spring design, 2 per element). The primal active-set method
(Nocedal & Wright, *Numerical Optimization*, Algorithm 16.3) walks from a
feasible point along equality-constrained steps (one KKT solve each), adding a
blocking constraint or dropping one whose multiplier is negative, and stops at
a point where the KKT conditions hold: the exact minimum in finitely many
steps, to rounding. ``tests/test_design_qp.py`` checks it against SciPy's
``trust-constr`` and the KKT conditions on random problems.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError

#: Most active-set iterations (each adds or drops one constraint).
MAX_ITERATIONS = 200
#: A step that would lower the objective by less than this part of its scale is no step [-] (rounding).
STEP_TOL = 1e-14


def active_set_qp(
    H: np.ndarray, g: np.ndarray, A: np.ndarray, b: np.ndarray, x0: np.ndarray, tol: float = 1e-12
) -> np.ndarray:
    """The minimizer of ``x^T H x / 2 + g^T x`` with ``A x <= b``, from a feasible ``x0``.

    Args:
        H: (n, n) symmetric positive semi-definite (a singular H is handled by minimum-norm steps).
        g: (n,).
        A: (r, n) constraint rows.
        b: (r,).
        x0: (n,) with ``A x0 <= b`` (to ``tol`` of the scale of ``b``).
        tol: relative tolerance of the stationarity, the step and the constraints [-].

    Raises:
        ParameterError: ``x0`` infeasible, or no convergence in :data:`MAX_ITERATIONS` steps.
    """
    x = np.array(x0, dtype=float)
    norms = np.linalg.norm(A, axis=1).clip(min=1e-300)
    A, b = A / norms[:, None], b / norms  # unit rows: the same set, a better conditioned KKT system
    scale = max(1.0, float(np.abs(b).max(initial=0.0)))
    slack = b - A @ x
    if np.any(slack < -tol * scale):
        i = int(np.argmin(slack))
        raise ParameterError(f"the QP's start is infeasible: row {i} exceeds its bound by {-slack[i]:.3g}")
    n = len(x)
    active = [int(i) for i in np.flatnonzero(np.abs(slack) <= tol * scale)]
    active = _independent(A, active)
    hscale = max(1.0, float(np.abs(H).max(initial=0.0)))
    for _ in range(MAX_ITERATIONS):
        grad = H @ x + g
        p, lam = _kkt(H, grad, A[active], n)
        ray = _descent_ray(H, grad, A[active], tol * hscale)
        if ray is not None:  # the model is linear and decreasing along a ray: walk to the first bound
            p = ray
        else:
            gain = -(grad @ p + 0.5 * p @ H @ p)  # what the step would lower the objective by
            level = abs(0.5 * x @ H @ x + g @ x) + float(np.abs(grad) @ np.abs(x)) + 1e-300
            if np.linalg.norm(p) <= tol * max(1.0, float(np.linalg.norm(x))) or gain <= STEP_TOL * level:
                if not active or lam.min() >= -tol * hscale:
                    return x
                active.pop(int(np.argmin(lam)))  # a constraint that holds the point back: drop it
                continue
        ap = A @ p
        alpha, block = (np.inf if ray is not None else 1.0), None
        rising = ap > tol * np.abs(A).max(axis=1).clip(min=1e-300) * np.linalg.norm(p)
        for i in (int(r) for r in np.flatnonzero(rising)):
            if i in active:
                continue
            step = (b[i] - A[i] @ x) / ap[i]
            if step < alpha:
                alpha, block = max(step, 0.0), i
        if ray is not None and block is None:
            raise ParameterError("the QP is unbounded: the objective decreases without end along a ray")
        x = x + alpha * p
        if block is not None:
            grown = _independent(A, [*active, block])
            if len(grown) == len(active) and alpha == 0.0:  # blocked by a row the active ones imply
                if not active or lam.min() >= -tol * hscale:
                    return x
                active.pop(int(np.argmin(lam)))
                continue
            active = grown
    raise ParameterError(f"the QP did not converge in {MAX_ITERATIONS} active-set steps")


def _kkt(H: np.ndarray, grad: np.ndarray, Aw: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """The step ``p`` on ``Aw p = 0`` and the multipliers ``lam``: ``H p + Aw^T lam = -grad``."""
    k = len(Aw)
    kkt = np.zeros((n + k, n + k))
    kkt[:n, :n] = H
    kkt[:n, n:] = Aw.T
    kkt[n:, :n] = Aw
    rhs = np.concatenate((-grad, np.zeros(k)))
    sol = np.linalg.lstsq(kkt, rhs, rcond=None)[0]
    return sol[:n], sol[n:]


def _descent_ray(H: np.ndarray, grad: np.ndarray, Aw: np.ndarray, tol: float) -> np.ndarray | None:
    """A direction ``d``: ``H d = 0``, ``Aw d = 0``, ``grad . d < 0`` (the model falls along it), or None."""
    stacked = np.vstack((H, Aw)) if len(Aw) else H
    _, sv, vt = np.linalg.svd(stacked)
    rank = int(np.sum(sv > tol * max(1.0, float(sv.max(initial=0.0)))))
    null = vt[rank:]
    if not len(null):
        return None
    d = -null.T @ (null @ grad)
    if np.linalg.norm(d) <= tol * max(1.0, float(np.linalg.norm(grad))):
        return None
    return d


def _independent(A: np.ndarray, rows: list[int]) -> list[int]:
    """The rows kept in order, dropping any that is a combination of those before it (degenerate corners)."""
    kept: list[int] = []
    for r in rows:
        trial = A[[*kept, r]]
        if np.linalg.matrix_rank(trial) == len(kept) + 1:
            kept.append(r)
    return kept
