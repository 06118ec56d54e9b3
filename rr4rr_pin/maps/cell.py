"""One design-map cell: a task's dynamics once, then every device and natural period (Section 9).

A scenario is a named task (:func:`scenario`: S or R of the task registry at
a ``T_vert`` with stops a fraction of it). :func:`base_dynamics` computes its
WB dynamics (:class:`~rr4rr_pin.tasks.dynamics.BaseDynamics`) through the
compiled closed form of Eqs. 29-31 by default, or Pinocchio's constrained
RNEA as the referee (``tests/test_sweep.py`` and ``tests/test_consistency.py``
hold them equal to 1e-9 relative over random robots); every device and
natural period is then a basis product. :func:`thresholds` finds where a
spring is as good as EB (Fig. 18) by Brent's method on that continuous
function.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from ..errors import ParameterError
from ..robot.closed_form import torques
from ..robot.params import RobotParams
from ..tasks.dynamics import BaseDynamics
from ..tasks.registry import NAMED, task_kind
from ..tasks.spec import TaskSpec
from ..tasks.trajectories import Trajectory

if TYPE_CHECKING:
    from ..robot.model import Robot

#: The trajectories of a map: the registry's named kinds (S, R).
TRAJECTORIES = NAMED
#: Tolerance of the threshold roots [s].
THRESHOLD_XTOL = 1e-10

Method = Literal["pinocchio", "closed_form"]
METHODS = ("pinocchio", "closed_form")


def scenario(trajectory: str, stop_ratio: float, T_vert: float) -> TaskSpec:
    """The task of a map scenario: a named kind (S, R) at ``T_vert`` [s] with stops ``stop_ratio T_vert``.

    Raises:
        ParameterError: a kind that is not :data:`~rr4rr_pin.tasks.registry.NAMED`.
    """
    if not task_kind(trajectory).named:
        raise ParameterError(f"trajectory must be one of {list(TRAJECTORIES)}, got {trajectory!r}")
    return TaskSpec(trajectory, T_vert, stop_ratio * T_vert, name=trajectory)


def task_trajectory(
    params: RobotParams, trajectory: str, stop_ratio: float, T_vert: float, dt: float
) -> Trajectory:
    """The sampled trajectory of a scenario (:func:`scenario`) on the robot ``params`` [s, rad]."""
    return scenario(trajectory, stop_ratio, T_vert).sample(params, dt)


def base_dynamics(
    robot: Robot,
    trajectory: str,
    stop_ratio: float,
    T_vert: float,
    dt: float = 1e-3,
    method: Method = "closed_form",
    options: Mapping[str, Mapping[str, Any]] | None = None,
) -> BaseDynamics:
    """WB dynamics of a scenario, through the closed form (default) or Pinocchio (the referee)."""
    tr = task_trajectory(robot.params, trajectory, stop_ratio, T_vert, dt)
    if method == "pinocchio":
        tau = robot.inverse_dynamics(tr.theta, tr.theta_d, tr.theta_dd)
    elif method == "closed_form":
        tau = torques(robot.params, tr.theta, tr.theta_d, tr.theta_dd)
    else:
        raise ParameterError(f"method must be one of {METHODS}, got {method!r}")
    return BaseDynamics(robot.params, tr.t, tau, tr.theta_d, tr.theta[:, 2], dict(options or {}))


def thresholds(
    base: BaseDynamics, spring: str, index: str, T_n: np.ndarray, grid_values: np.ndarray | None = None
) -> list[float]:
    """The natural periods [s] where ``spring`` is as good as EB for ``index``, by Brent's method.

    Roots are bracketed by sign changes of ``index_spring - index_EB`` between
    neighbouring feasible points of the grid ``T_n`` and refined to
    :data:`THRESHOLD_XTOL` on the continuous function (:func:`brent`, which starts from the
    grid's values at the ends of the bracket; each period inside is one
    :meth:`~rr4rr_pin.tasks.dynamics.BaseDynamics.index_of_period`).

    Args:
        base: the dynamics of the task.
        spring: a tuned device's label (``"TS"``, ``"LS"``).
        index: a metric's name (``"ICE"``, ``"tau3_max"``).
        T_n: the bracketing grid [s].
        grid_values: the spring's index on ``T_n``, if already computed.
    """
    eb = float(base.indexes("EB", [1.0], [index])[index][0])
    values = (base.indexes(spring, T_n, [index])[index] if grid_values is None else grid_values) - eb
    roots = []
    finite, sign = np.isfinite(values), np.sign(values)
    brackets = finite[:-1] & finite[1:] & ~(sign[:-1] * sign[1:] > 0)  # a sign change or a zero
    if brackets.any():
        at = base.index_of_period(spring, index)

        def gap(tn: float) -> float:
            return at(tn) - eb

    for i in np.flatnonzero(brackets):
        if values[i] == 0.0:
            roots.append(float(T_n[i]))
        elif values[i + 1] != 0.0:
            ends = (float(T_n[i]), float(T_n[i + 1]))
            roots.append(brent(gap, *ends, float(values[i]), float(values[i + 1]), THRESHOLD_XTOL))
    return sorted(set(roots))


#: Brent's relative tolerance (scipy's ``brentq`` default: 4 machine epsilons) and most iterations.
BRENT_RTOL = 4 * float(np.finfo(float).eps)
BRENT_ITERATIONS = 100


def brent(
    f: Callable[[float], float],
    a: float,
    b: float,
    fa: float,
    fb: float,
    xtol: float,
    rtol: float = BRENT_RTOL,
    iterations: int = BRENT_ITERATIONS,
) -> float:
    """A root of ``f`` in ``[a, b]`` by Brent's method, from ``fa = f(a)``, ``fb = f(b)`` of opposite signs.

    The steps of scipy's ``brentq`` (inverse quadratic or linear interpolation, bisection when
    they would not shrink the bracket fast enough), so the same root to the same tolerance, here
    from the two end values the caller holds (the map's grid): two evaluations fewer a root, and
    no scipy.optimize to import (~0.2 s). ``tests/test_map_speed.py`` holds it to ``brentq``.

    Args:
        f: the function [any unit] of the abscissa [s].
        a: one end [s].
        b: the other end [s].
        fa: ``f(a)``.
        fb: ``f(b)``.
        xtol: the absolute tolerance on the root [s].
        rtol: the relative tolerance on the root [-].
        iterations: the most evaluations of ``f``.

    Raises:
        ParameterError: ``fa`` and ``fb`` of the same sign, a NaN value, or no convergence.
    """
    if fa * fb > 0 or fa != fa or fb != fb:
        raise ParameterError(f"brent: f(a) = {fa!r} and f(b) = {fb!r} must be numbers of opposite signs")
    if fa == 0:
        return a
    if fb == 0:
        return b
    prev, cur, fprev, fcur = a, b, fa, fb
    block = fblock = 0.0  # the other end of the bracket, [cur, block]
    step = last = 0.0  # this step and the one before
    for _ in range(iterations):
        if fprev != 0 and fcur != 0 and math.copysign(1.0, fprev) != math.copysign(1.0, fcur):
            block, fblock = prev, fprev
            step = last = cur - prev
        if abs(fblock) < abs(fcur):  # cur: the end nearer the root
            prev, cur, block = cur, block, cur
            fprev, fcur, fblock = fcur, fblock, fcur
        delta = (xtol + rtol * abs(cur)) / 2
        half = (block - cur) / 2
        if fcur == 0 or abs(half) < delta:
            return cur
        if abs(last) > delta and abs(fcur) < abs(fprev):
            if prev == block:  # the secant
                trial = -fcur * (cur - prev) / (fcur - fprev)
            else:  # inverse quadratic interpolation
                slope_prev = (fprev - fcur) / (prev - cur)
                slope_block = (fblock - fcur) / (block - cur)
                trial = (
                    -fcur
                    * (fblock * slope_block - fprev * slope_prev)
                    / (slope_block * slope_prev * (fblock - fprev))
                )
            if 2 * abs(trial) < min(abs(last), 3 * abs(half) - delta):
                last, step = step, trial
            else:
                last = step = half
        else:
            last = step = half
        prev, fprev = cur, fcur
        cur += step if abs(step) > delta else (delta if half > 0 else -delta)
        fcur = f(cur)
        if fcur != fcur:
            raise ParameterError(f"brent: f({cur!r}) is NaN, the search cannot go on")
    raise ParameterError(f"brent: no root to {xtol:g} within {iterations} evaluations in [{a!r}, {b!r}]")
