"""Fuzz suite: every bad input is one clear error (exit 2, one line, the option's name), nothing written.

The CLI table runs in this process through ``rr4rr_pin.app.cli.main(argv)`` (fast); a
representative few run by subprocess as a user would. The API is fuzzed with hypothesis.
"""

import math
import subprocess
import sys

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rr4rr_pin import ParameterError, Robot, RobotParams, Rr4rrError, ShapeError
from rr4rr_pin.app.cli import main
from rr4rr_pin.balancing import LinearSpring
from rr4rr_pin.balancing.natural_motion import free_vibration
from rr4rr_pin.robot.kinematics import ik
from rr4rr_pin.tasks.simulate import simulate
from rr4rr_pin.tasks.trajectories import radial_task, sample, square_task, waypoint_task

HUGE_INT = "9" * 400
PARAMS_FILES = {
    "deep.toml": "a = " + "[" * 5000 + "]" * 5000 + "\n",
    "deep.yaml": "a: " + "[" * 5000 + "]" * 5000 + "\n",
    "huge.toml": "[robot]\nl1 = 1e308\n",
    "digits.toml": f"[robot]\nm1 = {HUGE_INT}\n",
    "range.toml": "[robot]\ntheta1_range = [-1e308, 1e308]\n",
    "scalar.toml": "[robot]\ntheta1_range = 5\n",
    "ambiguous.toml": "l1 = -5.0\n[robot]\nl3 = 0.5\n",
    "broken.yaml": "robot:\n  l1: [1,\n  l3: 2\n",
    "nan.toml": "[robot]\ng = nan\n",
    "text.yaml": "robot:\n  l1: long\n",
    # issue 22: every cause, one file each (A huge integers, B huge values, C bounds, D structures, F a bomb, H YAML)
    "ok.toml": "[robot]\nm_p = 1.0\n",
    "mix.toml": "dt = 0.004\n[[task]]\ntrajectory = 'S'\nT_vert = 0.6\n",
    "hugemix.toml": f"[[task]]\ntrajectory = 'S'\nT_vert = {HUGE_INT}\n",
    "hugewaypoint.toml": f"[[task]]\nwaypoints = [[0.8, 0.1, {HUGE_INT}], [0.6, 0, 0.3]]\n",
    "farspring.toml": "[spring]\nkind = 'LS'\nxS2 = -1e300\n",
    "tabs.yaml": "ts:\n\tk_ts: [1, 2]\n",
    "pytag.yaml": "ts: !!python/object/apply:os.system ['echo hi']\n",
    "oneks.toml": "[ts]\nk_ts = [1.0]\n",
    "threeks.toml": "[ts]\nk_ts = [1.0, 2.0, 3.0]\n",
    "textks.toml": "[ts]\nk_ts = ['1', '2']\n",
    "waypoints5.toml": "[[task]]\nwaypoints = 5\n",
    "flatwaypoints.toml": "[[task]]\nwaypoints = [0.8, 0.1, 0.3]\n",
    "degrees.toml": "[[task]]\nwaypoints = [[0.8, 0.1, 0.3, 90], [0.6, 0, 0.3, 0]]\n",
    "bomb.yaml": "robot:\n  m_p: &a [1, 1, 1, 1, 1, 1, 1, 1, 1]\n  m1: [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n",
    "twice.yaml": "robot:\n  m_p: 1.0\n  m_p: 2.0\n",
    "catalogue5.toml": "catalogue = 5\n",
    "motorlist.toml": "[[axis]]\nmotor = ['a']\n[[axis]]\n[[axis]]\n[[axis]]\n",
}
# (argv, text the one-line message must contain)
CASES = [
    *[
        (["simulate", "--t-vert", v], "--t-vert")
        for v in ("0", "-1", "nan", "inf", "1e308", "1e-308", "x", HUGE_INT)
    ],
    *[(["simulate", "--t-stop", v], "--t-stop") for v in ("-1", "nan", "1e5", "1e308")],
    (["simulate", "--trajectory", "R", "--t-stop", "1000"], "--max-samples"),
    *[(["simulate", "--tn", v], "--tn") for v in ("0", "1e-308", "1e308", "nan")],
    *[(["simulate", "--payload", v], "--payload") for v in ("-1", "1e308", "nan", "inf")],
    *[(["simulate", "--dt", v], "--dt") for v in ("0", "10", "0.2", "1e-308", "1e-7", "nan")],
    *[(["simulate", "--max-samples", v], "--max-samples") for v in ("0", "1.5", "1e9", "-3", HUGE_INT)],
    (["simulate", "--dt", "1e-6"], "--max-samples"),
    (["simulate", "--balancing", "XX"], "--balancing"),
    (["simulate", "--method", "euler"], "--method"),
    (["simulate", "--trajectory", "Q"], "--trajectory"),
    (["simulate", "--csv", "/dev/null"], "--csv"),
    (["simulate", "--csv", "/dev/full"], "--csv"),
    (["simulate", "--csv", "."], "--csv"),
    (["simulate", "--csv", "no/such/folder/x.csv"], "--csv"),
    *[(["tune", "--tn", v], "--tn") for v in ("0", "-1", "1e-308", "1e308", "nan", "")],
    (["tune"], "--tn"),
    (["tune", "--tn", "1", "--payload", "1e308"], "--payload"),
    (["tune", "--tn", "1", "--spring", "xx"], "--spring"),
    *[(["map", "--step", v], "--step") for v in ("0", "1e-308", "1e-6", "nan", "1e308")],
    (["map", "--min", "0"], "--min"),
    (["map", "--min", "3"], "--min"),
    (["map", "--max", "1e308"], "--max"),
    (["map", "--min", "1", "--max", "1"], "--min"),
    *[(["map", "--dt", v], "--dt") for v in ("0.5", "1e-308", "1e308", "0.05")],
    *[(["map", "--stop-ratio", *v], "--stop-ratio") for v in (["-1"], ["1e308"], ["0", "0"], ["nan"])],
    (["map", "--trajectory", "S", "S"], "--trajectory"),
    (["map", "--trajectory", "X"], "--trajectory"),
    (["map", "--out", "/dev/full"], "--out"),
    (["map", "--out", "."], "--out"),
    (["map", "--max-cells", "0"], "--max-cells"),
    (["map", "--step", "0.001"], "--max-cells"),
    (["map", "--method", "x"], "--method"),
    (["reproduce", "--out", "/dev/null"], "--out"),
    (["reproduce", "--out", "occupied"], "--out"),
    (["reproduce", "--out", "."], "--out"),  # the working folder is never wiped
    (["reproduce", "--out", "params.json"], "--out"),  # a file: refused at once, not after the run
    (["reproduce", "--out", "params.json/sub"], "--out"),
    (["view", "--html", "/dev/null"], "--html"),
    (["view", "--seconds", "0"], "--seconds"),
    (["view", "--seconds", "nan"], "--seconds"),
    (["view", "--t-vert", "nan"], "--t-vert"),
    (["frobnicate"], "frobnicate"),
    *[(["simulate", "--params", name], name) for name in PARAMS_FILES if name != "ok.toml"],
    (["simulate", "--params", "missing.toml"], "missing.toml"),
    (["design", "--tasks", "hugemix.toml"], "T_vert"),
    (["simulate", "--design", "hugewaypoint.toml"], "waypoint 0 z"),
    (["simulate", "--design", "farspring.toml"], "xS2"),
    *[
        (["design", "--tasks", "mix.toml", "--bounds", b], b)
        for b in ("tabs.yaml", "pytag.yaml", "oneks.toml", "threeks.toml", "textks.toml")
    ],
    (["simulate", "--design", "waypoints5.toml"], "waypoints must be a list of points"),
    (["simulate", "--design", "flatwaypoints.toml"], "waypoints must be a list of points"),
    (["simulate", "--design", "degrees.toml"], "radians, not degrees"),
    (["simulate", "--design", "bomb.yaml"], "anchors and aliases"),
    (["simulate", "--design", "twice.yaml"], "duplicate key"),
    (["energy", "--catalogue", "catalogue5.toml"], "catalogue5.toml"),
    (["energy", "--drive", "motorlist.toml"], "motorlist.toml"),
    (["simulate", "--tn", "\u0661"], "--tn"),  # an Arabic-Indic one is not the number 1
    (["simulate", "--params", "ok.toml", "--csv", "ok.toml"], "is an input of this command"),
    (["map", "--params", "ok.toml", "--out", "ok.toml"], "is an input of this command"),
    (["view", "--params", "ok.toml", "--html", "ok.toml"], "is an input of this command"),
    (["design", "--tasks", "mix.toml", "--save", "mix.toml"], "is an input of this command"),
    (["simulate", "--params", "params.json"], "params.json"),
]
FIELD_NAMES = {
    "huge.toml": "l1",
    "digits.toml": "m1",
    "range.toml": "theta1_range",
    "scalar.toml": "theta1_range",
}


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    for name, text in PARAMS_FILES.items():
        (tmp_path / name).write_text(text)
    (tmp_path / "params.json").write_text("{}")
    (tmp_path / "occupied").mkdir()
    (tmp_path / "occupied" / "thesis.tex").write_text("mine")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def snapshot(folder):
    return sorted((str(p.relative_to(folder)), p.stat().st_size) for p in folder.rglob("*"))


def run_inprocess(argv, capsys):
    try:
        status = main(argv)
    except SystemExit as exit_:  # argparse's errors
        status = exit_.code
    captured = capsys.readouterr()
    return status, captured.out, captured.err


@pytest.mark.parametrize("argv, expected", CASES, ids=[" ".join(a)[:60] for a, _ in CASES])
def test_cli_user_errors(argv, expected, workdir, capsys):
    before = snapshot(workdir)
    status, out, err = run_inprocess(argv, capsys)
    assert status == 2, (status, out, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("rr4rr: error:"), err
    assert "Traceback" not in err and len(err) < 500  # one short line, not a 400-digit echo
    assert expected in lines[0], lines[0]
    field = FIELD_NAMES.get(argv[-1])
    if field is not None:
        assert field in lines[0], lines[0]
    assert snapshot(workdir) == before  # nothing written, nothing removed


SUBPROCESS_CASES = [
    (["simulate", "--payload", "1e308", "--json"], "--payload"),
    (["simulate", "--dt", "10"], "--dt"),
    (["map", "--step", "1e-6"], "--step"),
    (["simulate", "--design", "bomb.yaml"], "anchors and aliases"),
    (["design", "--tasks", "mix.toml", "--bounds", "pytag.yaml"], "pytag.yaml"),
    (["reproduce", "--out", "occupied"], "--out"),
]


@pytest.mark.parametrize("argv, expected", SUBPROCESS_CASES)
def test_cli_user_errors_as_a_user_runs_them(argv, expected, workdir):
    run = subprocess.run(
        [sys.executable, "-m", "rr4rr_pin.app.cli", *argv], capture_output=True, text=True, timeout=120
    )
    assert run.returncode == 2 and run.stdout == ""
    assert len(run.stderr.splitlines()) == 1 and expected in run.stderr and "Traceback" not in run.stderr
    assert (workdir / "occupied" / "thesis.tex").read_text() == "mine"


def test_json_is_always_valid(capsys):
    import json

    status, out, err = run_inprocess(["simulate", "--json", "--t-vert", "0.5", "--payload", "1000"], capsys)
    assert status == 0, err
    json.loads(out, parse_constant=lambda c: pytest.fail(f"{c} in JSON"))


# ------------------------------------------------------------------------------------------- API
NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10**400), max_value=10**400),
    st.sampled_from([0.0, -0.0, 1e-308, 1e308, 0.5, 1.0, 2.0, np.int64(1), np.float32(0.7)]),
)
SETTINGS = settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)


@SETTINGS
@given(field=st.sampled_from(["l1", "m1", "IG1", "g", "m_p", "lG1", "IP3xx"]), value=NUMBERS)
def test_params_are_valid_or_refused(field, value):
    try:
        params = RobotParams().replace(**{field: value})
    except ParameterError as err:
        assert field in str(err) and len(str(err)) < 400
    else:
        assert math.isfinite(float(getattr(params, field)))


@SETTINGS
@given(T_vert=NUMBERS, T_stop=NUMBERS, dt=NUMBERS)
def test_tasks_are_finite_or_refused(T_vert, T_stop, dt):
    try:
        tr = sample(RobotParams(), square_task(T_vert, T_stop), dt=dt, max_samples=20_000)
    except Rr4rrError as err:
        assert isinstance(err, ParameterError) or "unreachable" in str(err) or "workspace" in str(err)
    else:
        assert np.all(np.isfinite(tr.theta_dd)) and np.all(np.isfinite(tr.t))


@SETTINGS
@given(payload=NUMBERS)
def test_simulate_never_returns_nan(payload, robot):
    try:
        tr = sample(robot.params, square_task(1.0, payload=payload), dt=0.01)
        result = simulate(robot, tr, LinearSpring.tuned(robot.params, 1.0))
    except ParameterError:
        return
    assert np.all(np.isfinite(result.tau)) and math.isfinite(result.ice)


@pytest.mark.parametrize("elbow", [0, 2, 1.5, True, "1", None])
def test_elbow_is_a_parameter_error(elbow):
    with pytest.raises(ParameterError, match="elbow must be"):
        ik(RobotParams(), [0.707, 0.0, 0.3, 0.0], elbow=elbow)
    with pytest.raises(ParameterError, match="elbow must be"):
        sample(RobotParams(), square_task(), elbow=elbow)


@pytest.mark.parametrize("method", ["euler", None, 3])
def test_method_is_a_parameter_error(method, robot):
    tr = sample(robot.params, square_task(), dt=0.01)
    with pytest.raises(ParameterError, match="method must be one of"):
        simulate(robot, tr, LinearSpring.tuned(robot.params, 1.0), method=method)


def test_api_types_and_shapes():
    with pytest.raises(ParameterError, match="directions must be an integer >= 1, got 1.5"):
        radial_task(directions=1.5)
    tr = sample(RobotParams(), square_task(T_vert=np.int64(1)), dt=0.01)  # numpy scalars are numbers
    assert tr.duration == pytest.approx(4.0, rel=1e-12)  # four moves of 1 s, exactly
    with pytest.raises(ParameterError, match=r"shape \(K, 3\) or \(K, 4\).*\(3, 5\)"):
        waypoint_task(np.zeros((3, 5)))
    with pytest.raises(ParameterError, match="T_vert must be a finite number"):
        square_task(T_vert="1")
    with pytest.raises(ParameterError, match="dt = 10 s resolves the shortest move"):
        sample(RobotParams(), square_task(1.0), dt=10)
    with pytest.raises(ParameterError, match="above max_samples = "):
        sample(RobotParams(), square_task(1.0, 1e5))


def test_robot_inputs_nan_and_broadcast(robot):
    theta = robot.ik([0.707, 0.0, 0.3, 0.0])
    with pytest.raises(ParameterError, match="guess must be finite"):
        robot.closed_configuration(theta, guess=np.full(robot.model.nq, np.nan))
    nan_forces = [pin.Force(np.full(6, np.nan)) for _ in range(robot.model.njoints)]
    with pytest.raises(ShapeError, match="fext must be finite"):
        robot.inverse_dynamics(theta, np.zeros(4), np.zeros(4), fext=nan_forces)
    with pytest.raises(ShapeError, match=r"theta_d must have the shape of theta \(3, 4\), got \(1, 4\)"):
        robot.inverse_dynamics(np.tile(theta, (3, 1)), np.zeros((1, 4)), np.zeros((3, 4)))


@pytest.mark.parametrize("periods", [math.nan, math.inf, -1.0])
def test_free_vibration_refuses_bad_periods(periods):
    robot = Robot()
    with pytest.raises(ParameterError, match="periods"):
        free_vibration(robot, LinearSpring.tuned(robot.params, 1.0), 0.1, periods=periods)


def test_sweep_refuses_unknown_executor_and_too_large_maps():
    from rr4rr_pin.maps.sweep import grid_from_step, sweep

    with pytest.raises(ParameterError, match="executor must be"):
        sweep(T_n=[1.0, 1.1], T_vert=[1.0, 1.1], trajectories=["S"], stop_ratios=[0.0], executor="thread")
    with pytest.raises(ParameterError, match="above max_cells = 3"):
        sweep(T_n=[1.0, 1.1], T_vert=[1.0, 1.1], trajectories=["S"], stop_ratios=[0.0], max_cells=3)
    with pytest.raises(ParameterError, match="above max_points"):
        grid_from_step(1e-308)
    with pytest.raises(ParameterError, match="trajectories must be distinct"):
        sweep(T_n=[1.0, 1.1], T_vert=[1.0, 1.1], trajectories=["S", "S"], executor="serial")


@pytest.mark.parametrize("T_n", [1e-308, 10**400, math.nan, 0.0, "1"])
@pytest.mark.parametrize("kind", ["TS", "LS"])
def test_tuning_names_the_period(kind, T_n):
    from rr4rr_pin.balancing import TorsionalSpring

    device = TorsionalSpring if kind == "TS" else LinearSpring
    with pytest.raises(ParameterError, match="T_n"):
        device.tuned(RobotParams(), T_n)


QUIET_SUCCESSES = [
    ["tune", "--tn", "0.6"],
    ["simulate", "--balancing", "LS", "--t-vert", "0.5", "--payload", "1000"],
    ["simulate", "--design", "degrees_ok.toml", "--balancing", "TS"],
    ["design", "--tasks", "mix.toml", "--spring", "ls", "--quiet"],
    ["design", "--tasks", "mix.toml", "--bounds", "narrow.toml", "--quiet"],
    ["energy", "--design", "mix.toml", "--json"],
    ["map", "--step", "0.2", "--out", "m.nc", "--serial"],
]


@pytest.mark.parametrize("argv", QUIET_SUCCESSES, ids=[" ".join(a)[:60] for a in QUIET_SUCCESSES])
def test_a_success_prints_no_warning(argv, workdir, capsys):
    """Exit 0 means a clean run: nothing on stderr, no Python warning (a NaN slack, a divide by zero)."""
    import warnings

    (workdir / "degrees_ok.toml").write_text(
        "[[task]]\nwaypoints = [[0.8, 0.1, 0.3, 1.2], [0.6, 0, 0.3, 0]]\n"
    )
    (workdir / "narrow.toml").write_text("[ts]\ntheta3n = [2.0, 2.5]\n")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        status, out, err = run_inprocess(argv, capsys)
    assert status == 0 and err == "", err
    assert [str(w.message) for w in caught] == []
