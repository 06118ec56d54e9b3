import math

import numpy as np
import pytest
from conftest import random_states

from rr4rr_pin import ParameterError, Robot, RobotParams, UniformBar, torques
from rr4rr_pin.robot.links import stretch_links, with_bars

P = RobotParams()
BAR = UniformBar(length=0.5, width=0.03, height=0.04, density=2700.0)


def test_uniform_bar_is_a_prism():
    """m = rho l w h and the principal moments of a rectangular prism about its COM."""
    m = 2700.0 * 0.5 * 0.03 * 0.04
    assert BAR.mass == pytest.approx(m, rel=1e-15)
    ixx, iyy, izz = BAR.inertias
    assert ixx == pytest.approx(m * (0.03**2 + 0.04**2) / 12, rel=1e-15)
    assert iyy == pytest.approx(m * (0.5**2 + 0.04**2) / 12, rel=1e-15)
    assert izz == pytest.approx(m * (0.5**2 + 0.03**2) / 12, rel=1e-15)


def test_with_bars_sets_every_bar_field():
    p = with_bars(P, BAR)
    assert (p.l3, p.lG3, p.lG4, p.m3, p.m4) == (0.5, 0.25, 0.25, BAR.mass, BAR.mass)
    assert (p.IP3xx, p.IP3yy, p.IP3zz) == BAR.inertias == (p.IP4xx, p.IP4yy, p.IP4zz)


@pytest.mark.parametrize("new_length", [0.3, 0.6, 0.8])
def test_stretching_a_uniform_bar_is_the_bar_of_the_new_length(new_length):
    """The scaling rule is exact for prisms: stretch(with_bars(bar)) = with_bars(longer bar)."""
    stretched = stretch_links(with_bars(P, BAR), l3=new_length)
    direct = with_bars(P, UniformBar(new_length, BAR.width, BAR.height, BAR.density))
    for name in ("l3", "lG3", "lG4", "m3", "m4", "IP3xx", "IP3yy", "IP3zz", "IP4xx", "IP4yy", "IP4zz"):
        assert getattr(stretched, name) == pytest.approx(getattr(direct, name), rel=1e-12), name


def test_stretching_l1_scales_its_mass_com_and_inertia():
    p = stretch_links(P, l1=0.6)
    s = 0.6 / 0.5
    assert (p.m1, p.lG1) == (pytest.approx(s * P.m1), pytest.approx(s * P.lG1))
    line = P.m1 * P.l1**2 / 12  # the paper's IG1 = 0.104 rounds this 0.10417: the section part is 0
    assert p.IG1 == pytest.approx(s**3 * line, rel=1e-12)


def test_stretched_robot_still_agrees_between_pinocchio_and_the_closed_form():
    p = stretch_links(P, l1=0.55, l3=0.6)
    robot = Robot(p)
    q, qd, qdd = random_states(p, 50, seed=7)
    assert np.abs(robot.inverse_dynamics(q, qd, qdd) - torques(p, q, qd, qdd)).max() < 1e-9


def test_a_link_that_is_not_a_prism_is_refused():
    heavy_middle = P.replace(IP3yy=0.01, IP3zz=0.01)  # below m l^2 / 12 = 0.0417
    with pytest.raises(ParameterError, match=r"IP3yy = 0.01 kg m\^2 is below m l\^2 / 12"):
        stretch_links(heavy_middle, l3=0.6)


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (
            lambda: UniformBar(0.5, 0.0, 0.04, 2700.0),
            "UniformBar.width must be a finite number in (0, 1000] m, got 0.0",
        ),
        (lambda: stretch_links(P, l3=math.nan), "l3 must be a finite number in (0, 1000] m, got nan"),
        (
            lambda: with_bars(P, BAR, UniformBar(0.4, 0.03, 0.04, 2700.0)),
            "the bars of a parallelogram have one length",
        ),
    ],
)
def test_bad_links(make, message):
    with pytest.raises(ParameterError) as err:
        make()
    assert message in str(err.value)
