"""Long tasks chunk by chunk: the same indexes as the whole task, memory bounded by the chunk."""

import tracemalloc

import numpy as np
import pytest

from rr4rr_pin import LinearSpring, ParameterError
from rr4rr_pin.tasks.simulate import simulate
from rr4rr_pin.tasks.stream import chunks, simulate_stream
from rr4rr_pin.tasks.trajectories import radial_task, sample, sample_count, square_task


@pytest.mark.parametrize("method", ["pinocchio", "closed_form"])
def test_chunks_give_the_indexes_of_the_whole_task(robot, method):
    spring = LinearSpring.tuned(robot.params, 1.0)
    moves = radial_task(0.5, 0.1, payload=None)
    whole = simulate(robot, sample(robot.params, moves, 2e-3), spring, method)
    summary = simulate_stream(robot, moves, spring, 2e-3, method, chunk_samples=1500)
    assert summary.chunks > 3
    assert summary.samples == len(whole.trajectory.t) == sample_count(moves, 2e-3)
    # a cut lies on an instant sampled twice, so the sums differ by rounding only
    assert summary.ice == pytest.approx(whole.ice, rel=1e-12)
    assert summary.tau3_max == whole.tau3_max
    assert np.array_equal(summary.tau_peak, np.abs(whole.tau).max(axis=0))
    assert summary.duration == pytest.approx(whole.trajectory.duration, rel=1e-12)


def test_chunks_cut_at_moves_and_keep_every_move():
    moves = square_task(1.0, 0.5) * 3
    groups = list(chunks(moves, 1e-2, chunk_samples=250))
    assert [m for g in groups for m in g] == moves
    assert all(sample_count(g, 1e-2) <= 250 or len(g) == 1 for g in groups)


def _peak_bytes(robot, spring, directions):
    moves = radial_task(0.4, 0.0, directions=directions)
    tracemalloc.start()
    simulate_stream(robot, moves, spring, 2e-3, "closed_form", chunk_samples=2000)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return peak


def test_memory_does_not_grow_with_the_number_of_moves(robot):
    spring = LinearSpring.tuned(robot.params, 1.0)
    short, long = _peak_bytes(robot, spring, 12), _peak_bytes(robot, spring, 48)  # 24 and 96 moves
    # four times the task in full chunks of the same size: the peak differs by bookkeeping, not by 4x
    assert long < 1.3 * short, (short, long)


def test_stream_refuses_bad_chunks_and_tasks(robot):
    spring = LinearSpring.tuned(robot.params, 1.0)
    with pytest.raises(ParameterError, match="chunk_samples must be an integer >= 1"):
        simulate_stream(robot, square_task(), spring, chunk_samples=0)
    with pytest.raises(ParameterError, match="above max_samples = "):
        simulate_stream(robot, square_task(1.0, 2000.0), spring)
    with pytest.raises(ParameterError, match="a task needs at least one move"):
        simulate_stream(robot, [], spring)
