r"""The separated evaluation of one design-map cell (Section 9).

A balancing device changes only the crank torque, through an elastic moment
that depends on :math:`\theta_3` alone:

.. math::

    \tau_3^{X}(t) = \tau_3^{WB}(t) + \tau_{3el}^{X}(\theta_3(t))

:class:`BaseDynamics` holds the WB dynamics of one task (Pinocchio by
default, the closed form as cross-check) and evaluates every device at any
number of natural periods at once. For the tuned springs the elastic moment is
linear in two :math:`T_n`-dependent constants: TS,
:math:`k_{ts}\theta_3 + m_{eq} g l_3` (Eq. 34); LS,
:math:`k_{ls}\,u/2 - k_{ls} l_{und}\,u/(2d)` with :math:`u = C c_3 - B s_3`,
:math:`d = \overline{S_2S_4}` (Eq. 37). :func:`thresholds` finds where a
spring is as good as EB (Fig. 18) by Brent's method on that continuous
function.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property, lru_cache
from typing import Literal

import numpy as np
from scipy.optimize import brentq

from .closed_form import torques
from .errors import ParameterError
from .indexes import ice_integral
from .model import Robot
from .params import RobotParams
from .springs import LinearSpring, TorsionalSpring, gravity_moment
from .trajectories import Trajectory, radial_task, sample, square_task

TRAJECTORIES = ("S", "R")
BALANCING = ("WB", "EB", "TS", "LS")
SPRINGS = ("TS", "LS")
INDEXES = ("ICE", "tau3max")
#: Tolerance of the threshold roots [s].
THRESHOLD_XTOL = 1e-10

Method = Literal["pinocchio", "closed_form"]


@dataclass(frozen=True)
class BaseDynamics:
    """The robot dynamics along one task without balancing, reused for every spring.

    Attributes:
        params: robot parameters.
        t: sample times [s], (N,).
        tau: WB actuator torques [N m], (N, 4).
        qd: joint velocities [rad/s], (N, 4).
        theta3: crank angle [rad], (N,).
    """

    params: RobotParams
    t: np.ndarray
    tau: np.ndarray
    qd: np.ndarray
    theta3: np.ndarray

    @cached_property
    def ice_fixed(self) -> float:
        """ICE terms of J1, J2, J4, the same for every balancing device [N^2 m^2 s]."""
        return float(ice_integral(self.t, self.tau[:, [0, 1, 3]], self.qd[:, [0, 1, 3]]).sum())

    @cached_property
    def _basis(self) -> dict[str, np.ndarray]:
        """Time series the elastic moments are linear combinations of, (N, m) per device."""
        p, th = self.params, self.theta3
        geometry = LinearSpring.tuned(p, 1.0)  # any tuning: only the attachment geometry is used
        u = geometry.C * np.cos(th) - geometry.B * np.sin(th)
        ones = np.ones_like(th)
        return {
            "WB": np.zeros((len(th), 1)),
            "EB": (gravity_moment(p) * np.cos(th))[:, None],
            "TS": np.column_stack((th, ones)),
            "LS": np.column_stack((0.5 * u, -0.5 * u / geometry.length(th))),
        }

    def _coefficients(self, balancing: str, T_n: np.ndarray) -> np.ndarray:
        """Coefficients (m, K) of the basis for each natural period."""
        if balancing in ("WB", "EB"):
            return np.ones((1, len(T_n)))
        if balancing in SPRINGS:
            return np.column_stack([_spring_coefficients(self.params, balancing, float(x)) for x in T_n])
        raise ParameterError(f"balancing must be one of {BALANCING}, got {balancing!r}")

    def elastic_moment(self, balancing: str, T_n: Sequence[float] | np.ndarray) -> np.ndarray:
        """Elastic moment of a device along the task [N m], (N, K) for K natural periods.

        WB and EB do not depend on ``T_n``; their K columns are equal.
        """
        tn = np.atleast_1d(np.asarray(T_n, dtype=float))
        basis, coefficients = self._basis[balancing], self._coefficients(balancing, tn)
        out = basis[:, :1] * coefficients[0]  # an explicit sum, not BLAS: the same bits on any thread count
        for j in range(1, basis.shape[1]):
            out += basis[:, j : j + 1] * coefficients[j]
        return out

    def indexes(self, balancing: str, T_n: Sequence[float] | np.ndarray) -> dict[str, np.ndarray]:
        """``{"ICE": (K,), "tau3max": (K,)}`` of a device for each natural period."""
        tau3 = self.tau[:, 2:3] + self.elastic_moment(balancing, T_n)
        ice3 = ice_integral(self.t, tau3, self.qd[:, 2:3])
        return {"ICE": self.ice_fixed + ice3, "tau3max": np.maximum(tau3.max(axis=0), -tau3.min(axis=0))}


@lru_cache(maxsize=4096)
def _spring_coefficients(params: RobotParams, balancing: str, T_n: float) -> tuple[float, float]:
    """``(k_ts, m_eq g l3)`` of the tuned TS or ``(k_ls, k_ls l_und)`` of the tuned LS at ``T_n`` [s]."""
    if balancing == "TS":
        return TorsionalSpring.tuned(params, T_n).k_ts, gravity_moment(params)
    spring = LinearSpring.tuned(params, T_n)
    return spring.k_ls, spring.k_ls * spring.l_und


def task_trajectory(
    params: RobotParams, trajectory: str, stop_ratio: float, T_vert: float, dt: float
) -> Trajectory:
    """The sampled trajectory of a scenario: S or R at ``T_vert`` [s], stops ``stop_ratio * T_vert``."""
    if trajectory not in TRAJECTORIES:
        raise ParameterError(f"trajectory must be one of {TRAJECTORIES}, got {trajectory!r}")
    make = square_task if trajectory == "S" else radial_task
    return sample(params, make(T_vert, stop_ratio * T_vert), dt=dt, label=trajectory)


def base_dynamics(
    robot: Robot,
    trajectory: str,
    stop_ratio: float,
    T_vert: float,
    dt: float = 1e-3,
    method: Method = "pinocchio",
) -> BaseDynamics:
    """WB dynamics of a scenario, through Pinocchio or the closed form."""
    tr = task_trajectory(robot.params, trajectory, stop_ratio, T_vert, dt)
    if method == "pinocchio":
        tau = robot.inverse_dynamics(tr.q, tr.qd, tr.qdd)
    elif method == "closed_form":
        tau = torques(robot.params, tr.q, tr.qd, tr.qdd)
    else:
        raise ParameterError(f"method must be 'pinocchio' or 'closed_form', got {method!r}")
    return BaseDynamics(robot.params, tr.t, tau, tr.qd, tr.q[:, 2])


def thresholds(
    base: BaseDynamics, spring: str, index: str, T_n: np.ndarray, grid_values: np.ndarray | None = None
) -> list[float]:
    """The natural periods [s] where ``spring`` is as good as EB for ``index``, by Brent's method.

    Roots are bracketed by sign changes of ``index_spring - index_EB`` on the
    grid ``T_n`` and refined to :data:`THRESHOLD_XTOL` on the continuous function.

    Args:
        base: the dynamics of the task.
        spring: ``"TS"`` or ``"LS"``.
        index: ``"ICE"`` or ``"tau3max"``.
        T_n: the bracketing grid [s].
        grid_values: the spring's index on ``T_n``, if already computed.
    """
    eb = float(base.indexes("EB", [1.0])[index][0])

    def gap(tn: float) -> float:
        return float(base.indexes(spring, [tn])[index][0]) - eb

    values = (base.indexes(spring, T_n)[index] if grid_values is None else grid_values) - eb
    roots = []
    for i in np.nonzero(np.sign(values[:-1]) * np.sign(values[1:]) <= 0)[0]:
        if values[i] == 0.0:
            roots.append(float(T_n[i]))
        elif values[i + 1] != 0.0:
            roots.append(float(brentq(gap, T_n[i], T_n[i + 1], xtol=THRESHOLD_XTOL)))
    return sorted(set(roots))
