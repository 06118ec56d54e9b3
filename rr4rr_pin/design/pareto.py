r"""Trade-offs: the Pareto front of ICE vs tau3,max of a torsional spring over a task mix.

Each point minimizes a weighted sum of the two indexes, each as a fraction of
its WB value over the mix (:mod:`~rr4rr_pin.design.objectives`):

.. math::

    \min_{k_{ts}, \theta_{3n}}\; \lambda \frac{ICE}{ICE^{WB}}
        + (1 - \lambda) \frac{\tau_{3,max}}{\tau_{3,max}^{WB}}

for weights :math:`\lambda` from 1 (ICE alone) to 0 (tau3,max alone), each by
:func:`~rr4rr_pin.design.torsional.optimize_ts`. A weighted sum finds the
convex part of the front; the brute-force grid of the certificate, with both
indexes evaluated at every point, gives its non-dominated points as a check
(``grid``). The weights run on any ``concurrent.futures.Executor`` (a local
process pool, or a dask client's executor), with the same result bitwise: each
point is one deterministic computation.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from concurrent.futures import Executor
from dataclasses import dataclass
from typing import Literal

import numpy as np

from ..robot.model import Robot, shared_robot
from ..robot.params import RobotParams
from ..workers import dispatch
from .mix import TaskMix, TaskSpec, as_mix
from .objectives import MixEvaluator, Objective
from .search import combine
from .torsional import GRID, TSBounds, coefficients, optimize_ts, ts_bases

#: Default weights of ICE, from ICE alone to tau3,max alone.
WEIGHTS = tuple(np.round(np.linspace(1.0, 0.0, 9), 10))

_LOCAL = threading.local()


@dataclass(frozen=True)
class ParetoFront:
    """ICE vs tau3,max of the optimal torsional springs of a mix.

    Attributes:
        weights: the weight of ICE at each point [-], (P,).
        ice: ICE of each point over the mix [N^2 m^2 s], (P,).
        tau3_max: tau3,max of each point over the mix [N m], (P,).
        k_ts: [N m/rad], (P,); theta3n: [rad], (P,).
        grid_ice, grid_tau3_max: the non-dominated points of the brute-force grid, (G,).
        references: ``{"WB": (ice, tau3_max), "EB": (...), "tuned": (...)}``.
    """

    weights: np.ndarray
    ice: np.ndarray
    tau3_max: np.ndarray
    k_ts: np.ndarray
    theta3n: np.ndarray
    grid_ice: np.ndarray
    grid_tau3_max: np.ndarray
    references: dict[str, tuple[float, float]]


def _goal(weight: float) -> Objective | str:
    if weight >= 1.0:
        return "ICE"
    if weight <= 0.0:
        return "tau3_max"
    return Objective((("ICE", weight), ("tau3_max", 1.0 - weight)))


def _point(
    params: RobotParams, tasks: tuple[TaskSpec, ...], dt: float, weight: float, bounds: TSBounds | None
) -> tuple[float, float, float, float]:
    """One point of the front: (ICE, tau3_max, k_ts, theta3n) of the optimum at ``weight``."""
    mixes: dict[tuple[tuple[TaskSpec, ...], float], TaskMix] = _LOCAL.__dict__.setdefault("mixes", {})
    mix = mixes.setdefault((tasks, dt), TaskMix(tasks, dt))
    robot = shared_robot(params)
    d = optimize_ts(mix, _goal(weight), robot=robot, bounds=bounds)
    dyn = mix.dynamics(robot)
    moments = [d.device.torque(t.params, t.base.theta3)[:, None] for t in dyn]
    both = MixEvaluator(dyn, Objective((("ICE", 0.5), ("tau3_max", 0.5)))).mix_metrics(moments)
    return float(both["ICE"][0]), float(both["tau3_max"][0]), d.parameters["k_ts"], d.parameters["theta3n"]


def non_dominated(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Indexes of the points not dominated in (a, b), both minimized, sorted by ``a``."""
    order = np.lexsort((b, a))
    keep, best = [], np.inf
    for i in order:
        if b[i] < best:
            keep.append(i)
            best = b[i]
    return np.array(keep, dtype=int)


def pareto_ts(
    tasks: TaskMix | TaskSpec | Sequence[TaskSpec],
    robot: Robot | None = None,
    weights: Sequence[float] = WEIGHTS,
    bounds: TSBounds | None = None,
    executor: Executor | Literal["process", "serial"] = "serial",
) -> ParetoFront:
    """The ICE vs tau3,max front of the torsional spring for a mix (module docstring).

    Args:
        tasks: a task mix, a task or a list of tasks.
        robot: the robot (default: the paper's).
        weights: weights of ICE in [0, 1].
        bounds: the TS design box.
        executor: ``"serial"`` (this process), ``"process"`` (a local process pool) or any executor.
    """
    mix = as_mix(tasks)
    robot = robot if robot is not None else Robot()
    params = robot.params
    args = [(params, mix.tasks, mix.dt, float(w), bounds) for w in weights]
    points = dispatch(_point, args, executor, unit="weight")
    ice, peak, k, t = (np.array(v) for v in zip(*points, strict=True))
    grid_ice, grid_peak = _grid_front(mix, robot, bounds)
    dyn = mix.dynamics(robot)
    both = Objective((("ICE", 0.5), ("tau3_max", 0.5)))
    ev = MixEvaluator(dyn, both)
    wb = ev.mix_metrics([np.zeros((len(d.base.t), 1)) for d in dyn])
    eb = ev.mix_metrics([(d.gravity * np.cos(d.base.theta3))[:, None] for d in dyn])
    return ParetoFront(
        np.asarray(weights, dtype=float),
        ice,
        peak,
        k,
        t,
        grid_ice,
        grid_peak,
        {
            "WB": (float(wb["ICE"][0]), float(wb["tau3_max"][0])),
            "EB": (float(eb["ICE"][0]), float(eb["tau3_max"][0])),
        },
    )


def _grid_front(mix: TaskMix, robot: Robot, bounds: TSBounds | None) -> tuple[np.ndarray, np.ndarray]:
    """The non-dominated (ICE, tau3_max) points of the certificate grid."""
    dyn = mix.dynamics(robot)
    low, high = (bounds or TSBounds()).box(dyn[0])
    ks, ts = np.linspace(low[0], high[0], GRID[0]), np.linspace(low[1], high[1], GRID[1])
    kk, tt = np.meshgrid(ks, ts, indexing="ij")
    c = coefficients(np.vstack((kk.ravel(), tt.ravel())))
    ev = MixEvaluator(dyn, Objective((("ICE", 0.5), ("tau3_max", 0.5))))
    values = ev.mix_metrics([combine(b, c) for b in ts_bases(dyn)])
    keep = non_dominated(values["ICE"], values["tau3_max"])
    return values["ICE"][keep], values["tau3_max"][keep]
