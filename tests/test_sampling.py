"""The fused sampling kernel (numpy and numba) equals the reference path of ``sample``, errors included.

A window of a task's segments (a chunk of a long move) samples the same floats as the whole task.
"""

import math

import numpy as np
import pytest

from rr4rr_pin import RobotParams, UnreachableError
from rr4rr_pin.errors import ShapeError
from rr4rr_pin.robot.kinematics import NearSingularWarning
from rr4rr_pin.tasks import trajectories
from rr4rr_pin.tasks.trajectories import (
    Window,
    radial_task,
    sample,
    sample_windows,
    segments,
    square_task,
    waypoint_task,
)

P = RobotParams()
PATHS = [False, True]  # use_numba
EXACT = ("t", "payload", "phase", "moving")
# Same operations on the same numbers, the same numpy calls for arcsin, cos and arctan2 (Eq. 2): bit for bit.
SAME_BITS = ("x", "xd", "xdd", "theta")
# theta_d, theta_dd use sines and cosines from the IK's own legs instead of sin/cos of the rounded angles
# (a few ulps apart, ~1e-16 on values of order 1) and a precomputed inverse of J, amplified by the
# Jacobian's conditioning ~1 / |sin(theta2)| <= 10 on these tasks: ~1e-15 (measured 1.4e-15 at worst on
# the map's tasks); 1e-12 relative to each column's largest value leaves a 100x margin.
REL = 1e-12


def relative(a, b):
    scale = np.abs(b).max(axis=0)
    return float((np.abs(a - b).max(axis=0) / np.where(scale > 0, scale, 1.0)).max())


def assert_same(got, ref, use_numba):
    for name in EXACT:
        assert np.array_equal(getattr(got, name), getattr(ref, name)), name
    assert got.label == ref.label
    for name in SAME_BITS:
        if use_numba:  # the compiled stages: no fused multiply-add, so bit for bit in practice too
            assert relative(getattr(got, name), getattr(ref, name)) < REL, name
        else:
            assert np.array_equal(getattr(got, name), getattr(ref, name)), name
    for name in ("theta_d", "theta_dd"):
        assert relative(getattr(got, name), getattr(ref, name)) < REL, name


def random_waypoints(seed, n=6):
    """Points in the reachable annulus (away from the singular arm), orientations over several turns."""
    rng = np.random.default_rng(seed)
    r = rng.uniform(0.35, 0.85, n)
    phi = rng.uniform(-0.6, 0.6, n)
    z = rng.uniform(0.25, 0.4, n)
    theta = rng.uniform(-9.0, 9.0, n)  # theta4 wraps by whole turns into its range
    return np.column_stack((r * np.cos(phi), r * np.sin(phi), z, theta))


TASKS = {
    "S, stops and payloads per move": lambda: square_task(
        [0.8, 1.0, 1.3, 0.6], [0.1, 0.0, 0.35, 0.2], payload=[1.0, 0.0, 2.5, 0.5]
    ),
    "R, stop and payload": lambda: radial_task(0.7, 0.3, payload=1.5),
    "waypoints 0": lambda: waypoint_task(random_waypoints(0), [0.5, 0.9, 1.1, 0.7, 1.6], 0.1, rise=0.05),
    "waypoints 1": lambda: waypoint_task(
        random_waypoints(1), 0.8, [0.0, 0.2, 0.0, 0.4, 0.1], [0, 1, 2, 3, 4]
    ),
}


@pytest.mark.parametrize("use_numba", PATHS)
@pytest.mark.parametrize("elbow", [1, -1])
@pytest.mark.parametrize("task", list(TASKS))
def test_fused_kernel_equals_the_reference(task, elbow, use_numba):
    moves = TASKS[task]()
    ref = sample(P, moves, dt=2e-3, elbow=elbow, label=task, fused=False)
    got = sample(P, moves, dt=2e-3, elbow=elbow, label=task, use_numba=use_numba)
    assert_same(got, ref, use_numba)
    assert np.abs(np.sin(ref.theta[:, 1])).min() > 0.1  # the conditioning assumed by REL


def test_the_default_path_follows_the_switch(monkeypatch):
    moves = square_task(1.0, 0.2)
    ref = sample(P, moves, fused=False)
    assert_same(sample(P, moves), ref, use_numba=True)
    monkeypatch.setenv("RR4RR_NUMBA", "0")
    assert_same(sample(P, moves), ref, use_numba=False)


@pytest.mark.parametrize("use_numba", PATHS)
def test_the_fused_kernel_does_not_run_the_reference(monkeypatch, use_numba):
    def refuse(*args, **kwargs):
        raise AssertionError("the reference path ran")

    monkeypatch.setattr(trajectories, "_reference_motion", refuse)
    tr = sample(P, radial_task(1.0, 0.2), use_numba=use_numba)
    assert tr.theta.shape == (len(tr.t), 4)


def error_of(params, moves, **options):
    with pytest.raises(UnreachableError) as info:
        sample(params, moves, dt=1e-2, **options)
    return str(info.value)


@pytest.mark.parametrize(
    "params, point, message",
    [
        (P, (0.5, 0.2, 0.95, 0.0), "outside the vertical reach of the bars"),  # z above the bars' reach
        (P, (1.2, 0.0, 0.3, 0.0), "outside the annulus"),  # beyond the horizontal reach
        (P.replace(theta2_range=(-math.radians(145), math.radians(60))), (0.8, 0.2, 0.3, 0.0), "theta2 ="),
    ],
)
@pytest.mark.parametrize("use_numba", PATHS)
def test_points_out_of_reach_raise_the_reference_errors(monkeypatch, params, point, message, use_numba):
    """Each check of the fused stages (vertical, horizontal, joint limits) hands over to the reference."""
    monkeypatch.setattr(trajectories, "check_reachable", lambda *args: None)  # let the path reach them
    moves = waypoint_task([(0.6, 0.0, 0.3, 0.0), point], 1.0)
    expected = error_of(params, moves, fused=False)
    assert expected.startswith("the path leaves the workspace: ") and message in expected
    assert error_of(params, moves, use_numba=use_numba) == expected


@pytest.mark.parametrize("use_numba", PATHS)
def test_unreachable_waypoints_are_named_as_before(use_numba):
    moves = waypoint_task([(0.6, 0.0, 0.3), (1.5, 0.0, 0.3)], 1.0)
    assert error_of(P, moves, use_numba=use_numba) == error_of(P, moves, fused=False)
    assert error_of(P, moves, use_numba=use_numba).startswith("waypoint 1 [1.5, 0.0, 0.3] is unreachable")


@pytest.mark.parametrize("use_numba", PATHS)
def test_a_path_into_the_singularity_warns_and_fails_as_before(use_numba):
    """The extended arm (theta2 = 0) at the end of the move: the fused stages hand over to the reference."""
    moves = waypoint_task([(0.6, 0.0, 0.4), (P.l1 + P.l3, 0.0, P.l0 - P.l5)], 1.0, rise=0.0)
    messages = []
    for options in ({"fused": False}, {"use_numba": use_numba}):
        with pytest.warns(NearSingularWarning, match="extended-arm singularity"), np.errstate(all="ignore"):
            with pytest.raises(ShapeError) as info:  # the reference divides by det J = 0
                sample(P, moves, dt=1e-2, **options)
        messages.append(str(info.value))
    assert messages[0] == messages[1]
    assert messages[0].startswith("theta_d must be finite")


@pytest.mark.parametrize(
    "duration, steps",
    [(1.0, 500), (0.7, 350), (0.01, 1), (0.35, 175), (1234.5678, 1234568), (3e-300, 40), (1e-322, 40)],
)  # the last: a step that underflows to 0, where numpy divides first
def test_a_window_of_a_grid_is_linspace_bit_for_bit(duration, steps):
    """A window's times are ``np.linspace(0, D, steps + 1)[lo:hi]``, computed without the rest."""
    grid = np.linspace(0.0, duration, steps + 1)
    whole = Window(0, True, duration, steps, 0, steps + 1)
    assert np.array_equal(whole.times(), grid)
    for size in (2, 3, 97, steps + 1):
        windows = whole.split(size)
        assert windows[0].lo == 0 and windows[-1].hi == steps + 1
        assert all(w.hi - w.lo <= max(size, 2) for w in windows)
        assert all(a.hi - 1 == b.lo for a, b in zip(windows, windows[1:], strict=False))  # shared samples
        for w in windows[:3] + windows[-3:]:
            assert np.array_equal(w.times(), grid[w.lo : w.hi]), (size, w)


WINDOWED = {
    "S, stops and payloads per move": TASKS["S, stops and payloads per move"],
    "waypoints 1": TASKS["waypoints 1"],
}


@pytest.mark.parametrize("fused, use_numba", [(False, None), (True, False), (True, True)])
@pytest.mark.parametrize("task", list(WINDOWED))
def test_windows_sample_the_samples_of_the_whole_task(task, fused, use_numba):
    """Each window (alone, or a whole segment after a cut one) holds the task's samples at its indices.

    The same computation on the same floats, sample by sample: bit for bit, the phase the task's move and
    the time counted from the first window's segment.
    """
    moves = WINDOWED[task]()
    whole = sample(P, moves, dt=2e-3, elbow=-1, fused=fused, use_numba=use_numba)
    parts = list(segments(moves, 2e-3))
    first = np.cumsum([0] + [w.hi for w in parts])  # each segment's first row in the whole task
    for i, segment in enumerate(parts):
        for group in ([w] for w in segment.split(97)):
            if i + 1 < len(parts) and group[0].closes:
                group = group + [parts[i + 1]]  # a whole segment after a window of one
            got = sample_windows(P, moves, group, -1, fused=fused, use_numba=use_numba)
            rows = np.concatenate([np.arange(w.lo, w.hi) + first[i + j] for j, w in enumerate(group)])
            for name in ("x", "xd", "xdd", "theta", "theta_d", "theta_dd", "payload", "phase", "moving"):
                assert np.array_equal(getattr(got, name), getattr(whole, name)[rows]), (name, group)
            local = whole.t[rows] - (whole.t[first[i]] if i else 0.0)  # counted from the segment's start
            assert np.allclose(got.t, local, rtol=0.0, atol=1e-12)
            assert np.array_equal(got.t[: group[0].hi - group[0].lo], group[0].times())
