"""Cost per sample of the inverse-dynamics paths, measured side by side in one run.

Prints: Robot.inverse_dynamics (constrained, batched through pin.rneaInParallel),
a raw Python loop of pin.rnea on the open tree, the per-sample general path
(method="newton"), Robot.inverse_dynamics called once per sample, and the
closed form (numpy and compiled); then their ratios.
Run: python benchmarks/bench_inverse_dynamics.py [N]
"""

from __future__ import annotations

import sys
import time

import numpy as np
import pinocchio as pin

from rr4rr_pin import Robot, torques


def best_of(fn, repeat=5):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main(n: int = 20000) -> None:
    robot = Robot()
    rng = np.random.default_rng(0)
    lo, hi = np.array(robot.params.joint_ranges).T
    q, qd, qdd = rng.uniform(lo, hi, (n, 4)), rng.normal(size=(n, 4)), rng.normal(size=(n, 4))
    tq, tv, ta = robot.tree_state(q, qd, qdd)
    model, data = robot.model, robot.data

    def raw():
        for i in range(n):
            pin.rnea(model, data, tq[i], tv[i], ta[i])

    m = max(n // 50, 50)
    t_constrained = best_of(lambda: robot.inverse_dynamics(q, qd, qdd)) / n
    t_raw = best_of(raw) / n
    t_newton = best_of(lambda: robot.inverse_dynamics(q[:m], qd[:m], qdd[:m], method="newton"), 2) / m
    t_closed = best_of(lambda: torques(robot.params, q, qd, qdd, use_numba=False)) / n
    torques(robot.params, q, qd, qdd)  # compile (or load the cache) outside the timing
    t_compiled = best_of(lambda: torques(robot.params, q, qd, qdd)) / n

    def per_sample():
        for i in range(m):
            robot.inverse_dynamics(q[i], qd[i], qdd[i])

    t_single = best_of(per_sample, 3) / m

    print(f"samples: {n}")
    print(f"{'path':44s} {'us/sample':>10s}")
    print(f"{'Robot.inverse_dynamics (batched, constrained)':44s} {t_constrained * 1e6:10.3f}")
    print(f"{'raw pin.rnea on the open tree':44s} {t_raw * 1e6:10.3f}")
    print(f"{'Robot.inverse_dynamics(method=newton)':44s} {t_newton * 1e6:10.3f}")
    print(f"{'Robot.inverse_dynamics called per sample':44s} {t_single * 1e6:10.3f}")
    print(f"{'closed form (vectorized numpy)':44s} {t_closed * 1e6:10.3f}")
    print(f"{'closed form (compiled, the default)':44s} {t_compiled * 1e6:10.3f}")
    print(f"constrained / raw rnea loop      : {t_constrained / t_raw:6.2f}x  (goal <= 1.0)")
    print(f"raw rnea loop / compiled closed form: {t_raw / t_compiled:6.1f}x  (goal >= 25)")
    print(f"per-sample Pinocchio / closed form: {t_single / t_closed:6.1f}x  (aim >= 50)")
    print(f"batched Pinocchio / closed form   : {t_constrained / t_closed:6.1f}x")
    print(f"newton (general) / constrained   : {t_newton / t_constrained:6.1f}x")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20000)
