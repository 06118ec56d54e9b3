"""Writers of task results: the time series as CSV, the indexes as JSON-ready dicts (units in names).

:class:`TaskCsvWriter` writes a task (or several, one after the other) chunk
by chunk, so a long task is written in bounded memory: one row per sample,
the unit in every column name (``t_s``, ``tau3_Nm``, ...). At the end of a
move the acceleration (and the torque) jumps: that instant is sampled twice,
its left limit flagged ``left_limit = 1`` (the end of the move) and its right
limit ``left_limit = 0`` (the next segment), so rows with ``left_limit = 0``
have strictly increasing time within a task. A move cut into several chunks
(:func:`~rr4rr_pin.tasks.stream.simulate_stream`) shares the sample at a cut
between them: one sample, not a jump, written once. :func:`summary_dict` is
the JSON form of a task's indexes (:class:`~rr4rr_pin.tasks.stream.TaskSummary`).
"""

from __future__ import annotations

from pathlib import Path
from typing import IO, Any

import numpy as np

from ..files import write_atomic
from .simulate import TaskResult
from .stream import TaskSummary

#: Columns of the CSV file: name with its unit, and the format.
CSV_COLUMNS = (
    [("task", "%d"), ("t_s", "%.17g"), ("phase", "%d"), ("moving", "%d"), ("left_limit", "%d")]
    + [(f"{c}_m", "%.17g") for c in "xyz"]
    + [(f"theta{j}_rad", "%.17g") for j in range(1, 5)]
    + [(f"tau{j}_Nm", "%.17g") for j in range(1, 5)]
    + [(f"P{j}_W", "%.17g") for j in range(1, 5)]
    + [("payload_kg", "%.17g")]
)


class TaskCsvWriter:
    """The time series of tasks, chunk by chunk (module docstring).

    A chunk's last row is held until the next chunk shows whether its instant
    repeats: as a jump (the next segment, flagged ``left_limit``) or as the same
    sample (a cut inside a segment: the same instant, move and ``moving``,
    written once). ``task`` numbers the tasks of a mix (0 for one task); ``t_s``
    and ``phase`` (the trajectory's: the task's moves) restart at each task.

    Args:
        handle: a text file open for writing.
    """

    def __init__(self, handle: IO[str]) -> None:
        self.handle, self.task, self.pending = handle, 0, None
        handle.write(",".join(name for name, _ in CSV_COLUMNS) + "\n")

    def start_task(self, task: int) -> None:
        """Begin task number ``task``: the held row is written, time and phases restart."""
        self._flush()
        self.task = task

    def chunk(self, start: float, result: TaskResult) -> None:
        """Write a chunk of a task that starts at ``start`` [s] of the task."""
        tr = result.trajectory
        rows = np.column_stack(
            (np.full(len(tr.t), self.task), start + tr.t, tr.phase, tr.moving,
             np.zeros(len(tr.t)), tr.x[:, :3], tr.theta, result.tau, result.power, tr.payload)
        )  # fmt: skip
        if self.pending is not None and np.array_equal(self.pending[1:4], rows[0, 1:4]):
            rows = rows[1:]  # the chunk continues the held row's segment from that very sample
        if self.pending is not None:
            self.pending[4] = float(self.pending[1] == rows[0, 1])
            self._write(self.pending[None])
        rows[:-1, 4] = np.diff(rows[:, 1]) == 0.0
        self._write(rows[:-1])
        self.pending = rows[-1].copy()

    def close(self) -> None:
        """Write the held row."""
        self._flush()

    def _flush(self) -> None:
        if self.pending is not None:
            self._write(self.pending[None])
            self.pending = None

    def _write(self, rows: np.ndarray) -> None:
        np.savetxt(self.handle, rows, delimiter=",", fmt=[f for _, f in CSV_COLUMNS])


def write_task_csv(path: str | Path, result: TaskResult, what: str = "CSV") -> Path:
    """Write a simulated task's time series to ``path`` atomically (module docstring) [path]."""

    def write(tmp: Path) -> None:
        with open(tmp, "w", encoding="utf-8") as handle:
            writer = TaskCsvWriter(handle)
            writer.chunk(0.0, result)
            writer.close()

    return write_atomic(path, write, what)


def rounded(values: np.ndarray, scale: float) -> list[float]:
    """Values below 1e-12 of ``scale`` are rounding noise (e.g. tau4 with no rotation): 0."""
    return [0.0 if abs(v) < 1e-12 * scale else float(v) for v in values]


def summary_dict(summary: TaskSummary) -> dict[str, Any]:
    """The indexes of a task: ``cycle`` [s], ``samples``, ``indexes`` (ICE, tau3_max) and ``peaks``.

    Peaks below 1e-12 of the largest are rounding noise and written 0.
    """
    peaks, power = summary.tau_peak, summary.power_peak
    return {
        "cycle": summary.duration,
        "samples": summary.samples,
        "indexes": summary.indexes,
        "peaks": {
            "tau": {f"tau{j + 1}": v for j, v in enumerate(rounded(peaks, float(peaks.max())))},
            "power": {f"P{j + 1}": v for j, v in enumerate(rounded(power, float(power.max())))},
        },
    }
