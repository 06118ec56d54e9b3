"""Long tasks chunk by chunk: the same indexes as the whole task, memory bounded by the chunk."""

import io
import tracemalloc

import numpy as np
import pytest

from rr4rr_pin import LinearSpring, ParameterError
from rr4rr_pin.tasks.simulate import simulate
from rr4rr_pin.tasks.stream import chunks, simulate_stream
from rr4rr_pin.tasks.trajectories import radial_task, sample, sample_count, segments, square_task
from rr4rr_pin.tasks.writers import TaskCsvWriter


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


@pytest.mark.parametrize("chunk_samples", [1, 2, 40, 250, 10_000])
def test_chunks_cover_every_sample_of_every_segment_once(chunk_samples):
    moves = square_task([1.0, 0.6, 1.4, 1.0], [0.5, 0.0, 0.01, 0.3]) * 2  # 61 to 141 samples a segment
    groups = list(chunks(moves, 1e-2, chunk_samples))
    assert all(sum(w.hi - w.lo for w in g) <= max(chunk_samples, 2) or len(g) == 1 for g in groups)
    windows = [w for g in groups for w in g]
    for segment in segments(moves, 1e-2):  # each segment's windows, in order, share their boundaries
        mine = [w for w in windows if (w.move, w.moving) == (segment.move, segment.moving)]
        assert [w.lo for w in mine] == [0] + [w.hi - 1 for w in mine[:-1]]
        assert mine[-1].hi == segment.hi and all(w.hi - w.lo >= 2 for w in mine)
        if segment.hi > chunk_samples:  # a long segment is cut, each window a chunk of its own
            assert all([w] in groups for w in mine)
        else:
            assert mine == [segment]
    assert sum(w.hi - w.lo for w in windows) - sum(w.lo > 0 for w in windows) == sample_count(moves, 1e-2)


class Chunks:
    """An ``on_chunk`` that counts the samples of each chunk and writes the CSV."""

    def __init__(self):
        self.sizes, self.handle = [], io.StringIO()
        self.writer = TaskCsvWriter(self.handle)

    def __call__(self, start, result):
        self.sizes.append(len(result.trajectory.t))
        self.writer.chunk(start, result)

    def csv(self):
        self.writer.close()
        return self.handle.getvalue()


def whole_csv(result):
    handle = io.StringIO()
    writer = TaskCsvWriter(handle)
    writer.chunk(0.0, result)
    writer.close()
    return handle.getvalue()


LONG_MOVES = {  # every move (501 samples at 2e-3 s) longer than a chunk; stops short and long
    "S": lambda: square_task(1.0, [0.3, 0.0, 0.02, 0.5], payload=[1.0, 0.0, 2.5, 0.5]),
    "R": lambda: radial_task(1.0, 0.4, directions=2),
}


@pytest.mark.parametrize("method", ["pinocchio", "closed_form"])
@pytest.mark.parametrize("task", list(LONG_MOVES))
def test_long_moves_cut_inside_give_the_indexes_and_the_csv_of_the_whole_task(robot, task, method):
    spring = LinearSpring.tuned(robot.params, 1.0)
    moves = LONG_MOVES[task]()
    whole = simulate(robot, sample(robot.params, moves, 2e-3), spring, method)
    seen = Chunks()
    summary = simulate_stream(robot, moves, spring, 2e-3, method, chunk_samples=97, on_chunk=seen)
    assert summary.chunks == len(seen.sizes) > 6 * len(moves)  # each move in six windows or more
    assert max(seen.sizes) <= 97  # memory: no chunk above chunk_samples, however long the move
    assert summary.samples == len(whole.trajectory.t) == sample_count(moves, 2e-3)
    # each trapezoid of the task lies in one chunk: the sums differ by rounding only
    assert summary.ice == pytest.approx(whole.ice, rel=1e-12)
    assert summary.tau3_max == whole.tau3_max
    assert np.array_equal(summary.tau_peak, np.abs(whole.tau).max(axis=0))
    assert np.array_equal(summary.power_peak, np.abs(whole.power).max(axis=0))
    # every window of a long move is a chunk timed from the move's start: the times add up exactly
    assert summary.duration == whole.trajectory.duration
    # the samples are the whole task's, bit for bit, and a cut inside a move is written once
    text = seen.csv()
    assert text == whole_csv(whole)
    rows = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1)
    t, left = rows[:, 1], rows[:, 4] == 1
    assert np.all(np.diff(t[~left]) > 0)  # left_limit = 0: strictly increasing time
    assert left.sum() == len(list(segments(moves, 2e-3))) - 1  # one jump between two segments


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


def _peak_bytes_of_one_move(robot, spring, seconds):
    tracemalloc.start()
    simulate_stream(robot, square_task(seconds)[:1], spring, 2e-3, "closed_form", chunk_samples=2000)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return peak


def test_memory_does_not_grow_with_the_length_of_a_move(robot):
    spring = LinearSpring.tuned(robot.params, 1.0)
    short, long = _peak_bytes_of_one_move(robot, spring, 8.0), _peak_bytes_of_one_move(robot, spring, 32.0)
    # one move of 4000 and of 16000 samples, in windows of 2000: the peak is a window's, not the move's
    # (whole, the long move would need about four times the short one's)
    assert long < 1.3 * short, (short, long)


def test_stream_refuses_bad_chunks_and_tasks(robot):
    spring = LinearSpring.tuned(robot.params, 1.0)
    with pytest.raises(ParameterError, match="chunk_samples must be an integer >= 1"):
        simulate_stream(robot, square_task(), spring, chunk_samples=0)
    with pytest.raises(ParameterError, match="above max_samples = "):
        simulate_stream(robot, square_task(1.0, 2000.0), spring)
    with pytest.raises(ParameterError, match="a task needs at least one move"):
        simulate_stream(robot, [], spring)
