"""One cycle's energy and sizing, and a line's year, as JSON-ready dicts in one convention.

Every key is spelled once, without a unit suffix; :func:`summary_units` gives
the unit of every key that holds a number. Energies are per cycle [J], the
per-joint values lists for J1..J4, torques [N m] and speeds [rad/s] at the
motor shaft (a prismatic axis: [N], [m/s]), margins fractions of the rating
(``rating / required - 1``: 0.25 is 25 % of headroom), never percents. A
margin where nothing is required (infinite) is ``None``, so the dict is valid
JSON (``json.dumps(..., allow_nan=False)``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from ..checks import shown
from ..errors import ParameterError
from .drivetrain import Drivetrain
from .energy import DriveCycle
from .sizing import AxisSizing
from .year import LineYear

#: Joules in a kilowatt-hour [J/kWh].
JOULES_PER_KWH = 3.6e6

#: The unit of every key that holds a number (:func:`summary_units`).
UNITS = {
    "cycle": "s",
    "supply": "J",
    "regenerated": "J",
    "dumped": "J",
    "copper": "J",
    "friction": "J",
    "gear": "J",
    "positive_work": "J",
    "rms": "N m",
    "tau_cont": "N m",
    "peak": "N m",
    "tau_peak": "N m",
    "speed": "rad/s",
    "speed_max": "rad/s",
    "outside": "- (operating points outside the envelope)",
    "margins": "- (fraction of the rating)",
    "energy": "J (per year; 1 kWh = 3.6e6 J)",
    "co2": "kg CO2",
    "robots": "-",
    "cycles_per_year": "- (cycles of one robot per year)",
    "grid_intensity": "kg CO2/kWh",
}


def summary_units() -> dict[str, str]:
    """The unit of every key of :func:`cycle_summary` and :func:`year_summary` that holds a number.

    A number's unit is that of the first key on its path found here: ``["copper"][2]`` is in
    ``"J"``, ``["axes"][0]["rms"]`` in ``"N m"``, ``["axes"][0]["margins"]["rms"]`` a fraction
    (``"margins"`` comes first).
    """
    return dict(UNITS)


def _fraction(margin: float) -> float | None:
    return float(margin) if math.isfinite(margin) else None


def axis_summary(sizing: AxisSizing) -> dict[str, Any]:
    """One axis' sizing: ``motor``, the required values and ratings, ``margins``, ``passes``, ``failed``."""
    return {
        "motor": sizing.motor,
        "rms": float(sizing.rms),
        "tau_cont": float(sizing.tau_cont),
        "peak": float(sizing.peak),
        "tau_peak": float(sizing.tau_peak),
        "speed": float(sizing.speed),
        "speed_max": float(sizing.speed_max),
        "outside": int(sizing.outside),
        "margins": {check: _fraction(m) for check, m in sizing.margins.items()},
        "passes": sizing.passes,
        "failed": list(sizing.failed),
    }


def cycle_summary(cycle: DriveCycle, sizing: Sequence[AxisSizing], drivetrain: Drivetrain) -> dict[str, Any]:
    """The energy and the sizing of one cycle as plain data (units: :func:`summary_units`).

    Args:
        cycle: the drive cycle (:attr:`~rr4rr_pin.drives.DriveTask.cycle`).
        sizing: its sizing, one :class:`AxisSizing` per joint J1..J4 (:func:`size_axes`).
        drivetrain: the drives of the cycle (its driver's mode is reported).

    Returns:
        ``cycle`` [s], ``driver`` (the mode), ``supply``, ``regenerated``, ``dumped`` [J per
        cycle], ``copper``, ``friction``, ``gear``, ``positive_work`` [J, lists J1..J4] and
        ``axes``: per joint :func:`axis_summary`.

    Raises:
        ParameterError: not 4 sizings, or a sizing of another motor than the drivetrain's.
    """
    if len(sizing) != 4 or not all(isinstance(a, AxisSizing) for a in sizing):
        raise ParameterError(f"sizing must be 4 AxisSizing (J1..J4), got {shown(sizing)}")
    for j, (a, drive) in enumerate(zip(sizing, drivetrain.drives, strict=True)):
        if a.motor != drive.motor.name:
            raise ParameterError(
                f"sizing of J{j + 1} is of motor {a.motor!r}, the drivetrain's is {drive.motor.name!r}"
            )
    e = cycle.energy
    return {
        "cycle": cycle.duration,
        "driver": drivetrain.driver.mode,
        "supply": float(e.supply),
        "regenerated": float(e.regenerated),
        "dumped": float(e.dumped),
        "copper": [float(v) for v in e.copper],
        "friction": [float(v) for v in e.friction],
        "gear": [float(v) for v in e.gear],
        "positive_work": [float(v) for v in e.positive_work],
        "axes": [axis_summary(a) for a in sizing],
    }


def year_summary(year: LineYear) -> dict[str, Any]:
    """A line's year as plain data (units: :func:`summary_units`).

    Returns:
        ``energy`` [J per year, SI], ``co2`` [kg CO2 per year], ``robots`` [-],
        ``cycles_per_year`` [-, of one robot] and ``grid_intensity`` [kg CO2/kWh].
    """
    return {
        "energy": year.energy_kwh * JOULES_PER_KWH,
        "co2": year.co2_kg,
        "robots": year.robots,
        "cycles_per_year": float(year.cycles_per_year),
        "grid_intensity": float(year.grid_intensity),
    }
