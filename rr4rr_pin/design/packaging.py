r"""Where a coil spring may go: the packaging bounds of an LS design, and its constraints (Fig. 4, Eq. 26).

The attachment (:class:`~rr4rr_pin.balancing.Attachment`) places S2 on L2 from
the pivot of L4 and S4 on L4 along and across the bar. A designer bounds each
coordinate by a box, keeps both points a minimum distance from the pivots
(S2 from the pivots of L4 and L3 on L2, at ``(0, 0)`` and ``(0, l2)``; S4 from
the pivots of L4 on L2 and on L5, at ``(0, 0)`` and ``(l3, 0)`` in the bar
frame), keeps the spring's length within a range over the J3 stroke, and
limits its force. For a fixed attachment every spring constraint is linear in
the coefficients ``c = (k_ls, k_ls l_und)``: with ``d_min, d_max`` the
shortest and longest lengths over the stroke,

.. math::

    k_{lo} \le c_1 \le k_{hi},\quad c_2 \ge l_{und,min} c_1,\quad
    c_1 d_{min} - c_2 \ge 0 \text{ (never slack)},\quad c_1 d_{max} - c_2 \le F_{max},\quad
    (1 + s_{max}) c_2 \ge c_1 d_{max}
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from ..balancing.linear import Attachment
from ..checks import pair, real, table
from ..errors import ParameterError
from ..robot.params import RobotParams

COORDINATES = ("xS2", "zS2", "xS4", "zS4")
#: Largest attachment coordinate or spring length of a bound [m]: far beyond any robot.
MAX_LENGTH = 10.0
#: Largest stiffness bound [N/m].
MAX_STIFFNESS = 1e8
#: The scalar bounds: name, unit, largest value.
_SCALARS = (
    ("pivot_clearance", "m", MAX_LENGTH),
    ("l_und_min", "m", MAX_LENGTH),
    ("max_force", "N", 1e7),
    ("max_stretch", "-", 100.0),
    ("min_C", "m^2", MAX_LENGTH**2),
)


@dataclass(frozen=True)
class LSBounds:
    """The packaging bounds of a linear spring design (module docstring). SI units.

    Attributes:
        xS2, zS2, xS4, zS4: (low, high) of each attachment coordinate [m].
        pivot_clearance: minimum distance of S2 and S4 from the pivots [m].
        length: (shortest, longest) spring length S2S4 allowed over the J3 stroke [m].
        k_ls: (low, high) stiffness [N/m].
        l_und_min: smallest undeformed length [m], > 0.
        max_force: largest spring force over the stroke [N].
        max_stretch: largest extension over the free length, ``d_max / l_und - 1`` [-]: a coil
            spring's body cannot stretch many times its free length (1 = to twice its free length).
        min_C: smallest ``C`` of Eq. (26) [m^2] (the spring must lift the arm at ``theta3 = 0``).
    """

    xS2: tuple[float, float] = (0.0, 0.15)
    zS2: tuple[float, float] = (0.05, 0.40)
    xS4: tuple[float, float] = (0.05, 0.45)
    zS4: tuple[float, float] = (-0.08, 0.08)
    pivot_clearance: float = 0.03
    length: tuple[float, float] = (0.05, 0.80)
    k_ls: tuple[float, float] = (10.0, 2.0e4)
    l_und_min: float = 0.02
    max_force: float = 600.0
    max_stretch: float = 1.0
    min_C: float = 1e-4

    def __post_init__(self) -> None:
        for name in (*COORDINATES, "length"):
            pair(getattr(self, name), name, -MAX_LENGTH, MAX_LENGTH, unit="m")
        low, _ = pair(self.k_ls, "k_ls", 0.0, MAX_STIFFNESS, unit="N/m")
        if low <= 0:
            raise ParameterError(f"the lower bound of k_ls must be > 0 N/m, got {self.k_ls[0]!r}")
        for name, unit, high in _SCALARS:
            real(getattr(self, name), name, 0.0, high, low_open=True, unit=unit)

    @property
    def low(self) -> np.ndarray:
        """Lower corner of the attachment box [m], (4,)."""
        return np.array([getattr(self, n)[0] for n in COORDINATES])

    @property
    def high(self) -> np.ndarray:
        """Upper corner of the attachment box [m], (4,)."""
        return np.array([getattr(self, n)[1] for n in COORDINATES])

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str = "[ls]") -> LSBounds:
        """From an ``[ls]`` table of a bounds file; unknown keys are an error naming them.

        Raises:
            ParameterError: an unknown key, a pair that is not two numbers, a number that is not one.
        """
        values = table(data, where, [f.name for f in fields(cls)])
        pairs = (*COORDINATES, "length", "k_ls")
        try:
            out = {k: (tuple(v) if k in pairs and isinstance(v, list) else v) for k, v in values.items()}
            return cls(**out)  # type: ignore[arg-type]
        except ParameterError as err:
            raise ParameterError(f"{where}: {err}") from None


def length_range(a: np.ndarray, theta3_range: tuple[float, float]) -> tuple[float, float]:
    r"""Exact shortest and longest spring length [m] over the stroke ``theta3_range`` [rad].

    :math:`d^2 = A + B c_3 + C s_3 = A + R\cos(\theta_3 - \varphi)`, :math:`R = \sqrt{B^2 + C^2}`,
    :math:`\varphi = \mathrm{atan2}(C, B)`: the extremes are at the ends of the stroke or at
    :math:`\varphi + k\pi` inside it.

    The searches ask for the same attachment several times (its constraints, its spring's rows):
    the last results are remembered, keyed by the exact coordinates (the same bits out).
    """
    d_min, d_max, _, _ = _extremes(a, theta3_range)
    return d_min, d_max


def _extremes(a: np.ndarray, theta3_range: tuple[float, float]) -> tuple[float, float, float, float]:
    lo, hi = theta3_range
    return _length_range(*(float(v) for v in a), float(lo), float(hi))


@functools.lru_cache(maxsize=256)
def _length_range(
    xs2: float, zs2: float, xs4: float, zs4: float, lo: float, hi: float
) -> tuple[float, float, float, float]:
    """``(d_min, d_max, theta3 at d_min, theta3 at d_max)`` of exact coordinates [m] and stroke [rad]."""
    A = xs2**2 + zs2**2 + xs4**2 + zs4**2
    B = -2.0 * (xs2 * xs4 + zs2 * zs4)
    C = 2.0 * (zs2 * xs4 - xs2 * zs4)
    phi = math.atan2(C, B)
    candidates = [lo, hi]
    for k in range(-3, 4):
        t = phi + k * math.pi
        if lo < t < hi:
            candidates.append(t)
    angles = np.array(candidates)
    d2 = A + B * np.cos(angles) + C * np.sin(angles)
    i_min, i_max = int(np.argmin(d2)), int(np.argmax(d2))
    shortest, longest = float(math.sqrt(max(d2[i_min], 0.0))), float(math.sqrt(d2[i_max]))
    return shortest, longest, float(angles[i_min]), float(angles[i_max])


def abc_gradient(a: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The derivatives of ``A, B, C`` (Eq. 26) with respect to ``(xS2, zS2, xS4, zS4)`` [m], three (4,)."""
    xs2, zs2, xs4, zs4 = (float(v) for v in a)
    return (
        2.0 * np.array([xs2, zs2, xs4, zs4]),
        -2.0 * np.array([xs4, zs4, xs2, zs2]),
        2.0 * np.array([-zs4, xs4, zs2, -xs2]),
    )


def length_range_gradient(a: np.ndarray, theta3_range: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """The derivatives of the shortest and longest length of :func:`length_range` w.r.t. ``a`` [-], two (4,).

    An extreme is at an end of the stroke or at a stationary point of ``d``: either way its derivative
    is that of ``d`` at the extreme's angle, ``(A' + B' c3 + C' s3) / (2 d)``.
    """
    dA, dB, dC = abc_gradient(a)
    d_min, d_max, at_min, at_max = _extremes(a, theta3_range)
    return (
        (dA + dB * math.cos(at_min) + dC * math.sin(at_min)) / (2.0 * d_min),
        (dA + dB * math.cos(at_max) + dC * math.sin(at_max)) / (2.0 * d_max),
    )


def attachment_constraints(a: np.ndarray, bounds: LSBounds, params: RobotParams) -> dict[str, float]:
    """The constraints on the attachment alone, as slacks ``>= 0`` [m or m^2] by name."""
    xs2, zs2, xs4, zs4 = a
    r = bounds.pivot_clearance
    d_min, d_max = length_range(a, params.theta3_range)
    return {
        "S2 clear of the L4 pivot": math.hypot(xs2, zs2) - r,
        "S2 clear of the L3 pivot": math.hypot(xs2, zs2 - params.l2) - r,
        "S4 clear of the L2 pivot": math.hypot(xs4, zs4) - r,
        "S4 clear of the L5 pivot": math.hypot(params.l3 - xs4, zs4) - r,
        "S4 on L4 (xS4 <= l3)": params.l3 - xs4,
        "S2 above the base": params.l0 - params.l2 + zs2,
        "shortest length": d_min - bounds.length[0],
        "longest length": bounds.length[1] - d_max,
        "C > 0 (lifts the arm)": 2.0 * (zs2 * xs4 - xs2 * zs4) - bounds.min_C,
    }


def _unit(x: float, z: float) -> np.ndarray:
    """The gradient of ``hypot(x, z)``: the unit vector; 0 on the pivot itself (a subgradient)."""
    n = math.hypot(x, z)
    return np.array([x, z]) / n if n > 0 else np.zeros(2)


def attachment_constraints_jacobian(a: np.ndarray, bounds: LSBounds, params: RobotParams) -> np.ndarray:
    """The derivatives of :func:`attachment_constraints` (in its order) w.r.t. ``a`` [-, m], (9, 4)."""
    xs2, zs2, xs4, zs4 = (float(v) for v in a)
    dd_min, dd_max = length_range_gradient(a, params.theta3_range)
    _, _, dC = abc_gradient(a)
    rows = np.zeros((9, 4))
    rows[0, :2] = _unit(xs2, zs2)
    rows[1, :2] = _unit(xs2, zs2 - params.l2)
    rows[2, 2:] = _unit(xs4, zs4)
    rows[3, 2:] = _unit(xs4 - params.l3, zs4)
    rows[4, 2] = -1.0
    rows[5, 1] = 1.0
    rows[6] = dd_min
    rows[7] = -dd_max
    rows[8] = dC
    return rows


def spring_constraints(
    a: np.ndarray, k_ls: float, l_und: float, bounds: LSBounds, params: RobotParams
) -> dict[str, float]:
    """The constraints on the spring at an attachment, as slacks ``>= 0`` [N/m, m, N] by name."""
    d_min, d_max = length_range(a, params.theta3_range)
    return {
        "k_ls >= low": k_ls - bounds.k_ls[0],
        "k_ls <= high": bounds.k_ls[1] - k_ls,
        "l_und >= l_und_min": l_und - bounds.l_und_min,
        "never slack over the stroke": d_min - l_und,
        "max force": bounds.max_force - k_ls * (d_max - l_und),
        "max stretch": (1.0 + bounds.max_stretch) * l_und - d_max,
    }


def all_constraints(
    a: np.ndarray, k_ls: float, l_und: float, bounds: LSBounds, params: RobotParams
) -> dict[str, float]:
    """Every constraint of an LS design (box included) as slacks ``>= 0`` by name."""
    box = {}
    for i, name in enumerate(COORDINATES):
        box[f"{name} >= {bounds.low[i]:g}"] = a[i] - bounds.low[i]
        box[f"{name} <= {bounds.high[i]:g}"] = bounds.high[i] - a[i]
    spring = spring_constraints(a, k_ls, l_und, bounds, params)
    return {**box, **attachment_constraints(a, bounds, params), **spring}


#: The units of the slacks of :func:`all_constraints` that are not lengths [m].
_SLACK_UNITS = {"C > 0 (lifts the arm)": "m^2", "k_ls >= low": "N/m", "k_ls <= high": "N/m", "max force": "N"}


def slack_unit(name: str) -> str:
    """The unit of the slack of constraint ``name`` of :func:`all_constraints` (lengths: m)."""
    return _SLACK_UNITS.get(name, "m")


def violations(slacks: dict[str, float]) -> dict[str, float]:
    """The constraints of ``slacks`` that are violated (slack < 0), with their slack."""
    return {name: v for name, v in slacks.items() if v < 0}


def attachment_of(a: np.ndarray) -> Attachment:
    """The :class:`Attachment` of coordinates ``(xS2, zS2, xS4, zS4)`` [m]."""
    return Attachment(*(float(v) for v in a))
