"""Spring wire materials and the preferred wire sizes, with their data source.

Source: R. G. Budynas, J. K. Nisbett, *Shigley's Mechanical Engineering Design*,
10th ed., McGraw-Hill 2015, Chapter 10:

* Table 10-4: the minimum tensile strength :math:`S_{ut} = A / d^m` (``A`` in
  MPa mm^m, ``d`` in mm) and the wire size range of each constant pair;
* Table 10-5: the moduli ``E`` and ``G`` (for music wire and hard-drawn wire, the
  row of 0.033-0.063 in, i.e. 0.8-1.6 mm, wires; the others do not depend on size);
* Table 10-6: the allowable torsional stress of compression springs in static
  service, before set is removed, as a fraction of :math:`S_{ut}`;
* Table 10-7: the allowable stresses of extension springs in static service:
  body torsion, end (hook) torsion, end bending, as fractions of :math:`S_{ut}`;
* Section 10-9, Zimmerli's fatigue data for unpeened spring wire below 10 mm:
  :math:`S_{sa} = 241` MPa, :math:`S_{sm} = 379` MPa, and :math:`S_{su} = 0.67 S_{ut}`;
* Table A-17: preferred sizes, the wire diameters of :data:`WIRE_SERIES`.

Densities: 7850 kg/m^3 for the steels, 7920 kg/m^3 for AISI 302.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..checks import lookup
from ..errors import ParameterError

#: Preferred wire diameters [m] (Shigley Table A-17, preferred sizes in mm, 0.2 mm to 12 mm).
WIRE_SERIES = tuple(
    v * 1e-3
    for v in (0.20, 0.25, 0.30, 0.40, 0.50, 0.60, 0.80, 1.0, 1.2, 1.4, 1.5, 1.6, 1.8, 2.0, 2.2, 2.5, 2.8, 3.0)
    + (3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0)
)
#: Zimmerli's fatigue data for unpeened wire [Pa] (Shigley Section 10-9): alternating and mean shear.
ZIMMERLI_UNPEENED = (241e6, 379e6)


@dataclass(frozen=True)
class StrengthRange:
    """One row of Table 10-4: ``S_ut = A / d^m`` for ``d`` in [d_min, d_max].

    Attributes:
        d_min, d_max: wire diameters [m].
        A: [MPa mm^m].
        m: exponent [-].
    """

    d_min: float
    d_max: float
    A: float
    m: float


@dataclass(frozen=True)
class Material:
    """A spring wire (module docstring for the source of every number).

    Attributes:
        key: its name in :data:`MATERIALS`.
        title: its name and standard.
        ranges: the rows of Table 10-4.
        E: Young's modulus [Pa].
        G: shear modulus [Pa].
        density: [kg/m^3].
        compression_static: Table 10-6, allowable shear / S_ut, before set removed [-].
        body_torsion: Table 10-7, extension spring body [-].
        end_torsion: Table 10-7, hook torsion [-].
        end_bending: Table 10-7, hook bending [-].
    """

    key: str
    title: str
    ranges: tuple[StrengthRange, ...]
    E: float
    G: float
    density: float
    compression_static: float
    body_torsion: float
    end_torsion: float
    end_bending: float

    @property
    def d_range(self) -> tuple[float, float]:
        """The wire diameters the strength data covers [m]."""
        return self.ranges[0].d_min, self.ranges[-1].d_max

    def ultimate(self, d: float) -> float:
        """Minimum tensile strength ``S_ut = A / d^m`` [Pa] of a wire of diameter ``d`` [m].

        Raises:
            ParameterError: ``d`` outside the range of the data.
        """
        for r in self.ranges:
            if r.d_min <= d <= r.d_max:
                return r.A / (d * 1e3) ** r.m * 1e6
        lo, hi = self.d_range
        raise ParameterError(
            f"wire diameter {d * 1e3:.4g} mm is outside the data of {self.title}: "
            f"[{lo * 1e3:g}, {hi * 1e3:g}] mm"
        )

    def covers(self, d: float) -> bool:
        """Whether the strength data covers the diameter ``d`` [m]."""
        return any(r.d_min <= d <= r.d_max for r in self.ranges)


MATERIALS: dict[str, Material] = {
    m.key: m
    for m in (
        Material(
            "music_wire",
            "music wire ASTM A228",
            (StrengthRange(0.10e-3, 6.5e-3, 2211.0, 0.145),),
            200.0e9,
            81.7e9,
            7850.0,
            0.45,
            0.45,
            0.40,
            0.75,
        ),
        Material(
            "hard_drawn",
            "hard-drawn wire ASTM A227",
            (StrengthRange(0.7e-3, 12.7e-3, 1783.0, 0.190),),
            197.9e9,
            80.0e9,
            7850.0,
            0.45,
            0.45,
            0.40,
            0.75,
        ),
        Material(
            "stainless_302",
            "stainless steel AISI 302 (ASTM A313)",
            (
                StrengthRange(0.3e-3, 2.5e-3, 1867.0, 0.146),
                StrengthRange(2.5e-3, 5.0e-3, 2065.0, 0.263),
                StrengthRange(5.0e-3, 10.0e-3, 2911.0, 0.478),
            ),
            193.0e9,
            69.0e9,
            7920.0,
            0.35,
            0.35,
            0.30,
            0.55,
        ),
        Material(
            "chrome_silicon",
            "chrome-silicon ASTM A401",
            (StrengthRange(1.6e-3, 9.5e-3, 1974.0, 0.108),),
            203.4e9,
            77.2e9,
            7850.0,
            0.50,
            0.50,
            0.40,
            0.75,
        ),
    )
}


def material(key: str | Material) -> Material:
    """The material ``key`` of :data:`MATERIALS`; a :class:`ParameterError` listing the valid keys."""
    if isinstance(key, Material):
        return key
    return lookup(MATERIALS, key, "material")
