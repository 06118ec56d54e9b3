"""The units of every quantity the package writes: one table, so every JSON names its units alike.

Outputs use the paper's symbols in SI units (angles in rad, fractions as
fractions). A unit is declared once, by the quantity's owner where it has
one (a metric's unit in :data:`rr4rr_pin.tasks.METRICS`, a device
parameter's in :data:`rr4rr_pin.balancing.DEVICES`) and here for the rest.
:func:`units_of` builds the ``units`` table of a JSON object from the keys it
holds; a numeric key without a unit is an error (a test runs every command's
JSON through it).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

#: Units of the quantities that have no other owner (SI; "-" for a number without a unit).
QUANTITIES: dict[str, str] = {
    # time
    "T_vert": "s",
    "T_stop": "s",
    "T_n": "s",
    "T_n0": "s",
    "T_n_check": "s",
    "cycle": "s",
    "dt": "s",
    "duration": "s",
    "seconds": "s",
    "grid": "s",
    "threshold": "s",
    # masses and geometry
    "payload": "kg",
    "m_p": "kg",
    "mass": "kg",
    "tuned_with_payload": "kg",
    "centre": "m",
    "size": "m",
    "rise": "m",
    "x": "m",
    "z": "m",
    "waypoints": "m (x, y, z), rad (theta)",
    "xS2": "m",
    "zS2": "m",
    "xS4": "m",
    "zS4": "m",
    "l_o": "m",
    "k_ls_eq": "N m/rad",
    "d": "m",
    "D": "m",
    "N_a": "-",
    "free_length": "m",
    "L0": "m",
    # torques and power
    "tau": "N m",
    "tau1": "N m",
    "tau2": "N m",
    "tau3": "N m",
    "tau4": "N m",
    "power": "W",
    "P1": "W",
    "P2": "W",
    "P3": "W",
    "P4": "W",
    # counts, shares, ratios
    "samples": "-",
    "chunks": "-",
    "weight": "- (as given in the mix)",
    "share": "- (share of the cycles: the weights normalized to a sum of 1)",
    "evaluations": "-",
    "count": "-",
    "T_n_count": "-",
    "robots": "-",
    "grid_gap": "- (relative)",
    "vs_EB": "- (fraction of EB)",
    "vs_EB_pct": "% of EB",
    "spring_minus_EB": "- (fraction of WB: the spring's index minus EB's, over WB's)",
    # energies, losses and a year: rr4rr_pin.drives.summary owns their units
}


def unit(key: str) -> str | None:
    """The unit of a key of an output: a metric's, a device parameter's, a drive summary's, or ours."""
    from .balancing.registry import DEVICES
    from .drives.motor import UNITS as MOTOR_UNITS
    from .drives.summary import summary_units
    from .tasks.metrics import METRICS

    if key in METRICS:
        return METRICS[key].unit
    for e in DEVICES.values():
        for name, u in e.parameters:
            if name == key:
                return u
    return QUANTITIES.get(key) or summary_units().get(key) or MOTOR_UNITS.get(key)


def _numeric(value: Any) -> bool:
    if isinstance(value, bool):
        return False
    if isinstance(value, (int, float)):
        return True
    return isinstance(value, (list, tuple)) and bool(value) and all(_numeric(v) or v is None for v in value)


def units_of(data: Mapping[str, Any], extra: Mapping[str, str] | None = None) -> dict[str, str]:
    """The ``units`` table of a JSON object: the unit of every key on a path to a number, sorted.

    A number's unit is that of the first key on its path that has one: in
    ``{"axes": [{"margins": {"rms": 0.2}}]}`` the 0.2 is a ``margins`` fraction, not an RMS
    torque. Nested objects and lists of objects are walked below keys without a unit.

    Args:
        data: the object.
        extra: units of keys the caller owns, taking precedence.

    Raises:
        KeyError: a number reached with no unit on its path (a missing declaration, not a user
            error: the tests run every command's JSON through this).
    """
    out: dict[str, str] = {}

    def walk(value: Any, path: str) -> None:
        if isinstance(value, Mapping):
            for key, item in value.items():
                if key == "units":
                    continue
                found = (extra or {}).get(str(key)) or unit(str(key))
                if found is not None and (_numeric(item) or item is None or _has_numbers(item)):
                    out[str(key)] = found
                else:
                    walk(item, f"{path}.{key}")
        elif isinstance(value, (list, tuple)):
            for item in value:
                walk(item, path)
        elif _numeric(value):
            raise KeyError(f"no unit declared for the output key {path.lstrip('.')!r}")

    walk(data, "")
    return dict(sorted(out.items()))


def _has_numbers(value: Any) -> bool:
    if isinstance(value, Mapping):
        return any(_has_numbers(v) for v in value.values())
    if isinstance(value, (list, tuple)):
        return any(_has_numbers(v) for v in value)
    return _numeric(value)
