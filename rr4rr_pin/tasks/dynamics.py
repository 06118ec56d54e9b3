r"""The robot dynamics of a task once, for every balancing device after (Sections 8, 9).

A balancing device changes only the crank torque, through an elastic moment
that depends on :math:`\theta_3` alone:

.. math::

    \tau_3^{X}(t) = \tau_3^{WB}(t) + \tau_{3el}^{X}(\theta_3(t))

:class:`BaseDynamics` holds the WB dynamics of one sampled task and evaluates
any registered device (:data:`rr4rr_pin.balancing.DEVICES`) at any number of
natural periods, for any registered metric (:data:`rr4rr_pin.tasks.METRICS`).
The elastic moment of each device is ``moment_basis(theta3) @
moment_coefficients`` (exactly its ``torque``), so K natural periods cost one
(N, m) x (m, K) product. A tuning that does not exist (e.g. LS needing
``l_und < 0``) gives NaN with its reason. The design maps
(:mod:`rr4rr_pin.maps`) and the spring designer (:mod:`rr4rr_pin.design`)
both read it; :func:`task_dynamics` computes it for a
:class:`~rr4rr_pin.tasks.spec.TaskSpec` through Pinocchio, stretch by stretch
of constant payload (:class:`TaskDynamics`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import numpy as np

from ..balancing.base import Balancing, gravity_moment
from ..balancing.registry import entry
from ..errors import ParameterError
from ..robot.model import Robot
from ..robot.params import RobotParams
from .metrics import metric
from .spec import TaskSpec

#: Devices (``None`` where infeasible), reasons ('' where feasible) and coefficients (m, K) of a grid
#: (``None`` where no tuning exists).
Tunings = tuple[tuple[Balancing | None, ...], tuple[str, ...], np.ndarray | None]


@dataclass(frozen=True)
class DeviceColumns:
    """The elastic moments of one device at K natural periods.

    Attributes:
        moment: elastic moment along the task [N m], (N, K); NaN columns where infeasible.
        feasible: whether each tuning exists, (K,).
        reasons: why a tuning does not exist ('' where it does), (K,).
        devices: the device objects (``None`` where infeasible), (K,).
    """

    moment: np.ndarray
    feasible: np.ndarray
    reasons: list[str]
    devices: list[Balancing | None]


@dataclass(frozen=True)
class BaseDynamics:
    """The robot dynamics along one task without balancing, reused for every device.

    Attributes:
        params: robot parameters.
        t: sample times [s], (N,).
        tau: WB actuator torques [N m], (N, 4).
        theta_d: joint velocities [rad/s], (N, 4).
        theta3: crank angle [rad], (N,).
        options: per-device factory options, e.g. ``{"LS": {"attachment": ...}}``.
    """

    params: RobotParams
    t: np.ndarray
    tau: np.ndarray
    theta_d: np.ndarray
    theta3: np.ndarray
    options: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    _bases: dict[str, np.ndarray] = field(default_factory=dict, init=False, repr=False, compare=False)
    _prepared: dict[str, Any] = field(default_factory=dict, init=False, repr=False, compare=False)
    _grids: dict[str, tuple[tuple[float | None, ...], Tunings]] = field(
        default_factory=dict, init=False, repr=False, compare=False
    )
    _feasible: dict[str, tuple[tuple[Balancing | None, ...], np.ndarray]] = field(
        default_factory=dict, init=False, repr=False, compare=False
    )

    def devices(
        self, label: str, T_n: Sequence[float] | np.ndarray
    ) -> tuple[list[Balancing | None], list[str]]:
        """The device ``label`` tuned to each ``T_n`` [s] (one for an untuned device), and the failures."""
        devices, reasons, _ = self._tunings(label, T_n)
        return list(devices), list(reasons)

    def _tunings(self, label: str, T_n: Sequence[float] | np.ndarray) -> Tunings:
        """Devices, reasons and coefficients (m, K) of ``label`` on a grid, memoized per process.

        A single period (a root search's) is not memoized: one on the last grid of ``label`` asked of
        this task is that grid's tuning (the same device and coefficients: each period is tuned
        alone), another one is tuned afresh. The memo then holds the grids of a map, not the one-off
        periods of its root searches (thousands of objects: a full garbage collection of the process).
        """
        e = entry(label)
        options = dict(self.options.get(label, {}))
        grid = tuple(np.atleast_1d(np.asarray(T_n, dtype=float)).tolist()) if e.tuned else (None,)
        if e.tuned and len(grid) == 1:
            known = self._grids.get(label)
            try:
                j = -1 if known is None else known[0].index(grid[0])
            except ValueError:
                j = -1
            if known is None or j < 0:
                return _tune_grid(label, self.params, grid, options)
            devices, reasons, coefficients = known[1]
            if devices[j] is None or coefficients is None:  # as _tune_grid: no coefficients without a device
                return (None,), (reasons[j],), None
            return (devices[j],), (reasons[j],), coefficients[:, j : j + 1]
        key = (label, self.params, tuple(sorted(options.items())))
        try:
            hash(key)
        except TypeError:  # options that cannot be hashed: tune afresh
            found = _tune_grid(label, self.params, grid, options)
        else:
            found = _tuned_grid(key, grid)
        if e.tuned:
            self._grids[label] = (grid, found)
        return found

    def moments(
        self, label: str, T_n: Sequence[float] | np.ndarray
    ) -> tuple[np.ndarray | None, np.ndarray, list[str], list[Balancing | None]]:
        """The elastic moments of device ``label`` at each ``T_n`` [s] as a basis product.

        Returns:
            ``basis`` (N, m) (``None`` when no tuning exists), ``coefficients``
            (m, K) (NaN columns where infeasible), the reasons ('' where
            feasible) and the devices (``None`` where infeasible).
        """
        basis, coefficients, reasons, devices = self._moments(label, T_n)
        return basis, coefficients, list(reasons), list(devices)

    def _moments(
        self, label: str, T_n: Sequence[float] | np.ndarray
    ) -> tuple[np.ndarray | None, np.ndarray, tuple[str, ...], tuple[Balancing | None, ...]]:
        """:meth:`moments` with the memo's own tuples (no copies: a map asks for them per cell)."""
        devices, reasons, coefficients = self._tunings(label, T_n)
        if coefficients is None:
            return None, np.full((0, len(devices)), np.nan), reasons, devices
        if label not in self._bases:  # every tuning of a device shares its basis (its options fix it)
            first = next(d for d in devices if d is not None)
            self._bases[label] = first.moment_basis(self.params, self.theta3)
        return self._bases[label], coefficients, reasons, devices

    def _ok(self, label: str, devices: tuple[Balancing | None, ...]) -> np.ndarray:
        """Which ``devices`` exist, (K,) bool; kept for the last grid of ``label`` (the memo's tuple)."""
        known = self._feasible.get(label)
        if known is not None and known[0] is devices:
            return known[1]
        ok = np.array([d is not None for d in devices])
        ok.setflags(write=False)
        self._feasible[label] = (devices, ok)
        return ok

    def columns(self, label: str, T_n: Sequence[float] | np.ndarray) -> DeviceColumns:
        """Elastic moments of device ``label`` at each ``T_n`` [s]; one column for an untuned device."""
        basis, coefficients, reasons, devices = self.moments(label, T_n)
        n, k = len(self.t), len(devices)
        moment = np.full((n, k), np.nan)
        if basis is not None:
            moment[:] = 0.0
            for j in range(basis.shape[1]):  # an explicit sum, not BLAS: the same bits on any thread count
                moment += basis[:, j : j + 1] * coefficients[j]
        return DeviceColumns(moment, np.array([d is not None for d in devices]), reasons, devices)

    def indexes(
        self, label: str, T_n: Sequence[float] | np.ndarray, metrics: Sequence[str] = ("ICE", "tau3_max")
    ) -> dict[str, np.ndarray]:
        """``{metric: (K,)}`` of a device for each natural period (NaN where the tuning does not exist).

        Metrics with an ``evaluate_moments`` kernel (ICE, tau3,max) never
        write out the (N, K) crank torques; others get them written out.
        """
        basis, coefficients, _, devices = self._moments(label, T_n)
        ok = self._ok(label, devices)
        every = bool(ok.all())
        out = {}
        tau3 = None
        for name in metrics:
            m = metric(name)
            values = np.full(len(ok), np.nan)
            if basis is not None:
                if m.evaluate_moments is not None and m.prepare is not None:
                    if name not in self._prepared:  # once per task: Brent's many calls reuse it
                        self._prepared[name] = m.prepare(self.t, self.tau, self.theta_d)
                    chosen = coefficients if every else coefficients[:, ok]
                    values[ok] = m.evaluate_moments(self._prepared[name], basis, chosen)
                else:
                    if tau3 is None:
                        tau3 = self.tau[:, 2:3] + self.columns(label, T_n).moment[:, ok]
                    values[ok] = m.evaluate(self.t, self.tau, self.theta_d, tau3)
            out[name] = values
        return out

    def index_of_period(self, label: str, name: str) -> Callable[[float], float]:
        """``T_n -> self.indexes(label, [T_n], [name])[name][0]``, the same float, for many single periods.

        A root search's function (:func:`rr4rr_pin.maps.cell.thresholds`): a tuned device with a
        :attr:`~rr4rr_pin.balancing.registry.DeviceEntry.tuner` gets its coefficients in closed form,
        without making and checking a device for each period, and the metric's kernel reads the
        task's basis and state directly; a period the tuner leaves (``None``), a device or a metric
        without the parts, takes :meth:`indexes` itself.

        Args:
            label: a device's label.
            name: a metric's name.
        """
        e, m = entry(label), metric(name)

        def reference(T_n: float) -> float:
            return float(self.indexes(label, [T_n], [name])[name][0])

        if not e.tuned or e.tuner is None or m.evaluate_moments is None or m.prepare is None:
            return reference
        tune = e.tuner(self.params, **dict(self.options.get(label, {})))
        evaluate, prepare = m.evaluate_moments, m.prepare

        def value(T_n: float) -> float:
            coefficients = tune(T_n)
            basis = self._bases.get(label)
            if coefficients is None or basis is None:
                return reference(T_n)  # the basis is made with the first device
            if name not in self._prepared:
                self._prepared[name] = prepare(self.t, self.tau, self.theta_d)
            return float(evaluate(self._prepared[name], basis, coefficients)[0])

        return value


def _tune(
    label: str, params: RobotParams, T_n: float | None, options: Mapping[str, Any]
) -> tuple[Balancing | None, str]:
    """The device ``label`` tuned to ``T_n`` [s] and checked to fit, or ``None`` and why not."""
    try:
        device = entry(label).make(params, T_n, **options)
        device.check_fits(params)
    except ParameterError as err:
        return None, str(err)
    return device, ""


def _tune_grid(
    label: str, params: RobotParams, grid: tuple[float | None, ...], options: Mapping[str, Any]
) -> tuple[tuple[Balancing | None, ...], tuple[str, ...], np.ndarray | None]:
    """:func:`_tune` on a grid, with the coefficients (m, K) (NaN where infeasible; ``None`` if none is)."""
    tuned = [_tune(label, params, tn, options) for tn in grid]
    devices = tuple(d for d, _ in tuned)
    found = [d for d in devices if d is not None]
    coefficients = None
    if found:
        m = len(found[0].moment_coefficients(params))
        coefficients = np.column_stack(
            [np.full(m, np.nan) if d is None else d.moment_coefficients(params) for d in devices]
        )
        coefficients.setflags(write=False)  # shared by every caller of the memo
    return devices, tuple(r for _, r in tuned), coefficients


@lru_cache(maxsize=1 << 12)
def _tuned_grid(
    key: tuple[Any, ...], grid: tuple[float | None, ...]
) -> tuple[tuple[Balancing | None, ...], tuple[str, ...], np.ndarray | None]:
    """:func:`_tune_grid` memoized per process: every T_vert of a map reuses the tunings (frozen devices)."""
    label, params, options = key
    return _tune_grid(label, params, grid, dict(options))


@dataclass(frozen=True)
class TaskDynamics:
    """The dynamics of one task without balancing, and what a spring needs of it.

    Attributes:
        spec: the task.
        base: the WB dynamics (torques computed with the payload of each sample).
        gravity: the gravity moment ``m_eq g l3`` at each sample's payload [N m], (N,): EB's moment
            is ``gravity * cos(theta3)``.
        params: the robot with the task's largest payload (what a spring must lift).
    """

    spec: TaskSpec
    base: BaseDynamics
    gravity: np.ndarray
    params: RobotParams

    @property
    def weight(self) -> float:
        """The task's weight in the mix [-]."""
        return self.spec.weight


def task_dynamics(robot: Robot, spec: TaskSpec, dt: float = 1e-3) -> TaskDynamics:
    """The WB dynamics of one task through Pinocchio, stretch by stretch of constant payload."""
    tr = spec.sample(robot.params, dt)
    tau = np.empty_like(tr.theta)
    gravity = np.empty(len(tr.t))
    for mass in np.unique(tr.payload):
        rows = tr.payload == mass
        carrying = robot.with_payload(float(mass))
        tau[rows] = carrying.inverse_dynamics(tr.theta[rows], tr.theta_d[rows], tr.theta_dd[rows])
        gravity[rows] = gravity_moment(carrying.params)
    heaviest = robot.params.with_payload(float(tr.payload.max()))
    base = BaseDynamics(heaviest, tr.t, tau, tr.theta_d, tr.theta[:, 2])
    return TaskDynamics(spec, base, gravity, heaviest)


def shares(dynamics: Sequence[TaskDynamics]) -> np.ndarray:
    """The tasks' weights normalized to a sum of 1 [-], (T,): :attr:`rr4rr_pin.tasks.mix.TaskMix.shares`."""
    w = np.array([d.weight for d in dynamics], dtype=float)
    return w / w.sum()
