"""The optimal coil spring and attachment: constraints hold, brute force finds nothing better, QP exact."""

import numpy as np
import pytest

from rr4rr_pin import LinearSpring, ParameterError, simulate
from rr4rr_pin.design import MixEvaluator, TaskMix, TaskSpec, objective
from rr4rr_pin.design.linear import ls_bases, optimize_ls, qp_2d, spring_rows
from rr4rr_pin.design.packaging import COORDINATES, LSBounds, all_constraints, length_range
from rr4rr_pin.design.search import combine, quadratic

TASK = TaskSpec("S", 0.55, 0.3 * 0.55, 0.5)


@pytest.fixture(scope="module")
def mix():
    return TaskMix((TASK,))


@pytest.fixture(scope="module")
def design(robot, mix):
    return optimize_ls(mix, "ice", robot=robot)


def _attachment(design):
    return np.array([design.parameters[n] for n in COORDINATES])


def test_every_constraint_holds_at_the_design(robot, design):
    p = design.parameters
    slack = all_constraints(_attachment(design), p["k_ls"], p["l_und"], LSBounds(), robot.params)
    # SLSQP meets active constraints to its tolerance: 1e-9 of each constraint's scale (1 m, 600 N, 2e4 N/m)
    assert (
        min(
            v / (600.0 if n == "max force" else 2e4 if n.startswith("k_ls") else 1.0)
            for n, v in slack.items()
        )
        > -1e-9
    )
    design.device.check_fits(robot.params)
    assert set(design.active) == {
        n for n, v in slack.items() if v <= 1e-6 * (600.0 if n == "max force" else 1.0)
    }
    assert "max force" in design.active  # with the default 600 N the force limit binds
    assert design.extra["force_range"][1] == pytest.approx(600.0, rel=1e-9)  # SLSQP's constraint tolerance


def test_the_design_is_the_spring_simulate_sees(robot, design):
    result = simulate(robot, TASK.sample(robot.params), design.device)
    assert design.value == pytest.approx(result.ice, rel=1e-9)  # basis product vs Pinocchio force elements


def test_the_design_beats_eb_and_the_tuned_spring(design):
    assert design.value < design.references["EB"] < design.references["tuned"]
    assert design.grid_gap >= -1e-12  # no other start ended lower (up to rounding of equal optima)


RELAXED = LSBounds(max_force=3000.0, max_stretch=3.0)


def test_brute_force_over_the_spring_at_the_optimal_attachment(robot, mix):
    """Fix the attachment, grid (k_ls, l_und) over the feasible set: nothing beats the design.

    With the default bounds the force, stretch and slack limits pin (k_ls, l_und) to one point at
    the optimal attachment; relaxed bounds leave a 2-D feasible set for the grid to search.
    """
    design = optimize_ls(mix, "ice", robot=robot, bounds=RELAXED, starts=2, refined=1)
    dyn = mix.dynamics(robot)
    a = _attachment(design)
    k0, l0 = design.parameters["k_ls"], design.parameters["l_und"]
    kk, ll = np.meshgrid(np.linspace(0.5 * k0, 1.5 * k0, 61), np.linspace(0.5 * l0, 1.5 * l0, 61))
    k, lu = kk.ravel(), ll.ravel()
    bounds = RELAXED
    feasible = np.array(
        [min(all_constraints(a, ki, li, bounds, robot.params).values()) >= 0 for ki, li in zip(k, lu)]
    )
    values = MixEvaluator(dyn, objective("ice"))(
        [combine(b, np.vstack((k, k * lu))) for b in ls_bases(dyn, a)]
    )
    assert feasible.sum() > 10
    assert values[feasible].min() >= design.value * (1 - 1e-9)  # SLSQP's ftol 1e-12 on a scaled objective


def test_the_inner_qp_is_exact(robot, mix):
    """The 2-D QP by active sets equals a brute-force minimum of the same quadratic over its feasible set."""
    dyn = mix.dynamics(robot)
    a = np.array([0.13, 0.15, 0.39, 0.07])  # the paper's attachment cannot stay within max_stretch
    G, h, q = quadratic(dyn, ls_bases(dyn, a))
    M, r = spring_rows(a, LSBounds(), robot.params)
    c = qp_2d(G, h, M, r)
    assert c is not None and np.all(M @ c - r >= -1e-9 * (1 + np.abs(r)))
    best = c @ G @ c + 2 * h @ c + q
    k = np.linspace(10, 3000, 400)
    lu = np.linspace(0.02, 0.5, 400)
    kk, ll = np.meshgrid(k, lu)
    cc = np.vstack((kk.ravel(), (kk * ll).ravel()))
    ok = np.all(M @ cc - r[:, None] >= 0, axis=0)
    values = np.einsum("ik,ij,jk->k", cc, G, cc) + 2 * h @ cc + q
    assert values[ok].min() >= best * (1 - 1e-12)  # the exact minimum: rounding only
    assert values[ok].min() <= best * 1.01  # and the grid comes close to it (a fine grid)


def test_qp_2d_on_a_textbook_case():
    """min (c1 - 2)^2 + (c2 - 2)^2 s.t. c1 + c2 <= 1, c >= 0: at (0.5, 0.5)."""
    M = np.array([[-1.0, -1.0], [1.0, 0.0], [0.0, 1.0]])
    c = qp_2d(np.eye(2), np.array([-2.0, -2.0]), M, np.array([-1.0, 0.0, 0.0]))
    assert np.allclose(c, [0.5, 0.5], rtol=0, atol=1e-15)


def test_length_range_is_exact(robot):
    a = np.array([0.0667, 0.36, 0.35, 0.05])
    lo, hi = length_range(a, robot.params.theta3_range)
    dense = LinearSpring(1.0, 0.0).length(np.linspace(*robot.params.theta3_range, 200001))
    assert lo <= dense.min() and hi >= dense.max()
    assert lo == pytest.approx(dense.min(), rel=1e-9) and hi == pytest.approx(
        dense.max(), rel=1e-9
    )  # grid step


def test_bad_bounds_are_refused():
    with pytest.raises(
        ParameterError, match=r"xS4 must be a \(low, high\) pair with low < high, got \(0.3, 0.2\)"
    ):
        LSBounds(xS4=(0.3, 0.2))
    with pytest.raises(
        ParameterError, match=r"max_force must be a finite number in \(0, 1e\+07\] N, got 0.0"
    ):
        LSBounds(max_force=0.0)
    with pytest.raises(ParameterError, match=r"\[ls\]: unknown key\(s\) \['x'\]"):
        LSBounds.from_dict({"x": 1.0})


def test_impossible_packaging_is_reported(robot, mix):
    with pytest.raises(ParameterError, match="no attachment satisfies the packaging bounds"):
        optimize_ls(mix, robot=robot, bounds=LSBounds(length=(0.7, 0.8)), starts=2, refined=1)


def test_bounds_that_exclude_the_paper_attachment(robot, mix):
    """A box away from the paper's attachment: the design lies in it and obeys every constraint."""
    bounds = LSBounds(xS2=(0.08, 0.15), zS2=(0.05, 0.2), xS4=(0.2, 0.45), zS4=(0.0, 0.08))
    d = optimize_ls(mix, "ice", robot=robot, bounds=bounds, starts=2, refined=1)
    a = _attachment(d)
    assert np.all(a >= bounds.low - 1e-12) and np.all(a <= bounds.high + 1e-12)  # SLSQP keeps its box
    slack = all_constraints(a, d.parameters["k_ls"], d.parameters["l_und"], bounds, robot.params)
    assert (
        min(
            v / (600.0 if n == "max force" else 2e4 if n.startswith("k_ls") else 1.0)
            for n, v in slack.items()
        )
        > -1e-9
    )
    assert d.value < d.references["EB"]
