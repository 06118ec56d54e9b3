"""The designer's fast paths equal their references: LS terms, compiled QP, objectives from a basis."""

import numpy as np
import pytest

from rr4rr_pin.balancing.base import stiffness_for_period
from rr4rr_pin.design import MixEvaluator, TaskMix, TaskSpec, objective
from rr4rr_pin.design.kernels import LSTerms
from rr4rr_pin.design.linear import inner_gradient, ls_bases, qp_2d, solve_qp, spring_rows
from rr4rr_pin.design.packaging import (
    LSBounds,
    attachment_constraints,
    attachment_constraints_jacobian,
    length_range,
    length_range_gradient,
)
from rr4rr_pin.design.search import combine, quadratic, square_integral
from rr4rr_pin.design.torsional import coefficients, ts_bases
from rr4rr_pin.errors import ParameterError
from rr4rr_pin.tasks.metrics import METRICS, Metric

# The fast paths sum the same terms as the references in another order (a compiled loop, vectorized
# reassociation, instead of einsum): rounding only, ~N ulps on sums of ~1e4 samples; 1e-12 relative is ample.
REL = 1e-12
PATHS = [False, True]
BOUNDS = LSBounds()


@pytest.fixture(scope="module")
def dynamics(robot):
    """Two tasks (a stop, a payload, weights): the concatenation over the mix is exercised."""
    mix = TaskMix((TaskSpec("S", 0.4, 0.08, 0.5), TaskSpec("R", 0.4, 0.0, 0.0, weight=0.5)), dt=4e-3)
    return mix.dynamics(robot)


def attachments(n, seed=0):
    """Random attachments in the default box that are attachments (C > 0)."""
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        a = BOUNDS.low + (BOUNDS.high - BOUNDS.low) * rng.random(4)
        if 2.0 * (a[1] * a[2] - a[0] * a[3]) > 0:
            out.append(a)
    return out


def relative(a, b):
    return np.abs(np.asarray(a) - np.asarray(b)).max() / np.abs(np.asarray(b)).max()


def test_ls_terms_give_the_bases_of_the_device_bit_for_bit(dynamics):
    terms = LSTerms.of(dynamics)
    for a in attachments(20):
        for fast, ref in zip(terms.bases(a), ls_bases(dynamics, a), strict=True):
            assert np.array_equal(fast, ref)  # the same operations on the same cosines and sines


@pytest.mark.parametrize("use_numba", PATHS)
def test_ls_terms_give_the_quadratic_of_the_reference(dynamics, use_numba):
    terms = LSTerms.of(dynamics)
    for a in attachments(40, seed=1):
        G_ref, h_ref, _ = quadratic(dynamics, ls_bases(dynamics, a))
        G, h = terms.quadratic(a, use_numba=use_numba)
        assert relative(G, G_ref) < REL and relative(h, h_ref) < REL


@pytest.mark.parametrize("use_numba", PATHS)
def test_ls_terms_refuse_what_is_no_attachment(dynamics, use_numba):
    with pytest.raises(ParameterError, match="C = 2"):
        LSTerms.of(dynamics).quadratic(np.array([0.1, 0.05, 0.05, 0.08]), use_numba=use_numba)


@pytest.mark.parametrize("use_numba", PATHS)
def test_the_compiled_qp_is_the_active_set_enumeration(robot, dynamics, use_numba):
    """Same minimum of the inner QP at random attachments, and the same verdict when none is feasible."""
    q = quadratic(dynamics, ls_bases(dynamics, attachments(1)[0]))[2]
    found = 0
    for a in attachments(60, seed=2):
        G, h, _ = quadratic(dynamics, ls_bases(dynamics, a))
        M, r = spring_rows(a, BOUNDS, robot.params)
        ref, fast = qp_2d(G, h, M, r), solve_qp(G, h, M, r, use_numba=use_numba)
        assert (ref is None) == (fast is None)
        if ref is not None:
            found += 1
            value_ref, value = ref @ G @ ref + 2 * h @ ref + q, fast @ G @ fast + 2 * h @ fast + q
            # Cramer's rule vs LAPACK on the vertices, and a quadratic that is flat at its minimum
            assert abs(value - value_ref) / value_ref < REL
            assert np.all(M @ fast - r >= -1e-9 * (1 + np.abs(r)))  # qp_2d's own feasibility tolerance
    assert found > 20  # most random attachments admit a spring
    infeasible = np.array([[1.0, 0.0], [-1.0, 0.0]]), np.array([1.0, 1.0])  # c1 >= 1 and c1 <= -1
    assert qp_2d(np.eye(2), np.zeros(2), *infeasible) is None
    assert solve_qp(np.eye(2), np.zeros(2), *infeasible, use_numba=use_numba) is None


def test_a_non_finite_quadratic_goes_to_the_reference():
    G = np.full((2, 2), np.nan)
    M, r = np.array([[1.0, 0.0]]), np.array([0.0])
    with pytest.raises(np.linalg.LinAlgError):
        qp_2d(G, np.zeros(2), M, r)
    with pytest.raises(np.linalg.LinAlgError):
        solve_qp(G, np.zeros(2), M, r)


@pytest.fixture
def rms_metric():
    """A metric without ``evaluate_moments``: the written-out path of ``of_basis``."""

    def rms(t, tau, theta_d, tau3):
        return np.sqrt(np.trapezoid(tau3**2, t, axis=0) / (t[-1] - t[0]))

    METRICS["tau3_rms_kernels"] = Metric("tau3_rms_kernels", "N m", "rms tau3", rms)
    yield "tau3_rms_kernels"
    del METRICS["tau3_rms_kernels"]


@pytest.mark.parametrize("numba", ["1", "0"])
@pytest.mark.parametrize("goal", ["ice", "tau3_max", "0.6*ice+0.4*tau3_max"])
def test_objective_of_a_basis_equals_the_written_out_moments(dynamics, monkeypatch, numba, goal):
    """Random attachments and springs (LS), random periods and preloads (TS): of_basis == __call__."""
    monkeypatch.setenv("RR4RR_NUMBA", numba)
    ev = MixEvaluator(dynamics, objective(goal))
    rng = np.random.default_rng(3)
    terms = LSTerms.of(dynamics)
    for a in attachments(5, seed=4):
        c = np.vstack(
            (rng.uniform(10.0, 4000.0, 7), rng.uniform(10.0, 4000.0, 7) * rng.uniform(0.02, 0.4, 7))
        )
        bases = terms.bases(a)
        assert relative(ev.of_basis(bases, c), ev([combine(b, c) for b in bases])) < REL
        assert relative(ev.of_basis(bases, c[:, 0]), ev([combine(b, c[:, :1]) for b in bases])) < REL
    periods = rng.uniform(0.2, 5.0, 30)
    x = np.vstack(
        ([stiffness_for_period(d.params, p) for d, p in zip(dynamics * 15, periods)], rng.uniform(-6, 6, 30))
    )
    c = coefficients(x)
    bases = ts_bases(dynamics)
    assert relative(ev.of_basis(bases, c), ev([combine(b, c) for b in bases])) < REL


def test_objective_of_a_basis_for_a_metric_without_kernel(dynamics, rms_metric):
    ev = MixEvaluator(dynamics, objective(f"ice+{rms_metric}"))
    c = coefficients(np.array([[120.0, 40.0, 300.0], [0.3, -1.0, 2.0]]))
    bases = ts_bases(dynamics)
    assert relative(ev.of_basis(bases, c), ev([combine(b, c) for b in bases])) < REL


def test_a_design_does_not_depend_on_the_callers_blas_threads(robot):
    """The searches run BLAS on one thread: the same design under any thread setting of the caller."""
    from threadpoolctl import threadpool_limits

    from rr4rr_pin.design import optimize_ls

    mix = TaskMix((TaskSpec("S", 0.4, 0.0, 0.5),), dt=4e-3)
    mix.dynamics(robot)
    designs = []
    for threads in (1, 2):
        with threadpool_limits(threads, user_api="blas"):
            designs.append(optimize_ls(mix, "ice", robot=robot, starts=0, refined=1))
    assert designs[0].parameters == designs[1].parameters and designs[0].value == designs[1].value


# Central differences with a step of 1e-6 m: truncation ~(1e-6 / 0.1 m)^2 = 1e-10 relative, rounding
# ~eps |f| / step ~ 1e-10 of the scale; 1e-6 of the largest component leaves a margin of 1e4.
STEP, FD_REL = 1e-6, 1e-6


def central(f, a):
    return np.array([(f(a + STEP * e) - f(a - STEP * e)) / (2 * STEP) for e in np.eye(4)]).T


@pytest.mark.parametrize("use_numba", PATHS)
def test_the_gradient_at_fixed_coefficients_is_the_derivative_of_the_quadratic(dynamics, use_numba):
    terms = LSTerms.of(dynamics)
    q = square_integral(dynamics)
    c = np.array([2000.0, 2000.0 * 0.15])

    def value(x):
        G, h = terms.quadratic(x, use_numba=False)
        return c @ G @ c + 2 * h @ c + q

    for a in attachments(10, seed=5):
        g = terms.gradient(a, c, use_numba=use_numba)
        assert relative(g, central(value, a)) < FD_REL
        assert relative(g, terms.gradient(a, c, use_numba=False)) < REL  # compiled vs numpy: sums only


def test_the_gradient_of_the_inner_minimum_is_its_derivative(robot, dynamics):
    """Envelope theorem with the multipliers of the active rows, at attachments of every active set."""
    terms = LSTerms.of(dynamics)
    q = square_integral(dynamics)

    def solve(x):
        G, h = terms.quadratic(x)
        M, r = spring_rows(x, BOUNDS, robot.params)
        c = solve_qp(G, h, M, r)
        return c, G, h, M, r

    def minimum(x):
        c, G, h, _, _ = solve(x)
        return c @ G @ c + 2 * h @ c + q

    seen = set()
    for a in attachments(40, seed=6):
        c, G, h, M, r = solve(a)
        if c is None:
            continue
        active = tuple(np.nonzero(M @ c - r <= 1e-9 * (1 + np.abs(r)))[0])
        moved = [solve(a + STEP * e) for e in (*np.eye(4), *-np.eye(4))]
        if any(m[0] is None or tuple(np.nonzero(m[3] @ m[0] - m[4] <= 1e-7)[0]) != active for m in moved):
            continue  # the active set changes within the step: no derivative to compare
        seen.add(active)
        g = inner_gradient(terms, a, c, G, h, BOUNDS, robot.params)
        fd = central(minimum, a)
        assert relative(g, fd) < FD_REL
    assert len(seen) >= 2  # one active row and a vertex at least


def test_the_jacobians_of_the_attachment_constraints(robot):
    params = robot.params
    for a in attachments(30, seed=7):
        jac = attachment_constraints_jacobian(a, BOUNDS, params)
        fd = central(lambda x: np.array(list(attachment_constraints(x, BOUNDS, params).values())), a)
        assert np.abs(jac - fd).max() < FD_REL * np.abs(fd).max()
        lengths = central(lambda x: np.array(length_range(x, params.theta3_range)), a)
        assert np.abs(np.array(length_range_gradient(a, params.theta3_range)) - lengths).max() < FD_REL


@pytest.mark.parametrize("a", [[0.0, 0.0, 0.2, 0.0], [0.0, 0.11, 0.2, 0.0], [-0.1, 0.0, 0.0, 0.0]])
def test_the_jacobian_on_a_pivot_is_finite_and_warns_nothing(a):
    """An attachment on a pivot (S2 on O2 or O4, S4 on O4): a subgradient 0, no divide-by-zero warning."""
    import warnings

    from rr4rr_pin import RobotParams

    params = RobotParams()
    a = np.array(a)
    if a[1] == 0.11:
        a[1] = params.l2  # S2 on the upper pivot
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        jac = attachment_constraints_jacobian(a, BOUNDS, params)
    assert np.all(np.isfinite(jac))
