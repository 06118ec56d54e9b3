r"""The springs of any closed chain, designed for a mix of motions: :func:`optimize_element`.

A design frees some parameters of one or several force elements of a chain
(:class:`~rr4rr_pin.chain.PointToPointSpring`: ``stiffness``, ``free_length``,
``offset_a``, ``offset_b``; :class:`~rr4rr_pin.chain.JointSpring`:
``stiffness``, ``rest``), each within a box, and minimizes an objective of the
actuator torques over the motions (:data:`OBJECTIVES`: ICE of Eq. 48 summed
over the actuators, or the largest peak torque; a mix's value is the mean
weighted by the motions' shares).

The structure of :mod:`~rr4rr_pin.design.element_terms`: for fixed attachment
points the torques are affine in the coefficients ``c = (k, k p_0)`` of every
element (``p_0`` its free length or rest angle), and the boxes of ``k`` and
``p_0`` are linear constraints on ``c`` (``k_lo <= k <= k_hi``,
``p_lo k <= k p_0 <= p_hi k``). ICE is convex in the torque at every sample
(:math:`\sigma\tau^2` is :math:`\max(\tau, 0)^2` or :math:`\min(\tau, 0)^2`
for the sign of the velocity), so convex in ``c``; the peak torque is convex
and piecewise linear. So the design is solved in two levels:

1. **inner, exact**: for an attachment, the coefficients minimizing the
   objective under the linear constraints, a convex problem: ICE by a
   projected Newton method (its exact gradient,
   :func:`~rr4rr_pin.tasks.indexes.ice_gradient`, the Hessian of its
   piecewise quadratic, each step an exact active-set QP of
   :mod:`~rr4rr_pin.design.qp`) until the convexity bound certifies the
   minimum; the peak by a linear program (HiGHS) on a growing subset of the
   samples, exactly;
2. **outer**: the free attachment coordinates by a multistart (the given
   element, the box centre, a Halton sequence) refined by a bounded local
   search (:func:`~rr4rr_pin.design.search.local_search`) on the inner
   minimum.

The certificate: a grid over the attachment box (or, without attachment
variables, over the ``(k, p_0)`` box of one element) whose best point is
reported; a grid point better than the optimum restarts the local search
from it, so the reported gap ``(best on grid - optimum)/optimum >= 0``
certifies that no point of the grid is better.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from ..chain.closed_chain import ClosedChain
from ..chain.forces import MAX_LENGTH, MAX_REST, MAX_STIFFNESS, ForceElement, JointSpring, PointToPointSpring
from ..chain.motion import ChainMotion
from ..checks import expects, pair, real
from ..errors import ParameterError
from ..tasks.indexes import ice_gradient
from ..tasks.kernels import crank_columns
from .element_terms import (
    MotionTerms,
    joint_basis,
    joint_coordinates,
    motion_terms,
    spring_anchor,
    spring_basis,
)
from .qp import active_set_qp
from .search import combine, local_search, one_blas_thread, trapezoid_weights

#: The objectives of a chain's design: ``name -> (unit, title)``.
OBJECTIVES = {
    "ice": ("N^2 m^2 s", "ICE of Eq. 48 summed over the actuators, mean over the motions"),
    "tau_max": ("N m", "the largest peak |tau| of the actuators, mean over the motions"),
}
#: Halton starts of the outer search (besides the given element and the box centre).
STARTS = 8
#: Starts refined by the local search.
REFINED = 2
#: Most points of the certificate grid over the attachment box.
GRID_POINTS = 256
#: Grid of the certificate over (k, p_0) for a design without attachment variables.
LINEAR_GRID = (41, 81)
#: Newton steps of the inner solve of ICE at most, and halvings of a step's line search: a step that
#: 1/256 of Newton's does not lower ICE ends the solve (the discrete rule's kinks, where a sample's power
#: changes sign, leave a bound gap of 1e-8 to 1e-6 there).
NEWTON_STEPS = 50
LINE_SEARCH = 8
#: Relative gap between the inner value and its convexity bound that ends the inner solve [-].
GAP_TOL = 1e-10
#: A certificate's grid point is left unsolved when its bound exceeds the optimum by this much [-]: the
#: bound is a tangent plane of the discrete ICE, convex up to the kinks where a sample's power changes
#: sign (the gaps they leave are 1e-8 to 1e-6 of the value, measured), so points that close are solved.
PRUNE_MARGIN = 1e-5
#: The outer local search's tolerance on the attachment variables, relative to their box [-].
OUTER_XTOL = 1e-7
#: Its tolerance on the inner minimum, relative to the best start's [-]: above the inner solve's noise.
OUTER_FTOL = 1e-10
#: Nelder-Mead steps of its polish per attachment variable at most (after L-BFGS-B).
OUTER_POLISH = 60
#: L-BFGS-B steps of the outer search on the envelope gradient at most, and the step of the basis's
#: central differences in the attachment, relative to its box [-].
OUTER_ITERATIONS = 200
OUTER_STEP = 1e-6
#: Samples per actuator and motion the peak-torque program starts from, and adds per round.
LP_SEED = 32
#: Rounds of the peak-torque program at most, and its relative tolerance on a sample's excess [-].
LP_ROUNDS = 60
LP_TOL = 1e-9
#: HiGHS's primal and dual feasibility tolerances in the peak-torque program (scaled variables).
LP_FEASIBILITY = 1e-10
#: The local search's value at an infeasible attachment, in multiples of the best start's [-].
INFEASIBLE = 1e6
#: Relative slack under which a bound is reported active [-].
ACTIVE_TOL = 1e-6
#: What a point-to-point spring may do over the motions (``free["force"]``): pull or push (``any``),
#: only pull (``tension``: a tension spring never slack, ``l0 <= min d``), only push (``compression``,
#: ``l0 >= max d``): for a given attachment, linear constraints on ``(k, k l0)``.
FORCES = ("any", "tension", "compression")
#: The free parameters of each designable element: (linear pair, attachment parameters).
PARAMETERS: dict[type, tuple[tuple[str, str], tuple[str, ...]]] = {
    PointToPointSpring: (("stiffness", "free_length"), ("offset_a", "offset_b")),
    JointSpring: (("stiffness", "rest"), ()),
}
#: Units of the parameters.
UNITS: dict[type, dict[str, str]] = {
    PointToPointSpring: {"stiffness": "N/m", "free_length": "m", "offset_a": "m", "offset_b": "m"},
    JointSpring: {"stiffness": "N m/rad", "rest": "rad"},
}


def _kind(element: Any) -> type:
    for cls in PARAMETERS:
        if type(element) is cls:
            return cls
    names = [c.__name__ for c in PARAMETERS]
    raise ParameterError(f"element must be one of {names} to be designed, got {type(element).__name__}")


@dataclass(frozen=True, eq=False)
class Slot:
    """One element of a design: its free parameters, how its basis is computed, its constraints.

    Attributes:
        element: the element as given (its values fix what is not free).
        free: ``{parameter: (low, high)}`` (offsets: ``((x, y, z) low, (x, y, z) high)``).
        label: ``"element 0"`` ... in messages and tables.
    """

    element: ForceElement
    free: Mapping[str, Any]
    label: str
    joints: tuple[int, ...] = field(default=())
    anchors: tuple[Any, ...] = field(default=())
    coordinates: tuple[int, int] = (0, 0)
    attachment: tuple[tuple[str, int], ...] = field(default=())  # (offset name, axis) of each variable
    low: np.ndarray = field(default_factory=lambda: np.zeros(0))
    high: np.ndarray = field(default_factory=lambda: np.zeros(0))
    pinned: tuple[tuple[str, int, float], ...] = field(default=())  # axes of a box with low == high
    force: str = "any"

    @property
    def kind(self) -> type:
        """The element's class."""
        return type(self.element)

    def linear_box(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """``((k_lo, k_hi), (p_lo, p_hi))``: a parameter that is not free is fixed at the element's value."""
        k_name, p_name = PARAMETERS[self.kind][0]
        k = self.free.get(k_name, (getattr(self.element, k_name),) * 2)
        p = self.free.get(p_name, (getattr(self.element, p_name),) * 2)
        return (float(k[0]), float(k[1])), (float(p[0]), float(p[1]))

    def offsets(self, z: np.ndarray, own: bool = False) -> dict[str, np.ndarray]:
        """The attachment offsets [m] of variables ``z`` (this slot's part of the outer vector).

        ``own``: the element's own offsets where they are not variables (else the pinned ones).
        """
        out = {}
        for name in PARAMETERS[self.kind][1]:
            out[name] = np.array(getattr(self.element, name), dtype=float)
        for name, axis, value in () if own else self.pinned:
            out[name][axis] = value
        for value, (name, axis) in zip(z, self.attachment, strict=True):
            out[name][axis] = value
        return out

    def along(self, terms: MotionTerms, z: np.ndarray, own: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """The element's basis (N, na, 2) and length [m] (a joint spring: its angle [rad], (N,)) on a motion.

        At attachment variables ``z``; ``own``: see :meth:`offsets`.
        """
        if self.kind is JointSpring:
            return joint_basis(terms, *self.coordinates)
        off = self.offsets(z, own)
        (ja, ra, pa), (jb, rb, pb) = self.anchors
        return spring_basis(terms, ja, ra @ off["offset_a"] + pa, jb, rb @ off["offset_b"] + pb)

    def basis(self, terms: MotionTerms, z: np.ndarray, own: bool = False) -> np.ndarray:
        """The element's basis on a motion (N, na, 2) at attachment variables ``z`` (:meth:`along`)."""
        return self.along(terms, z, own)[0]

    def length(self, terms: MotionTerms, z: np.ndarray) -> np.ndarray:
        """The spring's length [m] (or the joint's angle [rad]) over a motion, (N,) (:meth:`along`)."""
        return self.along(terms, z)[1]

    def made(
        self, c: np.ndarray, z: np.ndarray, box: tuple[tuple[float, float], tuple[float, float]] | None = None
    ) -> ForceElement:
        """The element of coefficients ``c = (k, k p_0)`` and attachment variables ``z`` (within ``box``)."""
        k_name, p_name = PARAMETERS[self.kind][0]
        (k_lo, k_hi), (p_lo, p_hi) = box if box is not None else self.linear_box()
        k = _snap(float(c[0]), k_lo, k_hi)
        p = _snap(float(c[1]) / k, p_lo, p_hi)
        values: dict[str, Any] = {k_name: k, p_name: p}
        for name, off in self.offsets(z).items():
            values[name] = tuple(float(x) for x in off)
        return replace(self.element, **values)  # type: ignore[type-var]


def _snap(value: float, low: float, high: float) -> float:
    """``value`` clipped to [low, high], and put on a bound it is within 1e-9 of the span of (no 4e-17)."""
    tol = 1e-9 * max(high - low, abs(low), abs(high), 1e-300)
    value = min(max(value, low), high)
    if value - low <= tol:
        return low + 0.0  # not -0.0
    if high - value <= tol:
        return high + 0.0
    return value


#: The range of each linear parameter's box: stiffness > 0, lengths >= 0, a rest angle of any sign.
RANGES = {"stiffness": (0.0, MAX_STIFFNESS), "free_length": (0.0, MAX_LENGTH), "rest": (-MAX_REST, MAX_REST)}


def _pair(value: Any, name: str, unit: str, valid: tuple[float, float]) -> tuple[float, float]:
    """A ``(low, high)`` box in ``valid`` with low <= high (equal: the parameter is fixed there)."""
    if isinstance(value, (list, tuple)) and len(value) == 2:
        try:
            if float(value[0]) == float(value[1]):
                v = real(value[0], f"{name}[0]", *valid, unit=unit)
                return float(v), float(v)
        except (TypeError, ValueError):
            pass
    low, high = pair(value, name, *valid, unit=unit)
    return float(low), float(high)


def slot(chain: ClosedChain, element: ForceElement, free: Mapping[str, Any], label: str) -> Slot:
    """Check an element and its free parameters against the chain; the :class:`Slot` of the design.

    Raises:
        ParameterError: an element that cannot be designed, a parameter it does not have, a box that
            is not ``(low, high)`` with low <= high (offsets: two 3-vectors), a stiffness box that is
            not > 0, a free length below 0, or names not in the chain.
    """
    kind = _kind(element)
    try:
        element.check(chain.model)
        if kind is JointSpring:
            element.bind(chain.model)  # a revolute joint (a joint spring's moment is about an axis)
    except ParameterError as err:
        raise ParameterError(f"{label}: {err}") from None
    linear, attachment = PARAMETERS[kind]
    known = (*linear, *attachment)
    if not isinstance(free, Mapping):
        raise ParameterError(f"free of {label} must map parameter names to (low, high), got {free!r}")
    unknown = sorted(set(free) - set(known) - ({"force"} if kind is PointToPointSpring else set()))
    if unknown:
        raise ParameterError(
            f"{label} ({kind.__name__}) has no parameter {unknown[0]!r}; free may name {list(known)}"
        )
    checked: dict[str, Any] = {}
    units = UNITS[kind]
    for name in linear:
        if name in free:
            checked[name] = _pair(free[name], f"{label} {name}", units[name], RANGES[name])
    if "stiffness" in checked and checked["stiffness"][0] <= 0:
        raise ParameterError(
            f"{label} stiffness: the lower bound must be > 0 {units['stiffness']}, "
            f"got {checked['stiffness'][0]!r}"
        )
    if "free_length" in checked and checked["free_length"][0] < 0:
        raise ParameterError(
            f"{label} free_length: the lower bound must be >= 0 m, got {checked['free_length'][0]!r}"
        )
    force = free.get("force", "any")
    if force not in FORCES:
        raise ParameterError(f"{label} force must be one of {list(FORCES)}, got {force!r}")
    variables: list[tuple[str, int]] = []
    pinned: list[tuple[str, int, float]] = []
    low: list[float] = []
    high: list[float] = []
    for name in attachment:
        if name not in free:
            continue
        box = free[name]
        try:
            lo, hi = (np.asarray(b, dtype=float) for b in box)
        except (TypeError, ValueError):
            raise ParameterError(
                f"{label} {name} must be ((x, y, z) low, (x, y, z) high) [m], got {box!r}"
            ) from None
        if lo.shape != (3,) or hi.shape != (3,) or not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
            raise ParameterError(f"{label} {name} must be two finite 3-vectors (low, high) [m], got {box!r}")
        if np.any(lo > hi):
            axis = int(np.flatnonzero(lo > hi)[0])
            raise ParameterError(
                f"{label} {name}: low {float(lo[axis])!r} > high {float(hi[axis])!r} m on axis {'xyz'[axis]}"
            )
        checked[name] = (tuple(lo.tolist()), tuple(hi.tolist()))
        for axis in range(3):
            if hi[axis] > lo[axis]:
                variables.append((name, axis))
                low.append(float(lo[axis]))
                high.append(float(hi[axis]))
            else:  # a box of zero width pins the coordinate
                pinned.append((name, axis, float(lo[axis])))
    if kind is JointSpring:
        anchors: tuple[Any, ...] = ()
        joints: tuple[int, ...] = ()
        coordinates = joint_coordinates(chain, element.joint)  # type: ignore[attr-defined]
    else:
        a = spring_anchor(chain, element.frame_a, f"{label} frame_a")  # type: ignore[attr-defined]
        b = spring_anchor(chain, element.frame_b, f"{label} frame_b")  # type: ignore[attr-defined]
        anchors, joints, coordinates = (a, b), (a[0], b[0]), (0, 0)
        if a[0] == b[0]:
            body = "the ground" if a[0] == 0 else f"the body of joint {chain.model.names[a[0]]!r}"
            raise ParameterError(f"{label}: both ends ride on {body}: the spring does no work")
    return Slot(
        element,
        checked,
        label,
        joints,
        anchors,
        coordinates,
        tuple(variables),
        np.array(low),
        np.array(high),
        tuple(pinned),
        force,
    )


@dataclass(frozen=True, eq=False)
class ElementDesign:
    """The optimal elements of a chain for a mix of motions (:func:`optimize_element`).

    Attributes:
        elements: the optimal elements, one per designed element, of the classes given.
        objective: its name (:data:`OBJECTIVES`).
        unit: the objective's unit.
        value: the objective at the optimum.
        references: ``{"without": the objective without the designed elements, "given": with them as
            given}`` on the same motions and actuators.
        parameters: ``{"element i.parameter": value}`` [units of :meth:`units`].
        metrics: per actuator at the optimum (na,) each: ``ICE`` and ``tau_max`` (the means over the
            motions, weighted by their shares: what the objective reads) and ``tau_peak`` (the largest
            peak over the motions: what a drive must deliver).
        active: the bounds active at the optimum (a force constraint's, too).
        certificate: ``{"method", "bound", "bound_gap", "grid_best", "grid_gap", "grid_points",
            "starts", "start_values"}``: ``bound`` is a lower bound of the inner minimum at the optimal
            attachment (the objective's tangent plane over the boxes; the linear program's optimum
            for the peak), ``grid_best`` the best point of the grid.
        evaluations: objective evaluations (one per candidate on every motion).
        seconds: wall time of the design [s].
        actuated: the chain's actuated joint names (the order of the per-actuator metrics).
        actuator_units: ``"N m"`` (revolute) or ``"N"`` (prismatic) of each actuator.
        parameter_units: the unit of each entry of ``parameters``.
        notes: what the numbers alone do not say (an optimum worse than no element).
    """

    elements: tuple[ForceElement, ...]
    objective: str
    unit: str
    value: float
    references: dict[str, float]
    parameters: dict[str, Any]
    metrics: dict[str, list[float]]
    active: tuple[str, ...]
    certificate: dict[str, Any]
    evaluations: int
    seconds: float
    actuated: tuple[str, ...]
    actuator_units: tuple[str, ...] = ()
    parameter_units: dict[str, str] = field(default_factory=dict)
    notes: tuple[str, ...] = ()

    @property
    def element(self) -> ForceElement:
        """The optimal element of a one-element design."""
        if len(self.elements) != 1:
            raise ParameterError(f"this design has {len(self.elements)} elements: read .elements")
        return self.elements[0]

    @property
    def vs_without_pct(self) -> float:
        """The objective's change against no designed element [%]."""
        return 100.0 * (self.value / self.references["without"] - 1.0)

    def to_dict(self) -> dict[str, Any]:
        """Plain types for JSON, with a ``units`` table."""
        return {
            "objective": self.objective,
            "value": self.value,
            "vs_without_pct": self.vs_without_pct,
            "references": dict(self.references),
            "elements": [describe(e) for e in self.elements],
            "parameters": dict(self.parameters),
            "metrics": {k: list(v) for k, v in self.metrics.items()},
            "actuated": list(self.actuated),
            "active": list(self.active),
            "certificate": dict(self.certificate),
            "notes": list(self.notes),
            "evaluations": self.evaluations,
            "seconds": self.seconds,
            "units": self.units(),
        }

    def units(self) -> dict[str, str]:
        """The unit of every number of :meth:`to_dict`, by key (as ``rr4rr_pin.units.units_of`` reads it)."""
        return {
            "value": self.unit,
            "vs_without_pct": "%",
            "references": self.unit,
            "ICE": units_of_actuators(self.actuator_units, "ICE"),
            "tau_max": units_of_actuators(self.actuator_units, "tau_max"),
            "tau_peak": units_of_actuators(self.actuator_units, "tau_max"),
            "bound": self.unit,
            "bound_gap": "-",
            "grid_best": self.unit,
            "grid_gap": "-",
            "grid_points": "-",
            "starts": "-",
            "start_values": self.unit,
            "evaluations": "-",
            "seconds": "s",
            **self.parameter_units,
        }


def units_of_actuators(units: Sequence[str], index: str) -> str:
    """The unit of an index over actuators of ``units`` (``"N m"`` or ``"N"`` each): ICE or a peak."""
    kinds = sorted(set(units)) or ["N m"]
    of = {"ICE": {"N m": "N^2 m^2 s", "N": "N^2 s"}, "tau_max": {"N m": "N m", "N": "N"}}[index]
    if len(kinds) == 1:
        return of[kinds[0]]
    return f"{of['N m']} (revolute actuators), {of['N']} (prismatic actuators)"


def actuator_units(chain: ClosedChain) -> tuple[str, ...]:
    """``"N m"`` for a revolute actuated joint, ``"N"`` for a prismatic one, in the chain's order."""
    out = []
    for name in chain.description.actuated:
        j = chain.model.getJointId(name)
        out.append(
            "N"
            if "Prismatic" in chain.model.joints[j].shortname()
            or "JointModelP" in chain.model.joints[j].shortname()
            else "N m"
        )
    return tuple(out)


def describe(element: ForceElement) -> dict[str, str]:
    """What an element is, without its designed numbers: its class and where it acts."""
    if isinstance(element, PointToPointSpring):
        return {"class": "PointToPointSpring", "frame_a": element.frame_a, "frame_b": element.frame_b}
    return {"class": type(element).__name__, "joint": str(getattr(element, "joint", ""))}


Box = tuple[tuple[float, float], tuple[float, float]]


@dataclass(frozen=True, eq=False)
class Inner:
    """The inner problem at one attachment: its bases, its boxes of (k, p_0), its constraints ``A y <= b``.

    ``y = c / scale`` are the scaled coefficients; ``boxes`` are the slots' boxes with the force
    constraints of the attachment (``l0 <= min d`` for a tension spring) folded into ``p_0``'s.
    """

    bases: list[np.ndarray]
    boxes: list[Box]
    A: np.ndarray
    b: np.ndarray

    @property
    def feasible(self) -> bool:
        """Whether every box is non-empty."""
        return all(p_lo <= p_hi for _, (p_lo, p_hi) in self.boxes)


class _Problem:
    """The motions, the slots and the objective: evaluations for K candidates, the inner solve."""

    def __init__(
        self, terms: Sequence[MotionTerms], slots: Sequence[Slot], goal: str, actuators: np.ndarray
    ) -> None:
        self.terms, self.slots, self.goal, self.actuators = list(terms), list(slots), goal, actuators
        w = np.array([t.motion.weight for t in terms], dtype=float)
        self.shares = w / w.sum()
        self.m = 2 * len(slots)
        self.evaluations = 0
        scale: list[float] = []
        for s in self.slots:
            (_, k_hi), (p_lo, p_hi) = s.linear_box()
            scale += [k_hi, k_hi * max(abs(p_lo), abs(p_hi), 1e-3)]
        self.scale = np.array(scale)
        self.splits = np.cumsum([0] + [len(s.attachment) for s in slots])
        self.low = np.concatenate([s.low for s in slots]) if slots else np.zeros(0)
        self.high = np.concatenate([s.high for s in slots]) if slots else np.zeros(0)

    def parts(self, z: np.ndarray) -> list[np.ndarray]:
        """Each slot's part of the attachment variables ``z``."""
        return [z[a:b] for a, b in zip(self.splits[:-1], self.splits[1:], strict=True)]

    def bases(self, z: np.ndarray) -> list[np.ndarray]:
        """The bases (N_i, na, m) of every motion at attachment variables ``z``."""
        return [
            np.concatenate([s.basis(t, p) for s, p in zip(self.slots, self.parts(z), strict=True)], axis=2)
            for t in self.terms
        ]

    def at(self, z: np.ndarray) -> Inner:
        """The inner problem at attachment ``z``: bases, boxes (with the force constraints), constraints."""
        boxes: list[Box] = []
        found = [
            [s.along(t, part) for t in self.terms] for s, part in zip(self.slots, self.parts(z), strict=True)
        ]
        for s, per_motion in zip(self.slots, found, strict=True):
            (k_lo, k_hi), (p_lo, p_hi) = s.linear_box()
            if s.force != "any":
                lengths = [d for _, d in per_motion]
                if s.force == "tension":
                    p_hi = min(p_hi, min(float(d.min()) for d in lengths))
                else:
                    p_lo = max(p_lo, max(float(d.max()) for d in lengths))
            boxes.append(((k_lo, k_hi), (p_lo, p_hi)))
        rows, rhs = [], []
        for i, ((k_lo, k_hi), (p_lo, p_hi)) in enumerate(boxes):
            for coef, bound in (
                ((-1.0, 0.0), -k_lo),
                ((1.0, 0.0), k_hi),
                ((p_lo, -1.0), 0.0),
                ((-p_hi, 1.0), 0.0),
            ):
                row = np.zeros(self.m)
                row[2 * i : 2 * i + 2] = coef
                rows.append(row * self.scale)
                rhs.append(bound)
        bases = [
            np.concatenate([slot_found[k][0] for slot_found in found], axis=2) for k in range(len(self.terms))
        ]
        return Inner(bases, boxes, np.array(rows).reshape(-1, self.m), np.array(rhs))

    def per_actuator(self, bases: Sequence[np.ndarray], c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """ICE and peak (motions, na, K) of candidates ``c`` (m, K) (every actuator)."""
        c = np.ascontiguousarray(np.reshape(c, (self.m, -1)), dtype=float)
        k = c.shape[1]
        self.evaluations += k
        na = self.terms[0].tau.shape[1]
        ice, peak = np.empty((len(self.terms), na, k)), np.empty((len(self.terms), na, k))
        for i, (t, b) in enumerate(zip(self.terms, bases, strict=True)):
            for a in range(na):
                ice[i, a], peak[i, a] = crank_columns(
                    t.t, t.tau[:, a], t.theta_d[:, a], np.ascontiguousarray(b[:, a, :]), c
                )
        return ice, peak

    def values(self, bases: Sequence[np.ndarray], c: np.ndarray) -> np.ndarray:
        """The objective of candidates ``c`` (m, K), (K,)."""
        ice, peak = self.per_actuator(bases, c)
        a = self.actuators
        if self.goal == "ice":
            return np.asarray(self.shares @ ice[:, a, :].sum(axis=1))
        return np.asarray(self.shares @ peak[:, a, :].max(axis=1))

    def quadratic(
        self, bases: Sequence[np.ndarray], c: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """``(G, h)`` of the mean integral of the counted torques squared, ``c^T G c + 2 h^T c + const``.

        With coefficients ``c``, each sample is counted where the power ``tau theta_d`` of ``c``'s torques
        is >= 0 (the gate sigma of Eq. 48, held fixed): the quadratic that agrees with ICE near ``c``
        (trapezoids; the sign-change correction of the few steps where the power changes sign aside).
        """
        G, h = np.zeros((self.m, self.m)), np.zeros(self.m)
        for t, b, share in zip(self.terms, bases, self.shares, strict=True):
            w0 = trapezoid_weights(t.t) * share
            for a in self.actuators:
                ba, tau = b[:, a, :], t.tau[:, a]
                w = w0
                if c is not None:
                    torque = tau + ba @ c
                    w = np.where(torque * t.theta_d[:, a] >= 0.0, w0, 0.0)
                G += np.einsum(
                    "n,ni,nj->ij", w, ba, ba
                )  # einsum's own loops, no BLAS: the same bits anywhere
                h += np.einsum("n,ni,n->i", w, ba, tau)
        return G, h

    def inner(self, z: np.ndarray, target: float | None = None) -> tuple[float, np.ndarray, Inner]:
        """The minimum over the coefficients at attachment ``z``, the coefficients (m,) and the problem.

        ICE: a projected Newton method. From the minimum of the integral of tau^2 (a QP), each step
        minimizes the model with ICE's exact gradient (:func:`~rr4rr_pin.tasks.indexes.ice_gradient`)
        and the Hessian of its piecewise quadratic at the current gates, under the constraints, exactly
        (:func:`active_set_qp`), with a backtracking line search on ICE. It stops when the convexity
        bound (:meth:`bound`) is within :data:`GAP_TOL` of the value (the minimum, certified), when the
        bound shows the point cannot beat ``target`` (a certificate's grid), or when no step lowers
        ICE. The peak torque: a linear program. An attachment whose boxes are empty (a tension spring
        that would go slack whatever its free length) is infeasible: ``inf``.
        """
        inner = self.at(z)
        if not inner.feasible:
            return math.inf, np.full(self.m, np.nan), inner
        if self.goal == "tau_max":
            value, c = self._linear_program(inner)
            return value, c, inner
        sc, bases = self.scale, inner.bases

        def solve(G: np.ndarray, h: np.ndarray, start: np.ndarray) -> np.ndarray:
            Gs, hs = G * np.outer(sc, sc), h * sc
            norm = max(float(np.abs(Gs).max()), 1e-300)
            return active_set_qp(2.0 * Gs / norm, 2.0 * hs / norm, inner.A, inner.b, start)

        y = solve(*self.quadratic(bases), self._feasible(inner))
        f, g = self._value_and_gradient(bases, y)
        for _ in range(NEWTON_STEPS):
            low = self.bound(inner, y, (f, g))
            if f - low <= GAP_TOL * abs(f) or (
                target is not None and low >= target + PRUNE_MARGIN * abs(target)
            ):
                break
            G, _ = self.quadratic(bases, sc * y)  # the Hessian / 2 at the current gates
            Gs = G * np.outer(sc, sc)
            norm = max(float(np.abs(Gs).max()), 1e-300)
            # the model f + g.(y' - y) + (y' - y)^T Gs (y' - y): a QP in y'
            y_new = active_set_qp(2.0 * Gs / norm, (g - 2.0 * Gs @ y) / norm, inner.A, inner.b, y)
            step, accepted = y_new - y, False
            for _ in range(LINE_SEARCH):
                trial = y + step
                f_new, g_new = self._value_and_gradient(bases, trial)
                if f_new < f:
                    y, f, g, accepted = trial, f_new, g_new, True
                    break
                step = 0.5 * step
            if not accepted:
                break
        return float(self.values(bases, sc * y)[0]), sc * y, inner

    @property
    def smooth(self) -> bool:
        """Whether the inner minimum has an envelope gradient in the attachment (:meth:`outer_gradient`)."""
        return self.goal == "ice" and all(s.force == "any" for s in self.slots)

    def outer_gradient(self, z: np.ndarray, c: np.ndarray, bases: Sequence[np.ndarray]) -> np.ndarray | None:
        r"""The gradient of the inner minimum in the attachment variables, by the envelope theorem.

        At the inner optimum ``c*`` (its constraints not depending on ``z``: no force constraint),
        :math:`d/dz \min_c ICE(\tau_0 + B(z) c) = \partial ICE/\partial z` at ``c*``: ICE's exact
        derivative (:func:`~rr4rr_pin.tasks.indexes.ice_gradient`) along ``(dB/dz) c*``, with ``dB/dz``
        by central differences of the basis (smooth in ``z``; no solve). ``None`` where it does not
        apply (the peak, or a force constraint, whose rows move with ``z``). ``bases``: those at ``z``.
        """
        if not self.smooth or not len(z):
            return None
        steps = OUTER_STEP * np.maximum(self.high - self.low, 1e-3)
        slopes = []
        for i, h in enumerate(steps):
            e = np.zeros(len(z))
            e[i] = h
            up, down = self.bases(z + e), self.bases(z - e)
            slopes.append([(u - d) / (2.0 * h) for u, d in zip(up, down, strict=True)])
        grad = np.zeros(len(z))
        for k, (share, t, b) in enumerate(zip(self.shares, self.terms, bases, strict=True)):
            for a in self.actuators:
                dtau = np.column_stack([combine(slope[k][:, a, :], c)[:, 0] for slope in slopes])
                tau = t.tau[:, a] + combine(b[:, a, :], c)[:, 0]
                grad += share * ice_gradient(t.t, tau, t.theta_d[:, a], dtau)[1]
        return grad

    def bound(self, inner: Inner, y: np.ndarray, at: tuple[float, np.ndarray] | None = None) -> float:
        """A lower bound of the inner minimum from ``y``: ``f(y) + min over the boxes of grad f . (y' - y)``.

        ICE is convex in the coefficients, so it lies above its tangent plane; the minimum of a linear
        function over the boxes (each a quadrilateral in (k, k p_0)) is at one of their corners. The
        gradient: exact (:func:`~rr4rr_pin.tasks.indexes.ice_gradient`).
        """
        f, grad = self._value_and_gradient(inner.bases, y) if at is None else at
        low = f
        for i, ((k_lo, k_hi), (p_lo, p_hi)) in enumerate(inner.boxes):
            corners = np.array([[k, k * p] for k in (k_lo, k_hi) for p in (p_lo, p_hi)])
            scaled = corners / self.scale[2 * i : 2 * i + 2]
            low += float(np.min((scaled - y[2 * i : 2 * i + 2]) @ grad[2 * i : 2 * i + 2]))
        return low

    def _value_and_gradient(self, bases: Sequence[np.ndarray], y: np.ndarray) -> tuple[float, np.ndarray]:
        """ICE at scaled coefficients ``y`` and its exact gradient in ``y``.

        The gradient is :func:`~rr4rr_pin.tasks.indexes.ice_gradient`'s: the derivative of the same
        discrete rule.
        """
        c = self.scale * y
        total, grad = 0.0, np.zeros(self.m)
        for share, t, b in zip(self.shares, self.terms, bases, strict=True):
            for a in self.actuators:
                ba = b[:, a, :]
                value, g = ice_gradient(t.t, t.tau[:, a] + combine(ba, c)[:, 0], t.theta_d[:, a], ba)
                total += share * value
                grad += share * g
        return total, grad * self.scale

    def _feasible(self, inner: Inner) -> np.ndarray:
        """A scaled point inside every box: the middle of (k, p_0)."""
        y = np.zeros(self.m)
        for i, ((k_lo, k_hi), (p_lo, p_hi)) in enumerate(inner.boxes):
            k, p = 0.5 * (k_lo + k_hi), 0.5 * (p_lo + p_hi)
            y[2 * i], y[2 * i + 1] = k / self.scale[2 * i], k * p / self.scale[2 * i + 1]
        return y

    def _linear_program(self, inner: Inner) -> tuple[float, np.ndarray]:
        """The minimum of the mean peak: min sum_i w_i s_i, -s_i <= tau_0 + B c <= s_i, A y <= b (HiGHS).

        Solved on a growing subset of the samples (a cutting-plane method): the solution of the
        program on a subset is a lower bound; once it violates no sample's constraint (to
        :data:`LP_TOL` of the peak, or only on samples already in the subset, at HiGHS's tolerance)
        it is the solution of the whole program.
        """
        from scipy.optimize import linprog

        nt, sc = len(self.terms), self.scale
        blocks = [
            (i, b[:, a, :] * sc, t.tau[:, a])
            for i, (t, b) in enumerate(zip(self.terms, inner.bases, strict=True))
            for a in self.actuators
        ]
        chosen = [set(np.argsort(-np.abs(tau))[:LP_SEED].tolist()) for _, _, tau in blocks]
        cost = np.concatenate((np.zeros(self.m), self.shares))
        box = np.hstack((inner.A, np.zeros((len(inner.A), nt))))
        for _ in range(LP_ROUNDS):
            rows, rhs = [box], [inner.b]
            for (i, B, tau), rows_i in zip(blocks, chosen, strict=True):
                idx = np.fromiter(sorted(rows_i), dtype=int)
                e = np.zeros((len(idx), nt))
                e[:, i] = -1.0
                rows += [np.hstack((B[idx], e)), np.hstack((-B[idx], e))]
                rhs += [-tau[idx], tau[idx]]
            res = linprog(
                cost,
                A_ub=np.vstack(rows),
                b_ub=np.concatenate(rhs),
                bounds=[(None, None)] * (self.m + nt),
                method="highs",
                options={
                    "primal_feasibility_tolerance": LP_FEASIBILITY,
                    "dual_feasibility_tolerance": LP_FEASIBILITY,
                },
            )
            if res.status != 0:
                raise ParameterError(f"the peak-torque program found no solution: {res.message}")
            y, peaks = res.x[: self.m], res.x[self.m :]
            done = True
            for (i, B, tau), rows_i in zip(blocks, chosen, strict=True):
                excess = np.abs(tau + B @ y) - peaks[i]
                worst = np.argsort(-excess)[:LP_SEED]
                worst = worst[excess[worst] > LP_TOL * max(abs(peaks[i]), 1e-300)]
                new = [w for w in worst.tolist() if w not in rows_i]
                if new:
                    done = False
                    rows_i.update(new)
            if done:
                c = sc * y
                return float(self.values(inner.bases, c)[0]), c
        raise ParameterError(f"the peak-torque program did not settle in {LP_ROUNDS} rounds")


def _as_list(
    element: ForceElement | Sequence[ForceElement], free: Any
) -> tuple[list[ForceElement], list[Any]]:
    if isinstance(element, ForceElement):
        return [element], [free]
    if not isinstance(element, Sequence):
        _kind(element)  # type: ignore[arg-type]  # names the classes that can be designed
    elements = list(element)
    if not elements:
        raise ParameterError("a design needs at least one element")
    if isinstance(free, Mapping):
        raise ParameterError(
            f"with {len(elements)} elements, free must be a list of {len(elements)} mappings"
        )
    frees = list(free)
    if len(frees) != len(elements):
        raise ParameterError(
            f"free must give one mapping per element: {len(elements)} elements, {len(frees)} mappings"
        )
    return elements, frees


@one_blas_thread
@expects(chain=ClosedChain)
def optimize_element(
    chain: ClosedChain,
    motions: ChainMotion | Sequence[ChainMotion],
    element: ForceElement | Sequence[ForceElement],
    free: Mapping[str, Any] | Sequence[Mapping[str, Any]],
    objective: str = "ice",
    actuators: Sequence[str] | None = None,
    others: Sequence[ForceElement] = (),
    starts: int = STARTS,
    grid_points: int = GRID_POINTS,
) -> ElementDesign:
    """The force elements of ``chain`` that minimize ``objective`` over ``motions`` (module docstring).

    Args:
        chain: the closed chain (a :class:`~rr4rr_pin.chain.ClosedChain`, the RR-4R-R's
            :class:`~rr4rr_pin.robot.Robot` too).
        motions: one motion of its actuated joints, or a mix (weighted by their ``weight``).
        element: the element to design, or a list of them designed together.
        free: per element, its free parameters and their boxes: ``{"stiffness": (lo, hi),
            "free_length": (lo, hi), "offset_a": ((x, y, z), (x, y, z)), ...}`` (a joint spring:
            ``stiffness``, ``rest``); what is not free keeps the element's value.
        objective: ``"ice"`` or ``"tau_max"`` (:data:`OBJECTIVES`).
        actuators: the actuated joints the objective reads (default all).
        others: elements of the chain that stay as they are.
        starts: Halton starts of the attachment search.
        grid_points: most points of the certificate grid over the attachment box.

    Returns:
        The design: the optimal elements (``.element`` for one), the objective, the references,
        the active bounds and the certificate.

    Raises:
        ParameterError: an unknown objective or actuator, an element or box that does not fit (see
            :func:`slot`), or motions that do not fit the chain.
    """
    start_time = time.perf_counter()
    objective = objective.lower() if isinstance(objective, str) else objective
    if objective not in OBJECTIVES:
        raise ParameterError(f"objective must be one of {list(OBJECTIVES)}, got {objective!r}")
    mix = [motions] if isinstance(motions, ChainMotion) else list(motions)
    if not mix or not all(isinstance(m, ChainMotion) for m in mix):
        raise ParameterError("motions must be a ChainMotion or a non-empty list of them")
    names = tuple(chain.description.actuated)
    if actuators is None:
        counted = np.arange(len(names))
    else:
        bad = [a for a in actuators if a not in names]
        if bad or not actuators:
            raise ParameterError(
                f"actuators must name actuated joints of the chain among {list(names)}, got {list(actuators)}"
            )
        counted = np.array([names.index(a) for a in actuators])
    elements, frees = _as_list(element, free)
    slots = [slot(chain, e, f, f"element {i}") for i, (e, f) in enumerate(zip(elements, frees, strict=True))]
    joints = {j for s in slots for j in s.joints}
    terms = [motion_terms(chain, m, joints, others) for m in mix]
    problem = _Problem(terms, slots, objective, counted)
    references = _references(problem, slots)
    z, value, c, certificate = _search(problem, slots, starts, grid_points)
    if not math.isfinite(value):
        raise ParameterError(_infeasible(problem, slots))
    parts = problem.parts(z)
    inner = problem.at(z)
    certificate = {**certificate, **_bound(problem, inner, c, value)}
    best = tuple(
        s.made(c[2 * i : 2 * i + 2], p, box)
        for i, (s, p, box) in enumerate(zip(slots, parts, inner.boxes, strict=True))
    )
    final = inner.bases
    c_made = np.concatenate([_coefficients(e) for e in best])
    value = float(problem.values(final, c_made)[0])
    ice, peak = problem.per_actuator(final, c_made)
    parameters, units = _parameters(best)
    kinds = actuator_units(chain)
    counted_units = [kinds[a] for a in counted]
    unit = units_of_actuators(counted_units, "ICE" if objective == "ice" else "tau_max")
    notes = []
    if value > references["without"] * (1 + 1e-12):
        notes.append(
            f"the optimum is {100 * (value / references['without'] - 1):+.1f} % against no element: the "
            "boxes force elements that cannot help (lower a stiffness bound, or widen the boxes)"
        )
    if len(mix) > 1:
        notes.append(
            "tau_max is the mean of the motions' peaks (what the objective reads); tau_peak the largest"
        )
    return ElementDesign(
        elements=best,
        objective=objective,
        unit=unit,
        value=value,
        references=references,
        parameters=parameters,
        metrics={
            "ICE": (problem.shares @ ice[:, :, 0]).tolist(),
            "tau_max": (problem.shares @ peak[:, :, 0]).tolist(),
            "tau_peak": peak[:, :, 0].max(axis=0).tolist(),
        },
        active=_active(slots, best, parts) + _force_active(slots, best, inner),
        certificate=certificate,
        evaluations=problem.evaluations,
        seconds=time.perf_counter() - start_time,
        actuated=names,
        actuator_units=kinds,
        parameter_units=units,
        notes=tuple(notes),
    )


def _bound(problem: _Problem, inner: Inner, c: np.ndarray, value: float) -> dict[str, float]:
    """The lower bound of the inner minimum at the optimal attachment, and its gap to the value."""
    if problem.goal == "tau_max":  # the linear program's optimum: exact
        return {"bound": value, "bound_gap": 0.0}
    low = problem.bound(inner, c / problem.scale)
    return {"bound": float(low), "bound_gap": float((value - low) / abs(value)) if value else 0.0}


def _infeasible(problem: _Problem, slots: Sequence[Slot]) -> str:
    """Why no attachment tried was feasible: each force-constrained element's lengths and box."""
    inner = problem.at(np.clip(_given(slots), problem.low, problem.high))
    reasons = []
    for s, part, (_, (p_lo, p_hi)) in zip(slots, problem.parts(_given(slots)), inner.boxes, strict=True):
        if s.force == "any" or p_lo <= p_hi:
            continue
        lengths = np.concatenate([s.length(t, np.clip(part, s.low, s.high)) for t in problem.terms])
        (_, _), (box_lo, box_hi) = s.linear_box()
        reasons.append(
            f"{s.label} ({s.force}): free_length box [{box_lo:.6g}, {box_hi:.6g}] m, its length over the "
            f"motions {lengths.min():.6g} to {lengths.max():.6g} m at the given attachment"
        )
    detail = "; ".join(reasons) or "some element's boxes are empty"
    return (
        f"no feasible design at any attachment tried: {detail} (a tension spring's free length must be "
        "at most its shortest length, a compression spring's at least its longest)"
    )


def _force_active(slots: Sequence[Slot], best: Sequence[ForceElement], inner: Inner) -> tuple[str, ...]:
    """A force constraint (never slack, never in tension) that holds the free length at the optimum."""
    out = []
    for i, (s, e, ((_, _), (p_lo, p_hi))) in enumerate(zip(slots, best, inner.boxes, strict=True)):
        if s.force == "any":
            continue
        (_, _), (box_lo, box_hi) = s.linear_box()
        length = float(e.free_length)  # type: ignore[attr-defined]
        if s.force == "tension" and p_hi < box_hi and length >= p_hi - ACTIVE_TOL * max(abs(p_hi), 1e-9):
            out.append(f"element {i} never slack: free_length <= its shortest length {p_hi:.6g} m")
        if s.force == "compression" and p_lo > box_lo and length <= p_lo + ACTIVE_TOL * max(abs(p_lo), 1e-9):
            out.append(f"element {i} never in tension: free_length >= its longest length {p_lo:.6g} m")
    return tuple(out)


def _coefficients(element: ForceElement) -> np.ndarray:
    """``(k, k p_0)`` of an element."""
    k_name, p_name = PARAMETERS[type(element)][0]
    k = float(getattr(element, k_name))
    return np.array([k, k * float(getattr(element, p_name))])


def _given(slots: Sequence[Slot]) -> np.ndarray:
    """The attachment variables of the elements as given."""
    return np.array([getattr(s.element, n)[axis] for s in slots for n, axis in s.attachment], dtype=float)


def _references(problem: _Problem, slots: Sequence[Slot]) -> dict[str, float]:
    """The objective without the designed elements and with them as given."""
    parts = problem.parts(_given(slots))
    bases = [
        np.concatenate([s.basis(t, p, own=True) for s, p in zip(slots, parts, strict=True)], axis=2)
        for t in problem.terms
    ]
    given = np.concatenate([_coefficients(s.element) for s in slots])
    return {
        "without": float(problem.values(bases, np.zeros(problem.m))[0]),
        "given": float(problem.values(bases, given)[0]),
    }


def _search(
    problem: _Problem, slots: Sequence[Slot], starts: int, grid_points: int
) -> tuple[np.ndarray, float, np.ndarray, dict[str, Any]]:
    """The outer search over the attachment variables, and its certificate (module docstring)."""
    low, high = problem.low, problem.high
    dim = len(low)
    if dim == 0:
        value, c, inner = problem.inner(np.zeros(0))
        grid_best, points = _linear_grid(problem, inner)
        return (
            np.zeros(0),
            value,
            c,
            {
                "method": "grid over (k, p0)" if points else "convex",
                "grid_best": grid_best,
                "grid_gap": (grid_best - value) / abs(value) if points else 0.0,
                "grid_points": points,
                "starts": 1,
                "start_values": [value],
            },
        )
    candidates = [np.clip(_given(slots), low, high), 0.5 * (low + high)]
    if starts > 0:
        candidates += [low + (high - low) * u for u in halton(starts, dim)]
    tried = sorted((problem.inner(z)[0], i) for i, z in enumerate(candidates))

    norm = abs(tried[0][0]) if math.isfinite(tried[0][0]) and tried[0][0] != 0 else 1.0

    def f(z: np.ndarray) -> float:  # relative to the best start: the local search's tolerances are relative
        value = problem.inner(np.asarray(z, dtype=float))[0]
        return value / norm if math.isfinite(value) else INFEASIBLE

    def descend(z0: np.ndarray) -> tuple[np.ndarray, float]:
        """A local search from ``z0``: L-BFGS-B on the envelope gradient, else :func:`local_search`."""
        if not problem.smooth:
            z, value, _ = local_search(f, z0, low, high, OUTER_XTOL, OUTER_FTOL, OUTER_POLISH * dim)
            return z, value * norm
        from scipy.optimize import minimize

        span = high - low

        def fg(u: np.ndarray) -> tuple[float, np.ndarray]:
            z = low + span * np.clip(u, 0.0, 1.0)
            value, c, inner = problem.inner(z)
            if not math.isfinite(value):
                return INFEASIBLE, np.zeros(dim)
            grad = problem.outer_gradient(z, c, inner.bases)
            return value / norm, (np.zeros(dim) if grad is None else grad * span / norm)

        u0 = np.clip((z0 - low) / span, 0.0, 1.0)
        res = minimize(
            fg,
            u0,
            jac=True,
            method="L-BFGS-B",
            bounds=[(0.0, 1.0)] * dim,
            options={"ftol": 1e-14, "gtol": 1e-10, "maxiter": OUTER_ITERATIONS},
        )
        z = low + span * np.clip(res.x, 0.0, 1.0)
        return z, problem.inner(z)[0]

    results = []
    for start_value, i in tried[:REFINED]:
        if not math.isfinite(start_value):
            continue
        z, value = descend(candidates[i])
        results.append((value, z))
    if not results:
        return candidates[0], math.inf, np.full(problem.m, np.nan), {}
    results.sort(key=lambda r: r[0])
    value, z = results[0]
    per_dim = max(2, int(math.floor(grid_points ** (1.0 / dim) + 1e-9)))
    axes = [np.linspace(lo, hi, per_dim) for lo, hi in zip(low, high, strict=True)]
    mesh = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, dim)
    # each grid point solved only as far as needed to show it cannot beat the optimum (its bound)
    grid_values = np.array([problem.inner(p, target=value)[0] for p in mesh])
    best = int(np.argmin(grid_values))
    grid_best = float(grid_values[best])
    if grid_best < value:
        z2, value2 = descend(mesh[best])
        if value2 < value:
            z, value = z2, value2
    value, c, _ = problem.inner(z)
    certificate = {
        "method": "grid over the attachment",
        "grid_best": grid_best,
        "grid_gap": (grid_best - value) / abs(value),
        "grid_points": int(len(mesh)),
        "starts": len(candidates),
        "start_values": [float(r[0]) for r in results],
    }
    return z, value, c, certificate


def halton(n: int, dim: int) -> np.ndarray:
    """The first ``n`` points (after the origin) of the Halton sequence in [0, 1)^dim, (n, dim).

    A low-discrepancy sequence (the radical inverses in the first ``dim`` primes), deterministic:
    the starts of the outer search (scipy's Sobol would cost 1.3 s of import for a few points).
    """
    primes: list[int] = []
    candidate = 2
    while len(primes) < dim:
        if all(candidate % p for p in primes):
            primes.append(candidate)
        candidate += 1
    out = np.zeros((n, dim))
    for d, base in enumerate(primes):
        for i in range(n):
            k, f, x = i + 1, 1.0, 0.0
            while k:
                f /= base
                x += f * (k % base)
                k //= base
            out[i, d] = x
    return out


def _linear_grid(problem: _Problem, inner: Inner) -> tuple[float, int]:
    """The best objective on a grid over (k, p_0) of a one-element design (no attachment variables)."""
    if len(problem.slots) != 1 or not inner.feasible:
        return math.nan, 0
    (k_lo, k_hi), (p_lo, p_hi) = inner.boxes[0]
    spaced = np.geomspace if k_hi >= 10 * k_lo else np.linspace  # a box over decades: even in log k
    ks = spaced(k_lo, k_hi, LINEAR_GRID[0] if k_hi > k_lo else 1)
    ps = np.linspace(p_lo, p_hi, LINEAR_GRID[1] if p_hi > p_lo else 1)
    kk, pp = np.meshgrid(ks, ps, indexing="ij")
    cand = np.vstack((kk.ravel(), kk.ravel() * pp.ravel()))
    values = problem.values(inner.bases, cand)
    return float(np.nanmin(values)), int(cand.shape[1])


def _parameters(elements: Sequence[ForceElement]) -> tuple[dict[str, Any], dict[str, str]]:
    values, units = {}, {}
    for i, e in enumerate(elements):
        kind = type(e)
        for name in (*PARAMETERS[kind][0], *PARAMETERS[kind][1]):
            v = getattr(e, name)
            values[f"element {i}.{name}"] = list(v) if isinstance(v, tuple) else float(v)
            units[f"element {i}.{name}"] = UNITS[kind][name]
    return values, units


def _active(
    slots: Sequence[Slot], best: Sequence[ForceElement], parts: Sequence[np.ndarray]
) -> tuple[str, ...]:
    """``"element i.parameter >= low"`` for every bound within :data:`ACTIVE_TOL` of the box's span."""
    out = []
    for i, (s, e, z) in enumerate(zip(slots, best, parts, strict=True)):
        for name in PARAMETERS[type(e)][0]:
            if name not in s.free:
                continue
            lo, hi = s.free[name]
            v, span = float(getattr(e, name)), max(hi - lo, 1e-300)
            if v - lo <= ACTIVE_TOL * span:
                out.append(f"element {i}.{name} >= {lo:.6g}")
            if hi - v <= ACTIVE_TOL * span:
                out.append(f"element {i}.{name} <= {hi:.6g}")
        for value, (name, axis), lo, hi in zip(z, s.attachment, s.low, s.high, strict=True):
            span = hi - lo
            if value - lo <= ACTIVE_TOL * span:
                out.append(f"element {i}.{name}[{'xyz'[axis]}] >= {lo:.6g}")
            if hi - value <= ACTIVE_TOL * span:
                out.append(f"element {i}.{name}[{'xyz'[axis]}] <= {hi:.6g}")
    return tuple(out)
