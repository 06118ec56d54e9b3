"""The spring designer of any closed chain (issue 20): a 2-DoF five-bar with two springs, timed.

Designs the two springs of the shipped five-bar (``rr4rr_pin.chain.examples.five_bar``) for a
pick-and-place-like motion of both shoulders (out, stop, back, stop, cycloidal, 1 ms), each with its
stiffness, free length and ground end (x, z) free, ICE of Eq. 48 over both actuators; prints the
design, its certificate and the wall time against the goal (< 10 s on this 2-core machine), with the
machine's load beside it.

    python benchmarks/bench_chain_design.py [--runs N]
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from rr4rr_pin.chain import ChainMotion, PointToPointSpring
from rr4rr_pin.chain.examples import five_bar
from rr4rr_pin.design import optimize_element

GOAL = 10.0  # [s]


def design():
    chain = five_bar()
    motion = ChainMotion.from_waypoints(
        [[-0.4, 0.3], [0.4, -0.3], [0.4, -0.3], [-0.4, 0.3], [-0.4, 0.3]], [0, 0.8, 1.0, 1.8, 2.0], dt=1e-3
    )
    springs = [
        PointToPointSpring("spring_ground_1", "spring_distal_1", 50.0, 0.10),
        PointToPointSpring("spring_ground_2", "spring_distal_2", 50.0, 0.10),
    ]
    box = {"stiffness": (1.0, 500.0), "free_length": (0.0, 0.3), "offset_a": ((-0.1, 0, -0.1), (0.1, 0, 0.1))}
    return optimize_element(chain, motion, springs, [box, box])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    design()  # numba's cache and the imports, outside the timing
    times = []
    for _ in range(args.runs):
        t0 = time.perf_counter()
        d = design()
        times.append(time.perf_counter() - t0)
    print(f"load {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    for e in d.elements:
        print(f"  {e}")
    print(f"  ICE {d.value:.6g} {d.unit} ({d.vs_without_pct:+.1f} % vs no spring), active {list(d.active)}")
    print(
        f"  certificate: grid best {d.certificate['grid_best']:.6g} on {d.certificate['grid_points']} points, "
        f"gap {d.certificate['grid_gap']:.3g}"
    )
    median = float(np.median(times))
    print(
        f"  five-bar, two springs: median {median:.2f} s of {args.runs} runs "
        f"({', '.join(f'{t:.2f}' for t in times)})   goal < {GOAL:g} s {'met' if median < GOAL else 'NOT met'}"
    )


if __name__ == "__main__":
    main()
