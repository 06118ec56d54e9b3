"""Spring design speed: one TS optimization for one task (goal < 1 s), LS with free attachment (goal < 30 s).

Trajectory S, T_vert = 0.55 s, T_stop = 0.3 T_vert, 0.5 kg (the issue's case). The robot dynamics
of the task is computed once (Pinocchio) and timed apart; each design is then timed from that
dynamics, and against one plain evaluation of the objective, side by side.
Run: python benchmarks/bench_design.py
"""

from __future__ import annotations

import time

import numpy as np

from rr4rr_pin import Robot
from rr4rr_pin.design import MixEvaluator, TaskMix, TaskSpec, objective, optimize_ls, optimize_ts
from rr4rr_pin.design.search import combine
from rr4rr_pin.design.torsional import ts_bases


def best_of(fn, repeat=3):
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main() -> None:
    robot = Robot()
    task = TaskSpec("S", 0.55, 0.3 * 0.55, 0.5)
    t_dyn, dyn = best_of(lambda: TaskMix((task,)).dynamics(robot), repeat=3)
    mix = TaskMix((task,))
    mix.dynamics(robot)
    ev = MixEvaluator(dyn, objective("ice"))
    bases = ts_bases(dyn)
    c = np.array([[100.0], [30.0]])
    t_one, _ = best_of(lambda: ev([combine(b, c) for b in bases]), repeat=20)
    t_ts, ts = best_of(lambda: optimize_ts(mix, "ice", robot=robot))
    t_ls, ls = best_of(lambda: optimize_ls(mix, "ice", robot=robot), repeat=1)
    print(f"task: {len(dyn[0].base.t)} samples")
    print(f"{'step':46s} {'time [s]':>10s} {'x one objective':>16s}  result")
    rows = [
        ("WB dynamics of the task (Pinocchio, once)", t_dyn, ""),
        ("one ICE evaluation (basis product + Eq. 48)", t_one, ""),
        (
            f"TS design ({ts.evaluations} candidates), goal < 1 s",
            t_ts,
            f"ICE {ts.value:.1f}, gap {ts.grid_gap:+.1e}",
        ),
        (f"LS design, free attachment ({ls.evaluations} evals), goal < 30 s", t_ls, f"ICE {ls.value:.1f}"),
    ]
    for name, t, result in rows:
        print(f"{name:46s} {t:10.4f} {t / t_one:16.0f}  {result}")


if __name__ == "__main__":
    main()
