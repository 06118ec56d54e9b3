r"""Consistent link geometry: mass properties that follow a link's length (your own robot).

:class:`~rr4rr_pin.RobotParams` fields are independent numbers, as a CAD
export gives them: changing ``l3`` alone keeps the masses, COMs and inertias
of the old bars (a different, possibly unphysical, bar). Two helpers change a
link's geometry with its mass properties following:

* :class:`UniformBar` and :func:`with_bars`: the parallel bars L3, L4 from
  length, section and material (a prism of uniform density, frame of Eq. 12:
  x along the bar, y along the J3 axis, z in the vertical plane):

  .. math::

      m = \rho\,l\,w\,h,\quad l_G = l/2,\quad
      I_{xx} = \tfrac{m}{12}(w^2 + h^2),\quad I_{yy} = \tfrac{m}{12}(l^2 + h^2),\quad
      I_{zz} = \tfrac{m}{12}(l^2 + w^2)

* :func:`stretch_links`: the explicit scaling rule for links that are
  uniform prisms along their axis, stretched by ``s = l_new / l_old`` with
  section and material kept. Mass and COM distance scale by ``s``, the axial
  moment by ``s``, and a transverse moment splits into its length part
  ``m l^2 / 12`` (scaling by ``s^3``) and its section part (scaling by ``s``):

  .. math::

      m' = s m,\quad l_G' = s\,l_G,\quad I_\parallel' = s I_\parallel,\quad
      I_\perp' = s^3 \tfrac{m l^2}{12} + s\left(I_\perp - \tfrac{m l^2}{12}\right)

  It applies to L1 (``l1``: ``m1``, ``lG1``, ``IG1`` about the vertical, a
  transverse axis) and to the bars (``l3``: ``m3, m4, lG3, lG4, IP3*, IP4*``).
  A link whose transverse moment is below ``m l^2 / 12`` (beyond rounding)
  is not a uniform prism, and the rule refuses it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..checks import lookup, real
from ..errors import ParameterError
from .params import LIMITS, RobotParams

#: Relative slack on ``I_perp >= m l^2 / 12`` for printed (rounded) inertias.
ROUNDING = 1e-2
#: Largest density of a bar [kg/m^3] (osmium is 22,600).
MAX_DENSITY = 3e4


@dataclass(frozen=True)
class UniformBar:
    """A bar of uniform density: a rectangular prism.

    Attributes:
        length: ``l`` along the bar, pivot to pivot [m].
        width: ``w`` along the joint axis (y) [m].
        height: ``h`` in the plane of motion (z) [m].
        density: ``rho`` [kg/m^3] (e.g. 2700 for aluminium, 7850 for steel).
    """

    length: float
    width: float
    height: float
    density: float

    def __post_init__(self) -> None:
        for name in ("length", "width", "height"):
            real(getattr(self, name), f"UniformBar.{name}", 0.0, LIMITS["length"], low_open=True, unit="m")
        real(self.density, "UniformBar.density", 0.0, MAX_DENSITY, low_open=True, unit="kg/m^3")

    @property
    def mass(self) -> float:
        """``rho l w h`` [kg]."""
        return self.density * self.length * self.width * self.height

    @property
    def inertias(self) -> tuple[float, float, float]:
        """Principal moments about the COM ``(I_xx, I_yy, I_zz)`` [kg m^2] in the frame of Eq. (12)."""
        m, length, w, h = self.mass, self.length, self.width, self.height
        return m * (w * w + h * h) / 12, m * (length**2 + h * h) / 12, m * (length**2 + w * w) / 12


def with_bars(params: RobotParams, bar: UniformBar, bar4: UniformBar | None = None) -> RobotParams:
    """``params`` with the parallel bars L3 (and L4, the same bar by default) made of uniform bars.

    Sets ``l3``, ``lG3``, ``lG4``, ``m3``, ``m4`` and ``IP3xx .. IP4zz``.

    Raises:
        ParameterError: the two bars differ in length (a parallelogram needs equal bars).
    """
    other = bar if bar4 is None else bar4
    if other.length != bar.length:
        raise ParameterError(
            f"the bars of a parallelogram have one length, got {bar.length!r} and {other.length!r}"
        )
    fields: dict[str, Any] = {"l3": bar.length}
    for link, b in (("3", bar), ("4", other)):
        ixx, iyy, izz = b.inertias
        fields |= {f"lG{link}": b.length / 2, f"m{link}": b.mass}
        fields |= {f"IP{link}xx": ixx, f"IP{link}yy": iyy, f"IP{link}zz": izz}
    return params.replace(**fields)


def _transverse(inertia: float, mass: float, length: float, s: float, name: str) -> float:
    line = mass * length * length / 12
    section = inertia - line
    if section < -ROUNDING * inertia:
        raise ParameterError(
            f"{name} = {inertia!r} kg m^2 is below m l^2 / 12 = {line:.6g} kg m^2: the link is not a uniform "
            "prism along its length, so stretch_links cannot scale it; give its mass properties explicitly"
        )
    return s**3 * line + s * max(section, 0.0)


def stretch_links(params: RobotParams, l1: float | None = None, l3: float | None = None) -> RobotParams:
    """``params`` with L1 and/or the bars L3, L4 stretched to new lengths [m] (the rule of the module).

    Args:
        params: the robot to start from.
        l1: new length of L1 [m]; ``None`` keeps it.
        l3: new length of the parallel bars [m]; ``None`` keeps them.

    Raises:
        ParameterError: a length is not a finite number > 0, or a link is not a uniform prism.
    """
    fields: dict[str, Any] = {}
    for name, value in (("l1", l1), ("l3", l3)):
        if value is not None:
            real(value, name, 0.0, LIMITS["length"], low_open=True, unit="m")
    if l1 is not None:
        s = l1 / params.l1
        fields |= {"l1": l1, "m1": s * params.m1, "lG1": s * params.lG1}
        fields["IG1"] = _transverse(params.IG1, params.m1, params.l1, s, "IG1")
    if l3 is not None:
        s = l3 / params.l3
        fields["l3"] = l3
        for link in ("3", "4"):
            m = getattr(params, f"m{link}")
            fields |= {f"m{link}": s * m, f"lG{link}": s * getattr(params, f"lG{link}")}
            fields[f"IP{link}xx"] = s * getattr(params, f"IP{link}xx")
            for axis in ("yy", "zz"):
                key = f"IP{link}{axis}"
                fields[key] = _transverse(getattr(params, key), m, params.l3, s, key)
    return params.replace(**fields)


@dataclass(frozen=True)
class BarMaterial:
    """A material of uniform bars.

    Attributes:
        name: the key of :data:`BAR_MATERIALS` (``"aluminium"``).
        title: what it is, in words.
        density: ``rho`` [kg/m^3].
    """

    name: str
    title: str
    density: float


#: Materials of the parallel bars, declared once (typical handbook densities, kg/m^3).
BAR_MATERIALS: dict[str, BarMaterial] = {
    m.name: m
    for m in (
        BarMaterial("aluminium", "aluminium alloy (6061, 7075)", 2700.0),
        BarMaterial("steel", "carbon steel", 7850.0),
        BarMaterial("stainless_steel", "stainless steel (304)", 8000.0),
        BarMaterial("titanium", "titanium alloy (Ti-6Al-4V)", 4430.0),
        BarMaterial("carbon_fibre", "carbon-fibre reinforced polymer", 1550.0),
    )
}


def bar_material(name: str) -> BarMaterial:
    """The material ``name`` of :data:`BAR_MATERIALS`; a :class:`ParameterError` listing them."""
    return lookup(BAR_MATERIALS, name, "bar material")
