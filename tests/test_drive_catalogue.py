"""Motor catalogues and drivetrain files, and the selection of the smallest motor that passes."""

import pytest

from rr4rr_pin import ParameterError, RobotParams, sample, square_task
from rr4rr_pin.balancing import LinearSpring
from rr4rr_pin.drives import Motor, size_axes, with_drives
from rr4rr_pin.drives.catalogue import EXAMPLE, Catalogue, example_catalogue, load_catalogue, select_motor
from rr4rr_pin.drives.drivetrain import example_drivetrain, load_drivetrain
from rr4rr_pin.drives.selection import axis_check, select_axis_motor
from rr4rr_pin.drives.sizing import AxisSizing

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
    with pytest.raises(ParameterError, match=r"motor 1: unknown field\(s\) \['resistance'\]"):
        load_catalogue(bad)
    bad.write_text(MOTOR_TOML.replace("tau_peak = 15.0", "tau_peak = 1.0"))
    with pytest.raises(ParameterError, match=r"motor 1: tau_peak must be >= tau_cont = 5.0 N m, got 1.0"):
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
    with pytest.raises(ParameterError, match=r"needs 4 \[\[axis\]\] tables"):
        load_drivetrain(text)
    p = RobotParams()
    task = sample(p, square_task(T_vert=0.6, T_stop=0.2), dt=5e-3)

    def device(q):
        return LinearSpring.tuned(q, 1.0)

    motor, sizing = select_axis_motor(p, task, device, dt, 2, example_catalogue())
    smaller = [m for m in example_catalogue().by_size() if m.size < motor.size]
    check = axis_check(p, task, device, dt, 2)
    assert sizing.passes and smaller and not any(check(m).passes for m in smaller)
    # the selected rotor is in the robot the check ran: its RMS equals a run with that drivetrain
    chosen = dt.with_drive(2, dt.drives[2].with_motor(motor))
    from rr4rr_pin.drives import drive_task

    run = drive_task(p, task, device(with_drives(p, chosen)), chosen)
    assert size_axes(run.cycle, chosen)[2].rms == sizing.rms


def load_catalogue_from(folder):
    (folder / "m.toml").write_text(MOTOR_TOML)
    return load_catalogue(folder / "m.toml")
