"""The ``rr4rr energy`` command: numbers from the API, user errors in one line with status 2."""

import json

import pytest

from rr4rr_pin import RobotParams, sample, square_task
from rr4rr_pin.app.cli import main
from rr4rr_pin.balancing import LinearSpring
from rr4rr_pin.drives import drive_task, example_drivetrain, with_drives

DRIVE = """
[driver]
mode = "dc_bus"
efficiency = 0.5
[[axis]]
motor = "SV-2.4"
gear_ratio = 50.0
[[axis]]
motor = "SV-1.3"
gear_ratio = 50.0
[[axis]]
motor = "DD-40"
[[axis]]
motor = "SV-0.3"
gear_ratio = 20.0
"""


def test_energy_json_is_the_api(capsys):
    assert main(["energy", "--t-vert", "0.8", "--t-stop", "0.16", "--dt", "4e-3", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    dt = example_drivetrain()
    p = with_drives(RobotParams(), dt)
    task = sample(p, square_task(0.8, 0.16), dt=4e-3)
    # the example drives are not the design's: the spring is tuned on the robot without their rotors
    e = drive_task(p, task, LinearSpring.tuned(RobotParams(), 0.8), dt).cycle.energy
    (task_out,) = out["tasks"]
    assert out["supply"] == pytest.approx(e.supply, rel=1e-12)  # the same computation
    assert task_out["supply"] == out["supply"] and out["units"]["supply"] == "J"
    assert len(task_out["axes"]) == 4 and all("margins" in a for a in task_out["axes"])
    assert out["units"]["margins"].startswith("- (fraction")


def test_energy_with_a_drive_file_and_a_year(tmp_path, capsys):
    f = tmp_path / "drive.toml"
    f.write_text(DRIVE)
    args = [
        "energy",
        "--drive",
        str(f),
        "--dt",
        "4e-3",
        "--cycles-per-year",
        "1e6",
        "--grid-intensity",
        "0.3",
    ]
    assert main([*args, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["driver"] == "dc_bus" and out["tasks"][0]["axes"][2]["motor"] == "DD-40"
    assert out["year"]["energy"] == pytest.approx(1e6 * out["supply"], rel=1e-12)  # J, SI
    assert out["year"]["co2"] == pytest.approx(0.3 * out["year"]["energy"] / 3.6e6, rel=1e-12)
    assert out["units"]["energy"].startswith("J") and out["units"]["co2"] == "kg CO2"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--drive", "missing.toml"], "rr4rr: error: drivetrain file not found: missing.toml\n"),
        (
            ["--cycles-per-year", "3"],
            "rr4rr: error: a line's year needs both --cycles-per-year and --grid-intensity\n",
        ),
    ],
)
def test_energy_user_errors(args, message, capsys):
    assert main(["energy", "--dt", "4e-3", *args]) == 2
    assert capsys.readouterr().err == message


OWN_MOTORS = """
[catalogue]
name = "mine"

[[motor]]
name = "DD-30"
k_t = 3.0
R = 1.3
J_m = 7.0e-3
tau_cont = 30.0
tau_peak = 90.0
speed_max = 45.0
voltage = 320.0
"""


def test_select_picks_the_smallest_passing_motor_of_the_example_and_an_own_catalogue(tmp_path, capsys):
    from rr4rr_pin.drives import axis_check, example_catalogue, load_catalogue
    from rr4rr_pin.drives.drivetrain import example_drivetrain
    from rr4rr_pin.tasks.spec import TaskSpec

    (tmp_path / "motors.toml").write_text(OWN_MOTORS)
    argv = ["energy", "--t-vert", "0.5", "--t-stop", "0.1", "--dt", "4e-3", "--balancing", "EB"]
    assert main([*argv, "--catalogue", str(tmp_path / "motors.toml"), "--select", "J3", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    chosen = out["selection"]["motor"]["name"]
    catalogue = example_catalogue().merged(load_catalogue(tmp_path / "motors.toml"))
    assert "DD-30" in {t["motor"] for t in out["selection"]["tried"]}  # the own motors are added, not instead
    p = with_drives(RobotParams(), example_drivetrain())
    task = TaskSpec("S", 0.5, 0.1).sample(p, 4e-3)
    from rr4rr_pin.balancing import ExactBalancing

    check = axis_check(RobotParams(), task, lambda q: ExactBalancing(), example_drivetrain(), 2)
    passing = [m for m in catalogue.by_size() if check(m).passes]  # an independent loop
    assert chosen == passing[0].name and out["tasks"][0]["axes"][2]["motor"] == chosen
    assert out["tasks"][0]["axes"][2]["passes"] and out["units"]["supply"] == "J"
    assert (
        main([*argv, "--catalogue", str(tmp_path / "motors.toml"), "--catalogue-only", "--select", "J3"]) == 2
    )
    assert "no motor of catalogue 'mine' passes" in capsys.readouterr().err  # DD-30 alone is too weak here


def test_a_motor_name_in_both_catalogues_is_refused(tmp_path, capsys):
    (tmp_path / "motors.toml").write_text(OWN_MOTORS.replace("DD-30", "DD-40"))
    assert (
        main(["energy", "--dt", "4e-3", "--catalogue", str(tmp_path / "motors.toml"), "--select", "J3"]) == 2
    )
    assert "motor 'DD-40' is in catalogue" in capsys.readouterr().err
