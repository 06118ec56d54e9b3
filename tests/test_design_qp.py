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


def test_a_degenerate_start_with_an_equality_pair_and_badly_scaled_rows_converges():
    """A case of the chain designer (a fixed rest angle: two opposite rows; rows 2000 times H's scale;
    a stiffness bound active at the start) that cycled before the rows were normalized."""
    H = np.array(
        [
            [2.0, -1.409048440495512, 1.231337689914889, 0.06131810485927821],
            [-1.409048440495512, 0.9957632375205696, -0.8673368850480224, -0.03792265072737363],
            [1.231337689914889, -0.8673368850480223, 0.7648370543296686, 0.036274583921832415],
            [0.06131810485927821, -0.037922650727373636, 0.036274583921832415, 0.026547503449526316],
        ]
    )
    g = np.array([-0.00404210425750935, 0.003365364041109685, -0.002958130802523229, 0.0026611071783801316])
    A = np.array(
        [
            [-2000.0, 0.0, 0.0, 0.0],
            [2000.0, 0.0, 0.0, 0.0],
            [0.0, -600.0, 0.0, 0.0],
            [-600.0, 600.0, 0.0, 0.0],
            [0.0, 0.0, -20.0, 0.0],
            [0.0, 0.0, 20.0, 0.0],
            [0.0, 0.0, 4.0, -4.0],
            [0.0, 0.0, -4.0, 4.0],
        ]
    )
    b = np.array([-10.0, 2000.0, 0.0, 0.0, -0.01, 20.0, 0.0, 0.0])
    x0 = np.array([0.0049999999999999906, 0.004150096572386333, 0.0004999999999999341, 0.0005000000000002236])
    x = active_set_qp(H, g, A, b, x0)
    assert np.all(A @ x <= b + 1e-9)
    ref = minimize(
        lambda y: 0.5 * y @ H @ y + g @ y,
        x0,
        jac=lambda y: H @ y + g,
        method="trust-constr",
        constraints=[LinearConstraint(A, -np.inf, b)],
        options={"gtol": 1e-12, "xtol": 1e-14},
    )
    assert 0.5 * x @ H @ x + g @ x <= 0.5 * ref.x @ H @ ref.x + g @ ref.x + 1e-15
