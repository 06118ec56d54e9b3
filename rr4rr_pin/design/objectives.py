r"""Objectives of a spring design over a task mix: ICE (Eq. 48), tau3,max, weighted sums, any metric.

A spring changes only the crank torque. For task :math:`i` of a mix with WB
crank torque :math:`\tau_{3,i}^{WB}` and a candidate elastic moment
:math:`m_i = B_i c` (the device's ``moment_basis`` times its coefficients),

.. math::

    \tau_{3,i} = \tau_{3,i}^{WB} + B_i c, \qquad
    J(c) = \sum_t \omega_t \frac{\sum_i w_i\, M_t(\tau_{3,i})}{R_t}

with :math:`M_t` a registered metric (:data:`rr4rr_pin.tasks.METRICS`, so an
energy metric registered later plugs in by name), :math:`w_i` the task
shares (the weights normalized to a sum of 1: the objective of a mix is a
weighted mean, in the metric's unit), :math:`\omega_t` the term weights and :math:`R_t` a reference: 1 for
a single term (the objective is then the metric itself, in its unit), the WB
value of the mix for a weighted sum of several (each term a fraction of WB,
as in the paper's Figs. 14-17). Every candidate is evaluated through the
robot dynamics computed once per task (:class:`~rr4rr_pin.design.mix.TaskDynamics`);
K candidates cost one metric call on an (N, K) array per task.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..tasks.dynamics import TaskDynamics, shares
from ..tasks.metrics import METRICS, metric
from .search import combine

#: Aliases of the objectives' names (case-insensitive) -> metric names.
ALIASES = {"ice": "ICE", "tau3_max": "tau3_max", "tau3max": "tau3_max"}
#: Largest number of samples x candidates evaluated in one array [-] (bounds the memory).
CHUNK = 2_000_000


@dataclass(frozen=True)
class Objective:
    """A weighted sum of registered metrics over the tasks of a mix (module docstring).

    Attributes:
        terms: ``((metric name, weight), ...)``, weights > 0.
    """

    terms: tuple[tuple[str, float], ...]

    def __post_init__(self) -> None:
        if not self.terms:
            raise ParameterError("an objective needs at least one metric")
        for name, weight in self.terms:
            metric(name)
            if not (np.isfinite(weight) and weight > 0):
                raise ParameterError(f"the weight of {name!r} must be > 0, got {weight!r}")

    @property
    def name(self) -> str:
        """``ICE``, or ``0.5*ICE+0.5*tau3_max``."""
        if len(self.terms) == 1:
            return self.terms[0][0]
        return "+".join(f"{w:g}*{n}" for n, w in self.terms)

    @property
    def unit(self) -> str:
        """The unit of the value: the metric's for one term, ``-`` (fractions of WB) for a sum."""
        return metric(self.terms[0][0]).unit if len(self.terms) == 1 else "-"

    @property
    def metrics(self) -> tuple[str, ...]:
        """The metric names of the terms."""
        return tuple(n for n, _ in self.terms)


def objective(spec: str | Objective | Sequence[tuple[str, float]]) -> Objective:
    """An objective by name: ``ice``, ``tau3_max`` (or ``tau3max``), any metric of ``METRICS``, or a sum.

    A sum is written ``"ice+tau3_max"`` (equal weights) or ``"0.7*ice+0.3*tau3_max"``.

    Raises:
        ParameterError: an unknown metric (the message lists the valid names) or a bad weight.
    """
    if isinstance(spec, Objective):
        return spec
    if not isinstance(spec, str):
        return Objective(tuple((_metric_name(n), float(w)) for n, w in spec))
    parts = [p.strip() for p in spec.split("+")]
    terms = []
    for part in parts:
        weight_text, _, name = part.rpartition("*")
        try:
            weight = float(weight_text) if weight_text else 1.0
        except ValueError:
            raise ParameterError(f"objective term {part!r}: weight {weight_text!r} is not a number") from None
        terms.append((_metric_name(name), weight))
    if len(terms) > 1 and all(w == 1.0 for _, w in terms):
        terms = [(n, 1.0 / len(terms)) for n, _ in terms]
    return Objective(tuple(terms))


def _metric_name(name: str) -> str:
    if name in METRICS:
        return name
    alias = ALIASES.get(name.strip().lower())
    if alias is None:
        valid = sorted({*ALIASES, *METRICS})
        raise ParameterError(
            f"objective must name metrics among {valid} (or a sum 'ice+tau3_max'), got {name!r}"
        )
    return alias


def metric_values(dyn: TaskDynamics, name: str, moments: np.ndarray) -> np.ndarray:
    """A metric of one task for K candidate elastic moments ``moments`` [N m], (N, K) -> (K,)."""
    b = dyn.base
    evaluate = metric(name).evaluate
    k = moments.shape[1]
    step = max(1, CHUNK // max(1, len(b.t)))
    out = np.empty(k)
    for j in range(0, k, step):
        tau3 = b.tau[:, 2:3] + moments[:, j : j + step]
        out[j : j + step] = evaluate(b.t, b.tau, b.theta_d, tau3)
    return out


MomentFn = Callable[[int, TaskDynamics], np.ndarray]


@dataclass(frozen=True)
class MixEvaluator:
    """An objective over the dynamics of a mix; references WB and EB computed once.

    Attributes:
        dynamics: the tasks' WB dynamics.
        objective: what to minimize.
    """

    dynamics: tuple[TaskDynamics, ...]
    objective: Objective

    def __post_init__(self) -> None:
        zero = [np.zeros((len(d.base.t), 1)) for d in self.dynamics]
        object.__setattr__(self, "_wb", self.mix_metrics(zero))
        states = {}
        for name in self.objective.metrics:
            prepare = metric(name).prepare
            if prepare is not None:  # what does not depend on the candidates, once per task
                states[name] = [prepare(d.base.t, d.base.tau, d.base.theta_d) for d in self.dynamics]
        object.__setattr__(self, "_states", states)

    @property
    def weights(self) -> np.ndarray:
        """The tasks' shares [-], (T,): their weights normalized to a sum of 1 (a weighted mean)."""
        return shares(self.dynamics)

    def per_task(self, moments: Sequence[np.ndarray]) -> dict[str, np.ndarray]:
        """``{metric: (T, K)}`` of each task for candidate moments, one (N_i, K) array per task."""
        return {
            name: np.array([metric_values(d, name, m) for d, m in zip(self.dynamics, moments, strict=True)])
            for name in self.objective.metrics
        }

    def mix_metrics(self, moments: Sequence[np.ndarray]) -> dict[str, np.ndarray]:
        """``{metric: (K,)}``: the means over the tasks, weighted by their shares."""
        w = self.weights
        return {name: w @ values for name, values in self.per_task(moments).items()}

    def combine(self, values: dict[str, np.ndarray]) -> np.ndarray:
        """The objective from the mix's metric values (module docstring), (K,)."""
        terms = self.objective.terms
        if len(terms) == 1:
            return np.asarray(values[terms[0][0]], dtype=float)
        wb: dict[str, np.ndarray] = self._wb  # type: ignore[attr-defined]
        return np.asarray(sum(w * values[n] / wb[n][0] for n, w in terms), dtype=float)

    def __call__(self, moments: Sequence[np.ndarray]) -> np.ndarray:
        """The objective of K candidates, one (N_i, K) moment array per task -> (K,)."""
        return self.combine(self.mix_metrics(moments))

    def of_basis(self, bases: Sequence[np.ndarray], coefficients: np.ndarray) -> np.ndarray:
        """The objective of K candidates ``m_i = B_i c``: ``self([combine(b, c) for b in bases])``, (K,).

        Each metric with ``evaluate_moments`` reads its per-task state prepared once (the ICE of
        J1, J2, J4, which no spring changes) and a compiled kernel (:mod:`rr4rr_pin.tasks.kernels`)
        that never writes the (N_i, K) moments out; any other metric is evaluated on them. Equal to
        the written-out evaluation to 1e-12 relative (``tests/test_design_kernels.py``).

        Args:
            bases: one moment basis per task [N m per coefficient unit], (N_i, m).
            coefficients: the candidates' coefficients, (m,) or (m, K).
        """
        c = np.ascontiguousarray(np.reshape(coefficients, (bases[0].shape[1], -1)), dtype=float)
        states: dict[str, list[Any]] = self._states  # type: ignore[attr-defined]
        values = {}
        for name in self.objective.metrics:
            moments = metric(name).evaluate_moments
            if moments is None:
                pairs = zip(self.dynamics, bases, strict=True)
                per_task = [metric_values(d, name, combine(b, c)) for d, b in pairs]
            else:
                per_task = [moments(s, b, c) for s, b in zip(states[name], bases, strict=True)]
            values[name] = self.weights @ np.array(per_task)
        return self.combine(values)

    def reference(self, label: str) -> float:
        """The objective without balancing (``"WB"``) or with exact balancing (``"EB"``)."""
        if label == "WB":
            return float(self.combine(self._wb)[0])  # type: ignore[attr-defined]
        if label == "EB":
            moments = [(d.gravity * np.cos(d.base.theta3))[:, None] for d in self.dynamics]
            return float(self(moments)[0])
        raise ParameterError(f"reference must be 'WB' or 'EB', got {label!r}")

    def of_device(self, moment: MomentFn) -> float:
        """The objective of one device, ``moment(i, dyn) -> (N_i,)`` its elastic moment on task i."""
        return float(self([moment(i, d)[:, None] for i, d in enumerate(self.dynamics)])[0])
