"""The account of Fig. 19 (rr4rr_pin.paper.resonance_study): crossings and readings, from the model."""

import json
import math

import numpy as np
import pytest

from rr4rr_pin import Robot
from rr4rr_pin.paper.errata import ERRATA
from rr4rr_pin.paper.readings import QUOTED_T_VERT, QUOTES, READINGS, Setting, quote_value
from rr4rr_pin.paper.resonance_study import resonance_study
from rr4rr_pin.paper.roundings import prints_as
from rr4rr_pin.paper.values import PAPER
from rr4rr_pin.robot.params import RobotParams


@pytest.fixture(scope="module")
def study():
    return resonance_study(Robot())


@pytest.fixture(scope="module")
def crossings(study):
    return {row["value"]: row for row in study.tables["fig19_crossings"].rows}


@pytest.fixture(scope="module")
def rows(study):
    return {row["reading"]: row for row in study.tables["fig19_readings"].rows}


@pytest.mark.parametrize("quote", QUOTES, ids=lambda q: q.key)
def test_each_crossing_meets_the_printed_value(crossings, quote):
    """At each crossing the model gives the printed value, one setting changed at a time."""
    printed, c = PAPER[quote.key].value, crossings[quote.key]
    assert quote_value(Setting(), quote, c["T_vert"]) == pytest.approx(printed, abs=1e-3)
    assert quote_value(Setting(rise=c["rise"]), quote) == pytest.approx(printed, abs=1e-3)
    p = RobotParams(g=c["g"])
    assert quote_value(Setting(params=p), quote) == pytest.approx(printed, abs=1e-3)
    for tn in (c["T_n_below"], c["T_n_above"]):
        if math.isfinite(tn):
            assert quote_value(Setting(), quote, QUOTED_T_VERT, tn) == pytest.approx(printed, abs=1e-3)
    # the first crossing above 0.4 s: below it the value keeps its side of the print
    below = np.linspace(QUOTED_T_VERT, c["T_vert"] - 1e-3, 4)
    side = np.sign([quote_value(Setting(), quote, tv) - printed for tv in below])
    assert np.all(side == side[0])


def test_the_four_values_need_four_settings(crossings):
    """Issue 23's finding, recomputed: each printed value is met at another T_vert (and h, g)."""
    for key in ("T_vert", "rise", "g"):
        values = sorted(c[key] for c in crossings.values())
        assert min(np.diff(values)) > 0.02 * values[-1], key


def test_no_reading_meets_the_four_and_the_table_is_the_model(rows):
    assert set(rows) == {r.key for r in READINGS}
    assert all(len(r["met"]) < len(QUOTES) for r in rows.values())
    for key in ("package", "ice_j3", "of_wb_plus_eb", "pull_only", "stop_0.2s"):
        setting, _ = next(r for r in READINGS if r.key == key).build(RobotParams())
        for q in QUOTES:
            value = quote_value(setting, q)
            assert rows[key][q.key] == pytest.approx(value, rel=1e-12), (key, q.key)
            assert (q.key in rows[key]["met"]) == prints_as(value, PAPER[q.key].value), (key, q.key)
    assert rows["package"]["met"] == [] and rows["package"]["breaks"] == []
    assert rows["j12_weight"]["met"] == ["fig19.ice.R.nostop.0.4"]  # fitted to it
    # the readings that touch only the normalization break nothing else
    for r in READINGS:
        if r.partial:
            assert rows[r.key]["breaks"] == [], r.key


def test_what_the_readings_break_elsewhere(rows):
    """A tuning without the task's payload breaks Section 5.3's k_ls; a nonlinear period breaks Fig. 20."""
    assert "sec5.k_ls" in rows["tuned_empty"]["breaks"]
    assert "sec5.k_ls" in rows["tuned_1kg"]["breaks"]
    assert {"sec10.k_ls", "fig20b.ts_vs_eb_pct"} <= set(rows["nonlinear_period"]["breaks"])
    assert "fig18.stops_widen_eb" in rows["sigma_strict"]["breaks"]  # the stops would cost nothing
    package = rows["package"]
    assert package["elsewhere"]["sec5.k_ls"] == pytest.approx(PAPER["sec5.k_ls"].value, rel=5e-3)
    assert package["fig18"]["TS.ICE.stop"] > package["fig18"]["TS.ICE.nostop"]


def test_entries_are_investigated_with_their_account(study, crossings):
    assert [e.id for e in study.entries] == [q.key for q in QUOTES]
    for e in study.entries:
        assert e.status == "investigated"
        assert f"T_vert = {crossings[e.id]['T_vert']:.3f} s" in e.note
        assert "No single reading" in e.note


def test_the_account_in_the_errata_is_the_computed_one(crossings, rows):
    erratum = next(e for e in ERRATA if e.where.startswith("Section 9 and Fig. 19"))
    text = erratum.corrected + erratum.evidence
    assert "(investigated)" in erratum.where
    for key in (q.key for q in QUOTES):
        assert f"{crossings[key]['T_vert']:.3f}" in text
        assert f"{crossings[key]['rise']:.3f}" in text
        assert f"{crossings[key]['g']:.2f}" in text
    r_ice, s_ice, ls_tau = (q.key for q in QUOTES[:3])
    for reading, key, digits in (
        ("ice_j3", r_ice, 1),
        ("sigma_strict", s_ice, 1),
        ("stop_0.2s", s_ice, 1),
        ("printed_eq29", r_ice, 1),
        ("sqrt_ice", r_ice, 1),
        ("of_wb_plus_eb", s_ice, 2),
        ("of_wb_plus_eb", ls_tau, 1),
        ("pull_only", ls_tau, 1),
        ("tuned_empty", s_ice, 1),
    ):
        assert f"{rows[reading][key]:.{digits}f}".lstrip("-+") in text, (reading, key)
    assert f"{float(rows['j12_weight']['note'].split()[-1]):.2f}" in text  # the fitted weight, 2.29


def test_tables_and_figure_are_json_and_a_picture(study):
    for table in study.tables.values():
        data = json.dumps(table.to_dict(), allow_nan=False)
        assert table.units and json.loads(data)["rows"]
    assert study.figures["fig19_readings"].axes


def test_another_robot_gets_the_account_or_the_reason():
    params = RobotParams(l1=0.6, l3=0.6)
    out = resonance_study(Robot(params))
    rows = out.tables["fig19_readings"].rows
    assert len(rows) == len(READINGS)
    assert all(("not computed" in r["note"]) or all(math.isfinite(r[q.key]) for q in QUOTES) for r in rows)
