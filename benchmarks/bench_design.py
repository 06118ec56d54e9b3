"""Spring design speed: the designer's fast paths against their references, side by side, and the study.

Trajectory S, T_vert = 0.55 s, T_stop = 0.3 T_vert, 0.5 kg (the issue's case). The robot dynamics
of the task is computed once (Pinocchio) and timed apart. Each row times a reference and its fast
path on the same inputs (best of several runs, the ratio is what to read: absolute times swing
with the load of the machine):

* one objective evaluation: the written-out moments through ``MixEvaluator.__call__`` (the
  metric recomputes the ICE of J1, J2, J4 on every call) vs ``MixEvaluator.of_basis`` (per-task
  state prepared once, compiled ICE kernel), for one candidate and for the TS grid;
* the LS inner step at one attachment: ``ls_bases`` + ``quadratic`` + ``qp_2d`` vs
  ``LSTerms.quadratic`` + ``solve_qp`` (trigonometry once per mix, compiled G, h and QP);
* the gradient of the inner minimum for the outer SLSQP: scipy's finite differences (what the
  search used before, 5 inner steps) vs the exact one (:func:`inner_gradient`);
* whole designs with the numpy paths (``RR4RR_NUMBA=0``) vs the compiled ones, and the LS design
  with BLAS threaded by OpenBLAS vs on one thread;
* the report study ``springs_beyond_study`` (12 scenarios, a TS and an LS design each), serial.

Run: python benchmarks/bench_design.py
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from typing import Any

import numpy as np
from scipy.optimize._numdiff import approx_derivative

from rr4rr_pin import Robot
from rr4rr_pin.design import MixEvaluator, TaskMix, TaskSpec, objective, optimize_ls, optimize_ts
from rr4rr_pin.design.kernels import LSTerms
from rr4rr_pin.design.linear import inner_gradient, ls_bases, qp_2d, solve_qp, spring_rows
from rr4rr_pin.design.packaging import LSBounds
from rr4rr_pin.design.search import combine, quadratic
from rr4rr_pin.design.torsional import GRID, coefficients, ts_bases
from rr4rr_pin.paper.studies import springs_beyond_study


def best_of(fn: Callable[[], Any], repeat: int = 3) -> tuple[float, Any]:
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def numba(flag: str, fn: Callable[[], Any]) -> Callable[[], Any]:
    """``fn`` with ``RR4RR_NUMBA=flag`` (``"0"``: every designer path on its numpy reference)."""

    def run() -> Any:
        old = os.environ.get("RR4RR_NUMBA")
        os.environ["RR4RR_NUMBA"] = flag
        try:
            return fn()
        finally:
            if old is None:
                del os.environ["RR4RR_NUMBA"]
            else:
                os.environ["RR4RR_NUMBA"] = old

    return run


def row(name: str, t_ref: float, t_fast: float, note: str = "") -> None:
    print(f"{name:52s} {t_ref * 1e3:11.3f} {t_fast * 1e3:11.3f} {t_ref / t_fast:8.1f}x  {note}")


def main() -> None:
    robot = Robot()
    task = TaskSpec("S", 0.55, 0.3 * 0.55, 0.5)
    t_dyn, dyn = best_of(lambda: TaskMix((task,)).dynamics(robot), repeat=3)
    mix = TaskMix((task,))
    mix.dynamics(robot)
    ev = MixEvaluator(dyn, objective("ice"))
    bases = ts_bases(dyn)
    c = np.array([[100.0], [30.0]])
    print(f"task: {len(dyn[0].base.t)} samples; WB dynamics (Pinocchio, once) {t_dyn * 1e3:.1f} ms")
    print(f"{'step':52s} {'ref [ms]':>11s} {'fast [ms]':>11s} {'ratio':>9s}")

    t_ref, v_ref = best_of(lambda: ev([combine(b, c) for b in bases]), repeat=50)
    t_new, v_new = best_of(lambda: ev.of_basis(bases, c), repeat=50)
    row(
        "one ICE evaluation, TS (written out vs of_basis)",
        t_ref,
        t_new,
        f"rel. diff {_rel(v_new, v_ref):.1e}",
    )
    k, th = np.meshgrid(np.linspace(20.0, 400.0, GRID[0]), np.linspace(-6.0, 6.0, GRID[1]), indexing="ij")
    grid = coefficients(np.vstack((k.ravel(), th.ravel())))
    t_ref, v_ref = best_of(lambda: ev([combine(b, grid) for b in bases]), repeat=5)
    t_new, v_new = best_of(lambda: ev.of_basis(bases, grid), repeat=5)
    row(f"the TS grid, {grid.shape[1]} candidates", t_ref, t_new, f"rel. diff {_rel(v_new, v_ref):.1e}")

    a = np.array([0.13, 0.15, 0.39, 0.07])
    terms = LSTerms.of(dyn)
    M, r = spring_rows(a, LSBounds(), robot.params)

    def inner_ref() -> float:
        G, h, q = quadratic(dyn, ls_bases(dyn, a))
        x = qp_2d(G, h, M, r)
        return float(x @ G @ x + 2 * h @ x + q)

    def inner_new() -> float:
        G, h = terms.quadratic(a)
        x = solve_qp(G, h, M, r)
        return float(x @ G @ x + 2 * h @ x + terms_q)

    terms_q = quadratic(dyn, ls_bases(dyn, a))[2]
    t_ref, v_ref = best_of(inner_ref, repeat=50)
    t_new, v_new = best_of(inner_new, repeat=50)
    row(
        "LS inner step (basis, G h, 2-D QP) at one attachment",
        t_ref,
        t_new,
        f"rel. diff {_rel(v_new, v_ref):.1e}",
    )

    def minimum(x: np.ndarray) -> float:
        G, h = terms.quadratic(x)
        y = solve_qp(G, h, *spring_rows(x, LSBounds(), robot.params))
        return float(y @ G @ y + 2 * h @ y + terms_q)

    def exact() -> np.ndarray:
        G, h = terms.quadratic(a)
        y = solve_qp(G, h, M, r)
        return inner_gradient(terms, a, y, G, h, LSBounds(), robot.params)

    t_ref, g_ref = best_of(lambda: approx_derivative(minimum, a), repeat=50)
    t_new, g_new = best_of(exact, repeat=50)
    row(
        "gradient of the inner minimum (FD vs exact)",
        t_ref,
        t_new,
        f"rel. diff {_rel(g_new, g_ref):.1e} (FD)",
    )
    cs = np.array([[1500.0], [300.0]])
    t_ref, v_ref = best_of(lambda: ev([combine(b, cs) for b in ls_bases(dyn, a)]), repeat=50)
    t_new, v_new = best_of(lambda: ev.of_basis(terms.bases(a), cs), repeat=50)
    row("LS true objective at one attachment", t_ref, t_new, f"rel. diff {_rel(v_new, v_ref):.1e}")

    t_ref, ts_ref = best_of(numba("0", lambda: optimize_ts(mix, "ice", robot=robot)))
    t_new, ts = best_of(lambda: optimize_ts(mix, "ice", robot=robot))
    row(
        f"TS design ({ts.evaluations} candidates), goal < 1 s",
        t_ref,
        t_new,
        f"ICE {ts.value:.6f} (ref {ts_ref.value:.6f}), gap {ts.grid_gap:+.1e}",
    )
    t_ref, ls_ref = best_of(numba("0", lambda: optimize_ls(mix, "ice", robot=robot)), repeat=3)
    t_new, ls = best_of(lambda: optimize_ls(mix, "ice", robot=robot), repeat=3)
    row(
        f"LS design, free attachment ({ls.evaluations} evals), goal < 30 s",
        t_ref,
        t_new,
        f"ICE {ls.value:.6f} (ref {ls_ref.value:.6f})",
    )
    threaded = optimize_ls.__wrapped__  # type: ignore[attr-defined]
    t_ref, _ = best_of(lambda: threaded(mix, "ice", robot=robot), repeat=3)
    row("LS design: BLAS threaded vs one thread", t_ref, t_new)

    t_ref, _ = best_of(numba("0", lambda: springs_beyond_study(robot, executor="serial")), repeat=2)
    t_new, _ = best_of(lambda: springs_beyond_study(robot, executor="serial"), repeat=2)
    row("springs_beyond_study, serial (numpy paths vs compiled)", t_ref, t_new)
    t_pool, _ = best_of(lambda: springs_beyond_study(robot, executor="process"), repeat=2)
    print(f"springs_beyond_study on a process pool: {t_pool:.2f} s; load average {os.getloadavg()[0]:.2f}")


def _rel(a: Any, b: Any) -> float:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.abs(a - b).max() / np.abs(b).max())


if __name__ == "__main__":
    main()
