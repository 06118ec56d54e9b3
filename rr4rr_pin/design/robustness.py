r"""Robustness of a spring over a payload distribution: percentiles, and the probability it beats EB.

The inverse dynamics is linear in the inertial parameters, and the payload
enters only as the mass of L6 (``m6 = m_ee + m_p``, its COM and inertia fixed),
so the WB torques of a task are affine in the payload:

.. math::

    \tau^{WB}(m_p) = \tau^{WB}(0) + m_p\,\big(\tau^{WB}(1) - \tau^{WB}(0)\big)

and so is the gravity moment EB compensates. Two Pinocchio runs per task give
the dynamics at every payload (``tests/test_design_pareto.py`` checks the
interpolation against a direct run). A spring does not change with the
payload: its moment is the same at every sample; EB regulates itself to the
payload carried.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from ..balancing.base import Balancing
from ..errors import ParameterError
from ..robot.model import Robot
from ..workers import ExecutorLike, dispatch
from .mix import TaskDynamics, TaskMix, TaskSpec, as_mix
from .objectives import MixEvaluator, Objective, objective

#: Percentiles reported [%].
PERCENTILES = (5.0, 50.0, 95.0)


@dataclass(frozen=True)
class Robustness:
    """A spring's objective over payload samples, beside EB's.

    Attributes:
        payloads: the payload samples [kg], (S,).
        spring: the spring's objective at each sample, (S,).
        eb: exact balancing's at each sample, (S,).
        percentiles: ``{"spring": {5: .., 50: .., 95: ..}, "EB": {...}}``.
        p_beats_eb: fraction of the samples where the spring is better than EB [-].
    """

    payloads: np.ndarray
    spring: np.ndarray
    eb: np.ndarray
    percentiles: dict[str, dict[float, float]]
    p_beats_eb: float


def payload_samples(low: float, high: float, n: int = 200, seed: int = 0) -> np.ndarray:
    """``n`` payloads [kg] uniform between ``low`` and ``high`` (a fixed seed: the same samples every run)."""
    if not (0.0 <= low <= high):
        raise ParameterError(f"payload range must satisfy 0 <= low <= high kg, got {(low, high)!r}")
    return np.random.default_rng(seed).uniform(low, high, n)


def _affine(robot: Robot, spec: TaskSpec, dt: float) -> tuple[TaskDynamics, TaskDynamics]:
    if spec.payload is not None and not isinstance(spec.payload, (int, float)):
        raise ParameterError(
            f"task {spec.label}: robustness over a payload distribution needs one payload per task"
        )
    light, heavy = (TaskMix((replace(spec, payload=m),), dt).dynamics(robot)[0] for m in (0.0, 1.0))
    return light, heavy


def _at(light: TaskDynamics, heavy: TaskDynamics, m: float) -> TaskDynamics:
    params = light.params.with_payload(m)
    base = replace(light.base, params=params, tau=light.base.tau + m * (heavy.base.tau - light.base.tau))
    gravity = light.gravity + m * (heavy.gravity - light.gravity)
    return replace(light, spec=replace(light.spec, payload=m), base=base, gravity=gravity, params=params)


#: Payload samples per call of a robustness run on an executor.
CHUNK = 25


def _chunk(
    pairs: list[tuple[TaskDynamics, TaskDynamics]], spring: Balancing, goal: Objective, masses: np.ndarray
) -> tuple[list[float], list[float]]:
    """The spring's and EB's objective at each payload of ``masses`` [kg] (one call of the dispatch)."""
    values, eb = [], []
    for m in masses:
        dyn = tuple(_at(a, b, float(m)) for a, b in pairs)
        ev = MixEvaluator(dyn, goal)
        values.append(ev.of_device(lambda i, d: spring.torque(d.params, d.base.theta3)))
        eb.append(ev.reference("EB"))
    return values, eb


def robustness(
    spring: Balancing,
    tasks: TaskMix | TaskSpec | Sequence[TaskSpec],
    payloads: Sequence[float] | np.ndarray,
    goal: str | Objective = "ice",
    robot: Robot | None = None,
    executor: ExecutorLike = "serial",
) -> Robustness:
    """The objective of ``spring`` and of EB on the mix, every task carrying each payload sample.

    Args:
        spring: the device (e.g. ``design.device``).
        tasks: the mix (tasks of one payload each; the samples replace it).
        payloads: payload samples [kg], e.g. :func:`payload_samples`.
        goal: the objective.
        robot: the robot (default: the paper's).
        executor: where the samples run, :data:`CHUNK` per call (:func:`~rr4rr_pin.workers.dispatch`:
            ``"serial"``, ``"process"`` or any executor, a ``dask.distributed`` client's included):
            each sample is computed alone, so the result is the same on every executor.
    """
    mix = as_mix(tasks)
    robot = robot if robot is not None else Robot()
    pairs = [_affine(robot, t, mix.dt) for t in mix.tasks]
    goal_ = objective(goal)
    masses = np.asarray(payloads, dtype=float)
    calls = [(pairs, spring, goal_, masses[i : i + CHUNK]) for i in range(0, len(masses), CHUNK)]
    parts = dispatch(_chunk, calls, executor, unit="payload chunk")
    s = np.array([v for values, _ in parts for v in values])
    e = np.array([v for _, eb in parts for v in eb])
    pct = {
        "spring": {p: float(np.percentile(s, p)) for p in PERCENTILES},
        "EB": {p: float(np.percentile(e, p)) for p in PERCENTILES},
    }
    return Robustness(np.asarray(payloads, dtype=float), s, e, pct, float(np.mean(s < e)))
