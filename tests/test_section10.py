"""Section 10 under a reading (rr4rr_pin.paper.section10), and the account of Fig. 20b's LS peak."""

import pytest

from rr4rr_pin import Robot
from rr4rr_pin.paper.errata import ERRATA
from rr4rr_pin.paper.readings import Setting
from rr4rr_pin.paper.roundings import prints_as
from rr4rr_pin.paper.section10 import fig20, fig20_account, printed_springs, section10_springs
from rr4rr_pin.paper.studies import payload_study
from rr4rr_pin.paper.values import PAPER


@pytest.fixture(scope="module")
def accounts():
    return {a.key: a for a in fig20_account("fig20b.ls_vs_eb_pct")}


def test_the_closed_form_fig20_is_the_pinocchio_payload_study():
    pinocchio = {e.id: e.computed for e in payload_study(Robot()).entries}
    for key, value in fig20(Setting()).items():
        assert value == pytest.approx(pinocchio[key], abs=1e-9), key


def test_fig20b_ls_is_the_value_of_the_printed_springs(accounts):
    printed = PAPER["fig20b.ls_vs_eb_pct"].value
    assert not prints_as(accounts["package"].value, printed)  # -66.47: the tuned springs
    assert prints_as(accounts["printed_springs"].value, printed)  # -66.55: the printed, rounded ones
    springs = printed_springs(Setting().params)
    assert (
        springs["LS"].l_und == PAPER["sec10.l_und"].value and springs["TS"].k_ts == PAPER["sec10.k_ts"].value
    )
    assert fig20(Setting(), springs)["fig20b.ls_vs_eb_pct"] == accounts["printed_springs"].value
    for key in ("printed_T_n0", "step_0.1ms", "pull_only"):  # none of these prints it
        assert not prints_as(accounts[key].value, printed), key


def test_the_period_that_would_print_it(accounts):
    for key in ("T_n0", "T_n0_rounded"):
        a = accounts[key]
        assert fig20(Setting(), T_n0=a.setting)["fig20b.ls_vs_eb_pct"] == pytest.approx(a.value, abs=1e-3)
    tuned = section10_springs(Setting())["LS"]
    from rr4rr_pin.balancing.natural_motion import unloaded_period

    # shorter than the computed (and printed) T_n0 = 0.9340 s
    assert accounts["T_n0_rounded"].setting < unloaded_period(Setting().params.with_payload(1.0), tuned)


def test_the_errata_state_the_computed_account(accounts):
    text = next(e for e in ERRATA if e.where.startswith("Section 10 and Fig. 20b")).evidence
    assert f"{accounts['printed_springs'].value:.3f}" in text
    assert f"{accounts['printed_T_n0'].value:.3f}" in text
    assert f"{accounts['T_n0_rounded'].setting:.5f}" in text
    other = fig20(Setting(), printed_springs(Setting().params))
    assert f"{other['fig20a.ls_vs_eb_pct']:.2f}" in text and f"{other['fig20b.ts_vs_eb_pct']:.2f}" in text
