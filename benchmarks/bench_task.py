"""One S cycle (T_vert = 1 s, 1 ms step) through the Pinocchio and the closed-form paths, side by side.

Prints the wall time and samples per second of: trajectory sampling (IK and
Jacobians), task inverse dynamics through Pinocchio (batched RNEA + loop
projection) for WB and LS (the spring's moment on tau3 by virtual work, and the
spring as body forces, the cross-check), and the closed form.
Run: python benchmarks/bench_task.py
"""

from __future__ import annotations

import time

from rr4rr_pin import Robot
from rr4rr_pin.balancing import LinearSpring, WithoutBalancing
from rr4rr_pin.tasks.simulate import simulate
from rr4rr_pin.tasks.trajectories import sample, square_task


def best_of(fn, repeat=5):
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    robot = Robot()
    p = robot.params
    tr = sample(p, square_task(1.0), dt=1e-3)
    n = len(tr.t)
    ls = LinearSpring.tuned(p, 1.0)
    rows = [
        ("sampling the trajectory (IK, J, dJ)", best_of(lambda: sample(p, square_task(1.0), dt=1e-3))),
        ("Pinocchio, WB", best_of(lambda: simulate(robot, tr, WithoutBalancing()))),
        ("Pinocchio, LS (virtual work)", best_of(lambda: simulate(robot, tr, ls))),
        (
            "Pinocchio, LS (spring as body forces)",
            best_of(lambda: simulate(robot, tr, ls, "pinocchio_forces")),
        ),
        ("closed form, LS", best_of(lambda: simulate(robot, tr, ls, "closed_form"))),
    ]
    print(f"one S cycle: {n} samples")
    print(f"{'path':40s} {'time [ms]':>10s} {'samples/s':>12s}")
    for name, seconds in rows:
        print(f"{name:40s} {seconds * 1e3:10.2f} {n / seconds:12.0f}")
    print(f"Pinocchio LS / Pinocchio WB: {rows[2][1] / rows[1][1]:.2f}x  (goal <= 1.5)")
    print(f"Pinocchio LS body forces / virtual work: {rows[3][1] / rows[2][1]:.1f}x")
    print(f"Pinocchio LS / closed form LS: {rows[2][1] / rows[4][1]:.0f}x")


if __name__ == "__main__":
    main()
