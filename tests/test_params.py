import math

import pytest

from rr4rr_pin import ParameterError, RobotParams


def test_defaults_are_the_paper_robot():
    p = RobotParams()
    assert (p.l0, p.l1, p.lG1, p.l2, p.l3, p.lG3, p.lG4, p.l5) == (0.9, 0.5, 0.25, 0.4, 0.5, 0.25, 0.25, 0.5)
    assert (p.m1, p.m2, p.m3, p.m4, p.m5) == (5.0, 3.5, 2.0, 2.0, 4.0)
    assert p.m6 == pytest.approx(2.0, abs=1e-15)
    assert p.theta1_range == pytest.approx((-math.radians(110), math.radians(110)), abs=1e-15)
    assert p.theta2_range == pytest.approx((-math.radians(145), math.radians(145)), abs=1e-15)
    assert p.theta3_range == pytest.approx((-math.radians(35), math.radians(35)), abs=1e-15)


def test_variants():
    p = RobotParams()
    assert p.with_payload(1.0).m6 == pytest.approx(2.5, abs=1e-15)
    assert p.replace(l3=0.6).l3 == 0.6
    assert p.replace(l3=0.6).l1 == p.l1
    assert RobotParams.from_dict(p.to_dict()) == p


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"l3": 0.0}, "l3 must be > 0, got 0.0"),
        ({"m1": -1.0}, "m1 must be > 0, got -1.0"),
        ({"IG5": 0.0}, "IG5 must be > 0, got 0.0"),
        ({"IP3yy": -1e-3}, "IP3yy must be > 0, got -0.001"),
        ({"m_p": -0.1}, "m_p must be >= 0 kg, got -0.1"),
        ({"l1": float("nan")}, "l1 must be a finite number, got nan"),
        ({"lG3": 0.6}, "lG3 must lie on the link, in [0, l3] = [0, 0.5] m, got 0.6"),
        ({"lG1": -0.01}, "lG1 must lie on the link, in [0, l1] = [0, 0.5] m, got -0.01"),
        ({"IP4xx": 1.0}, "IP4xx = 1.0 exceeds the sum of the other two principal moments of L4"),
        ({"theta2_range": (1.0, -1.0)}, "theta2_range must be a (low, high) pair"),
        ({"theta3_range": (-1.6, 1.6)}, "theta3_range must lie inside (-pi/2, pi/2) rad"),
    ],
)
def test_unphysical_values_are_rejected(changes, message):
    with pytest.raises(ParameterError) as err:
        RobotParams().replace(**changes)
    assert message in str(err.value)
    assert isinstance(err.value, ValueError)


def test_unknown_field():
    with pytest.raises(ParameterError, match=r"unknown RobotParams field\(s\) \['l9'\]"):
        RobotParams().replace(l9=1.0)
