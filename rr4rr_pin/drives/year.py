r"""A line's year: energy and CO2 from explicit inputs (no default is offered as a fact).

.. math::

    E_{year} = N_{cycles}\,E_{cycle}\,n_{robots}, \qquad
    m_{CO_2} = E_{year}\,c_{grid}

with :math:`E_{cycle}` the supply energy of one cycle [J]
(:attr:`~rr4rr_pin.drives.CycleEnergy.supply`), :math:`N_{cycles}` the cycles per
year of one robot and :math:`c_{grid}` the grid's carbon intensity
[kg CO2 / kWh]. Every input is required: cycles per year depend on the shifts
and the availability of the line, the grid intensity on the country and year.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..checks import integer, real

J_PER_KWH = 3.6e6


#: Bounds of a line's year: a cycle a microsecond for a year, a grid far dirtier than coal, robots.
MAX_CYCLES = 1e12
MAX_INTENSITY = 100.0
MAX_ROBOTS = 10**6


@dataclass(frozen=True)
class LineYear:
    """The energy and CO2 of a line of robots over a year.

    Attributes:
        cycles_per_year: cycles of one robot per year [-].
        energy_per_cycle: supply energy of one cycle [J].
        grid_intensity: carbon intensity of the electricity [kg CO2/kWh].
        robots: robots in the line [-], an integer >= 1.

    Raises:
        ParameterError: a number that is not finite and >= 0, or ``robots`` not an integer >= 1.
    """

    cycles_per_year: float
    energy_per_cycle: float
    grid_intensity: float
    robots: int = 1

    def __post_init__(self) -> None:
        real(self.cycles_per_year, "cycles_per_year", 0.0, MAX_CYCLES, unit="cycles/year")
        real(self.energy_per_cycle, "energy_per_cycle", 0.0, unit="J")
        real(self.grid_intensity, "grid_intensity", 0.0, MAX_INTENSITY, unit="kg CO2/kWh")
        integer(self.robots, "robots", 1, MAX_ROBOTS)

    @property
    def energy_kwh(self) -> float:
        """Energy per year [kWh]."""
        return self.cycles_per_year * self.energy_per_cycle * self.robots / J_PER_KWH

    @property
    def co2_kg(self) -> float:
        """CO2 per year [kg]."""
        return self.energy_kwh * self.grid_intensity

    def saving_against(self, other: LineYear) -> tuple[float, float]:
        """``(kWh, kg CO2)`` per year that this line saves against ``other``."""
        return other.energy_kwh - self.energy_kwh, other.co2_kg - self.co2_kg


def cycles_per_year(cycle_time: float, hours_per_day: float, days_per_year: float) -> float:
    """Cycles of one robot per year from its cycle time [s] and the line's hours [h] and days [-].

    Raises:
        ParameterError: a cycle time that is not > 0, hours outside [0, 24] or days outside [0, 366].
    """
    real(cycle_time, "cycle_time", 0.0, low_open=True, unit="s")
    real(hours_per_day, "hours_per_day", 0.0, 24.0, unit="h")
    real(days_per_year, "days_per_year", 0.0, 366.0, unit="days")
    return hours_per_day * 3600.0 * days_per_year / cycle_time
