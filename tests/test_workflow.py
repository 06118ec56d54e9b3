"""A robot of one's own and a two-task mix through design --save, simulate, energy and view --design.

The issue's "done when": the design file that ``design --save`` writes flows
into every command; ``simulate --design`` gives per-task indexes whose
weighted mean is the design's objective (to 1e-9: the designer's basis
moments against Pinocchio with the spring, chunk by chunk), and
``--balancing EB`` / ``TS`` give the design's references; every JSON has a
``units`` table covering every number in it.
"""

import json

import pytest

from rr4rr_pin.app.cli import main
from rr4rr_pin.balancing import TorsionalSpring
from rr4rr_pin.design_file import load_design
from rr4rr_pin.units import units_of

MINE = """\
dt = 0.002

[robot]
m_p = 1.2                # a heavier payload than the paper's
[robot.bars]             # longer aluminium bars, their mass and inertia from their section
length = 0.6
width = 0.03
height = 0.04
material = "aluminium"

[spring]
xS4 = 0.42               # S4 further out along the longer bar

[[task]]
trajectory = "S"
T_vert = 0.6
T_stop = 0.1
weight = 7

[[task]]
name = "feeder"
waypoints = [[0.85, 0.1, 0.3], [0.65, -0.2, 0.3], [0.75, 0.0, 0.3], [0.85, 0.1, 0.3]]
T_vert = 0.7
payload = [0.0, 1.2, 1.2]
weight = 3
"""


def run(capsys, *argv):
    status = main([*argv, "--json"])
    captured = capsys.readouterr()
    assert status == 0, captured.err
    data = json.loads(captured.out)
    assert set(units_of(data, data["units"])) <= set(data["units"])  # every number has its unit
    return data


@pytest.fixture(scope="module")
def mine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("mine")
    (folder / "mine.toml").write_text(MINE)
    return folder


@pytest.mark.parametrize("spring", ["ts", "ls"])
def test_design_then_simulate_gives_the_objective_and_the_references(mine, capsys, spring):
    saved = mine / f"designed_{spring}.toml"
    design = run(
        capsys, "design", "--design", str(mine / "mine.toml"), "--spring", spring, "--save", str(saved)
    )
    file = load_design(saved)
    assert file.with_spring(file.spring) == load_design(mine / "mine.toml").with_spring(file.spring)
    if spring == "ts":  # a TS written over the file keeps where the file puts an LS
        assert file.spring.attachment.xS4 == 0.42
    assert file.spring.kind == spring.upper() and dict(file.spring.values).keys() <= set(
        design["balancing"]["parameters"]
    )
    sim = run(capsys, "simulate", "--design", str(saved))
    shares = [t["share"] for t in sim["tasks"]]
    assert shares == pytest.approx([0.7, 0.3], rel=1e-15) and [t["weight"] for t in sim["tasks"]] == [7, 3]
    mean = sum(t["share"] * t["indexes"]["ICE"] for t in sim["tasks"])
    assert mean == pytest.approx(design["objective"], rel=1e-9)
    assert sim["indexes"]["ICE"] == pytest.approx(design["objective"], rel=1e-9)
    eb = run(capsys, "simulate", "--design", str(saved), "--balancing", "EB")
    assert eb["indexes"]["ICE"] == pytest.approx(design["references"]["EB"], rel=1e-9)
    wb = run(capsys, "simulate", "--design", str(saved), "--balancing", "WB")
    assert wb["indexes"]["ICE"] == pytest.approx(design["references"]["WB"], rel=1e-9)
    # the "tuned" reference: the same device on the same robot, the LS at the input file's points
    tuned = run(capsys, "simulate", "--design", str(mine / "mine.toml"), "--balancing", spring.upper())
    assert tuned["indexes"]["ICE"] == pytest.approx(design["references"]["tuned"], rel=1e-9)
    assert tuned["balancing"]["T_n"] == pytest.approx(0.7 * 0.6 + 0.3 * 0.7, rel=1e-15)


def test_energy_tunes_the_spring_on_the_robot_simulate_tunes_it_on(mine, capsys):
    """The example drives are not the design's: a tuned spring is the same device in both commands."""
    design = str(mine / "mine.toml")
    sim = run(capsys, "simulate", "--design", design, "--balancing", "TS")
    energy = run(capsys, "energy", "--design", design, "--balancing", "TS")
    assert energy["balancing"]["parameters"] == sim["balancing"]["parameters"]
    assert "not the design's" in energy["drive"]


def test_energy_view_and_tune_read_the_same_file(mine, capsys, tmp_path):
    saved = mine / "designed_ts.toml"
    if not saved.exists():
        run(capsys, "design", "--design", str(mine / "mine.toml"), "--save", str(saved))
    file = load_design(saved)
    energy = run(capsys, "energy", "--design", str(saved))
    assert [t["name"] for t in energy["tasks"]][1] == "feeder" and energy["units"]["supply"] == "J"
    assert energy["supply"] == pytest.approx(
        sum(t["share"] * t["supply"] for t in energy["tasks"]), rel=1e-14
    )
    assert energy["balancing"]["parameters"] == {k: v for k, v in file.spring.values}
    tune = run(capsys, "tune", "--design", str(saved), "--tn", "0.8")
    assert tune["payload"] == 1.2  # the file's robot
    assert tune["ts"]["k_ts"] == pytest.approx(TorsionalSpring.tuned(file.params(), 0.8).k_ts, rel=1e-15)
    page = tmp_path / "feeder.html"
    assert main(["view", "--design", str(saved), "--task", "feeder", "--html", str(page)]) == 0
    assert page.stat().st_size > 100_000 and capsys.readouterr().out.strip() == f"wrote {page}"


def test_a_design_file_refuses_task_options_and_params_beside_it(mine, capsys):
    design = str(mine / "mine.toml")
    assert main(["simulate", "--design", design, "--t-vert", "0.5"]) == 2
    assert "--t-vert describes a task, and the design file" in capsys.readouterr().err
    assert main(["simulate", "--design", design, "--params", design]) == 2
    assert "--params and --design both give the robot: give one" in capsys.readouterr().err
    assert main(["view", "--design", design, "--task", "7", "--html", str(mine / "x.html")]) == 2
    assert "task 7 is not in the mix: give a number 0..1 or a name of" in capsys.readouterr().err
    assert main(["simulate", "--design", design, "--csv", design]) == 2  # an input is never an output
    assert "is an input of this command" in capsys.readouterr().err
    assert (mine / "mine.toml").read_text() == MINE


def test_every_command_json_has_units(capsys, tmp_path):
    for argv in (
        ["tune", "--tn", "1"],
        ["simulate", "--dt", "4e-3"],
        ["energy", "--dt", "4e-3", "--cycles-per-year", "1e6", "--grid-intensity", "0.3"],
        [
            "map",
            "--step",
            "0.9",
            "--trajectory",
            "S",
            "--stop-ratio",
            "0",
            "--serial",
            "--out",
            str(tmp_path / "m.nc"),
        ],
    ):
        data = run(capsys, *argv)
        assert data["units"], argv


def test_what_a_user_gets_wrong_is_one_clear_line(mine, capsys, tmp_path):
    design = str(mine / "mine.toml")
    cases = [
        (
            ["simulate", "--design", design, "--balancing", "EB", "--tn", "0.8"],
            "T_n = 0.8 s tunes a spring; EB",
        ),
        (
            ["energy", "--design", design, "--select-by", "energy"],
            "--select-by chooses among the motors --select",
        ),
        (["simulate", "--params", str(tmp_path)], "is a folder, not a file"),
        (["tune", "--params", str(mine / "mine.toml")], "may hold ['robot', 'spring'], not ['dt', 'task']"),
    ]
    for argv, message in cases:
        assert main(argv) == 2, argv
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, (argv, err)
    (tmp_path / "twice.toml").write_text(
        "[[task]]\nname = 'a'\nT_vert = 1\n[[task]]\nname = 'a'\nT_vert = 2\n"
    )
    assert main(["simulate", "--design", str(tmp_path / "twice.toml")]) == 2
    assert (
        "task names must be distinct (a task is chosen by its name), repeated: ['a']"
        in capsys.readouterr().err
    )


def test_device_names_in_either_case_and_tune_at_the_designs_period(mine, capsys):
    design = str(mine / "mine.toml")
    lower = run(capsys, "simulate", "--design", design, "--balancing", "eb")
    upper = run(capsys, "simulate", "--design", design, "--balancing", "EB")
    assert lower == upper
    tune = run(capsys, "tune", "--design", design, "--spring", "TS")
    assert tune["T_n"] == pytest.approx(0.7 * 0.6 + 0.3 * 0.7, rel=1e-15)  # resonance: the tasks' mean T_vert
    assert set(tune) == {"T_n", "payload", "ts", "units"} and tune["ts"]["T_n_check"] == pytest.approx(
        tune["T_n"]
    )
