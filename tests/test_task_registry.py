"""One word, one task: "S" is the same square for a robot in Python, every command, mix and design files."""

import json

import numpy as np
import pytest

from rr4rr_pin import ExactBalancing, Robot, RobotParams
from rr4rr_pin.app.cli import build_parser, main
from rr4rr_pin.design import design_spring
from rr4rr_pin.errors import ParameterError
from rr4rr_pin.maps.cell import TRAJECTORIES, scenario
from rr4rr_pin.robot.links import stretch_links
from rr4rr_pin.tasks.mix import load_mix
from rr4rr_pin.tasks.registry import KINDS, NAMED, TASKS, task_kind
from rr4rr_pin.tasks.simulate import simulate
from rr4rr_pin.tasks.spec import TaskSpec, load_waypoints
from rr4rr_pin.tasks.trajectories import sample, square_task, task_frame

#: A robot whose reach is not the paper's: the default square is placed for it.
MINE = stretch_links(RobotParams(m_p=1.2), l1=0.55)
PARAMS = "[robot]\nm_p = 1.2\n[robot.stretch]\nl1 = 0.55\n"


def _csv_columns(path):
    header = path.read_text().splitlines()[0].split(",")
    table = np.loadtxt(path, delimiter=",", skiprows=1)
    return {name: table[:, i] for i, name in enumerate(header)}


def test_the_same_square_from_python_the_cli_a_mix_and_a_design_file(tmp_path, capsys):
    (tmp_path / "mine.toml").write_text(PARAMS)
    (tmp_path / "mix.toml").write_text("[[task]]\ntrajectory = 'S'\nT_vert = 0.6\nT_stop = 0.1\n")
    (tmp_path / "design.toml").write_text(PARAMS + "[[task]]\ntrajectory = 'S'\nT_vert = 0.6\nT_stop = 0.1\n")
    python = TaskSpec("S", 0.6, 0.1).sample(MINE)
    builder = sample(MINE, square_task(0.6, 0.1, params=MINE))
    mix = load_mix(tmp_path / "mix.toml").tasks[0].sample(MINE)
    for other in (builder, mix):
        assert np.array_equal(other.theta, python.theta) and np.array_equal(other.x, python.x)
    centre, d = task_frame(MINE)
    assert centre[0] == pytest.approx(0.707 * 1.05, rel=1e-15) and d == pytest.approx(0.21, rel=1e-15)
    csv = tmp_path / "cli.csv"
    argv = ["simulate", "--params", str(tmp_path / "mine.toml"), "--t-vert", "0.6", "--t-stop", "0.1"]
    assert main([*argv, "--csv", str(csv), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    cli = _csv_columns(csv)
    assert (
        main(["simulate", "--design", str(tmp_path / "design.toml"), "--csv", str(tmp_path / "d.csv")]) == 0
    )
    design = _csv_columns(tmp_path / "d.csv")
    for columns in (cli, design):
        theta = np.column_stack([columns[f"theta{j}_rad"] for j in range(1, 5)])
        assert np.array_equal(theta, python.theta)  # %.17g: the very same floats
        assert np.array_equal(columns["x_m"], python.x[:, 0])
    assert out["tasks"][0]["centre"] == list(centre) and out["tasks"][0]["size"] == d


def test_simulate_and_the_designer_report_the_same_eb_on_another_robot(tmp_path, capsys):
    """The issue's example: S, 0.6 s, 0.1 s stop on a robot of its own; one square, one EB ICE."""
    (tmp_path / "mine.toml").write_text(PARAMS)
    argv = ["simulate", "--params", str(tmp_path / "mine.toml"), "--t-vert", "0.6", "--t-stop", "0.1"]
    assert main([*argv, "--balancing", "EB", "--json"]) == 0
    cli = json.loads(capsys.readouterr().out)["indexes"]["ICE"]
    robot = Robot(MINE)
    design = design_spring([TaskSpec("S", 0.6, 0.1)], "ts", "ice", robot=robot)
    direct = simulate(robot, TaskSpec("S", 0.6, 0.1).sample(MINE), ExactBalancing()).ice
    assert cli == pytest.approx(direct, rel=1e-12)  # chunked and whole: the same sums
    assert design.references["EB"] == pytest.approx(cli, rel=1e-9)  # basis moments vs Pinocchio


def test_the_registry_feeds_every_choice():
    assert KINDS == ("S", "R", "waypoints") and NAMED == ("S", "R") and TRAJECTORIES == NAMED
    parser = build_parser(["simulate"])
    sub = next(a for a in parser._actions if a.dest == "command").choices["simulate"]
    assert next(a for a in sub._actions if a.dest == "trajectory").choices == NAMED
    assert TASKS["S"].figure == "Fig. 7" and TASKS["R"].figure == "Fig. 13"
    with pytest.raises(ParameterError, match=r"trajectory must be one of \['S', 'R', 'waypoints'\], got 'Q'"):
        task_kind("Q")
    with pytest.raises(ParameterError, match=r"trajectory must be one of \['S', 'R'\], got 'waypoints'"):
        scenario("waypoints", 0.0, 1.0)


@pytest.mark.parametrize(
    ("spec", "moves", "cycle"),
    [
        (TaskSpec("S", 0.6, 0.1), 4, 4 * 0.7),
        (TaskSpec("R", 0.5, 0.2), 24, 24 * 0.5 + 12 * 0.2),
        (
            TaskSpec("waypoints", 0.8, 0.1, waypoints=((0.8, 0.1, 0.3), (0.6, 0.0, 0.3), (0.7, 0, 0.3))),
            2,
            1.8,
        ),
    ],
)
def test_a_kind_knows_its_moves_and_its_cycle(spec, moves, cycle):
    assert spec.n_moves == moves == len(spec.moves(MINE))
    assert spec.duration == pytest.approx(cycle, rel=1e-15)
    assert spec.sample(MINE, 1e-2).duration == pytest.approx(cycle, rel=1e-12)


def test_a_task_table_round_trips_and_refuses_what_makes_no_task():
    spec = TaskSpec("S", 0.55, 0.165, (0.0, 1.0, 0.0, 1.0), 7.0, centre=(0.8, 0.0, 0.3), size=0.15, name="a")
    assert TaskSpec.from_dict(spec.to_dict()) == spec
    with pytest.raises(ParameterError, match="centre places S and R; waypoints are given as points"):
        TaskSpec("waypoints", 1.0, waypoints=((0.8, 0, 0.3), (0.7, 0, 0.3)), centre=(0.8, 0.0, 0.3))
    with pytest.raises(
        ParameterError, match=r"waypoint 1 theta \(radians, not degrees\) must be a finite number in"
    ):
        TaskSpec("waypoints", 1.0, waypoints=((0.8, 0, 0.3, 0.0), (0.7, 0, 0.3, 90.0)))
    with pytest.raises(ParameterError, match=r"task 3: waypoints must be a list of points"):
        TaskSpec.from_dict({"waypoints": 5}, "task 3")
    with pytest.raises(ParameterError, match=r"size must be a finite number in \(0, 100\] m, got -0.1"):
        TaskSpec("S", size=-0.1)


def test_waypoints_from_a_csv_and_from_toml(tmp_path):
    (tmp_path / "w.csv").write_text("x_m,y_m,z_m,theta_rad\n0.8,0.1,0.3,0\n# a comment\n0.6,-0.2,0.3,0.5\n")
    assert load_waypoints(tmp_path / "w.csv") == ((0.8, 0.1, 0.3, 0.0), (0.6, -0.2, 0.3, 0.5))
    (tmp_path / "w.toml").write_text("waypoints = [[0.8, 0.1, 0.3], [0.6, -0.2, 0.3]]\n")
    assert load_waypoints(tmp_path / "w.toml") == ((0.8, 0.1, 0.3), (0.6, -0.2, 0.3))
    (tmp_path / "bad.csv").write_text("0.8,0.1\n")
    with pytest.raises(ParameterError, match=r"bad.csv: line 1 must be 3 or 4 numbers x, y, z\[, theta\]"):
        load_waypoints(tmp_path / "bad.csv")


def test_waypoints_from_the_command_line(tmp_path, capsys):
    (tmp_path / "w.csv").write_text("0.8,0.1,0.3\n0.6,-0.2,0.3\n0.7,0.0,0.3\n")
    assert main(["simulate", "--waypoints", str(tmp_path / "w.csv"), "--t-vert", "0.7", "--json"]) == 0
    (task,) = json.loads(capsys.readouterr().out)["tasks"]
    assert task["trajectory"] == "waypoints" and task["waypoints"][1] == [0.6, -0.2, 0.3]
    expected = TaskSpec("waypoints", 0.7, waypoints=load_waypoints(tmp_path / "w.csv"))
    assert task["indexes"]["ICE"] > 0 and task["cycle"] == pytest.approx(expected.duration, rel=1e-12)
    assert main(["simulate", "--waypoints", str(tmp_path / "w.csv"), "--trajectory", "S"]) == 2
    assert "--trajectory places S and R, not waypoints" in capsys.readouterr().err
