r"""The task-optimal torsional spring: (k_ts, theta3n) with a grid-certified global optimum (Eq. 33).

The TS elastic moment is linear in two coefficients (basis ``[theta3, 1]``):

.. math::

    \tau_{3el,ts} = k_{ts}\theta_3 + (-k_{ts}\theta_{3n})

so the design of a torsional spring for a task mix is a 2-D problem solved in three steps:

1. a convex start: the coefficients minimizing the integral of tau3^2 over the mix, one 2 x 2
   solve (:func:`~rr4rr_pin.design.search.least_squares`);
2. a local refinement on the true objective (ICE, tau3,max, ...) in (k_ts, theta3n) inside the
   bounds (L-BFGS-B then Nelder-Mead, :func:`~rr4rr_pin.design.search.local_search`);
3. a brute-force grid over the whole box, evaluated as one product per task; if a grid point
   beats the local optimum the search restarts from it. The result reports the grid gap
   ``(best on grid - optimum) / optimum``: >= 0 certifies that no point of the grid is better.

Default bounds: stiffnesses of linearized natural periods 0.2 s to 5 s (Eq. 41) and preloads
within one turn, ``theta3n`` in [-2 pi, 2 pi] rad.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..balancing.base import stiffness_for_period
from ..balancing.torsional import TorsionalSpring
from ..checks import expects, pair, table
from ..errors import ParameterError
from ..jit import choice, preferred
from ..robot.model import Robot
from ..robot.params import RobotParams
from .mix import TaskDynamics, TaskMix, TaskSpec, as_mix, tuned_spring
from .objectives import MixEvaluator, Objective, objective
from .result import SpringDesign
from .search import least_squares, local_search, one_blas_thread

#: Natural periods [s] bounding the default stiffness box (Eq. 41).
PERIOD_BOUNDS = (0.2, 5.0)
#: Default preload box [rad].
THETA3N_BOUNDS = (-2.0 * math.pi, 2.0 * math.pi)
#: Default grid (k_ts, theta3n) of the certificate.
GRID = (41, 81)
#: Passes over the mix's samples a TS design costs, about: two local searches (~250 evaluations of one
#: candidate) and the certificate grid (:data:`GRID`, one vector pass); numba repays its start-up from
#: :data:`rr4rr_pin.jit.STARTUP_SAMPLES` sample-passes on (a mix of about 3 tasks), numpy below, unless
#: the caller chose for its whole job (:func:`rr4rr_pin.jit.preferred`, e.g. ``rr4rr reproduce``).
TS_PASSES = 300
#: Largest stiffness bound [N m/rad] and preload bound [rad] of a design box: any real spring is inside.
MAX_STIFFNESS = 1e8
MAX_ANGLE = 8 * math.pi


@dataclass(frozen=True)
class TSBounds:
    """The box of a torsional spring design.

    Attributes:
        k_ts: (low, high) stiffness [N m/rad], low > 0; ``None``: the periods of :data:`PERIOD_BOUNDS`.
        theta3n: (low, high) preload angle [rad].
    """

    k_ts: tuple[float, float] | None = None
    theta3n: tuple[float, float] = THETA3N_BOUNDS

    def box(self, dyn: TaskDynamics) -> tuple[np.ndarray, np.ndarray]:
        """``(low, high)`` of (k_ts [N m/rad], theta3n [rad]) for the robot of a task."""
        k = self.k_ts
        if k is None:
            fast, slow = PERIOD_BOUNDS
            k = (stiffness_for_period(dyn.params, slow), stiffness_for_period(dyn.params, fast))
        pair(k, "k_ts", 0.0, MAX_STIFFNESS, unit="N m/rad")
        if k[0] <= 0:
            raise ParameterError(f"the lower bound of k_ts must be > 0 N m/rad, got {k[0]!r}")
        return np.array([k[0], self.theta3n[0]]), np.array([k[1], self.theta3n[1]])

    def __post_init__(self) -> None:
        if self.k_ts is not None:
            pair(self.k_ts, "k_ts", 0.0, MAX_STIFFNESS, unit="N m/rad")
        pair(self.theta3n, "theta3n", -MAX_ANGLE, MAX_ANGLE, unit="rad")

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str = "[ts]") -> TSBounds:
        """From a ``[ts]`` table: ``k_ts = [lo, hi]`` [N m/rad], ``theta3n = [lo, hi]`` [rad].

        Raises:
            ParameterError: an unknown key, or a bound that is not a (low, high) pair of numbers.
        """
        values = table(data, where, ("k_ts", "theta3n"))
        try:
            return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in values.items()})
        except ParameterError as err:
            raise ParameterError(f"{where}: {err}") from None


def ts_bases(dynamics: Sequence[TaskDynamics]) -> list[np.ndarray]:
    """The moment basis of the TS on every task, ``[theta3, 1]`` (N_i, 2), from the device itself."""
    unit = TorsionalSpring(1.0, 0.0)
    return [unit.moment_basis(d.params, d.base.theta3) for d in dynamics]


def coefficients(x: np.ndarray) -> np.ndarray:
    """(k_ts, theta3n) -> the TS coefficients ``[k_ts, -k_ts theta3n]``; x (2,) or (2, K)."""
    x = np.asarray(x, dtype=float)
    return np.array([x[0], -x[0] * x[1]])


@one_blas_thread
@expects(robot=Robot)
def optimize_ts(
    tasks: TaskMix | TaskSpec | Sequence[TaskSpec],
    goal: str | Objective = "ice",
    robot: Robot | None = None,
    bounds: TSBounds | None = None,
    grid: tuple[int, int] = GRID,
) -> SpringDesign:
    """The torsional spring minimizing ``goal`` over a task mix (module docstring).

    Args:
        tasks: a :class:`~rr4rr_pin.design.mix.TaskMix`, a task, or a list of tasks.
        goal: an objective (:func:`~rr4rr_pin.design.objectives.objective`): ``"ice"``, ``"tau3_max"``, ...
        robot: the robot (default: the paper's).
        bounds: the design box (default :class:`TSBounds`).
        grid: points of the certificate grid in (k_ts, theta3n).

    Returns:
        The design, with the grid gap and the bounds active at the optimum.
    """
    start_time = time.perf_counter()
    mix = as_mix(tasks)
    robot = robot if robot is not None else Robot()
    dynamics = mix.dynamics(robot)
    evaluator = MixEvaluator(dynamics, objective(goal))
    low, high = (bounds or TSBounds()).box(dynamics[0])
    bases = ts_bases(dynamics)
    count = 0

    def values(x: np.ndarray) -> np.ndarray:
        nonlocal count
        c = coefficients(x.reshape(2, -1))
        count += c.shape[1]
        return evaluator.of_basis(bases, c)

    def f(x: np.ndarray) -> float:
        return float(values(np.asarray(x))[0])

    samples = sum(len(d.base.t) for d in dynamics)
    with preferred(choice(TS_PASSES * samples)):  # one choice of kernels for the whole search
        c0 = least_squares(dynamics, bases)
        x0 = np.clip(np.array([c0[0], -c0[1] / c0[0] if c0[0] > 0 else 0.0]), low, high)
        start = f(x0)
        x, value, _ = local_search(f, x0, low, high)
        ks = np.linspace(low[0], high[0], grid[0])
        ts = np.linspace(low[1], high[1], grid[1])
        kk, tt = np.meshgrid(ks, ts, indexing="ij")
        grid_x = np.vstack((kk.ravel(), tt.ravel()))
        grid_values = values(grid_x)
        best = int(np.nanargmin(grid_values))
        grid_best = float(grid_values[best])
        if grid_best < value:
            x2, value2, _ = local_search(f, grid_x[:, best], low, high)
            if value2 < value:
                x, value = x2, value2
        return _design(
            evaluator, dynamics, x, value, start, grid_best, low, high, count, start_time, robot.params
        )


def _design(
    evaluator: MixEvaluator,
    dynamics: Sequence[TaskDynamics],
    x: np.ndarray,
    value: float,
    start: float,
    grid_best: float,
    low: np.ndarray,
    high: np.ndarray,
    count: int,
    start_time: float,
    params: RobotParams,
) -> SpringDesign:
    device = TorsionalSpring(float(x[0]), float(x[1]))
    moments = [device.torque(d.params, d.base.theta3)[:, None] for d in dynamics]
    metrics = {k: float(v[0]) for k, v in evaluator.mix_metrics(moments).items()}
    tuned = tuned_spring("TS", params, dynamics)
    references = {
        "WB": evaluator.reference("WB"),
        "EB": evaluator.reference("EB"),
        "tuned": math.nan
        if tuned is None
        else evaluator.of_device(lambda i, d: tuned.torque(d.params, d.base.theta3)),
    }
    names = ("k_ts", "theta3n")
    breaks = {}
    if tuned is not None:  # the reference on the design's box
        values = (tuned.k_ts, tuned.theta3n)  # type: ignore[attr-defined]
        slack = {f"{n} >= {lo:.6g}": v - lo for n, v, lo in zip(names, values, low, strict=True)}
        slack |= {f"{n} <= {hi:.6g}": hi - v for n, v, hi in zip(names, values, high, strict=True)}
        breaks = {"tuned": {k: float(v) for k, v in slack.items() if v < 0}}
        breaks = {k: v for k, v in breaks.items() if v}
    span = high - low
    active = tuple(
        [f"{n} >= {lo:.6g}" for n, v, lo, s in zip(names, x, low, span, strict=True) if v - lo <= 1e-6 * s]
        + [f"{n} <= {hi:.6g}" for n, v, hi, s in zip(names, x, high, span, strict=True) if hi - v <= 1e-6 * s]
    )
    return SpringDesign(
        device=device,
        objective=evaluator.objective.name,
        unit=evaluator.objective.unit,
        value=float(evaluator(moments)[0]),
        parameters={"k_ts": device.k_ts, "theta3n": device.theta3n},
        references=references,
        metrics=metrics,
        start=start,
        grid_best=grid_best,
        grid_gap=(grid_best - value) / abs(value),
        active=active,
        evaluations=count,
        seconds=time.perf_counter() - start_time,
        reference_breaks=breaks,
    )
