"""The small convex QP of the chain designer: exact, against SciPy and the KKT conditions."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import LinearConstraint, minimize

from rr4rr_pin.design.qp import active_set_qp
from rr4rr_pin.errors import ParameterError


def _problem(rng, n, rows, singular=False):
    m = rng.normal(size=(n, n))
    H = m @ m.T + (0.0 if singular else 0.1) * np.eye(n)
    if singular:
        H[:, 0] = H[0, :] = 0.0  # a variable the objective does not see
    g = rng.normal(size=n) * 3
    A = rng.normal(size=(rows, n))
    b = rng.uniform(0.1, 1.0, size=rows)  # x = 0 is strictly feasible
    return H, g, A, b


@pytest.mark.parametrize("seed", range(30))
def test_the_qp_meets_the_kkt_conditions_and_scipy_does_no_better(seed):
    rng = np.random.default_rng(seed)
    n, rows = int(rng.integers(1, 7)), int(rng.integers(1, 12))
    H, g, A, b = _problem(rng, n, rows, singular=seed % 5 == 0 and n > 1)
    if seed % 5 == 0 and n > 1:
        A = np.vstack((A, np.eye(n)[:1], -np.eye(n)[:1]))  # bound the variable H does not see
        b = np.concatenate((b, [1.0, 1.0]))
    x = active_set_qp(H, g, A, b, np.zeros(n))
    assert np.all(A @ x <= b + 1e-10)

    def f(y):
        return 0.5 * y @ H @ y + g @ y

    ref = minimize(
        f,
        np.zeros(n),
        jac=lambda y: H @ y + g,
        method="trust-constr",
        constraints=[LinearConstraint(A, -np.inf, b)],
        options={"gtol": 1e-12, "xtol": 1e-14},
    )
    assert f(x) <= f(ref.x) + 1e-9 * max(1.0, abs(f(ref.x)))
    active = np.abs(A @ x - b) <= 1e-9
    lam = np.linalg.lstsq(A[active].T, -(H @ x + g), rcond=None)[0] if active.any() else np.zeros(0)
    assert np.all(lam >= -1e-8)  # multipliers of the active constraints >= 0
    residual = H @ x + g + (A[active].T @ lam if active.any() else 0.0)
    assert np.linalg.norm(residual) <= 1e-8 * max(1.0, np.linalg.norm(g))


def test_an_infeasible_start_is_refused():
    with pytest.raises(ParameterError, match="infeasible: row 0 exceeds its bound by 1"):
        active_set_qp(np.eye(1), np.zeros(1), np.ones((1, 1)), np.zeros(1), np.ones(1))
