r"""The driver (inverter and supply) of the axes: what happens to braking energy.

A motor whose electrical power :math:`P_{e,i}` is negative (braking) returns
energy. Three drivers, with :math:`P^+ = \max(P, 0)`, :math:`P^- = \max(-P, 0)`:

* ``"none"``: no regeneration; each axis draws :math:`\int P_{e,i}^+`, the
  braking energy is dumped in a brake resistor;
* ``"per_axis"``: each axis returns :math:`\eta_r \int P_{e,i}^-` to the supply;
* ``"dc_bus"``: the axes share a DC bus, so one axis' braking feeds another's
  motoring at no loss; the bus draws :math:`\int (\sum_i P_{e,i})^+` and
  returns :math:`\eta_r \int (\sum_i P_{e,i})^-` (:math:`\eta_r = 0`: a brake
  chopper on the bus; :math:`\eta_r > 0`: an active front end).

Inverter conduction and switching losses are left out (the motor's terminal
power is what the supply gives).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..checks import choice, real
from .files import build, plain

MODES = ("none", "per_axis", "dc_bus")


@dataclass(frozen=True)
class Driver:
    """The driver of the axes.

    Attributes:
        mode: ``"none"``, ``"per_axis"`` or ``"dc_bus"`` (module docstring).
        efficiency: regeneration efficiency ``eta_r`` in [0, 1] (unused with ``"none"``) [-].

    Raises:
        ParameterError: a mode not in :data:`MODES`, or an efficiency outside [0, 1].

    """

    mode: str = "none"
    efficiency: float = 0.0

    def __post_init__(self) -> None:
        choice(self.mode, "driver mode", MODES)
        object.__setattr__(self, "efficiency", real(self.efficiency, "efficiency", 0.0, 1.0))

    @classmethod
    def from_dict(cls, data: Any, where: str = "driver") -> Driver:
        """A driver from its table (``mode``, ``efficiency``, both optional), as :meth:`to_dict` gives.

        Raises:
            ParameterError: not a table, an unknown field (the valid ones listed), or an invalid value.
        """
        return build(cls, data, where)

    def to_dict(self) -> dict[str, Any]:
        """The driver as a table: ``mode`` and ``efficiency`` [-]."""
        return plain(self)

    @property
    def regeneration(self) -> float:
        """The fraction of braking energy returned to the supply."""
        return 0.0 if self.mode == "none" else self.efficiency
