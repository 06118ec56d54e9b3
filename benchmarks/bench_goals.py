"""The performance goals of issue 21 ("every command fast from its first keystroke"), side by side in one run.

Prints every row of the issue's table against its goal (ratios are measured in one run; absolute
times swing with the load, printed beside them):

1. the commands as a user runs them, whole processes, medians of ``--runs`` runs taken in turn
   (A B C A B C ...): ``rr4rr --help`` (< 0.3 s), one ``rr4rr simulate`` (< 1.0 s),
   ``rr4rr design --spring ts`` on one task (< 1.5 s), the default ``rr4rr map`` (< 1.5 s);
2. with ``--reproduce``: ``rr4rr reproduce`` warm (< 10 s) and a first run with an empty numba cache
   (``NUMBA_CACHE_DIR`` a new folder: what a new install sees), whose ratio to the warm run has the
   goal < 1.5;
3. one scenario's serial map 145 x 145 / 37 x 37 (<= 4.5);
4. ``Robot.inverse_dynamics`` / the raw ``pin.rnea`` loop (<= 0.7), ``simulate()`` with the LS spring /
   ``Robot.inverse_dynamics`` (<= 1.3), the raw rnea loop / the compiled closed form (>= 30x).

Run it from a ``pip install .`` environment (no dask: xarray imports it for every data set when it
is installed) for the figures a user sees: python benchmarks/bench_goals.py [--reproduce] [--runs N]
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
    goal("Robot.inverse_dynamics / raw rnea loop", t_id / t_raw, "<= 0.7", t_id <= 0.7 * t_raw)
    goal("simulate(LS) / Robot.inverse_dynamics", t_sim / t_id, "<= 1.3", t_sim <= 1.3 * t_id)
    print(f"  {'simulate(LS, pinocchio_forces) / Robot.inverse_dynamics':58s} {t_forces / t_id:8.2f}")
    goal("raw rnea loop / closed form torques()", t_raw / t_cf, ">= 30", t_raw >= 30 * t_cf)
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
        "<= 4.5",
        t_fine <= 4.5 * t_coarse,
    )
    print(
        f"  {'one T_vert, ' + str(len(fine)) + ' / ' + str(len(coarse)) + ' T_n (4x the T_n)':58s} "
        f"{t_tn_fine / t_tn_coarse:8.2f}   (1.0: free in T_n)"
    )
    rss = max_rss_of_map(0.0125)
    goal(f"peak memory of the {len(fine)}x{len(fine)} map [MB]", rss, "< 500", rss < 500)


MIX = '[[task]]\ntrajectory = "S"\nT_vert = 0.55\nT_stop = 0.11\n'


def timed(words: list[str], env: dict[str, str] | None = None) -> float:
    """Wall time [s] of one whole ``rr4rr`` process (its start-up included)."""
    t0 = time.perf_counter()
    subprocess.run(["rr4rr", *words], check=True, capture_output=True, env=env)
    return time.perf_counter() - t0


def command_line(reproduce: bool, runs: int) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        mix = os.path.join(tmp, "mix.toml")
        with open(mix, "w", encoding="utf-8") as handle:
            handle.write(MIX)
        commands = {
            "rr4rr --help [s]": (["--help"], 0.3),
            "rr4rr simulate (one task) [s]": (["simulate"], 1.0),
            "rr4rr design --spring ts (one task) [s]": (
                ["design", "--tasks", mix, "--spring", "ts", "--quiet"],
                1.5,
            ),
            "rr4rr map (default) [s]": (["map", "--out", os.path.join(tmp, "map.nc")], 1.5),
        }
        for words, _ in commands.values():  # numba's cache filled (a first run compiles), files cached
            timed(words)
        before = load()
        times: dict[str, list[float]] = {name: [] for name in commands}
        for _ in range(runs):  # in turn, so that a change of load falls on every command alike
            for name, (words, _) in commands.items():
                times[name].append(timed(words))
        dask = importlib.util.find_spec("dask") is not None
        print(
            f"command line, medians of {runs} runs in turn, load {before} -> {load()}; dask installed: {dask} "
            "(xarray then imports it for every data set, ~0.4 s; `pip install .` leaves it out)"
        )
        for name, (_, target) in commands.items():
            median = float(np.median(times[name]))
            goal(name, median, f"< {target:g}", median < target)
        if reproduce:
            before = load()
            out = os.path.join(tmp, "results")
            warm = [timed(["reproduce", "--out", out, "--quiet"]) for _ in range(2)]
            cold = []
            for k in range(2):  # an empty numba cache: the first run after installing
                env = dict(os.environ, NUMBA_CACHE_DIR=os.path.join(tmp, f"numba-{k}"))
                cold.append(timed(["reproduce", "--out", out, "--quiet"], env))
            t_warm, t_cold = float(np.median(warm)), float(np.median(cold))
            print(f"  reproduce, load {before} -> {load()}: warm {warm}, first run {cold} [s]")
            goal("rr4rr reproduce, warm [s]", t_warm, "< 10", t_warm < 10)
            goal("first rr4rr reproduce / warm", t_cold / t_warm, "< 1.5", t_cold < 1.5 * t_warm)


if __name__ == "__main__":
    runs = int(sys.argv[sys.argv.index("--runs") + 1]) if "--runs" in sys.argv else 5
    dynamics()
    maps()
    command_line("--reproduce" in sys.argv, runs)
