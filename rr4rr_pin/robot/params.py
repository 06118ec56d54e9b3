"""Geometric and inertial parameters of the RR-4R-R robot (paper Sections 4-6).

:class:`RobotParams` holds every number the dynamic model needs, in SI units,
under the paper's symbols. ``RobotParams()`` is the robot of Section 6. The spring
attachment points of Section 5.3 belong to the spring, not to the robot
(:class:`rr4rr_pin.balancing.Attachment`): one owner for every quantity.

Symbols (Fig. 2 and Fig. 4 of the paper):

* ``l0``: height of the J3 axis above the base plane [m];
* ``l1``, ``lG1``: length of link L1 and distance of its COM from J1 [m];
* ``l2``: distance between the two pivots of the parallelogram on L2 (and on
  L5) [m]; it does not enter the equations of motion;
* ``l3``: length of the parallel bars L3, L4 [m]; ``lG3``, ``lG4``: distance of
  their COMs from the pivots on L2 [m];
* ``l5``: vertical distance of the end-effector point E below the L3-L5 pivot [m];
* ``m1 .. m5`` [kg]; ``m6 = m_ee + m_p`` is the end effector with its payload;
* ``IG1, IG2, IG5, IG6``: moments of inertia about vertical axes through the
  COMs [kg m^2];
* ``IP3xx .. IP4zz``: principal moments of L3, L4 in the frame of Eq. (12)
  (x along the bar, y along the J3 axis, z in the vertical plane) [kg m^2];
* ``g``: gravitational acceleration [m/s^2], along -z; the Pinocchio model
  reads it (``model.gravity``) as the closed form does;
* ``theta*_range``: joint ranges [rad] (Section 3); the paper gives none for
  J4, and the default lets any end-effector orientation be reached;
* ``armature``: reflected rotor inertia ``n^2 J_m`` of the drive of J1..J4
  about its joint axis [kg m^2] (Pinocchio's ``model.armature``); zero, the
  paper's rigid-body model, unless a drive puts it there
  (:func:`rr4rr_pin.drives.with_drives` derives it from the drives, its one
  owner). It adds to ``I_eq`` (so to the natural period and the tuning).

Which fields are independent. Every field is an independent number to the
equations of motion: the model uses them as given, as a CAD export gives
them. Physically they are not: the mass properties of a link follow its
geometry. Changing ``l3`` alone keeps the masses, COMs (``lG3 = lG4``) and
inertias of the old bars, i.e. describes a different bar; to change a link's
geometry with its mass properties following, use
:func:`rr4rr_pin.robot.links.stretch_links` (an explicit scaling rule) or
:func:`rr4rr_pin.robot.links.with_bars` (bars from length, section and
material). ``m6`` is derived (``m_ee + m_p``). ``l2`` and the joint ranges do
not enter the equations of motion (``l2`` places the lower pivot and the
spring's S2; the ranges bound IK, workspaces and spring checks). The spring
attachment points are not robot fields: they belong to the spring
(:class:`rr4rr_pin.balancing.Attachment`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

from ..checks import is_real, shown
from ..errors import ParameterError

_DEG = math.pi / 180.0

_LENGTHS = ("l0", "l1", "l2", "l3", "l5")
_MASSES = ("m1", "m2", "m3", "m4", "m5", "m_ee")
_INERTIAS = ("IG1", "IG2", "IG5", "IG6")
_PRINCIPAL = {"L3": ("IP3xx", "IP3yy", "IP3zz"), "L4": ("IP4xx", "IP4yy", "IP4zz")}
_COMS = (("lG1", "l1"), ("lG3", "l3"), ("lG4", "l3"))
_RANGES = ("theta1_range", "theta2_range", "theta3_range", "theta4_range")
#: Largest accepted magnitudes: far beyond any robot, small enough that no product overflows.
LIMITS = {"length": 1e3, "mass": 1e6, "inertia": 1e6, "g": 1e3, "angle": 8 * math.pi}


@dataclass(frozen=True)
class RobotParams:
    """Parameters of an RR-4R-R robot, in SI units (paper Section 6).

    All fields are keyword arguments with the paper's values as defaults;
    see the module docstring for the meaning of each symbol.

    Raises:
        ParameterError: if a value is NaN or infinite, a length, mass or
            moment of inertia is not positive, a COM lies outside its link,
            a principal inertia violates the triangle inequality, or a joint
            range is empty.

    """

    l0: float = 0.900
    l1: float = 0.500
    lG1: float = 0.250
    l2: float = 0.400
    l3: float = 0.500
    lG3: float = 0.250
    lG4: float = 0.250
    l5: float = 0.500
    m1: float = 5.0
    IG1: float = 1.04e-1
    m2: float = 3.5
    IG2: float = 1.10e-3
    m3: float = 2.0
    m4: float = 2.0
    IP3xx: float = 6.25e-4
    IP3yy: float = 4.17e-2
    IP3zz: float = 4.17e-2
    IP4xx: float = 6.25e-4
    IP4yy: float = 4.17e-2
    IP4zz: float = 4.17e-2
    m5: float = 4.0
    IG5: float = 1.30e-3
    IG6: float = 5.12e-5
    m_ee: float = 1.5
    m_p: float = 0.5
    g: float = 9.81
    theta1_range: tuple[float, float] = (-110.0 * _DEG, 110.0 * _DEG)
    theta2_range: tuple[float, float] = (-145.0 * _DEG, 145.0 * _DEG)
    theta3_range: tuple[float, float] = (-35.0 * _DEG, 35.0 * _DEG)
    theta4_range: tuple[float, float] = (-2.0 * math.pi, 2.0 * math.pi)
    armature: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if f.name in _RANGES:
                _check_range(f.name, value)
            elif f.name == "armature":
                _check_armature(value)
            elif not is_real(value):
                raise ParameterError(f"{f.name} must be a finite number, got {shown(value)}")
            else:
                kind = _kind(f.name)
                if abs(value) > LIMITS[kind]:
                    raise ParameterError(
                        f"{f.name} must be at most {LIMITS[kind]:g} in magnitude ({kind}, SI units), "
                        f"got {shown(value)}"
                    )
        for name in _LENGTHS + _MASSES + _INERTIAS:
            value = getattr(self, name)
            if value <= 0.0:
                raise ParameterError(f"{name} must be > 0, got {value!r}")
        if self.m_p < 0.0:
            raise ParameterError(f"m_p must be >= 0 kg, got {self.m_p!r}")
        if self.g < 0.0:
            raise ParameterError(f"g must be >= 0 m/s^2, got {self.g!r}")
        for com, link in _COMS:
            value, length = getattr(self, com), getattr(self, link)
            if not 0.0 <= value <= length:
                raise ParameterError(
                    f"{com} must lie on the link, in [0, {link}] = [0, {length!r}] m, got {value!r}"
                )
        for link, names in _PRINCIPAL.items():
            moments = [getattr(self, n) for n in names]
            for name, value in zip(names, moments, strict=True):
                if value <= 0.0:
                    raise ParameterError(f"{name} must be > 0, got {value!r}")
            for i, name in enumerate(names):
                others = sum(moments) - moments[i]
                if moments[i] > others * (1.0 + 1e-12):
                    raise ParameterError(
                        f"{name} = {moments[i]!r} exceeds the sum of the other two principal "
                        f"moments of {link} ({others!r}): not a physical inertia"
                    )
        if self.theta3_range[0] <= -math.pi / 2 or self.theta3_range[1] >= math.pi / 2:
            raise ParameterError(f"theta3_range must lie inside (-pi/2, pi/2) rad, got {self.theta3_range!r}")

    @property
    def m6(self) -> float:
        """Mass of link L6, end effector plus payload, ``m_ee + m_p`` [kg]."""
        return self.m_ee + self.m_p

    @property
    def joint_ranges(self) -> tuple[tuple[float, float], ...]:
        """The ranges of J1..J4 [rad], in joint order."""
        return (self.theta1_range, self.theta2_range, self.theta3_range, self.theta4_range)

    def replace(self, **changes: Any) -> RobotParams:
        """Return a copy with some fields changed (validated like the constructor).

        Raises:
            ParameterError: if a name is not a field, or a new value is invalid.

        """
        names = {f.name for f in dataclasses.fields(self)}
        unknown = sorted(set(changes) - names)
        if unknown:
            raise ParameterError(f"unknown RobotParams field(s) {unknown}; valid fields: {sorted(names)}")
        return dataclasses.replace(self, **changes)

    def with_payload(self, m_p: float) -> RobotParams:
        """Return a copy carrying payload ``m_p`` [kg] (so ``m6 = m_ee + m_p``)."""
        return self.replace(m_p=m_p)

    def to_dict(self) -> dict[str, Any]:
        """All fields as a plain dict (ranges as lists), e.g. for JSON."""
        out = dataclasses.asdict(self)
        for name in (*_RANGES, "armature"):
            out[name] = list(out[name])
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> RobotParams:
        """Build from a dict such as :meth:`to_dict` gives; unknown keys are an error."""
        data = dict(data)
        for name in (*_RANGES, "armature"):
            if name in data:
                if not isinstance(data[name], (list, tuple)):
                    raise ParameterError(f"{name} must be a (low, high) pair [rad], got {shown(data[name])}")
                data[name] = tuple(data[name])
        return cls().replace(**data)


#: The names of the fields, in order.
FIELD_NAMES = tuple(f.name for f in dataclasses.fields(RobotParams))


def field_units() -> dict[str, str]:
    """The unit of every :class:`RobotParams` field (SI; ranges in rad, the armature in kg m^2)."""
    units = {"length": "m", "mass": "kg", "inertia": "kg m^2", "g": "m/s^2"}
    out = {}
    for name in FIELD_NAMES:
        if name in _RANGES:
            out[name] = "rad"
        elif name == "armature":
            out[name] = "kg m^2 (reflected rotor inertia, J1..J4)"
        else:
            out[name] = units[_kind(name)]
    return out


def _kind(name: str) -> str:
    if name == "g":
        return "g"
    if name.startswith("l"):
        return "length"
    if name.startswith("m"):
        return "mass"
    return "inertia"


def _check_range(name: str, value: Any) -> None:
    ok = (
        isinstance(value, tuple)
        and len(value) == 2
        and all(is_real(v) and abs(v) <= LIMITS["angle"] for v in value)
        and value[0] < value[1]
    )
    if not ok:
        raise ParameterError(
            f"{name} must be a (low, high) pair of angles with low < high, within "
            f"+-{LIMITS['angle']:.6g} rad, got {shown(value)}"
        )


def _check_armature(value: Any) -> None:
    ok = isinstance(value, tuple) and len(value) == 4
    ok = ok and all(is_real(v) and 0 <= v <= LIMITS["inertia"] for v in value)
    if not ok:
        raise ParameterError(
            f"armature must be 4 finite reflected rotor inertias in [0, {LIMITS['inertia']:g}] kg m^2 "
            f"(J1..J4), got {shown(value)}"
        )
