r"""Performance indexes as pluggable metrics of a task: ICE (Eq. 48) and tau3,max, declared once.

A balancing device changes only the crank torque. A :class:`Metric`
evaluates an index for K candidate crank torques at once, given the rest of
the task (the WB torques of J1, J2, J4, the velocities, the time):

.. math::

    \text{metric}(t, \tau^{WB}, \dot\theta, [\tau_3^{(1)} \dots \tau_3^{(K)}]) \to (K,)

The design maps (:mod:`rr4rr_pin.maps`) and any optimizer of the springs
read :data:`METRICS`; a new index (an energy model, say) is one
:class:`Metric` registered with :func:`register_metric`.

Candidates given as a basis product (``tau3 = tau[:, 2] + basis @ coefficients``,
how every device's moment is built) go to a metric's ``evaluate_moments``
when it has one: the kernels of :mod:`rr4rr_pin.tasks.kernels` never hold the
N x K torques, so the cost of K candidates is O(N K m) flops in O(N + K)
memory. A metric without it is evaluated on the written-out torques.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ParameterError
from .indexes import ice_integral
from .kernels import crank_of

#: ``(t (N,), tau (N, 4), theta_d (N, 4), tau3 (N, K)) -> (K,)``
Evaluator = Callable[[np.ndarray, np.ndarray, np.ndarray, np.ndarray], np.ndarray]
#: ``(t (N,), tau (N, 4), theta_d (N, 4)) -> state``: what does not depend on the candidates
Preparer = Callable[[np.ndarray, np.ndarray, np.ndarray], Any]
#: ``(state, basis (N, m), coefficients (m, K)) -> (K,)``
MomentEvaluator = Callable[[Any, np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class Metric:
    """An index of a task, evaluated for K candidate crank torques at once.

    Attributes:
        name: its key (``"ICE"``), the value of the maps' ``index`` coordinate.
        unit: its unit.
        title: what it is, in words.
        evaluate: ``(t, tau, theta_d, tau3) -> (K,)``: ``tau`` (N, 4) are the
            torques of the task (only J1, J2, J4 are read), ``tau3`` (N, K) the
            candidate crank torques [N m].
        prepare: ``(t, tau, theta_d) -> state``, the part of the index that
            does not depend on the candidates, computed once per task (optional,
            with ``evaluate_moments``).
        evaluate_moments: ``(state, basis, coefficients) -> (K,)``, the same
            index for ``tau3 = tau[:, 2] + basis @ coefficients`` without
            writing the (N, K) torques out (equal to ``evaluate`` to 1e-12,
            ``tests/test_kernels.py``).
    """

    name: str
    unit: str
    title: str
    evaluate: Evaluator
    prepare: Preparer | None = None
    evaluate_moments: MomentEvaluator | None = None

    def __post_init__(self) -> None:
        if (self.prepare is None) != (self.evaluate_moments is None):
            raise ParameterError(f"metric {self.name!r}: give both prepare and evaluate_moments, or neither")


def _ice(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray, tau3: np.ndarray) -> np.ndarray:
    return _fixed_ice(t, tau, theta_d) + ice_integral(t, tau3, theta_d[:, 2:3])


def _fixed_ice(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray) -> float:
    return float(ice_integral(t, tau[:, [0, 1, 3]], theta_d[:, [0, 1, 3]]).sum())


def _ice_prepare(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray) -> tuple[Any, ...]:
    return (_fixed_ice(t, tau, theta_d), crank_of(t, tau, theta_d))


def _ice_moments(state: tuple[Any, ...], basis: np.ndarray, coefficients: np.ndarray) -> np.ndarray:
    fixed, crank = state
    return fixed + crank.ice(basis, coefficients)


def _tau3_max_prepare(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray) -> Any:
    return crank_of(t, tau, theta_d)  # shared with ICE: one pass gives both


def _tau3_max_moments(state: Any, basis: np.ndarray, coefficients: np.ndarray) -> np.ndarray:
    return state.peak(basis, coefficients)


def _tau3_max(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray, tau3: np.ndarray) -> np.ndarray:
    return np.maximum(tau3.max(axis=0), -tau3.min(axis=0))


METRICS: dict[str, Metric] = {
    m.name: m
    for m in (
        Metric("ICE", "N^2 m^2 s", "Integral Control Effort, Eq. (48)", _ice, _ice_prepare, _ice_moments),
        Metric("tau3_max", "N m", "peak |tau3|", _tau3_max, _tau3_max_prepare, _tau3_max_moments),
    )
}


def register_metric(metric: Metric) -> Metric:
    """Add a metric to :data:`METRICS` (its name must be new); returns it."""
    if metric.name in METRICS:
        raise ParameterError(f"a metric named {metric.name!r} is already registered")
    METRICS[metric.name] = metric
    return metric


def metric(name: str) -> Metric:
    """The registered metric ``name``; a :class:`ParameterError` listing the valid names."""
    try:
        return METRICS[name]
    except (KeyError, TypeError):
        raise ParameterError(f"index must be one of {list(METRICS)}, got {name!r}") from None
