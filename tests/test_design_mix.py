"""The task mix: files (the issue's example), validation, dynamics once per task with payload schedules."""

import numpy as np
import pytest

from rr4rr_pin import ParameterError, WithoutBalancing, simulate
from rr4rr_pin.balancing.base import gravity_moment
from rr4rr_pin.design import TaskMix, TaskSpec, load_mix

ISSUE_EXAMPLE = """
[[task]]
trajectory = "S"
T_vert = 0.55
T_stop = 0.165
payload = 0.5
weight = 1.0
"""


def test_the_issue_example_file_works(tmp_path):
    path = tmp_path / "mix.toml"
    path.write_text(ISSUE_EXAMPLE)
    mix = load_mix(path)
    assert mix.tasks == (TaskSpec("S", 0.55, 0.165, 0.5, 1.0),)


def test_yaml_and_toml_give_the_same_mix(tmp_path):
    (tmp_path / "m.yaml").write_text(
        "task:\n  - {trajectory: S, T_vert: 0.55, T_stop: 0.165, payload: 0.5}\n"
        "  - {waypoints: [[0.8, 0.1, 0.3], [0.6, -0.2, 0.3], [0.7, 0.0, 0.3]], T_vert: 0.7, payload: [0.0, 1.0], weight: 2}\n"
    )
    (tmp_path / "m.toml").write_text(
        ISSUE_EXAMPLE
        + "[[task]]\nwaypoints = [[0.8, 0.1, 0.3], [0.6, -0.2, 0.3], [0.7, 0.0, 0.3]]\nT_vert = 0.7\npayload = [0.0, 1.0]\nweight = 2\n"
    )
    a, b = load_mix(tmp_path / "m.yaml"), load_mix(tmp_path / "m.toml")
    assert a == b
    assert b.tasks[1].trajectory == "waypoints" and b.tasks[1].payload == (0.0, 1.0)
    assert np.array_equal(b.weights, [1.0, 2.0])


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[[task]]\nT_vert = -1\n", "T_vert must be a finite number in (0, 100] s, got -1"),
        ("[[task]]\ntrajectory = 'Q'\n", "trajectory must be one of ['S', 'R', 'waypoints'], got 'Q'"),
        ("[[task]]\nT_vrt = 1\n", "task 0: unknown key(s) ['T_vrt']"),
        (
            "[[task]]\npayload = [0, 1]\n",
            "a payload schedule needs one mass per move (4 for trajectory S), got 2",
        ),
        ("[[task]]\nweight = 0\n", "weight must be a finite number in (0, 1e+09], got 0"),
        ("[[task]]\nwaypoints = [[0.7, 0, 0.3]]\n", "needs waypoints: at least 2 points"),
        ("dt = 0.001\n", "must hold at least one [[task]] table"),
        ("[[task]]\n[extra]\n", "bad.toml: unknown key(s) ['extra']; valid keys: ['task', 'dt']"),
    ],
)
def test_invalid_mix_files_name_the_problem(tmp_path, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(ParameterError) as err:
        load_mix(path)
    assert message in str(err.value)


def test_missing_and_unknown_files(tmp_path):
    with pytest.raises(ParameterError, match="task mix file not found"):
        load_mix(tmp_path / "none.toml")
    (tmp_path / "m.json").write_text("{}")
    with pytest.raises(ParameterError, match=r"must be \.toml, \.yaml or \.yml"):
        load_mix(tmp_path / "m.json")


def test_a_payload_schedule_is_computed_stretch_by_stretch(robot):
    """Section 10's task: no payload on A1A2, A3A4, 1 kg on A2A3, A4A1; equal to simulate's WB torques."""
    spec = TaskSpec("S", 0.967, 0.0, (0.0, 1.0, 0.0, 1.0))
    (dyn,) = TaskMix((spec,)).dynamics(robot)
    tr = spec.sample(robot.params)
    wb = simulate(robot, tr, WithoutBalancing())
    assert np.array_equal(dyn.base.tau, wb.tau)  # the same computation, stretch by stretch
    light, heavy = (
        gravity_moment(robot.params.with_payload(0.0)),
        gravity_moment(robot.params.with_payload(1.0)),
    )
    assert set(np.unique(dyn.gravity)) == {light, heavy}
    assert dyn.params.m_p == 1.0  # the spring must lift the heaviest payload


def test_dynamics_are_computed_once_per_robot(robot):
    mix = TaskMix((TaskSpec("S", 0.8),))
    assert mix.dynamics(robot) is mix.dynamics(robot)
