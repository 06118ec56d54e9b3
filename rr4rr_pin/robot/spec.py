"""The ``[robot]`` table: a robot written down as a base, its fields, and rules for its links.

A robot of one's own is the paper's robot (the ``base``) with some
:class:`~rr4rr_pin.robot.params.RobotParams` fields changed, and optionally
links whose mass properties follow their geometry
(:mod:`rr4rr_pin.robot.links`)::

    [robot]
    base = "paper"            # the robot the rest changes (the registry ROBOTS)
    m_p = 1.2                 # any RobotParams field [SI units]

    [robot.stretch]           # uniform links stretched, mass and inertia following
    l1 = 0.55                 # [m]

    [robot.bars]              # the parallel bars L3, L4 from their section and material
    length = 0.6              # [m]
    width = 0.03              # [m], along the J3 axis
    height = 0.04             # [m], in the plane of motion
    material = "aluminium"    # or density = 2700.0 [kg/m^3]

The rules apply in that order (base, fields, stretch, bars). A field may be
set once: a field that a rule sets (``m3`` under ``[robot.bars]``) is refused
if it is also given, and so is stretching the bars that ``[robot.bars]``
makes. :meth:`RobotSpec.params` builds the robot; :meth:`RobotSpec.to_dict`
writes the table as given (so a design file keeps its rules) and
:meth:`RobotSpec.of` writes a robot as the fields it changes.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from ..checks import choice, real, shown, table
from ..errors import ParameterError
from .links import BAR_MATERIALS, UniformBar, bar_material, stretch_links, with_bars
from .params import FIELD_NAMES, RobotParams

#: The robots a ``[robot]`` table can start from.
ROBOTS: dict[str, RobotParams] = {"paper": RobotParams()}
#: What each rule sets: the fields a rule owns.
_STRETCH_SETS = {
    "l1": ("l1", "m1", "lG1", "IG1"),
    "l3": ("l3", "m3", "m4", "lG3", "lG4", "IP3xx", "IP3yy", "IP3zz", "IP4xx", "IP4yy", "IP4zz"),
}
_BARS_SETS = _STRETCH_SETS["l3"]
BAR_KEYS = ("length", "width", "height", "density", "material")
FIELDS = FIELD_NAMES
_PAIRS = ("theta1_range", "theta2_range", "theta3_range", "theta4_range", "armature")


@dataclass(frozen=True)
class RobotSpec:
    """A robot as a ``[robot]`` table says it (module docstring).

    Attributes:
        base: a name of :data:`ROBOTS`.
        fields: ``(name, value)`` of the RobotParams fields given, SI units (ranges as tuples).
        stretch: ``(link length, new length [m])`` pairs of :func:`~rr4rr_pin.robot.links.stretch_links`.
        bars: ``(key, value)`` of the ``[robot.bars]`` table (length, width, height [m] and
            density [kg/m^3] or a material of :data:`~rr4rr_pin.robot.links.BAR_MATERIALS`).

    Raises:
        ParameterError: an unknown base, field or rule, a field given twice, or values that make
            no robot (the robot's own checks).
    """

    base: str = "paper"
    fields: tuple[tuple[str, Any], ...] = ()
    stretch: tuple[tuple[str, float], ...] = ()
    bars: tuple[tuple[str, Any], ...] = ()

    def __post_init__(self) -> None:
        choice(self.base, "base", ROBOTS)
        given = [n for n, _ in self.fields]
        for name in given:
            choice(name, "[robot] field", FIELDS)
        owned: dict[str, str] = {}
        for link, _ in self.stretch:
            choice(link, "[robot.stretch] link", _STRETCH_SETS)
            owned |= {f: f"[robot.stretch] {link}" for f in _STRETCH_SETS[link]}
        if self.bars:
            if "l3" in dict(self.stretch):
                raise ParameterError("[robot.stretch] l3 and [robot.bars] both make the bars: keep one")
            owned |= {f: "[robot.bars]" for f in _BARS_SETS}
        twice = [n for n in given if n in owned]
        if twice:
            raise ParameterError(
                f"[robot] field(s) {twice} are set by {owned[twice[0]]}: give each field once "
                "(remove the field, or the rule)"
            )
        self.params()  # every value checked here, once

    def bar(self) -> UniformBar | None:
        """The uniform bar of ``[robot.bars]``, or ``None``."""
        if not self.bars:
            return None
        values = table(dict(self.bars), "[robot.bars]", BAR_KEYS)
        material = values.pop("material", None)
        if material is not None and "density" in values:
            raise ParameterError("[robot.bars] gives a density and a material: give one")
        if material is None and "density" not in values:
            raise ParameterError(
                f"[robot.bars] needs a density [kg/m^3] or a material (one of {list(BAR_MATERIALS)})"
            )
        if material is not None:
            values["density"] = bar_material(material).density
        missing = sorted({"length", "width", "height"} - set(values))
        if missing:
            raise ParameterError(f"[robot.bars] needs {missing} [m]")
        return UniformBar(**values)

    def params(self) -> RobotParams:
        """The robot: the base, then the fields, then the rules (module docstring)."""
        p = ROBOTS[self.base]
        if self.fields:
            p = RobotParams.from_dict({**p.to_dict(), **{n: _as_given(n, v) for n, v in self.fields}})
        if self.stretch:
            lengths = {k: real(v, f"[robot.stretch] {k}", 0.0, unit="m") for k, v in self.stretch}
            p = stretch_links(p, **lengths)
        bar = self.bar()
        if bar is not None:
            p = with_bars(p, bar)
        return p

    def with_fields(self, **changes: Any) -> RobotSpec:
        """The table with fields set (``m_p=1.2``), the others kept."""
        fields = dict(self.fields) | changes
        return dataclasses.replace(self, fields=tuple(fields.items()))

    @classmethod
    def of(cls, params: RobotParams) -> RobotSpec:
        """A table of the fields in which ``params`` differs from the paper's robot."""
        base = ROBOTS["paper"]
        return cls(
            fields=tuple((n, getattr(params, n)) for n in FIELDS if getattr(params, n) != getattr(base, n))
        )

    def to_dict(self) -> dict[str, Any]:
        """The ``[robot]`` table as given (:meth:`from_dict` reads it back to an equal spec)."""
        out: dict[str, Any] = {} if self.base == "paper" else {"base": self.base}
        out.update({n: (list(v) if isinstance(v, tuple) else v) for n, v in self.fields})
        if self.stretch:
            out["stretch"] = dict(self.stretch)
        if self.bars:
            out["bars"] = dict(self.bars)
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str = "[robot]") -> RobotSpec:
        """A spec from a ``[robot]`` table; unknown keys are an error naming the valid ones.

        Raises:
            ParameterError: prefixed with ``where``.
        """
        values = table(data, where, ("base", "stretch", "bars", *FIELDS))
        try:
            base = values.pop("base", "paper")
            stretch = table(values.pop("stretch", {}), "[robot.stretch]", tuple(_STRETCH_SETS))
            bars = table(values.pop("bars", {}), "[robot.bars]", BAR_KEYS)
            fields = tuple((n, tuple(v) if isinstance(v, list) else v) for n, v in values.items())
            return cls(base, fields, tuple(stretch.items()), tuple(bars.items()))
        except ParameterError as err:
            raise ParameterError(f"{where}: {err}") from None


def _as_given(name: str, value: Any) -> Any:
    """A field's value as RobotParams takes it: ranges and the armature as tuples."""
    if name in _PAIRS and not isinstance(value, (list, tuple)):
        raise ParameterError(f"{name} must be a list of numbers, got {shown(value)}")
    return tuple(value) if isinstance(value, list) else value
