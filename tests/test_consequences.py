"""What a reading changes elsewhere (rr4rr_pin.paper.consequences), checked against the package's studies."""

import numpy as np
import pytest

from rr4rr_pin import Robot
from rr4rr_pin.maps.cell import base_dynamics, thresholds
from rr4rr_pin.paper.alternatives import of_eb
from rr4rr_pin.paper.consequences import (
    FIG18_T_VERT,
    FIG18_XTOL,
    fig18,
    fig18_statements,
    tunings,
    what_consequences_read,
)
from rr4rr_pin.paper.readings import Setting
from rr4rr_pin.paper.values import PAPER


def test_fig18_thresholds_are_the_design_maps_thresholds():
    robot = Robot()
    ours = fig18(Setting())
    for stops, ratio in (("nostop", 0.0), ("stop", 0.2)):
        base = base_dynamics(robot, "S", ratio, FIG18_T_VERT)
        for spring in ("TS", "LS"):
            for index in ("ICE", "tau3_max"):
                (root,) = thresholds(base, spring, index, np.linspace(0.4, 2.2, 37))
                assert ours[f"{spring}.{index}.{stops}"] == pytest.approx(root, abs=FIG18_XTOL)
    assert fig18_statements(ours) == {"stops_widen_eb": True, "ls_wider_with_stops": True}


def test_the_tunings_are_the_printed_ones_for_the_package():
    values = tunings(Setting())
    for key in ("sec5.k_ls", "sec5.theta3n_deg", "sec10.k_ts", "sec10.k_ls"):
        assert values[key] == pytest.approx(PAPER[key].value, rel=5e-3), key
    assert tunings(Setting(tuning_payload=0.0))["sec5.k_ls"] < values["sec5.k_ls"]  # lifts less


def test_what_consequences_read_drops_only_what_they_do_not_read():
    assert what_consequences_read(Setting(normalization=of_eb)) == Setting()
    assert what_consequences_read(Setting(movement_in_one_period=True)) == Setting()
    assert what_consequences_read(Setting(stop=0.2 * FIG18_T_VERT)) == Setting()
    assert what_consequences_read(Setting(stop=0.1)) == Setting(stop=0.1)
    assert what_consequences_read(Setting(rise=0.1)) == Setting(rise=0.1)
