"""The index kernels (compiled and numpy) equal the reference ice_integral and peak, in flat memory."""

import tracemalloc

import numpy as np
import pytest

from rr4rr_pin import jit
from rr4rr_pin.errors import ParameterError
from rr4rr_pin.maps.cell import base_dynamics
from rr4rr_pin.tasks import kernels
from rr4rr_pin.tasks.indexes import ice_integral
from rr4rr_pin.tasks.metrics import METRICS, Metric

# The kernels sum the same terms as the reference in another order (per column instead of einsum over
# the whole matrix): rounding only, ~N ulps at worst on sums of positive terms; 1e-12 relative is ample.
REL = 1e-12
PATHS = [False, True]


def relative(a, b):
    return np.abs(a - b).max() / np.abs(b).max()


def synthetic(n=3000, k=40, seed=0):
    """A task with jumps (instants sampled twice), stops (zero velocity) and many power sign changes."""
    rng = np.random.default_rng(seed)
    t = np.sort(np.concatenate([np.linspace(0.0, 2.0, n - 10), rng.choice(np.linspace(0, 2, n - 10), 10)]))
    theta_d3 = np.sin(7.0 * t) * (np.abs(np.sin(2.0 * t)) > 0.2)
    tau3_wb = 20.0 * np.cos(5.0 * t) + rng.normal(scale=0.5, size=n)
    basis = np.column_stack([np.ones(n), np.sin(3.0 * t), np.cos(t) ** 2])
    coefficients = rng.normal(scale=15.0, size=(3, k))
    tau3 = tau3_wb[:, None] + sum(basis[:, j : j + 1] * coefficients[j] for j in range(3))
    return t, tau3_wb, theta_d3, basis, coefficients, tau3


@pytest.mark.parametrize("use_numba", PATHS)
def test_kernels_equal_the_reference(use_numba):
    t, tau3_wb, theta_d3, basis, coefficients, tau3 = synthetic()
    ref = ice_integral(t, tau3, theta_d3[:, None])
    sign_changes = ((tau3 * theta_d3[:, None] >= 0)[1:] != (tau3 * theta_d3[:, None] >= 0)[:-1]).sum()
    assert sign_changes > 100  # the correction is exercised
    got = kernels.ice_columns(t, tau3_wb, theta_d3, basis, coefficients, use_numba=use_numba)
    assert relative(got, ref) < REL
    peak = kernels.peak_columns(tau3_wb, basis, coefficients, use_numba=use_numba)
    assert relative(peak, np.abs(tau3).max(axis=0)) < REL


@pytest.mark.parametrize("use_numba", PATHS)
@pytest.mark.parametrize("n, k", [(1, 1), (2, 1), (5, 3), (300, 1), (300, 7)])
def test_kernels_on_small_shapes_and_nan_candidates(use_numba, n, k):
    """Every shape the sweep and the designer give (one candidate, one sample), and a NaN candidate.

    A NaN torque is what the reference makes of it: no positive power for ICE, NaN for the peak.
    """
    t, tau3_wb, theta_d3, basis, coefficients, _ = synthetic(n=max(n, 20), k=k, seed=n + k)
    t, tau3_wb, theta_d3, basis = t[:n], tau3_wb[:n], theta_d3[:n], basis[:n]
    coefficients = coefficients.copy()
    coefficients[0, -1] = np.nan if k > 1 else coefficients[0, -1]
    tau3 = tau3_wb[:, None] + sum(basis[:, j : j + 1] * coefficients[j] for j in range(3))
    ice = kernels.ice_columns(t, tau3_wb, theta_d3, basis, coefficients, use_numba=use_numba)
    peak = kernels.peak_columns(tau3_wb, basis, coefficients, use_numba=use_numba)
    ok = np.isfinite(coefficients).all(axis=0)
    assert np.array_equal(np.isnan(peak), ~ok)
    assert np.allclose(ice, ice_integral(t, tau3, theta_d3[:, None]), rtol=REL, atol=0.0)
    assert np.allclose(
        peak[ok], np.maximum(tau3[:, ok].max(axis=0), -tau3[:, ok].min(axis=0)), rtol=REL, atol=0
    )


def test_numpy_path_in_chunks_equals_one_pass(monkeypatch):
    t, tau3_wb, theta_d3, basis, coefficients, tau3 = synthetic(k=25)
    whole = kernels.ice_columns(t, tau3_wb, theta_d3, basis, coefficients, use_numba=False)
    monkeypatch.setattr(kernels, "CHUNK", 3 * len(t))  # 3 columns at a time, a ragged last chunk
    assert len(kernels._chunks(len(t), 25)) == 9
    chunked = kernels.ice_columns(t, tau3_wb, theta_d3, basis, coefficients, use_numba=False)
    assert relative(chunked, whole) < REL  # einsum's summation order depends on the width: rounding only
    assert np.array_equal(
        kernels.peak_columns(tau3_wb, basis, coefficients, use_numba=False), np.abs(tau3).max(axis=0)
    )


def test_numpy_path_memory_is_flat_in_the_number_of_candidates(monkeypatch):
    monkeypatch.setattr(kernels, "CHUNK", 1 << 16)  # 0.5 MB per temporary
    t, tau3_wb, theta_d3, basis, _, _ = synthetic(n=2000)
    coefficients = np.random.default_rng(1).normal(size=(3, 4000))  # N x K x 8 B = 64 MB if written out
    tracemalloc.start()
    kernels.ice_columns(t, tau3_wb, theta_d3, basis, coefficients, use_numba=False)
    kernels.peak_columns(tau3_wb, basis, coefficients, use_numba=False)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 8e6  # a dozen chunk temporaries of 0.5 MB, far below the 64 MB of one N x K array


def test_cell_indexes_equal_the_registry_reference(robot):
    base = base_dynamics(robot, "S", 0.2, 0.9, method="closed_form")
    periods = np.linspace(0.4, 2.2, 19)
    for label in ("WB", "EB", "TS", "LS"):
        got = base.indexes(label, periods)
        cols = base.columns(label, periods)
        tau3 = base.tau[:, 2:3] + cols.moment[:, cols.feasible]
        for name in ("ICE", "tau3_max"):  # the metrics with a fused kernel (others register later)
            ref = METRICS[name].evaluate(base.t, base.tau, base.theta_d, tau3)
            assert relative(got[name][cols.feasible], ref) < REL
            assert np.all(np.isnan(got[name][~cols.feasible]))


def test_the_switch_selects_the_numpy_path(monkeypatch):
    monkeypatch.setenv("RR4RR_NUMBA", "0")
    assert jit.kernel("rr4rr_pin.tasks._compiled", "crank") is None
    assert jit.kernel("rr4rr_pin.tasks._compiled", "crank", use_numba=False) is None
    monkeypatch.setenv("RR4RR_NUMBA", "1")
    assert callable(jit.kernel("rr4rr_pin.tasks._compiled", "crank"))
    with pytest.raises(ImportError, match="pip install numba"):
        jit.kernel("rr4rr_pin.no_such_module", "crank", use_numba=True)


def test_a_metric_without_kernel_gets_the_written_out_torques(robot, monkeypatch):
    base = base_dynamics(robot, "R", 0.0, 0.8, method="closed_form")
    mean_square = Metric(
        "ms3", "N^2 m^2", "mean square tau3", lambda t, tau, thd, tau3: (tau3**2).mean(axis=0)
    )
    monkeypatch.setitem(METRICS, "ms3", mean_square)
    cols = base.columns("LS", [0.8, 1.2])
    got = base.indexes("LS", [0.8, 1.2], ["ms3", "ICE"])
    assert relative(got["ms3"], ((base.tau[:, 2:3] + cols.moment) ** 2).mean(axis=0)) < REL  # mean's order


def test_a_metric_needs_both_parts_of_its_kernel():
    with pytest.raises(
        ParameterError, match="metric 'x': give both prepare and evaluate_moments, or neither"
    ):
        Metric("x", "-", "x", lambda *a: a[0], prepare=lambda *a: None)


@pytest.mark.parametrize("m", [0, 1, 2, 3])
def test_the_two_compiled_layouts_give_the_same_bits(m):
    """Candidates in a vector loop (K >= VECTOR_MIN; m = 2, padded to 2, or general) or one at a time."""
    from rr4rr_pin.tasks import _compiled

    t, tau3_wb, theta_d3, basis, coefficients, _ = synthetic(k=2 * _compiled.VECTOR_MIN)
    args = (np.ascontiguousarray(basis[:, :m]), np.ascontiguousarray(coefficients[:m]))
    ice, peak = _compiled.crank(t, tau3_wb, theta_d3, *args)
    assert np.array_equal(ice, _compiled._ice_by_candidate(t, tau3_wb, theta_d3, *args))
    assert np.array_equal(peak, _compiled._peak_by_candidate(tau3_wb, *args))
    assert np.array_equal(_compiled.peak(tau3_wb, *args), peak)


@pytest.mark.parametrize("use_numba", PATHS)
def test_one_pass_gives_both_indexes(use_numba):
    t, tau3_wb, theta_d3, basis, coefficients, _ = synthetic(k=9)
    ice, peak = kernels.crank_columns(t, tau3_wb, theta_d3, basis, coefficients, use_numba=use_numba)
    assert np.array_equal(
        ice, kernels.ice_columns(t, tau3_wb, theta_d3, basis, coefficients, use_numba=use_numba)
    )
    assert np.array_equal(peak, kernels.peak_columns(tau3_wb, basis, coefficients, use_numba=use_numba))


def test_the_two_metrics_of_a_task_share_one_pass(robot, monkeypatch):
    """ICE and tau3,max of the same candidates: one pass; a single period (a root search) gets its index alone."""
    base = base_dynamics(robot, "S", 0.2, 0.9)
    calls = []
    real = kernels.crank_columns
    monkeypatch.setattr(kernels, "crank_columns", lambda *a, **k: calls.append(1) or real(*a, **k))
    grid = [0.8, 0.9, 1.2, 1.4]
    both = base.indexes("LS", grid)
    assert len(calls) == 1
    alone = {name: base.indexes("LS", [0.9], [name])[name][0] for name in ("tau3_max", "ICE")}
    assert len(calls) == 1  # one candidate: the index asked for, by its own kernel
    for name, value in alone.items():
        assert value == both[name][1], name  # the same operations in the same order: the same bits


def test_the_shared_pass_is_keyed_by_values_and_hands_out_copies(robot):
    """New velocities or times for the same torques, a basis changed in place, a result written to:
    each gets what a fresh computation gives (the memo never answers for other samples)."""
    base = base_dynamics(robot, "S", 0.2, 0.9)
    basis, coefficients, _, _ = base.moments("LS", [0.8, 0.9, 1.2, 1.4])
    ice, peak = METRICS["ICE"], METRICS["tau3_max"]

    def fresh(t, tau, theta_d, b):
        return kernels.crank_columns(t, tau[:, 2], theta_d[:, 2], b, coefficients)

    state = ice.prepare(base.t, base.tau, base.theta_d)
    first = ice.evaluate_moments(state, basis, coefficients)
    slower = base.theta_d * 0.5
    other = ice.prepare(base.t, base.tau, slower)
    assert np.array_equal(
        ice.evaluate_moments(other, basis, coefficients), other[0] + fresh(base.t, base.tau, slower, basis)[0]
    )
    changed = basis.copy()
    crank = peak.prepare(base.t, base.tau, base.theta_d)
    crank(changed, coefficients)
    changed *= 2.0  # in place, after the memo saw it
    assert np.array_equal(crank(changed, coefficients)[1], fresh(base.t, base.tau, base.theta_d, changed)[1])
    got = peak.evaluate_moments(crank, basis, coefficients)
    got[:] = 0.0  # a caller writing to its result
    assert np.array_equal(
        peak.evaluate_moments(crank, basis, coefficients), fresh(base.t, base.tau, base.theta_d, basis)[1]
    )
    assert np.array_equal(ice.evaluate_moments(state, basis, coefficients), first)


@pytest.mark.parametrize("n", [1, 2, 3, 4, 31, 300, 301])
def test_the_pair_kernel_gives_the_bits_of_one_candidate_at_a_time(n):
    """Two samples a pass (any count, odd or even), NaN and infinite torques, zero and signed-zero speeds:
    the ICE and the peak of each candidate are those of the per-candidate loops, bit for bit."""
    from rr4rr_pin.tasks import _compiled

    t, tau3_wb, theta_d3, basis, coefficients, _ = synthetic(n=max(n, 20), k=2 * _compiled.VECTOR_MIN + 3)
    t, tau3_wb, theta_d3 = t[:n], tau3_wb[:n].copy(), theta_d3[:n].copy()
    basis = np.ascontiguousarray(basis[:n, :2])
    coefficients = np.ascontiguousarray(coefficients[:2])
    theta_d3[::7] = -0.0
    coefficients[0, 1] = np.nan  # a NaN torque at every sample
    coefficients[1, 2] = np.inf  # an infinite one
    tau3_wb[n // 2] = np.nan  # one sample NaN for every candidate
    for wb in (tau3_wb, np.nan_to_num(tau3_wb)):
        ice, peak = _compiled.crank(t, wb, theta_d3, basis, coefficients)
        for got, ref in (
            (ice, _compiled._ice_by_candidate(t, wb, theta_d3, basis, coefficients)),
            (peak, _compiled._peak_by_candidate(wb, basis, coefficients)),
        ):
            number = ~np.isnan(ref)  # a NaN's sign and payload are the compiler's
            assert np.array_equal(np.isnan(got), ~number)
            assert np.array_equal(got[number].view(np.int64), ref[number].view(np.int64))  # -0.0 too
