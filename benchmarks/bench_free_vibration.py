"""Time of the whole of Table 1 through Pinocchio's constrained ABA, beside the closed-form ODE.

Six nonlinear free-vibration runs (TS and LS, release at 1, 5, 20 deg), two
periods each, rtol 1e-10, J1, J2, J4 locked. Run: python benchmarks/bench_free_vibration.py
"""

from __future__ import annotations

import math
import time

from rr4rr_pin import Robot
from rr4rr_pin.balancing.natural_motion import free_vibration
from rr4rr_pin.paper.studies import TABLE1_ANGLES, section5_springs


def table1(robot: Robot, model: str) -> float:
    ts, ls = section5_springs(robot.params)
    t0 = time.perf_counter()
    for angle in TABLE1_ANGLES:
        for spring in (ts, ls):
            free_vibration(robot, spring, math.radians(angle), model=model)
    return time.perf_counter() - t0


def main() -> None:
    robot = Robot()
    table1(robot, "pinocchio")  # warm-up (builds nothing persistent, but loads code paths)
    t_pin = min(table1(robot, "pinocchio") for _ in range(3))
    t_ode = min(table1(robot, "nonlinear") for _ in range(3))
    print("Table 1: 6 free-vibration runs, 2 periods each, rtol 1e-10")
    print(f"  Pinocchio constrained ABA (locked J1, J2, J4): {t_pin:.3f} s")
    print(f"  closed-form ODE (Eqs. 35, 39)               : {t_ode:.3f} s")
    print(f"  ratio Pinocchio / closed form               : {t_pin / t_ode:.1f}x")


if __name__ == "__main__":
    main()
