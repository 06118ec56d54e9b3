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

from collections.abc import Mapping
from typing import Any, Literal

import numpy as np

from ..errors import ParameterError
from ..robot.closed_form import torques
from ..robot.model import Robot
from ..robot.params import RobotParams
from ..tasks.dynamics import BaseDynamics
from ..tasks.registry import NAMED, task_kind
from ..tasks.spec import TaskSpec
from ..tasks.trajectories import Trajectory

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
    :data:`THRESHOLD_XTOL` on the continuous function.

    Args:
        base: the dynamics of the task.
        spring: a tuned device's label (``"TS"``, ``"LS"``).
        index: a metric's name (``"ICE"``, ``"tau3_max"``).
        T_n: the bracketing grid [s].
        grid_values: the spring's index on ``T_n``, if already computed.
    """
    eb = float(base.indexes("EB", [1.0], [index])[index][0])

    def gap(tn: float, task: BaseDynamics) -> float:
        return float(task.indexes(spring, [tn], [index])[index][0]) - eb

    values = (base.indexes(spring, T_n, [index])[index] if grid_values is None else grid_values) - eb
    roots = []
    finite, sign = np.isfinite(values), np.sign(values)
    brackets = finite[:-1] & finite[1:] & ~(sign[:-1] * sign[1:] > 0)  # a sign change or a zero
    for i in np.flatnonzero(brackets):
        if values[i] == 0.0:
            roots.append(float(T_n[i]))
        elif values[i + 1] != 0.0:
            from scipy.optimize import brentq  # on first use: ~0.6 s to import

            # the task as an argument, not in gap's closure: scipy wraps gap in a reference cycle, which
            # would keep every cell's dynamics alive until the next garbage collection
            roots.append(float(brentq(gap, T_n[i], T_n[i + 1], args=(base,), xtol=THRESHOLD_XTOL)))
    return sorted(set(roots))
