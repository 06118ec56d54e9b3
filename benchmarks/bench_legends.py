"""Fixed legend corners against matplotlib's ``loc="best"``, on the same figures, side by side.

Draws a design map (Figs. 14-17, 3-D surfaces) and a tau3 comparison (Figs. 9-11) as
``rr4rr reproduce`` does, saves each with its fixed legend corners and again with the legends
switched to ``"best"``, and prints the savefig times and their ratio.
Run: python benchmarks/bench_legends.py
"""

from __future__ import annotations

import io
import os
import time

import matplotlib.pyplot as plt

from rr4rr_pin import Robot
from rr4rr_pin.balancing.registry import DEVICES
from rr4rr_pin.maps.sweep import DEFAULT_GRID, sweep
from rr4rr_pin.paper import plots
from rr4rr_pin.paper.plots import COLORS
from rr4rr_pin.tasks.simulate import simulate
from rr4rr_pin.tasks.trajectories import sample, square_task


def save_time(fig, repeat=3):
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fig.savefig(io.BytesIO(), dpi=110)
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    robot = Robot()
    ds = sweep(T_vert=DEFAULT_GRID[::3], method="closed_form", progress=False)
    tr = sample(robot.params, square_task(1.0, 0.2))
    curves = {}
    for label, e in DEVICES.items():
        r = simulate(robot, tr, e.make(robot.params, 0.9))
        curves[label] = (tr.t, r.tau[:, 2], COLORS[label], "-")
    figures = {
        "design map (3-D)": plots.design_map(ds, "S", 0.2),
        "tau3 comparison": plots.tau3_comparison(curves, "tau3", "upper left"),
    }
    print(f"load {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    for name, fig in figures.items():
        fixed = save_time(fig)
        for ax in fig.axes:
            if ax.get_legend() is not None:
                ax.get_legend().set_loc("best")
        best = save_time(fig)
        print(f"  {name:20s} fixed {fixed:6.3f} s   best {best:6.3f} s   best / fixed {best / fixed:5.2f}x")
        plt.close(fig)


if __name__ == "__main__":
    main()
