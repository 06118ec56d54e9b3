"""Entries, the tolerance rule and the summary (no study run)."""

import pytest

from rr4rr_pin.paper.results import (
    POINTS_TOLERANCE,
    RELATIVE_TOLERANCE,
    Entry,
    compared,
    summary,
    tolerance,
)
from rr4rr_pin.paper.values import PAPER


def test_tolerance_is_points_for_percentages_and_relative_otherwise():
    pct, plain = PAPER["fig20b.ls_vs_eb_pct"], PAPER["sec5.k_ls"]
    assert tolerance(pct) == POINTS_TOLERANCE
    assert tolerance(plain) == pytest.approx(RELATIVE_TOLERANCE * 799.7, rel=1e-15)  # 4.0 N/m


def test_compared_takes_the_printed_value_and_its_tolerance():
    printed = PAPER["sec5.k_ls"].value
    inside = compared("sec5.k_ls", printed * (1 + 0.9 * RELATIVE_TOLERANCE))
    outside = compared("sec5.k_ls", printed * (1 + 1.1 * RELATIVE_TOLERANCE))
    assert inside.paper == printed and inside.tolerance == tolerance(PAPER["sec5.k_ls"])
    assert inside.ok is True and inside.status == "ok"
    assert outside.ok is False and outside.status == "unexplained"
    assert compared("sec5.k_ls", outside.computed, "see the errata").status == "explained"
    checked = compared("sec5.k_ls", outside.computed, "checked x, y", account="unexplained")
    assert checked.status == "unexplained"
    computed = compared("sec5.k_ls", outside.computed, "met at T_vert = 0.47 s", account="investigated")
    assert computed.status == "investigated"
    assert compared("sec5.k_ls", outside.computed, account="investigated").status == "unexplained"  # no note
    with pytest.raises(ValueError, match="account must be one of"):
        compared("sec5.k_ls", 1.0, "x", account="solved")


def test_percentages_compare_in_points():
    printed = PAPER["fig20b.ls_vs_eb_pct"].value  # -66.6 %
    assert compared("fig20b.ls_vs_eb_pct", printed + 0.09).ok  # 0.09 point, 0.14 % of the value
    assert not compared("fig20b.ls_vs_eb_pct", printed + 0.11).ok
    assert compared("fig20b.ls_vs_eb_pct", printed + 0.11).diff == pytest.approx(0.11, abs=1e-12)


def test_entries_without_a_printed_value_are_not_compared():
    e = Entry("x.y", "a quantity", "N m", 3.0)
    assert e.ok is None and e.status == "reference" and e.rel_diff is None and e.diff is None


def test_as_reference_keeps_the_paper_value_and_drops_the_judgement():
    e = compared("sec5.k_ls", 2000.0, "+27 % at 4.99 kg")
    ref = e.as_reference()
    assert ref.paper == e.paper and ref.computed == 2000.0
    assert ref.ok is None and ref.status == "reference" and ref.note == ""


def test_json_form_has_tolerance_ok_and_status():
    d = compared("sec5.k_ls", 800.0).to_dict()
    assert d["ok"] is True and d["status"] == "ok" and d["tolerance"] == tolerance(PAPER["sec5.k_ls"])
    assert d["diff"] == pytest.approx(800.0 - 799.7, abs=1e-12)


def test_summary_counts_by_status():
    printed = PAPER["sec5.k_ls"].value
    entries = [
        compared("sec5.k_ls", printed),
        compared("sec5.k_ls", 2 * printed, "erratum"),
        compared("sec5.k_ls", 2 * printed),
        Entry("other", "q", "-", 1.0),
    ]
    assert summary(entries) == {
        "compared": 3,
        "ok": 1,
        "explained": 1,
        "investigated": 0,
        "unexplained": 1,
        "reference": 1,
    }
