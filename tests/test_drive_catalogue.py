"""Motor catalogues and drivetrain files, and the selection of a motor over one task or a task mix."""

import dataclasses

import pytest

from rr4rr_pin import ParameterError, RobotParams, sample, square_task
from rr4rr_pin.balancing import LinearSpring
from rr4rr_pin.drives import Motor, MotorChoice, drive_task, size_axes, with_drives
from rr4rr_pin.drives.catalogue import (
    EXAMPLE,
    Catalogue,
    combine,
    example_catalogue,
    load_catalogue,
    select_motor,
)
from rr4rr_pin.drives.drivetrain import example_drivetrain, load_drivetrain
from rr4rr_pin.drives.selection import axis_check, select_axis_motor
from rr4rr_pin.drives.sizing import AxisSizing
from rr4rr_pin.tasks.trajectories import radial_task

MOTOR_TOML = """
[catalogue]
name = "mine"

[[motor]]
name = "big"
k_t = 2.0
R = 1.0
J_m = 1e-3
tau_cont = 20.0
tau_peak = 50.0
speed_max = 40.0

[[motor]]
name = "small"
k_t = 1.0
R = 2.0
J_m = 5e-4
tau_cont = 5.0
tau_peak = 15.0
speed_max = 60.0
"""

MOTOR_YAML = """
catalogue: {name: mine}
motor:
  - {name: big, k_t: 2.0, R: 1.0, J_m: 1.0e-3, tau_cont: 20.0, tau_peak: 50.0, speed_max: 40.0}
  - {name: small, k_t: 1.0, R: 2.0, J_m: 5.0e-4, tau_cont: 5.0, tau_peak: 15.0, speed_max: 60.0}
"""


def test_example_catalogue_is_labelled_illustrative():
    cat = example_catalogue()
    assert cat.illustrative and "illustrative" in cat.name
    from importlib import resources

    text = (resources.files("rr4rr_pin.drives") / "data" / EXAMPLE).read_text()
    assert "ILLUSTRATIVE" in text
    assert [m.tau_cont for m in cat.by_size()] == sorted(m.tau_cont for m in cat.motors)


def test_user_catalogue_toml_and_yaml_agree(tmp_path):
    (tmp_path / "m.toml").write_text(MOTOR_TOML)
    (tmp_path / "m.yaml").write_text(MOTOR_YAML)
    a, b = load_catalogue(tmp_path / "m.toml"), load_catalogue(tmp_path / "m.yaml")
    assert a == b and not a.illustrative
    assert a["small"].k_t == 1.0 and [m.name for m in a.by_size()] == ["small", "big"]
    with pytest.raises(ParameterError, match=r"motor 'huge' is not in catalogue 'mine': \['big', 'small'\]"):
        a["huge"]


def test_catalogue_errors_name_the_field(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(MOTOR_TOML.replace("R = 2.0", "R = 2.0\nresistance = 2.0"))
    with pytest.raises(
        ParameterError, match=r"bad.toml: \[\[motor\]\] 2: unknown key\(s\) \['resistance'\]; valid"
    ):
        load_catalogue(bad)
    bad.write_text(MOTOR_TOML.replace("tau_peak = 15.0", "tau_peak = 1.0"))
    with pytest.raises(
        ParameterError, match=r"\[\[motor\]\] 2: tau_peak must be >= tau_cont = 5.0 N m, got 1.0 \(small\)$"
    ):
        load_catalogue(bad)
    m = Motor(1.0, 1.0, 0.0, 1.0, 2.0, 10.0, name="a")
    with pytest.raises(ParameterError, match=r"motor names must be unique, repeated: \['a'\]"):
        Catalogue("c", (m, m))


def _sizing(motor: Motor, required: float) -> AxisSizing:
    margin = motor.tau_cont / required - 1
    return AxisSizing(motor.name, required, motor.tau_cont, 0.0, 1.0, 0.0, 1.0, 0, {"rms": margin})


def test_select_motor_takes_the_smallest_that_passes():
    cat = example_catalogue()
    motor, sizing = select_motor(cat, lambda m: _sizing(m, 1.0))
    assert motor.name == "SV-1.3" and sizing.passes  # the first with tau_cont >= 1 N m
    with pytest.raises(ParameterError, match=r"no motor of catalogue .* passes: SV-0.3: rms; SV-0.6: rms"):
        select_motor(cat, lambda m: _sizing(m, 1e3))


def test_drivetrain_file_and_selection_on_a_task(tmp_path):
    dt = example_drivetrain()
    assert [d.motor.name for d in dt.drives] == ["SV-2.4", "SV-1.3", "DD-20", "SV-0.3"]
    text = tmp_path / "d.toml"
    text.write_text('[driver]\nmode = "dc_bus"\n' + "[[axis]]\nmotor = 'small'\n" * 4)
    mine = load_drivetrain(text, load_catalogue_from(tmp_path))
    assert mine.driver.mode == "dc_bus" and mine.drives[2].gear_ratio == 1.0
    text.write_text("[[axis]]\nmotor = 'small'\n" * 3)
    with pytest.raises(
        ParameterError, match=r"d.toml: 'axis' must be 4 \[\[axis\]\] tables \(J1..J4\), got a list of 3$"
    ):
        load_drivetrain(text)
    p = RobotParams()
    task = sample(p, square_task(T_vert=0.6, T_stop=0.2), dt=5e-3)

    def device(q):
        return LinearSpring.tuned(q, 1.0)

    chosen = select_axis_motor(p, task, device, dt, 2, example_catalogue())
    motor, sizing = chosen  # the one-task callers unpack (motor, AxisSizing) as before
    assert isinstance(chosen, MotorChoice) and chosen.sizing == (sizing,) and chosen.motor is motor
    smaller = [m for m in example_catalogue().by_size() if m.size < motor.size]
    check = axis_check(p, task, device, dt, 2)
    assert sizing.passes and smaller and not any(check(m).passes for m in smaller)
    # the selected rotor is in the robot the check ran: its RMS equals a run with that drivetrain
    fitted = dt.with_drive(2, dt.drives[2].with_motor(motor))
    run = drive_task(p, task, device(with_drives(p, fitted)), fitted)
    assert size_axes(run.cycle, fitted)[2].rms == sizing.rms and chosen.energy == run.cycle.energy.supply


def load_catalogue_from(folder):
    (folder / "m.toml").write_text(MOTOR_TOML)
    return load_catalogue(folder / "m.toml")


def test_catalogues_combine_and_refuse_a_name_twice(tmp_path):
    mine, example = load_catalogue_from(tmp_path), example_catalogue()
    both = combine(example, mine)
    assert both == example.merged(mine) and both.illustrative and not mine.illustrative
    assert both.names == example.names + ["big", "small"] and both.name == f"{example.name} + mine"
    assert combine(mine, name="only mine") == dataclasses.replace(mine, name="only mine")
    other = Catalogue("other", (example["DD-10"], dataclasses.replace(mine["big"], k_t=3.0)))
    message = (
        "motor 'big' is in catalogue 'mine' and in catalogue 'other': rename it, or use only one catalogue"
    )
    with pytest.raises(ParameterError) as err:
        mine.merged(other)
    assert str(err.value) == message
    with pytest.raises(ParameterError, match="^motor 'big' is in catalogue 'mine' and in catalogue 'other'"):
        combine(example, mine, other)  # DD-10 twice with the same data is one motor; big differs
    assert combine(example, example, mine) == combine(example, mine)  # the same catalogue twice: once
    with pytest.raises(ParameterError, match="^combine needs at least one catalogue$"):
        combine()


P = RobotParams()
DT = example_drivetrain()


def _device(q):
    return LinearSpring.tuned(q, 0.8)


@pytest.fixture(scope="module")
def mix():
    """A short square task and a radial task (2 ms steps: under a second each for the catalogue)."""
    return [
        sample(P, square_task(T_vert=0.8, T_stop=0.1), dt=2e-3),
        sample(P, radial_task(T_vert=0.8, T_stop=0.1), dt=2e-3),
    ]


def _supply(motor, task, axis):
    fitted = DT.with_drive(axis, DT.drives[axis].with_motor(motor))
    return drive_task(P, task, _device(with_drives(P, fitted)), fitted).cycle.energy.supply


@pytest.mark.parametrize("by", ["size", "energy"])
@pytest.mark.parametrize("axis", [0, 2])
def test_selection_over_a_task_mix_is_the_best_that_passes_every_task(mix, by, axis):
    cat, weights = example_catalogue(), (3.0, 1.0)
    chosen = select_axis_motor(P, mix, _device, DT, axis, cat, by=by, weights=weights)
    # independently: every motor against every task with axis_check, energies with the shares 3/4, 1/4
    checks = [axis_check(P, task, _device, DT, axis) for task in mix]
    passing = [m for m in cat.by_size() if all(check(m).passes for check in checks)]
    energy = {m.name: 0.75 * _supply(m, mix[0], axis) + 0.25 * _supply(m, mix[1], axis) for m in passing}
    assert chosen.motor in passing and len(chosen.sizing) == 2 and all(s.passes for s in chosen.sizing)
    assert chosen.energy == pytest.approx(energy[chosen.motor.name], rel=1e-12)  # the same sums
    if by == "size":
        assert not any(m.size < chosen.motor.size for m in passing)  # no smaller motor passes
    else:
        assert all(energy[m.name] >= chosen.energy for m in passing)  # no passing motor uses less
    passed = {t.name: t.passes for t in chosen.tried}
    assert all(passed[m.name] == (m in passing) for m in cat.by_size() if m.name in passed)
    assert all((t.energy is None) != t.passes for t in chosen.tried)


def test_a_motor_must_pass_every_task_whatever_its_weight(mix):
    cat = example_catalogue()
    # on J1 (n = 50) the direct drive DD-10 passes the radial task but is too slow for the square
    check_square, check_radial = (axis_check(P, task, _device, DT, 0) for task in mix)
    assert check_radial(cat["DD-10"]).passes and check_square(cat["DD-10"]).failed == ["speed", "envelope"]
    chosen = select_axis_motor(P, mix, _device, DT, 0, cat, by="energy", weights=[0.0, 1.0])
    tried = {t.name: t for t in chosen.tried}
    assert tried["DD-10"] == ("DD-10", False, (("speed", "envelope"), ()), None)
    assert chosen.motor.name.startswith("SV")
    assert chosen.energy == pytest.approx(_supply(chosen.motor, mix[1], 0), rel=1e-12)  # the radial task only


def test_no_motor_passing_lists_the_failed_checks_per_task(mix):
    servos = Catalogue("servos", tuple(m for m in example_catalogue().motors if m.name.startswith("SV")))
    with pytest.raises(ParameterError) as err:
        select_axis_motor(P, mix, _device, DT, 2, servos)
    failed = "task 1 rms, peak, envelope | task 2 rms, peak, envelope"
    listed = "; ".join(f"{name}: {failed}" for name in ("SV-0.3", "SV-0.6", "SV-1.3", "SV-2.4"))
    assert str(err.value) == f"no motor of catalogue 'servos' passes on J3 over 2 tasks: {listed}"
    with pytest.raises(
        ParameterError,
        match=r"^no motor of catalogue 'servos' passes on J3: SV-0.3: rms, peak, envelope; SV-0.6",
    ):
        select_axis_motor(P, mix[0], _device, DT, 2, servos)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"by": "cost"}, "by must be one of ['size', 'energy'], got 'cost'"),
        ({"weights": [1.0]}, "weights must be a list of 2 numbers [-], got [1.0]"),
        ({"weights": [1.0, -1.0]}, "weights[1] must be a finite number >= 0, got -1.0"),
        ({"weights": (0, 0)}, "weights must not all be 0, got (0, 0)"),
        ({"axis": 4}, "axis must be an integer in [0, 3], got 4"),
        ({"trajectories": []}, "trajectories must be a Trajectory or a non-empty list of them, got []"),
    ],
)
def test_selection_arguments_are_checked(mix, kwargs, message):
    args = {"trajectories": mix, "axis": 2} | kwargs
    with pytest.raises(ParameterError) as err:
        select_axis_motor(
            P, args.pop("trajectories"), _device, DT, args.pop("axis"), example_catalogue(), **args
        )
    assert str(err.value) == message
