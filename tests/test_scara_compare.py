"""SCARA vs RR-4R-R: the comparison reads the runs it reports; selection, sensitivity, assumptions."""

import numpy as np
import pytest

from rr4rr_pin import RobotParams
from rr4rr_pin.balancing import LinearSpring
from rr4rr_pin.drives import drive_task, example_drivetrain, size_axes, with_drives
from rr4rr_pin.scara import ScaraParams, VerticalSpring, scara_run
from rr4rr_pin.scara import with_drives as scara_with
from rr4rr_pin.scara.compare import (
    EXAMPLE_SCREW,
    assumptions,
    energy_vs_t_vert,
    scara_check,
    scara_drivetrain,
    screw_sensitivity,
    task_of,
)


def test_comparison_is_the_runs():
    c = energy_vs_t_vert([0.8], dt=5e-3, criterion="example")
    task = task_of(RobotParams(), "S", 0.8, 0.2, 5e-3)
    sp = ScaraParams()
    d = scara_drivetrain()
    nb = scara_run(sp, task, d, VerticalSpring.tuned(scara_with(sp, d), 0.8)).cycle.energy.supply
    rr = example_drivetrain()
    ls = drive_task(RobotParams(), task, LinearSpring.tuned(with_drives(RobotParams(), rr), 0.8), rr)
    # the same computation: equal to rounding
    assert c.supply["SCARA NB"][0] == pytest.approx(nb, rel=1e-12)
    assert c.supply["LS"][0] == pytest.approx(ls.cycle.energy.supply, rel=1e-12)
    assert c.supply["SCARA CB"][0] < c.supply["SCARA"][0]
    # the task-optimal TS of the spring designer, driven like the tuned springs
    from rr4rr_pin.design import TaskMix, TaskSpec, design_spring
    from rr4rr_pin.robot.model import Robot

    mix = TaskMix((TaskSpec("S", T_vert=0.8, T_stop=0.16),), dt=5e-3)
    best = design_spring(mix, "ts", "ice", robot=Robot()).device
    opt = drive_task(RobotParams(), task, best, rr)
    # two runs of the optimizer land within its tolerance of the flat optimum (~1e-8 relative here)
    assert c.supply["TS opt"][0] == pytest.approx(opt.cycle.energy.supply, rel=1e-6)
    assert c.supply["TS opt"][0] < c.supply["TS"][0]  # optimal for ICE, and cheaper in joules too here


def test_selected_motors_pass_and_the_next_smaller_fails():
    c = energy_vs_t_vert([0.8], dt=5e-3)
    task = task_of(RobotParams(), "S", 0.8, 0.2, 5e-3)
    from rr4rr_pin.drives import example_catalogue

    cat = example_catalogue()
    chosen = cat[c.motors["SCARA"][0]]
    check = scara_check(ScaraParams(), task, EXAMPLE_SCREW, lambda s: None)
    assert check(chosen).passes
    assert not any(check(m).passes for m in cat.by_size() if m.size < chosen.size)
    assert np.isfinite(c.supply["EB"]).all()
    least = energy_vs_t_vert([0.8], dt=5e-3, criterion="energy")
    for label, values in least.supply.items():  # the least energy among the passing motors
        assert values[0] <= c.supply[label][0] * (1 + 1e-12)


def test_screw_sensitivity_and_assumptions():
    e = screw_sensitivity([0.01, 0.04], [0.6, 0.9], dt=5e-3)
    assert (e[:, 0] > e[:, 1]).all()  # a less efficient screw costs more on both leads
    rows = assumptions(ScaraParams(m_quill=0.8))
    assert any("0.8 kg" in value for _, value, _ in rows)  # read from the object, not typed
    assert sum("ILLUSTRATIVE" in source for *_, source in rows) >= 2
    # the motor sizing of the SCARA's run in the comparison reads the same drive cycle
    d = scara_drivetrain()
    run = scara_run(ScaraParams(), task_of(RobotParams(), "S", 0.8, 0.2, 5e-3), d)
    assert size_axes(run.cycle, d)[2].speed == pytest.approx(run.cycle.peak_speed[2], rel=1e-15)
