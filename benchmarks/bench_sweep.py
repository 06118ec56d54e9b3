"""The default design-map sweep, timed side by side: closed form (default), Pinocchio, naive.

In one run it prints the wall time of the full default sweep (4 scenarios x 37
T_vert x 37 T_n x TS/LS/EB/WB, 1 ms step, a process pool over the cores)
with the compiled closed form (the default) and with Pinocchio (the referee);
the naive cost
(full Pinocchio inverse dynamics with the spring as body forces recomputed at
every (T_n, T_vert) point) timed on a subset and scaled by sample count; their
ratios; and how the separated sweep scales with the grid size, against the
linear-in-T_vert cost that a T_n axis nearly free would give.
Run: python benchmarks/bench_sweep.py
"""

from __future__ import annotations

import os
import time

import numpy as np

from rr4rr_pin import Robot
from rr4rr_pin.balancing import ExactBalancing, LinearSpring, TorsionalSpring
from rr4rr_pin.maps.cell import task_trajectory
from rr4rr_pin.maps.sweep import DEFAULT_GRID, grid_from_step, sweep
from rr4rr_pin.tasks.simulate import simulate


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def naive_cost_per_sample(robot: Robot) -> float:
    """Seconds per trajectory sample for TS + LS + EB by the direct path (one (T_n, T_vert) point)."""
    total, samples = 0.0, 0
    for traj, stop, t_vert, t_n in (("S", 0.2, 0.7, 0.8), ("R", 0.0, 0.5, 1.6)):
        tr = task_trajectory(robot.params, traj, stop, t_vert, 1e-3)
        devices = (
            TorsionalSpring.tuned(robot.params, t_n),
            LinearSpring.tuned(robot.params, t_n),
            ExactBalancing(),
        )
        _, seconds = timed(lambda tr=tr, devices=devices: [simulate(robot, tr, d) for d in devices])
        total += seconds
        samples += len(tr.t)
    return total / samples


def main() -> None:
    cores = os.cpu_count()
    ds, t_cf = timed(lambda: sweep(progress=False))
    _, t_pin = timed(lambda: sweep(method="pinocchio", progress=False))
    samples = int(ds["samples"].sum())
    n_tn = len(DEFAULT_GRID)
    per_sample = naive_cost_per_sample(Robot())
    t_naive = per_sample * samples * n_tn  # every T_n needs its own inverse dynamics (TS, LS, EB)
    print(
        f"default sweep: 4 scenarios x {len(DEFAULT_GRID)} T_vert x {n_tn} T_n x WB/EB/TS/LS, 1 ms, {cores} cores"
    )
    print(f"  trajectory samples over all (scenario, T_vert) cells: {samples}")
    print(f"  separated, closed form (default)   : {t_cf:8.2f} s")
    print(f"  separated, Pinocchio (the referee) : {t_pin:8.2f} s")
    print(
        f"  naive (direct, scaled from subset) : {t_naive:8.0f} s  ({per_sample * 1e6:.1f} us per sample and T_n)"
    )
    print(f"  naive / separated Pinocchio        : {t_naive / t_pin:8.0f}x  (aim >= 30)")
    print(f"  naive / separated closed form      : {t_naive / t_cf:8.0f}x")
    print(f"  Pinocchio / closed form            : {t_pin / t_cf:8.2f}x")
    print("scaling of the default sweep with the grid (n x n), against linear in T_vert:")
    for step in (0.3, 0.15, 0.1):
        grid = grid_from_step(step)
        _, seconds = timed(lambda grid=grid: sweep(T_n=grid, T_vert=grid, progress=False))
        ratio, linear = t_cf / seconds, n_tn / len(grid)
        print(
            f"  {len(grid):3d} x {len(grid):3d}: {seconds:6.2f} s; {n_tn} x {n_tn} costs {ratio:5.2f}x "
            f"(linear in T_vert, free in T_n: {linear:5.2f}x)"
        )
    print(f"  {n_tn:3d} x {n_tn:3d}: {t_cf:6.2f} s  (finer grids: benchmarks/bench_goals.py)")
    assert np.isfinite(ds["pct_of_wb"]).all()


if __name__ == "__main__":
    main()
