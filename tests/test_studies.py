import dataclasses
import math

import numpy as np
import pytest

from rr4rr_pin import Robot
from rr4rr_pin.paper.studies import kinematics_study, validation_study
from rr4rr_pin.paper.values import PAPER, paper_value


@pytest.fixture(scope="module")
def kinematics(robot):
    return {e.id: e for e in kinematics_study(robot).entries}


def test_square_centre_angles(robot, kinematics):
    """theta3C as printed; theta1C, theta2C as printed only at mid-stroke height (errata)."""
    assert kinematics["sec6.theta3C_deg"].computed == pytest.approx(paper_value("sec6.theta3C_deg"), abs=5e-4)
    assert kinematics["sec6.theta1C_deg"].computed == pytest.approx(-43.851, abs=5e-4)
    assert kinematics["sec6.theta2C_deg"].computed == pytest.approx(88.848, abs=5e-4)
    mid = robot.ik([0.707, 0.0, robot.params.l0 - robot.params.l5, 0.0])
    assert math.degrees(mid[0]) == pytest.approx(
        paper_value("sec6.theta1C_deg"), abs=0.05
    )  # 0.707 ~ sqrt(0.5)
    assert math.degrees(mid[1]) == pytest.approx(paper_value("sec6.theta2C_deg"), abs=0.05)


def test_workspace_entries(kinematics):
    assert 0.9 < kinematics["sec3.volume_ratio"].computed < 1.0


def test_validation_study_reports_the_residual():
    result = validation_study(Robot(), n=500)
    assert result.validation["closed_form_vs_pinocchio_max_Nm"] < 1e-9
    assert "validation_closed_form" in result.figures


def test_printed_values_are_judged_by_their_tolerance(kinematics):
    """theta3C agrees with print; theta1C, theta2C differ by more than 0.5 % and say why (errata)."""
    theta3 = kinematics["sec6.theta3C_deg"]
    assert theta3.ok and abs(theta3.computed - PAPER["sec6.theta3C_deg"].value) <= theta3.tolerance
    for key in ("sec6.theta1C_deg", "sec6.theta2C_deg"):
        e = kinematics[key]
        assert abs(e.computed - PAPER[key].value) > 1.0  # 1.15 deg: far outside 0.5 % of 45 or 90 deg
        assert e.status == "explained" and "docs/errata.md" in e.note


@pytest.fixture(scope="module")
def natural(robot):
    from rr4rr_pin.paper.studies import natural_motion_study

    return {e.id: e for e in natural_motion_study(robot).entries}


def printed_digits(key):
    """Half a unit in the last printed digit of a paper value."""
    text = repr(PAPER[key].value)
    decimals = len(text.split(".")[1]) if "." in text else 0
    return 0.5 * 10.0**-decimals


def test_section5_tuning(natural):
    for key in ("sec5.k_ls", "sec5.theta3n_deg"):
        assert natural[key].computed == pytest.approx(paper_value(key), abs=printed_digits(key))
    # erratum: k_ts printed truncated (54.1657), T_n 0.011 % below print
    assert natural["sec5.k_ts"].computed == pytest.approx(paper_value("sec5.k_ts"), abs=0.01)
    assert natural["sec5.T_n"].computed == pytest.approx(paper_value("sec5.T_n"), abs=2e-4)


def test_table1(natural):
    for spring in ("ts", "ls"):
        for angle in ("5", "20"):
            key = f"table1.{spring}.peak_deg.{angle}"
            assert natural[key].computed == pytest.approx(paper_value(key), abs=printed_digits(key)), key
            key = f"table1.{spring}.peak_pct.{angle}"
            assert natural[key].computed == pytest.approx(paper_value(key), abs=0.01), key
            key = f"table1.{spring}.period_pct.{angle}"
            assert natural[key].computed == pytest.approx(paper_value(key), abs=0.02), key
        for angle in ("1", "5", "20"):
            key = f"table1.{spring}.period_s.{angle}"  # the T_n offset of the erratum
            assert natural[key].computed == pytest.approx(paper_value(key), abs=2.5e-4), key
    assert natural["table1.ts.peak_deg.1"].computed == pytest.approx(
        paper_value("table1.ts.peak_deg.1"), abs=5e-5
    )
    # erratum: the 1 deg row (TS percentage and the LS peak)
    assert natural["table1.ts.peak_pct.1"].computed == pytest.approx(0.42, abs=0.005)
    assert natural["table1.ls.peak_deg.1"].computed == pytest.approx(0.9953, abs=5e-5)
    assert natural["table1.ls.peak_pct.1"].computed == pytest.approx(-0.47, abs=0.005)


def test_fig6_payload_range(natural):
    assert natural["fig6.T_n_min_pct"].computed == pytest.approx(paper_value("fig6.T_n_min_pct"), abs=0.05)
    assert natural["fig6.T_n_max_pct"].computed == pytest.approx(9.75, abs=0.005)  # erratum: at 2 kg
    assert natural["fig6.payload_for_27pct"].computed == pytest.approx(4.99, abs=0.01)


@pytest.fixture(scope="module")
def payload(robot):
    from rr4rr_pin.paper.studies import payload_study

    return {e.id: e for e in payload_study(robot).entries}


def test_section10_tuning(payload):
    entries = payload
    for key in ("sec10.k_ts", "sec10.theta3n", "sec10.k_ls", "sec10.l_und", "sec10.T_n0"):
        assert entries[key].computed == pytest.approx(paper_value(key), abs=printed_digits(key)), key


def test_fig20_variable_payload(payload):
    for key in ("fig20a.ts_vs_eb_pct", "fig20a.ls_vs_eb_pct", "fig20b.ts_vs_eb_pct"):
        # printed to 0.1 point: agreement within 0.1 point (the report's rule, results.tolerance)
        assert payload[key].computed == pytest.approx(paper_value(key), abs=0.1), key
        assert payload[key].ok, key
    # fig20b LS: 0.13 point below print (-66.47 vs -66.6), pinned to 0.01 point so that a change of
    # the model shows here; explained by the printed (rounded) springs: tests/test_section10.py
    ls = payload["fig20b.ls_vs_eb_pct"]
    assert ls.computed == pytest.approx(-66.47, abs=0.01)
    assert ls.status == "explained" and "which prints -66.6" in ls.note
    assert payload["fig20a.T_vert"].computed == pytest.approx(paper_value("fig20a.T_vert"), abs=5e-5)
    assert payload["fig20a.cycle"].computed == pytest.approx(paper_value("fig20a.cycle"), abs=5e-4)
    assert payload["fig20b.cycle"].computed == pytest.approx(
        paper_value("fig20a.cycle"), abs=5e-4
    )  # same cycle


class DrawNothing:
    """Stands in for ``rr4rr_pin.paper.plots`` in a study: records what each figure is given, draws nothing."""

    def __init__(self):
        self.calls = []

    def __getattr__(self, name):
        def figure(*args, **kwargs):
            self.calls.append((name, args, kwargs))
            return name

        return figure


def same(a, b):
    """Equal, bit for bit: arrays by ``np.array_equal``, dataclasses field by field, containers in order."""
    if isinstance(a, np.ndarray):
        return isinstance(b, np.ndarray) and a.dtype == b.dtype and np.array_equal(a, b)
    if dataclasses.is_dataclass(a):
        return type(a) is type(b) and all(
            same(getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(a)
        )
    if isinstance(a, dict):
        return isinstance(b, dict) and list(a) == list(b) and all(same(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(map(same, a, b))
    return type(a) is type(b) and a == b


def test_tasks_study_sharing_the_rnea_is_the_study_of_separate_simulations(robot, monkeypatch):
    """Entries, validation and every figure's data of ``tasks_study`` equal, bit for bit, those computed
    with one ``simulate`` per device (the study before it shared the RNEA by ``simulate_devices``)."""
    from rr4rr_pin.paper import studies
    from rr4rr_pin.tasks.simulate import simulate

    def run():
        figures = DrawNothing()
        monkeypatch.setattr(studies, "plots", figures)
        result = studies.tasks_study(robot)
        return result, figures.calls

    shared, shared_figures = run()

    def separate(robot, tr, devices, method="pinocchio"):
        return [simulate(robot, tr, d, method) for d in devices]

    monkeypatch.setattr(studies, "simulate_devices", separate)
    reference, reference_figures = run()
    assert len(shared.entries) == 20 and shared.entries == reference.entries
    assert shared.validation == reference.validation
    assert [c[0] for c in shared_figures] == [
        "trajectory_figure",
        "trajectory_figure",
        "fig8_torques",
        "tau3_comparison",
        "tau3_comparison",
        "tau3_comparison",
    ]
    assert same(shared_figures, reference_figures)
    assert list(shared.figures) == list(reference.figures)
