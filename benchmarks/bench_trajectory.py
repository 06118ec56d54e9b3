"""Trajectory sampling on the default map's 148 tasks: the reference path and the fused kernel, side by side.

The tasks are those of ``rr4rr map`` (trajectories S and R x stop ratios
``STOP_RATIOS`` x the 37 ``T_vert`` of ``DEFAULT_GRID``, 1 ms step), sampled
by :func:`rr4rr_pin.tasks.trajectories.sample` three ways in one run,
interleaved task by task (the best of ``REPEAT`` CPU times per task, so a load
swing on the shared cores hits every path alike): the reference (``fused=False``: ``ik``, ``solve_jacobian``
twice, ``jacobian_derivative`` on every sample), the fused kernel in numpy, and
compiled with numba. It prints the time per sample, the ratios to the
reference, and the largest deviation from the reference (relative to each
column's largest magnitude; ``x``, ``xd``, ``xdd`` and ``theta`` are compared
bit for bit).
Run: python benchmarks/bench_trajectory.py
"""

from __future__ import annotations

import os
import time

import numpy as np

from rr4rr_pin import RobotParams
from rr4rr_pin.maps.cell import TRAJECTORIES
from rr4rr_pin.maps.sweep import DEFAULT_GRID, STOP_RATIOS
from rr4rr_pin.tasks.trajectories import radial_task, sample, square_task

REPEAT = 3
PATHS = {
    "reference (ik, solve_jacobian x2, jacobian_derivative)": {"fused": False},
    "fused, numpy": {"use_numba": False},
    "fused, numba": {"use_numba": True},
}
FIELDS = ("x", "xd", "xdd", "theta", "theta_d", "theta_dd")


def deviation(a: np.ndarray, b: np.ndarray) -> float:
    scale = np.abs(b).max(axis=0)
    return float((np.abs(a - b).max(axis=0) / np.where(scale > 0, scale, 1.0)).max())


def main() -> None:
    params = RobotParams()
    tasks = [
        (square_task if trajectory == "S" else radial_task)(T_vert, ratio * T_vert)
        for trajectory in TRAJECTORIES
        for ratio in STOP_RATIOS
        for T_vert in DEFAULT_GRID
    ]
    for options in PATHS.values():  # compile (numba's cache) and warm up
        sample(params, tasks[0], **options)
    seconds = dict.fromkeys(PATHS, 0.0)
    samples, worst, bitwise = 0, 0.0, True
    for moves in tasks:
        runs = {}
        for name, options in PATHS.items():
            best = float("inf")
            for _ in range(REPEAT):
                t0 = time.process_time()
                runs[name] = sample(params, moves, **options)
                best = min(best, time.process_time() - t0)
            seconds[name] += best
        ref = runs[next(iter(PATHS))]
        samples += len(ref.t)
        for tr in runs.values():
            bitwise &= all(np.array_equal(getattr(tr, f), getattr(ref, f)) for f in FIELDS[:4])
            worst = max(worst, *(deviation(getattr(tr, f), getattr(ref, f)) for f in FIELDS))
    print(f"{len(tasks)} map tasks, {samples} samples at 1 ms; load average {os.getloadavg()[0]:.2f}")
    print(f"{'path':56s} {'CPU [s]':>10s} {'us/sample':>10s} {'speed-up':>9s}")
    reference = seconds[next(iter(PATHS))]
    for name, total in seconds.items():
        print(f"{name:56s} {total:10.3f} {total / samples * 1e6:10.4f} {reference / total:8.1f}x")
    print(f"x, xd, xdd, theta bit for bit equal to the reference: {bitwise}")
    print(f"largest deviation from the reference (relative to each column's largest value): {worst:.2e}")
    print("goal: the fused kernel at least 4x faster than the reference (aim 10x), equal to 1e-12 relative")


if __name__ == "__main__":
    main()
