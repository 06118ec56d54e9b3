"""The readings of Section 9 (rr4rr_pin.paper.readings): each index, task and model change on its own."""

import math
from dataclasses import replace

import numpy as np
import pytest
from test_closed_form import printed_tau1, random_states

from rr4rr_pin.balancing import LinearSpring
from rr4rr_pin.balancing.natural_motion import free_vibration
from rr4rr_pin.maps.sweep import sweep
from rr4rr_pin.paper.alternatives import bus_gated, eq48, positive_work, strict_power, ungated, weighted_eq48
from rr4rr_pin.paper.readings import (
    QUOTED_T_VERT,
    QUOTES,
    READINGS,
    Setting,
    crank_moment,
    eq29_as_printed_offset,
    quote_value,
    scenario,
    tuned_spring,
)
from rr4rr_pin.paper.values import PAPER
from rr4rr_pin.robot.closed_form import torques
from rr4rr_pin.robot.params import RobotParams
from rr4rr_pin.tasks.indexes import ice_integral

P = RobotParams()


@pytest.fixture(scope="module")
def resonance():
    """The design maps' resonance section at the fastest motion (the package's Fig. 19)."""
    return sweep(
        P, T_n=np.array([0.4, 0.5]), T_vert=np.array([QUOTED_T_VERT, 0.5]), executor="serial", progress=False
    )["resonance"].sel(T_vert=QUOTED_T_VERT)


@pytest.mark.parametrize("quote", QUOTES, ids=lambda q: q.key)
def test_the_package_setting_is_the_design_maps_resonance_section(resonance, quote):
    for spring in (quote.spring, quote.other):
        expected = float(
            resonance.sel(
                trajectory=quote.trajectory, stop_ratio=quote.stop_ratio, spring=spring, index=quote.index
            )
        )
        assert quote_value(Setting(), quote, spring=spring) == pytest.approx(expected, rel=1e-9, abs=1e-9)


def test_strict_power_removes_exactly_the_torque_held_in_the_stops():
    """sigma = [P > 0]: Eq. (48) minus tau^2 T_stop of every joint over every stop (tau is constant there)."""
    run = scenario(Setting(), "S", 0.2, 0.5)
    tr = run.trajectory
    stops = ~tr.moving
    held = 0.0
    for phase in np.unique(tr.phase[stops]):
        rows = stops & (tr.phase == phase)
        t = tr.t[rows]
        assert np.ptp(run.tau[rows], axis=0).max() < 1e-9  # at rest: a constant torque
        held += float((run.tau[rows][0] ** 2).sum() * (t[-1] - t[0]))
    assert eq48(tr.t, run.tau, tr.theta_d) - strict_power(tr.t, run.tau, tr.theta_d) == pytest.approx(
        held, rel=1e-9
    )
    moving = scenario(Setting(), "S", 0.0, 0.5)
    args = (moving.trajectory.t, moving.tau, moving.trajectory.theta_d)
    assert strict_power(*args) == eq48(*args)  # no stops: no step of zero power at both ends


def test_the_other_indexes_on_motions_with_known_integrals():
    t = np.linspace(0.0, 2 * math.pi, 20001)
    tau = np.column_stack([np.full_like(t, 2.0), np.zeros_like(t), np.zeros_like(t), np.zeros_like(t)])
    rate = np.column_stack([np.sin(t), np.zeros_like(t), np.zeros_like(t), np.zeros_like(t)])
    assert positive_work(t, tau, rate) == pytest.approx(4.0, rel=1e-6)  # 2 * int max(sin, 0) = 2 * 2
    assert ungated(t, tau, rate) == pytest.approx(8 * math.pi, rel=1e-12)  # int 2^2 over 2 pi
    assert eq48(t, tau, rate) == pytest.approx(4 * math.pi, rel=1e-6)  # half the time driving
    assert bus_gated(t, tau, rate) == pytest.approx(eq48(t, tau, rate), rel=1e-9)  # one joint: its own sigma
    assert weighted_eq48(1.0)(t, tau, rate) == eq48(t, tau, rate)
    assert weighted_eq48(3.0)(t, tau, rate) == pytest.approx(3 * eq48(t, tau, rate), rel=1e-12)  # all on J1


def test_the_printed_eq29_offset_is_the_printed_formula(robot):
    q, qd, qdd = random_states(P, 300, seed=5)
    printed = printed_tau1(P, q, qd, qdd)
    assert (
        np.abs(torques(P, q, qd, qdd)[:, 0] + eq29_as_printed_offset(P, q, qd, qdd) - printed).max() < 1e-10
    )


def test_a_sinusoidal_theta3_keeps_the_extremes_and_its_derivatives_are_consistent():
    base = scenario(Setting(), "S", 0.0, 1.0).trajectory
    sine = scenario(Setting(sine_theta3=True), "S", 0.0, 1.0).trajectory
    assert sine.theta[:, 2].min() == pytest.approx(base.theta[:, 2].min(), abs=1e-12)
    assert sine.theta[:, 2].max() == pytest.approx(base.theta[:, 2].max(), abs=1e-12)
    np.testing.assert_array_equal(sine.theta[:, :2], base.theta[:, :2])
    keep = np.diff(sine.t) > 0
    slope = np.diff(sine.theta[:, 2])[keep] / np.diff(sine.t)[keep]
    middle = 0.5 * (sine.theta_d[1:, 2] + sine.theta_d[:-1, 2])[keep]
    assert np.abs(slope - middle).max() < 1e-5 * np.abs(middle).max()
    assert np.abs(sine.theta[:, 2] - base.theta[:, 2]).max() > 1e-3  # a different law


def test_an_ls_that_can_only_pull_goes_slack_where_the_tuned_one_pushes():
    """At T_n = 0.4 s the LS pushes over part of the stroke (l_und longer than the spring there)."""
    run = scenario(Setting(pull_only=True), "S", 0.0, QUOTED_T_VERT)
    theta3 = run.trajectory.theta[:, 2]
    ls = LinearSpring.tuned(P, QUOTED_T_VERT)
    pushing = ls.tension(theta3) < 0
    assert pushing.any() and not pushing.all()
    assert ls.l_und > ls.length(theta3).min()
    moment = crank_moment(Setting(pull_only=True), ls, theta3)
    assert np.all(moment[pushing] == 0.0)
    np.testing.assert_array_equal(moment[~pushing], ls.torque(P, theta3)[~pushing])
    np.testing.assert_array_equal(crank_moment(Setting(), ls, theta3), ls.torque(P, theta3))


def test_a_nonlinear_tuning_returns_after_the_natural_period():
    amplitude = math.radians(11.5)
    for label in ("TS", "LS"):
        spring = tuned_spring(Setting(nonlinear_period=True), label, 0.8, amplitude)
        response = free_vibration(P, spring, amplitude, periods=1.3, model="nonlinear", samples=2)
        assert response.period == pytest.approx(0.8, abs=1e-7)
        assert tuned_spring(Setting(), label, 0.8, amplitude) != spring  # the linear tuning differs


def test_the_fitted_j12_weight_meets_the_r_value_by_construction():
    reading = next(r for r in READINGS if r.key == "j12_weight")
    setting, note = reading.build(P)
    assert quote_value(setting, QUOTES[0]) == pytest.approx(PAPER[QUOTES[0].key].value, abs=1e-9)
    # the shares of J1 and J2 scale: the weighted index is Eq. (48) plus (weight - 1) times them
    run = scenario(Setting(), "R", 0.0, QUOTED_T_VERT)
    tr = run.trajectory
    shares = ice_integral(tr.t, run.tau, tr.theta_d)
    weight = 1 + (setting.ice(tr.t, run.tau, tr.theta_d) - shares.sum()) / shares[:2].sum()
    assert note == f"fitted weight {weight:.3f}"
    assert 2.0 < weight < 2.6  # "about 2.3x larger" (issue 23's independent estimate)


def test_every_reading_builds_a_setting_and_the_keys_are_unique():
    assert len({r.key for r in READINGS}) == len(READINGS)
    assert READINGS[0].kind == "package" and READINGS[0].build(P)[0] == Setting()
    kinds = {"package", "tuning", "task", "model", "index", "normalization"}
    for r in READINGS:
        setting, _ = r.build(P)
        assert isinstance(setting, Setting) and r.kind in kinds
        assert replace(setting) == setting


def test_a_movement_in_one_period_halves_r_s_moves_and_leaves_s_alone():
    """The registry's moves per stop: S has one (unchanged), R's C B_i C two (each T_vert / 2)."""
    from rr4rr_pin.paper.readings import task
    from rr4rr_pin.tasks.spec import TaskSpec

    one = Setting(movement_in_one_period=True)
    np.testing.assert_array_equal(task(one, "S", 0.2, 0.5).theta, task(Setting(), "S", 0.2, 0.5).theta)
    expected = TaskSpec("R", 0.25, 0.1, name="R").sample(P, 1e-3)
    got = task(one, "R", 0.2, 0.5)
    np.testing.assert_array_equal(got.t, expected.t)
    np.testing.assert_array_equal(got.theta, expected.theta)
