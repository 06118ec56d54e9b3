"""SCARA vs RR-4R-R: the comparison reads the runs it reports; selection, sensitivity, assumptions."""

import numpy as np
import pytest

from rr4rr_pin import RobotParams
from rr4rr_pin.balancing import LinearSpring
from rr4rr_pin.drives import drive_task, example_drivetrain, size_axes, with_drives
from rr4rr_pin.errors import ParameterError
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


def _reference(T_vert, criterion, dt=5e-3):
    """energy_vs_t_vert as it was: every robot re-simulated from scratch for every candidate motor."""
    from rr4rr_pin.drives import example_catalogue
    from rr4rr_pin.scara.compare import (
        EXAMPLE_SCARA_MOTOR,
        LABELS,
        RR_DEVICES,
        SCARA_SPRINGS,
        _choose,
        _optimal_ts,
    )

    p, sp, cat, rr = RobotParams(), ScaraParams(), example_catalogue(), example_drivetrain()
    supply = {label: np.full(len(T_vert), np.nan) for label in LABELS}
    motors = {label: [] for label in LABELS}
    devices = dict(RR_DEVICES) | {"TS opt": _optimal_ts(p, "S", 0.2, dt)}
    for i, tv in enumerate(T_vert):
        task = task_of(p, "S", tv, 0.2, dt)
        runs = {}
        for label, f in SCARA_SPRINGS.items():

            def scara_eval(motor, f=f, tv=tv, task=task):
                d = scara_drivetrain(EXAMPLE_SCREW, motor)
                run = scara_run(sp, task, d, f(scara_with(sp, d), tv))
                return size_axes(run.cycle, d)[2], run.cycle.energy.supply

            runs[label] = scara_eval
        for label, f in devices.items():

            def rr_eval(motor, f=f, tv=tv, task=task):
                d = rr.with_drive(2, rr.drives[2].with_motor(motor))
                cycle = drive_task(p, task, f(with_drives(p, d), tv), d).cycle
                return size_axes(cycle, d)[2], cycle.energy.supply

            runs[label] = rr_eval
        for label, evaluate in runs.items():
            default = cat[EXAMPLE_SCARA_MOTOR] if label.startswith("SCARA") else rr.drives[2].motor
            motor, energy = _choose(cat, evaluate, criterion, default)
            motors[label].append(motor.name if motor is not None else "-")
            supply[label][i] = energy
    return supply, motors


def test_the_shared_runs_are_the_reference_runs():
    """Each robot's task solved once per T_vert and every motor run on it, once for all the criteria:
    the numbers and motors of re-simulating each candidate (to 1e-12; bitwise with this Pinocchio)."""
    from rr4rr_pin.scara.compare import CRITERIA, comparisons

    t_vert = [0.5, 1.0]
    both = comparisons(t_vert, dt=5e-3, criteria=CRITERIA)
    for criterion in CRITERIA:
        supply, motors = _reference(t_vert, criterion)
        got = both[criterion]
        assert got.motors == motors
        for label, values in supply.items():
            np.testing.assert_allclose(got.supply[label], values, rtol=1e-12)
        alone = energy_vs_t_vert(t_vert, dt=5e-3, criterion=criterion)  # one criterion: the same runs
        assert alone.motors == got.motors
        for label, values in got.supply.items():
            np.testing.assert_array_equal(alone.supply[label], values)
    with pytest.raises(ParameterError, match="criterion must be one of"):
        comparisons(t_vert, criteria=("cheapest",))


def test_the_screw_sensitivity_and_the_check_are_the_reference_runs():
    from rr4rr_pin.drives import example_catalogue
    from rr4rr_pin.scara import BallScrew

    sp, task = ScaraParams(), task_of(RobotParams(), "S", 0.8, 0.2, 5e-3)
    leads, effs = [0.01, 0.04], [0.6, 0.9]
    for counterbalance in (False, True):
        got = screw_sensitivity(leads, effs, dt=5e-3, scara=sp, counterbalance=counterbalance)
        spring = VerticalSpring.counterbalance(sp) if counterbalance else None
        for i, lead in enumerate(leads):
            for j, eff in enumerate(effs):
                d = scara_drivetrain(
                    BallScrew(lead, eff, EXAMPLE_SCREW.screw_inertia, EXAMPLE_SCREW.friction)
                )
                ref = scara_run(sp, task, d, spring).cycle.energy.supply
                assert got[i, j] == pytest.approx(ref, rel=1e-12)
    tuned = lambda s: VerticalSpring.tuned(s, 0.8)  # noqa: E731 - tuned with each candidate's rotor
    check = scara_check(sp, task, EXAMPLE_SCREW, tuned)
    for motor in example_catalogue().by_size()[:3]:
        d = scara_drivetrain(EXAMPLE_SCREW, motor)
        ref = size_axes(scara_run(sp, task, d, tuned(scara_with(sp, d))).cycle, d)[2]
        got = check(motor)
        assert got.passes == ref.passes and got.outside == ref.outside
        assert got.rms == pytest.approx(ref.rms, rel=1e-12) and got.peak == pytest.approx(ref.peak, rel=1e-12)
