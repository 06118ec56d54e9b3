import math

import pytest

from rr4rr_pin import Robot
from rr4rr_pin.paper_values import PAPER, paper_value
from rr4rr_pin.studies import kinematics_study, validation_study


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


def test_entry_ids_of_printed_values_are_known(kinematics):
    for e in kinematics.values():
        if e.paper is not None:
            assert e.id in PAPER and e.paper == PAPER[e.id].value
