"""The performance goals of issue 12, measured side by side in one run (ratios; absolute times swing with load).

Prints, each against its goal:

1. ``Robot.inverse_dynamics`` / the raw ``pin.rnea`` loop, per sample (goal <= 1.0);
2. ``simulate()`` with the LS spring / ``Robot.inverse_dynamics`` on the same samples (goal <= 1.5),
   and the body-force cross-check path for comparison;
3. the raw rnea loop / the closed form (numpy and compiled; goal >= 25x), and the closed form's
   public call / its bare compiled kernel (goal within 1.5x);
4. one scenario's serial map 145 x 145 / 37 x 37 (goal <= 5x), the T_n cost alone (T_vert fixed), and
   the peak memory of the 145 x 145 map (goal < 500 MB, a subprocess's max RSS);
5. wall time of the default ``rr4rr map`` (goal < 3 s) and, with ``--reproduce``, of ``rr4rr reproduce``
   (goal < 15 s), both at the load printed beside them, after a first run has filled numba's cache;
   run it from a ``pip install .`` environment (no dask) for the figure a user sees.

Run: python benchmarks/bench_goals.py [--reproduce]
"""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import pinocchio as pin

from rr4rr_pin import Robot
from rr4rr_pin.balancing import LinearSpring
from rr4rr_pin.jit import kernel
from rr4rr_pin.maps.sweep import grid_from_step, sweep
from rr4rr_pin.robot.closed_form import constants_vector, torques
from rr4rr_pin.tasks.dynamics import _tuned_grid
from rr4rr_pin.tasks.simulate import simulate
from rr4rr_pin.tasks.trajectories import sample, square_task


def best_of(fn, repeat=7):
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def goal(name: str, value: float, target: str, ok: bool) -> None:
    print(f"  {name:58s} {value:8.2f}   goal {target:8s} {'met' if ok else 'NOT met'}")


def dynamics() -> None:
    robot = Robot()
    p = robot.params
    tr = sample(p, square_task(1.0, 0.2), dt=1e-3)
    n = len(tr.t)
    theta, theta_d, theta_dd = tr.theta, tr.theta_d, tr.theta_dd
    tq, tv, ta = robot.tree_state(theta, theta_d, theta_dd)
    model, data = robot.model, robot.data
    ls = LinearSpring.tuned(p, 1.0)

    def raw():
        for i in range(n):
            pin.rnea(model, data, tq[i], tv[i], ta[i])

    c = constants_vector(p)
    el = np.ascontiguousarray(ls.torque(p, theta[:, 2]))
    compiled = kernel("rr4rr_pin.robot._compiled", "torques")
    compiled(c, theta, theta_d, theta_dd, el)  # compile (or load the cache) outside the timing
    t_raw = best_of(raw)
    t_id = best_of(lambda: robot.inverse_dynamics(theta, theta_d, theta_dd))
    t_sim = best_of(lambda: simulate(robot, tr, ls))
    t_forces = best_of(lambda: simulate(robot, tr, ls, "pinocchio_forces"))
    t_np = best_of(lambda: torques(p, theta, theta_d, theta_dd, el, use_numba=False), 20)
    t_cf = best_of(lambda: torques(p, theta, theta_d, theta_dd, el), 20)
    t_floor = best_of(lambda: compiled(c, theta, theta_d, theta_dd, el), 20)
    print(f"dynamics on one S cycle ({n} samples), load {load()}")
    for name, seconds in (
        ("raw pin.rnea loop", t_raw),
        ("Robot.inverse_dynamics", t_id),
        ("simulate(LS) (virtual work)", t_sim),
        ("simulate(LS, 'pinocchio_forces') (body forces)", t_forces),
        ("closed form, numpy", t_np),
        ("closed form, torques() (compiled)", t_cf),
        ("closed form, bare compiled kernel", t_floor),
    ):
        print(f"  {name:50s} {seconds / n * 1e6:8.3f} us/sample")
    goal("Robot.inverse_dynamics / raw rnea loop", t_id / t_raw, "<= 1.0", t_id <= t_raw)
    goal("simulate(LS) / Robot.inverse_dynamics", t_sim / t_id, "<= 1.5", t_sim <= 1.5 * t_id)
    print(f"  {'simulate(LS, pinocchio_forces) / Robot.inverse_dynamics':58s} {t_forces / t_id:8.2f}")
    goal("raw rnea loop / closed form torques()", t_raw / t_cf, ">= 25", t_raw >= 25 * t_cf)
    print(f"  {'raw rnea loop / closed form numpy':58s} {t_raw / t_np:8.2f}")
    goal("closed form torques() / bare compiled kernel", t_cf / t_floor, "<= 1.5", t_cf <= 1.5 * t_floor)


def max_rss_of_map(step: float) -> float:
    """Peak resident memory [MB] of a subprocess computing one scenario's serial map at ``step``."""
    code = (
        "from rr4rr_pin.maps.sweep import grid_from_step, sweep\n"
        f"g = grid_from_step({step})\n"
        "sweep(T_n=g, T_vert=g, trajectories=['S'], stop_ratios=[0.2], executor='serial', progress=False)\n"
        "import resource; print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True)
    return int(out.stdout.split()[-1]) / 1024.0  # Linux: kB


def maps() -> None:
    one = {"trajectories": ["S"], "stop_ratios": [0.2], "executor": "serial", "progress": False}

    def cold(**grids):  # as a fresh process would: no tunings memoized from an earlier map
        _tuned_grid.cache_clear()
        sweep(**grids, **one)

    coarse, fine = grid_from_step(0.05), grid_from_step(0.0125)
    sweep(T_n=coarse[:3], T_vert=coarse[:3], **one)  # warm up (kernels, robots)
    t_coarse = best_of(lambda: cold(T_n=coarse, T_vert=coarse), 2)
    t_fine = best_of(lambda: cold(T_n=fine, T_vert=fine), 1)
    tv = coarse[len(coarse) // 2 : len(coarse) // 2 + 2]  # two T_vert: the fewest a map takes
    t_tn_coarse = best_of(lambda: cold(T_n=coarse, T_vert=tv), 3)
    t_tn_fine = best_of(lambda: cold(T_n=fine, T_vert=tv), 3)
    print(f"maps, one scenario (S, stops 0.2 T_vert), serial, load {load()}")
    print(f"  {len(coarse)} x {len(coarse)}: {t_coarse:7.2f} s    {len(fine)} x {len(fine)}: {t_fine:7.2f} s")
    goal(
        f"map {len(fine)}x{len(fine)} / {len(coarse)}x{len(coarse)}",
        t_fine / t_coarse,
        "<= 5",
        t_fine <= 5 * t_coarse,
    )
    print(
        f"  {'one T_vert, ' + str(len(fine)) + ' / ' + str(len(coarse)) + ' T_n (4x the T_n)':58s} "
        f"{t_tn_fine / t_tn_coarse:8.2f}   (1.0: free in T_n)"
    )
    rss = max_rss_of_map(0.0125)
    goal(f"peak memory of the {len(fine)}x{len(fine)} map [MB]", rss, "< 500", rss < 500)


def command_line(reproduce: bool) -> None:
    def run(*args):
        t0 = time.perf_counter()
        subprocess.run(["rr4rr", *args], check=True, capture_output=True)
        return time.perf_counter() - t0

    with tempfile.TemporaryDirectory() as tmp:
        before = load()
        run("map", "--out", os.path.join(tmp, "warm.nc"))  # numba's cache filled (a first run compiles)
        t_map = run("map", "--out", os.path.join(tmp, "map.nc"))
        dask = importlib.util.find_spec("dask") is not None
        print(
            f"command line, load {before} -> {load()}; dask installed: {dask} "
            "(xarray then imports it for every data set, ~0.4 s; `pip install .` leaves it out)"
        )
        goal("rr4rr map (default) [s]", t_map, "< 3", t_map < 3)
        if reproduce:
            before = load()
            t_rep = run("reproduce", "--out", os.path.join(tmp, "results"), "--quiet")
            print(f"  load {before} -> {load()}")
            goal("rr4rr reproduce [s]", t_rep, "< 15", t_rep < 15)


if __name__ == "__main__":
    dynamics()
    maps()
    command_line("--reproduce" in sys.argv)
