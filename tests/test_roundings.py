"""Last printed digits (rr4rr_pin.paper.roundings): every misprinted percentage says why."""

import pytest

from rr4rr_pin import Robot
from rr4rr_pin.paper.errata import ERRATA
from rr4rr_pin.paper.results import compared
from rr4rr_pin.paper.roundings import decimals, derived_note, half_digit, misprinted, prints_as, ratio_pct
from rr4rr_pin.paper.studies import natural_motion_study, payload_study


def test_digits_of_printed_values():
    assert decimals(-66.6) == 1 and decimals(0.03) == 2 and decimals(-51.0) == 0 and decimals(1.1561) == 4
    assert half_digit(-51.0) == 0.5 and half_digit(-0.5) == pytest.approx(0.05)
    assert prints_as(-66.554, -66.6) and not prints_as(-66.54, -66.6) and prints_as(-8.755, -8.75)


def test_a_note_only_where_the_paper_s_own_rounded_values_give_its_digits():
    entry = compared("table1.ts.period_pct.5", 0.0425)  # ours: 0.04; the paper's: 0.03
    assert misprinted(entry)
    noted = derived_note(entry, "table1.ts.period_s.5", "sec5.T_n", "periods")
    assert "1.1565 / 1.1561" in noted.note and noted.status == "ok"
    assert ratio_pct("table1.ts.period_s.5", "sec5.T_n") == pytest.approx(100 * (1.1565 / 1.1561 - 1))
    same = compared("table1.ts.period_pct.5", 0.031)
    assert derived_note(same, "table1.ts.period_s.5", "sec5.T_n", "periods") is same  # prints 0.03 already
    wrong = compared("table1.ts.peak_pct.1", 0.4232)  # the paper's 1.0042 gives 0.42, not its 0.33
    assert derived_note(wrong, "table1.ts.peak_deg.1", 1.0, "peak") is wrong


@pytest.fixture(scope="module")
def entries():
    robot = Robot()
    return natural_motion_study(robot).entries + payload_study(robot).entries


def test_every_percentage_within_tolerance_that_prints_otherwise_has_an_account(entries):
    off = [e for e in entries if misprinted(e)]
    assert len(off) >= 7  # Table 1 (six) and Fig. 20a TS
    for e in off:
        assert e.note, e.id
        assert "rounding" in e.note or "prints" in e.note or "docs/errata.md" in e.note, e.id
    text = next(x for x in ERRATA if x.where.startswith("Table 1 and Fig. 20a")).corrected
    for e in off:
        if e.id.startswith("table1") and "rounding" in e.note:
            assert f"{e.computed:.3f}".rstrip("0") in text or f"{e.computed:+.3f}" in text, e.id
